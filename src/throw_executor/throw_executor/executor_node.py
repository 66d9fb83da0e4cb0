"""executor_node: grasps a tracked object and throws it (ROS adapter of sequence.ThrowSequence).

Serves the /throw_object action (throw_interfaces/action/ThrowObject). The sequence itself --
pick, lift, ready pose, decision, throw, home, cancel and protective stop -- is the ROS-free
``ThrowSequence`` (sequence.py). This node is its ``Robot``: it publishes
trajectory_msgs/JointTrajectory on /arm/joint_trajectory and GripperCommand on /gripper/command
(the throw's open stamped to act at kernel_start + t_r + the trained latency - the latency
measured at the grasp: the sim's gripper acts on the stamp to the physics step, however late this
process gets the CPU), reads /joint_states and /clock, calls /world_model and /plan_throw, serves
/protective_stop, and maps the sequence's phases to feedback (planning | grasping | lifting |
aiming | throwing | returning) and its outcome to the result (``reason`` a
throw_core.reasons code). While the sequence weighs the held object it records the wrist F/T
sensor (/force_torque_sensor_broadcaster/wrench, in both profiles: sim_node and a UR driver
publish it) and the joint states; the /plan_throw request carries the object as measured
(``plan_request``: what was not measured goes as PlanThrow's "not measured"). Every wait is on
the sim clock with a wall-clock watchdog; the execute callback is a coroutine on a reentrant
callback group, so waiting never blocks the callbacks it waits for (one thread is enough, as
main() spins it; a MultiThreadedExecutor works too).
Parameters: the ``SPECS`` table below, their defaults in config/executor_node.yaml only.

``hardware: ur`` swaps the sim's topics for a real cell's interfaces: ur_robot.UrRobot is then the
sequence's Robot (FollowJointTrajectory and GripperCommand actions, speed scaling); this node
keeps the clock, the joint states, the services, the waits and the action.
"""

from __future__ import annotations

import math
import threading
import time
from typing import Callable

import numpy as np
from rcl_interfaces.msg import SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rclpy.node import Node
from rclpy.qos import QoSProfile, QoSReliabilityPolicy
from rclpy.task import Future
from geometry_msgs.msg import WrenchStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from throw_interfaces.action import ThrowObject
from throw_interfaces.msg import GripperCommand
from throw_interfaces.srv import GetWorldModel, PlanThrow
from throw_core.node_main import run_node
from throw_core.config import load_config
from throw_core.parameters import Spec, declare_all
from throw_core.reasons import Failure
from throw_core.ros_time import to_duration, to_seconds, to_time
from throw_core.ur_cell import WRENCH_TOPIC, FingerMap

from .planning import Trajectory
from .sequence import (
    PHASES,
    ArmState,
    Decision,
    Goal,
    ObjectMeasurement,
    ThrowSequence,
    Track,
    World,
)

from .wrench import WrenchRecord

# The wrist F/T sensor of a UR (ur_robot_driver's force_torque_sensor_broadcaster) and sim_node.
# tool0 = the DH flange frame; the real driver says tool0_controller, the same frame while the
# pendant's TCP offset is zero (docs/interfaces.md). Another frame's forces are not used.
WRENCH_FRAMES = ("tool0", "tool0_controller")
RECORD_LIMIT = 20000  # samples of each stream a recording keeps (~2.8 min at 120 Hz)

