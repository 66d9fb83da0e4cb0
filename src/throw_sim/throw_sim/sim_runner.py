"""The throwing world on a free-running clock: what the sim node adapts to ROS (ROS-free).

The env plays a whole throw in one call; here time advances one physics step at a time while
commands arrive: joint trajectories (followed like a joint trajectory controller, refused when
they break the UR5e's limits), gripper commands (applied after the gripper's latency; closing on
an object between the pads grasps it), and episodes. Each release of the object starts a
FlightWatch; its outcome is ground truth, for evaluation only.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from throw_core import reasons
from throw_core.config import (
    load_randomization,
    randomized_object,
    resolve_object_set,
    unknown_object_message,
)
from throw_core.limits import JointLimits, check_trajectory, hermite_position, hermite_velocity
from throw_core.objects import object_extent
from throw_core.reasons import Failure

from .env import sample_episode
from .world import EpisodeSpec, FlightWatch, Outcome, ThrowWorld

# How a sim node's moving basket moves (start_episode's basket_motion): the motion models of
# throw_core.basket_motion, the straight one set off at once (straight) or on /sim/move_basket
# (on_trigger).
SIM_BASKET_MOTIONS = ("back_and_forth", "hand", "straight", "on_trigger")


class CommandError(ValueError):
    """A command the simulated robot refuses (it does not move); ``reason`` is a
    throw_core.reasons code."""

    def __init__(self, message: str, reason: str = "bad_input"):
        super().__init__(message)
        self.reason = reasons.check(reason)


@dataclass
class TrajectoryPoint:
    """One point of a checked joint trajectory, in the arm's joint order."""

    time: float  # s from the trajectory's start
    positions: np.ndarray  # (6,) rad
    velocities: np.ndarray | None  # (6,) rad/s, or None: straight lines between points


def _hermite(t, t0, t1, q0, q1, v0, v1):
    """Cubic Hermite position and velocity on [t0, t1] (throw_core.limits' curve)."""
    h = t1 - t0
    s = (t - t0) / h
    return hermite_position(s, h, q0, q1, v0, v1), hermite_velocity(s, h, q0, q1, v0, v1)


