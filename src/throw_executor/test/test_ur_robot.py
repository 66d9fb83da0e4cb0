"""executor_node under ``hardware: ur`` through DDS (its own domain): small fake action servers in
this process play the UR driver's FollowJointTrajectory and the Robotiq controller's
GripperCommand, a probe publishes /clock (sim time running at wall rate), /joint_states and the
speed scaling and serves /world_model. Asserted: the goals' joint names and points, a rejected or
aborted trajectory ending the throw with its mapped code (and the arm held, the old goal
cancelled), speed scaling 50% refusing the goal, the timed gripper goal going out at its moment
(and called off by a new command). No simulator; the sequence itself is test_sequence's/test_ur's.
Every wait here is for DDS delivery (a generous wall limit); the one timing figure asserted is
the executor's own record of when it sent the goal (ur.Sent), and a loose bound on its receipt."""

import math
import os
import time

import numpy as np
import pytest
import rclpy
from control_msgs.action import FollowJointTrajectory, GripperCommand
from rclpy.action import ActionClient, ActionServer, CancelResponse, GoalResponse
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from throw_core.config import load_config
from throw_core.kernel import ThrowKernel
from throw_core.ros_time import to_seconds, to_time
from throw_executor.executor_node import ExecutorNode
from throw_executor.planning import Trajectory
from throw_core.ur_cell import GRIPPER_ACTION, SPEED_SCALING_TOPIC, TRAJECTORY_ACTION
from throw_interfaces.action import ThrowObject
from throw_interfaces.msg import TrackedObject
from throw_interfaces.srv import GetWorldModel

DOMAIN_ID = 180
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
DELIVERY = 15.0  # s of wall time for DDS discovery and delivery
SIM0 = 50.0
CFG = load_config()
JOINTS = list(CFG["robot"]["ur5e"]["joint_names"])
KERNEL = ThrowKernel(CFG["robot"], CFG["throw"])
READY = KERNEL.joint_positions(
    KERNEL.pan_for_aim((1.0, 0.0)), math.radians(CFG["throw"]["kernel"]["ready_shoulder_deg"])
)


class FakeDriver:
    """FollowJointTrajectory and GripperCommand servers. ``mode``: accept (and succeed), reject,
    abort (with ``error_code``), hang (accept, never finish: a move that is still running)."""

    def __init__(self, node, gripper: bool = True):
        self.mode, self.error_code = "accept", 0
        self.goals, self.cancels, self.gripper = [], [], []  # gripper: (monotonic, goal)
        self.hanging = []
        self.rejects: list[bool] = []  # per goal to come, in order: reject it (else ``mode``)
        self.trajectory = ActionServer(
            node,
            FollowJointTrajectory,
            TRAJECTORY_ACTION,
            execute_callback=self._execute,
            goal_callback=self._on_goal,
            handle_accepted_callback=self._on_accepted,
            cancel_callback=self._on_cancel,
        )
        if gripper:
            self.gripper_server = ActionServer(
                node,
                GripperCommand,
                GRIPPER_ACTION,
                execute_callback=self._grip,
                goal_callback=self._on_grip_goal,
            )

    def destroy(self) -> None:
        # Node.destroy_node leaves action servers: a stale one would serve the next test
        self.trajectory.destroy()
        if hasattr(self, "gripper_server"):
            self.gripper_server.destroy()

    def _on_goal(self, request):
        self.goals.append(request)
        reject = self.rejects.pop(0) if self.rejects else self.mode == "reject"
        return GoalResponse.REJECT if reject else GoalResponse.ACCEPT

    def _on_accepted(self, handle):
        if self.mode == "hang":
            self.hanging.append(handle)
        else:
            handle.execute()

    def _on_cancel(self, handle):
        self.cancels.append(bytes(handle.goal_id.uuid))
        return CancelResponse.ACCEPT

    def _execute(self, handle):
        result = FollowJointTrajectory.Result(error_code=self.error_code)
        if self.error_code:
            result.error_string = "joint elbow_joint is not in the goal"
            handle.abort()
        else:
            handle.succeed()
        return result

    def _on_grip_goal(self, request):
        self.gripper.append((time.monotonic(), request))
        return GoalResponse.ACCEPT

    def _grip(self, handle):
        handle.succeed()
        return GripperCommand.Result(position=handle.request.command.position, reached_goal=True)