# What each parameter is; the values live in config/executor_node.yaml only.
SPECS: dict[str, Spec] = {
    "hardware": Spec(
        "the robot interfaces: sim (the simulator's topics, stamped gripper command) or ur (a "
        "UR driver's FollowJointTrajectory, a Robotiq GripperCommand action, speed scaling)",
        choices=("sim", "ur"),
        read_only=True,
    ),
    "finger_joints": Spec(
        "the finger joints of /joint_states (opening = offset + scale x their sum)", read_only=True
    ),
    "finger_opening_offset": Spec(
        "m, opening between the pads at zero finger joint positions", -1.0, 1.0, read_only=True
    ),
    "finger_opening_scale": Spec(
        "m of opening per unit of the finger joints' summed position (not 0)",
        -10.0,
        10.0,
        read_only=True,
    ),
    "speed_scaling_full": Spec(
        "ur: the speed scaling topic's value at full speed (a throw is refused below it)",
        0.01,
        1000.0,
    ),
    "release_wake_early": Spec(
        "ur: wall s before the release moment its thread wakes to spin on the clock", 0.0, 0.05
    ),
    "release_thread_priority": Spec(
        "ur: SCHED_FIFO priority (1-99) the release thread asks for; 0: none. Not permitted "
        "(no root / CAP_SYS_NICE / rtprio limit): release_thread_nice, with a warning",
        0,
        99,
        integer=True,
    ),
    "release_thread_nice": Spec(
        "ur: nice value the release thread asks for when the real-time policy is off or not "
        "permitted (-20..19; 0: unchanged)",
        -20,
        19,
        integer=True,
    ),
    "gripper_send_min_lead": Spec(
        "ur: wall s the grasp's timed close is at least sent ahead of now (a sooner moment, "
        "from a stale clock, is moved to it rather than refused as past)",
        0.0,
        1.0,
    ),
    "clock_map_recent": Spec(
        "ur: wall s of the newest /clock ticks the sim-to-wall map takes its offset from (0: all "
        "of its 2 s window); a sim lagging its real-time factor is followed",
        0.0,
        2.0,
    ),
    "start_margin": Spec(
        "s between the decision's arrival and the throw trajectory's stamp", 0.0, 0.5
    ),
    "start_margin_reserve": Spec(
        "share of start_margin that must be left after planning the "
        "throw, else it is planned again from a later start",
        0.0,
        1.0,
    ),
    "throw_plan_attempts": Spec(
        "times the throw is planned from a later start before it counts as too_fast",
        1,
        10,
        integer=True,
    ),
    "trajectory_rate": Spec("Hz, samples of every trajectory", 10.0, 500.0),
    "speed_fraction": Spec(
        "share of the joint speed limit for every move but wind-up and kernel", 0.05, 1.0
    ),
    "windup_speed_fraction": Spec("share of the joint speed limit for the wind-up", 0.05, 1.0),
    "acceleration_limit": Spec(
        "rad/s^2 per joint (arm order, six positive numbers): every move but the kernel is "
        "time-optimal under it and the speed limits, and is checked against it"
    ),
    "min_move_duration": Spec("s, the shortest move", 0.05, 5.0),
    "blend_lift": Spec(
        "true: the lift and a direct move to the ready pose run as one trajectory (false: two, "
        "with a stop at the pre-grasp)"
    ),
    "fresh_clock_after": Spec(
        "wall s: a pick planned in longer than this waits for a clock tick from after it "
        "before its first move (the clock stood while it planned)",
        0.0,
        10.0,
    ),
    "flipped_wrist_grasp": Spec(
        "true: the grasp also on the wrist-flipped branch (no 180 deg wrist-2 turn), the "
        "fastest solution taken; false: only the elbow-up, wrist-down branch"
    ),
    "close_during_descent": Spec(
        "true: the close is stamped to act when the descent is planned to end; false: once "
        "the descent has arrived"
    ),
    "pregrasp_height": Spec("m above the grasp pose for the approach and the lift", 0.03, 0.5),
    "transit_height": Spec(
        "m, TCP height over the object on the way around the obstacle", 0.1, 1.2
    ),
    "table_clearance": Spec(
        "m the wrist points, TCP and held object keep above the table", 0.0, 0.3
    ),
    "obstacle_margin": Spec("m between the obstacle and the arm (link radius added)", 0.0, 0.5),
    "aligned_grasp_tolerance": Spec(
        "m: a footprint whose sides differ by at most this is also grasped with the fingers "
        "opening along the obstacle's faces when perception's grasp is blocked; 0: never",
        0.0,
        0.1,
    ),
    "gripper_open": Spec("m between the pads when open", 0.0, 0.14),
    "gripper_effort": Spec("N, grasp force", 0.0, 500.0),
    "grasp_settle": Spec(
        "s of sim time after the close acts by which the grasp is checked at the latest", 0.05, 5.0
    ),
    "min_weighing_time": Spec(
        "s: the move that ends the held mass's weighing window lasts at least this long "
        "(from the window's start)",
        0.0,
        10.0,
    ),
    "grasp_still_time": Spec(
        "s the fingers, having moved, stand still before the grasp is checked", 0.0, 1.0
    ),
    "min_grasp_opening": Spec(
        "m: pads closer than this after closing = nothing grasped", 0.0, 0.14
    ),
    "max_graspable_width": Spec(
        "m: objects wider than this (short side) are not picked", 0.0, 0.14
    ),
    "reach_radius": Spec("m from the base axis: objects beyond are not picked", 0.1, 2.0),
    "position_tolerance": Spec(
        "rad: a move is done when every joint is this close to its end", 0.001, 0.5
    ),
    "settled_speed": Spec("rad/s: and every joint slower than this", 0.001, 1.0),
    "motion_timeout": Spec(
        "s of sim time after a move's planned end before it has failed", 0.1, 30.0
    ),
    "wall_timeout_base": Spec(
        "s of wall time any wait may take beyond its sim duration's share (the sim clock stopped)",
        1.0,
        600.0,
    ),
    "wall_timeout_per_sim_s": Spec(
        "wall s per sim s of a wait before the sim counts as stopped", 1.0, 100.0
    ),
    "stop_time": Spec("s in which a cancelled goal brings the arm to rest", 0.05, 2.0),
    "service_timeout": Spec("s of wall time for /world_model and /plan_throw", 0.1, 120.0),
    "decide_before_ready": Spec(
        "s before the move to the ready pose is planned to end that the decision is asked (the "
        "answer is there when the arm arrives; 0: asked at the ready pose)",
        0.0,
        1.0,
    ),
    "refine_lead": Spec(
        "s from the refining decision to the kernel's start (a moving basket: the first decision "
        "sets the throw's start pose, the arm goes there, the policy is asked again with this "
        "lead); 0: off, one decision with the whole lead",
        0.0,
        1.0,
    ),
    "refine_ask_ahead": Spec(
        "s before the move to the throw's start pose is planned to end that the refining "
        "decision is asked",
        0.0,
        0.5,
    ),
    "seat_compensation": Spec(
        "true: the release moves to make up for where the object sits in the hand, farther out "
        "along the arm than the policy learned with for a flat object held by the top of its "
        "sides (throw.yaml stack.seat_max_release_shift: how far)"
    ),
    "swing_correction": Spec(
        "true: a moving basket is looked at again during the swing, the pan turned onto it and "
        "the release moved to keep the range (throw.yaml swing_correction: when, how far), the "
        "throw's trajectory replaced and the open command sent again while it plays"
    ),
    "swing_look_ahead": Spec(
        "s before the swing correction's turn begins that the world model is asked (the "
        "replacement must reach the controller before the turn)",
        0.0,
        0.3,
    ),
    "refine_attempts": Spec(
        "refining decisions per throw: one whose correction does not fit refine_lead moves the "
        "arm to its own start pose and asks again, this many times in all",
        1,
        20,
        integer=True,
    ),
    "release_guard_travel": Spec(
        "rad: the throw's timed open is withheld when the arm stands within this of the throw's "
        "start at its send, slower than settled_speed (the throw is not playing)",
        0.0,
        0.1,
    ),
    "throw_rejected_retries": Spec(
        "times a throw the controller rejected before the arm moved is thrown again (the "
        "object kept in the hand, a fresh decision)",
        0,
        5,
        integer=True,
    ),
    "decision_retries": Spec(
        "times an answer too late for the wind-up is asked again", 0, 100, integer=True
    ),
    "transient_wait": Spec(
        "s of sim time a transient refusal of the policy (basket missed, world "
        "model late) is asked again for",
        0.0,
        30.0,
    ),
    "decision_retry_wait": Spec("s of sim time before asking again", 0.0, 2.0),
    "envelope_wait": Spec(
        "s of sim time a basket predicted outside the envelope is waited for", 0.0, 30.0
    ),
    "predictable_wait": Spec(
        "s of sim time a basket too uncertain at the landing (manoeuvring) is waited for",
        0.0,
        30.0,
    ),
    "gripper_latency_calibration": Spec(
        "stamp the release by the gripper latency measured at "
        "the grasp (else by the one the policy was trained with)"
    ),
    "gripper_command_lead": Spec(
        "s the grasp's close is stamped ahead, so it arrives before its "
        "stamp and the fingers are seen standing until it acts (the "
        "latency measurement)",
        0.0,
        1.0,
    ),
    "max_gripper_latency": Spec(
        "s: a measured latency above this is not used (the trained one is)", 0.0, 1.0
    ),
    "min_wrench_samples": Spec(
        "wrist F/T samples the held mass needs over the lift to the ready pose (fewer: the mass "
        "is sent as not measured)",
        1,
        100000,
        integer=True,
    ),
    "rest_weighing_time": Spec(
        "s of sim time the held object is weighed again standing at the ready pose when the "
        "move's window had fewer than min_wrench_samples (0: not weighed again)",
        0.0,
        5.0,
    ),
}
WATCHDOG_PERIOD = {True: 0.05, False: 0.005}  # s of wall time, on sim time / off it


