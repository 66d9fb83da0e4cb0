"""sim_node as a UR5e + Robotiq 2F-140 cell: the driver's actions and topics (throw_sim.ur_driver)
and the gripper controller's action (throw_sim.gripper_controller, in this process here).

Run under the shared DDS lock: flock /tmp/ros-dds.lock python -m pytest -q test/test_ur_driver.py
"""

import math
import os
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import rclpy
from builtin_interfaces.msg import Duration
from control_msgs.action import FollowJointTrajectory, GripperCommand
from control_msgs.msg import JointTolerance, JointTrajectoryControllerState
from geometry_msgs.msg import WrenchStamped
from rclpy.action import ActionClient
from rclpy.action.server import ServerGoalHandle
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import QoSDurabilityPolicy, QoSProfile, QoSReliabilityPolicy
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, String
from tf2_msgs.msg import TFMessage
from trajectory_msgs.msg import JointTrajectoryPoint

from throw_core.kinematics import forward_kinematics, inverse_kinematics, rot_z
from throw_core.objects import grasp_point
from throw_core.ros_time import to_seconds, to_time
from throw_sim import jtc
from throw_sim.sim_node import SimNode
from throw_core.ur_cell import (
    CONTROLLER_STATE,
    GRIPPER_ACTION,
    SPEED_SCALING_TOPIC,
    TRAJECTORY_ACTION,
    WRENCH_TOPIC,
)
from throw_sim.gripper_controller import GripperController

DOMAIN_ID = 195
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
JOINTS = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
]
LATCHED = QoSProfile(
    depth=1,
    reliability=QoSReliabilityPolicy.RELIABLE,
    durability=QoSDurabilityPolicy.TRANSIENT_LOCAL,
)


