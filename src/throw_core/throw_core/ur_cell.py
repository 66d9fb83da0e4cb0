"""What a real UR5e + Robotiq 2F-140 cell presents, shared by the sim that plays one and the
executor that drives one: the interface names (ur_robot_driver's and the Robotiq gripper
controller's, as on Jazzy), the map between the finger joints of /joint_states and the opening
between the pads, and the map between sim (or ROS) time and this host's monotonic clock that
both sides time their commands on.

``ClockMap`` maps sim time to this host's monotonic clock from the /clock stream. Every tick
arrives late by a delay >= 0 (transit, a process waiting for the CPU), so the map follows the
LEAST delayed ticks of the last ``window`` wall seconds: the rate through the least delayed tick
of each half, the offset of the least delayed one (the largest sim - rate x wall). A starved
process's late ticks do not drag it. ``SteadyClockMap`` is the same off sim time (ROS time = the
system clock, rate 1).
"""

from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Callable, Protocol, Sequence

# --- names (ur_robot_driver, ros2_robotiq_gripper; Jazzy) ---------------------------------------
TRAJECTORY_ACTION = "/scaled_joint_trajectory_controller/follow_joint_trajectory"
CONTROLLER_STATE = "/scaled_joint_trajectory_controller/controller_state"
SPEED_SCALING_TOPIC = "/speed_scaling_state_broadcaster/speed_scaling"
WRENCH_TOPIC = "/force_torque_sensor_broadcaster/wrench"
WRENCH_FRAME = "tool0"
GRIPPER_CONTROLLER = "robotiq_gripper_controller"  # the node (controller) name
GRIPPER_ACTION = f"/{GRIPPER_CONTROLLER}/gripper_cmd"


# --- fingers ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class FingerMap:
    """Opening between the pads (m) = ``offset`` + ``scale`` x the sum of the ``joints``'
    positions; a GripperCommand's position is that sum (the joint's units)."""

    joints: tuple[str, ...]
    offset: float = 0.0
    scale: float = 1.0

    def opening(self, names: Sequence[str], positions: Sequence[float]) -> float | None:
        """The opening from a joint state's names and positions; None without the finger joints."""
        if not self.joints or not all(j in names for j in self.joints):
            return None
        total = sum(float(positions[list(names).index(j)]) for j in self.joints)
        return self.offset + self.scale * total

    def state(
        self,
        names: Sequence[str],
        positions: Sequence[float],
        velocities: Sequence[float],
        efforts: Sequence[float],
    ) -> tuple[float, float, float] | None:
        """(opening m, its rate m/s, the fingers' mean |effort|) from one joint state; rate and
        effort 0 where the message has none; None without the finger joints."""
        opening = self.opening(names, positions)
        if opening is None:
            return None
        index = [list(names).index(j) for j in self.joints]
        n = len(names)
        rate = self.scale * sum(velocities[i] for i in index) if len(velocities) == n else 0.0
        effort = sum(abs(efforts[i]) for i in index) / len(index) if len(efforts) == n else 0.0
        return opening, float(rate), float(effort)

    def command_position(self, opening: float) -> float:
        """The GripperCommand position that asks for ``opening`` m between the pads."""
        return (opening - self.offset) / self.scale


# --- clocks -----------------------------------------------------------------------------------
class WallMap(Protocol):
    """A map from sim (or ROS) time to the monotonic clock."""

    def to_wall(self, sim: float) -> float | None:
        """Monotonic s at which the clock reads ``sim``; None when it cannot tell."""

    def to_sim(self, wall: float) -> float | None:
        """The clock's reading at monotonic ``wall`` s; None when it cannot tell."""

    def rate(self) -> float:
        """Sim s per monotonic s."""


