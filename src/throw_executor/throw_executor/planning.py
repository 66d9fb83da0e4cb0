"""Pick-and-throw motion planning in joint space for the UR5e (ROS-free, no simulator).

From a tracked object (position, size, top-down grasp pose) and a target, the planner builds the
joint trajectories the executor sends, each sampled at ``rate`` Hz with velocities:

    home/ready -> pre-grasp (``pregrasp_height`` above the grasp) -> grasp -> [close] -> lift
    -> ready pose (the kernel's throwing posture, shoulder at ``ready_shoulder_deg``, aimed at the
    target) -> wind-up to the kernel's start (pan, j_i) -> the kernel -> home.

The moves to the pre-grasp and from it to the ready pose go through a transit pose high over the
object when the obstacle blocks the direct way.

The pick poses come from the DH inverse kinematics (``throw_core.kinematics``) seeded on the
elbow-up, tool-down branch. Every move but the kernel is a minimum-jerk (quintic) profile whose
duration keeps every joint under ``speed_fraction`` of its limit. The wind-up's duration is fixed
by the policy's lead time (it must end when the kernel starts), so its shape adapts instead: a
cubic (peak 1.5 x the mean speed) when that stays under ``windup_speed_fraction`` of the limit,
else a trapezoid of speed with the longest ramps that do (peak down to about 1.1 x the mean). The
wind-up and the kernel form ONE trajectory, so there is no gap between them.

Every trajectory is checked before it is sent: the UR5e position and speed limits (the points, the
speeds implied between them, and the cubic Hermite curve a joint trajectory controller draws
through points with velocities: ``throw_core.limits``, the simulated controller's own check), the
table (every sampled wrist point and the TCP at least ``table_clearance`` above it, the held object
included; only the descent to and the lift from the grasp may take the TCP lower) and the obstacle
box (every link's cylinder of ``throw_core.arm_model``, the hand and the held object's box at
least ``obstacle_margin`` away; a held object lifted from beside the obstacle no nearer than it
lay). A refused plan raises PlanError with the reason.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, Slerp

from throw_core.arm_model import HAND, ArmModel, batch_frames, chain_points
from throw_core.kernel import PAN, KernelParams, SwingCorrection, ThrowKernel
from throw_core.limits import JointLimits, check_trajectory
from throw_core.objects import grasp_seat
from throw_core.reasons import Failure
from throw_core.kinematics import IKError, inverse_kinematics, tool_pose

QUINTIC_PEAK = 1.875  # peak speed of a rest-to-rest quintic / mean speed
CUBIC_PEAK = 1.5  # the same for a rest-to-rest cubic
# share over the analytic shortest wind-up that shortest_windup gives (the sampled profile's
# rounding; a wind-up it still refuses is planned over the whole lead time instead)
SHORTEST_WINDUP_MARGIN = 0.01

# The elbow-up, tool-down branch over the pick area (angles in degrees; pan is added per object):
# upper arm leaning forward, elbow bent up, wrist turning the tool straight down.
# m between the points checked on a held object's box: a face is then within 1.4 cm of a point,
# which the obstacle check adds to its margin (a finer grid, more points per sample)
HELD_GRID = 0.02
# A straight move (MotionPlanner.straight_profile): m between its inverse kinematics solutions, the
# largest joint change (rad) between two (more is a jump to another branch), and how many times
# its duration may grow by 15% to keep the limits; the most it turns the tool (rad: it is a
# translation from where the arm stands, a few mrad off its plan)
STRAIGHT_STEP = 0.02
STRAIGHT_MAX_JUMP = 0.2
STRAIGHT_STRETCHES = 12
STRAIGHT_MAX_TURN = 0.05
# m: a held object whose box is within this of where it lay, seen from above (raised straight
# up from there), may be as near the obstacle as it lay, less this: the lift is a joint-space
# move, which strays up to ~7 mm from straight up (a 15 cm lift over the pick area)
HELD_COLUMN_TOLERANCE = 0.01
PICK_SEED_DEG = (180.0, -80.0, 100.0, -110.0, -90.0, 0.0)
# The same over the pick area with the wrist flipped (wrist 1 and wrist 2 turned by half a turn,
# wrist 2 at +90 deg as in the kernel's throwing posture): from the ready or home pose the move to
# it turns wrist 2 not at all where the branch above turns it 180 deg.
PICK_SEED_FLIPPED_DEG = (180.0, -50.0, 50.0, 90.0, 90.0, 90.0)


class PlanError(ValueError):
    """A motion the executor will not send; ``reason`` is one short word, the message says why."""

    REASONS = ("ik", "limits", "table", "obstacle", "too_fast", "bad_input")

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reason


@dataclass
class Settings:
    """What the executor's planning depends on (config/executor_node.yaml holds the node's
    values)."""

    rate: float = 100.0  # Hz: trajectory samples
    speed_fraction: float = 0.5  # of each joint's limit, for every move but wind-up and kernel
    windup_speed_fraction: float = 0.5  # of the limit, for the wind-up (its duration is fixed)
    # shortest acceleration ramp of the wind-up, share of its duration
    min_windup_ramp: float = 0.1
    min_move_duration: float = 0.6  # s, the shortest move
    # rad/s^2 per joint: with it every move but the kernel is the time-optimal synchronised
    # trapezoid of speed (velocity- and acceleration-limited); None: the quintic of old
    acceleration_limit: tuple[float, ...] | None = None
    # the lift and the move to the ready pose as one trajectory (the second starts while the first
    # still runs, at the earliest of these shares of the lift that passes every check)
    blend_lift: bool = False
    # the grasp also on the wrist-flipped branch (PICK_SEED_FLIPPED_DEG); False: only on
    # PICK_SEED_DEG's (the slow cycle's grasp, with its 180 deg wrist-2 turn)
    flipped_wrist_grasp: bool = True
    blend_shares: tuple[float, ...] = (0.5, 0.75, 1.0)
    first_point: float = 0.1  # s: the first sample of a move (the controller starts from the arm)
    pregrasp_height: float = 0.15  # m above the grasp pose: approach and lift
    transit_height: float = 0.5  # m, TCP over the object: the way around the obstacle
    table_clearance: float = 0.02  # m: TCP, wrist points and held object above the table top
    obstacle_margin: float = 0.05  # m between the obstacle box and the arm, hand or held object
    # m: a footprint this near square is also grasped aligned with the obstacle (plan_pick)
    aligned_grasp_tolerance: float = 0.0
    home_aim: tuple[float, float] = (1.0, 0.0)  # the home pose is the ready pose aimed here


def settings_from(param, home_aim=(1.0, 0.0)) -> Settings:
    """The planner's Settings from the executor's parameters (``param(name)``:
    config/executor_node.yaml's values) and the home aim (config/throw.yaml stack.home_aim)."""
    return Settings(
        rate=param("trajectory_rate"),
        speed_fraction=param("speed_fraction"),
        windup_speed_fraction=param("windup_speed_fraction"),
        acceleration_limit=tuple(float(v) for v in param("acceleration_limit")),
        min_move_duration=param("min_move_duration"),
        blend_lift=bool(param("blend_lift")),
        flipped_wrist_grasp=bool(param("flipped_wrist_grasp")),
        pregrasp_height=param("pregrasp_height"),
        transit_height=param("transit_height"),
        table_clearance=param("table_clearance"),
        obstacle_margin=param("obstacle_margin"),
        aligned_grasp_tolerance=param("aligned_grasp_tolerance"),
        home_aim=tuple(float(v) for v in home_aim),
    )


@dataclass
class ObjectView:
    """What the executor needs of a tracked object (base_link, metres)."""

    position: np.ndarray  # box centre
    size: np.ndarray  # full extents along the box's axes
    grasp_position: np.ndarray  # TCP position of the top-down grasp
    grasp_orientation: np.ndarray  # xyzw, tool z down

    def held(self) -> "Held":
        """The object once held, in the tool frame: how far it reaches along the tool axis beyond
        the TCP (down at the grasp) and behind it, its radius across (its box's half diagonal,
        plus the grasp's offset from the box centre), and its box's half sides along the tool's x
        (the long side: a top-down grasp closes the fingers, tool y, across the short side) and y,
        each grown by that offset."""
        half = np.asarray(self.size, dtype=float) / 2
        below = float(self.grasp_position[2] - (self.position[2] - half[2]))
        above = float((self.position[2] + half[2]) - self.grasp_position[2])
        offset = float(
            np.linalg.norm(
                np.asarray(self.grasp_position[:2], dtype=float)
                - np.asarray(self.position[:2], dtype=float)
            )
        )
        long_side, short_side = max(half[0], half[1]), min(half[0], half[1])
        return Held(
            max(below, 0.0),
            max(above, 0.0),
            float(offset + np.linalg.norm(half[:2])),
            half_x=float(long_side + offset),
            half_y=float(short_side + offset),
            centre_depth=(below - above) / 2,  # unclamped: a flat object's TCP may lie above it
            height=float(self.size[2]),
        )


@dataclass
class Held:
    """A held object as a capsule on the tool axis: from ``above`` behind the TCP to ``below``
    ahead of it (the tool z axis points down at a top-down grasp), ``radius`` thick; and, when
    ``half_x`` and ``half_y`` are known, as the box those half sides span across the tool's x and
    y over the same length. The table and obstacle checks use the box when it is known (a long
    or flat object held flat is not a capsule as wide as its diagonal), else the capsule."""

    below: float
    above: float
    radius: float
    half_x: float | None = None
    half_y: float | None = None
    # where it lay: the TCP position (3,) and tool rotation (3, 3) of the grasp, base_link
    rest: tuple[np.ndarray, np.ndarray] | None = None
    # its box's centre beyond the TCP along the tool axis, and its height (m): its seat
    centre_depth: float | None = None
    height: float | None = None

    def seats(self, gripper_cfg: dict) -> tuple[float, float] | None:
        """(trained, held): how far beyond the TCP along the tool axis the object's centre sits
        as the training world would hold it and as it is held here (throw_core.objects
        ``grasp_seat``; its centre of mass taken at its box's centre, what the camera gives).
        None when the box is not known."""
        if self.centre_depth is None or self.height is None:
            return None
        # heights along the object's up, from its centre; here the TCP is centre_depth above it
        return grasp_seat(0.0, self.height / 2, gripper_cfg), self.centre_depth

    @property
    def boxed(self) -> bool:
        """Whether the box's half sides are known (else only the capsule is)."""
        return self.half_x is not None and self.half_y is not None

    def surface(self, tcp: np.ndarray, rotation: np.ndarray, spacing: float) -> np.ndarray:
        """(N, K, 3) points on the box's six faces, a grid at most ``spacing`` apart, for N tool
        poses (TCP (N, 3), tool rotation (N, 3, 3)): every point of a face lies within
        ``spacing / sqrt(2)`` of one of them."""
        if not self.boxed:
            raise ValueError("Held.surface needs the box's half sides")
        extent = np.array([[-self.half_x, self.half_x], [-self.half_y, self.half_y]])
        extent = np.vstack([extent, [-self.above, self.below]])
        axes = [
            np.linspace(lo, hi, max(2, math.ceil((hi - lo) / spacing) + 1)) for lo, hi in extent
        ]
        local = []
        for fixed in range(3):  # the two faces normal to each tool axis
            u, v = (axes[i] for i in range(3) if i != fixed)
            uu, vv = np.meshgrid(u, v, indexing="ij")
            for side in extent[fixed]:
                face = np.empty((uu.size, 3))
                face[:, fixed] = side
                face[:, [i for i in range(3) if i != fixed]] = np.c_[uu.ravel(), vv.ravel()]
                local.append(face)
        local = np.unique(np.vstack(local), axis=0)  # (K, 3) in the tool frame
        return tcp[:, None, :] + np.einsum("nij,kj->nki", rotation, local)

    def footprint(self, tcp: np.ndarray, rotation: np.ndarray) -> np.ndarray:
        """(N, 8, 2) the box's corners seen from above for N tool poses."""
        corners = np.array(
            [
                [sx * self.half_x, sy * self.half_y, sz]
                for sx in (-1, 1)
                for sy in (-1, 1)
                for sz in (-self.above, self.below)
            ]
        )
        return (tcp[:, None, :] + np.einsum("nij,kj->nki", rotation, corners))[:, :, :2]

    def points(self, tcp: np.ndarray, tool_z: np.ndarray, n: int = 5) -> np.ndarray:
        """(N, n, 3) points along the capsule's axis for N tool poses."""
        s = np.linspace(-self.above, self.below, n)
        return tcp[:, None, :] + s[None, :, None] * tool_z[:, None, :]

    def lowest(self, tcp: np.ndarray, rotation: np.ndarray) -> np.ndarray:
        """(N,) height of the held object's lowest point for N tool poses (TCP (N, 3), tool
        rotation (N, 3, 3)): the box's lowest corner, or the capsule's bottom without a box."""
        if self.half_x is None or self.half_y is None:
            return self.points(tcp, rotation[:, :, 2])[:, :, 2].min(axis=1) - self.radius
        # the lowest corner: each axis contributes its half length times |its z component|
        z_axes = rotation[:, 2, :]  # (N, 3): the z components of the tool's x, y, z axes
        centre_z = tcp[:, 2] + (self.below - self.above) / 2 * z_axes[:, 2]
        reach = (
            self.half_x * np.abs(z_axes[:, 0])
            + self.half_y * np.abs(z_axes[:, 1])
            + (self.below + self.above) / 2 * np.abs(z_axes[:, 2])
        )
        return centre_z - reach


@dataclass
class Box:
    """An oriented box (the obstacle), base_link."""

    centre: np.ndarray
    size: np.ndarray
    orientation: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))  # xyzw

    def distance(self, points: np.ndarray) -> np.ndarray:
        """Distance of each point (N, 3) from the box (0 inside)."""
        rot = Rotation.from_quat(np.asarray(self.orientation, dtype=float)).as_matrix()
        local = (np.atleast_2d(points) - np.asarray(self.centre, dtype=float)) @ rot
        outside = np.maximum(np.abs(local) - np.asarray(self.size, dtype=float) / 2, 0.0)
        return np.linalg.norm(outside, axis=1)