class TrajectoryFollower:
    """Validates (``throw_core.limits``) and samples joint trajectories for the six arm joints."""

    def __init__(self, joint_names, position_limit, velocity_limit, tolerances: dict):
        """``tolerances``: config/throw.yaml ``trajectory_limits`` (the executor checks with the
        same)."""
        self.joint_names = list(joint_names)
        self.limits = JointLimits.from_arrays(
            joint_names, position_limit, velocity_limit, tolerances
        )
        self.position_limit = self.limits.position
        self.velocity_limit = self.limits.velocity
        self.segments: list[tuple] = []
        self.end_time = -math.inf
        self.start_time = -math.inf
        self.hold = None
        # Speed scaling (the UR's speed slider, as ur_controllers' scaled trajectory controller
        # applies it): the trajectory's clock runs at ``scale`` times sim time once it started;
        # ``lag`` is how far it fell behind. At 1.0 lag stays exactly 0: the same setpoints.
        self.scale = 1.0
        self.lag = 0.0
        self.still_before_start = False
        # a replacement joined ahead of the physics: the segments it replaced, played until then
        self.before: list[tuple] = []
        self.before_hold, self.before_until = None, None
        self.generation = 0  # counts starts and stops: an action goal sees it was replaced

    def validate(
        self, joint_names, points, q_now, joined_at: float = 0.0, qd_now=None
    ) -> list[TrajectoryPoint]:
        """Reorder to the arm's joint order and check limits; raises CommandError with the
        reason. ``joined_at``, ``qd_now``: a trajectory that replaces the one being played is
        checked from the arm's state that many s after its start (``start``'s ``joined``)."""
        names = list(joint_names)
        if sorted(names) != sorted(self.joint_names) or len(set(names)) != len(names):
            raise CommandError(
                f"joint_names must be the six arm joints {self.joint_names}, got {names}",
                reason="bad_input",
            )
        order = [names.index(n) for n in self.joint_names]

        def ordered(values):
            if values is None:
                return None
            try:
                row = np.asarray(values, dtype=float)
            except (TypeError, ValueError):
                raise CommandError(
                    "a position or velocity is not a number", reason="bad_input"
                ) from None
            if row.shape == (0,):
                return None  # an empty velocities field: none given
            return row[order] if row.shape == (6,) else row  # a wrong shape: refused below

        times = [t for t, _, _ in points]
        positions = [ordered(p) for _, p, _ in points]
        velocities = [ordered(v) for _, _, v in points]
        try:
            check_trajectory(
                self.limits,
                times,
                positions,
                velocities,
                q_now,
                name="trajectory",
                joined_at=joined_at,
                qd_start=qd_now,
            )
        except Failure as failure:
            raise CommandError(failure.message, reason=failure.reason) from None
        return [TrajectoryPoint(float(t), q, qd) for t, q, qd in zip(times, positions, velocities)]

    def _segments(self, points, q_now, qd_now, t0, joined=None):
        prev_t = t0 if joined is None else joined
        segments, prev_q, prev_v = [], q_now, qd_now
        for p in points:
            t = t0 + p.time
            v = p.velocities
            if t > prev_t:
                segments.append((prev_t, t, prev_q, p.positions, prev_v, v))
            prev_t, prev_q, prev_v = t, p.positions, (v if v is not None else None)
        return segments

    def start(
        self, points, t0: float, q_now, still_before_start: bool = False, joined=None, qd_now=None
    ):
        """Play ``points`` from sim time ``t0`` (from where the arm is, at rest).

        ``still_before_start``: command zero velocity until ``t0`` (the action's rule). Without
        it (the topic, kept as it was so that its episodes stay the same) a straight first
        segment feeds its slope forward before ``t0``, so the arm creeps ahead of a future start.
        ``joined`` (sim s, after ``t0``): a trajectory replacing the one being played, joined
        then with the arm at ``q_now`` moving at ``qd_now``; its first segment runs from there
        to its first point (joint_trajectory_controller's point before the trajectory).
        """
        self.still_before_start = still_before_start
        v0 = np.zeros(6) if qd_now is None else np.asarray(qd_now, dtype=float)
        # A replacement is joined at its arrival on the pace line, which the physics may lag
        # (sim_node arrival_time: by up to a chunk, more under load): until then the arm goes
        # on with the trajectory it replaces, as a controller running in real time would have.
        # (Holding it there instead stopped a 3 rad/s swing: PATH_TOLERANCE_VIOLATED.)
        self.before = list(self.segments) if joined is not None else []
        self.before_hold, self.before_until = self.hold, joined
        self.segments = self._segments(points, np.asarray(q_now, dtype=float), v0, t0, joined)
        self.start_time = t0
        self.end_time = t0 + points[-1].time
        self.hold = points[-1].positions
        self.lag = 0.0
        self.generation += 1

    def stop(self, q_now):
        """Hold where the arm is now (a protective stop, or a cancelled goal)."""
        self.segments, self.end_time, self.hold = [], -math.inf, np.asarray(q_now, dtype=float)
        self.before, self.before_until = [], None
        self.lag = 0.0
        self.generation += 1

    def advance(self, t: float, dt: float):
        """Let the trajectory clock fall behind sim time by the speed scaling over the step
        ending at ``t`` (nothing at full speed, nor before the trajectory's start)."""
        if self.scale != 1.0 and self.segments and t - self.lag > self.start_time:
            self.lag += (1.0 - self.scale) * dt

    def trajectory_time(self, t: float) -> float:
        """The trajectory's clock at sim time ``t`` (s since its start, speed-scaled)."""
        return t - self.lag - self.start_time

    def finished(self, t: float) -> bool:
        """True once the trajectory's clock passed its last point."""
        return t - self.lag >= self.end_time

    def setpoint(self, t: float):
        """Desired positions and velocities at sim time ``t``."""
        q, qd = self._sample(t - self.lag)
        return q, (qd if self.scale == 1.0 else qd * self.scale)

    def peek(self, t: float):
        """``setpoint`` at ``t`` without moving on (where a replacement joins)."""
        saved = self.segments, self.before, self.before_until
        self.segments, self.before = list(self.segments), list(self.before)
        try:
            return self.setpoint(t)
        finally:
            self.segments, self.before, self.before_until = saved

    def _sample(self, t: float):
        if self.before_until is not None:
            if t < self.before_until:  # before a replacement's join: the one it replaced
                return self._sample_of(self.before, self.before_hold, t, False)
            self.before, self.before_until = [], None
        return self._sample_of(self.segments, self.hold, t, self.still_before_start)

    @staticmethod
    def _sample_of(segments: list, hold, t: float, still_before_start: bool):
        while segments and t > segments[0][1]:
            segments.pop(0)
        if not segments:
            return hold, np.zeros(6)
        t0, t1, q0, q1, v0, v1 = segments[0]
        if t < t0 and still_before_start:
            return q0, np.zeros(6)
        t = max(t, t0)
        if v0 is None or v1 is None:
            s = (t - t0) / (t1 - t0)
            return q0 + s * (q1 - q0), (q1 - q0) / (t1 - t0)
        return _hermite(t, t0, t1, q0, q1, v0, v1)

    @property
    def active(self) -> bool:
        """True while trajectory segments remain to be followed."""
        return bool(self.segments)


def _round(values, digits: int = 6) -> list[float]:
    return [round(float(v), digits) for v in values]


