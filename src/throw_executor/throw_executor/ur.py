"""The ROS-free pieces of the ``ur`` hardware profile (a UR5e driver and a Robotiq gripper).

A real cell offers no future-stamped gripper command: a GripperCommand goal acts when it arrives,
the gripper's latency later. So the ``ur`` profile times the release itself:

- ``ReleaseScheduler`` sends a command at a sim moment: a dedicated thread sleeps until
  ``remap_lead`` (20 ms) before the moment's wall time, maps the moment again (the newest ticks),
  sleeps to ``wake_early`` (1 ms) before it, then spins on the monotonic clock and calls ``fire``
  at the first reading at or after it. It records
  how late ``fire`` actually ran (``Sent``); ``cancel`` calls a command off that has not fired;
  a moment already past is refused (``LateCommand``). An earlier design released from the /clock
  callback at the nearest tick and landed -3 ... +85 ms off under load (README, Measured).

Also: FollowJointTrajectory error codes to throw_core.reasons codes and the speed-scaling refusal.
The interface names, the finger map and the sim-to-wall clock maps (``ClockMap``) are the cell's
facts the sim shares: throw_core.ur_cell.
"""

from __future__ import annotations

import gc
import math
import threading
import time
from dataclasses import dataclass, field
from typing import Callable

from throw_core.reasons import Failure
from throw_core.realtime import raise_thread_priority
from throw_core.ur_cell import WallMap

# --- FollowJointTrajectory results ------------------------------------------------------------
# control_msgs/action/FollowJointTrajectory.Result.error_code -> (reason code, what it means).
# A goal the controller found malformed (the joints, the times, a stamp already past) is a refusal
# of our input; a tolerance violated while moving is a motion that failed.
FJT_ERRORS: dict[int, tuple[str, str]] = {
    -1: ("bad_input", "INVALID_GOAL: the controller found the trajectory goal invalid"),
    -2: ("bad_input", "INVALID_JOINTS: the goal's joint names do not match the controller's"),
    -3: (
        "bad_input",
        "OLD_HEADER_TIMESTAMP: the goal's stamp (plus its duration) was past on arrival",
    ),
    -4: ("motion_failed", "PATH_TOLERANCE_VIOLATED: the arm left the path tolerance"),
    -5: ("motion_failed", "GOAL_TOLERANCE_VIOLATED: the arm did not end within tolerance"),
}


def trajectory_failure(
    name: str, accepted: bool, succeeded: bool, error_code: int = 0, error_string: str = ""
) -> Failure | None:
    """Why a FollowJointTrajectory goal for the move ``name`` failed, as a Failure; None when it
    succeeded. ``accepted``: the server took the goal; ``succeeded``: its status is SUCCEEDED."""
    if not accepted:
        return Failure(
            "trajectory_rejected",
            f"the trajectory controller rejected the {name} goal (controller not active, or the "
            f"goal invalid for it)",
        )
    detail = f" ({error_string})" if error_string else ""
    if error_code in FJT_ERRORS:
        code, meaning = FJT_ERRORS[error_code]
        return Failure(code, f"{name}: {meaning}{detail}")
    if error_code != 0:
        return Failure("motion_failed", f"{name}: error code {error_code}{detail}")
    if not succeeded:
        return Failure("motion_failed", f"{name}: the controller aborted the goal{detail}")
    return None


# --- speed scaling ----------------------------------------------------------------------------
def speed_scaling_failure(value: float | None, full: float, strict: bool) -> Failure | None:
    """The refusal of a throw at speed scaling ``value`` (the topic's number; ``full`` = what it
    reads at full speed); None when it may throw. Unknown (None) refuses only when ``strict``."""
    if value is None:
        if not strict:
            return None
        return Failure(
            "speed_scaling",
            "no speed scaling received from the robot: a throw needs it to be known to be 1.0",
        )
    fraction = value / full
    # below 1.0 but for the last bits of a float that went through a multiplication
    if not math.isfinite(fraction) or fraction < 1.0 - 1e-9:
        return Failure(
            "speed_scaling",
            f"speed scaling is {fraction:.3f} ({value:g} of {full:g}): the controller would "
            f"play the throw slower than planned; set the speed slider to 100% and clear any "
            f"reduced mode",
        )
    return None