@dataclass
class Trajectory:
    """Joint samples from the trajectory's start (the first at ``times[0] > 0``; the controller
    starts from where the arm is)."""

    name: str
    times: np.ndarray  # (N,) s
    positions: np.ndarray  # (N, 6) rad
    velocities: np.ndarray  # (N, 6) rad/s
    kernel_start: float | None = None  # s from the start: where the kernel begins (the throw only)
    # s from the start: where the second of two blended moves begins (lift+to_ready only)
    blend_start: float | None = None
    straight: bool = False  # the TCP on a straight line (MotionPlanner.straight_profile)

    @property
    def duration(self) -> float:
        """Seconds from the start to the last sample."""
        return float(self.times[-1])

    @property
    def end(self) -> np.ndarray:
        """The joint positions (6,) of the last sample."""
        return self.positions[-1]

    def points(self):
        """[(time_from_start, positions, velocities), ...]"""
        return [(float(t), q, qd) for t, q, qd in zip(self.times, self.positions, self.velocities)]

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities (6,) at ``t`` s from the start, linear between samples (the
        state a controller commands then, to the samples' resolution)."""
        q = np.array([np.interp(t, self.times, self.positions[:, j]) for j in range(6)])
        qd = np.array([np.interp(t, self.times, self.velocities[:, j]) for j in range(6)])
        return q, qd


@dataclass
class PickPlan:
    """The joint poses and checked moves of one pick, from where the arm is to the ready pose."""

    pre_grasp: np.ndarray  # joint positions 15 cm above the grasp, tool down
    grasp: np.ndarray  # at the grasp pose
    ready: np.ndarray  # the ready pose aimed at the target
    approach: list[Trajectory]  # from where the arm is to the pre-grasp (via the transit pose
    descend: Trajectory  # over the object when the direct way passes the obstacle)
    lift: Trajectory
    to_ready: list[Trajectory]  # from the pre-grasp to the ready pose (idem)
    held: Held
    # the lift and a direct move to the ready pose as one trajectory (blend_lift), else None
    lift_to_ready: Trajectory | None = None

    def moves(self) -> list[Trajectory]:
        """Every move of the pick in the order they run: approach, descend, lift, to_ready."""
        return [*self.approach, self.descend, self.lift, *self.to_ready]


# --- profiles ------------------------------------------------------------------------------------
def _sample_times(duration: float, dt: float, first: float = 0.0) -> np.ndarray:
    """dt, 2 dt, ..., duration (the end exactly; no sample at 0), from ``first`` on."""
    n = max(1, int(math.ceil(duration / dt - 1e-9)))
    times = np.arange(1, n + 1) * dt
    times[-1] = duration
    return times[(times >= first - 1e-9) | (times == duration)]


def profile_move(
    name: str,
    q0,
    q1,
    duration: float,
    dt: float,
    kind: str = "quintic",
    ramp: float = 0.25,
    first: float = 0.0,
) -> Trajectory:
    """Rest-to-rest move from q0 to q1 in ``duration`` seconds: a minimum-jerk quintic, a cubic, or
    a trapezoid of speed (constant acceleration for ``ramp`` x duration at each end, constant speed
    between: peak 1 / (1 - ramp) x the mean speed). Samples every dt from ``first`` on: the
    controller starts from where the arm really is, and a first point further out keeps a small
    difference between that and q0 (the arm settling, a joint state a few ms old) from turning into
    a speed spike."""
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    times = _sample_times(duration, dt, first)
    shape, rate = profile_shape(times, duration, kind, ramp)
    positions = q0 + np.outer(shape, q1 - q0)
    velocities = np.outer(rate, q1 - q0)
    return Trajectory(name, times, positions, velocities)


def profile_shape(
    times, duration: float, kind: str = "quintic", ramp: float = 0.25
) -> tuple[np.ndarray, np.ndarray]:
    """(share of the way, its rate in 1/s) of profile_move's rest-to-rest profile at ``times``
    (s; before 0 at the start, after ``duration`` at the end, at rest)."""
    s = np.clip(np.asarray(times, dtype=float) / duration, 0.0, 1.0)
    if kind == "quintic":
        shape, rate = (
            10 * s**3 - 15 * s**4 + 6 * s**5,
            (30 * s**2 - 60 * s**3 + 30 * s**4) / duration,
        )
    elif kind == "cubic":
        shape, rate = 3 * s**2 - 2 * s**3, (6 * s - 6 * s**2) / duration
    elif kind == "trapezoid":
        if not 0.0 < ramp <= 0.5:
            raise ValueError(f"ramp must lie in (0, 0.5], got {ramp}")
        peak = 1.0 / (1.0 - ramp)
        acc = peak / ramp
        up, down = s < ramp, s > 1.0 - ramp
        shape = np.where(
            up,
            0.5 * acc * s**2,
            np.where(
                down, 1.0 - 0.5 * acc * (1.0 - s) ** 2, 0.5 * peak * ramp + peak * (s - ramp)
            ),
        )
        rate = np.where(up, acc * s, np.where(down, acc * (1.0 - s), peak)) / duration
    else:
        raise ValueError(f"unknown profile {kind!r}")
    return shape, rate


def move_duration(
    q0, q1, velocity_limit, fraction: float, minimum: float, dt: float, peak: float = QUINTIC_PEAK
) -> float:
    """Shortest duration (a whole number of samples, at least ``minimum``) keeping the profile's
    peak speed under ``fraction`` of every joint's limit."""
    delta = np.abs(np.asarray(q1, dtype=float) - np.asarray(q0, dtype=float))
    need = float(np.max(peak * delta / (fraction * np.asarray(velocity_limit, dtype=float))))
    return math.ceil(max(need, minimum) / dt - 1e-9) * dt


def time_optimal_move(
    name: str,
    q0,
    q1,
    velocity_limit,
    acceleration_limit,
    fraction: float,
    minimum: float,
    dt: float,
    first: float = 0.0,
) -> Trajectory:
    """The fastest rest-to-rest straight line in joint space from q0 to q1 with every joint under
    ``fraction`` of its speed limit and under its acceleration limit: one shared path parameter
    s(t), a trapezoid (or triangle) of speed, so every joint starts, ramps and stops together and
    the joint most limited (by speed or acceleration, per joint) runs at its limit. The duration
    is rounded up to whole samples and to at least ``minimum``; a longer duration keeps the full
    acceleration and cruises slower."""
    duration, ramp = time_optimal_timing(
        q0, q1, velocity_limit, acceleration_limit, fraction, minimum, dt
    )
    return profile_move(name, q0, q1, duration, dt, kind="trapezoid", ramp=ramp, first=first)


def time_optimal_timing(
    q0, q1, velocity_limit, acceleration_limit, fraction: float, minimum: float, dt: float
) -> tuple[float, float]:
    """(duration, ramp share) of time_optimal_move's trapezoid."""
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    delta = np.abs(q1 - q0)
    moving = delta > 1e-12
    if not np.any(moving):
        return math.ceil(max(minimum, dt) / dt - 1e-9) * dt, 0.5
    speed = fraction * np.asarray(velocity_limit, dtype=float)
    accel = np.asarray(acceleration_limit, dtype=float)
    v = float(np.min(speed[moving] / delta[moving]))  # of s per second
    a = float(np.min(accel[moving] / delta[moving]))  # of s per second^2
    fastest = 2.0 * math.sqrt(1.0 / a) if v * v / a >= 1.0 else 1.0 / v + v / a
    duration = math.ceil(max(fastest, minimum) / dt - 1e-9) * dt
    # the full acceleration a for the ramps, cruising at the speed that covers s = 1 in duration
    cruise = (a * duration - math.sqrt(max(a * a * duration * duration - 4.0 * a, 0.0))) / 2.0
    return duration, min(cruise / (a * duration), 0.5)


def peak_acceleration(traj: Trajectory) -> np.ndarray:
    """(6,) the largest |acceleration| of each joint between consecutive samples (the change of
    the commanded velocities over each interval; the first from rest at time 0)."""
    times = np.concatenate([[0.0], traj.times])
    velocities = np.vstack([np.zeros(traj.velocities.shape[1]), traj.velocities])
    h = np.diff(times)
    rates = np.abs(np.diff(velocities, axis=0)) / np.maximum(h, 1e-12)[:, None]
    return rates.max(axis=0)


# --- checks --------------------------------------------------------------------------------------
def check_limits(
    trajectory: Trajectory, q_start, limits: JointLimits, joined_at: float = 0.0, qd_start=None
):
    """The checks the joint trajectory controller makes, with its tolerances: the one check of
    ``throw_core.limits`` that throw_sim's TrajectoryFollower also runs. PlanError "limits" or
    "bad_input", naming the point and the joint. ``joined_at``, ``qd_start``: a trajectory
    replacing the one being played, joined that many s after its start with the arm moving."""
    try:
        check_trajectory(
            limits,
            trajectory.times,
            trajectory.positions,
            trajectory.velocities,
            q_start,
            name=trajectory.name,
            joined_at=joined_at,
            qd_start=qd_start,
        )
    except Failure as failure:
        raise PlanError(failure.reason, failure.message) from None


def arm_points(
    dh, q, tcp_offset: float, per_link: int = 3
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points that stand for the arm at joint positions q (6,) or (N, 6): ``per_link`` points
    along each of the arm model's link cylinders from the shoulder on and along the hand, and the
    TCP (last) (``throw_core.arm_model.chain_points``). Returns (points (M, 3) or (N, M, 3),
    wrist+TCP mask (M,), tcp index)."""
    single = np.ndim(q) == 1
    points, wrist, tcp = chain_points(dh, tcp_offset, batch_frames(dh, q), per_link)
    return (points[0] if single else points), wrist, tcp


class MotionPlanner:
    """Plans and checks the executor's trajectories for one robot configuration."""

    def __init__(
        self, cfg: dict, settings: Settings | None = None, kernel: ThrowKernel | None = None
    ):
        self.cfg = cfg
        self.settings = settings or Settings()
        self.kernel = kernel or ThrowKernel(cfg["robot"], cfg["throw"])
        arm = cfg["robot"]["ur5e"]
        self.joint_names = list(arm["joint_names"])
        self.position_limit = np.asarray(arm["position_limit"], dtype=float)
        self.velocity_limit = np.asarray(arm["velocity_limit"], dtype=float)
        # the controller's own check and tolerances (throw.yaml trajectory_limits)
        self.limits = JointLimits.from_config(cfg)
        # The arm's geometry (throw_core.arm_model, the sim's collision model): the radius of each
        # arm point is its link cylinder's, and for the hand (flange to TCP, and the TCP) the half
        # diagonal of the gripper's palm.
        self.arm = ArmModel(cfg["robot"])
        self.point_radius = self.arm.chain_radius(per_link=3)
        # The hand's points (flange to TCP, and the TCP); near the obstacle, the hand is also
        # checked as the flat box it is (ArmModel.hand_spread): its fingers may open along a face
        # nearer than the cylinder of its widest side allows.
        pieces = np.asarray(self.arm.chain_pieces())
        self.hand_points = np.concatenate([np.repeat(pieces == HAND, 3), [True]])
        self.hand_offsets, self.hand_spread_radius = self.arm.hand_spread()
        self.dh = self.kernel.dh
        self.tcp_offset = self.kernel.tcp_offset
        self.ready_shoulder = math.radians(cfg["throw"]["kernel"]["ready_shoulder_deg"])
        self.dt = 1.0 / float(self.settings.rate)
        limit = self.settings.acceleration_limit
        self.acceleration_limit = None if limit is None else np.asarray(limit, dtype=float)
        if self.acceleration_limit is not None and (
            self.acceleration_limit.shape != (len(self.joint_names),)
            or np.any(self.acceleration_limit <= 0)
        ):
            raise ValueError(f"acceleration_limit needs one positive value per joint: {limit}")

    # --- poses ------------------------------------------------------------------------------
    def ready_pose(self, target_xy) -> np.ndarray:
        """The kernel's throwing posture, the arm straight up, its plane turned onto the target."""
        return self.kernel.joint_positions(self.kernel.pan_for_aim(target_xy), self.ready_shoulder)

    def home_pose(self) -> np.ndarray:
        """The ready pose aimed at ``home_aim`` (the arm straight up)."""
        return self.ready_pose(self.settings.home_aim)

    def grasp_solution(self, position, orientation, seed=None) -> np.ndarray:
        """Joint positions putting the TCP at a top-down pose (xyzw). A parallel gripper grasps the
        same with the tool turned half a turn about its axis: the turn nearer the seed's wrist
        wins."""
        position, rot = self._top_down(position, orientation)
        if seed is None:
            seed = np.radians(PICK_SEED_DEG)
            seed[0] += math.atan2(position[1], position[0])
        errors: list[str] = []
        found = self._both_turns(position, rot, seed, errors)
        return min(found, key=lambda q: np.abs(q - seed).sum())

    def grasp_candidates(self, position, orientation, via) -> list[np.ndarray]:
        """Every joint solution of a top-down grasp pose (xyzw) on the two wrist branches
        (PICK_SEED_DEG, PICK_SEED_FLIPPED_DEG), each with the tool turned by 0 and by half a turn
        (a parallel gripper grasps the same either way), each joint of a full turn's range taken
        to the 2 pi equivalent nearest the first pose of ``via``; fastest first: by the summed
        durations of the moves from via[0] to the grasp and from the grasp to each later pose of
        ``via`` (e.g. where the arm is and the ready pose). PlanError "ik" when none reaches."""
        position, rot = self._top_down(position, orientation)
        via = [np.asarray(q, dtype=float) for q in via]
        found, errors = [], []
        branches = (PICK_SEED_DEG, PICK_SEED_FLIPPED_DEG)
        for seed_deg in branches if self.settings.flipped_wrist_grasp else branches[:1]:
            seed = np.radians(seed_deg)
            seed[0] += math.atan2(position[1], position[0])
            try:
                solutions = self._both_turns(position, rot, seed, errors)
            except PlanError:
                continue  # this branch reaches it at neither turn: the other may
            found += [self._nearest_turn(q, via[0]) for q in solutions]
        if not found:
            raise PlanError(
                "ik",
                f"no joint solution reaches the grasp at {np.round(position, 3).tolist()}: "
                f"{'; '.join(errors)}",
            )

        def cost(q):
            legs = [(via[0], q)] + [(q, later) for later in via[1:]]
            return sum(self.profile("cost", a, b).duration for a, b in legs)

        return sorted(found, key=cost)

    @staticmethod
    def _top_down(position, orientation) -> tuple[np.ndarray, np.ndarray]:
        """(position, rotation matrix) of a top-down grasp pose (xyzw); PlanError "bad_input" for
        one that is not finite or not top-down."""
        position = np.asarray(position, dtype=float)
        if not np.all(np.isfinite(position)) or not np.all(np.isfinite(orientation)):
            raise PlanError("bad_input", "the grasp pose is not finite")
        rot = Rotation.from_quat(np.asarray(orientation, dtype=float)).as_matrix()
        if rot[2, 2] > -0.9:
            raise PlanError(
                "bad_input",
                f"the grasp is not top-down (tool z has {rot[2, 2]:+.2f} along base z)",
            )
        return position, rot

    def _both_turns(self, position, rot, seed, errors: list[str]) -> list[np.ndarray]:
        """The IK solutions from ``seed`` of the pose and of it turned half a turn about the tool
        axis (a failure's reason appended to ``errors``); PlanError "ik" when neither reaches."""
        found = []
        for turn in (0.0, math.pi):
            target = np.eye(4)
            target[:3, :3] = rot @ Rotation.from_euler("z", turn).as_matrix()
            target[:3, 3] = position
            try:
                found.append(
                    inverse_kinematics(
                        self.dh, target, seed, self.tcp_offset, limits=self.position_limit
                    )
                )
            except IKError as exc:
                errors.append(str(exc))
        if not found:
            raise PlanError(
                "ik",
                f"no joint solution reaches the grasp at {np.round(position, 3).tolist()}: "
                f"{'; '.join(errors)}",
            )
        return found

    def _nearest_turn(self, q, reference) -> np.ndarray:
        """q with each joint whose range spans a full turn moved by whole turns to the value
        nearest ``reference`` that stays within its position limit (the same pose)."""
        q = np.asarray(q, dtype=float).copy()
        for j in range(len(q)):
            if self.position_limit[j] < 2 * math.pi - 1e-9:
                continue
            values = [q[j] + 2 * math.pi * k for k in (-2, -1, 0, 1, 2)]
            inside = [v for v in values if abs(v) <= self.position_limit[j]]
            q[j] = min(inside, key=lambda v: abs(v - reference[j]))
        return q

    def pick_poses(self, obj: ObjectView, grasp=None) -> tuple[np.ndarray, np.ndarray]:
        """(pre-grasp, grasp) joint positions; the pre-grasp is seeded by the grasp, so both lie on
        the same branch and the descent is a short straight-down move. ``grasp``: that solution of
        the grasp (grasp_candidates) instead of the one nearest PICK_SEED_DEG."""
        if grasp is None:
            grasp = self.grasp_solution(obj.grasp_position, obj.grasp_orientation)
        above = np.asarray(obj.grasp_position, dtype=float) + [
            0.0,
            0.0,
            self.settings.pregrasp_height,
        ]
        pre = self.grasp_solution(above, obj.grasp_orientation, seed=grasp)
        return pre, grasp

    # --- moves ------------------------------------------------------------------------------
    def move(
        self,
        name: str,
        q0,
        q1,
        held: Held | None = None,
        obstacle: Box | None = None,
        low_tcp: bool = False,
        fraction: float | None = None,
        minimum: float | None = None,
        straight: bool = False,
    ) -> Trajectory:
        """A checked move from q0 (where the arm is) to q1 (``profile``, or ``straight_profile``
        when ``straight``), lasting at least ``minimum`` s when given."""
        if straight:
            traj = self.straight_profile(name, q0, q1, fraction, minimum)
        else:
            traj = self.profile(name, q0, q1, fraction, minimum)
        self.check(traj, q0, held=held, obstacle=obstacle, low_tcp=low_tcp)
        return traj

    def profile(
        self, name: str, q0, q1, fraction: float | None = None, minimum: float | None = None
    ) -> Trajectory:
        """The unchecked rest-to-rest move from q0 to q1: time-optimal under the speed and
        acceleration limits (``acceleration_limit`` set), else the quintic at ``fraction``; at
        least ``min_move_duration`` (or ``minimum``, when longer) long."""
        fraction = self.settings.speed_fraction if fraction is None else fraction
        s = self.settings
        shortest = max(s.min_move_duration, minimum or 0.0)
        if self.acceleration_limit is not None:
            return time_optimal_move(
                name,
                q0,
                q1,
                self.velocity_limit,
                self.acceleration_limit,
                fraction,
                shortest,
                self.dt,
                first=s.first_point,
            )
        duration = move_duration(q0, q1, self.velocity_limit, fraction, shortest, self.dt)
        return profile_move(name, q0, q1, duration, self.dt, first=s.first_point)

    def straight_profile(
        self, name: str, q0, q1, fraction: float | None = None, minimum: float | None = None
    ) -> Trajectory:
        """The unchecked rest-to-rest move from q0 to q1 with the TCP on the straight line between
        their poses and the tool turned evenly along it (at most ``STRAIGHT_MAX_TURN``). The
        joint-space move from the pre-grasp to the transit pose 0.34 m over it strays 4 cm
        sideways, toward an obstacle beside the object. Inverse kinematics every
        ``STRAIGHT_STEP`` along the line, each seeded by the one before; a trapezoid of speed
        along it (ramps a quarter of it each), as long as the joint-space move's profile or
        longer until the speeds are under ``fraction`` of the limits and the accelerations under
        ``acceleration_limit``. PlanError "ik" when the line leaves the reach, its solutions
        jump or it turns the tool too far."""
        q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
        start, end = self.tcp_at(q0), self.tcp_at(q1)
        ends = Rotation.from_matrix(np.stack([start[:3, :3], end[:3, :3]]))
        turn = (ends[0].inv() * ends[1]).magnitude()
        if turn > STRAIGHT_MAX_TURN:
            raise PlanError(
                "ik", f"{name}: a straight move turns the tool {math.degrees(turn):.1f} deg"
            )
        # the arm where it stands is a few mrad off the planned pose: turned along the way
        turning = Slerp([0.0, 1.0], ends)
        length = float(np.linalg.norm(end[:3, 3] - start[:3, 3]))
        n = max(2, math.ceil(length / STRAIGHT_STEP) + 1)
        path = [q0]
        for u in np.linspace(0.0, 1.0, n)[1:-1]:
            point = start[:3, 3] + u * (end[:3, 3] - start[:3, 3])
            path.append(self.grasp_solution(point, turning(u).as_quat(), seed=path[-1]))
        path.append(q1)
        path = np.asarray(path)
        if np.max(np.abs(np.diff(path, axis=0))) > STRAIGHT_MAX_JUMP:
            raise PlanError("ik", f"{name}: the straight line's solutions jump")
        spline = CubicSpline(np.linspace(0.0, 1.0, n), path, axis=0)
        fraction = self.settings.speed_fraction if fraction is None else fraction
        duration = self.profile(name, q0, q1, fraction, minimum).duration
        for _ in range(STRAIGHT_STRETCHES):
            times = _sample_times(duration, self.dt, self.settings.first_point)
            u, rate = profile_shape(times, duration, "trapezoid", 0.25)
            traj = Trajectory(name, times, spline(u), spline(u, 1) * rate[:, None], straight=True)
            fast = np.max(np.abs(traj.velocities) / self.velocity_limit) > fraction
            steep = self.acceleration_limit is not None and np.any(
                peak_acceleration(traj) > self.acceleration_limit
            )
            if not fast and not steep:
                return traj
            duration = math.ceil(duration * 1.15 / self.dt) * self.dt
        raise PlanError("limits", f"{name}: no straight move within the limits")

    def plan_pick(
        self, q_now, obj: ObjectView, target_xy, obstacle: Box | None = None
    ) -> PickPlan:
        """Every move of the pick, from where the arm is to the ready pose aimed at the target. A
        move that the obstacle blocks goes through the transit pose instead: straight up over the
        object to ``transit_height``, where the joint-space move to or from it passes above the
        obstacle. The grasp is the fastest of its solutions (grasp_candidates, from where the arm
        is to the ready pose) whose moves pass every check; the first one's refusal when none
        does."""
        ready = self.ready_pose(target_xy)
        first_error = None
        for view in [obj] + self.aligned_grasps(obj, obstacle):
            try:
                grasps = self.grasp_candidates(
                    view.grasp_position, view.grasp_orientation, via=(q_now, ready)
                )
            except PlanError as exc:
                grasps, first_error = [], first_error or exc
            for grasp in grasps:
                try:
                    return self._plan_pick(q_now, view, ready, obstacle, grasp)
                except PlanError as exc:
                    # the first refusal, one by the checks (obstacle, table, limits) before "ik"
                    if first_error is None or (first_error.reason == "ik" and exc.reason != "ik"):
                        first_error = exc
        raise first_error

    def aligned_grasps(self, obj: ObjectView, obstacle: Box | None) -> list[ObjectView]:
        """The object grasped top-down with the fingers opening along the obstacle's faces (its
        two yaws), for a footprint within ``aligned_grasp_tolerance`` of square (the grasp is as
        good at any yaw); none without an obstacle or for an elongated footprint."""
        tolerance = self.settings.aligned_grasp_tolerance
        if obstacle is None or tolerance <= 0:
            return []
        sides = np.asarray(obj.size, dtype=float)[:2]
        if not np.all(sides > 0) or float(np.max(sides) - np.min(sides)) > tolerance:
            return []
        yaw = float(Rotation.from_quat(np.asarray(obstacle.orientation, float)).as_euler("zyx")[0])
        # Rz(a) Rx(pi): the tool's z down, its y (the closing axis) at a - 90 deg: along the
        # obstacle's faces across the throw line (a = the obstacle's yaw) or along it (a + 90)
        down = Rotation.from_euler("x", math.pi)
        return [
            replace(obj, grasp_orientation=(Rotation.from_euler("z", a) * down).as_quat())
            for a in (yaw, yaw + math.pi / 2)
        ]

    def _plan_pick(self, q_now, obj: ObjectView, ready, obstacle: Box | None, grasp) -> PickPlan:
        """plan_pick for one solution of the grasp."""
        pre, grasp = self.pick_poses(obj, grasp)
        at_grasp = self.tcp_at(grasp)
        held = replace(obj.held(), rest=(at_grasp[:3, 3], at_grasp[:3, :3]))
        via = None

        def transit():
            nonlocal via
            if via is None:
                high = np.asarray(obj.grasp_position, dtype=float).copy()
                high[2] = max(
                    self.settings.transit_height, high[2] + self.settings.pregrasp_height
                )
                try:
                    via = self.grasp_solution(high, obj.grasp_orientation, seed=pre)
                except PlanError as exc:
                    if exc.reason != "ik":
                        raise
                    # not on the pre-grasp's branch from there: the solution nearest it in time
                    via = self.grasp_candidates(high, obj.grasp_orientation, via=(pre,))[0]
            return via

        def leg(name, q0, q1, held, to_transit: bool):
            try:
                return [self.move(name, q0, q1, held=held, obstacle=obstacle)]
            except PlanError as exc:
                # the obstacle in the way, or a long object that the swing into the throwing
                # posture would dip into the table: lift it clear first
                if exc.reason != "obstacle" and not (held is not None and exc.reason == "table"):
                    raise
            mid = transit()
            if to_transit:  # approach: over the object first, then straight down to the pre-grasp
                return [
                    self.move(f"{name} (to transit)", q0, mid, held=held, obstacle=obstacle),
                    self.move(
                        f"{name} (down)", mid, q1, held=held, obstacle=obstacle, straight=True
                    ),
                ]
            return [
                self.move(f"{name} (up)", q0, mid, held=held, obstacle=obstacle, straight=True),
                self.move(f"{name} (from transit)", mid, q1, held=held, obstacle=obstacle),
            ]

        approach = leg("approach", q_now, pre, None, True)
        descend = self.move("descend", pre, grasp, obstacle=obstacle, low_tcp=True)
        lift = self.move("lift", grasp, pre, held=held, obstacle=obstacle, low_tcp=True)
        to_ready = leg("to_ready", pre, ready, held, False)
        lift_to_ready = None
        if self.settings.blend_lift and len(to_ready) == 1:
            lift_to_ready = self.lift_and_move(grasp, pre, ready, held=held, obstacle=obstacle)
        return PickPlan(pre, grasp, ready, approach, descend, lift, to_ready, held, lift_to_ready)

    def lift_and_move(
        self,
        q0,
        pre,
        ready,
        held: Held | None = None,
        obstacle: Box | None = None,
        minimum: float | None = None,
    ) -> Trajectory:
        """The lift from the grasp (q0) to the pre-grasp and the move from there to the ready
        pose as ONE rest-to-rest trajectory: the move's profile starts while the lift's still
        runs and the two add up (a joint's speed and acceleration are their sums), at the earliest
        of ``blend_shares`` of the lift at which the whole passes every check (limits, the
        acceleration limit, the table and the obstacle, the TCP and the held object allowed low
        only until the move starts); at share 1 it is the lift then the move, with no stop to
        settle between them. ``minimum``: the whole lasts at least this long (the move to the
        ready pose slower)."""
        s = self.settings
        dt = self.dt

        def timing(a, b, shortest=0.0):
            shortest = max(s.min_move_duration, shortest)
            if self.acceleration_limit is None:
                duration = move_duration(a, b, self.velocity_limit, s.speed_fraction, shortest, dt)
                return duration, "quintic", 0.25
            duration, ramp = time_optimal_timing(
                a,
                b,
                self.velocity_limit,
                self.acceleration_limit,
                s.speed_fraction,
                shortest,
                dt,
            )
            return duration, "trapezoid", ramp

        q0, pre, ready = (np.asarray(v, dtype=float) for v in (q0, pre, ready))
        lift_time, lift_kind, lift_ramp = timing(q0, pre)
        error = None
        for share in s.blend_shares:
            begin = math.ceil(share * lift_time / dt - 1e-9) * dt
            move_time, move_kind, move_ramp = timing(pre, ready, (minimum or 0.0) - begin)
            times = _sample_times(max(lift_time, begin + move_time), dt, s.first_point)
            lift_s, lift_rate = profile_shape(times, lift_time, lift_kind, lift_ramp)
            move_s, move_rate = profile_shape(times - begin, move_time, move_kind, move_ramp)
            traj = Trajectory(
                "lift+to_ready",
                times,
                q0 + np.outer(lift_s, pre - q0) + np.outer(move_s, ready - pre),
                np.outer(lift_rate, pre - q0) + np.outer(move_rate, ready - pre),
                blend_start=float(begin),
            )
            try:
                check_limits(traj, q0, self.limits)
                self.check_acceleration(traj)
                self.check_clearance(traj, held, obstacle, low_until=begin)
            except PlanError as exc:
                error = exc
                continue
            return traj
        raise error

    def windup_and_kernel(
        self,
        q_now,
        params: KernelParams,
        pan: float,
        windup: float,
        held: Held | None = None,
        obstacle: Box | None = None,
    ) -> Trajectory:
        """ONE trajectory: from where the arm is (the ready pose) to the kernel's start posture
        (pan, j_i) in exactly ``windup`` seconds, then the kernel sampled at the planner's rate
        (with velocities), its hold at j_f included. ``kernel_start`` is ``windup``."""
        self.check_params(params, pan)
        k_start, _ = self.kernel.sample(params, pan, 0.0)
        if not math.isfinite(windup) or windup <= self.dt:
            raise PlanError(
                "too_fast", f"{windup:.3f} s left for the wind-up: the decision came too late"
            )
        wind = self.windup(q_now, k_start, windup)
        times, q, qd = self.kernel.trajectory(params, pan, self.dt)
        traj = Trajectory(
            "wind-up+kernel",
            np.concatenate([wind.times, windup + times[1:]]),
            np.vstack([wind.positions, q[1:]]),
            np.vstack([wind.velocities, qd[1:]]),
            kernel_start=float(windup),
        )
        self.check(traj, q_now, held=held, obstacle=obstacle)
        return traj

    def turned_throw(
        self,
        throw: Trajectory,
        pan: float,
        target: float,
        window: tuple[float, float],
        joined_at: float,
        q_now,
        qd_now,
        held: Held | None = None,
        obstacle: Box | None = None,
    ) -> Trajectory:
        """The rest of ``throw`` (its samples after ``joined_at`` s) with the pan turned from
        ``pan`` to ``target`` over ``window`` (s after the kernel's start; throw_core.kernel
        SwingCorrection), to replace it while it plays: checked from the arm's state when it
        is joined (position, velocity), table and obstacle as the throw was."""
        k0 = throw.kernel_start
        if k0 is None:
            raise ValueError("turned_throw: the trajectory has no kernel")
        ahead = throw.times > joined_at
        times = throw.times[ahead]
        q, qd = throw.positions[ahead].copy(), throw.velocities[ahead].copy()
        turning = times - k0 >= window[0]
        q[turning, PAN], qd[turning, PAN] = SwingCorrection.pan_at(
            pan, target, window, times[turning] - k0
        )
        turned = Trajectory("swing correction", times, q, qd, kernel_start=k0)
        check_limits(turned, q_now, self.limits, joined_at, qd_now)
        self.check_clearance(turned, held, obstacle)
        return turned

    def shortest_windup(self, q_from, params: KernelParams, pan: float) -> float:
        """The shortest duration ``windup`` can be given from ``q_from`` to the kernel's start
        posture (pan, j_i): its trapezoid of speed (ramps of at least ``min_windup_ramp``, the
        widest joint at most ``windup_speed_fraction`` of its speed limit) within every joint's
        acceleration limit (without one: the cubic within the speed); a little over it, so
        that the sampled profile passes the checks."""
        k_start, _ = self.kernel.sample(params, pan, 0.0)
        delta = np.abs(np.asarray(k_start, dtype=float) - np.asarray(q_from, dtype=float))
        allowed = self.settings.windup_speed_fraction * self.velocity_limit
        widest = float(np.max(delta / allowed))  # s at the allowed speed throughout
        if widest <= 0.0:  # already there (a refined decision at its own start pose)
            return 2 * self.dt
        if self.acceleration_limit is None:
            return max(CUBIC_PEAK * widest * (1 + SHORTEST_WINDUP_MARGIN), 2 * self.dt)

        def fits(duration: float) -> bool:  # windup()'s own rule: ramp = 1 - mean speed share
            ramp = min(1.0 - widest / duration, 0.5)
            if ramp < self.settings.min_windup_ramp:
                return False
            peak = delta / (ramp * (1 - ramp) * duration**2)
            return bool(np.all(peak <= self.acceleration_limit))

        ramp_time = float(np.max(np.sqrt(delta / self.acceleration_limit)))
        low, high = widest, 2 * widest + 2 * ramp_time  # high: a triangle within both limits
        for _ in range(40):  # bisection: fits() is monotone in the duration
            middle = 0.5 * (low + high)
            low, high = (low, middle) if fits(middle) else (middle, high)
        return max(high * (1 + SHORTEST_WINDUP_MARGIN), 2 * self.dt)

    def windup_reach(self, joint: int, duration: float) -> float:
        """How far (rad) ``joint`` alone may move in a wind-up of ``duration`` s that ``windup``
        accepts (its speed share, ramp and acceleration rules, which read the distance, not
        where the arm is): what a refining decision's correction can absorb (PlanThrow
        start_reach). 0 when ``duration`` leaves no wind-up at all."""
        if not math.isfinite(duration) or duration <= 2 * self.dt:
            return 0.0
        q_from = self.home_pose()

        def fits(delta: float) -> bool:
            q_to = q_from.copy()
            q_to[joint] += delta
            try:
                self.windup(q_from, q_to, duration)
            except PlanError:
                return False
            return True

        # within the allowed speed over the whole duration: no wider move fits
        low, high = 0.0, float(self.settings.windup_speed_fraction * self.velocity_limit[joint])
        high *= duration
        for _ in range(30):  # bisection: fits() is monotone in the distance
            middle = 0.5 * (low + high)
            low, high = (middle, high) if fits(middle) else (low, middle)
        return low

    def windup(self, q_from, q_to, duration: float) -> Trajectory:
        """The wind-up in exactly ``duration`` seconds: a trapezoid of speed whose ramps are as
        long as ``windup_speed_fraction`` of the speed limit allows (the gentlest acceleration that
        fits; a cubic when even that fits). Refused when the ramps would be shorter than
        ``min_windup_ramp`` of the duration: the lead time is too short for this wind-up."""
        delta = np.abs(np.asarray(q_to, dtype=float) - np.asarray(q_from, dtype=float))
        allowed = self.settings.windup_speed_fraction * self.velocity_limit
        # the widest joint's mean speed / its allowed peak
        mean = float(np.max(delta / allowed)) / duration
        if mean * CUBIC_PEAK <= 1.0 and self.acceleration_limit is None:
            return profile_move(
                "wind-up",
                q_from,
                q_to,
                duration,
                self.dt,
                kind="cubic",
                first=self.settings.first_point,
            )
        ramp = 1.0 - mean  # peak = mean / (1 - ramp) = allowed
        if ramp < self.settings.min_windup_ramp:
            j = int(np.argmax(delta / allowed))
            raise PlanError(
                "too_fast",
                f"the wind-up ({math.degrees(delta[j]):.0f} deg of joint {j}) in "
                f"{duration:.3f} s needs more than {self.settings.windup_speed_fraction:.0%} "
                "of the speed limit: lead time too short (or the decision came too late)",
            )
        # With an acceleration limit the triangle (ramp 0.5: 4 x distance / duration^2) is the
        # gentlest acceleration, gentler than the cubic's 6 x; else the longest ramps that fit.
        wind = profile_move(
            "wind-up",
            q_from,
            q_to,
            duration,
            self.dt,
            kind="trapezoid",
            ramp=min(ramp, 0.5),
            first=self.settings.first_point,
        )
        try:
            self.check_acceleration(wind)
        except PlanError as exc:
            raise PlanError(
                "too_fast",
                f"{exc} in {duration:.3f} s: lead time too short (or the decision came too late)",
            ) from None
        return wind

    def check_params(self, params: KernelParams, pan: float):
        """Throw parameters the kernel can run: finite, j_i and j_f inside the kernel's ranges,
        0 < t_r < tau, and tau no shorter than the shoulder's speed limit allows; raises PlanError
        "bad_input" or "limits"."""
        k = self.kernel
        values = (params.j_i, params.j_f, params.tau, params.t_r, pan)
        if not all(math.isfinite(v) for v in values):
            raise PlanError("bad_input", "a throw parameter is not finite")
        if not (
            k.j_i_range[0] - 1e-6 <= params.j_i <= k.j_i_range[1] + 1e-6
            and k.j_f_range[0] - 1e-6 <= params.j_f <= k.j_f_range[1] + 1e-6
        ):
            raise PlanError(
                "bad_input",
                f"j_i {math.degrees(params.j_i):.1f} / j_f {math.degrees(params.j_f):.1f} deg "
                "outside the kernel's ranges",
            )
        if not 0.0 < params.t_r < params.tau:
            raise PlanError(
                "bad_input",
                f"t_r {params.t_r:.3f} s must lie inside the kernel (tau {params.tau:.3f} s)",
            )
        shortest = k.min_tau(params.j_i, params.j_f)
        if params.tau < shortest * (1 - 1e-6):
            raise PlanError(
                "limits",
                f"tau {params.tau:.3f} s is shorter than the {shortest:.3f} s the shoulder's "
                "speed limit allows",
            )

    # --- checks -----------------------------------------------------------------------------
    def check(
        self,
        traj: Trajectory,
        q_start,
        held: Held | None = None,
        obstacle: Box | None = None,
        low_tcp: bool = False,
    ):
        """Limits (with the acceleration limit, when set: every move of the executor's own but
        the kernel), table and obstacle; raises PlanError with the reason."""
        check_limits(traj, q_start, self.limits)
        if traj.kernel_start is None:
            self.check_acceleration(traj)
        self.check_clearance(traj, held, obstacle, low_tcp)

    def check_acceleration(self, traj: Trajectory) -> None:
        """Every joint's acceleration between samples within ``acceleration_limit`` (rounding
        aside); PlanError "limits" naming the joint. No limit set: nothing is checked."""
        if self.acceleration_limit is None:
            return
        peak = peak_acceleration(traj)
        over = peak > self.acceleration_limit * (1 + 1e-6)
        if np.any(over):
            j = int(np.argmax(peak / self.acceleration_limit))
            raise PlanError(
                "limits",
                f"{traj.name}: {self.joint_names[j]} accelerates at {peak[j]:.2f} rad/s^2, over "
                f"the limit {self.acceleration_limit[j]:.2f}",
            )

    def check_clearance(
        self,
        traj: Trajectory,
        held: Held | None = None,
        obstacle: Box | None = None,
        low_tcp: bool = False,
        low_until: float | None = None,
    ):
        """Table and obstacle: every wrist point and the TCP (not with ``low_tcp``, or at the
        samples up to ``low_until`` s) at least ``table_clearance`` above the table, the held
        object too (idem), and the arm's points (their link radii) and the held object
        ``obstacle_margin`` clear of the obstacle; raises PlanError "table" or "obstacle" at the
        first sample that fails."""
        clearance = self.settings.table_clearance
        margin = self.settings.obstacle_margin
        frames = batch_frames(self.dh, traj.positions)
        points, wrist, tcp = chain_points(self.dh, self.tcp_offset, frames)  # (N, M, 3)
        z = points[:, :, 2]
        low = wrist[None, :] & (z < clearance)
        # the samples where the TCP may be low: the descent to and the lift from the grasp itself
        exempt = np.full(len(traj.times), bool(low_tcp))
        if low_until is not None:
            exempt |= traj.times <= low_until + 1e-9
        low[exempt, tcp] = False
        if np.any(low):
            i = int(np.argmax(low.any(axis=1)))
            raise PlanError(
                "table",
                f"{traj.name}: a wrist point would be {z[i][low[i]].min():.3f} m above the "
                f"table at {traj.times[i]:.2f} s (minimum {clearance} m)",
            )
        held_points = None
        if held is not None:
            held_points = held.points(points[:, tcp], frames[:, -1, :3, 2])  # (N, K, 3)
            bottom = held.lowest(points[:, tcp], frames[:, -1, :3, :3])
            under = (bottom < clearance) & ~exempt
            if np.any(under):
                i = int(np.argmax(under))
                raise PlanError(
                    "table",
                    f"{traj.name}: the held object would come {bottom[i]:.3f} m above the "
                    f"table at {traj.times[i]:.2f} s (minimum {clearance} m)",
                )
        if obstacle is not None:
            distance = obstacle.distance(points.reshape(-1, 3)).reshape(z.shape)
            near_point = distance < self.point_radius[None, :] + margin
            hand = self.hand_points
            if np.any(near_point[:, hand]):
                # the hand's cylinder is near: near only if its flat box is too (both cover it)
                across = frames[:, -1, :3, 1]  # (N, 3): the flange's y, the closing axis
                spread = (
                    points[:, hand][:, :, None, :]
                    + self.hand_offsets[None, None, :, None] * across[:, None, None, :]
                )
                box_distance = (
                    obstacle.distance(spread.reshape(-1, 3)).reshape(spread.shape[:3]).min(axis=2)
                )
                near_point[:, hand] &= box_distance < self.hand_spread_radius + margin
            near = near_point.any(axis=1)
            closest = distance.min(axis=1)
            if held is not None:
                held_distance, held_clear, required = self._held_clearance(
                    held, held_points, points[:, tcp], frames[:, -1, :3, :3], obstacle, margin
                )
                near |= held_clear < required
                closest = np.minimum(closest, held_distance)
            if np.any(near):
                i = int(np.argmax(near))
                raise PlanError(
                    "obstacle",
                    f"{traj.name}: the arm or the object in the hand would come within "
                    f"{closest[i]:.3f} m of the obstacle at {traj.times[i]:.2f} s",
                )

    def _held_clearance(
        self, held: Held, axis_points, tcp, rotation, obstacle: Box, margin: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per sample: the held object's distance from the obstacle, a lower bound of its
        clearance, and the clearance it needs (``margin``, or less where it rises from where it
        lay). Without its box: its capsule's. With it: the perceived box, not the capsule around
        it (a long or flat object held beside the obstacle reaches its half diagonal only at its
        corners). A held object is checked on every sample of every move, the kernel's too, so
        the box and where it lay are computed only at the samples that may come within the
        margin: each of the box's points lies within ``reach`` of an axis point."""
        distance = (
            obstacle.distance(axis_points.reshape(-1, 3))
            .reshape(axis_points.shape[:2])
            .min(axis=1)
        )
        required = np.full(len(distance), margin)
        if not held.boxed:
            return distance, distance - held.radius, required
        step = (held.above + held.below) / (axis_points.shape[1] - 1)
        distance = distance - math.hypot(held.half_x, held.half_y, step / 2)
        clear = distance.copy()
        near = clear < margin  # elsewhere even the bound clears the margin
        if not np.any(near):
            return distance, clear, required
        exact = self._box_distance(held, tcp[near], rotation[near], obstacle)
        # two lower bounds of the clearance: the axis points' and the box's points'
        clear[near] = np.maximum(clear[near], exact - HELD_GRID / math.sqrt(2))
        distance[near] = exact
        if held.rest is not None:
            # raised straight up from where it lay it comes no nearer a box standing on the
            # table: there it needs no more room than it had lying
            tcp0, rotation0 = (np.asarray(v, dtype=float)[None] for v in held.rest)
            lying = self._box_distance(held, tcp0, rotation0, obstacle)[0]
            lying -= HELD_GRID / math.sqrt(2)
            moved = np.linalg.norm(
                held.footprint(tcp[near], rotation[near]) - held.footprint(tcp0, rotation0),
                axis=2,
            ).max(axis=1)
            column = np.flatnonzero(near)[moved <= HELD_COLUMN_TOLERANCE]
            required[column] = np.minimum(margin, lying - HELD_COLUMN_TOLERANCE)
        return distance, clear, required

    @staticmethod
    def _box_distance(held: Held, tcp: np.ndarray, rotation: np.ndarray, obstacle: Box):
        """(N,) the least distance from the obstacle of the held box's surface points."""
        surface = held.surface(tcp, rotation, HELD_GRID)
        distance = obstacle.distance(surface.reshape(-1, 3))
        return distance.reshape(surface.shape[:2]).min(axis=1)

    def tcp_at(self, q) -> np.ndarray:
        """The TCP pose (4x4, base_link) at joint positions q (forward kinematics)."""
        return tool_pose(self.dh, q, self.tcp_offset)
