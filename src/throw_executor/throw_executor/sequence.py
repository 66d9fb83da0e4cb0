"""The executor's pick-aim-decide-throw-home sequence, ROS-free, over a small robot interface.

``ThrowSequence.run(goal)`` is one /throw_object goal: read the world model, plan the pick
(planning.MotionPlanner), approach, descend, close the gripper (stamped ``gripper_command_lead``
ahead so that the finger motion measures the gripper's latency, latency.py), check the grasp,
lift, go to the ready pose, ask the policy for the throw (retrying the refusals time may lift,
by code: throw_core.reasons.RETRIED_BY; deciding again when the answer came too late for the
wind-up), send the wind-up and the kernel as ONE trajectory stamped ``start_margin`` after the
answer together with the gripper open stamped to act at kernel_start + t_r + trained latency -
measured latency, and go home. A cancelled goal or a protective stop holds the arm where it is
and keeps the object in the hand; the next goal throws it without a pick. Every refusal or
failure is a throw_core.reasons code (``Failure``) with a message; ``Outcome.reason`` carries it,
the policy's own code passing through.

The plan request carries what the robot measured of the object it holds, for an object-aware
policy (``ObjectMeasurement``; a 19-D policy ignores it): the perceived size (the picked track's
``size`` in the world model the pick was planned on), the grasp width (the pad opening once the
grasp closed) and the held mass (wrench.py: the wrist F/T forces over the moves from the grasp to
the arrival at the ready pose, turned into base_link by the forward kinematics of the joint
states, less the TCP's velocity change). What was not measured is sent as not measured (None),
never made up: the policy refuses it (no_object_features). An object kept in the hand keeps its
measurements.

Why plain async/await and not a behaviour tree (py_trees): the sequence is one straight line with
two retry loops; as coroutines it reads top to bottom, the node's rclpy executor drives it as it
drove the old execute callback (one thread, no blocking), and a test drives it with asyncio and a
fake robot on a fake clock. A tree would add a dependency and a tick loop for no branching we have.

The ``Robot`` protocol is all the sequence sees of the robot and the other nodes: executor_node
implements it over topics and services (/arm/joint_trajectory, /gripper/command, /joint_states,
/clock, /world_model, /plan_throw: the ``sim`` profile); ur_robot.UrRobot over a UR driver's
FollowJointTrajectory and a Robotiq GripperCommand action (the ``ur`` profile: a move has arrived
when the action's result says so AND the joint state is there; the release is timed by the robot,
which sends the open goal at the moment; speed scaling below 1.0 refuses the throw).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any, Awaitable, Callable, Protocol

import numpy as np

from throw_core.ballistic import BallisticRelease
from throw_core.kernel import SHOULDER, KernelParams, SwingCorrection, ThrowKernel
from throw_core.reasons import CONSECUTIVE_WAITS, NONE, RETRIED_BY, Failure, check
from throw_core.state import STATE_SIZE, state_goal

from .latency import GripperLatencyProbe
from .planning import (
    Box,
    Held,
    MotionPlanner,
    ObjectView,
    PlanError,
    Trajectory,
    settings_from,
)
from .wrench import WrenchRecord, estimate_held_mass

NOT_OBJECTS = ("basket", "obstacle")
PHASES = ("planning", "grasping", "lifting", "aiming", "throwing", "returning")
# rad: a swing correction turning less than this is not sent (a target where the decision aimed;
# 1 mrad is 1.5 mm at the basket)
MIN_SWING_TURN = 1e-3
# The cycle by phase (ThrowObject.Result phase_names / phase_seconds): each phase as (name, the
# ``timing`` key of its end, sim s); each one starts where the one before it ended, the first at
# "accepted", so that they tile the goal (their sum is home - accepted).
CYCLE = (
    ("perceive_plan", "planned"),  # a fresh world model, the target, the whole pick planned
    ("approach", "approached"),  # the gripper opened, the approach legs to above the grasp
    ("grasp", "closed"),  # the descent, the close (stamped ahead), grasp_settle, the check
    ("lift", "lifted"),  # back up to the pre-grasp pose
    ("to_ready", "ready"),  # the legs to the ready pose, aimed at the target; the weighing ends
    ("decide", "trajectory_start"),  # the policy's answer(s), then start_margin to the stamp
    ("wind_up", "kernel_start"),  # the wind-up: the rest of the lead time from the request
    ("kernel", "thrown"),  # the kernel (the release in it) to the arm at rest at its end
    ("return", "home"),  # the move home
)


# the timing keys of the pick (a goal with the object kept in the hand has them all at once)
PICK_TIMES = ("planned", "approached", "closed", "lifted", "grasped")


def cycle_phases(timing: dict) -> list[tuple[str, float]]:
    """The phases of a goal's ``timing`` (sim s), in order, as (name, seconds): every phase whose
    end was reached, then, for a goal that ended before home, the phase it ended in up to its
    "finished" (the later ones are left out). Empty without "accepted"."""
    out, start = [], timing.get("accepted")
    if start is None:
        return out
    for name, key in CYCLE:
        end = timing.get(key)
        if end is None:
            if timing.get("finished") is not None:
                out.append((name, timing["finished"] - start))
            break
        out.append((name, end - start))
        start = end
    return out


class _FingerWatch:
    """Whether the fingers, after a command acting at ``acts_at``, moved and then stood still for
    ``still_time`` s of joint states (the opening within ``STILL_OPENING`` of where it stopped)."""

    STILL_OPENING = 0.0005  # m: a tenth of the pads' travel in one 120 Hz state at 0.3 m/s

    def __init__(self, acts_at: float, still_time: float):
        self.acts_at, self.still_time = float(acts_at), float(still_time)
        self.anchor: tuple[float, float] | None = None  # where the opening last changed
        self.moved = False
        self.last = -math.inf

    def add(self, stamp: float, opening: float | None) -> None:
        """One joint-state sample (sim s, m)."""
        if opening is None or stamp <= self.last:
            return
        self.last = float(stamp)
        if self.anchor is None or abs(opening - self.anchor[1]) > self.STILL_OPENING:
            self.moved |= self.anchor is not None and stamp > self.acts_at
            self.anchor = (float(stamp), float(opening))

    def still(self) -> bool:
        """The fingers moved after the command and have stood still for ``still_time`` since."""
        if not self.moved or self.anchor is None:
            return False
        return self.last - self.anchor[0] >= self.still_time


# --- what the sequence reads and returns (ROS-free) -------------------------------------------
@dataclass
class Track:
    """One tracked object of the world model (base_link, metres; quaternions xyzw)."""

    id: int
    label: str
    tracked: bool
    position: np.ndarray
    orientation: np.ndarray
    size: np.ndarray
    velocity: np.ndarray
    grasp_position: np.ndarray
    grasp_orientation: np.ndarray


@dataclass
class World:
    """The world model: its stamp (sim s), the tracks, which one is the basket."""

    stamp: float
    objects: list[Track]
    basket_id: int = 0
    basket_tracked: bool = False


@dataclass
class Decision:
    """The policy's answer to a plan request (PlanThrow's response)."""

    success: bool
    reason: str = NONE
    message: str = ""
    j_i: float = 0.0
    j_f: float = 0.0
    tau: float = 0.0
    t_r: float = 0.0
    pan: float = 0.0
    # s the kernel may start before the request + the lead time (PlanThrow start_slack)
    start_slack: float = 0.0
    # the aim followed the basket's path, not its constant velocity (PlanThrow aimed_along_path)
    aimed_along_path: bool = False
    # the policy's input state (PlanThrow state): the basket it aimed at is in it; None: not sent
    state: np.ndarray | None = None

    @property
    def params(self) -> KernelParams:
        """The kernel parameters of this answer."""
        return KernelParams(self.j_i, self.j_f, self.tau, self.t_r)


@dataclass
class ObjectMeasurement:
    """What the robot measured of the object it holds (base_link; m, kg), sent with the plan
    request (PlanThrow's object_size, grasp_width, held_mass); None = not measured."""

    size: np.ndarray | None = None  # the perceived box before the pick: full lengths (3,)
    grasp_width: float | None = None  # pad opening once the grasp closed
    held_mass: float | None = None  # wrist F/T over the lift to the ready pose (wrench.py)


@dataclass
class ArmState:
    """The newest joint state: its stamp (sim s), the arm's positions and velocities in the arm's
    joint order, and the opening between the pads (m; None if the fingers are not reported)."""

    stamp: float
    q: np.ndarray
    qd: np.ndarray
    opening: float | None


@dataclass
class Goal:
    """A /throw_object goal: the object's and the target's track ids (0 = choose / the basket)."""

    object_id: int = 0
    target_id: int = 0


@dataclass
class Outcome:
    """What a goal ended with (ThrowObject's result); times in sim seconds."""

    success: bool = False
    reason: str = NONE
    message: str = ""
    j_i: float = 0.0
    j_f: float = 0.0
    tau: float = 0.0
    t_r: float = 0.0
    pan: float = 0.0
    release_commanded: float = 0.0
    release_planned: float = 0.0
    gripper_latency_measured: float = -1.0
    decision_latency: float = 0.0  # sim s from the /plan_throw request to its answer
    decision_latency_wall: float = 0.0  # wall (monotonic) s of the same call
    # sim s the open command took effect after the moment asked for: 0 for a stamped command (the
    # sim acts on its stamp); the ur profile's measured lateness of sending the goal
    release_send_delay: float = 0.0
    timing: dict = field(default_factory=dict)
    # the cycle by phase (CYCLE), (name, sim s) in order: cycle_phases(timing) at the goal's end
    phases: list = field(default_factory=list)


class Robot(Protocol):
    """The robot and the services the sequence uses. Times are sim seconds."""

    # A trajectory sent with a stamp already past replaces the playing one, joined where the arm
    # is (joint_trajectory_controller's rule; the swing correction needs it). sim_node's
    # /arm/joint_trajectory topic starts such a trajectory on arrival instead: False there.
    replaces_trajectories: bool

    def now(self) -> float:
        """The newest sim time (-inf before the first clock tick)."""

    def joint_state(self) -> ArmState | None:
        """The newest joint state, None before the first one; raises Failure('no_joint_states')
        when it lacks the arm's joints."""

    def send_trajectory(
        self, traj: Trajectory, start: float | None = None, replacing: bool = False
    ) -> None:
        """Play ``traj`` from where the arm is, from sim time ``start`` (None: on arrival).
        ``replacing`` (``replaces_trajectories`` only): it replaces the playing one; rejected,
        the playing one goes on as the newest."""

    def send_gripper(
        self,
        opening: float,
        effort: float,
        at: float | None = None,
        movable: bool = False,
        withhold: Callable[[], str | None] | None = None,
    ) -> None:
        """Command the pads to ``opening`` m with ``effort`` N, now or to act at sim ``at``; a new
        command calls a pending one off. Raises Failure when ``at`` cannot be met; ``movable``:
        a robot that sends timed commands itself may move a too-soon ``at`` later instead.
        ``withhold``: such a robot asks it at the send, and a reason withholds the command
        (``release_withheld`` keeps it); a robot that stamps its commands cannot ask."""

    def release_withheld(self) -> str | None:
        """Why the last timed command was withheld (``send_gripper`` ``withhold``), else None."""

    def gripper_sent_at(self) -> float | None:
        """The sim time the last gripper command took effect from the robot's side: a stamped
        command's stamp, else the moment it actually went out (None before any)."""

    def trajectory_finished(self) -> bool:
        """True once the controller reported the last trajectory done (always True for a
        controller that reports nothing: then the joint state alone says it arrived)."""

    def trajectory_failure(self) -> Failure | None:
        """Why the controller refused or aborted the last trajectory sent; None otherwise."""

    def check_throw(self, strict: bool) -> None:
        """Raise Failure when the robot cannot throw as planned now (e.g. ``speed_scaling``, its
        controllers not served); ``strict``: also when it cannot tell yet."""

    def watch_fingers(self, listener: Callable[[float, float | None], None] | None) -> None:
        """Call ``listener(stamp, opening)`` with every joint state from now on (None: stop)."""

    def start_wrench_record(self) -> None:
        """Keep, in a fresh record, every wrist F/T force sample (tool0) and every joint state's
        arm positions from now on, with their stamps."""

    def stop_wrench_record(self) -> WrenchRecord:
        """Stop keeping them and return what was kept (empty without an F/T sensor or when no
        recording runs)."""

    def wait(
        self, done: Callable[[], bool], sim_deadline: float, wall_timeout: float
    ) -> Awaitable[bool]:
        """Resolve True once done() (checked on every clock tick and joint state and at least every
        50 ms of wall time), False once the sim time passes ``sim_deadline`` or ``wall_timeout``
        wall seconds passed."""

    def world_model(self, wall_timeout: float) -> Awaitable[World]:
        """The world model; raises Failure('service_unavailable') without an answer in time."""

    def plan_throw(
        self,
        object_id: int,
        target_id: int,
        measured: ObjectMeasurement,
        wall_timeout: float,
        lead_time: float = 0.0,
        start: tuple[float, float] | None = None,
    ) -> Awaitable[Decision]:
        """The policy's decision for the held object as ``measured``, the kernel to start
        ``lead_time`` s after the request (0: the policy's default, the whole lead); ``start``:
        (j_i the arm will be at, how far from it the wind-up reaches) of a refining decision,
        PlanThrow start_shoulder and start_reach (None: any start); raises
        Failure('service_unavailable') without an answer."""


# --- the sequence -------------------------------------------------------------------------------
class ThrowSequence:
    """Runs /throw_object goals on a Robot, one at a time. ``param(name)`` reads the executor's
    settings (config/executor_node.yaml); ``wall_clock`` is monotonic seconds."""

    def __init__(
        self,
        robot: Robot,
        cfg: dict,
        param: Callable[[str], Any],
        feedback: Callable[[str, float], None] | None = None,
        log: Callable[[str, str], None] | None = None,
        wall_clock: Callable[[], float] = time.monotonic,
    ):
        self.robot, self.cfg, self.param = robot, cfg, param
        self.feedback = feedback or (lambda phase, progress: None)
        self.log = log or (lambda level, text: None)
        self.wall_clock = wall_clock
        self.kernel = ThrowKernel(cfg["robot"], cfg["throw"])
        self.swing = SwingCorrection.from_config(cfg)
        # the swing correction's range, and the release that makes up for the seat
        self.ballistic = BallisticRelease(self.kernel, cfg)
        # From the decision to the kernel's start: shared with the policy (config/throw.yaml).
        self.lead_time = float(cfg["throw"]["stack"]["wind_up_time"])
        # The open latency the policies were trained with: the release they planned is t_r after
        # the kernel's start plus this (config/throw.yaml gripper.open_latency).
        self.trained_latency = float(cfg["throw"]["gripper"]["open_latency"])
        # The home pose is the ready pose aimed here; the sim's home reads the same key.
        self.home_aim = tuple(float(v) for v in cfg["throw"]["stack"]["home_aim"])
        # one limit for every node (the policy's too): config/throw.yaml stack.world_model_max_age
        self.world_model_max_age = float(cfg["throw"]["stack"]["world_model_max_age"])
        self.position_limit = np.asarray(cfg["robot"]["ur5e"]["position_limit"], dtype=float)
        self.running = False
        self.phase = "planning"
        self.holding = False  # the gripper closed on the object and has not opened
        self.held: Held | None = None  # the object in the hand, for the clearance checks
        # what was measured of the object in the hand: sent with every plan request for it
        self.measured = ObjectMeasurement()
        self._weighing: float | None = None  # the F/T window's start (sim s)
        self._weigh_again: str | None = None  # why the window's samples did not do: weigh at rest
        self.gravity = -float(cfg["scene"]["physics"]["gravity"])  # m/s^2, > 0
        self.gripper_latency: float | None = None  # measured at the last grasp (s)
        self.release_scheduled = False  # an open command is stamped for later
        self.stop_requested = False  # a protective stop: end the running goal now
        self.is_cancelled: Callable[[], bool] = lambda: False
        self.timing: dict = {}  # timings of the last goal (sim s), for tests and logs
        self.playing: Trajectory | None = None  # the trajectory the arm plays (_run)
        self.throw_from: np.ndarray | None = None  # where the arm stood as the throw was planned

    # --- entry points -------------------------------------------------------------------------
    async def run(self, goal: Goal, is_cancelled: Callable[[], bool] = lambda: False) -> Outcome:
        """One goal to its end; never raises (a bug becomes reason internal_error, arm stopped)."""
        outcome = Outcome()
        self.timing = outcome.timing
        self.timing["accepted"] = self.robot.now()
        self.running, self.stop_requested, self.is_cancelled = True, False, is_cancelled
        self.phase, self.throw_from = "planning", None
        try:
            await self._throw_again_if_rejected(goal, outcome)
            outcome.success, outcome.reason = True, NONE
        except Failure as failure:
            holding = self.holding
            self._call_release_off()
            moved = self.phase != "planning"
            if moved:
                self.hold()
            verb = {"cancelled": "cancelled", "protective_stop": "stopped"}.get(
                failure.reason, "failed"
            )
            outcome.success, outcome.reason = False, failure.reason
            outcome.message = (
                f"{verb} while {self.phase}: {failure.message}; arm "
                f"{'stopped' if moved else 'not moved'}, "
                f"{'object kept in the hand' if holding else 'no object in the hand'}"
            )
            self.log("warning", outcome.message)
        except Exception as exc:  # a bug must not leave the arm moving: stop it, then report
            self.hold()
            outcome.success, outcome.reason = False, "internal_error"
            outcome.message = (
                f"failed while {self.phase}: internal error {type(exc).__name__}: "
                f"{exc}; arm stopped"
            )
            self.log("error", outcome.message)
        finally:
            self.robot.watch_fingers(None)
            if self._weighing is not None:  # ended before the ready pose: weighed on the next goal
                self.robot.stop_wrench_record()
                self._weighing = None
            self._weigh_again = None
            self.timing["finished"] = self.robot.now()
            outcome.phases = cycle_phases(self.timing)
            self.running, self.stop_requested = False, False
        return outcome

    async def _throw_again_if_rejected(self, goal: Goal, outcome: Outcome) -> None:
        """``_throw``; a throw the controller rejected before the arm left the wind-up's start
        (a goal that came after its stamp, the arm unable to catch up: results/
        stack_ur_task13_select_seat lost 3 of 200 so) is thrown again from the ready pose with the
        object kept in the hand, a fresh decision, up to ``throw_rejected_retries`` times. The
        pick's phases stay the first attempt's: ``to_ready`` holds the rejected attempt."""
        retries = int(self.param("throw_rejected_retries"))
        for attempt in range(retries + 1):
            try:
                await self._throw(goal, outcome)
                return
            except Failure as failure:
                if attempt == retries or not self._unplayed_throw(failure):
                    raise
                self._call_release_off()
                self.hold()
                # the attempt's aiming and throwing times go; the pick's stay (_throw keeps them)
                kept = {k: self.timing[k] for k in ("accepted", *PICK_TIMES) if k in self.timing}
                self.timing.clear()
                self.timing.update(kept, throw_rejected=attempt + 1)
                self.log(
                    "warning",
                    f"{failure.message}; the arm had not left the wind-up's start and the object "
                    f"is in the hand: throwing again ({attempt + 1} of {retries})",
                )

    def _unplayed_throw(self, failure: Failure) -> bool:
        """Whether ``failure`` is the throw's goal rejected with the arm still where the throw was
        to start from and the object in the hand (nothing of the throw happened)."""
        if failure.reason != "trajectory_rejected" or self.phase != "throwing":
            return False
        if not self.holding:
            return False
        where = self._off_start(self.throw_from)
        return where is not None and where[0] < self.param("position_tolerance")

    def _off_start(self, start: np.ndarray | None) -> tuple[float, float] | None:
        """(rad the arm stands from ``start`` at its farthest joint, rad/s of its fastest joint)
        from the newest joint state; None without a start or a joint state."""
        if start is None:
            return None
        try:
            state = self.robot.joint_state()
        except Failure:
            return None
        if state is None:
            return None
        off = float(np.max(np.abs(np.asarray(state.q) - start)))
        return off, float(np.max(np.abs(np.asarray(state.qd))))

    def _call_release_off(self) -> None:
        """A close now calls a stamped open off (the object stays in the hand)."""
        if self.release_scheduled and self.holding:
            self._gripper(0.0)
        self.release_scheduled = False

    def protective_stop(self) -> tuple[bool, bool]:
        """End the running goal at its next wait (it holds the arm); with none running, hold the
        arm now and call a scheduled open off. Returns (a goal was running, object in the hand)."""
        running, holding = self.running, self.holding
        self.stop_requested = running
        if not running:
            self.hold()
            if holding:
                self._gripper(0.0)
        return running, holding

    def hold(self) -> None:
        """Bring the arm to rest near where it is: one point ``stop_time`` ahead, halfway along the
        current velocity (a linear slow-down), at rest."""
        try:
            state = self.robot.joint_state()
        except Failure:
            return
        if state is None:
            return
        stop = self.param("stop_time")
        q_stop = np.clip(state.q + state.qd * stop / 2, -self.position_limit, self.position_limit)
        hold = Trajectory("hold", np.array([stop]), q_stop[None, :], np.zeros((1, 6)))
        self.robot.send_trajectory(hold)

    def planner(self) -> MotionPlanner:
        """A MotionPlanner with the current settings."""
        settings = settings_from(self.param, self.home_aim)
        return MotionPlanner(self.cfg, settings, self.kernel)

    # --- the goal -----------------------------------------------------------------------------
    def _feedback(self, phase: str, progress: float) -> None:
        self.phase = phase
        self.feedback(phase, progress)

    async def _throw(self, goal: Goal, outcome: Outcome) -> None:
        timing, planner = self.timing, self.planner()
        # planning: the world model, the target, the obstacle, the object and the whole pick
        self._feedback("planning", 0.0)
        # A robot known to be unable to throw (speed scaling < 1, no controller) refuses before
        # anything moves.
        self.robot.check_throw(strict=False)
        world = await self._fresh_world_model()
        obstacle = self._obstacle(world)
        try:
            target = self._target(world, goal)
        except Failure as exc:
            if goal.target_id:
                raise
            # The basket is not in view yet (a moving one may come into view while the object is
            # picked): the ready pose faces home; the decision needs the basket, and waits for it.
            self._fresh(world)
            self.log("info", f"{exc}: aiming the ready pose at home until the basket is seen")
            target = np.array([*self.home_aim, 0.0])
        q_now, _ = self._arm()
        opening = self._opening()
        if self.holding and (
            opening is None
            or opening < self.param("min_grasp_opening")
            or opening > self.param("gripper_open") - 0.005
        ):
            # The fingers are shut on nothing or wide open: the object kept from an earlier goal is
            # gone (dropped, or taken out of the hand -- the sim's reset does that). Pick anew.
            self.log("info", "the object kept in the hand is no longer there: picking anew")
            self.holding = False
        blend = None  # the lift and the move to the ready pose as one trajectory
        if self.holding and self.held is not None:
            # A cancelled goal left the object in the hand: no pick, straight to the ready pose.
            # Its measurements stay; a mass the cancel left unmeasured is weighed on this move.
            if self.measured.held_mass is None:
                self._start_weighing()
            to_ready = [
                self._checked(
                    planner.move,
                    "the move to the ready pose",
                    "to_ready",
                    q_now,
                    planner.ready_pose(target[:2]),
                    held=self.held,
                    obstacle=obstacle,
                    minimum=self.param("min_weighing_time") if self._weighing else None,
                )
            ]
            # no pick: the approach, the grasp and the lift take no time
            now = self.robot.now()
            for key in PICK_TIMES:  # a throw thrown again keeps its pick's
                timing.setdefault(key, now)
        else:
            obj, label = self._object(world, goal)
            # the perceived box the pick is planned on (all zeros: perception did not size it)
            size = np.asarray(obj.size, dtype=float)
            self.measured = ObjectMeasurement(size=None if not np.any(size) else size.copy())
            # The ready pose faces the target where it is now: the pick takes ~8 s, longer than a
            # moving basket keeps one heading. The wind-up turns the base the rest of the way.
            wall, stale = self.wall_clock(), self.robot.now()
            pick = self._checked(
                planner.plan_pick, f"pick of the {label}", q_now, obj, target[:2], obstacle
            )
            if self.wall_clock() - wall > self.param("fresh_clock_after"):
                # A long plan (IK failing on several grasp candidates near the obstacle: seconds
                # of wall time) keeps this node's clock where it was: the approach would go out
                # with a start seconds old and its arrival deadline pass while the arm has hardly
                # begun. A clock tick from after the planning first.
                await self._wait(
                    lambda: self.robot.now() > stale, math.inf, self._wall_timeout(1.0)
                )
            timing["planned"] = self.robot.now()
            blend = await self._pick(planner, pick, label, obstacle)
            self.held = pick.held
            to_ready = [] if blend is not None else pick.to_ready
            timing["grasped"] = self.robot.now()

        # aiming: the ready pose, then the decision
        self._feedback("aiming", 0.5)
        last = None  # the move that ends at the ready pose: the decision is asked during it
        if blend is not None:
            last = blend
        for i, leg in enumerate(to_ready):
            q_now, _ = self._arm()
            # the last leg ends the weighing window: long enough for its samples
            traj = self._checked(
                planner.move,
                leg.name,
                leg.name,
                q_now,
                leg.end,
                held=self.held,
                obstacle=obstacle,
                minimum=self.param("min_weighing_time")
                if i == len(to_ready) - 1 and self._weighing is not None
                else None,
                straight=leg.straight,
            )
            if i < len(to_ready) - 1:
                await self._run(traj)
            else:
                last = traj
        early = None
        # Refining on (refine_lead > 0): the first decision is asked with the whole lead, as
        # without refining: for a target at rest (start_slack: all of the lead) it is the throw;
        # for a moving one it only sets where the throw starts (_refined), predicted to when the
        # arm can be there. (Asked with the short lead, its start pose was the target's of too
        # early a moment: 76 of 100 straight-basket corrections did not fit, results/refine.)
        refine = float(self.param("refine_lead"))
        refining = False
        if last is not None:
            if blend is not None:  # "lifted": when the blend's move to the ready pose begins
                timing["lifted"] = self.robot.now() + blend.blend_start
            early = await self._run(last, before_end=self._early_decision(goal))
        if self._weighing is not None or self._weigh_again is not None:
            await self._finish_weighing()  # arrived at the ready pose
        timing["ready"] = self.robot.now()
        self._log_measured()
        retries = int(self.param("decision_retries"))
        for attempt in range(1 + retries):
            if early is not None:
                plan, t_request, t_answer, wall = early
            else:
                plan, t_request, t_answer, wall = await self._decide(goal)
            planned_start = t_request + self.lead_time
            slack = None  # the answer's own
            if refine > 0:
                if not plan.start_slack >= self.lead_time * (1 - 1e-9):
                    refining = True  # a moving target: decided again at the throw's start
                    break
                slack = self.lead_time  # at rest: where it is at any start
            try:
                throw, start, kernel_start = self._throw_of(
                    planner, plan, t_request, self.lead_time, obstacle, slack
                )
                break
            except PlanError as exc:
                # A slow answer leaves too little of the lead time for the wind-up: decide again.
                # So does an early decision whose wind-up is wider than the time it left.
                if exc.reason != "too_fast" or attempt == retries:
                    raise Failure(exc.reason, f"throw refused ({exc.reason}): {exc}") from None
                if early is not None:
                    self.log("info", f"the decision asked on the way to ready: {exc}; asked again")
                    timing["early_decision_redone"] = True
                    early = None
                    continue
                self.log(
                    "warning", f"decision took {t_answer - t_request:.3f} s: {exc}; deciding again"
                )
        if refining:
            # A moving target: the first answer only sets where the throw starts. From there, the
            # arm at rest, the policy decides again with refine_lead, a basket predicted over
            # ~1 s less of its motion (a person's turns and stops: results/refine/README.md).
            plan, asked, planned, lead = await self._refined(goal, planner, plan, obstacle, refine)
            (t_request, t_answer, wall), (throw, start, kernel_start) = asked, planned
            planned_start = t_request + lead
        params = self._seated(plan.params, plan.pan)  # the answer thrown
        # s the kernel starts before the lead time's end (a target at rest)
        advance = planned_start - kernel_start
        timing.update(decision=t_request, answer=t_answer, kernel_advance=advance)
        outcome.decision_latency, outcome.decision_latency_wall = t_answer - t_request, wall
        outcome.j_i, outcome.j_f, outcome.tau, outcome.t_r, outcome.pan = (
            params.j_i,
            params.j_f,
            params.tau,
            params.t_r,
            plan.pan,
        )

        # throwing: ONE trajectory, wind-up then kernel, with the open stamped to act in it.
        self._feedback("throwing", 0.65)
        # The policy planned the fingers to open t_r into the kernel plus the latency it was
        # trained with; the open is stamped so that this gripper's measured latency ends there.
        planned = kernel_start + params.t_r + self.trained_latency
        sent = planned - self._release_latency()
        timing.update(trajectory_start=start, kernel_start=kernel_start, release_planned=planned)
        # Last look before the wind-up: a controller scaled below full speed would play it slower.
        self.robot.check_throw(strict=True)
        moving = refining or not plan.start_slack >= self.lead_time * (1 - 1e-9)
        # the basket the decision aimed at, at the kernel's start (the state's goal is at the
        # planned start, ``advance`` s later)
        decided = None
        if plan.state is not None and len(plan.state) >= STATE_SIZE:
            position, velocity = state_goal(plan.state)
            decided = (position - velocity * advance, velocity)
        correct = self._swing_correction(
            planner, goal, throw, start, params, plan.pan, moving, obstacle, plan.aimed_along_path,
            decided, sent,
        )  # fmt: skip
        await self._run(throw, stamp=start, release_at=sent, before_end=correct)
        withheld = self.robot.release_withheld()
        if withheld is not None:  # the arm played after all, late: the object is still held
            raise Failure("motion_failed", f"the open was withheld ({withheld})")
        timing["thrown"] = self.robot.now()
        # the swing correction may have turned the pan and moved the release (and its open
        # command): the result reports the throw played
        shift = timing.get("release_shift", 0.0)
        sent, planned = sent + shift, planned + shift
        timing["release_planned"] = planned
        outcome.t_r += shift
        if timing.get("swing") == "turned":
            outcome.pan += timing["swing_turn"]
        self.holding, self.release_scheduled = False, False
        # when the open actually took effect: its stamp, or when the robot sent it (ur profile)
        went_out = self.robot.gripper_sent_at()
        went_out = sent if went_out is None else went_out
        timing.update(release_intended=sent, release_sent=went_out)
        outcome.release_commanded, outcome.release_planned = went_out, planned
        outcome.release_send_delay = went_out - sent
        outcome.gripper_latency_measured = (
            -1.0 if self.gripper_latency is None else float(self.gripper_latency)
        )

        # returning
        self._feedback("returning", 0.9)
        await self._move(planner, "home", planner.home_pose(), obstacle=obstacle)
        timing["home"] = self.robot.now()
        self._feedback("returning", 1.0)
        outcome.message = (
            f"thrown: kernel started at {kernel_start:.3f} s (sim), open commanded "
            f"{sent - kernel_start:.3f} s into it (t_r {outcome.t_r:.3f} s), cycle "
            f"{timing['home'] - timing['accepted']:.2f} s"
        )
        if timing.get("throw_rejected"):
            outcome.message += (
                f"; thrown again after the controller rejected {timing['throw_rejected']} throw(s)"
            )
        if timing.get("seat_shift"):  # the policy's t_r is the thrown one less this
            outcome.message += f"; release moved {timing['seat_shift']:+.3f} s for the seat"
        swing = timing.get("swing", "off")
        if swing in ("turned", "release moved"):
            outcome.message += (
                f"; swing correction {timing['swing_turn']:+.4f} rad, release moved "
                f"{timing.get('release_shift', 0.0):+.3f} s"
            )
        elif swing != "off":  # a moving basket the correction left alone: why, for the record
            outcome.message += f"; no swing correction ({swing})"

    async def _pick(
        self, planner: MotionPlanner, pick, label: str, obstacle: Box | None
    ) -> Trajectory | None:
        """grasping (approach, descent, close, check) and lifting. With PickPlan.lift_to_ready,
        the lift and the move to the ready pose as ONE trajectory, planned from where the arm is
        and returned for the caller to play; else the lift, played, and None."""
        self._feedback("grasping", 0.05)
        self._gripper(self.param("gripper_open"))
        for leg in pick.approach:
            await self._move(planner, leg.name, leg.end, obstacle=obstacle, straight=leg.straight)
        self.timing["approached"] = self.robot.now()
        q_now, _ = self._arm()
        descend = self._checked(
            planner.move, "descend", "descend", q_now, pick.grasp, obstacle=obstacle, low_tcp=True
        )
        during = bool(self.param("close_during_descent"))
        if not during:  # the close once the descent has arrived (the slow cycle's way)
            await self._run(descend)
        # The close is stamped to act when the descent is planned to end (its lead, at least
        # gripper_command_lead from the newest sim time seen, runs during the descent): the probe
        # sees the fingers stand, then move when the command acts.
        lead = self.param("gripper_command_lead")
        state = self.robot.joint_state()
        newest = max(self.robot.now(), state.stamp if state is not None else -math.inf)
        acts_at = max(self.robot.now() + (descend.duration if during else 0.0), newest + lead)
        probe = GripperLatencyProbe(acts_at)
        fingers = _FingerWatch(acts_at, self.param("grasp_still_time"))

        def watch(stamp: float, opening: float | None) -> None:
            probe.add(stamp, opening)
            fingers.add(stamp, opening)

        self.robot.watch_fingers(watch)
        try:
            if during:
                await self._run(descend, close_at=acts_at)
            else:
                self._gripper(0.0, at=acts_at, movable=True)
            # done when the fingers, having moved, stand still (closed on the object or on
            # nothing); grasp_settle after the close acts at the latest
            await self._wait(
                fingers.still,
                acts_at + self.param("grasp_settle"),
                self._wall_timeout(lead + self.param("grasp_settle")),
            )
        finally:
            self.robot.watch_fingers(None)
        self.gripper_latency = probe.estimate
        went_out = self.robot.gripper_sent_at()
        if probe.estimate is not None and went_out is not None:
            # The probe times the finger motion from acts_at; a close that went out later (the
            # ur profile sends the goal itself) started the gripper's latency then.
            self.gripper_latency = max(0.0, probe.estimate - (went_out - acts_at))
        if probe.estimate is None:
            self.log(
                "warning",
                f"the gripper latency was not measured at this grasp (no finger "
                f"motion seen after {acts_at:.3f} s; last samples {probe.samples})",
            )
        opening = self._opening()
        if opening is None or opening < self.param("min_grasp_opening"):
            self._gripper(self.param("gripper_open"))
            gap = "unknown" if opening is None else f"{opening:.3f} m"
            raise Failure(
                "grasp_failed",
                f"the fingers closed on nothing (pads {gap} apart): the {label} was not grasped",
            )
        self.holding = True
        self.held = pick.held  # from here a cancel keeps the object, for the next goal to throw
        self.measured.grasp_width = float(opening)
        self.timing["closed"] = self.robot.now()
        self._feedback("lifting", 0.35)
        self._start_weighing()  # the arm stands at the grasp: the lift starts at rest
        if pick.lift_to_ready is not None:
            # ONE trajectory up and on to the ready pose (planned again from where the arm is);
            # "lifted" is when its move to the ready pose begins. The weighing ends at the ready
            # pose, at rest, as after separate moves.
            q_now, _ = self._arm()
            blend = self._checked(
                planner.lift_and_move,
                "the lift and the move to the ready pose",
                q_now,
                pick.pre_grasp,
                pick.ready,
                held=pick.held,
                obstacle=obstacle,
                minimum=self.param("min_weighing_time"),
            )
            # aiming: the move to the ready pose is most of this trajectory (a cancel while
            # aiming still finds the object in the hand before the throw)
            return blend
        await self._move(
            planner, "lift", pick.pre_grasp, held=pick.held, obstacle=obstacle, low_tcp=True
        )
        self.timing["lifted"] = self.robot.now()
        return None

    def _start_weighing(self) -> None:
        """Start the wrist F/T window of the held mass. The arm need not stand still: the
        estimate takes out the TCP's velocity change over the window (wrench.py)."""
        self.robot.start_wrench_record()
        self._weighing = self.robot.now()

    async def _finish_weighing(self) -> None:
        """At the ready pose: end the window if it still runs, and when its samples were too
        few (lost by a busy host), weigh the object again at rest there for
        ``rest_weighing_time``; the held mass, or a warning why it was not measured (the request
        then says so)."""
        if self._weighing is not None:
            self._end_weighing_window()
        why, self._weigh_again = self._weigh_again, None
        if why is None:
            return
        rest = float(self.param("rest_weighing_time"))
        self.log(
            "warning",
            f"held mass not measured over the move ({why}): weighing it {rest:.1f} s at rest",
        )
        self.robot.start_wrench_record()
        begin = self.robot.now()
        await self._wait(lambda: False, begin + rest, self._wall_timeout(rest))
        estimate = self._estimate_mass(self.robot.stop_wrench_record(), begin)
        self.timing["rest_weighing"] = self.robot.now() - begin
        self._take_mass(estimate)

    def _end_weighing_window(self) -> bool:
        """End the window now (the arrival at the ready pose, or the early decision): True with
        the held mass taken (or a warning why not); False when its samples were too few and it
        is to be weighed again at rest (``_weigh_again`` says why)."""
        record = self.robot.stop_wrench_record()
        start, self._weighing = self._weighing, None
        estimate = self._estimate_mass(record, start)
        if estimate.mass is None and record.forces and float(self.param("rest_weighing_time")) > 0:
            self._weigh_again = estimate.why
            return False
        self._take_mass(estimate)
        return True

    def _take_mass(self, estimate) -> None:
        if estimate.mass is None:
            self.log("warning", f"held mass not measured: {estimate.why}")
            return
        self.measured.held_mass = estimate.mass
        self.timing["wrench_samples"] = estimate.samples
        # s of the move its holes left without a sample (bridged: lost samples, not accuracy)
        self.timing["wrench_uncovered"] = estimate.uncovered

    def _early_decision(self, goal: Goal):
        """The decision asked ``decide_before_ready`` s before the move to the ready pose is
        planned to end (and no sooner than ``min_weighing_time`` into the weighing window, which
        it ends), so that the answer is there when the arm arrives: a hook for ``_run``
        (``before_end``) that returns ``_decide``'s answer, or None to decide at the ready pose
        (0 s, no time left, the move failing, too few F/T samples). The lead time still runs
        from the request: the wind-up gets what the arm's arrival leaves of it."""
        ahead = float(self.param("decide_before_ready"))
        if ahead <= 0:
            return None

        async def decide(end: float):
            at = end - ahead
            if self._weighing is not None:
                at = max(at, self._weighing + float(self.param("min_weighing_time")))
            if at >= end or not await self._moving_until(at):
                return None
            if self._weighing is not None and not self._end_weighing_window():
                return None
            return await self._decide(goal)

        return decide

    async def _moving_until(self, at: float) -> bool:
        """Wait, while a trajectory plays, until the sim time ``at``; False when the trajectory
        failed first (``_run``'s arrival wait raises it)."""
        await self._wait(
            lambda: self.robot.now() >= at or self.robot.trajectory_failure() is not None,
            math.inf,
            self._wall_timeout(max(0.0, at - self.robot.now())),
        )
        return self.robot.trajectory_failure() is None

    async def _refined(
        self,
        goal: Goal,
        planner: MotionPlanner,
        plan: Decision,
        obstacle: Box | None,
        lead: float,
    ):
        """The throw of a refining decision: the arm moves to the kernel's start posture of the
        latest decision (pan, j_i), the policy is asked again ``refine_ask_ahead`` before it
        arrives with ``lead``, and the throw is its correction move (the wind-up) and kernel,
        planned as soon as the arm is there and settled (``_arrive`` without the controller's
        result). The request says where the arm will be and how far a correction of the lead
        reaches (``_decide``'s ``start``), so that a policy choosing among candidate throws
        keeps to the ones that fit. A
        correction too wide for the lead waits for the arrival, moves the arm to that decision's
        start and asks again, ``refine_attempts`` in all; after the last, the throw is decided
        once more with the whole lead, from where the arm is (as without refining). Returns
        (plan, (request, answer, wall s), (throw, its start, kernel start), the lead it was
        decided with)."""
        ahead = float(self.param("refine_ask_ahead"))
        attempts = int(self.param("refine_attempts"))
        # the correction's wind-up when the answer comes before the move ends: from the arm's
        # arrival, start_margin later, to the kernel's start lead after the request
        windup = lead - ahead - float(self.param("start_margin"))
        reach = None  # how far it reaches: the time's alone, the same for every attempt
        self.timing["refine_fell_back"] = False
        for attempt in range(attempts):
            self._checked(planner.check_params, "the throw", plan.params, plan.pan)
            q_now, _ = self._arm()
            pose, _ = self.kernel.sample(plan.params, plan.pan, 0.0)
            traj = self._checked(
                planner.move,
                "the move to the throw's start",
                "to_throw_start",
                q_now,
                pose,
                held=self.held,
                obstacle=obstacle,
            )
            end = self._send(traj)
            if reach is None:  # ~6 ms: while the arm moves
                reach = planner.windup_reach(SHOULDER, windup)
            start = (plan.params.j_i, reach)  # where the arm will be, how far it reaches
            if not await self._moving_until(end - ahead):
                await self._arrive(traj, end)  # raises the controller's failure
            # this answer's start: the next move goes there when its correction does not fit
            plan, t_request, t_answer, wall = await self._decide(goal, lead, start)
            # there and settled: a goal sent while the arm still moves starts with a jump, which
            # the controller refuses (2 throws of 200 so, "point 0: shoulder_pan_joint would move
            # at 5.251 rad/s"); but not waiting for the move's result
            await self._arrive(traj, end, result=False)
            try:
                planned = self._throw_of(planner, plan, t_request, lead, obstacle)
            except PlanError as exc:
                # too_fast, or a correction wind-up whose curve passes a joint's speed limit
                # (limits): the correction does not fit the short lead. The next attempt checks
                # the answer's kernel itself first (check_params), so a kernel over a limit still
                # ends the goal with its code.
                if exc.reason not in ("too_fast", "limits"):
                    raise Failure(exc.reason, f"throw refused ({exc.reason}): {exc}") from None
                if attempt < attempts - 1:
                    self.log("info", f"the refined decision's correction: {exc}; moving there")
                await self._arrive(traj, end)
                continue
            self.timing["refine_attempts"] = attempt + 1
            return plan, (t_request, t_answer, wall), planned, lead
        # the basket kept moving the start farther than a short lead reaches: the whole lead
        self.timing["refine_attempts"], self.timing["refine_fell_back"] = attempts, True
        self.log("info", f"{attempts} refined decisions did not fit: decided with the whole lead")
        plan, t_request, t_answer, wall = await self._decide(goal)
        planned = self._checked(
            self._throw_of, "the throw", planner, plan, t_request, self.lead_time, obstacle
        )
        return plan, (t_request, t_answer, wall), planned, self.lead_time

    def _throw_of(
        self,
        planner: MotionPlanner,
        plan: Decision,
        t_request: float,
        lead: float,
        obstacle,
        slack: float | None = None,
    ):
        """An answer's throw from where the arm is (``_throw_trajectory``: the kernel ``lead`` s
        after the request, or up to ``slack``, by default the answer's start_slack, sooner,
        within that lead), as (throw, its start, kernel start); raises PlanError."""
        if slack is None:
            # a slack that is not a number, or beyond the lead, is not taken
            slack = plan.start_slack if math.isfinite(plan.start_slack) else 0.0
        return self._throw_trajectory(
            planner,
            plan.params,
            plan.pan,
            t_request + lead,
            obstacle,
            min(max(slack, 0.0), lead),
        )

    def _estimate_mass(self, record, start: float):
        return estimate_held_mass(
            record,
            self.kernel.dh,
            self.gravity,
            start,
            self.robot.now(),
            int(self.param("min_wrench_samples")),
            self.kernel.tcp_offset,
        )

    def _log_measured(self) -> None:
        m = self.measured
        size = "not measured" if m.size is None else " x ".join(f"{v:.3f}" for v in m.size) + " m"
        width = "not measured" if m.grasp_width is None else f"{m.grasp_width:.3f} m"
        mass = "not measured" if m.held_mass is None else f"{m.held_mass:.3f} kg"
        samples = self.timing.get("wrench_samples")
        if samples and m.held_mass is not None:
            uncovered = self.timing.get("wrench_uncovered", 0.0)
            mass += f" ({samples} wrench samples, {uncovered:.2f} s of the move without one)"
        self.log("info", f"held object: size {size}, grasp width {width}, held mass {mass}")

    def _release_latency(self) -> float:
        """The latency the release is stamped by: measured at the grasp when calibration is on."""
        measured = self.gripper_latency
        if not self.param("gripper_latency_calibration") or measured is None:
            return self.trained_latency
        if measured > self.param("max_gripper_latency"):
            self.log(
                "warning",
                f"measured gripper latency {measured:.3f} s is above "
                f"max_gripper_latency: the trained {self.trained_latency:.3f} s is used",
            )
            return self.trained_latency
        return measured

    def _swing_correction(
        self,
        planner: MotionPlanner,
        goal: Goal,
        throw: Trajectory,
        start: float,
        params: KernelParams,
        pan: float,
        moving: bool,
        obstacle: Box | None,
        along_path: bool = False,
        decided: tuple[np.ndarray, np.ndarray] | None = None,
        open_at: float | None = None,
    ):
        """The swing correction (``swing_correction``) of a throw at a moving target, as
        ``_run``'s ``before_end``: ``swing_look_ahead`` before the turn's window (throw_core
        SwingCorrection) the world model is asked, and the throw replaced by one whose pan turns
        onto the target seen then; with ``decided`` (the basket the decision aimed at, at the
        kernel's start) the release moves too, to keep the decision's range, and the open
        command stamped for ``open_at`` is sent again, moved as much (timing
        ``release_shift``). A stale or lost target, a turn of nothing or one the planner
        refuses leave the throw as decided (timing ``swing``: what happened), and so does an aim
        that followed the basket's path (``along_path``: a to-and-fro basket's reversal, which a
        constant-velocity look would undo; results/refine/swing)."""
        self.timing["swing"] = "off"
        if not self.param("swing_correction") or not moving:
            return None
        if along_path:
            self.timing["swing"] = "off: the aim followed the basket's path"
            return None
        if not getattr(self.robot, "replaces_trajectories", False):
            self.timing["swing"] = "off: this robot cannot replace a playing trajectory"
            return None
        window = self.swing.window(params.t_r + self.trained_latency)
        if window is None:
            self.timing["swing"] = "release too early"
            return None
        kernel_start = start + throw.kernel_start

        async def correct(end: float) -> None:
            ask = kernel_start + window[0] - self.param("swing_look_ahead")
            wall = self._wall_timeout(max(0.0, ask - self.robot.now()))
            await self._wait(lambda: self.robot.now() >= ask, math.inf, wall)
            world = await self.robot.world_model(self.param("service_timeout"))
            if self.robot.now() >= kernel_start + window[1] - self.param("swing_look_ahead"):
                # too little of the window left for the replacement to reach the controller
                self.timing["swing"] = "not corrected: the world model came too late"
                return
            try:
                target = self._target(world, goal)
            except Failure as failure:
                self.timing["swing"] = f"not corrected: {failure.message}"
                return
            track = next(o for o in world.objects if o.id == (goal.target_id or world.basket_id))
            now = self.robot.now()
            # the range kept only when the decision's basket is known; the release not sooner
            # than a command sent now reaches the robot (start_margin)
            turn = self.swing.corrected(
                self.ballistic,
                params,
                pan,
                self.trained_latency,
                decided,
                (target, track.velocity),
                world.stamp - kernel_start,
                now + self.param("start_margin") - kernel_start,
            )
            self.timing["swing_turn"] = turn.pan - pan
            shift = turn.t_r - params.t_r
            turning = abs(turn.pan - pan) >= MIN_SWING_TURN
            if not turning and shift == 0.0:
                self.timing["swing"] = "no turn: the target is where the decision aimed"
                return
            if turning:
                # joined from what the controller commands now (interpolate_from_desired_state):
                # the throw as sent, so that the rest goes on without a step
                q_now, qd_now = throw.sample(now - start)
                try:
                    turned = planner.turned_throw(
                        throw, pan, turn.pan, turn.window, now - start, q_now, qd_now, self.held,
                        obstacle,
                    )  # fmt: skip
                except PlanError as exc:
                    self.timing["swing"] = f"refused ({exc.reason}): {exc}"
                    self.log("warning", f"swing correction refused ({exc.reason}): {exc}")
                    return
                self.robot.send_trajectory(turned, start, replacing=True)
                self.playing = turned
            self.timing["swing"] = "turned" if turning else "release moved"
            if shift != 0.0 and open_at is not None:
                self._move_release(open_at, shift)
            self.log(
                "info",
                f"swing correction: pan turned {turn.pan - pan:+.4f} rad onto the basket seen "
                f"{kernel_start + turn.window[1] - world.stamp:.3f} s before the release, the "
                f"release moved {self.timing.get('release_shift', 0.0):+.3f} s",
            )

        return correct

    def _seated(self, params: KernelParams, pan: float) -> KernelParams:
        """``params`` with the release moved for where the object sits in the hand: the policy
        learned with the training world's grasp, and a flat object is held farther out here
        (``seat_compensation``; Held.seats, throw_core.ballistic ``seat_release``; timing
        ``seat_shift``)."""
        seats = None if self.held is None else self.held.seats(self.cfg["robot"]["gripper"])
        if not self.param("seat_compensation") or seats is None:
            return params
        trained, held = seats
        t_r = self.ballistic.seat_release(params, pan, trained, held, self.trained_latency)
        self.timing["seat_shift"] = t_r - params.t_r
        if t_r != params.t_r:
            self.log(
                "info",
                f"the object sits {1000 * (held - trained):+.0f} mm farther out along the arm "
                f"than in training: release moved {t_r - params.t_r:+.3f} s",
            )
        return replace(params, t_r=t_r)

    def _move_release(self, open_at: float, shift: float) -> None:
        """The open command stamped for ``open_at`` sent again for ``shift`` s later (it calls
        the pending one off); refused, the first is sent again as it was (timing
        ``release_shift`` says which went out)."""
        try:
            self._release(open_at + shift)
        except Failure as exc:
            self.log("warning", f"the moved release was refused, it stays where it was: {exc}")
            self._release(open_at)
            return
        self.timing["release_shift"] = shift

    def _throw_trajectory(
        self,
        planner: MotionPlanner,
        params: KernelParams,
        pan: float,
        kernel_start: float,
        obstacle: Box | None,
        slack: float = 0.0,
    ) -> tuple[Trajectory, float, float]:
        """The wind-up and the kernel, stamped ``start_margin`` from now, as (trajectory, start,
        kernel start); planned again from a later start when planning ate into the margin's
        reserve. The kernel starts at ``kernel_start``, or up to ``slack`` s sooner (the policy's
        start_slack: a target at rest is where it was planned for at any start) when the
        shortest wind-up allows."""
        margin = self.param("start_margin")
        for _ in range(int(self.param("throw_plan_attempts"))):
            start = self.robot.now() + margin
            q_now, _ = self._arm()
            chosen = kernel_start
            if slack > 0:
                soonest = start + planner.shortest_windup(q_now, params, pan)
                chosen = min(kernel_start, max(kernel_start - slack, soonest))
            try:
                throw = planner.windup_and_kernel(
                    q_now, params, pan, chosen - start, held=self.held, obstacle=obstacle
                )
            except PlanError:
                if chosen == kernel_start:
                    raise
                chosen = kernel_start  # the sooner wind-up refused: the one of the whole lead
                throw = planner.windup_and_kernel(
                    q_now, params, pan, chosen - start, held=self.held, obstacle=obstacle
                )
            if self.robot.now() < start - self.param("start_margin_reserve") * margin:
                self.throw_from = q_now  # where the arm stands while none of it has played
                return throw, start, chosen
        raise PlanError("too_fast", "could not get the throw out within its start margin")

    async def _decide(
        self, goal: Goal, lead: float | None = None, start: tuple[float, float] | None = None
    ) -> tuple[Decision, float, float, float]:
        """Ask the policy, the kernel to start ``lead`` s after the request (None: the whole lead
        time, the policy's default), ``start``: (the shoulder's j_i the arm will be at, how far
        from it the wind-up reaches, rad) of a refining decision (None: from anywhere); a
        refusal time may lift (RETRIED_BY: a transient one for ``transient_wait``, a basket
        outside the envelope for ``envelope_wait`` s) is asked again every
        ``decision_retry_wait``. Each wait's time runs from its first answer: a stale world
        model after seconds of waiting for a predictable basket gets its own ``transient_wait``.
        A transient one's runs over consecutive transient answers only (CONSECUTIVE_WAITS): a
        frame late now and another seconds of waiting later are two, each with its whole
        ``transient_wait`` (a hand run lost 1 throw in 100 so). Returns (plan, request time,
        answer time, wall seconds of the call)."""
        first: dict[str, float] = {}  # wait setting -> when the policy first answered for it
        while True:
            t_request, wall = self.robot.now(), self.wall_clock()
            plan = await self.robot.plan_throw(
                goal.object_id,
                goal.target_id,
                self.measured,
                self.param("service_timeout"),
                0.0 if lead is None else lead,
                start,
            )
            t_answer, wall = self.robot.now(), self.wall_clock() - wall
            if plan.success:
                return plan, t_request, t_answer, wall
            wait = RETRIED_BY.get(plan.reason)
            for other in CONSECUTIVE_WAITS - {wait}:
                first.pop(other, None)  # that wait's run of refusals is over
            if wait is None:
                break
            since = first.setdefault(wait, t_request)
            if t_answer - since >= self.param(wait):
                break
            self.log("info", f"policy refused ({plan.message}): asking again")
            await self._sleep(self.param("decision_retry_wait"))
        # check(): an unknown code is a bug (the policy checks its codes), not a refusal
        raise Failure(check(plan.reason), f"the policy refused: {plan.message}")

    # --- world model --------------------------------------------------------------------------
    @staticmethod
    def _checked(function, what: str, *args, **kwargs):
        """function(*args, **kwargs); a PlanError ends the goal with its code."""
        try:
            return function(*args, **kwargs)
        except PlanError as exc:
            raise Failure(exc.reason, f"{what} refused ({exc.reason}): {exc}") from None

    async def _fresh_world_model(self) -> World:
        """The world model, asked for again every ``decision_retry_wait`` while it is older than
        the limit, for up to ``transient_wait`` s (a perception starting or catching up, as the
        policy's stale refusals are retried); then the stale_world_model failure."""
        first = self.robot.now()
        while True:
            world = await self.robot.world_model(self.param("service_timeout"))
            age = self.robot.now() - world.stamp
            if age <= self.world_model_max_age or self.robot.now() - first >= self.param(
                "transient_wait"
            ):
                return world
            self.log("info", f"the world model is {age:.3f} s old: asking again")
            await self._sleep(self.param("decision_retry_wait"))

    def _fresh(self, world: World) -> None:
        age = self.robot.now() - world.stamp
        limit = self.world_model_max_age
        if age > limit:
            raise Failure(
                "stale_world_model", f"the world model is {age:.3f} s old (limit {limit} s)"
            )

    def _target(self, world: World, goal: Goal) -> np.ndarray:
        """The target's position: the tracked basket, or the track goal.target_id."""
        self._fresh(world)
        target_id = goal.target_id or world.basket_id
        target = next((o for o in world.objects if o.id == target_id), None) if target_id else None
        if target is None:
            if goal.target_id:
                raise Failure("no_such_target", f"no track has id {goal.target_id}")
            raise Failure("basket_not_tracked", "the world model has no basket")
        if not target.tracked or (target_id == world.basket_id and not world.basket_tracked):
            raise Failure("basket_not_tracked", f"the target (id {target.id}) is not seen now")
        return np.asarray(target.position, dtype=float)

    @staticmethod
    def _obstacle(world: World) -> Box | None:
        obstacle = next((o for o in world.objects if o.label == "obstacle" and o.tracked), None)
        if obstacle is None:
            return None
        return Box(
            np.asarray(obstacle.position, float),
            np.asarray(obstacle.size, float),
            np.asarray(obstacle.orientation, float),
        )

    def _object(self, world: World, goal: Goal) -> tuple[ObjectView, str]:
        """The object to pick: goal.object_id, or the graspable track seen now, lowest id first."""
        objects = [o for o in world.objects if o.label not in NOT_OBJECTS]
        if goal.object_id:
            chosen = next((o for o in objects if o.id == goal.object_id), None)
            if chosen is None:
                raise Failure("not_graspable", f"no graspable track has id {goal.object_id}")
        else:
            candidates = sorted(
                (o for o in objects if o.tracked and self._graspable(o) is None),
                key=lambda o: o.id,
            )
            if not candidates:
                why = "; ".join(
                    f"{o.label} {o.id}: {self._graspable(o) or 'not seen now'}" for o in objects
                )
                raise Failure(
                    "no_graspable_object",
                    f"no graspable object in the world model ({why or 'no objects'})",
                )
            chosen = candidates[0]
        why_not = self._graspable(chosen)
        if why_not is not None:
            raise Failure(
                "not_graspable", f"{chosen.label} {chosen.id} cannot be picked: {why_not}"
            )
        view = ObjectView(
            np.asarray(chosen.position, float),
            np.asarray(chosen.size, float),
            np.asarray(chosen.grasp_position, float),
            np.asarray(chosen.grasp_orientation, float),
        )
        return view, f"{chosen.label} (id {chosen.id})"

    def _graspable(self, track: Track) -> str | None:
        """None when the track can be picked, else why not."""
        if float(np.linalg.norm(track.grasp_orientation)) < 0.5:
            return "no grasp pose"
        width, limit = float(min(track.size[0], track.size[1])), self.param("max_graspable_width")
        if width > limit:
            return f"{width:.3f} m wide, over {limit} m"
        if math.hypot(track.grasp_position[0], track.grasp_position[1]) > self.param(
            "reach_radius"
        ):
            return "out of reach"
        return None

    # --- the robot ----------------------------------------------------------------------------
    def _arm(self) -> tuple[np.ndarray, np.ndarray]:
        state = self.robot.joint_state()
        if state is None:
            raise Failure("no_joint_states", "no joint states received: is the robot running?")
        return np.asarray(state.q, float), np.asarray(state.qd, float)

    def _opening(self) -> float | None:
        try:
            state = self.robot.joint_state()
        except Failure:
            return None
        return None if state is None else state.opening

    def _gripper(
        self, opening: float, at: float | None = None, movable: bool = False, withhold=None
    ) -> None:
        effort = float(self.param("gripper_effort"))
        if movable:
            self.robot.send_gripper(float(opening), effort, at, movable=True)
        elif withhold is not None:
            self.robot.send_gripper(float(opening), effort, at, withhold=withhold)
        else:
            self.robot.send_gripper(float(opening), effort, at)

    def _release(self, at: float) -> None:
        """The throw's open, timed for ``at``; withheld at its send by a robot that times it
        itself when the arm still stands at the throw's start, at rest (the throw's goal
        rejected, and the rejection not yet known: rclpy has delivered goal answers 1.2 s late):
        the object is not dropped from the ready pose, and the throw can be made again. Both
        count: the kernel swings back through the ready pose, and may release there."""
        travel = float(self.param("release_guard_travel"))
        still = float(self.param("settled_speed"))
        start = self.throw_from

        def standing() -> str | None:
            where = self._off_start(start)
            if where is None or where[0] > travel or where[1] >= still:
                return None
            off, speed = where
            return (
                f"the arm stood {off:.4f} rad from the throw's start at the release, moving at "
                f"{speed:.3f} rad/s"
            )

        self._gripper(self.param("gripper_open"), at=at, withhold=standing)

    def _wall_timeout(self, sim_seconds: float) -> float:
        """Wall seconds a wait of ``sim_seconds`` may take before the sim counts as stopped."""
        return self.param("wall_timeout_base") + self.param("wall_timeout_per_sim_s") * sim_seconds

    async def _wait(
        self, done: Callable[[], bool], sim_deadline: float, wall_timeout: float
    ) -> bool:
        """True once done(), False at a deadline; a protective stop or a cancel raises Failure."""

        def finished() -> bool:
            return self.stop_requested or done() or self.is_cancelled()

        await self.robot.wait(finished, sim_deadline, wall_timeout)
        if self.stop_requested:
            raise Failure("protective_stop", "protective stop")
        if done():
            return True
        if self.is_cancelled():
            raise Failure("cancelled", "the goal was cancelled")
        return False

    async def _sleep(self, seconds: float) -> None:
        end = self.robot.now() + seconds
        await self._wait(lambda: self.robot.now() >= end, math.inf, self._wall_timeout(seconds))

    async def _move(self, planner: MotionPlanner, name: str, target, **checks) -> None:
        """A checked move from where the arm is now to ``target``, executed and waited for."""
        q_now, _ = self._arm()
        traj = self._checked(planner.move, name, name, q_now, target, **checks)
        await self._run(traj)

    async def _run(
        self,
        traj: Trajectory,
        stamp: float | None = None,
        release_at: float | None = None,
        close_at: float | None = None,
        before_end=None,
    ):
        """Play a trajectory and wait until the arm arrived; ``release_at``: the gripper open
        command, stamped to act then, goes out with it; ``close_at``: the close (a robot that
        times the command itself may move it later); ``before_end``: a coroutine function of the
        planned end, awaited while the arm moves (the early decision); returns its result."""
        end = self._send(traj, stamp, release_at, close_at)
        result = None if before_end is None else await before_end(end)
        await self._arrive(traj, end)
        return result

    def _send(
        self,
        traj: Trajectory,
        stamp: float | None = None,
        release_at: float | None = None,
        close_at: float | None = None,
    ) -> float:
        """Send a trajectory (with ``_run``'s gripper commands); returns its planned end."""
        start = self.robot.now() if stamp is None else stamp
        self.robot.send_trajectory(traj, stamp)
        self.playing = traj  # what the arm must arrive at: before_end may replace it
        if release_at is not None:
            self._release(release_at)
            self.release_scheduled = True
        if close_at is not None:
            self._gripper(0.0, at=close_at, movable=True)
        return start + traj.duration

    async def _arrive(self, traj: Trajectory, end: float, result: bool = True) -> None:
        """Wait until the arm arrived at the end of ``traj`` (or of its replacement), planned
        for ``end``: there and settled (joint states), and the controller's result says it
        finished; without ``result``, not that (a refining decision's correction: the result
        comes ~0.08 s later, out of the short lead's wind-up). Raises the controller's failure,
        or motion_failed when it does not arrive."""
        tolerance = self.param("position_tolerance")
        settled = self.param("settled_speed")

        def arrived() -> bool:
            if self.robot.trajectory_failure() is not None:
                return True  # the controller refused or aborted it: ends the wait, raised below
            if self.robot.now() < end or (result and not self.robot.trajectory_finished()):
                return False
            try:
                state = self.robot.joint_state()
            except Failure:
                return False
            if state is None or state.stamp < end:
                return False
            # at the end of the trajectory sent, or of its replacement (a rejected replacement
            # leaves the first playing)
            off = min(np.max(np.abs(state.q - t.end)) for t in (traj, self.playing))
            return bool(off < tolerance and np.max(np.abs(state.qd)) < settled)

        timeout = self.param("motion_timeout")
        done = await self._wait(arrived, end + timeout, self._wall_timeout(traj.duration))
        failure = self.robot.trajectory_failure()
        if failure is not None:
            raise failure
        if not done:
            q, _ = self._arm()
            raise Failure(
                "motion_failed",
                f"{traj.name} did not arrive: "
                f"{np.degrees(np.max(np.abs(q - self.playing.end))):.1f} deg off "
                f"{timeout} s after its planned end",
            )