@pytest.fixture
def wired(request):
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    node = ExecutorNode(
        context=context,
        parameter_overrides=[
            Parameter("hardware", value="ur"),
            Parameter("use_sim_time", value=True),
            Parameter("service_timeout", value=2.0),
        ],
    )
    probe = rclpy.create_node("probe", context=context)
    # a test function with no_gripper = True runs without the gripper controller
    driver = FakeDriver(probe, gripper=not getattr(request.function, "no_gripper", False))
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(probe)
    clock = probe.create_publisher(Clock, "/clock", 10)
    joints = probe.create_publisher(JointState, "/joint_states", 10)
    scaling = probe.create_publisher(Float64, SPEED_SCALING_TOPIC, 10)
    w = dict(node=node, probe=probe, driver=driver, executor=executor, scaling=[100.0])
    m0 = time.monotonic()

    def sim_now() -> float:
        return SIM0 + (time.monotonic() - m0)

    def tick():  # 100 Hz: sim time at wall rate, the arm at the ready pose, the gripper open
        t = sim_now()
        clock.publish(Clock(clock=to_time(t)))
        state = JointState(
            name=JOINTS + ["left_finger_joint", "right_finger_joint"],
            position=[*READY, 0.07, 0.07],
            velocity=[0.0] * 8,
        )
        state.header.stamp = to_time(t)
        joints.publish(state)
        scaling.publish(Float64(data=w["scaling"][0]))

    probe.create_timer(0.01, tick)

    def world(request, response):
        response.header.stamp, response.header.frame_id = to_time(sim_now() - 0.05), "base_link"
        response.objects, response.basket_id, response.basket_tracked = objects(), 2, True
        return response

    probe.create_service(GetWorldModel, "/world_model", world)
    w["sim_now"] = sim_now
    w["sim_at"] = lambda monotonic: SIM0 + (monotonic - m0)  # the probe's clock: the truth
    yield w
    executor.shutdown()
    driver.destroy()
    probe.destroy_node()
    node.destroy_node()
    rclpy.try_shutdown(context=context)


def objects() -> list[TrackedObject]:
    can = TrackedObject(id=1, label="coke_can", tracked=True)
    can.pose.position.x, can.pose.position.y, can.pose.position.z = 0.45, -0.35, 0.06
    can.pose.orientation.w = 1.0
    can.size.x, can.size.y, can.size.z = 0.066, 0.066, 0.12
    can.grasp_pose.position.x, can.grasp_pose.position.y = 0.45, -0.35
    can.grasp_pose.position.z = 0.09
    can.grasp_pose.orientation.x, can.grasp_pose.orientation.w = 1.0, 0.0  # top-down
    basket = TrackedObject(id=2, label="basket", tracked=True)
    basket.pose.position.x, basket.pose.position.y, basket.pose.orientation.w = 1.2, 0.1, 1.0
    basket.size.x = basket.size.y = 0.4
    return [can, basket]


def spin_until(w, condition, timeout=DELIVERY) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        w["executor"].spin_once(timeout_sec=0.005)
    return condition()


def ready(w, gripper: bool = True):
    node = w["node"]
    assert spin_until(
        w,
        lambda: (
            node.joint_state() is not None
            and node.robot.speed_scaling is not None
            and node.robot.trajectory_client.server_is_ready()
            and (node.robot.gripper_client.server_is_ready() or not gripper)
            and len(node.robot.ticks.ticks) > 20
        ),
    )


def throw_result(w):
    client = ActionClient(w["probe"], ThrowObject, "/throw_object")
    assert spin_until(w, client.server_is_ready)
    sent = client.send_goal_async(ThrowObject.Goal(object_id=0, target_id=0))
    assert spin_until(w, sent.done) and sent.result().accepted
    result = sent.result().get_result_async()
    assert spin_until(w, result.done)
    return result.result().result


def test_the_ur_profile_has_no_sim_topics_and_reads_speed_scaling(wired):
    node = wired["node"]
    topics = dict(node.get_publisher_names_and_types_by_node("executor_node", "/"))
    assert "/arm/joint_trajectory" not in topics and "/gripper/command" not in topics
    ready(wired)
    assert node.robot.speed_scaling == 100.0
    answer = node.set_parameters([Parameter("hardware", value="sim")])[0]
    assert not answer.successful  # read-only