@pytest.fixture(scope="module")
def ros():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    sim = SimNode(
        context=context,
        parameter_overrides=[
            Parameter("image_width", value=64),
            Parameter("image_height", value=48),
            Parameter("camera_rate", value=1.0),
            Parameter("real_time_factor", value=0.0),
            Parameter("start_task", value=1),
        ],
    )
    controller = GripperController(  # the normal scheduler: this process is the test's
        context=context,
        parameter_overrides=[
            Parameter("process_priority", value=0),
            Parameter("process_nice", value=0),
        ],
    )
    probe = rclpy.create_node("probe", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(sim)
    executor.add_node(controller)
    executor.add_node(probe)
    inbox = {
        k: [] for k in ("joints", "state", "scaling", "wrench", "tf", "tf_static", "description")
    }
    probe.create_subscription(JointState, "/joint_states", inbox["joints"].append, 10)
    # deep enough for a second of both (100 Hz): none dropped while this executor is busy
    probe.create_subscription(
        JointTrajectoryControllerState, CONTROLLER_STATE, inbox["state"].append, 200
    )
    probe.create_subscription(Float64, SPEED_SCALING_TOPIC, inbox["scaling"].append, 200)
    probe.create_subscription(WrenchStamped, WRENCH_TOPIC, inbox["wrench"].append, 100)
    probe.create_subscription(TFMessage, "/tf", inbox["tf"].append, 100)
    probe.create_subscription(TFMessage, "/tf_static", inbox["tf_static"].append, LATCHED)
    probe.create_subscription(String, "/robot_description", inbox["description"].append, LATCHED)
    arm = ActionClient(probe, FollowJointTrajectory, TRAJECTORY_ACTION)
    gripper = ActionClient(probe, GripperCommand, GRIPPER_ACTION)
    assert arm.wait_for_server(timeout_sec=10.0) and gripper.wait_for_server(timeout_sec=10.0)
    yield sim, executor, inbox, arm, gripper, controller
    arm.destroy()
    gripper.destroy()
    executor.shutdown()
    probe.destroy_node()
    controller.destroy_node()
    sim.destroy_node()
    rclpy.try_shutdown(context=context)


def spin_until(executor, condition, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
        if condition():
            return True
    return False


def spin_sim(sim, executor, seconds):
    """Let ``seconds`` of sim time pass."""
    until = sim.runner.time + seconds
    assert spin_until(executor, lambda: sim.runner.time >= until)


def _goal(names, points, stamp=0.0, goal_tolerance=None, goal_time=0.0):
    goal = FollowJointTrajectory.Goal()
    goal.trajectory.joint_names = list(names)
    goal.trajectory.header.stamp = to_time(stamp)
    for t, q, v in points:
        p = JointTrajectoryPoint(positions=[float(x) for x in q], time_from_start=to_time(t))
        if v is not None:
            p.velocities = [float(x) for x in v]
        goal.trajectory.points.append(p)
    if goal_tolerance is not None:
        goal.goal_tolerance = [JointTolerance(name=n, position=goal_tolerance) for n in names]
    goal.goal_time_tolerance = Duration(
        sec=int(goal_time), nanosec=int(round((goal_time % 1) * 1e9))
    )
    return goal


def send(executor, client, goal, feedback=None):
    future = client.send_goal_async(goal, feedback_callback=feedback)
    assert spin_until(executor, future.done)
    return future.result()


def result_of(executor, handle, timeout=60.0):
    future = handle.get_result_async()
    assert spin_until(executor, future.done, timeout)
    return future.result()


def _move(sim, offsets, seconds=1.0):
    q0 = sim.runner.arm_positions()
    return q0, q0 + np.asarray(offsets, dtype=float), seconds


@pytest.mark.parametrize(
    "case, code",
    [
        ("wrong_name", jtc.INVALID_JOINTS),
        ("missing_joint", jtc.INVALID_JOINTS),
        ("empty_points", jtc.INVALID_GOAL),
        ("unordered_times", jtc.INVALID_GOAL),
        ("nan", jtc.INVALID_GOAL),
        ("stale_stamp", jtc.OLD_HEADER_TIMESTAMP),
        ("over_position", jtc.INVALID_GOAL),
        ("over_velocity", jtc.INVALID_GOAL),
        ("moving_at_end", jtc.INVALID_GOAL),
        ("too_fast", jtc.INVALID_GOAL),
    ],
)
def test_bad_goals_are_rejected_with_their_code_and_the_arm_stays(ros, case, code):
    sim, executor, _, arm, _, _ = ros
    spin_sim(sim, executor, 0.05)
    q0 = sim.runner.arm_positions()
    q1 = q0 + 0.1
    names, points, stamp = list(JOINTS), [(1.0, q1, None)], 0.0
    if case == "wrong_name":
        names[2] = "elbow"
    elif case == "missing_joint":
        names, points = names[:5], [(1.0, q1[:5], None)]
    elif case == "empty_points":
        points = []
    elif case == "unordered_times":
        points = [(1.0, q1, None), (0.5, q0, None)]
    elif case == "nan":
        points = [(1.0, np.r_[q1[:3], math.nan, q1[4:]], None)]
    elif case == "stale_stamp":
        stamp = sim.runner.time - 2.0  # a 1 s trajectory that began 2 s ago
    elif case == "over_position":
        points = [(60.0, np.r_[q0[:2], 3.3, q0[3:]], None)]  # the elbow beyond +-180 deg
    elif case == "over_velocity":
        points = [(1.0, q1, np.full(6, 4.0)), (2.0, q1, np.zeros(6))]  # 4 rad/s > 3.14
    elif case == "moving_at_end":
        points = [(1.0, q1, np.full(6, 0.1))]
    elif case == "too_fast":
        points = [(0.1, q0 + 1.0, None)]  # 10 rad/s implied
    before = sim.counts["trajectory_goals_rejected"]
    handle = send(executor, arm, _goal(names, points, stamp))
    assert not handle.accepted
    assert sim.counts["trajectory_goals_rejected"] == before + 1
    assert sim.ur.last_refusal.startswith(jtc.CODE_NAMES[code] + ":"), sim.ur.last_refusal
    spin_sim(sim, executor, 0.3)
    assert np.allclose(sim.runner.arm_positions(), q0, atol=2e-3)  # nothing moved


def test_a_good_trajectory_ends_successful_at_its_end_point_with_feedback(ros, monkeypatch):
    sim, executor, inbox, arm, _, _ = ros
    q0, q1, seconds = _move(sim, [0.3, -0.2, 0.25, 0.1, -0.1, 0.2])
    # the rate is asserted on what the driver publishes (recorded at the goal handle), not on
    # what crosses DDS: at real_time_factor 0 a burst can overrun the feedback topic's queue
    sent = []
    publish = ServerGoalHandle.publish_feedback

    def record(handle, message):
        sent.append(message)
        publish(handle, message)

    monkeypatch.setattr(ServerGoalHandle, "publish_feedback", record)
    feedback = []
    handle = send(
        executor,
        arm,
        _goal(JOINTS, [(seconds, q1, None)]),
        feedback=lambda m: feedback.append(m.feedback),
    )
    assert handle.accepted
    start = sim.runner.follower.start_time
    result = result_of(executor, handle)
    assert result.status == 4 and result.result.error_code == jtc.SUCCESSFUL  # SUCCEEDED
    assert result.result.error_string == "Goal successfully reached!"
    assert sim.runner.time - start >= seconds - 0.02
    assert np.allclose(sim.runner.arm_positions(), q1, atol=0.02)
    # feedback at the action monitor rate, 20 Hz of sim time, for the whole goal
    stamps = np.array([to_seconds(m.header.stamp) for m in sent])
    assert len(stamps) >= math.floor(seconds / 0.05)
    assert np.allclose(np.diff(stamps), 0.05, atol=0.005)
    # what arrived is some of what was sent, with names and a consistent error
    assert feedback and {to_seconds(m.header.stamp) for m in feedback} <= set(stamps)
    last = feedback[-1]
    assert list(last.joint_names) == JOINTS
    assert np.allclose(
        np.asarray(last.desired.positions) - last.actual.positions, last.error.positions
    )
    assert len(inbox["state"]) > 0 and list(inbox["state"][-1].joint_names) == JOINTS


def test_controller_state_and_speed_scaling_come_at_100_hz_of_sim_time(ros, monkeypatch):
    sim, executor, inbox, _, _, _ = ros
    # The rate is the publisher's: what it sends, stamped in sim time. What a loaded probe
    # receives of it is DDS's and the host's (CI: 89 of 100 by the window's end; a median of
    # the received stamps' spacing was thrown off by the drops on a loaded machine).
    sent = {"state": [], "scaling": 0}
    state_publish, scaling_publish = sim.ur.state_pub.publish, sim.ur.scaling_pub.publish

    def state(msg):
        sent["state"].append(to_seconds(msg.header.stamp))
        state_publish(msg)

    def scaling(msg):
        sent["scaling"] += 1
        scaling_publish(msg)

    sim.set_parameters([Parameter("real_time_factor", value=1.0)])  # no bursts to overrun
    try:
        spin_sim(sim, executor, 0.1)
        inbox["state"].clear()
        monkeypatch.setattr(sim.ur.state_pub, "publish", state)
        monkeypatch.setattr(sim.ur.scaling_pub, "publish", scaling)
        spin_sim(sim, executor, 1.0)
        monkeypatch.undo()
    finally:
        sim.set_parameters([Parameter("real_time_factor", value=0.0)])
    stamps = np.array(sent["state"])
    # and they reach a subscriber (a loaded one late), as sent, with the UR joint names: spun
    # until the window's last one is in
    assert spin_until(
        executor, lambda: any(to_seconds(m.header.stamp) >= stamps[-1] for m in inbox["state"])
    )
    # 100 Hz on the 240 Hz physics steps: every 2 or 3 steps, 0.01 s apart on average
    steps = np.round(np.diff(stamps) * 240.0)
    assert set(steps) <= {2.0, 3.0}, steps
    assert (stamps[-1] - stamps[0]) / (len(stamps) - 1) == pytest.approx(0.01, abs=2e-4)
    assert len(stamps) >= 99
    assert sent["scaling"] == len(stamps)  # the speed scaling goes out with every state
    received = {to_seconds(m.header.stamp) for m in inbox["state"]}
    inside = {t for t in received if stamps[0] <= t <= stamps[-1]}
    assert inside and inside <= set(stamps)
    assert all(list(m.joint_names) == JOINTS for m in inbox["state"])


def test_a_new_goal_replaces_the_running_one_which_aborts_with_invalid_goal(ros):
    sim, executor, _, arm, _, _ = ros
    q0, q1, _ = _move(sim, [0.4, 0.0, 0.0, 0.0, 0.0, 0.0])
    first = send(executor, arm, _goal(JOINTS, [(3.0, q1, None)]))
    spin_sim(sim, executor, 0.5)
    q2 = q0 + np.array([0.0, 0.0, 0.0, 0.2, 0.0, 0.0])
    second = send(executor, arm, _goal(JOINTS, [(1.0, q2, None)]))
    assert first.accepted and second.accepted
    replaced = result_of(executor, first)
    assert replaced.status == 6  # ABORTED
    assert replaced.result.error_code == jtc.INVALID_GOAL
    assert replaced.result.error_string == "Current goal preempted by new incoming action."
    done = result_of(executor, second)
    assert done.result.error_code == jtc.SUCCESSFUL
    assert np.allclose(sim.runner.arm_positions(), q2, atol=0.02)


def test_a_goal_stamped_as_the_playing_one_joins_it_from_the_commanded_state(ros):
    """A trajectory replacement (the executor's swing correction): the second goal carries the
    first's stamp and only points still ahead; the arm goes on from where it is commanded, with
    no step, to the second's end."""
    sim, executor, _, arm, _, _ = ros
    # in real time: as fast as it can, the sim would run past the join while the goal flies
    sim.set_parameters([Parameter("real_time_factor", value=1.0)])
    try:
        _joined(sim, executor, arm)
    finally:
        sim.set_parameters([Parameter("real_time_factor", value=0.0)])


def _joined(sim, executor, arm):
    spin_sim(sim, executor, 0.05)
    q0 = sim.runner.arm_positions()
    stamp = sim.runner.time + 0.2
    t = np.linspace(0.02, 2.0, 100)
    s = t / 2.0
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    rate = (30 * s**2 - 60 * s**3 + 30 * s**4) / 2.0
    q = np.tile(q0, (100, 1))
    qd = np.zeros((100, 6))
    q[:, 3], qd[:, 3] = q0[3] + 0.6 * shape, 0.6 * rate  # wrist 1 swings 0.6 rad
    first = send(executor, arm, _goal(JOINTS, list(zip(t, q, qd)), stamp=stamp))
    until = stamp + 1.0
    assert spin_until(executor, lambda: sim.runner.time >= until)
    turned_q, turned_qd = q.copy(), qd.copy()
    u = np.clip((t - 1.2) / 0.5, 0.0, 1.0)
    turned_q[:, 5] = q0[5] + 0.2 * (10 * u**3 - 15 * u**4 + 6 * u**5)  # and wrist 3 turns
    turned_qd[:, 5] = 0.2 * (30 * u**2 - 60 * u**3 + 30 * u**4) / 0.5
    ahead = t > sim.runner.time - stamp + 0.05
    rest = list(zip(t[ahead], turned_q[ahead], turned_qd[ahead]))
    second = send(executor, arm, _goal(JOINTS, rest, stamp=stamp))
    assert first.accepted and second.accepted
    seen = [(sim.runner.time, np.asarray(sim.runner.desired[0]))]
    while sim.runner.time < stamp + 1.4:  # through the join and the turn's start
        executor.spin_once(timeout_sec=0.01)
        if sim.runner.time > seen[-1][0]:
            seen.append((sim.runner.time, np.asarray(sim.runner.desired[0])))
    speeds = [np.max(np.abs(b - a)) / (tb - ta) for (ta, a), (tb, b) in zip(seen, seen[1:])]
    assert max(speeds) < 1.1  # the wrist's 0.56 rad/s at most, and no step at the join
    assert result_of(executor, first).result.error_string == (
        "Current goal preempted by new incoming action."
    )
    done = result_of(executor, second)
    assert done.result.error_code == jtc.SUCCESSFUL
    assert np.allclose(sim.runner.arm_positions(), turned_q[-1], atol=0.02)
    assert sim.runner.time == pytest.approx(stamp + 2.0, abs=0.1)  # on the first's clock


def test_cancel_holds_the_arm_where_it_is(ros):
    sim, executor, _, arm, _, _ = ros
    q0, q1, _ = _move(sim, [-0.5, 0.0, 0.0, 0.0, 0.3, 0.0])
    handle = send(executor, arm, _goal(JOINTS, [(2.0, q1, None)]))
    spin_sim(sim, executor, 0.8)
    cancel = handle.cancel_goal_async()
    assert spin_until(executor, cancel.done)
    result = result_of(executor, handle)
    assert result.status == 5  # CANCELED
    spin_sim(sim, executor, 0.3)  # the arm brakes to the hold
    held = sim.runner.arm_positions()
    spin_sim(sim, executor, 1.5)  # past the cancelled trajectory's end
    assert np.allclose(sim.runner.arm_positions(), held, atol=1e-3)
    assert np.abs(held - q1).max() > 0.1 and np.abs(held - q0).max() > 0.1  # stopped between


def test_outside_the_goal_tolerance_after_the_goal_time_aborts_goal_tolerance_violated(ros):
    sim, executor, _, arm, _, _ = ros
    q0, q1, seconds = _move(sim, [0.1, 0.0, 0.0, 0.0, 0.0, 0.0], 0.5)
    handle = send(
        executor, arm, _goal(JOINTS, [(seconds, q1, None)], goal_tolerance=1e-9, goal_time=0.2)
    )
    result = result_of(executor, handle)
    assert result.status == 6
    assert result.result.error_code == jtc.GOAL_TOLERANCE_VIOLATED
    assert "goal_time_tolerance" in result.result.error_string


def test_leaving_the_path_tolerance_aborts_and_names_the_joint_and_its_error(ros, monkeypatch):
    sim, executor, _, arm, _, _ = ros
    warnings = []
    monkeypatch.setattr(sim.ur.log, "warning", warnings.append, raising=False)
    q0, q1, seconds = _move(sim, [0.0, -0.3, 0.0, 0.0, 0.0, 0.0], 0.5)
    goal = _goal(JOINTS, [(seconds, q1, None)])
    # a tight tolerance on the moved joint alone (the others keep the default 0.2 rad)
    goal.path_tolerance = [JointTolerance(name=JOINTS[1], position=1e-4)]
    result = result_of(executor, send(executor, arm, goal))
    assert result.status == 6
    assert result.result.error_code == jtc.PATH_TOLERANCE_VIOLATED
    failed = [w for w in warnings if w.startswith("State tolerances failed")]
    assert len(failed) == 1 and f"joint 1 ({JOINTS[1]})" in failed[0], warnings
    error = float(failed[0].split("Position Error: ")[1].split(",")[0])
    assert abs(error) > 1e-4 and "Position Tolerance: 0.000100" in failed[0]


def test_a_future_stamp_starts_the_trajectory_then(ros):
    sim, executor, _, arm, _, _ = ros
    # in real time here: as fast as it can, the sim would run past the start in one tick
    sim.set_parameters([Parameter("real_time_factor", value=1.0)])
    try:
        q0, q1, seconds = _move(sim, [0.0, 0.0, 0.2, 0.0, 0.0, 0.0], 0.5)
        start = sim.runner.time + 1.0
        handle = send(executor, arm, _goal(JOINTS, [(seconds, q1, None)], stamp=start))
        assert handle.accepted and sim.runner.time < start - 0.3
        spin_until(executor, lambda: sim.runner.time >= start - 0.05)
        assert sim.runner.time < start
        assert abs(sim.runner.arm_positions()[2] - q0[2]) < 1e-3  # the elbow waits
        result = result_of(executor, handle)
    finally:
        sim.set_parameters([Parameter("real_time_factor", value=0.0)])
    assert result.result.error_code == jtc.SUCCESSFUL
    assert sim.runner.time >= start + seconds - 0.01


def test_speed_scaling_is_published_in_percent_and_slows_the_trajectory(ros):
    sim, executor, inbox, arm, _, _ = ros
    spin_sim(sim, executor, 0.1)
    assert inbox["scaling"] and inbox["scaling"][-1].data == pytest.approx(100.0)
    try:
        assert sim.set_parameters([Parameter("speed_scaling", value=0.5)])[0].successful
        # (messages published before the change may still be on their way)
        assert spin_until(executor, lambda: inbox["scaling"][-1].data == 50.0)
        assert spin_until(executor, lambda: inbox["state"][-1].speed_scaling_factor == 0.5)
        q0, q1, seconds = _move(sim, [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], 1.0)
        handle = send(executor, arm, _goal(JOINTS, [(seconds, q1, None)]))
        start = sim.runner.follower.start_time  # when the controller began it
        result = result_of(executor, handle)
        assert result.result.error_code == jtc.SUCCESSFUL
        # 1 s of trajectory at half speed, in sim time from the controller's start to its own
        # end of the goal (not to the result's arrival here, which DDS and this test's spin
        # delay while the sim runs on at real_time_factor 0): unscaled it would end after ~1 s
        took = sim.ur.arm_finished_at - start
        assert 2 * seconds - 0.01 <= took <= 2 * seconds + 0.6
    finally:
        sim.set_parameters([Parameter("speed_scaling", value=1.0)])
    refused = sim.set_parameters([Parameter("speed_scaling", value=1.5)])[0]
    assert not refused.successful


def _gripper_goal(position, effort=50.0):
    goal = GripperCommand.Goal()
    goal.command.position, goal.command.max_effort = float(position), float(effort)
    return goal


@pytest.mark.parametrize("position", [math.nan, -0.01, 0.2])
def test_gripper_goals_out_of_range_are_rejected(ros, position):
    sim, executor, _, _, gripper, controller = ros
    handle = send(executor, gripper, _gripper_goal(position))
    assert not handle.accepted
    assert "gripper position must lie in" in controller.last_refusal


def _wrench_mean(sim, executor, inbox, samples=480):
    inbox["wrench"].clear()
    assert spin_until(executor, lambda: len(inbox["wrench"]) >= samples, 120.0)
    msgs = inbox["wrench"][:samples]
    assert all(m.header.frame_id == "tool0" for m in msgs)
    return np.array([[m.wrench.force.x, m.wrench.force.y, m.wrench.force.z] for m in msgs])


def test_empty_close_reaches_its_goal_and_the_wrench_has_no_load(ros):
    sim, executor, inbox, _, gripper, _ = ros
    handle = send(executor, gripper, _gripper_goal(0.0))
    assert handle.accepted
    start = sim.runner.time
    result = result_of(executor, handle)
    assert result.status == 4
    assert result.result.reached_goal and not result.result.stalled
    assert result.result.position == pytest.approx(0.0, abs=0.002)
    # the latency passes before the fingers move: 0.14 m at 2 x 0.15 m/s takes ~0.47 s
    assert sim.runner.time - start > sim.runner.gripper_latency + 0.3
    forces = _wrench_mean(sim, executor, inbox)
    std = sim.get_parameter("force_noise_std").value
    assert forces.std(axis=0) == pytest.approx([std] * 3, rel=0.2)  # the configured noise
    assert np.all(np.abs(forces.mean(axis=0)) < 4 * std / math.sqrt(len(forces)))


def test_closing_on_an_object_stalls_and_the_wrench_is_its_weight_in_tool0(ros):
    sim, executor, inbox, _, gripper, _ = ros
    runner = sim.runner
    runner.start_episode(1, object_name="mustard_bottle", seed=3)
    open_goal = send(executor, gripper, _gripper_goal(0.14))
    assert result_of(executor, open_goal).result.reached_goal
    # put the open hand around the object, top-down (tool z down), as a pick would
    spec = runner.world.object_spec
    com, _ = runner.world.object_pose()
    target = np.eye(4)
    target[:3, :3] = np.diag([1.0, -1.0, -1.0])
    target[:3, 3] = com - np.asarray(spec["com_offset"]) + grasp_point(spec, runner.cfg["robot"])
    seed = np.radians([180.0, -80.0, 100.0, -110.0, -90.0, 0.0])
    seed[0] += math.atan2(target[1, 3], target[0, 3])
    q = inverse_kinematics(
        runner.world.kernel.dh, target, seed, runner.cfg["robot"]["gripper"]["tcp_offset"]
    )
    runner.world._set_arm(q)
    runner.follower.stop(q)
    spin_sim(sim, executor, 0.2)
    handle = send(executor, gripper, _gripper_goal(0.0))
    result = result_of(executor, handle)
    assert result.status == 4
    assert result.result.stalled and not result.result.reached_goal
    assert runner.held
    assert result.result.position > 0.02  # the pads rest on the object
    mass = runner.world.pb.getDynamicsInfo(runner.world.object_id, -1)[0]
    q_now = runner.arm_positions()
    tool0 = forward_kinematics(runner.world.kernel.dh, q_now)[-1]
    expected = tool0[:3, :3].T @ np.array([0.0, 0.0, -9.81 * mass])  # its weight, in tool0
    forces = _wrench_mean(sim, executor, inbox)
    std = sim.get_parameter("force_noise_std").value
    error = np.abs(forces.mean(axis=0) - expected)
    assert np.all(error < 4 * std / math.sqrt(len(forces))), (forces.mean(axis=0), expected)
    assert abs(expected[2]) > 5.0  # tool z down: the weight pulls along +z of tool0


def _transforms(messages):
    out = {}
    for msg in messages:
        for t in msg.transforms:
            m = np.eye(4)
            r = t.transform.rotation
            m[:3, :3] = Rotation.from_quat([r.x, r.y, r.z, r.w]).as_matrix()
            m[:3, 3] = [
                t.transform.translation.x,
                t.transform.translation.y,
                t.transform.translation.z,
            ]
            out[(t.header.frame_id, t.child_frame_id)] = (m, t.header.stamp)
    return out


def _compose(edges, child):
    parents = {c: (p, m) for (p, c), (m, _) in edges.items()}
    pose = np.eye(4)
    while child in parents:
        parent, m = parents[child]
        pose = m @ pose
        child = parent
    assert child == "base_link"
    return pose


def test_tf_equals_the_dh_kinematics_at_several_joint_states(ros):
    sim, executor, inbox, _, _, _ = ros
    assert spin_until(executor, lambda: inbox["tf_static"])
    static = _transforms(inbox["tf_static"])
    rng = np.random.default_rng(5)
    dh = sim.runner.world.kernel.dh
    links = [
        "shoulder_link",
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
    ]
    for _ in range(3):
        q = rng.uniform(-2.5, 2.5, size=6)
        sim.runner.world._set_arm(q)
        sim.runner.follower.stop(q)
        spin_sim(sim, executor, 0.05)
        inbox["tf"].clear()
        inbox["joints"].clear()

        # a joint state and the tf of the same instant (tf goes out with every joint state)
        def pair():
            stamps = {(m.header.stamp.sec, m.header.stamp.nanosec): m for m in inbox["joints"]}
            for t in inbox["tf"]:
                key = (t.transforms[0].header.stamp.sec, t.transforms[0].header.stamp.nanosec)
                if key in stamps:
                    return t, stamps[key]
            return None

        assert spin_until(executor, lambda: pair() is not None)
        tf, msg = pair()
        positions = dict(zip(msg.name, msg.position))
        q_now = np.array([positions[n] for n in JOINTS])
        edges = {**static, **_transforms([tf])}
        frames = forward_kinematics(dh, q_now)
        # the URDF's origins carry 6 significant digits (1.5708 for pi/2): up to ~1e-5 off
        for i, link in enumerate(links):
            got = _compose(edges, link)
            assert np.allclose(got, frames[i] @ rot_z(q_now[i]), atol=3e-5), (
                link,
                q_now,
                [(t.child_frame_id, t.transform.rotation) for t in tf.transforms],
            )
        tool0 = _compose(edges, "tool0")
        assert np.allclose(tool0, frames[6], atol=3e-5)
        flange = _compose(edges, "flange")  # ur_description's: x out of the flange
        assert np.allclose(flange[:3, 0], tool0[:3, 2], atol=1e-9)
        assert np.allclose(flange[:3, 3], tool0[:3, 3], atol=1e-9)
    optical = _compose(static, "camera_color_optical_frame")
    assert np.allclose(optical, sim.runner.world.camera_pose(), atol=1e-9)
    camera_link = _compose(static, "camera_link")  # REP 103: x forward = optical z
    assert np.allclose(camera_link[:3, 0], optical[:3, 2], atol=1e-9)
    assert np.allclose(camera_link[:3, 1], -optical[:3, 0], atol=1e-9)


def test_robot_description_parses_and_names_the_ur_joints_and_frames(ros):
    sim, executor, inbox, _, _, _ = ros
    assert spin_until(executor, lambda: inbox["description"])
    text = inbox["description"][-1].data
    assert text == sim.runner.world.urdf_path.read_text()  # the file PyBullet loaded
    root = ET.fromstring(text)
    joints = {j.get("name"): j.get("type") for j in root.findall("joint")}
    assert all(joints[n] == "revolute" for n in JOINTS)
    links = {link.get("name") for link in root.findall("link")}
    assert {
        "base_link",
        "shoulder_link",
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
        "flange",
        "tool0",
        "camera_link",
        "camera_color_optical_frame",
    } <= links
