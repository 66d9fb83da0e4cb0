"""executor_node's ROS wiring through DDS (its own domain): parameters from the YAML, the action's
result codes, /clock, /joint_states, /world_model, /plan_throw (with the measured object),
/protective_stop, the wrist F/T recording, /arm/joint_trajectory and /gripper/command. A probe
node plays the other side; no simulator. The sequence's behaviour is test_sequence.py's (no
DDS); the whole stack is throw_system_tests'. Every wait here is for DDS delivery (a generous
wall limit), none is a timing margin under test."""

import os
import time

import numpy as np
import pytest
import rclpy
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from geometry_msgs.msg import WrenchStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory

from throw_core.config import load_config
from throw_core.parameters import node_defaults
from throw_core.ros_time import to_seconds, to_time
from throw_core.ur_cell import WRENCH_TOPIC
from throw_executor.executor_node import SPECS, ExecutorNode
from throw_executor.sequence import ObjectMeasurement
from throw_interfaces.action import ThrowObject
from throw_interfaces.msg import GripperCommand, TrackedObject
from throw_interfaces.srv import GetWorldModel, PlanThrow

DOMAIN_ID = 141
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
DELIVERY = 15.0  # s of wall time for DDS discovery and delivery
SIM_NOW = 50.0
CFG = load_config()
JOINTS = list(CFG["robot"]["ur5e"]["joint_names"])


