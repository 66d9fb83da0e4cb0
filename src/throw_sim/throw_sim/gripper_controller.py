"""The sim's Robotiq 2F-140 gripper controller, in a process of its own as on a real cell.

    ros2 run throw_sim gripper_controller --ros-args \
        --params-file config/robotiq_gripper_controller.yaml

Serves ``/robotiq_gripper_controller/gripper_cmd`` (control_msgs/action/GripperCommand; position
= opening between the pads in m, 0 closed .. 0.14 open; max_effort in N) with the rules of
``throw_sim.gripper`` (reached / stalled, feedback at ``action_monitor_rate``), reading the
fingers from /joint_states. A goal takes effect at the moment it reached this process: the
controller stamps it with that moment on the sim's clock (the /clock stream's least delayed
ticks, ``throw_core.ur_cell.ClockMap``) and hands it to the simulated fingers on sim_node's
``/gripper/command``, whose stamp the sim acts on (its gripper latency counting from there).

Why a process: a real gripper's driver takes a goal in within a millisecond, whatever the arm's
driver is doing. Served from sim_node's thread, a goal waited for the physics tick and for the
CPU the sim's process was waiting for: the ``ur`` profile's release deviated by p95 53-96 ms
(results/stack_ur_column, results/stack_render_worker). This process does nothing else, and its
threads (the middleware's receive threads too) run at real-time priority where permitted
(``process_priority``), as a real cell's drivers do.
"""

from __future__ import annotations

import sys
import time

import rclpy
import rclpy.task
from control_msgs.action import GripperCommand
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.qos import QoSProfile, QoSReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from throw_interfaces.msg import GripperCommand as FingerCommand

from throw_core.node_main import run_node
from throw_core.config import load_config
from throw_core.parameters import Spec, declare_all, declare_builtins
from throw_core.realtime import raise_process_priority
from throw_core.ros_time import to_seconds, to_time
from throw_core.ur_cell import GRIPPER_CONTROLLER, ClockMap, FingerMap

from .gripper import GripperGoalMonitor, GripperRules
from .ur_driver import end_goal

FINGER_COMMAND_TOPIC = "/gripper/command"  # sim_node's simulated fingers (stamped)

# What each parameter is; its default is in config/robotiq_gripper_controller.yaml.
SPECS = {
    "finger_joints": Spec("the finger joints of /joint_states", read_only=True),
    "finger_opening_offset": Spec("m: opening = offset + scale x the joints' sum", read_only=True),
    "finger_opening_scale": Spec("m per unit of the joints' positions", read_only=True),
    "action_monitor_rate": Spec("feedback messages per second of sim time", 1.0, 1000.0),
    "goal_tolerance": Spec("m of opening: a goal within this is reached", 1e-5, 0.14),
    "stall_velocity": Spec("m/s: fingers slower than this are not moving", 0.0, 1.0),
    "stall_timeout": Spec("s not moving short of the goal: stalled", 0.0, 10.0),
    "process_priority": Spec(
        "SCHED_FIFO priority (1-99) of the process's threads at start, as a real-time driver's; "
        "0: the normal scheduler",
        0,
        99,
        read_only=True,
        integer=True,
    ),
    "process_nice": Spec(
        "nice value instead when SCHED_FIFO is not permitted (0: leave)",
        -20,
        19,
        read_only=True,
        integer=True,
    ),
    "clock_map_recent": Spec(
        "wall s of the newest /clock ticks the sim-time map's offset comes from (0: all)",
        0.0,
        2.0,
        read_only=True,
    ),
}


class _Goal:
    """An accepted goal: its handle, its monitor and the future its execute waits on."""

    def __init__(self, handle, monitor: GripperGoalMonitor):
        self.handle, self.monitor = handle, monitor
        self.future = rclpy.task.Future()