class _Wait:
    """A condition a coroutine waits for; resolved from the clock, joint state or watchdog
    callbacks with True (done) or False (a deadline passed)."""

    def __init__(self, done: Callable[[], bool], sim_deadline: float, wall_deadline: float):
        self.done, self.sim_deadline, self.wall_deadline = done, sim_deadline, wall_deadline
        self.future = Future()


class ExecutorNode(Node):
    """The /throw_object action server and the sequence's Robot over ROS topics and services."""

    # the sim profile's /arm/joint_trajectory starts a trajectory stamped in the past on arrival:
    # no swing correction there (sequence.Robot)
    replaces_trajectories = False

    def __init__(self, **kwargs):
        super().__init__("executor_node", **kwargs)
        declare_all(self, SPECS)
        self.busy = False
        self.use_sim_time = bool(self.get_parameter("use_sim_time").value)  # read on every tick
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.cfg = load_config()
        self.joint_names = list(self.cfg["robot"]["ur5e"]["joint_names"])
        self.hardware = self._p("hardware")
        self.fingers = FingerMap(
            tuple(self._p("finger_joints")),
            self._p("finger_opening_offset"),
            self._p("finger_opening_scale"),
        )
        if self.fingers.scale == 0.0:
            raise ValueError("finger_opening_scale must not be 0")
        self.group = ReentrantCallbackGroup()
        self.lock = threading.Lock()
        self.waits: list[_Wait] = []
        self.joint_state_msg: JointState | None = None
        self.joint_state_time = -math.inf
        self.sim_now: float | None = None
        self.finger_listener: Callable[[float, float | None], None] | None = None
        # clock ticks seen during the throw, the largest wall gap between them, the last wall time
        self.clock_stats = [0, 0.0, -math.inf]
        self.clock_listener: Callable[[float, float], None] | None = None  # (sim, monotonic)
        self.gripper_sent: float | None = None  # sim s the last gripper command acts from
        self.wrench_record: WrenchRecord | None = None  # while the sequence weighs the object
        self.wrench_frames_refused: set[str] = set()
        if self.hardware == "ur":
            from .ur_robot import UrRobot  # the control_msgs actions: the ur profile only

            self.robot = UrRobot(self)
        else:
            self.robot = self
            self.trajectory_pub = self.create_publisher(
                JointTrajectory, "/arm/joint_trajectory", 10
            )
            self.gripper_pub = self.create_publisher(GripperCommand, "/gripper/command", 10)
        self.sequence = ThrowSequence(self.robot, self.cfg, self._p, log=self._log)
        self.lead_time = self.sequence.lead_time
        self.trained_latency = self.sequence.trained_latency

        # Only the newest clock tick and joint state matter: a queue of old ones would make the
        # executor act on a lagging clock (a late release) when its callbacks fall behind.
        latest = QoSProfile(depth=1, reliability=QoSReliabilityPolicy.BEST_EFFORT)
        self.create_subscription(
            JointState, "/joint_states", self._on_joint_state, latest, callback_group=self.group
        )
        self.create_subscription(
            Clock, "/clock", self._on_clock, latest, callback_group=self.group
        )
        # Every sample counts for the held mass (each force is turned by the joint state of its
        # time): queues, not only the newest, deep enough for 2 s of a UR's 500 Hz (8 s of the
        # sim's 120 Hz) while this node's executor is busy; a second /joint_states subscription
        # for the record (the one above keeps only the newest; in a busy stretch it left 47 of
        # 136 forces without a joint state, the mass unmeasured). Best effort takes a reliable
        # publisher (sim_node, the UR broadcasters) as well as a best-effort one.
        record_qos = QoSProfile(depth=1000, reliability=QoSReliabilityPolicy.BEST_EFFORT)
        self.create_subscription(
            WrenchStamped, WRENCH_TOPIC, self._on_wrench, record_qos, callback_group=self.group
        )
        self.create_subscription(
            JointState,
            "/joint_states",
            self._on_recorded_joint_state,
            record_qos,
            callback_group=self.group,
        )
        self.world_client = self.create_client(
            GetWorldModel, "/world_model", callback_group=self.group
        )
        self.plan_client = self.create_client(PlanThrow, "/plan_throw", callback_group=self.group)
        # A protective stop: the running goal ends at once, the arm holds where it is and a
        # scheduled open is called off (the object stays in the hand).
        self.create_service(
            Trigger, "/protective_stop", self._on_protective_stop, callback_group=self.group
        )
        self.action_server = ActionServer(
            self,
            ThrowObject,
            "/throw_object",
            execute_callback=self._execute,
            goal_callback=self._on_goal,
            cancel_callback=self._on_cancel,
            callback_group=self.group,
        )
        # Wall-clock watchdog: the timeouts when the sim clock stops, cancel and stop requests.
        self.watchdog = self.create_timer(
            WATCHDOG_PERIOD[self.use_sim_time],
            self._check_waits,
            callback_group=self.group,
            clock=RosClock(clock_type=ClockType.STEADY_TIME),
        )
        self.get_logger().info(
            f"executor_node up: serving /throw_object (lead time {self.lead_time} s, hardware "
            f"{self.hardware})"
        )

    def destroy_node(self) -> None:
        """Call a pending timed gripper command off and destroy the action clients (ur) and the
        action server (Node.destroy_node leaves them), then destroy the node."""
        if self.robot is not self:
            self.robot.destroy()
        self.action_server.destroy()
        super().destroy_node()

    @property
    def last_throw(self) -> dict:
        """Timings of the last goal (sim seconds), for tests and logs."""
        return self.sequence.timing

    # --- parameters -----------------------------------------------------------------------------
    def _p(self, name: str):
        return self.get_parameter(name).value

    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            if p.name in SPECS:
                why = SPECS[p.name].check(p.name, p.value)
                if why is not None:
                    return SetParametersResult(successful=False, reason=why)
            if p.name == "use_sim_time" and self.busy:
                return SetParametersResult(successful=False, reason="not while a goal runs")
        for p in params:
            if p.name == "use_sim_time":
                self.use_sim_time = bool(p.value)
        return SetParametersResult(successful=True)

    def _log(self, level: str, text: str) -> None:
        # one call site per severity: rclpy refuses a call site whose severity changes between
        # calls ("Logger severity cannot be changed between calls")
        logger = self.get_logger()
        if level == "error":
            logger.error(text)
        elif level == "warning":
            logger.warning(text)
        else:
            logger.info(text)

    # --- Robot (sequence.Robot) -----------------------------------------------------------------
    def now(self) -> float:
        """The newest sim time seen on /clock (the node's clock off sim time)."""
        if self.use_sim_time:
            return self.sim_now if self.sim_now is not None else -math.inf
        return self.get_clock().now().nanoseconds * 1e-9

    def joint_state(self) -> ArmState | None:
        """The newest /joint_states in the arm's joint order, with the pads' opening."""
        msg = self.joint_state_msg
        return None if msg is None else self._arm_state(msg)

    def _arm_state(self, msg: JointState) -> ArmState:
        """A /joint_states message in the arm's joint order, with the pads' opening."""
        try:
            index = [msg.name.index(n) for n in self.joint_names]
        except ValueError:
            raise Failure(
                "no_joint_states", f"/joint_states lacks the arm joints {self.joint_names}"
            ) from None
        q = np.array([msg.position[i] for i in index], dtype=float)
        qd = (
            np.array([msg.velocity[i] for i in index], dtype=float)
            if len(msg.velocity) == len(msg.name)
            else np.zeros(6)
        )
        return ArmState(to_seconds(msg.header.stamp), q, qd, self._finger_opening(msg))

    def send_trajectory(
        self, traj: Trajectory, start: float | None = None, replacing: bool = False
    ) -> None:
        """Publish on /arm/joint_trajectory; a zero stamp starts it on arrival (``replacing``:
        never asked here, replaces_trajectories being False)."""
        msg = JointTrajectory(joint_names=self.joint_names)
        if start is not None:
            msg.header.stamp = to_time(start)
        msg.points = [
            JointTrajectoryPoint(
                positions=[float(v) for v in q],
                velocities=[float(v) for v in qd],
                time_from_start=to_duration(t),
            )
            for t, q, qd in traj.points()
        ]
        self.trajectory_pub.publish(msg)

    def send_gripper(
        self,
        opening: float,
        effort: float,
        at: float | None = None,
        movable: bool = False,
        withhold=None,
    ) -> None:
        """Publish on /gripper/command, stamped to act at ``at`` (sim s) when given (``movable``,
        ``withhold``: the ur profile's; a stamp is never late here, and the sim acts on it
        without asking)."""
        msg = GripperCommand(position=float(opening), max_effort=float(effort))
        if at is not None:
            msg.header.stamp = to_time(at)
        self.gripper_pub.publish(msg)
        self.gripper_sent = self.now() if at is None else float(at)

    def gripper_sent_at(self) -> float | None:
        """The last command's stamp (the sim's gripper acts on it), else when it was published."""
        return self.gripper_sent

    def release_withheld(self) -> None:
        """None: a stamped command is never withheld."""
        return None

    def trajectory_finished(self) -> bool:
        """Always: /arm/joint_trajectory reports nothing (the joint state says it arrived)."""
        return True

    def trajectory_failure(self):
        """None: a topic has no result (the sim checks a trajectory and logs a refusal)."""
        return None

    def check_throw(self, strict: bool) -> None:
        """Nothing to check: the sim plays every trajectory at full speed."""

    def watch_fingers(self, listener) -> None:
        """Feed every joint state's (stamp, opening) to ``listener`` (None: stop)."""
        self.finger_listener = listener

    def start_wrench_record(self) -> None:
        """Keep every /force_torque_sensor_broadcaster/wrench force and /joint_states from now."""
        self.wrench_record = WrenchRecord()

    def stop_wrench_record(self) -> WrenchRecord:
        """Stop keeping them; what was kept (empty when nothing was recording)."""
        record, self.wrench_record = self.wrench_record, None
        return record if record is not None else WrenchRecord()

    async def wait(self, done, sim_deadline: float, wall_timeout: float) -> bool:
        """Wait until done() (checked on every clock tick, joint state and watchdog tick)."""
        w = _Wait(done, sim_deadline, time.monotonic() + wall_timeout)
        with self.lock:
            self.waits.append(w)
        self._check_waits()
        return await w.future

    async def world_model(self, wall_timeout: float) -> World:
        """/world_model as a sequence.World."""
        msg = await self._call(
            self.world_client, GetWorldModel.Request(), "/world_model", wall_timeout
        )
        return World(
            to_seconds(msg.header.stamp),
            [_track(o) for o in msg.objects],
            int(msg.basket_id),
            bool(msg.basket_tracked),
        )

    async def plan_throw(
        self,
        object_id: int,
        target_id: int,
        measured: ObjectMeasurement,
        wall_timeout: float,
        lead_time: float = 0.0,
        start: tuple[float, float] | None = None,
    ) -> Decision:
        """/plan_throw with the held object as measured, as a sequence.Decision; ``lead_time``:
        s from the request to the kernel's start (0: the policy's default, the whole lead);
        ``start``: a refining decision's (start_shoulder, start_reach), None: any start."""
        request = plan_request(object_id, target_id, measured)
        request.lead_time = float(lead_time)
        if start is not None:
            request.start_shoulder, request.start_reach = (float(v) for v in start)
        plan = await self._call(self.plan_client, request, "/plan_throw", wall_timeout)
        return Decision(
            bool(plan.success),
            plan.reason,
            plan.message,
            float(plan.j_i),
            float(plan.j_f),
            float(plan.tau),
            float(plan.t_r),
            float(plan.pan),
            float(plan.start_slack),
            bool(plan.aimed_along_path),
            np.asarray(plan.state, dtype=float) if len(plan.state) else None,
        )

    async def _call(self, client, request, name: str, timeout: float):
        if not client.service_is_ready():
            if not await self.wait(client.service_is_ready, math.inf, timeout):
                raise Failure("service_unavailable", f"the {name} service is not available")
        future = client.call_async(request)
        if not await self.wait(future.done, math.inf, timeout):
            client.remove_pending_request(future)
            raise Failure("service_unavailable", f"no answer from {name} within {timeout} s")
        return future.result()

    # --- callbacks ------------------------------------------------------------------------------
    def _on_clock(self, msg: Clock):
        t, wall = to_seconds(msg.clock), time.monotonic()
        if self.clock_listener is not None:
            self.clock_listener(t, wall)
        stats = self.clock_stats
        stats[0], stats[1], stats[2] = stats[0] + 1, max(stats[1], wall - stats[2]), wall
        if self.sim_now is not None and t < self.sim_now - 1.0:
            self.get_logger().warning(
                f"the sim clock went back ({self.sim_now:.3f} -> {t:.3f} s): a restarted sim"
            )
            self.sim_now = t
        self.sim_now = t if self.sim_now is None else max(self.sim_now, t)
        self._check_waits()

    def _on_joint_state(self, msg: JointState):
        self.joint_state_msg, self.joint_state_time = msg, to_seconds(msg.header.stamp)
        if self.finger_listener is not None:
            self.finger_listener(self.joint_state_time, self._finger_opening(msg))
        self._check_waits()

    def _on_recorded_joint_state(self, msg: JointState):
        record = self.wrench_record
        if record is None or len(record.joints) >= RECORD_LIMIT:
            return
        try:
            state = self._arm_state(msg)
        except Failure:
            return  # lacks the arm's joints: the sequence's own checks say so
        record.joints.append((state.stamp, state.q, state.qd))

    def _on_wrench(self, msg: WrenchStamped):
        record = self.wrench_record
        if record is None or len(record.forces) >= RECORD_LIMIT:
            return
        frame = msg.header.frame_id
        if frame not in WRENCH_FRAMES:
            if frame not in self.wrench_frames_refused:  # once per frame: it comes at 120 Hz
                self.wrench_frames_refused.add(frame)
                self.get_logger().warning(
                    f"{WRENCH_TOPIC} in frame {frame!r}, not one of {WRENCH_FRAMES}: not used "
                    f"for the held mass"
                )
            return
        f = msg.wrench.force
        record.forces.append((to_seconds(msg.header.stamp), np.array([f.x, f.y, f.z])))

    def _on_protective_stop(self, request, response):
        with self.lock:
            running, holding = self.sequence.protective_stop()
        self._check_waits()
        self.get_logger().warning(
            "protective stop: " + ("ending the running goal" if running else "arm held")
        )
        response.success = True
        response.message = (
            "arm held"
            + (", goal ended" if running else "")
            + (", object kept in the hand" if holding else "")
        )
        return response

    def _check_waits(self):
        now, wall = self.now(), time.monotonic()
        finished = []
        with self.lock:
            for w in list(self.waits):
                if w.done():
                    outcome = True
                elif now > w.sim_deadline or wall > w.wall_deadline:
                    outcome = False
                else:
                    continue
                self.waits.remove(w)
                finished.append((w, outcome))
        for w, outcome in finished:
            w.future.set_result(outcome)

    def _finger_opening(self, msg: JointState) -> float | None:
        return self.fingers.opening(msg.name, msg.position)

    # --- action ---------------------------------------------------------------------------------
    def _on_goal(self, goal_request) -> GoalResponse:
        with self.lock:
            if self.busy:
                self.get_logger().warning("goal rejected: a throw is already running")
                return GoalResponse.REJECT
            self.busy = True
        return GoalResponse.ACCEPT

    def _on_cancel(self, goal_handle) -> CancelResponse:
        self.get_logger().info("cancel requested: the arm will stop and keep the object")
        return CancelResponse.ACCEPT

    async def _execute(self, goal_handle):
        throw_clock = {}  # the clock ticks that reached this node during the throw

        def feedback(phase: str, progress: float):
            if phase == "throwing":
                self.clock_stats[:2] = [0, 0.0]
                throw_clock["start"] = self.now()
            elif phase == "returning" and "start" in throw_clock and "ticks" not in throw_clock:
                throw_clock.update(
                    ticks=self.clock_stats[0],
                    gap=self.clock_stats[1],
                    duration=max(self.now() - throw_clock["start"], 1e-9),
                )
            goal_handle.publish_feedback(
                ThrowObject.Feedback(phase=phase, progress=float(progress))
            )

        request = goal_handle.request
        self.sequence.feedback = feedback
        try:
            outcome = await self.sequence.run(
                Goal(int(request.object_id), int(request.target_id)),
                is_cancelled=lambda: goal_handle.is_cancel_requested,
            )
        finally:
            with self.lock:
                self.busy = False
        result = ThrowObject.Result(
            success=outcome.success,
            reason=outcome.reason,
            message=outcome.message,
            j_i=outcome.j_i,
            j_f=outcome.j_f,
            tau=outcome.tau,
            t_r=outcome.t_r,
            pan=outcome.pan,
            gripper_latency_measured=outcome.gripper_latency_measured,
            decision_latency=outcome.decision_latency,
            decision_latency_wall=outcome.decision_latency_wall,
            release_send_delay=outcome.release_send_delay,
            phase_names=[name for name, _ in outcome.phases],
            phase_seconds=[float(seconds) for _, seconds in outcome.phases],
        )
        if outcome.success:
            result.release_commanded = to_time(outcome.release_commanded)
            result.release_planned = to_time(outcome.release_planned)
            result.message += (
                f"; during the throw {throw_clock['ticks'] / throw_clock['duration']:.0f}"
                f" clock ticks per sim second reached this node, at most "
                f"{1000 * throw_clock['gap']:.0f} ms of wall time apart"
            )
            self.get_logger().info(result.message)
            goal_handle.succeed()
        elif outcome.reason == "cancelled" and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        else:
            goal_handle.abort()
        return result


