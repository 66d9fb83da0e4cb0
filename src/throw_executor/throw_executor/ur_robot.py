"""The sequence's Robot over a real UR5e + Robotiq cell's interfaces (executor_node, hardware: ur).

Only what ur_robot_driver and a Robotiq gripper controller offer:

- every trajectory is a control_msgs/action/FollowJointTrajectory goal to
  ``/scaled_joint_trajectory_controller/follow_joint_trajectory`` (the UR joint names of
  config/robot.yaml, positions and velocities at every sample, the header stamped with the start
  or zero = start on arrival, goal_time_tolerance = motion_timeout). A move has arrived when the
  goal's result is SUCCEEDED and the joint state is there (the sequence's check); a rejected goal
  or an error code ends the goal with its reason (ur.FJT_ERRORS). A new goal preempts the running
  one; once it is answered the previous goal is cancelled too (a hold after a cancel or a
  protective stop: the controller is never left on the old goal, and the hold -- not the
  controller's hard stop on a cancel -- brings the arm to rest);
- the gripper is control_msgs/action/GripperCommand goals to
  ``/robotiq_gripper_controller/gripper_cmd`` (command.position in the finger joints' units,
  see throw_core.ur_cell.FingerMap; max_effort in N). No gripper acts on a future stamp, so a
  command for a later moment (the release; the grasp's close, which measures the latency) goes
  out from ur.ReleaseScheduler's thread at that moment on this host's monotonic clock, mapped
  from the /clock stream (throw_core.ur_cell.ClockMap) or from ROS time off sim time;
  ``gripper_sent_at`` is when it actually went out;
- ``/speed_scaling_state_broadcaster/speed_scaling`` (std_msgs/Float64): ``check_throw`` refuses
  below ``speed_scaling_full`` (reason ``speed_scaling``).

The clock, /joint_states, the wrist F/T (``/force_torque_sensor_broadcaster/wrench``, which the
driver publishes under the same name as sim_node), the waits and the services stay the node's
(executor_node).
"""

from __future__ import annotations

import gc
import time
from typing import TYPE_CHECKING

from action_msgs.msg import GoalStatus
from control_msgs.action import FollowJointTrajectory, GripperCommand
from rclpy.action import ActionClient
from rclpy.qos import QoSProfile, QoSReliabilityPolicy
from std_msgs.msg import Float64
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from throw_core.reasons import Failure
from throw_core.ros_time import to_duration, to_time

from .planning import Trajectory
from throw_core.ur_cell import (
    GRIPPER_ACTION,
    SPEED_SCALING_TOPIC,
    TRAJECTORY_ACTION,
    ClockMap,
    SteadyClockMap,
)

from .ur import LateCommand, ReleaseScheduler, Sent, speed_scaling_failure, trajectory_failure

if TYPE_CHECKING:
    from .executor_node import ExecutorNode

STATUS = {
    GoalStatus.STATUS_SUCCEEDED: "succeeded",
    GoalStatus.STATUS_CANCELED: "canceled",
    GoalStatus.STATUS_ABORTED: "aborted",
}


class _WallMap:
    """The sim-to-wall map of the node's clock now: the /clock stream's, or ROS time's."""

    def __init__(self, node: ExecutorNode, ticks: ClockMap):
        self.node, self.ticks = node, ticks
        self.steady = SteadyClockMap(lambda: node.get_clock().now().nanoseconds * 1e-9)

    def _map(self) -> ClockMap | SteadyClockMap:
        return self.ticks if self.node.use_sim_time else self.steady

    def to_wall(self, sim: float) -> float | None:
        """Monotonic s at which the node's clock reads ``sim``."""
        return self._map().to_wall(sim)

    def rate(self) -> float:
        """Sim s per wall s."""
        return self._map().rate()


