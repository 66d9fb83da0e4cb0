"""sim_node's face of a real cell: what ur_robot_driver serves (the Robotiq gripper controller is
a process of its own, throw_sim.gripper_controller, as on a real cell).

``URDriver`` adds to sim_node (always on; names as on a UR5e + 2F-140 running Jazzy):

- ``/scaled_joint_trajectory_controller/follow_joint_trajectory``
  (control_msgs/action/FollowJointTrajectory): the goal rules of ``throw_sim.jtc``; invalid
  goals are REJECTED at the goal response, as joint_trajectory_controller does; a new goal
  aborts the active one (INVALID_GOAL, "Current goal preempted by new incoming action.", Jazzy's
  behaviour); cancel holds the arm where it is; feedback at ``action_monitor_rate``; the
  trajectory's clock is slowed by ``speed_scaling``.
- ``/scaled_joint_trajectory_controller/controller_state``
  (control_msgs/msg/JointTrajectoryControllerState) at ``controller_state_rate``.
- ``/speed_scaling_state_broadcaster/speed_scaling`` (std_msgs/Float64) at the same rate, in
  PERCENT as ur_controllers' broadcaster publishes it (factor x 100: 100.0 at full speed).
- ``/force_torque_sensor_broadcaster/wrench`` (geometry_msgs/WrenchStamped, frame tool0) with
  the joint states: the held object's weight and inertial force, plus Gaussian noise.
- ``/tf`` (moving joints, with the joint states), ``/tf_static`` and ``/robot_description``
  (transient local) from the committed URDF PyBullet loads.

The sim steps in sim_node's timer; ``on_step`` runs after every physics step. A goal takes effect
at the sim time of its arrival on sim_node's pace line (``arrival_time``), which may lie ahead of
the last physics step: the real driver acts on a goal when it arrives. Action execute
callbacks are coroutines that wait for a future ``on_step`` completes, so one thread serves all.
"""

from __future__ import annotations

import math

import numpy as np
import rclpy.task
from control_msgs.action import FollowJointTrajectory
from control_msgs.msg import JointTrajectoryControllerState
from geometry_msgs.msg import TransformStamped, WrenchStamped
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.qos import QoSDurabilityPolicy, QoSProfile, QoSReliabilityPolicy
from std_msgs.msg import Float64, String
from tf2_msgs.msg import TFMessage
from trajectory_msgs.msg import JointTrajectoryPoint

from throw_core.ros_time import to_time as stamp
from throw_core.ur_cell import (
    CONTROLLER_STATE,
    SPEED_SCALING_TOPIC,
    TRAJECTORY_ACTION,
    WRENCH_FRAME,
    WRENCH_TOPIC,
)

from . import jtc
from .description import Description

PREEMPTED = "Current goal preempted by new incoming action."


def _seconds(msg) -> float:
    return msg.sec + msg.nanosec * 1e-9


def _point(positions, velocities=None, t: float | None = None) -> JointTrajectoryPoint:
    p = JointTrajectoryPoint(positions=[float(v) for v in positions])
    if velocities is not None:
        p.velocities = [float(v) for v in velocities]
    if t is not None:
        p.time_from_start = stamp(max(t, 0.0))
    return p


def end_goal(handle, kind: str) -> None:
    """Set an executing goal's terminal status from how it ended: ``succeeded``, ``canceled``
    (only if a cancel was asked for) or else aborted."""
    if kind == "succeeded":
        handle.succeed()
    elif kind == "canceled" and handle.is_cancel_requested:
        handle.canceled()
    else:
        handle.abort()


def _transform(joint, q: float, when) -> TransformStamped:
    """The joint's parent-to-child transform at ``q``, stamped."""
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = when, joint.parent, joint.child
    (t.transform.translation.x, t.transform.translation.y, t.transform.translation.z), r = (
        joint.translation_rotation(q)
    )
    t.transform.rotation.x, t.transform.rotation.y = r[0], r[1]
    t.transform.rotation.z, t.transform.rotation.w = r[2], r[3]
    return t


class _ArmGoal:
    """An accepted FollowJointTrajectory goal on its way (its future ends the execute)."""

    def __init__(self, handle, monitor: jtc.GoalMonitor, generation: int, start: float):
        self.handle = handle
        self.monitor = monitor
        self.generation = generation
        self.start = start
        self.future = rclpy.task.Future()
        self.next_feedback = start


