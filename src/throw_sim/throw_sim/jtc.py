"""The goal rules of ros2_controllers' joint_trajectory_controller, Jazzy (ROS-free).

sim_node's ``/scaled_joint_trajectory_controller/follow_joint_trajectory`` action follows these
so that a client written against it meets the same answers on a real UR5e:

- ``check_goal``: what the controller's goal callback refuses (goal response REJECT; the real
  controller only logs why). Its checks, in its order: all six joints named (no partial goals,
  ``allow_partial_joints_goal: false`` in ur_controllers.yaml), known names, points present, a
  last point at rest (``allow_nonzero_velocity_at_trajectory_end: false``), a non-zero
  header stamp whose trajectory has not already ended, strictly increasing times, and per-point
  field sizes. The simulator adds what the real controller leaves to the robot (which stops
  with a fault): finite numbers and the UR5e's limits (``throw_core.limits``, the one check the
  topic interface and the executor use). Each refusal carries the FollowJointTrajectory code a
  client would have got from ROS 1's controller (INVALID_JOINTS, OLD_HEADER_TIMESTAMP,
  INVALID_GOAL), which sim_node logs and counts on /diagnostics.
- ``resolve_tolerances``: the goal's path / goal tolerances and goal_time_tolerance over the
  defaults (0 = keep the default, -1 = no limit, other negatives = use the defaults).
- ``GoalMonitor``: per controller cycle, PATH_TOLERANCE_VIOLATED while moving, then after the
  last point SUCCESSFUL within the goal tolerances (position, and velocity under the stopped
  velocity tolerance), GOAL_TOLERANCE_VIOLATED once goal_time_tolerance is exceeded (0 = wait
  as long as it takes, as the controller does).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from throw_core.reasons import Failure

# control_msgs/action/FollowJointTrajectory result codes
SUCCESSFUL = 0
INVALID_GOAL = -1
INVALID_JOINTS = -2
OLD_HEADER_TIMESTAMP = -3
PATH_TOLERANCE_VIOLATED = -4
GOAL_TOLERANCE_VIOLATED = -5
CODE_NAMES = {
    SUCCESSFUL: "SUCCESSFUL",
    INVALID_GOAL: "INVALID_GOAL",
    INVALID_JOINTS: "INVALID_JOINTS",
    OLD_HEADER_TIMESTAMP: "OLD_HEADER_TIMESTAMP",
    PATH_TOLERANCE_VIOLATED: "PATH_TOLERANCE_VIOLATED",
    GOAL_TOLERANCE_VIOLATED: "GOAL_TOLERANCE_VIOLATED",
}
ERASE = -1.0  # a tolerance of -1: "erased", no limit even where a default exists


@dataclass
class GoalPoint:
    """One trajectory point as the goal gave it (empty lists where a field was empty)."""

    time: float
    positions: list[float]
    velocities: list[float] = field(default_factory=list)
    accelerations: list[float] = field(default_factory=list)
    effort: list[float] = field(default_factory=list)


class GoalRefused(ValueError):
    """A goal the controller refuses; ``code`` is a FollowJointTrajectory result code."""

    def __init__(self, code: int, message: str):
        super().__init__(message)
        self.code = code

    def __str__(self) -> str:
        return f"{CODE_NAMES[self.code]}: {super().__str__()}"


def check_goal(
    joint_names: Sequence[str],
    points: Sequence[GoalPoint],
    stamp: float,
    now: float,
    controller_joints: Sequence[str],
) -> None:
    """Raise GoalRefused for what joint_trajectory_controller's goal callback rejects.

    ``stamp``: the trajectory's header stamp (s of sim time, 0 = start on arrival); ``now``:
    sim time. The limits check (``limits_check``) comes after this one."""
    names = list(joint_names)
    joints = list(controller_joints)
    if len(names) != len(joints):
        raise GoalRefused(
            INVALID_JOINTS,
            "Joints on incoming trajectory don't match the "
            f"controller joints: got {names}, expected all of {joints}",
        )
    if not names:
        raise GoalRefused(INVALID_JOINTS, "Empty joint names on incoming trajectory.")
    if not points:
        raise GoalRefused(INVALID_GOAL, "Empty trajectory received.")
    for name in names:
        if name not in joints:
            raise GoalRefused(
                INVALID_JOINTS, f"Incoming joint {name} doesn't match the controller's joints."
            )
    if len(set(names)) != len(names):
        # the real controller maps a repeated name twice (undefined); refused here
        raise GoalRefused(INVALID_JOINTS, f"joint names repeat: {names}")
    for name, v in zip(names, points[-1].velocities):
        if abs(v) > np.finfo(np.float32).eps:
            raise GoalRefused(
                INVALID_GOAL,
                f"Velocity of last trajectory point of joint {name} is not zero: {v:.15f}",
            )
    if stamp != 0.0 and stamp + points[-1].time < now:
        raise GoalRefused(
            OLD_HEADER_TIMESTAMP,
            f"Received trajectory with non-zero start time ({stamp:.6f}) that "
            f"ends in the past ({stamp + points[-1].time:.6f}); now {now:.6f}",
        )
    for i, p in enumerate(points):
        if i > 0 and p.time <= points[i - 1].time:
            raise GoalRefused(
                INVALID_GOAL,
                f"Time between points {i - 1} and {i} is not "
                f"strictly increasing, it is {points[i - 1].time:.6f} and "
                f"{p.time:.6f} respectively",
            )
        for what, values, may_be_empty in (
            ("positions", p.positions, False),
            ("velocities", p.velocities, True),
            ("accelerations", p.accelerations, True),
        ):
            if not (may_be_empty and not values) and len(values) != len(names):
                raise GoalRefused(
                    INVALID_GOAL,
                    f"Mismatch between joint_names ({len(names)}) "
                    f"and {what} ({len(values)}) at point #{i}.",
                )
        if p.effort:
            raise GoalRefused(
                INVALID_GOAL,
                "Trajectories with effort fields are only supported "
                "for controllers using the 'effort' command interface.",
            )


def limits_check(
    follower,
    joint_names: Sequence[str],
    points: Sequence[GoalPoint],
    q_now,
    joined_at: float = 0.0,
    qd_now=None,
) -> list:
    """The UR5e's limits (``throw_core.limits`` through the sim's TrajectoryFollower): the
    checked points in the arm's joint order, or GoalRefused(INVALID_GOAL) with the reason.
    ``joined_at``, ``qd_now``: a goal stamped in the past is joined that many s after its
    start, the arm moving at ``qd_now`` (``join``)."""
    for i, p in enumerate(points):
        values = list(p.positions) + list(p.velocities)
        if not all(math.isfinite(v) for v in values) or not math.isfinite(p.time):
            raise GoalRefused(
                INVALID_GOAL,
                f"point {i}: positions, velocities and time_from_start must be finite numbers",
            )
    from .sim_runner import CommandError  # the follower's refusal (import here: no cycle)

    try:
        return follower.validate(
            joint_names,
            [(p.time, p.positions, p.velocities or None) for p in points],
            q_now,
            joined_at,
            qd_now,
        )
    except (CommandError, Failure) as exc:
        raise GoalRefused(INVALID_GOAL, f"beyond the UR5e's limits: {exc}") from None


@dataclass
class Tolerances:
    """Per joint (controller order): path and goal position tolerance (rad, 0 = unchecked),
    goal velocity tolerance (rad/s, 0 = unchecked), and the goal time tolerance (s, 0 = wait)."""

    path: np.ndarray
    goal: np.ndarray
    goal_velocity: np.ndarray
    goal_time: float


def join(stamp: float, now: float) -> float | None:
    """When a goal stamped ``stamp`` is joined after its start: None for a stamp of zero or one
    ahead (it starts then, from the arm at rest), else ``now``, the trajectory sampled from its
    stamp (joint_trajectory_controller: points already past are not replayed, and the arm goes
    from where it is, as fast as it moves, to the first one ahead: a trajectory replacement)."""
    return now if 0.0 < stamp <= now else None


def _resolve(default: float, value: float) -> float:
    if value > 0.0:
        return value
    if abs(value - ERASE) < np.finfo(np.float32).eps:
        return 0.0
    if value < 0.0:
        raise ValueError(f"illegal tolerance {value}")
    return default


def resolve_tolerances(
    defaults: Tolerances, joints: Sequence[str], path_tolerance, goal_tolerance, goal_time: float
) -> tuple[Tolerances, str | None]:
    """The goal's tolerances over ``defaults``; ``path_tolerance``/``goal_tolerance``: sequences
    of (name, position, velocity). A bad one (unknown joint, illegal value) makes all fall back
    to the defaults, as the controller does; the second value then says why (for the log)."""
    joints = list(joints)
    out = Tolerances(
        defaults.path.copy(),
        defaults.goal.copy(),
        defaults.goal_velocity.copy(),
        defaults.goal_time,
    )
    try:
        out.goal_time = _resolve(defaults.goal_time, goal_time)
        for entries, position, velocity in (
            (path_tolerance, out.path, None),
            (goal_tolerance, out.goal, out.goal_velocity),
        ):
            for name, pos, vel in entries:
                if name not in joints:
                    raise ValueError(f"joint '{name}' of a tolerance does not exist")
                i = joints.index(name)
                position[i] = _resolve(position[i], pos)
                if velocity is not None:
                    velocity[i] = _resolve(velocity[i], vel)
    except ValueError as exc:
        return defaults, f"{exc}: using the default tolerances"
    return out, None


class GoalMonitor:
    """Watches one accepted goal through the controller's cycles (``update``)."""

    def __init__(self, tolerances: Tolerances, end_time: float):
        """``end_time``: the trajectory clock's time of the last point (s from its start)."""
        self.tol = tolerances
        self.end_time = end_time
        self.first = True

    def update(self, traj_time: float, finished: bool, error, velocity) -> tuple[int, str] | None:
        """(code, message) once the goal is over, else None. ``error``: desired - actual
        positions; ``velocity``: actual velocities (controller order); ``finished``: the
        trajectory clock passed the last point."""
        err = np.abs(np.asarray(error, dtype=float))
        if not finished or self.first:  # the first cycle is checked even past the last point
            self.first = False
            if np.any((self.tol.path > 0) & (err > self.tol.path)):
                return PATH_TOLERANCE_VIOLATED, "Aborted due to path tolerance violation"
            if not finished:
                return None
        vel = np.abs(np.asarray(velocity, dtype=float))
        outside = np.any((self.tol.goal > 0) & (err > self.tol.goal)) or np.any(
            (self.tol.goal_velocity > 0) & (vel > self.tol.goal_velocity)
        )
        if not outside:
            return SUCCESSFUL, "Goal successfully reached!"
        late = traj_time - self.end_time
        if self.tol.goal_time != 0.0 and late > self.tol.goal_time:
            return (
                GOAL_TOLERANCE_VIOLATED,
                f"Aborted due to goal_time_tolerance exceeding by {late:.6f} seconds",
            )
        return None