@pytest.fixture
def wired():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    node = ExecutorNode(
        context=context,
        parameter_overrides=[
            # the sim profile's topics, which this fake sim answers (test_ur_robot.py: ur's)
            Parameter("hardware", value="sim"),
            Parameter("use_sim_time", value=True),
            Parameter("service_timeout", value=1.0),
        ],
    )
    probe = rclpy.create_node("probe", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(probe)
    got = {"trajectories": [], "gripper": []}
    probe.create_subscription(
        JointTrajectory, "/arm/joint_trajectory", got["trajectories"].append, 10
    )
    probe.create_subscription(GripperCommand, "/gripper/command", got["gripper"].append, 10)
    clock = probe.create_publisher(Clock, "/clock", 10)
    joints = probe.create_publisher(JointState, "/joint_states", 10)
    yield dict(node=node, probe=probe, executor=executor, got=got, clock=clock, joints=joints)
    executor.shutdown()
    probe.destroy_node()
    node.destroy_node()
    rclpy.try_shutdown(context=context)


def spin_until(w, condition, timeout=DELIVERY) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        w["executor"].spin_once(timeout_sec=0.02)
    return condition()


def publish_clock_until_seen(w, t=SIM_NOW):
    assert spin_until(
        w, lambda: (w["clock"].publish(Clock(clock=to_time(t))), w["node"].now() == t)[1]
    )


def run(w, coroutine):
    task = w["executor"].create_task(coroutine)
    assert spin_until(w, task.done)
    return task.result()


def goal_result(w, **fields):
    client = ActionClient(w["probe"], ThrowObject, "/throw_object")
    assert spin_until(w, client.server_is_ready)
    sent = client.send_goal_async(ThrowObject.Goal(**fields))
    assert spin_until(w, sent.done) and sent.result().accepted
    result = sent.result().get_result_async()
    assert spin_until(w, result.done)
    return result.result()


def serve_world(w, objects, stamp):
    def answer(request, response):
        response.header.stamp, response.header.frame_id = to_time(stamp), "base_link"
        response.objects, response.basket_id, response.basket_tracked = objects, 2, True
        return response

    return w["probe"].create_service(GetWorldModel, "/world_model", answer)


def publish_joint_state_until_seen(w, q, opening=0.06):
    state = JointState(
        name=JOINTS + ["left_finger_joint", "right_finger_joint"],
        position=[*q, opening / 2, opening / 2],
        velocity=[0.0] * 8,
    )
    state.header.stamp = to_time(SIM_NOW)
    node = w["node"]
    assert spin_until(w, lambda: (w["joints"].publish(state), node.joint_state() is not None)[1])


def basket() -> TrackedObject:
    b = TrackedObject(id=2, label="basket", tracked=True)
    b.pose.position.x, b.pose.position.y, b.pose.orientation.w = 1.2, 0.1, 1.0
    b.size.x = b.size.y = 0.4
    return b


def test_the_declared_parameters_are_the_yaml_defaults_and_bad_values_are_refused(wired):
    node = wired["node"]
    defaults = node_defaults("executor_node", SPECS)
    assert set(defaults) == set(SPECS)
    overridden = {"service_timeout": 1.0, "hardware": "sim"}  # by the fixture
    for name, value in defaults.items():
        assert node.get_parameter(name).value == overridden.get(name, value), name
    # outside its range: refused with the reason, the value kept
    answer = node.set_parameters([Parameter("start_margin", value=0.9)])[0]
    assert not answer.successful and "start_margin" in answer.reason
    assert node.get_parameter("start_margin").value == defaults["start_margin"]


def test_no_world_model_service_ends_the_goal_with_service_unavailable(wired):
    publish_clock_until_seen(wired)
    response = goal_result(wired, object_id=0, target_id=0)
    assert response.status == 6  # GoalStatus.STATUS_ABORTED
    result = response.result
    assert not result.success and result.reason == ThrowObject.Result.REASON_SERVICE_UNAVAILABLE
    assert wired["got"]["trajectories"] == []


def test_the_world_model_and_clock_reach_the_sequence_and_its_codes_reach_the_result(wired):
    publish_clock_until_seen(wired)
    publish_joint_state_until_seen(wired, np.zeros(6))
    service = serve_world(wired, [basket()], SIM_NOW - 0.1)
    result = goal_result(wired, object_id=0, target_id=0).result
    assert result.reason == ThrowObject.Result.REASON_NO_GRASPABLE_OBJECT, result.message
    assert wired["got"]["trajectories"] == [] and wired["got"]["gripper"] == []
    # 5 s old on the sim clock the executor read from /clock: stale (not asked again: the
    # clock stands still here; the retry is test_sequence's)
    wired["node"].set_parameters([Parameter("transient_wait", value=0.0)])
    wired["probe"].destroy_service(service)
    serve_world(wired, [basket()], SIM_NOW - 5.0)
    result = goal_result(wired, object_id=0, target_id=0).result
    assert result.reason == ThrowObject.Result.REASON_STALE_WORLD_MODEL, result.message
    # the world model's tracks as the sequence reads them
    world = run(wired, wired["node"].world_model(5.0))
    assert world.basket_id == 2 and world.basket_tracked and world.stamp == SIM_NOW - 5.0
    assert world.objects[0].label == "basket" and np.allclose(
        world.objects[0].position, [1.2, 0.1, 0]
    )


def test_plan_throw_answers_reach_the_sequence_with_their_code(wired):
    requests = []

    def answer(request, response):
        requests.append(request)
        response.success, response.reason = False, PlanThrow.Response.REASON_OUTSIDE_ENVELOPE
        response.message = "outside"
        return response

    wired["probe"].create_service(PlanThrow, "/plan_throw", answer)
    measured = ObjectMeasurement(np.array([0.07, 0.066, 0.12]), 0.065, 0.352)
    decision = run(wired, wired["node"].plan_throw(3, 4, measured, 5.0))
    assert [(r.object_id, r.target_id) for r in requests] == [(3, 4)]
    assert not decision.success and decision.reason == "outside_envelope"
    sent = requests[-1]
    assert (sent.object_size.x, sent.object_size.y, sent.object_size.z) == (0.07, 0.066, 0.12)
    assert (sent.grasp_width, sent.held_mass) == (0.065, 0.352)
    # what was not measured goes as PlanThrow's "not measured", never as a value
    run(wired, wired["node"].plan_throw(3, 4, ObjectMeasurement(), 5.0))
    sent = requests[-1]
    assert (sent.object_size.x, sent.object_size.y, sent.object_size.z) == (0.0, 0.0, 0.0)
    assert sent.grasp_width < 0 and sent.held_mass < 0


def test_the_wrench_and_joint_states_are_recorded_only_between_start_and_stop(wired):
    node = wired["node"]
    wrench = wired["probe"].create_publisher(WrenchStamped, WRENCH_TOPIC, 10)
    q = np.radians([10.0, -90.0, 20.0, -30.0, 90.0, 5.0])

    def publish(stamp, frame="tool0", force=(0.0, 0.0, 3.4)):
        msg = WrenchStamped()
        msg.header.stamp, msg.header.frame_id = to_time(stamp), frame
        msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z = force
        wrench.publish(msg)
        state = JointState(name=JOINTS, position=list(q), velocity=[0.0] * 6)
        state.header.stamp = to_time(stamp)
        wired["joints"].publish(state)

    assert spin_until(wired, lambda: wrench.get_subscription_count() > 0)
    # not recording: nothing kept
    publish(SIM_NOW)
    assert spin_until(wired, lambda: node.joint_state() is not None)
    assert node.stop_wrench_record().forces == []
    node.start_wrench_record()
    stamps = []

    def kept():
        stamps.append(SIM_NOW + 0.01 * len(stamps))
        publish(stamps[-1])
        publish(stamps[-1], frame="base_link", force=(99.0, 0.0, 0.0))  # another frame: not used
        record = node.wrench_record
        return len(record.forces) >= 3 and len(record.joints) >= 3

    assert spin_until(wired, kept)
    record = node.stop_wrench_record()
    assert node.wrench_record is None
    assert all(t in stamps for t, _ in record.forces)
    assert all(np.array_equal(f, [0.0, 0.0, 3.4]) for _, f in record.forces)
    assert all(np.allclose(qq, q) for _, qq, _ in record.joints)


def test_a_protective_stop_holds_the_arm_from_the_joint_states_and_closes_a_kept_grip(wired):
    node, got = wired["node"], wired["got"]
    q = np.radians([10.0, -90.0, 20.0, -30.0, 90.0, 5.0])
    publish_joint_state_until_seen(wired, q)
    assert node.joint_state().opening == pytest.approx(0.06)
    node.sequence.holding = True  # as a cancelled goal leaves it: the object in the hand
    client = wired["probe"].create_client(Trigger, "/protective_stop")
    assert spin_until(wired, client.service_is_ready)
    answer = client.call_async(Trigger.Request())
    assert spin_until(wired, answer.done) and answer.result().success
    assert "kept in the hand" in answer.result().message
    assert spin_until(wired, lambda: got["trajectories"] and got["gripper"])
    hold = got["trajectories"][-1]
    assert (
        hold.joint_names == JOINTS
        and to_seconds(hold.header.stamp) == 0.0
        and len(hold.points) == 1
    )
    assert np.allclose(hold.points[0].positions, q) and np.allclose(hold.points[0].velocities, 0.0)
    stop_time = node.get_parameter("stop_time").value
    assert to_seconds(hold.points[0].time_from_start) == pytest.approx(stop_time)
    assert (
        got["gripper"][-1].position == 0.0 and to_seconds(got["gripper"][-1].header.stamp) == 0.0
    )


def test_the_sequence_can_log_at_every_severity_in_turn(wired):
    # rclpy refuses a logging call site whose severity changes: a failed goal (warning) after
    # an info line once raised there and left the goal without a result
    node = wired["node"]
    for level in ("info", "warning", "error", "info", "warning"):
        node._log(level, f"a {level} line")