# --- the release ------------------------------------------------------------------------------
def runqueue_wait() -> float:
    """Wall s the calling thread has waited, runnable, for a CPU since it started (Linux
    /proc/thread-self/schedstat, second field); NaN where that is not available."""
    try:
        with open("/proc/thread-self/schedstat", "rb") as f:
            return int(f.read().split()[1]) * 1e-9
    except (OSError, IndexError, ValueError):
        return math.nan


class LateCommand(ValueError):
    """A command asked for a moment already past (or with no clock to time it on)."""


@dataclass
class Sent:
    """A timed command that went out: the sim moment asked for, the monotonic deadline it mapped
    to, the monotonic time ``fire`` returned, and that in sim time; ``called``: the monotonic time
    ``fire`` was called (NaN: not recorded)."""

    moment: float
    deadline: float
    wall: float
    sim: float
    called: float = math.nan
    runqueue: float = (
        math.nan
    )  # wall s the thread waited for a CPU from its last sleep to the send
    first_deadline: float = math.nan  # the deadline as mapped when it was scheduled
    woke: float = (
        math.nan
    )  # monotonic s the last sleep returned (its target: deadline - wake_early)

    @property
    def late(self) -> float:
        """Sim s the command went out after its moment (negative: early)."""
        return self.sim - self.moment

    @property
    def wake_late(self) -> float:
        """Wall s after the deadline ``fire`` was called (the thread's own lateness)."""
        return self.called - self.deadline

    @property
    def fire_duration(self) -> float:
        """Wall s ``fire`` itself took (the send)."""
        return self.wall - self.called


@dataclass
class _Job:
    moment: float
    fire: Callable[[], None]
    what: str
    first_deadline: float = math.nan
    cancelled: threading.Event = field(default_factory=threading.Event)
    wake: threading.Event = field(default_factory=threading.Event)  # cancelled, or a new tick
    fired: bool = False