def test_an_aborted_trajectory_ends_the_throw_with_its_code_after_goals_with_the_ur_joints(wired):
    node, driver = wired["node"], wired["driver"]
    driver.error_code = FollowJointTrajectory.Result.INVALID_JOINTS
    ready(wired)
    result = throw_result(wired)
    assert result.reason == ThrowObject.Result.REASON_BAD_INPUT, result.message
    assert "INVALID_JOINTS" in result.message and "elbow_joint" in result.message
    assert "arm stopped" in result.message
    # the gripper opened first, as a GripperCommand goal in the finger joints' units (m here)
    assert spin_until(wired, lambda: len(driver.gripper) >= 1)
    opened = driver.gripper[0][1].command
    assert opened.position == pytest.approx(0.14) and opened.max_effort == pytest.approx(100.0)
    # the approach: the UR joint names, the planned points, on arrival (zero stamp)
    assert spin_until(wired, lambda: len(driver.goals) >= 2)
    approach = driver.goals[0].trajectory
    assert approach.joint_names == JOINTS and to_seconds(approach.header.stamp) == 0.0
    planned = node.robot.goals[0].trajectory
    assert len(approach.points) == len(planned.points) > 10
    # the first point is 0.1 s in: at most 0.5 a t^2 = 0.09 rad from the start at 18 rad/s^2
    assert np.allclose(approach.points[0].positions, READY, atol=0.09 + 1e-6)
    for got, sent in zip(approach.points, planned.points):
        assert np.allclose(got.positions, sent.positions) and np.allclose(
            got.velocities, sent.velocities
        )
        assert to_seconds(got.time_from_start) == to_seconds(sent.time_from_start)
    assert to_seconds(driver.goals[0].goal_time_tolerance) == pytest.approx(
        node.get_parameter("motion_timeout").value
    )
    # then the hold: one point stop_time ahead, at rest
    hold = driver.goals[1].trajectory
    assert len(hold.points) == 1 and np.allclose(hold.points[0].velocities, 0.0)


def test_a_rejected_trajectory_goal_ends_the_throw_with_trajectory_rejected(wired):
    wired["driver"].mode = "reject"
    ready(wired)
    result = throw_result(wired)
    assert result.reason == ThrowObject.Result.REASON_TRAJECTORY_REJECTED, result.message
    assert "rejected the approach goal" in result.message


def test_speed_scaling_at_half_refuses_the_goal_before_anything_moves(wired):
    wired["scaling"][0] = 50.0
    ready(wired)
    assert spin_until(wired, lambda: wired["node"].robot.speed_scaling == 50.0)
    result = throw_result(wired)
    assert result.reason == ThrowObject.Result.REASON_SPEED_SCALING, result.message
    assert "0.500" in result.message and SPEED_SCALING_TOPIC in result.message
    assert "not moved" in result.message
    assert wired["driver"].goals == [] and wired["driver"].gripper == []


def test_without_the_gripper_controller_the_goal_is_refused_before_anything_moves(wired):
    node, driver = wired["node"], wired["driver"]
    ready(wired, gripper=False)
    assert not node.robot.gripper_client.server_is_ready()
    result = throw_result(wired)
    assert result.reason == ThrowObject.Result.REASON_SERVICE_UNAVAILABLE, result.message
    assert GRIPPER_ACTION in result.message and "not moved" in result.message
    assert driver.goals == []


test_without_the_gripper_controller_the_goal_is_refused_before_anything_moves.no_gripper = True


def test_a_succeeded_goal_is_finished_and_a_hold_cancels_the_running_goal(wired):
    node, driver, robot = wired["node"], wired["driver"], wired["node"].robot
    ready(wired)
    robot.send_trajectory(Trajectory("move", np.array([1.0]), READY[None, :], np.zeros((1, 6))))
    assert spin_until(wired, robot.trajectory_finished) and robot.trajectory_failure() is None
    driver.mode = "hang"  # a move still running when the goal is cancelled
    robot.send_trajectory(Trajectory("move", np.array([5.0]), READY[None, :], np.zeros((1, 6))))
    assert spin_until(wired, lambda: robot.trajectory_handle is not None and driver.hanging)
    running = bytes(robot.trajectory_handle.goal_id.uuid)
    node.sequence.hold()
    assert spin_until(wired, lambda: running in driver.cancels)
    assert len(driver.goals) == 3 and len(driver.goals[2].trajectory.points) == 1
    # the hold is the goal now: not finished, and not cancelled
    assert not robot.trajectory_finished() and robot.trajectory_handle is not None
    assert bytes(robot.trajectory_handle.goal_id.uuid) not in driver.cancels