def plan_request(object_id: int, target_id: int, measured: ObjectMeasurement) -> PlanThrow.Request:
    """A /plan_throw request; what was not measured goes as PlanThrow's "not measured" (a size
    of zeros, a negative width or mass), never as a value."""
    request = PlanThrow.Request(object_id=int(object_id), target_id=int(target_id))
    if measured.size is not None:
        size = request.object_size
        size.x, size.y, size.z = (float(v) for v in measured.size)
    request.grasp_width = -1.0 if measured.grasp_width is None else float(measured.grasp_width)
    request.held_mass = -1.0 if measured.held_mass is None else float(measured.held_mass)
    return request


def _track(o) -> Track:
    """A TrackedObject message as a sequence.Track."""
    p, q, g = o.pose.position, o.pose.orientation, o.grasp_pose
    return Track(
        int(o.id),
        o.label,
        bool(o.tracked),
        np.array([p.x, p.y, p.z]),
        np.array([q.x, q.y, q.z, q.w]),
        np.array([o.size.x, o.size.y, o.size.z]),
        np.array([o.velocity.x, o.velocity.y, 0.0]),
        np.array([g.position.x, g.position.y, g.position.z]),
        np.array([g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w]),
    )


__all__ = ["ExecutorNode", "SPECS", "PHASES", "main", "to_seconds"]


def main(args=None):
    """Run the node until Ctrl-C or an external shutdown; always destroy it and shut down
    (throw_core.node_main: a bad configuration ends it with its message and exit code 1)."""
    # every wait is a coroutine: one thread (rclpy.spin; the MultiThreadedExecutor ~3x CPU)
    return run_node(ExecutorNode, "executor_node", args)


if __name__ == "__main__":
    main()