class URDriver:
    """The UR driver's interfaces over sim_node's SimRunner."""

    def __init__(self, node, runner, param, counts, arrival_time=None):
        """``param(name)``: the node's parameter value; ``counts``: its diagnostics counter;
        ``arrival_time()``: the sim time a goal arriving now reaches the robot (sim_node's
        pace line; default the last physics step's time)."""
        self.node, self.runner, self.param, self.counts = node, runner, param, counts
        self.arrival_time = arrival_time or (lambda: runner.time)
        self.log = node.get_logger()
        self.joints = list(runner.joint_names)
        self.urdf_text = runner.world.urdf_path.read_text()
        self.description = Description(self.urdf_text)
        self.noise = np.random.default_rng([int(param("start_seed")), 0xF7])  # own stream
        self.last_refusal = ""
        latched = QoSProfile(
            depth=1,
            reliability=QoSReliabilityPolicy.RELIABLE,
            durability=QoSDurabilityPolicy.TRANSIENT_LOCAL,
        )
        group = ReentrantCallbackGroup()
        self.state_pub = node.create_publisher(
            JointTrajectoryControllerState, CONTROLLER_STATE, 10
        )
        self.scaling_pub = node.create_publisher(Float64, SPEED_SCALING_TOPIC, 10)
        self.wrench_pub = node.create_publisher(WrenchStamped, WRENCH_TOPIC, 10)
        self.tf_pub = node.create_publisher(TFMessage, "/tf", 100)
        self.tf_static_pub = node.create_publisher(TFMessage, "/tf_static", latched)
        self.description_pub = node.create_publisher(String, "/robot_description", latched)
        self.arm_goal: _ArmGoal | None = None
        self.arm_finished_at: float | None = None  # sim time the last arm goal ended
        # id of an accepted goal request -> its checked points, from the goal callback to the
        # accepted callback
        self._checked: dict[int, list] = {}
        # goal id -> its _ArmGoal: a goal may end before its execute runs
        self._goals: dict[bytes, object] = {}
        self.arm_server = ActionServer(
            node,
            FollowJointTrajectory,
            TRAJECTORY_ACTION,
            execute_callback=self._arm_execute,
            goal_callback=self._arm_goal_callback,
            cancel_callback=self._arm_cancel,
            handle_accepted_callback=self._arm_accepted,
            callback_group=group,
        )
        self.next_state = 0.0
        self._state_msg = JointTrajectoryControllerState(joint_names=self.joints)
        # one /tf message, refilled for every joint state: building 8 TransformStamped anew
        # cost ~40 us each (rclpy's field checks), a third of the sim's stepping time
        when = stamp(0.0)
        self._tf_moving = TFMessage(
            transforms=[_transform(j, 0.0, when) for j in self.description.moving]
        )
        self.publish_latched()

    def destroy(self):
        """Take the action servers down (before the node goes)."""
        self.arm_server.destroy()

    # --- latched description -----------------------------------------------------------------
    def publish_latched(self):
        """/robot_description and /tf_static (every fixed joint of the description)."""
        self.description_pub.publish(String(data=self.urdf_text))
        when = stamp(self.runner.time)
        self.tf_static_pub.publish(
            TFMessage(transforms=[_transform(j, 0.0, when) for j in self.description.fixed])
        )

    # --- FollowJointTrajectory ---------------------------------------------------------------
    def _refuse(self, what: str, why) -> GoalResponse:
        self.last_refusal = str(why)
        self.counts[f"{what}_goals_rejected"] += 1
        self.log.error(f"{what} goal rejected: {why}")
        return GoalResponse.REJECT

    def _arm_goal_callback(self, goal) -> GoalResponse:
        traj = goal.trajectory
        points = [
            jtc.GoalPoint(
                _seconds(p.time_from_start),
                list(p.positions),
                list(p.velocities),
                list(p.accelerations),
                list(p.effort),
            )
            for p in traj.points
        ]
        stamp_s = _seconds(traj.header.stamp)
        joined = jtc.join(stamp_s, self.arrival_time())
        q_now, qd_now = self.runner.arm_state() if joined is None else self._join_state(joined)
        # the controller does not replay points already past, nor one it cannot reach before
        # its next cycle: it goes from where the arm is to the next after that
        soonest = None if joined is None else joined - stamp_s + self.runner.world.dt
        if soonest is not None and any(p.time > soonest for p in points):
            points = [p for p in points if p.time > soonest]
        try:
            jtc.check_goal(
                list(traj.joint_names),
                points,
                stamp_s,
                self.runner.time,
                self.joints,
            )
            checked = jtc.limits_check(
                self.runner.follower,
                list(traj.joint_names),
                points,
                q_now,
                0.0 if joined is None else joined - stamp_s,
                None if joined is None else qd_now,
            )
        except jtc.GoalRefused as exc:
            return self._refuse("trajectory", exc)
        self._checked[id(goal)] = checked
        return GoalResponse.ACCEPT

    def _join_state(self, at: float) -> tuple[np.ndarray, np.ndarray]:
        """Where a goal stamped in the past is joined from at sim ``at``: the commanded state then
        with ``interpolate_from_desired_state`` (a trajectory playing), else the measured one."""
        follower = self.runner.follower
        if self.param("interpolate_from_desired_state") and follower.active:
            q, qd = follower.peek(at)
            return np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        return self.runner.arm_state()

    def _defaults(self) -> jtc.Tolerances:
        n = len(self.joints)
        return jtc.Tolerances(
            np.full(n, float(self.param("path_position_tolerance"))),
            np.full(n, float(self.param("goal_position_tolerance"))),
            np.full(n, float(self.param("stopped_velocity_tolerance"))),
            float(self.param("goal_time_tolerance")),
        )

    def _arm_accepted(self, handle):
        goal = handle.request
        checked = self._checked.pop(id(goal))  # the goal callback checked this request
        if self.arm_goal is not None:
            self._finish_arm(jtc.INVALID_GOAL, PREEMPTED)
        tol, why = jtc.resolve_tolerances(
            self._defaults(),
            self.joints,
            [(t.name, t.position, t.velocity) for t in goal.path_tolerance],
            [(t.name, t.position, t.velocity) for t in goal.goal_tolerance],
            _seconds(goal.goal_time_tolerance),
        )
        if why:
            self.log.error(f"trajectory goal tolerances: {why}")
        now = self.arrival_time()
        t0 = _seconds(goal.trajectory.header.stamp)
        joined = jtc.join(t0, now)
        start = now if t0 == 0.0 else t0  # zero: on arrival; begun: joined now (jtc.join)
        q_now, qd_now = self.runner.arm_state() if joined is None else self._join_state(now)
        self.runner.follower.start(
            checked,
            start,
            q_now,
            still_before_start=True,
            joined=joined,
            qd_now=None if joined is None else qd_now,
        )
        self.counts["trajectory_goals"] += 1
        self.arm_goal = _ArmGoal(
            handle, jtc.GoalMonitor(tol, checked[-1].time), self.runner.follower.generation, start
        )
        self._goals[bytes(handle.goal_id.uuid)] = self.arm_goal
        handle.execute()

    def _arm_cancel(self, handle) -> CancelResponse:
        goal = self.arm_goal
        if goal is None or goal.handle is not handle:
            return CancelResponse.REJECT
        self.runner.follower.stop(self.runner.arm_positions())  # hold where it is
        self.log.info("trajectory goal canceled: the arm holds where it is")
        self.arm_goal = None
        goal.future.set_result(("canceled", jtc.SUCCESSFUL, ""))
        return CancelResponse.ACCEPT

    def _finish_arm(self, code: int, message: str):
        # the sim time the controller ended its goal (diagnostics and tests: the result's
        # arrival at a client comes later, by DDS and the client's spin)
        self.arm_finished_at = self.runner.time
        goal, self.arm_goal = self.arm_goal, None
        kind = "succeeded" if code == jtc.SUCCESSFUL else "aborted"
        goal.future.set_result((kind, code, message))

    async def _arm_execute(self, handle):
        goal = self._goals.pop(bytes(handle.goal_id.uuid))
        kind, code, message = await goal.future
        result = FollowJointTrajectory.Result(error_code=code, error_string=message)
        end_goal(handle, kind)
        if code != jtc.SUCCESSFUL:
            self.log.warning(f"trajectory goal {jtc.CODE_NAMES[code]}: {message}")
        return result

    def _arm_step(self, now: float):
        goal = self.arm_goal
        follower = self.runner.follower
        if follower.generation != goal.generation:
            self._finish_arm(
                jtc.INVALID_GOAL,
                "the trajectory was replaced or stopped outside "
                "this action (/arm/joint_trajectory, /sim/stop_arm or an episode)",
            )
            return
        if now < goal.start:
            return  # a future start stamp: waiting
        q, qd = self.runner.arm_state()
        desired_q, desired_qd = self.runner.desired
        if desired_q is None:
            return  # no physics step since the start
        error = np.asarray(desired_q) - q
        traj_time = follower.trajectory_time(now)
        if now + 1e-9 >= goal.next_feedback:
            goal.next_feedback += 1.0 / self.param("action_monitor_rate")
            feedback = FollowJointTrajectory.Feedback(joint_names=self.joints)
            feedback.header.stamp = stamp(now)
            feedback.desired = _point(desired_q, desired_qd, traj_time)
            feedback.actual = _point(q, qd, traj_time)
            feedback.error = _point(error, np.asarray(desired_qd) - qd, traj_time)
            goal.handle.publish_feedback(feedback)
        outcome = goal.monitor.update(traj_time, follower.finished(now), error, qd)
        if outcome is None:
            return
        code, message = outcome
        if code == jtc.PATH_TOLERANCE_VIOLATED:
            # as ros2_controllers' JTC logs it: which joint, how far off (the result says neither)
            tol = goal.monitor.tol.path
            for i in np.flatnonzero((tol > 0) & (np.abs(error) > tol)):
                self.log.warning(
                    f"State tolerances failed for joint {i} ({self.joints[i]}): Position Error: "
                    f"{error[i]:f}, Position Tolerance: {tol[i]:f} ({traj_time:.3f} s into the "
                    f"trajectory, the arm at {qd[i]:+.2f} rad/s, desired {desired_qd[i]:+.2f})"
                )
        if code != jtc.SUCCESSFUL:
            follower.stop(q)  # the controller holds where the arm is
        self._finish_arm(code, message)

    # --- every physics step ------------------------------------------------------------------
    def on_step(self, now: float):
        """Goals, controller state and speed scaling after the physics step ending at ``now``."""
        if self.arm_goal is not None:
            self._arm_step(now)
        if now + 1e-9 >= self.next_state:
            self.next_state += 1.0 / self.param("controller_state_rate")
            self._publish_state(now)

    def _publish_state(self, now: float):
        q, qd = self.runner.arm_state()
        desired_q, desired_qd = self.runner.desired
        if desired_q is None:
            desired_q, desired_qd = q, np.zeros_like(q)
        msg = self._state_msg  # refilled: a new one costs ~0.1 ms (its multi-DOF fields)
        msg.header.stamp = stamp(now)
        for point, positions, velocities in (
            (msg.reference, desired_q, desired_qd),
            (msg.feedback, q, qd),
            (msg.error, np.asarray(desired_q) - q, np.asarray(desired_qd) - qd),
            (msg.output, desired_q, desired_qd),
        ):  # output: a position command interface
            point.positions = [float(v) for v in positions]
            point.velocities = [float(v) for v in velocities]
        msg.speed_scaling_factor = float(self.runner.follower.scale)
        self.state_pub.publish(msg)
        self.scaling_pub.publish(Float64(data=100.0 * float(self.runner.follower.scale)))

    def publish_with_joint_states(self, now: float, names, positions):
        """/tf of the moving joints and the F/T sensor's wrench (at the joint-state rate)."""
        when = stamp(now)
        values = dict(zip(names, positions))
        for joint, t in zip(self.description.moving, self._tf_moving.transforms):
            t.header.stamp = when
            (x, y, z), (qx, qy, qz, qw) = joint.translation_rotation(values.get(joint.name, 0.0))
            tr, rot = t.transform.translation, t.transform.rotation
            tr.x, tr.y, tr.z, rot.x, rot.y, rot.z, rot.w = x, y, z, qx, qy, qz, qw
        self.tf_pub.publish(self._tf_moving)
        force, torque = self.runner.flange_wrench()
        force = force + self.noise.normal(0.0, self.param("force_noise_std"), 3)
        torque = torque + self.noise.normal(0.0, self.param("torque_noise_std"), 3)
        msg = WrenchStamped()
        msg.header.stamp, msg.header.frame_id = when, WRENCH_FRAME
        msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z = (float(v) for v in force)
        msg.wrench.torque.x, msg.wrench.torque.y, msg.wrench.torque.z = (float(v) for v in torque)
        self.wrench_pub.publish(msg)

    def set_speed_scaling(self, value: float):
        """The speed slider (0..1): the trajectory clock runs this much slower from now on."""
        if not math.isfinite(value) or not 0.0 <= value <= 1.0:
            raise ValueError(f"speed_scaling must lie in [0, 1], got {value}")
        self.runner.follower.scale = float(value)