class HeldRecord:
    """For evaluation only (ground truth): how the object sat in the hand from the grasp to the
    release. The object's centre-of-mass pose in the TCP frame when the pads closed on it, the
    most it moved in that frame while held (the fixed grasp constraint's give), the arm's joint
    states and the pose in the hand over the last ``HISTORY`` s before the release (every
    second physics step), and at the release the object's and the TCP's velocities."""

    HISTORY = 2.5  # s of the held object's history kept before the release
    EVERY = 2  # physics steps between history samples

    def __init__(self, runner: "SimRunner"):
        w = runner.world
        self.grasp_time = runner.time
        self.grasp_pos, self.grasp_orn = self.in_tcp(w)
        placed = runner.placed_pose
        pos, orn = w.pb.getBasePositionAndOrientation(w.object_id)
        q, qd = runner.arm_state()
        desired = runner.desired[0]
        self.grasp = {
            "time": self.grasp_time,
            "in_tcp": _round(self.grasp_pos) + _round(self.grasp_orn),
            # how far the pads pushed the object on the table before both touched it
            "pushed_m": None
            if placed is None
            else float(np.linalg.norm(np.subtract(pos, placed[0]))),
            "tilt_deg": _tilt_deg(orn),
            "object_speed": float(np.linalg.norm(w.pb.getBaseVelocity(w.object_id)[0])),
            # the arm behind its setpoint when the pads closed (rad, largest joint)
            "tracking_error": None
            if desired is None
            else float(np.max(np.abs(np.asarray(q) - np.asarray(desired)))),
            "joint_speed": float(np.max(np.abs(qd))),
            "opening": runner._finger_opening() * 2,
        }
        self.max_shift, self.max_turn = 0.0, 0.0
        self.history: deque = deque(maxlen=int(self.HISTORY / w.dt / self.EVERY) + 1)
        self.steps = 0

    @staticmethod
    def in_tcp(w) -> tuple[np.ndarray, np.ndarray]:
        """The object's centre-of-mass position and xyzw orientation in the TCP frame."""
        tcp_pos, tcp_orn = w.pb.getLinkState(w.robot_id, w.tcp_link, computeForwardKinematics=1)[
            4:6
        ]
        obj_pos, obj_orn = w.pb.getBasePositionAndOrientation(w.object_id)
        inv_pos, inv_orn = w.pb.invertTransform(tcp_pos, tcp_orn)
        pos, orn = w.pb.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        return np.asarray(pos), np.asarray(orn)

    def observe(self, runner: "SimRunner") -> None:
        """After a physics step with the object held."""
        self.steps += 1
        if self.steps % self.EVERY:
            return
        w = runner.world
        pos, orn = self.in_tcp(w)
        self.max_shift = max(self.max_shift, float(np.linalg.norm(pos - self.grasp_pos)))
        dot = min(1.0, abs(float(np.dot(orn, self.grasp_orn))))
        self.max_turn = max(self.max_turn, math.degrees(2 * math.acos(dot)))
        q, qd = runner.arm_state()
        desired_q, desired_qd = runner.desired
        self.history.append(
            [round(runner.time, 5)]
            + _round(q)
            + _round(qd)
            + (_round(desired_q) + _round(desired_qd) if desired_q is not None else [None] * 12)
            + _round(pos)
            + _round(orn)
        )

    def released(self, runner: "SimRunner") -> dict:
        """The record, as the object is let go (before the constraint goes)."""
        w = runner.world
        pos, orn = self.in_tcp(w)
        lin, ang = w.pb.getBaseVelocity(w.object_id)
        tcp = w.pb.getLinkState(w.robot_id, w.tcp_link, computeLinkVelocity=1)
        q, qd = runner.arm_state()
        return {
            "episode": runner.episode_count,
            "seed": runner.episode_seed,
            "object": w.object_spec["name"] if w.object_spec else "",
            "grasp": self.grasp,
            "release": {
                "time": runner.time,
                "in_tcp": _round(pos) + _round(orn),
                "object_velocity": _round(lin),
                "object_angular_velocity": _round(ang),
                "tcp_position": _round(tcp[4]),
                "tcp_velocity": _round(tcp[6]),
                "tcp_angular_velocity": _round(tcp[7]),
                "q": _round(q),
                "qd": _round(qd),
            },
            "max_shift_m": self.max_shift,
            "max_turn_deg": self.max_turn,
            # t, q (6), qd (6), setpoint q (6), setpoint qd (6), in_tcp position (3), xyzw (4)
            "history": list(self.history),
        }


def _tilt_deg(orn) -> float:
    """Angle (deg) between a body's z axis and the world's."""
    x, y, _, _ = orn
    return math.degrees(math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (x * x + y * y)))))