class UrRobot:
    """sequence.Robot over FollowJointTrajectory, GripperCommand and the speed scaling topic."""

    replaces_trajectories = True  # a FollowJointTrajectory goal stamped in the past joins

    def __init__(self, node: ExecutorNode):
        self.node = node
        self.trajectory_client = ActionClient(
            node, FollowJointTrajectory, TRAJECTORY_ACTION, callback_group=node.group
        )
        self.gripper_client = ActionClient(
            node, GripperCommand, GRIPPER_ACTION, callback_group=node.group
        )
        latest = QoSProfile(depth=1, reliability=QoSReliabilityPolicy.BEST_EFFORT)
        node.create_subscription(
            Float64, SPEED_SCALING_TOPIC, self._on_speed_scaling, latest, callback_group=node.group
        )
        self.speed_scaling: float | None = None
        self.ticks = ClockMap(recent=node.get_parameter("clock_map_recent").value)
        node.clock_listener = self.ticks.add
        self.scheduler = ReleaseScheduler(
            _WallMap(node, self.ticks),
            on_sent=self._on_sent,
            priority=node.get_parameter("release_thread_priority").value,
            nice=node.get_parameter("release_thread_nice").value,
            on_warning=node.get_logger().warning,
            gc_off=True,
        )
        self.ticks.on_tick = self.scheduler.notify  # map the pending moment again at every tick
        # the newest trajectory goal: its number, its handle once accepted, how it ended
        self.trajectory_number = 0
        self.trajectory_handle = None
        # number of a goal whose answer had not come when a replacement of it went out -> that
        # replacement's record of it (``send_trajectory``'s playing), which its answer fills in
        self.replaced: dict[int, list] = {}
        self.finished, self.failure = False, None
        self.goals: list[FollowJointTrajectory.Goal] = []  # every trajectory goal sent (tests)
        self.gripper_sent: float | None = None
        self.withheld: str | None = None  # why the last timed gripper goal was not sent
        self.sent: list[tuple[str, Sent]] = []  # every timed gripper command that went out
        self.gripper_results: list[tuple[str, str, GripperCommand.Result | None]] = []
        self.gc_pauses: list[tuple[int, float]] = []  # (generation, wall s) of long collections
        self._gc_start = 0.0
        gc.callbacks.append(self._on_gc)

    def _on_gc(self, phase: str, info: dict) -> None:
        if phase == "start":
            self._gc_start = time.monotonic()
        elif time.monotonic() - self._gc_start > 0.005:
            self.gc_pauses.append((info["generation"], time.monotonic() - self._gc_start))

    # --- delegated to the node: the clock, joint states, waits, services ------------------------
    def now(self) -> float:
        """The node's sim time."""
        return self.node.now()

    def joint_state(self):
        """The node's newest joint state."""
        return self.node.joint_state()

    def watch_fingers(self, listener) -> None:
        """The node feeds the finger samples."""
        self.node.watch_fingers(listener)

    def wait(self, done, sim_deadline: float, wall_timeout: float):
        """The node's wait."""
        return self.node.wait(done, sim_deadline, wall_timeout)

    def world_model(self, wall_timeout: float):
        """The node's /world_model call."""
        return self.node.world_model(wall_timeout)

    def plan_throw(
        self,
        object_id: int,
        target_id: int,
        measured,
        wall_timeout: float,
        lead_time: float = 0.0,
        start: tuple[float, float] | None = None,
    ):
        """The node's /plan_throw call."""
        return self.node.plan_throw(object_id, target_id, measured, wall_timeout, lead_time, start)

    def start_wrench_record(self) -> None:
        """The node records the wrist F/T (the UR driver's force_torque_sensor_broadcaster)."""
        self.node.start_wrench_record()

    def stop_wrench_record(self):
        """The node's record of the wrench and joint states."""
        return self.node.stop_wrench_record()

    # --- the arm ------------------------------------------------------------------------------
    def send_trajectory(
        self, traj: Trajectory, start: float | None = None, replacing: bool = False
    ) -> None:
        """Send ``traj`` as a FollowJointTrajectory goal (stamp ``start``; zero: on arrival).
        ``replacing``: it replaces the playing goal (a stamp already past); if the controller
        rejects it, the playing goal goes on and stays the newest (no failure)."""
        goal = FollowJointTrajectory.Goal()
        goal.trajectory = JointTrajectory(joint_names=list(self.node.joint_names))
        if start is not None:
            goal.trajectory.header.stamp = to_time(start)
        goal.trajectory.points = [
            JointTrajectoryPoint(
                positions=[float(v) for v in q],
                velocities=[float(v) for v in qd],
                time_from_start=to_duration(t),
            )
            for t, q, qd in traj.points()
        ]
        # the controller's own deadline for the end: the slack the sequence allows a move
        goal.goal_time_tolerance = to_duration(self.node.get_parameter("motion_timeout").value)
        playing = (
            [self.trajectory_number, self.trajectory_handle, self.finished, self.failure]
            if replacing
            else None
        )
        self.trajectory_number += 1
        number = self.trajectory_number
        if playing is not None:
            # the goal it replaces may not be answered yet: its answer fills in the handle
            self.replaced = {playing[0]: playing}
        self.finished, self.failure = False, None
        self.goals.append(goal)
        if not self.trajectory_client.server_is_ready():
            self.failure = Failure(
                "service_unavailable", f"no trajectory controller serves {TRAJECTORY_ACTION}"
            )
            self._cancel_previous()
            return
        future = self.trajectory_client.send_goal_async(goal)
        future.add_done_callback(
            lambda f: self._on_trajectory_answer(number, traj.name, f, playing)
        )

    def trajectory_finished(self) -> bool:
        """The newest goal's result said SUCCEEDED."""
        return self.finished

    def trajectory_failure(self) -> Failure | None:
        """Why the newest goal was rejected or ended without success."""
        return self.failure

    def _cancel_previous(self) -> None:
        # the handle is kept until its result arrives: one still here may be running
        handle, self.trajectory_handle = self.trajectory_handle, None
        if handle is not None:
            handle.cancel_goal_async()

    def _on_trajectory_answer(self, number: int, name: str, future, playing=None) -> None:
        handle = future.result()
        if number != self.trajectory_number:
            replacement = self.replaced.get(number)
            if replacement is not None and handle is not None and handle.accepted:
                # a replacement of it went out before this answer: not void. The controller ends
                # it when it takes the replacement; cancelled now, it would stop the arm first,
                # and it plays on if the replacement is rejected.
                replacement[1] = handle
                return
            if handle is not None and handle.accepted:
                handle.cancel_goal_async()  # a newer goal went out meanwhile: this one is void
                self.node.get_logger().warning(
                    f"{name} answered after a newer goal went out: cancelled"
                )
            return
        if playing is not None:
            self.replaced = {}
        if playing is not None and (handle is None or not handle.accepted):
            # a rejected replacement: the goal it was to replace plays on, the newest again
            self.trajectory_number, self.trajectory_handle, self.finished, self.failure = playing
            self.node.get_logger().warning(f"{name} rejected: the playing trajectory goes on")
            self.node._check_waits()
            return
        # The new goal is answered: the one before it (a move a hold replaces) is cancelled now,
        # not before, so the controller goes from it straight into the new goal.
        self._cancel_previous()
        if handle is None or not handle.accepted:
            self.failure = trajectory_failure(name, accepted=False, succeeded=False)
            self.node._check_waits()
            return
        self.trajectory_handle = handle
        handle.get_result_async().add_done_callback(
            lambda f: self._on_trajectory_result(number, name, f)
        )

    def _on_trajectory_result(self, number: int, name: str, future) -> None:
        if number != self.trajectory_number:
            return  # replaced by a newer goal (preempted or cancelled by this node)
        response = future.result()
        status, result = response.status, response.result
        self.trajectory_handle = None  # ended: nothing to cancel
        failure = trajectory_failure(
            name,
            accepted=True,
            succeeded=status == GoalStatus.STATUS_SUCCEEDED,
            error_code=int(result.error_code),
            error_string=result.error_string or STATUS.get(status, f"status {status}"),
        )
        if failure is None:
            self.finished = True
        else:
            self.failure = failure
            self.node.get_logger().warning(f"trajectory goal failed: {failure}")
        self.node._check_waits()

    # --- the gripper --------------------------------------------------------------------------
    def send_gripper(
        self,
        opening: float,
        effort: float,
        at: float | None = None,
        movable: bool = False,
        withhold=None,
    ) -> None:
        """A GripperCommand goal now, or sent at sim ``at`` from the release thread; either calls
        a pending one off. A moment already past is refused (Failure too_fast); ``movable``: a
        moment less than ``gripper_send_min_lead`` (wall s) ahead is moved to that instead;
        ``withhold``: asked in the release thread just before the send, a reason withholds it
        (``release_withheld``)."""
        self.scheduler.cancel()
        self.withheld = None
        goal = GripperCommand.Goal()
        goal.command.position = float(self.node.fingers.command_position(opening))
        goal.command.max_effort = float(effort)
        what = f"gripper to {opening:.3f} m"
        if at is None:
            self._send_gripper_goal(goal, what)
            self.gripper_sent = self.now()
            return
        self.gripper_sent = None  # until it went out
        self.scheduler.wake_early = self.node.get_parameter("release_wake_early").value
        lead = self.node.get_parameter("gripper_send_min_lead").value if movable else None
        try:
            self.scheduler.schedule(
                at, lambda: self._send_gripper_goal(goal, what, withhold), what, lead
            )
        except LateCommand as exc:
            raise Failure("too_fast", f"cannot time the {what}: {exc}") from None

    def gripper_sent_at(self) -> float | None:
        """Sim time the last gripper goal went out (None while a timed one is pending)."""
        return self.gripper_sent

    def release_withheld(self) -> str | None:
        """Why the last timed gripper goal was withheld at its send (None: it was not)."""
        return self.withheld

    def _send_gripper_goal(self, goal: GripperCommand.Goal, what: str, withhold=None) -> None:
        # Called from the release thread too: only the send itself, the goal is built already.
        why = None if withhold is None else withhold()
        if why is not None:
            self.withheld = why
            self.node.get_logger().warning(f"{what} withheld: {why}")
            return
        future = self.gripper_client.send_goal_async(goal)
        future.add_done_callback(lambda f: self._on_gripper_answer(what, f))

    def _on_sent(self, sent: Sent, what: str) -> None:
        if self.withheld is not None:
            return  # the moment came and the goal was withheld (logged then): nothing went out
        if self.gc_pauses:
            self.node.get_logger().info(
                f"garbage collections > 5 ms since the last: {self.gc_pauses}"
            )
            self.gc_pauses = []
        self.gripper_sent = sent.sim
        self.sent.append((what, sent))
        moved = sent.deadline - sent.first_deadline
        self.node.get_logger().info(
            f"{what} sent: called {1e3 * sent.wake_late:.2f} ms after its deadline, the send "
            f"took {1e3 * sent.fire_duration:.2f} ms, the thread waited "
            f"{1e3 * sent.runqueue:.2f} ms for a CPU meanwhile; the deadline moved "
            f"{1e3 * moved:+.2f} ms since it was scheduled, the last sleep returned "
            f"{1e3 * (sent.woke - sent.deadline):+.2f} ms from it"
        )

    def _on_gripper_answer(self, what: str, future) -> None:
        handle = future.result()
        if handle is None or not handle.accepted:
            self.gripper_results.append((what, "rejected", None))
            self.node.get_logger().warning(f"the gripper controller rejected the {what} goal")
            return
        handle.get_result_async().add_done_callback(lambda f: self._on_gripper_result(what, f))

    def _on_gripper_result(self, what: str, future) -> None:
        response = future.result()
        status = STATUS.get(response.status, f"status {response.status}")
        result = response.result
        self.gripper_results.append((what, status, result))
        self.node.get_logger().debug(
            f"{what}: {status}, position {result.position:.4f}, stalled {result.stalled}, "
            f"reached_goal {result.reached_goal}"
        )

    # --- speed scaling ------------------------------------------------------------------------
    def _on_speed_scaling(self, msg: Float64) -> None:
        self.speed_scaling = float(msg.data)

    def check_throw(self, strict: bool) -> None:
        """Refuse when the cell cannot throw now: a controller's action not served
        (service_unavailable), speed scaling below full (speed_scaling; ``strict``: also before
        any value arrived)."""
        for client, name in (
            (self.trajectory_client, TRAJECTORY_ACTION),
            (self.gripper_client, GRIPPER_ACTION),
        ):
            if not client.server_is_ready():
                raise Failure("service_unavailable", f"no controller serves {name}")
        full = self.node.get_parameter("speed_scaling_full").value
        failure = speed_scaling_failure(self.speed_scaling, full, strict)
        if failure is not None:
            raise Failure(failure.reason, f"{SPEED_SCALING_TOPIC}: {failure.message}")

    def destroy(self) -> None:
        """Call a pending timed command off and destroy the action clients (the node is going
        away; Node.destroy_node leaves waitables, and they keep the node's handle alive)."""
        self.scheduler.cancel()
        if self._on_gc in gc.callbacks:
            gc.callbacks.remove(self._on_gc)
        self.trajectory_client.destroy()
        self.gripper_client.destroy()