def test_a_rejected_replacement_leaves_the_playing_goal_running_and_the_newest(wired):
    """The swing correction's replacement rejected: the throw it was to replace plays on, not
    cancelled, its result still the one waited for; an ordinary goal rejected fails."""
    driver, robot = wired["driver"], wired["node"].robot
    ready(wired)
    driver.mode = "hang"  # the throw, still playing
    robot.send_trajectory(Trajectory("throw", np.array([5.0]), READY[None, :], np.zeros((1, 6))))
    assert spin_until(wired, lambda: robot.trajectory_handle is not None and driver.hanging)
    playing, number = robot.trajectory_handle, robot.trajectory_number
    driver.mode = "reject"
    turned = Trajectory("swing correction", np.array([5.0]), READY[None, :], np.zeros((1, 6)))
    robot.send_trajectory(turned, 1.0, replacing=True)
    assert robot.trajectory_number == number + 1
    # the rejection answered: the playing goal is the newest again (not a moment waited out)
    assert spin_until(wired, lambda: robot.trajectory_number == number)
    assert robot.trajectory_failure() is None and robot.trajectory_handle is playing
    assert bytes(playing.goal_id.uuid) not in driver.cancels
    robot.send_trajectory(turned, 1.0)  # not a replacement: its rejection is a failure
    assert spin_until(wired, lambda: robot.trajectory_failure() is not None)


@pytest.mark.parametrize("rejected", [False, True])
def test_a_replacement_sent_before_the_playing_goal_was_answered_does_not_cancel_it(
    wired, rejected, monkeypatch
):
    """The throw's answer comes after its replacement (the swing correction) went out: the
    throw is not cancelled as void (a cancel stops the arm before the replacement joins it;
    the controller ends the throw when it takes the replacement). A rejected replacement leaves
    the throw playing, the newest with its handle. The cancels are counted where the robot
    sends them, so that none can still be on its way when the test looks."""
    from rclpy.action.client import ClientGoalHandle

    cancelled = []
    cancel = ClientGoalHandle.cancel_goal_async

    def counted(handle):
        cancelled.append(bytes(handle.goal_id.uuid))
        return cancel(handle)

    monkeypatch.setattr(ClientGoalHandle, "cancel_goal_async", counted)
    driver, robot = wired["driver"], wired["node"].robot
    ready(wired)
    driver.mode, driver.rejects = "hang", [False, rejected]
    throw = Trajectory("throw", np.array([5.0]), READY[None, :], np.zeros((1, 6)))
    robot.send_trajectory(throw)
    number = robot.trajectory_number
    turned = Trajectory("swing correction", np.array([5.0]), READY[None, :], np.zeros((1, 6)))
    robot.send_trajectory(turned, 1.0, replacing=True)  # before the throw's answer is read
    replaced = robot.replaced[number]  # the replacement's record of the throw

    def answered() -> bool:  # both answers read: the throw's fills in its handle
        if replaced[1] is None:
            return False
        if rejected:
            return robot.trajectory_number == number
        return robot.trajectory_handle is not None and robot.trajectory_handle is not replaced[1]

    assert spin_until(wired, answered)
    throw_id = bytes(replaced[1].goal_id.uuid)
    assert throw_id not in cancelled
    if rejected:
        assert robot.trajectory_number == number and robot.trajectory_failure() is None
        assert robot.trajectory_handle is replaced[1]
    else:
        assert robot.trajectory_number == number + 1
        assert bytes(robot.trajectory_handle.goal_id.uuid) == bytes(driver.hanging[1].goal_id.uuid)