class ClockMap:
    """Sim time to monotonic time from the /clock ticks and the monotonic times they arrived."""

    def __init__(self, window: float = 2.0, min_span: float = 0.05, recent: float = 0.0):
        """``window``: wall s of ticks kept; ``min_span``: wall s of ticks before a rate is fitted
        (until then the rate is 1); ``recent``: wall s of the newest ticks the offset is taken
        from (0: the whole window). A sim that cannot keep its real-time factor lags its line and
        then races to catch up (sim_node, up to 0.5 sim s): the offset of the whole window's
        least delayed tick then maps sim moments hundreds of ms too early; the recent ticks' one
        follows the lag. ``on_tick()`` (set by the user) hears every tick."""
        self.window, self.min_span = float(window), float(min_span)
        self.recent = float(recent)
        self.on_tick: Callable[[], None] | None = None
        self.ticks: deque[tuple[float, float]] = deque()  # (sim, wall)
        self.lock = threading.Lock()

    def add(self, sim: float, wall: float) -> None:
        """One tick: its sim time and the monotonic time it arrived."""
        with self.lock:
            if self.ticks and sim < self.ticks[-1][0]:
                self.ticks.clear()  # the sim clock went back: a restarted sim
            self.ticks.append((float(sim), float(wall)))
            while self.ticks and self.ticks[0][1] < wall - self.window:
                self.ticks.popleft()
        if self.on_tick is not None:
            self.on_tick()

    def _fit(self) -> tuple[float, float] | None:
        """(rate, offset) with sim = offset + rate x wall, or None without ticks."""
        with self.lock:
            ticks = list(self.ticks)
        if not ticks:
            return None
        rate = 1.0
        if ticks[-1][1] - ticks[0][1] >= self.min_span and len(ticks) >= 4:
            ms = sum(s for s, _ in ticks) / len(ticks)
            mw = sum(w for _, w in ticks) / len(ticks)
            sww = sum((w - mw) ** 2 for _, w in ticks)
            rate = sum((s - ms) * (w - mw) for s, w in ticks) / sww  # a first guess
            # The delays scatter a least-squares slope (1% with 0-140 ms delays over 2 s: 15 ms
            # a second ahead); the line through the least delayed tick of each half does not.
            half = len(ticks) // 2
            for _ in range(4):
                if rate <= 1e-3:
                    break
                a = max(ticks[:half], key=lambda t: t[0] - rate * t[1])
                b = max(ticks[half:], key=lambda t: t[0] - rate * t[1])
                if b[1] - a[1] < self.min_span / 2:
                    break
                rate = (b[0] - a[0]) / (b[1] - a[1])
        if rate <= 1e-3:
            return None  # the sim clock stands: no wall time reaches a later sim time
        if self.recent > 0.0:
            ticks = [t for t in ticks if t[1] >= ticks[-1][1] - self.recent]
        return rate, max(s - rate * w for s, w in ticks)

    def to_wall(self, sim: float) -> float | None:
        """Monotonic s at which the sim clock reads ``sim`` (None: no ticks, or it stands)."""
        fit = self._fit()
        return None if fit is None else (sim - fit[1]) / fit[0]

    def to_sim(self, wall: float) -> float | None:
        """The sim time at monotonic ``wall`` s (None: no ticks, or the sim clock stands): when a
        command that arrived at ``wall`` reached this host, on the sim's clock."""
        fit = self._fit()
        return None if fit is None else fit[1] + fit[0] * wall

    def rate(self) -> float:
        """Sim s per wall s (1 until fitted)."""
        fit = self._fit()
        return 1.0 if fit is None else fit[0]


class SteadyClockMap:
    """Off sim time: ROS time (``now()``, the system clock) against the monotonic clock."""

    def __init__(self, now: Callable[[], float], monotonic: Callable[[], float] = time.monotonic):
        self.now, self.monotonic = now, monotonic

    def to_wall(self, sim: float) -> float | None:
        """Monotonic s at which ROS time reads ``sim``."""
        return self.monotonic() + (sim - self.now())

    def to_sim(self, wall: float) -> float:
        """ROS time at monotonic ``wall`` s."""
        return self.now() + (wall - self.monotonic())

    def rate(self) -> float:
        """1: both are wall clocks."""
        return 1.0