class SimRunner:
    """The throwing world advanced one physics step at a time under commands (trajectories,
    gripper, episodes): what sim_node adapts to ROS."""

    def __init__(
        self,
        cfg: dict,
        gripper_latency: float | None = None,
        object_set: str = "all",
        randomization: str | dict | None = None,
        resolved_objects: tuple[dict, dict] | None = None,
    ):
        """``object_set``: what episodes draw from (``use_object_set``); ``resolved_objects``:
        its ``resolve_object_set`` answer when the caller has it already."""
        self.cfg = cfg
        # first: a bad object set (or randomisation) is refused before the world is made
        self.catalog = cfg["objects"]  # config/objects.yaml (or the file load_config was given)
        self.use_object_set(object_set, resolved_objects)
        # Domain randomisation (config/randomization.yaml): drawn per episode from its seed.
        self.randomization = load_randomization(randomization)
        self.world = ThrowWorld(cfg)
        self.kernel = self.world.kernel
        arm = cfg["robot"]["ur5e"]
        self.joint_names = list(arm["joint_names"])
        self.finger_names = ["left_finger_joint", "right_finger_joint"]
        self.follower = TrajectoryFollower(
            self.joint_names,
            arm["position_limit"],
            arm["velocity_limit"],
            cfg["throw"]["trajectory_limits"],
        )
        self.gripper_latency = float(
            cfg["throw"]["gripper"]["open_latency"] if gripper_latency is None else gripper_latency
        )
        self.nominal_gripper_latency = self.gripper_latency
        self.draws: dict[str, float] = {}
        self.basket_delay = 0.0  # s from /sim/move_basket to a waiting basket setting off
        self.pending_gripper: deque = deque()
        self.finger_target = self.world.finger_open
        self.held = False
        self.watch: FlightWatch | None = None
        self.outcomes: deque[Outcome] = deque()
        self.episode_count = 0
        self.clock_offset = 0.0
        self.desired = (None, None)
        # the held object's linear velocity at the last step and its acceleration (the F/T
        # sensor's inertial term); None while nothing is held
        self._held_velocity: np.ndarray | None = None
        self.held_acceleration = np.zeros(3)
        # Evaluation only (ground truth, never for perception, policy or executor): with
        # ``record_held`` on, each release appends a HeldRecord's dict to ``held_records``
        self.record_held = False
        self.held_records: deque[dict] = deque()
        self._held: HeldRecord | None = None
        # and the first touch of each (robot link, body) per episode: the arm or the hand on the
        # table, the basket, the obstacle or the object (not the pads on the object, not the base
        # on the table)
        self._touched: set = set()
        self._tracking: dict | None = None
        self.episode_seed: int | None = None
        self.placed_pose = None
        home_aim = cfg["throw"]["stack"]["home_aim"]  # the executor's home pose reads it too
        self.home = self.kernel.joint_positions(
            self.kernel.pan_for_aim(home_aim),
            math.radians(cfg["throw"]["kernel"]["ready_shoulder_deg"]),
        )
        self.world.episode = EpisodeSpec(object_name="", basket_xy=(1.2, 0.0))
        self._reset_arm(self.home)

    def use_object_set(self, which: str, resolved: tuple[dict, dict] | None = None):
        """Draw episodes from ``which`` from the next one on: seen, unseen, all, procedural,
        procedural_test, names, or a path to an objects file; an episode's object name resolves
        in its catalog (``resolve_object_set``: a file's names are its own objects). A bad
        selection raises ConfigError (a file's: naming the file, the key and the reason) and
        leaves the set as it was. ``resolved``: resolve_object_set's answer, when known."""
        names, objects = resolved or resolve_object_set(self.catalog, which)
        self.object_set, self.object_catalog, self.objects = which, names, objects

    @property
    def time(self) -> float:
        """Sim time, monotonic across episodes (the world's own clock restarts with each scene)."""
        return self.clock_offset + self.world.time

    # --- episodes -------------------------------------------------------------------------------
    def start_episode(
        self,
        task: int,
        object_name: str = "",
        object_set: str | None = None,
        seed: int = 0,
        basket_position=None,
        basket_velocity=None,
        basket_motion: str = "back_and_forth",
        basket_lead_in: float = 2.0,
        basket_late_start: bool = False,
    ) -> dict:
        """Lay out a new scene: basket (moving in Task 2), obstacle (Task 3) and the object on the
        table's pick area; the arm goes home, the gripper opens. The object is ``object_name``
        or drawn from ``object_set`` (default: the runner's, ``use_object_set``); the name
        resolves in that set's catalog (a file's own objects). A moving basket moves as
        ``basket_motion`` says (SIM_BASKET_MOTIONS): back_and_forth or hand from the start (the
        motions of throw_core.basket_motion, as the env's sample_episode lays them out for the
        seed), or straight on at constant speed, as in training: on_trigger stands until
        ``move_basket`` is called, straight sets off at once; either waits where it reaches the
        sampled start ``basket_lead_in`` s after it sets off (about when the stack decides), so
        the tracker has seen it move for that long. A basket heading away from the robot waits
        nearer its start (beyond basket_wait_min_radius): it sets off at once all the same and
        passes its start sooner (``basket_late_start`` True: it sets off that much later, passing
        its start basket_lead_in after the trigger -- but then it may set off about when the stack
        decides, unforeseen by any tracker: results/task2_gap)."""
        if basket_motion not in SIM_BASKET_MOTIONS:
            raise CommandError(
                f"basket_motion must be one of {', '.join(SIM_BASKET_MOTIONS)}, "
                f"got {basket_motion!r}"
            )
        if basket_position is not None:
            self._check_basket(basket_position, basket_velocity)
        if not math.isfinite(basket_lead_in) or basket_lead_in < 0:
            raise CommandError(
                f"basket_lead_in must be a non-negative number of seconds, got {basket_lead_in}"
            )
        if task not in (1, 2, 3):
            raise CommandError(f"task must be 1, 2 or 3, got {task}")
        which, names, objects = self.object_set, self.object_catalog, self.objects
        if object_set and object_set != self.object_set:  # this episode's own set
            which = object_set
            names, objects = resolve_object_set(self.catalog, object_set)
        if object_name:
            if object_name not in names:
                raise CommandError(unknown_object_message(object_name, which, names))
            objects = {object_name: names[object_name]}
        rng = np.random.default_rng(seed)
        model = basket_motion if basket_motion in ("back_and_forth", "hand") else "straight"
        spec = sample_episode(rng, self.cfg["throw"], task, sorted(objects), model)
        # A generator of its own, so that a seed lays out the same scene with or without
        # randomisation.
        dr_rng = np.random.default_rng([seed, 0xD0])
        self.draws = {k: float(dr_rng.uniform(*b)) for k, b in self.randomization.items()}
        spec.basket_velocity = tuple(
            float(v) * self.draws.get("basket_speed_scale", 1.0) for v in spec.basket_velocity
        )
        self.gripper_latency = self.draws.get("open_latency", self.nominal_gripper_latency)
        self.basket_delay = 0.0
        if any(spec.basket_velocity) and basket_motion in ("on_trigger", "straight"):
            # It waits out of the arm's reach (it must not stand on the pick area or the robot): a
            # basket heading away from the robot waits nearer its start; it sets off at once (or,
            # basket_late_start, that much later, still passing its start basket_lead_in after).
            start, velocity = np.asarray(spec.basket_xy), np.asarray(spec.basket_velocity)
            travel = basket_lead_in
            while (
                travel > 0.05
                and np.linalg.norm(start - velocity * travel)
                < self.cfg["throw"]["sim"]["basket_wait_min_radius"]
            ):
                travel *= 0.9
            spec.basket_xy = tuple(float(c) for c in start - velocity * travel)
            self.basket_delay = basket_lead_in - travel if basket_late_start else 0.0
            spec.basket_motion_start = math.inf if basket_motion == "on_trigger" else 0.0
            if basket_motion == "straight":
                spec.basket_motion_start = self.basket_delay
        if basket_position is not None:
            spec.basket_xy = (float(basket_position[0]), float(basket_position[1]))
            spec.basket_velocity = tuple(
                float(v) for v in (basket_velocity if basket_velocity is not None else (0, 0))[:2]
            )
            spec.basket_path_half_length = (
                self.cfg["throw"]["sim"]["basket_path_half_length"]
                if any(spec.basket_velocity) and spec.hand_seed is None
                else None
            )
            spec.basket_motion_start = 0.0
            if task == 3:
                line = np.asarray(spec.basket_xy) / np.linalg.norm(spec.basket_xy)
                obstacle = (
                    np.asarray(spec.basket_xy)
                    - line * self.cfg["throw"]["tasks"][3]["obstacle_before_goal"]
                )
                spec.obstacle_xy, spec.obstacle_yaw = (
                    (float(obstacle[0]), float(obstacle[1])),
                    math.atan2(line[1], line[0]),
                )
        self.clear_object()
        self.clock_offset += self.world.time
        self.episode_seed = int(seed)
        self._touched = set()
        placed = (
            randomized_object(objects[spec.object_name], self.draws)
            if self.draws
            else objects[spec.object_name]
        )
        self.world.setup(spec, objects | {spec.object_name: placed})
        self._reset_arm(self.home)
        self.world.object_id = self._place_on_table(placed, rng)
        self.placed_pose = self.world.pb.getBasePositionAndOrientation(self.world.object_id)
        self.episode_count += 1
        return {
            "episode": self.episode_count,
            "object_name": spec.object_name,
            "spec": spec,
            "randomization": dict(self.draws),
        }

    def _check_basket(self, position, velocity):
        """A custom basket: finite, on the table, not over the robot, at most 1 m/s."""
        values = [float(v) for v in position[:2]] + [
            float(v) for v in (velocity if velocity is not None else (0, 0))[:2]
        ]
        if not all(math.isfinite(v) for v in values):
            raise CommandError(
                f"basket position and velocity must be finite numbers, got {values}"
            )
        table = self.cfg["scene"]["table"]
        half = np.asarray(table["size"][:2]) / 2 - max(self.cfg["scene"]["basket"]["size"][:2]) / 2
        offset = np.asarray(values[:2]) - np.asarray(table["centre_xy"])
        if np.any(np.abs(offset) > half):
            raise CommandError(f"basket at ({values[0]:.2f}, {values[1]:.2f}) m is off the table")
        if math.hypot(*values[:2]) < self.cfg["throw"]["sim"]["basket_wait_min_radius"]:
            raise CommandError(
                f"basket at ({values[0]:.2f}, {values[1]:.2f}) m is within the arm's reach"
            )
        if math.hypot(*values[2:]) > 1.0:
            raise CommandError(f"basket speed {math.hypot(*values[2:]):.2f} m/s is over 1 m/s")

    def move_basket(self) -> bool:
        """Start a waiting basket (on_trigger) at its constant velocity (now, or after the delay
        its waiting place needs). False when no basket waits (a static one, or one already
        moving)."""
        spec = self.world.episode
        if not math.isinf(spec.basket_motion_start) or not any(spec.basket_velocity):
            return False
        spec.basket_motion_start = self.world.time + self.basket_delay
        return True

    def _place_on_table(self, spec: dict, rng) -> int:
        area = self.cfg["scene"]["pick_area"]
        low, _ = object_extent(spec)
        xy = np.asarray(area["centre"]) + rng.uniform(-1, 1, size=2) * area["jitter"]
        frame = np.array([xy[0], xy[1], -low[2] + 1e-3])
        body = self.world.spawn_object(spec, [0, 0, -5])
        # pybullet reuses the ids of removed bodies, and with them their collision filters:
        # the fingers must touch this object to grasp it.
        for link in self.world.robot_links:
            self.world.pb.setCollisionFilterPair(self.world.robot_id, body, link, -1, 1)
        com = frame + np.asarray(spec["com_offset"])
        self.world.pb.resetBasePositionAndOrientation(body, com.tolist(), [0, 0, 0, 1])
        return body

    def clear_object(self):
        """Remove the object from the world: nothing is held or watched after."""
        self.world.clear_object()
        self.held = False
        self._held = None
        self.watch = None

    def _reset_arm(self, q):
        self.world._set_arm(q)
        self.follower.stop(q)
        self.pending_gripper.clear()
        self.finger_target = self.world.finger_open
        for joint in self.world.finger_joints:
            self.world.pb.resetJointState(self.world.robot_id, joint, self.world.finger_open, 0.0)

    # --- commands -------------------------------------------------------------------------------
    def command_trajectory(self, joint_names, points, start_time: float | None = None):
        """points: [(time_from_start, positions, velocities or None), ...]. Replaces the active
        one."""
        q_now = self.arm_positions()
        checked = self.follower.validate(joint_names, points, q_now)
        self._flush_tracking()
        start = self.time if start_time is None or start_time < self.time else float(start_time)
        self.follower.start(checked, start, q_now)

    def stop_arm(self):
        """A protective stop: the arm holds where it is and a scheduled gripper command is called
        off (an object in the hand stays there)."""
        self.follower.stop(self.arm_positions())
        self.pending_gripper.clear()
        self._flush_tracking()

    def command_gripper(
        self, position: float, max_effort: float | None = None, at: float | None = None
    ):
        """Opening between the pads (0 .. stroke), taken in by the gripper at sim time ``at``
        (None: now) and applied ``gripper_latency`` after that, or now if that is past: a
        command that reached the gripper a moment before this step (its controller's stamp)
        still acts on time. It replaces any command not acted on yet."""
        self.check_gripper_command(position, max_effort)
        if at is not None and not math.isfinite(at):
            raise CommandError(f"gripper command time must be finite, got {at}")
        start = self.time if at is None else float(at)
        self.pending_gripper.clear()
        self.pending_gripper.append((max(self.time, start + self.gripper_latency), position / 2))

    def check_gripper_command(self, position: float, max_effort: float | None = None):
        """Raise CommandError unless ``position`` is an opening within the stroke and
        ``max_effort`` a non-negative number (or None)."""
        stroke = 2 * self.world.finger_open
        if not math.isfinite(position) or not 0.0 <= position <= stroke + 1e-9:
            raise CommandError(f"gripper position must lie in [0, {stroke:.3f}] m, got {position}")
        if max_effort is not None and (not math.isfinite(max_effort) or max_effort < 0):
            raise CommandError(
                f"gripper max_effort must be a non-negative number, got {max_effort}"
            )

    # --- stepping -------------------------------------------------------------------------------
    def step(self):
        """Advance one physics step: follow the trajectory, apply the gripper commands that are due
        (releasing or grasping), and judge a finished throw into ``outcomes``."""
        w = self.world
        self.follower.advance(self.time + w.dt, w.dt)
        q, qd = self.follower.setpoint(self.time + w.dt)
        self.desired = (q, qd)  # what the controller commands (the action's feedback)
        w._command_arm(q, qd)
        while self.pending_gripper and self.pending_gripper[0][0] <= self.time + 1e-12:
            _, self.finger_target = self.pending_gripper.popleft()
            if self.held and self.finger_target > self._finger_opening() + 1e-4:
                self._release()
            elif self.held:
                # a close on the held object stalls on it, as a real gripper's does (the pads do
                # not collide with a held object here: they would shut through it)
                self.finger_target = self._finger_opening()
        w._command_fingers(self.finger_target)
        w._step()
        w._track_joint_speed()
        if (
            not self.held
            and w.object_id is not None
            and self.finger_target < self._finger_opening() - 1e-4
        ):
            self._try_grasp()
        if self.held:
            self._track_held_object()
            if self._held is not None:
                self._held.observe(self)
        if self.record_held:
            self._record_touches()
            self._record_tracking()
        if self.watch is not None:
            self.watch.observe(released=True)
            if self.watch.finished:
                outcome = w._judge(self.watch, self.watch.settled)
                outcome.release_time += self.clock_offset  # report it on the monotonic sim clock
                outcome.sim_time += self.clock_offset
                self.outcomes.append(outcome)
                self.watch = None

    def _finger_opening(self) -> float:
        return float(
            np.mean(
                [
                    s[0]
                    for s in self.world.pb.getJointStates(
                        self.world.robot_id, self.world.finger_joints
                    )
                ]
            )
        )

    def _try_grasp(self):
        """Both pads touching the object: hold it where it is (the grasp plugin's rule)."""
        w = self.world
        touching = [
            bool(w.pb.getContactPoints(w.robot_id, w.object_id, linkIndexA=j))
            for j in w.finger_joints
        ]
        if not all(touching):
            return
        w.hold_object_as_it_lies()
        self.held = True
        self._held_velocity, self.held_acceleration = None, np.zeros(3)
        self.finger_target = self._finger_opening()  # the pads rest on the object
        if self.record_held:
            self._held = HeldRecord(self)

    def _record_tracking(self):
        """Evaluation only: the most each joint fell behind the active trajectory's setpoint (rad)
        and where the arm was then; appended to ``held_records`` when the next trajectory
        replaces it or a stop ends it (``_flush_tracking``)."""
        if self.desired[0] is None or (not self.follower.active and self._tracking is None):
            return  # (after its end the arm still settles onto the trajectory's last point)
        q, qd = self.arm_state()
        error = np.asarray(q) - np.asarray(self.desired[0])
        t = self._tracking
        if t is None:
            t = self._tracking = {
                "tracking": "trajectory",
                "episode": self.episode_count,
                "seed": self.episode_seed,
                "object": self.world.object_spec["name"] if self.world.object_spec else "",
                "start": self.time,
                "max_error": [0.0] * len(q),
                "worst": None,
            }
        big = np.abs(error) > np.abs(t["max_error"])
        t["max_error"] = [
            round(float(e), 5) if b else m for e, m, b in zip(error, t["max_error"], big)
        ]
        if big.any():
            t["worst"] = {
                "time": self.time,
                "q": _round(q),
                "qd": _round(qd),
                "setpoint": _round(self.desired[0]),
                "setpoint_qd": _round(self.desired[1]),
                "efforts": _round(
                    [
                        s[3]
                        for s in self.world.pb.getJointStates(
                            self.world.robot_id, self.world.arm_joints
                        )
                    ]
                ),
            }
        t["end"] = self.time

    def _flush_tracking(self):
        if self._tracking is not None:
            self.held_records.append(self._tracking)
            self._tracking = None

    def _record_touches(self):
        """Evaluation only: the first contact of each robot link with each body this episode."""
        w = self.world
        for c in w.pb.getContactPoints(bodyA=w.robot_id):
            body, link = c[2], c[3]
            if (body == w.table_id and link <= 0) or (
                body == w.object_id and (link in w.finger_joints or self.held)
            ):
                continue  # the base (and the shoulder's shell) on the table; the pads' grasp
            if (link, body) in self._touched:
                continue
            self._touched.add((link, body))
            names = {w.table_id: "table", w.basket_id: "basket", w.obstacle_id: "obstacle"}
            q, qd = self.arm_state()
            self.held_records.append(
                {
                    "contact": names.get(body, "object" if body == w.object_id else str(body)),
                    "link": w.pb.getJointInfo(w.robot_id, link)[12].decode()
                    if link >= 0
                    else "base",
                    "episode": self.episode_count,
                    "seed": self.episode_seed,
                    "object": w.object_spec["name"] if w.object_spec else "",
                    "time": self.time,
                    "depth": float(c[8]),
                    "trajectory_time": self.follower.trajectory_time(self.time)
                    if self.follower.active
                    else None,
                    "q": _round(q),
                    "setpoint": None if self.desired[0] is None else _round(self.desired[0]),
                }
            )

    def _release(self):
        w = self.world
        if self._held is not None:
            self.held_records.append(self._held.released(self))
            self._held = None
        w.let_go()
        self.held = False
        self.watch = FlightWatch(w, record_every=0)
        # the watch runs on the world's clock
        self.watch.release(w.time, *w.object_pose_velocity())

    def _track_held_object(self):
        v = np.asarray(self.world.pb.getBaseVelocity(self.world.object_id)[0], dtype=float)
        if self._held_velocity is not None:
            self.held_acceleration = (v - self._held_velocity) / self.world.dt
        self._held_velocity = v

    # --- state ----------------------------------------------------------------------------------
    def flange_wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """Force (N) and torque (N m) the held object puts on the flange, in tool0 (DH frame 6),
        torque about tool0's origin: m (g - a) at the object's centre of mass, from the sim's
        ground truth (its mass as this episode drew it, the acceleration from its velocity over
        the last step). The gripper's own weight is not in it: the real sensor is zeroed with
        the gripper mounted. Zero when nothing is held. The object's rotational inertia is left
        out (its torque from angular acceleration)."""
        w = self.world
        if not self.held or w.object_id is None:
            return np.zeros(3), np.zeros(3)
        mass = float(w.pb.getDynamicsInfo(w.object_id, -1)[0])
        gravity = np.array([0.0, 0.0, float(self.cfg["scene"]["physics"]["gravity"])])
        force = mass * (gravity - self.held_acceleration)
        com = np.asarray(w.pb.getBasePositionAndOrientation(w.object_id)[0], dtype=float)
        origin, orn = self.tool0_pose()
        rot = np.asarray(w.pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        torque = np.cross(com - origin, force)
        return rot.T @ force, rot.T @ torque

    def tool0_pose(self):
        """World position and xyzw orientation of tool0 (the DH flange frame)."""
        w = self.world
        state = w.pb.getLinkState(w.robot_id, w.tool0_link, computeForwardKinematics=1)
        return np.asarray(state[4], dtype=float), state[5]

    def finger_state(self) -> tuple[float, float, float]:
        """Pad opening (m, the sum of both fingers' distances from the centre line), its rate
        (m/s) and the fingers' mean motor force (N)."""
        states = self.world.pb.getJointStates(self.world.robot_id, self.world.finger_joints)
        return (
            float(sum(s[0] for s in states)),
            float(sum(s[1] for s in states)),
            float(np.mean([abs(s[3]) for s in states])),
        )

    def hold_fingers(self):
        """Fingers stay where they are; a gripper command not acted on yet is called off."""
        self.pending_gripper.clear()
        if not self.held:
            self.finger_target = self._finger_opening()

    @property
    def gripper_command_pending(self) -> bool:
        """True while a gripper command waits for its time (stamp + latency)."""
        return bool(self.pending_gripper)

    def arm_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Arm joint positions (rad) and velocities (rad/s), in joint_names' order."""
        states = self.world.pb.getJointStates(self.world.robot_id, self.world.arm_joints)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def arm_positions(self) -> np.ndarray:
        """Arm joint positions (rad), in joint_names' order."""
        return np.array(
            [
                s[0]
                for s in self.world.pb.getJointStates(self.world.robot_id, self.world.arm_joints)
            ]
        )

    def joint_state(self):
        """Names, positions, velocities and efforts of the arm and finger joints."""
        joints = self.world.arm_joints + self.world.finger_joints
        states = self.world.pb.getJointStates(self.world.robot_id, joints)
        return (
            self.joint_names + self.finger_names,
            [s[0] for s in states],
            [s[1] for s in states],
            [s[3] for s in states],
        )

    def poll_outcome(self) -> Outcome | None:
        """The oldest throw outcome not taken yet, or None."""
        return self.outcomes.popleft() if self.outcomes else None

    def ground_truth(self) -> dict:
        """For evaluation only (never for perception, policy or executor)."""
        w = self.world
        truth = {
            "time": self.time,
            "basket": w.basket_centre().tolist(),
            "basket_velocity": w.basket_velocity().tolist(),
            "obstacle": None if w.obstacle_centre() is None else w.obstacle_centre().tolist(),
            "object": None,
            "held": self.held,
        }
        if w.object_id is not None:
            pos, orn = w.pb.getBasePositionAndOrientation(w.object_id)
            truth["object"] = {
                "name": w.object_spec["name"] if w.object_spec else "",
                "position": list(pos),
                "orientation": list(orn),
            }
        return truth

    def close(self):
        """Disconnect the world's physics client."""
        self.world.close()