class ReleaseScheduler:
    """Sends one command at a sim moment, precisely, from its own thread (see the module)."""

    def __init__(
        self,
        clock: WallMap,
        wake_early: float = 0.001,
        remap_lead: float = 0.02,
        monotonic: Callable[[], float] = time.monotonic,
        sleep: Callable[[threading.Event, float], bool] | None = None,
        start: Callable[[Callable[[], None]], None] | None = None,
        on_sent: Callable[[Sent, str], None] | None = None,
        priority: int = 0,
        nice: int = 0,
        on_warning: Callable[[str], None] | None = None,
        gc_off: bool = False,
    ):
        """``clock``: the sim-to-wall map; ``wake_early``: wall s before the moment the thread
        wakes and starts spinning; ``remap_lead``: wall s before it the moment is mapped last.
        Tests inject ``monotonic``, ``sleep(event, seconds)`` (True if the event was set) and
        ``start(run)`` (default: a daemon thread); ``on_sent(sent, what)`` hears every command
        that went out. ``priority`` / ``nice``: what the thread asks for itself
        (``raise_thread_priority``); ``on_warning(message)`` hears it once when it cannot.
        ``gc_off``: no cyclic garbage collection starts while a command is pending (a
        generation-2 collection held the GIL for 56-62 ms in the stack; a few seconds of cycles
        wait for the next one)."""
        self.gc_off, self.gc_holds, self.gc_was_on = bool(gc_off), 0, False
        self.priority, self.nice = int(priority), int(nice)
        self.on_warning = on_warning or (lambda message: None)
        self.warned = False
        self.clock, self.wake_early, self.monotonic = clock, float(wake_early), monotonic
        self.remap_lead = max(float(remap_lead), self.wake_early)
        self.sleep = sleep or (lambda event, seconds: event.wait(seconds))
        self.start = start or (
            lambda run: threading.Thread(target=run, name="release", daemon=True).start()
        )
        self.on_sent = on_sent or (lambda sent, what: None)
        self.lock = threading.Lock()
        self.job: _Job | None = None
        self.last: Sent | None = None  # the newest command that went out

    def schedule(
        self,
        moment: float,
        fire: Callable[[], None],
        what: str = "command",
        min_lead: float | None = None,
    ) -> float:
        """Call ``fire()`` at sim ``moment``; calls off a pending command first; returns the
        moment. Raises LateCommand when the moment is already past or the clock cannot time it;
        with ``min_lead`` (wall s) a moment sooner than that is moved to it instead (a command
        whose exact moment does not matter, e.g. the close that measures the latency)."""
        self.cancel()
        deadline = self.clock.to_wall(moment)
        now = self.monotonic()
        if deadline is None:
            raise LateCommand(f"no clock to time the {what} at {moment:.3f} s on")
        if min_lead is not None and deadline < now + min_lead:
            moment += (now + min_lead - deadline) * self.clock.rate()
            deadline = self.clock.to_wall(moment)
        if deadline <= now:
            raise LateCommand(
                f"the {what} was asked for {moment:.3f} s, {deadline - now:+.4f} s (wall) from "
                f"now: already past"
            )
        job = _Job(float(moment), fire, what, deadline)
        with self.lock:
            self.job = job
            self._hold_gc(+1)
        self.start(lambda: self._body(job))
        return job.moment

    def cancel(self) -> bool:
        """Call the pending command off; True if one was pending (it will not go out)."""
        with self.lock:
            job, self.job = self.job, None
            if job is None or job.fired:
                return False
            job.cancelled.set()
            job.wake.set()
            return True

    def pending(self) -> bool:
        """A command is scheduled and has not gone out."""
        with self.lock:
            return self.job is not None and not self.job.fired

    def notify(self) -> None:
        """A new clock tick: the pending command's thread maps its moment again now (a sim that
        catches up races ahead of any line fitted before)."""
        with self.lock:
            job = self.job
        if job is not None:
            job.wake.set()

    def _sleep(self, job: _Job, seconds: float) -> bool:
        """Sleep up to ``seconds``, woken early by a tick; True if the job was cancelled."""
        job.wake.clear()
        if job.cancelled.is_set():
            return True
        self.sleep(job.wake, seconds)
        return job.cancelled.is_set()

    def _hold_gc(self, step: int) -> None:
        # under self.lock: the collector is off while any command's thread is pending
        if not self.gc_off:
            return
        self.gc_holds += step
        if step > 0 and self.gc_holds == 1:
            self.gc_was_on = gc.isenabled()
            gc.disable()
        elif step < 0 and self.gc_holds == 0 and self.gc_was_on:
            gc.enable()

    def _body(self, job: _Job) -> None:
        try:
            self._run(job)
        finally:
            with self.lock:
                self._hold_gc(-1)

    def _run(self, job: _Job) -> None:
        problem = raise_thread_priority(self.priority, self.nice)
        if problem is not None and not self.warned:
            self.warned = True
            self.on_warning(f"the release thread runs at normal priority: {problem}")
        while True:
            deadline = self.clock.to_wall(job.moment)
            if deadline is None:  # the clock stands (a paused sim): look again shortly
                if self._sleep(job, 0.01):
                    return
                continue
            remaining = deadline - self.monotonic()
            if remaining <= self.wake_early:
                break
            # Sleep to the moment (less wake_early), mapped again at every /clock tick (woken by
            # notify) and at remap_lead before it, each time with the newest ticks.
            nap = remaining - self.wake_early
            if remaining > self.remap_lead:
                nap = remaining - self.remap_lead
            if self._sleep(job, nap):
                return
            if remaining <= self.remap_lead and self.monotonic() >= deadline - self.wake_early:
                break  # slept to wake_early before it (no tick meanwhile): spin the rest
        waited = runqueue_wait()
        # The last bit on the monotonic clock itself: a sleep wakes late (~0.2 ms; more if loaded).
        woke = called = self.monotonic()
        while called < deadline:
            if job.cancelled.is_set():
                return
            called = self.monotonic()
        with self.lock:
            if job.cancelled.is_set():
                return
            job.fired = True
        job.fire()
        wall = self.monotonic()  # after the send returned: the goal is out (conservative)
        sim = job.moment + (wall - deadline) * self.clock.rate()
        sent = Sent(
            job.moment,
            deadline,
            wall,
            sim,
            called,
            runqueue_wait() - waited,
            job.first_deadline,
            woke,
        )
        self.last = sent
        self.on_sent(sent, job.what)