def test_a_timed_gripper_goal_is_withheld_when_its_withhold_gives_a_reason_at_the_send(
    wired, monkeypatch
):
    """``withhold`` is asked once, by the send (not when the goal is scheduled): a reason keeps
    the goal from the gripper client and is kept; None lets it go out. When the send happens is
    the scheduler's, asserted on test_ur's fake clock."""
    node, driver, robot = wired["node"], wired["driver"], wired["node"].robot
    ready(wired)
    sends = []
    real_send = robot.gripper_client.send_goal_async
    monkeypatch.setattr(
        robot.gripper_client,
        "send_goal_async",
        lambda goal, *args, **kwargs: sends.append(goal) or real_send(goal, *args, **kwargs),
    )
    for reason in ("the arm stands at the throw's start", None):
        before, received, asked, scheduled = len(sends), len(driver.gripper), [], []
        robot.send_gripper(
            0.14,
            100.0,
            at=node.now() + 0.2,
            withhold=lambda r=reason: asked.append(bool(scheduled)) or r,
        )
        scheduled.append(True)  # send_gripper returned: the goal is scheduled, not sent
        if reason is None:
            assert spin_until(
                wired,
                lambda: len(driver.gripper) > received and robot.gripper_sent_at() is not None,
            )
        else:
            assert spin_until(wired, lambda: robot.release_withheld() == reason)
        assert asked == [True]  # once, after it was scheduled: at the send
        assert len(sends) == before + (reason is None)
        assert robot.release_withheld() == reason
        assert (robot.gripper_sent_at() is None) == (reason is not None)


def test_a_timed_gripper_goal_goes_out_at_its_moment_and_a_new_command_calls_it_off(wired):
    node, driver, robot = wired["node"], wired["driver"], wired["node"].robot
    ready(wired)
    lates, receipts, truth = [], [], []
    for _ in range(5):
        before = len(driver.gripper)
        moment = node.now() + 0.3
        robot.send_gripper(0.14, 100.0, at=moment)
        assert robot.gripper_sent_at() is None  # pending
        # the server's receipt and the executor's record of the send (made by the release
        # thread after the send returned: the receipt may come first)
        assert spin_until(
            wired, lambda: len(driver.gripper) > before and robot.gripper_sent_at() is not None
        )
        what, sent = robot.sent[-1]
        lates.append(sent.late)
        receipts.append(driver.gripper[-1][0] - sent.deadline)
        truth.append(wired["sim_at"](sent.wall) - moment)  # map error + lateness
        assert robot.gripper_sent_at() == sent.sim and sent.moment == moment
    print(
        f"\ntimed gripper goal: sent {1e3 * min(lates):.3f} ... {1e3 * max(lates):.3f} ms after "
        f"its moment (sim time = wall rate here), received by the server "
        f"{1e3 * min(receipts):.2f} ... {1e3 * max(receipts):.2f} ms after it; against the "
        f"probe's true clock the send was {1e3 * min(truth):+.2f} ... "
        f"{1e3 * max(truth):+.2f} ms off"
    )
    # What is exact here: never early against the executor's own clock map (it spins to the
    # deadline, then times the send), and the server gets it after the deadline. How late is
    # a figure, not a pass/fail: a thread on a shared 2-core machine may wait for the CPU or
    # the GIL (80 ms seen once in a fresh-clone CI run next to an evaluation), so it is
    # printed here and measured where it counts, through the full stack (release_send_delay
    # in `ros2 run throw_bringup evaluate --hardware ur`); the scheduler's logic is asserted
    # exactly on test_ur's fake clock.
    assert all(late >= 0.0 for late in lates), lates
    assert all(r >= 0.0 for r in receipts), receipts
    # called off: a command now replaces a pending one, which never reaches the server
    before = len(driver.gripper)
    robot.send_gripper(0.14, 100.0, at=node.now() + 0.3)
    robot.send_gripper(0.0, 100.0)
    end = wired["sim_now"]() + 0.6
    spin_until(wired, lambda: wired["sim_now"]() > end, timeout=5.0)
    assert [g.command.position for _, g in driver.gripper[before:]] == [0.0]
    # a moment already past is refused with a code
    with pytest.raises(Exception) as refused:
        robot.send_gripper(0.14, 100.0, at=node.now() - 0.1)
    assert getattr(refused.value, "reason", None) == "too_fast"