class GripperController(Node):
    """GripperCommand goals in, stamped finger commands out, the result from the joint states."""

    def __init__(self, **kwargs):
        super().__init__(GRIPPER_CONTROLLER, **kwargs)
        declare_builtins(self)  # use_sim_time: goals are stamped on the sim's clock
        declare_all(self, SPECS)
        param = lambda name: self.get_parameter(name).value  # noqa: E731
        self.rules = GripperRules(
            stroke=float(load_config()["robot"]["gripper"]["stroke"]),
            goal_tolerance=param("goal_tolerance"),
            stall_velocity=param("stall_velocity"),
            stall_timeout=param("stall_timeout"),
            monitor_rate=param("action_monitor_rate"),
        )
        self.fingers = FingerMap(
            tuple(param("finger_joints")),
            param("finger_opening_offset"),
            param("finger_opening_scale"),
        )
        self.sim_time = bool(param("use_sim_time"))
        self.ticks = ClockMap(recent=param("clock_map_recent"))
        self.state: tuple[float, float, float, float] | None = None  # stamp, opening, rate, effort
        self.goal: _Goal | None = None
        self._received: dict[int, float] = {}  # goal request id -> its arrival, sim time
        self._goals: dict[bytes, _Goal] = {}  # goal id -> its _Goal: one may end before execute
        self.last_refusal = ""
        group = ReentrantCallbackGroup()
        reliable = QoSProfile(depth=10, reliability=QoSReliabilityPolicy.RELIABLE)
        self.command_pub = self.create_publisher(FingerCommand, FINGER_COMMAND_TOPIC, reliable)
        ticks = QoSProfile(depth=10, reliability=QoSReliabilityPolicy.BEST_EFFORT)
        self.create_subscription(Clock, "/clock", self._on_clock, ticks, callback_group=group)
        self.create_subscription(
            JointState, "/joint_states", self._on_joint_state, ticks, callback_group=group
        )
        self.server = ActionServer(
            self,
            GripperCommand,
            "~/gripper_cmd",
            execute_callback=self._execute,
            goal_callback=self._on_goal,
            cancel_callback=self._on_cancel,
            handle_accepted_callback=self._on_accepted,
            callback_group=group,
        )
        problem = raise_process_priority(param("process_priority"), param("process_nice"))
        if problem:
            self.get_logger().warning(f"gripper controller priority: {problem}")

    def destroy_node(self):
        """Take the action server down with the node."""
        self.server.destroy()
        super().destroy_node()

    # --- time -----------------------------------------------------------------------------------
    def _on_clock(self, msg: Clock):
        self.ticks.add(to_seconds(msg.clock), time.monotonic())

    def sim_time_at(self, wall: float) -> float:
        """The node's clock (sim or ROS time) at monotonic ``wall`` s: from the /clock ticks on
        sim time (the node's last tick before any), the ROS clock moved back otherwise."""
        now = self.get_clock().now().nanoseconds * 1e-9
        if not self.sim_time:
            return now - (time.monotonic() - wall)
        mapped = self.ticks.to_sim(wall)
        return now if mapped is None else mapped

    # --- goals ----------------------------------------------------------------------------------
    def _on_goal(self, request) -> GoalResponse:
        arrived = time.monotonic()  # first: the moment the goal reached the controller
        command = request.command
        why = self.rules.refusal(float(command.position), float(command.max_effort))
        if why is not None:
            self.last_refusal = why
            self.get_logger().error(f"gripper goal rejected: {why}")
            return GoalResponse.REJECT
        self._received[id(request)] = self.sim_time_at(arrived)
        return GoalResponse.ACCEPT

    def _on_accepted(self, handle):
        received = self._received.pop(id(handle.request))
        if self.goal is not None:
            self._finish("aborted")  # preempted by the new goal
        command = handle.request.command
        self._command(float(command.position), float(command.max_effort), received)
        self.goal = _Goal(handle, GripperGoalMonitor(self.rules, command.position, received))
        self._goals[bytes(handle.goal_id.uuid)] = self.goal
        handle.execute()

    def _command(self, position: float, max_effort: float, at: float):
        msg = FingerCommand(position=position, max_effort=max_effort)
        msg.header.stamp = to_time(at)
        self.command_pub.publish(msg)

    def _on_cancel(self, handle) -> CancelResponse:
        goal = self.goal
        if goal is None or goal.handle is not handle:
            return CancelResponse.REJECT
        if self.state is not None:  # hold where the fingers are (calls off one not yet acted on)
            self._command(self.state[1], 0.0, self.sim_time_at(time.monotonic()))
        self._finish("canceled")
        return CancelResponse.ACCEPT

    def _result(self, stalled: bool = False, reached: bool = False) -> GripperCommand.Result:
        _, opening, _, effort = self.state or (0.0, 0.0, 0.0, 0.0)
        return GripperCommand.Result(
            position=opening, effort=effort, stalled=stalled, reached_goal=reached
        )

    def _finish(self, kind: str, stalled: bool = False, reached: bool = False):
        goal, self.goal = self.goal, None
        goal.future.set_result((kind, self._result(stalled, reached)))

    async def _execute(self, handle):
        kind, result = await self._goals.pop(bytes(handle.goal_id.uuid)).future
        end_goal(handle, kind)
        return result

    # --- the fingers ----------------------------------------------------------------------------
    def _on_joint_state(self, msg: JointState):
        state = self.fingers.state(msg.name, msg.position, msg.velocity, msg.effort)
        if state is None:
            return
        opening, rate, effort = state
        now = to_seconds(msg.header.stamp)
        self.state = (now, opening, rate, effort)
        goal = self.goal
        if goal is None:
            return
        if goal.monitor.feedback_due(now):
            goal.handle.publish_feedback(
                GripperCommand.Feedback(
                    position=opening, effort=effort, stalled=False, reached_goal=False
                )
            )
        outcome = goal.monitor.update(now, opening, rate)
        if outcome is not None:
            self._finish("succeeded", stalled=outcome == "stalled", reached=outcome == "reached")


def main(args=None):
    """Run the node until Ctrl-C or an external shutdown; always destroy it and shut down
    (throw_core.node_main: a bad configuration ends it with its message and exit code 1)."""
    return run_node(GripperController, "gripper_controller", args)


if __name__ == "__main__":
    sys.exit(main())
