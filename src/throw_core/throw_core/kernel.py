"""The throwing kernel: the hand-designed trajectory whose four parameters the policy picks.

The shoulder-lift joint moves from j_i to j_f in tau seconds along a quintic (minimum-jerk)
profile while the other joints hold a rigid throwing posture; the pan joint has turned the
throwing plane onto the aim point; the gripper is told to open at t_r. The training env and
the executor play this same kernel. ROS-free.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from .kinematics import DHTable, forward_kinematics, joint_axis_jacobian_column

if TYPE_CHECKING:
    from .ballistic import BallisticRelease

SHOULDER = 1  # index of the shoulder-lift joint
PAN = 0


@dataclass(frozen=True)
class KernelParams:
    """Physical throw parameters: radians and seconds."""

    j_i: float
    j_f: float
    tau: float
    t_r: float
    tau_lengthened: bool = False  # tau was raised to keep the joint under its speed limit

    def as_dict(self) -> dict:
        """The fields as a plain dict (name to value)."""
        return asdict(self)


def quintic(
    q0: float, q1: float, duration: float, t: npt.ArrayLike
) -> tuple[np.ndarray | float, np.ndarray | float]:
    """Minimum-jerk position and velocity from q0 to q1 (at rest at both ends)."""
    s = np.clip(np.asarray(t, dtype=float) / duration, 0.0, 1.0)
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    rate = (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
    return q0 + (q1 - q0) * shape, (q1 - q0) * rate


def quintic_scalar(q0: float, q1: float, duration: float, t: float) -> tuple[float, float]:
    """``quintic`` for one time, without numpy (the simulator calls it every step)."""
    s = min(max(t / duration, 0.0), 1.0)
    s2 = s * s
    return (
        q0 + (q1 - q0) * s2 * s * (10 - 15 * s + 6 * s2),
        (q1 - q0) * s2 * (30 - 60 * s + 30 * s2) / duration,
    )


QUINTIC_PEAK_RATE = 1.875  # max of d(shape)/ds, at s = 1/2


class ThrowKernel:
    """Maps actions to parameters and parameters to joint trajectories for one robot config."""

    def __init__(self, robot_cfg: dict, throw_cfg: dict):
        arm = robot_cfg["ur5e"]
        self.dh = DHTable.from_config(arm["dh"])
        self.joint_names = list(arm["joint_names"])
        self.velocity_limit = np.asarray(arm["velocity_limit"], dtype=float)
        self.position_limit = np.asarray(arm["position_limit"], dtype=float)
        self.tcp_offset = float(robot_cfg["gripper"]["tcp_offset"])
        k = throw_cfg["kernel"]
        self.j_i_range = np.radians(k["j_i_range_deg"])
        self.j_f_range = np.radians(k["j_f_range_deg"])
        self.tau_range = np.asarray(k["tau_range"], dtype=float)
        self.release_fraction_range = np.asarray(k["release_fraction_range"], dtype=float)
        self.velocity_margin = float(k["velocity_margin"])
        p = k["posture_deg"]
        self.posture = np.radians([p["elbow"], p["wrist_1"], p["wrist_2"], p["wrist_3"]])
        self.nominal_release_speed = float(k["nominal_release_speed"])
        self.hold_after = float(k["hold_after"])
        if not (self.j_i_range[1] < self.j_f_range[0]):
            raise ValueError("kernel: every j_i must lie below every j_f (the swing runs one way)")
        # Throwing plane geometry at pan = 0, with the arm straight up: the direction the hand
        # moves (forward) and the plane's offset to the left of the base axis.
        q_up = self.joint_positions(0.0, -math.pi / 2)
        tcp = self.tcp_position(q_up)
        forward = joint_axis_jacobian_column(self.dh, q_up, SHOULDER, tcp)
        self.forward_azimuth_at_zero_pan = math.atan2(forward[1], forward[0])
        left = np.array(
            [
                -math.sin(self.forward_azimuth_at_zero_pan),
                math.cos(self.forward_azimuth_at_zero_pan),
            ]
        )
        self.plane_offset = float(tcp[:2] @ left)
        # Pans are given within half a turn of the pan that faces +x. At pan 0 this arm throws
        # towards -x, so wrapping to [-pi, pi) would put the seam straight ahead, through the
        # goal region: a basket crossing y = 0 would ask for a 360 degree swing of the base.
        forward_pan = -math.asin(self.plane_offset) - self.forward_azimuth_at_zero_pan
        self.forward_pan = math.atan2(math.sin(forward_pan), math.cos(forward_pan))

    # --- actions and parameters -------------------------------------------------------------
    @staticmethod
    def _lerp(u: float, bounds: np.ndarray) -> float:
        return float(bounds[0] + (np.clip(u, -1.0, 1.0) + 1.0) * 0.5 * (bounds[1] - bounds[0]))

    @staticmethod
    def _unlerp(x: float, bounds: np.ndarray) -> float:
        return float(np.clip(2.0 * (x - bounds[0]) / (bounds[1] - bounds[0]) - 1.0, -1.0, 1.0))

    def min_tau(self, j_i: float, j_f: float) -> float:
        """Shortest duration that keeps the quintic's peak speed under the limit (with margin)."""
        return (
            QUINTIC_PEAK_RATE
            * abs(j_f - j_i)
            / (self.velocity_margin * self.velocity_limit[SHOULDER])
        )

    def params_from_action(self, action: npt.ArrayLike) -> KernelParams:
        """Parameters of an action in [-1, 1]^4 (tau raised to ``min_tau`` if it is shorter);
        ValueError unless the action is 4 finite numbers."""
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != (4,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be 4 finite numbers, got {action!r}")
        j_i = self._lerp(a[0], self.j_i_range)
        j_f = self._lerp(a[1], self.j_f_range)
        tau = self._lerp(a[2], self.tau_range)
        fraction = self._lerp(a[3], self.release_fraction_range)
        tau_min = self.min_tau(j_i, j_f)
        lengthened = tau < tau_min
        tau = max(tau, tau_min)
        return KernelParams(j_i, j_f, tau, fraction * tau, lengthened)

    def action_from_j_i(self, j_i: float) -> float:
        """The first action entry of a shoulder start ``j_i`` (clipped to the action box)."""
        return self._unlerp(j_i, self.j_i_range)

    def action_from_params(self, j_i: float, j_f: float, tau: float, t_r: float) -> np.ndarray:
        """Inverse of params_from_action (clipped to the action box)."""
        return np.array(
            [
                self.action_from_j_i(j_i),
                self._unlerp(j_f, self.j_f_range),
                self._unlerp(tau, self.tau_range),
                self._unlerp(t_r / tau, self.release_fraction_range),
            ],
            dtype=np.float32,
        )

    # --- geometry ---------------------------------------------------------------------------
    def joint_positions(self, pan: float, shoulder: float) -> np.ndarray:
        """Joint angles (6,): this pan and shoulder angle, the other joints in the posture."""
        return np.concatenate([[pan, shoulder], self.posture])

    def tcp_position(self, q: npt.ArrayLike) -> np.ndarray:
        """Tool centre point (3,) in the base frame at joint angles ``q``."""
        return self.tcp_and_axis(q)[0]

    def tcp_and_axis(self, q: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """The tool centre point and the tool axis (the flange's z, unit; where a top-down
        grasp's object hangs), each (3,) in the base frame, at joint angles ``q``."""
        flange = forward_kinematics(self.dh, q)[-1]
        return flange[:3, 3] + self.tcp_offset * flange[:3, 2], flange[:3, 2]

    def pan_for_aim(self, aim_xy: npt.ArrayLike) -> float:
        """Pan angle that puts the aim point in the throwing plane, ahead of the robot; within
        half a turn of ``forward_pan`` (the base joint's range is +-2 pi, so every such pan is
        reachable)."""
        x, y = float(aim_xy[0]), float(aim_xy[1])
        r = math.hypot(x, y)
        if r <= abs(self.plane_offset) + 1e-3:
            raise ValueError(f"aim point ({x:.3f}, {y:.3f}) is too close to the base to throw at")
        heading = math.atan2(y, x) - math.asin(self.plane_offset / r)
        offset = heading - self.forward_azimuth_at_zero_pan - self.forward_pan
        return self.forward_pan + math.atan2(math.sin(offset), math.cos(offset))

    def nominal_flight_time(self, horizontal_distance: float) -> float:
        """Flight time of a 45 degree throw at the nominal release speed over this distance."""
        return horizontal_distance / (self.nominal_release_speed * math.cos(math.pi / 4))

    def aim_point(
        self, goal_pos: npt.ArrayLike, goal_vel: npt.ArrayLike, t_r: float
    ) -> np.ndarray:
        """Where to turn the throwing plane: the goal led by its velocity until a nominal
        arrival."""
        goal_pos = np.asarray(goal_pos, dtype=float)
        lead = t_r + self.nominal_flight_time(math.hypot(goal_pos[0], goal_pos[1]))
        return goal_pos + np.asarray(goal_vel, dtype=float) * lead

    def aim_and_pan(
        self, goal_pos: npt.ArrayLike, goal_vel: npt.ArrayLike, t_r: float
    ) -> tuple[np.ndarray, float]:
        """The kernel's aiming rule in one call: the led aim point and the pan that faces it."""
        aim = self.aim_point(goal_pos, goal_vel, t_r)
        return aim, self.pan_for_aim(aim[:2])

    # --- trajectories -----------------------------------------------------------------------
    def duration(self, params: KernelParams) -> float:
        """Seconds the kernel's trajectory lasts: the swing, then the hold after it."""
        return params.tau + self.hold_after

    def sample(self, params: KernelParams, pan: float, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions and velocities (6,) of the kernel at time t after its start."""
        q2, qd2 = quintic(params.j_i, params.j_f, params.tau, t)
        q = self.joint_positions(pan, float(q2))
        qd = np.zeros(6)
        qd[SHOULDER] = float(qd2)
        return q, qd

    def trajectory(
        self, params: KernelParams, pan: float, dt: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Times, positions (N, 6) and velocities (N, 6) sampled every dt, end included."""
        times = np.arange(0.0, self.duration(params) + 1e-9, dt)
        q2, qd2 = quintic(params.j_i, params.j_f, params.tau, times)
        positions = np.tile(self.joint_positions(pan, 0.0), (len(times), 1))
        positions[:, SHOULDER] = q2
        velocities = np.zeros_like(positions)
        velocities[:, SHOULDER] = qd2
        return times, positions, velocities

    def within_limits(self, positions: npt.ArrayLike, velocities: npt.ArrayLike) -> bool:
        """Whether every position and velocity (rows of 6 joints) is within the arm's limits."""
        positions = np.atleast_2d(positions)
        velocities = np.atleast_2d(velocities)
        return bool(
            np.all(np.abs(positions) <= self.position_limit + 1e-9)
            and np.all(np.abs(velocities) <= self.velocity_limit + 1e-9)
        )


# s between the release moments the swing correction weighs: under the sim's 1/240 s step
RELEASE_SHIFT_STEP = 0.004


def release_shifts(max_shift: float, step: float) -> np.ndarray:
    """The release shifts (s) a search weighs: every ``step`` within +-``max_shift``, nearest
    first (a stable sort: of two equally near, the sooner), so that an argmin over them ties to
    the smaller shift."""
    steps = int(round(max_shift / step))
    shifts = step * np.arange(-steps, steps + 1)
    return shifts[np.argsort(np.abs(shifts), kind="stable")]


@dataclass(frozen=True)
class SwingTurn:
    """What the swing correction does to a throw: the release's t_r (the decision's unless it
    moved), the pan turned to, and the window (s after the kernel's start) the pan turns over,
    ending at rest at the release."""

    t_r: float
    pan: float
    window: tuple[float, float]


@dataclass(frozen=True)
class SwingCorrection:
    """The throw re-aimed while the shoulder swings (throw.yaml ``swing_correction``): at
    ``before_release`` s before the release the basket is looked at again and the pan turns, on
    a quintic that ends at rest at the release, onto the kernel's aim rule for what is seen then
    (at most ``max_turn`` rad, and no faster than ``pan_speed_limit``). The object leaves with
    the kernel's velocity in the turned plane, and a basket that turned or stopped since the
    decision is aimed at from ~0.75 s before the landing instead of ~1.3 s
    (results/refine/swing). The range follows too: the release moves, by up to
    ``max_release_shift`` s, to where the ballistic landing (ballistic.BallisticRelease) lies
    as far along the throw from the basket seen as the decision's did from the basket it aimed
    at (the policy's own offset kept; 0 keeps t_r). The env and the executor both play it with
    these methods."""

    before_release: float  # s
    max_turn: float  # rad
    max_release_shift: float = 0.0  # s
    pan_speed_limit: float = math.inf  # rad/s

    def __post_init__(self):
        if (
            not self.before_release > 0.0
            or not self.max_turn >= 0.0
            or not 0.0 <= self.max_release_shift < self.before_release
            or not self.pan_speed_limit > 0.0
        ):
            raise ValueError(
                f"swing_correction: before_release must be > 0 s, max_turn >= 0 rad, "
                f"max_release_shift in [0, before_release) s and the pan's speed limit > 0, got "
                f"{self.before_release!r}, {self.max_turn!r}, {self.max_release_shift!r}, "
                f"{self.pan_speed_limit!r}"
            )

    @classmethod
    def from_config(cls, cfg: dict) -> SwingCorrection:
        """From throw.yaml's ``swing_correction`` and the pan's speed limit (robot.yaml)."""
        c = cfg["throw"]["swing_correction"]
        return cls(
            float(c["before_release"]),
            math.radians(float(c["max_turn_deg"])),
            float(c["max_release_shift"]),
            float(cfg["robot"]["ur5e"]["velocity_limit"][PAN]),
        )

    def window(self, release: float) -> tuple[float, float] | None:
        """(start, end) s after the kernel's start over which the pan turns, for a release
        ``release`` s after it; None when that would begin before the kernel does."""
        start = release - self.before_release
        return (start, release) if start >= 0.0 else None

    def target_pan(
        self,
        kernel: ThrowKernel,
        t_r: float,
        pan: float,
        position: npt.ArrayLike,
        velocity: npt.ArrayLike,
        seen_at: float,
    ) -> float:
        """The pan to turn to from ``pan``: the aim rule (``aim_and_pan``) for a basket at
        ``position`` with ``velocity`` (base frame) when seen ``seen_at`` s after the kernel's
        start, the turn clipped to ``max_turn``."""
        velocity = np.asarray(velocity, dtype=float)
        at_start = np.asarray(position, dtype=float) - velocity * seen_at
        _, aimed = kernel.aim_and_pan(at_start, velocity, t_r)
        turn = math.atan2(math.sin(aimed - pan), math.cos(aimed - pan))
        return pan + min(max(turn, -self.max_turn), self.max_turn)

    @staticmethod
    def pan_at(
        pan: float, target: float, window: tuple[float, float], t: npt.ArrayLike
    ) -> tuple[np.ndarray | float, np.ndarray | float]:
        """The pan's position and velocity at ``t`` (s after the kernel's start) turning from
        ``pan`` to ``target`` over ``window``."""
        start, end = window
        return quintic(pan, target, end - start, np.asarray(t, dtype=float) - start)

    def corrected(
        self,
        ballistic: BallisticRelease,
        params: KernelParams,
        pan: float,
        latency: float,
        decided: tuple[npt.ArrayLike, npt.ArrayLike] | None,
        seen: tuple[npt.ArrayLike, npt.ArrayLike],
        seen_at: float,
        earliest: float,
    ) -> SwingTurn | None:
        """The correction of the throw ``params`` decided with ``pan`` at the basket ``decided``
        (position, velocity at the kernel's start: the state's goal; None: not known, so the
        release stays), the basket ``seen`` (position, velocity) ``seen_at`` s after the
        kernel's start; the release is t_r + ``latency``, and not sooner than ``earliest`` (s
        after the kernel's start). None when the window would begin before the kernel does."""
        kernel = ballistic.kernel
        window = self.window(params.t_r + latency)
        if window is None:
            return None
        start = window[0]
        shift = 0.0 if decided is None else self.max_release_shift
        shifts = release_shifts(shift, RELEASE_SHIFT_STEP)
        low, high = kernel.release_fraction_range * params.tau
        t_rs, pans = [], []
        for t_r in params.t_r + shifts:
            if t_r != params.t_r and not (low <= t_r <= high and t_r + latency >= earliest):
                continue
            target = self.target_pan(kernel, t_r, pan, seen[0], seen[1], seen_at)
            duration = t_r + latency - start
            if QUINTIC_PEAK_RATE * abs(target - pan) > self.pan_speed_limit * duration:
                if t_r == params.t_r:  # the decision's release: the turn slowed to fit
                    room = self.pan_speed_limit * duration / QUINTIC_PEAK_RATE
                    target = pan + math.copysign(room, target - pan)
                else:
                    continue
            t_rs.append(t_r)
            pans.append(target)
        if len(t_rs) > 1:
            shape = (params.j_i, params.j_f, params.tau)
            decision = ballistic.release(*shape, params.t_r, pan, latency)
            intended = ballistic.along_error(decision, decided[0], decided[1])[0]
            velocity = np.asarray(seen[1], dtype=float)
            at_start = np.asarray(seen[0], dtype=float) - velocity * seen_at
            candidates = ballistic.release(*shape, t_rs, pans, latency)
            along = ballistic.along_error(candidates, at_start, velocity)
            best = int(np.argmin(np.abs(along - intended)))
        else:
            best = 0
        return SwingTurn(float(t_rs[best]), float(pans[best]), (start, t_rs[best] + latency))
