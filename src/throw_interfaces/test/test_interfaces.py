"""Tests of the generated throw_interfaces types: introspection, a real service call
and a real action goal between two nodes of one process.

Run by CTest (ament_add_pytest_test in CMakeLists.txt) from `colcon test`.
"""

import os

# Own DDS domain, set before rclpy.init(); localhost discovery only.
os.environ['ROS_DOMAIN_ID'] = '151'
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import rclpy  # noqa: E402
from rclpy.action import ActionClient, ActionServer  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402

from builtin_interfaces.msg import Time  # noqa: E402
from geometry_msgs.msg import Point, Pose, Vector3  # noqa: E402
from throw_interfaces.action import ThrowObject  # noqa: E402
from throw_interfaces.msg import GripperCommand, ThrowOutcome, TrackedObject, WorldModel  # noqa: E402
from throw_interfaces.srv import GetWorldModel, PlanThrow, StartEpisode  # noqa: E402

TIMEOUT = 5.0  # s, for discovery + one call


def make_basket(track_id=7):
    obj = TrackedObject()
    obj.header.frame_id = 'base_link'
    obj.header.stamp = Time(sec=12, nanosec=500)
    obj.id = track_id
    obj.label = 'basket'
    obj.label_confidence = 0.875
    obj.pose = Pose()
    obj.pose.position = Point(x=1.2, y=-0.3, z=0.075)
    obj.pose.orientation.w = 1.0
    obj.velocity = Vector3(x=0.0, y=0.15, z=0.0)
    obj.size = Vector3(x=0.30, y=0.30, z=0.15)
    obj.grasp_pose.position = Point(x=1.2, y=-0.3, z=0.2)
    obj.grasp_pose.orientation.x = 1.0  # tool z down: 180 deg about x
    obj.covariance = np.eye(6).flatten() * 1e-4
    obj.tracked = True
    return obj


class WorldModelServer(Node):
    """Serves GetWorldModel with one tracked basket and executes ThrowObject goals."""

    def __init__(self):
        super().__init__('test_world_model_server', start_parameter_services=False)
        self.srv = self.create_service(GetWorldModel, 'get_world_model', self.on_get)
        self.action = ActionServer(self, ThrowObject, 'throw_object', self.on_throw)

    def on_get(self, request, response):
        response.header.frame_id = 'base_link'
        response.header.stamp = self.get_clock().now().to_msg()
        response.objects = [make_basket(7)]
        response.basket_tracked = True
        response.basket_id = 7
        return response

    def on_throw(self, goal_handle):
        for i, phase in enumerate(('planning', 'grasping', 'throwing')):
            goal_handle.publish_feedback(ThrowObject.Feedback(phase=phase, progress=i / 3.0))
        goal_handle.succeed()
        result = ThrowObject.Result()
        result.success = True
        result.message = (
            f'threw {goal_handle.request.object_id} at {goal_handle.request.target_id}'
        )
        result.j_i, result.j_f, result.tau, result.t_r, result.pan = -2.5, -1.2, 0.9, 0.45, 0.1
        result.release_commanded = self.get_clock().now().to_msg()
        result.decision_latency = 0.012
        return result


@pytest.fixture
def nodes():
    rclpy.init()
    server = WorldModelServer()
    client = Node('test_world_model_client', start_parameter_services=False)
    executor = SingleThreadedExecutor()
    executor.add_node(server)
    executor.add_node(client)
    try:
        yield server, client, executor
    finally:
        executor.shutdown()
        client.destroy_node()
        server.destroy_node()
        rclpy.try_shutdown()


def spin_until(executor, future, timeout=TIMEOUT):
    executor.spin_until_future_complete(future, timeout_sec=timeout)
    assert future.done(), f'no answer within {timeout} s'
    return future.result()


def test_field_types():
    fields = TrackedObject.get_fields_and_field_types()
    assert fields['covariance'] == 'double[36]'
    assert fields['label_confidence'] == 'float'
    assert fields['pose'] == 'geometry_msgs/Pose'
    assert fields['measured_position'] == 'geometry_msgs/Point'
    assert fields['tracked'] == 'boolean'
    assert list(fields) == [
        'header',
        'id',
        'label',
        'label_confidence',
        'pose',
        'measured_position',
        'velocity',
        'size',
        'grasp_pose',
        'covariance',
        'tracked',
    ]
    # 19 entries (the paper's state) or 24 (object-aware): an unbounded sequence
    assert PlanThrow.Response.get_fields_and_field_types()['state'] == 'sequence<float>'
    request_fields = PlanThrow.Request.get_fields_and_field_types()
    assert request_fields['object_size'] == 'geometry_msgs/Vector3'
    assert request_fields['grasp_width'] == request_fields['held_mass'] == 'double'
    # an unfilled request says "not measured" (negative; size all zeros), never 0 kg or 0 m
    request = PlanThrow.Request()
    assert request.grasp_width < 0 and request.held_mass < 0
    assert (request.object_size.x, request.object_size.y, request.object_size.z) == (0, 0, 0)
    assert StartEpisode.Request.get_fields_and_field_types()['task'] == 'uint8'
    assert StartEpisode.Request.get_fields_and_field_types()['seed'] == 'int64'
    assert ThrowOutcome.get_fields_and_field_types()['category'] == 'string'
    assert GripperCommand.get_fields_and_field_types() == {
        'header': 'std_msgs/Header',
        'position': 'double',
        'max_effort': 'double',
    }
    assert WorldModel.get_fields_and_field_types() == {
        'header': 'std_msgs/Header',
        'objects': 'sequence<throw_interfaces/TrackedObject>',
        'basket_tracked': 'boolean',
        'basket_id': 'uint32',
    }
    assert StartEpisode.Response.get_fields_and_field_types()['truth'] == 'string'
    assert ThrowObject.Feedback.get_fields_and_field_types() == {
        'phase': 'string',
        'progress': 'float',
    }
    assert (
        ThrowObject.Result.get_fields_and_field_types()['release_commanded']
        == 'builtin_interfaces/Time'
    )
    # fixed-size arrays are numpy-backed; with field checks on (off by default in
    # Jazzy: ROS_PYTHON_CHECK_FIELDS) they refuse a wrong length
    obj = TrackedObject(check_fields=True)
    assert isinstance(obj.covariance, np.ndarray) and obj.covariance.shape == (36,)
    with pytest.raises(AssertionError):
        obj.covariance = [0.0] * 35
    # a float32 sequence is an array.array('f'): values are stored as float32
    response = PlanThrow.Response(state=[0.1] * 24)
    assert response.state.typecode == 'f' and len(response.state) == 24


def test_get_world_model_round_trip(nodes):
    _, client_node, executor = nodes
    client = client_node.create_client(GetWorldModel, 'get_world_model')
    assert client.wait_for_service(timeout_sec=TIMEOUT)
    response = spin_until(executor, client.call_async(GetWorldModel.Request()))
    assert response.basket_tracked and response.basket_id == 7
    assert response.header.frame_id == 'base_link'
    assert len(response.objects) == 1
    got = response.objects[0]
    assert got == make_basket(7)  # every field survived serialisation
    assert got.label == 'basket' and got.tracked
    assert got.pose.position.x == pytest.approx(1.2)
    np.testing.assert_allclose(got.covariance, np.eye(6).flatten() * 1e-4)


def test_throw_object_action(nodes):
    _, client_node, executor = nodes
    client = ActionClient(client_node, ThrowObject, 'throw_object')
    try:
        assert client.wait_for_server(timeout_sec=TIMEOUT)
        feedback = []
        goal_future = client.send_goal_async(
            ThrowObject.Goal(object_id=3, target_id=0),
            feedback_callback=lambda msg: feedback.append(msg.feedback.phase),
        )
        goal_handle = spin_until(executor, goal_future)
        assert goal_handle.accepted
        wrapped = spin_until(executor, goal_handle.get_result_async())
        assert wrapped.status == 4  # action_msgs/GoalStatus.STATUS_SUCCEEDED
        result = wrapped.result
        assert result.success
        assert result.message == 'threw 3 at 0'
        assert (result.j_i, result.j_f, result.tau, result.t_r, result.pan) == (
            -2.5,
            -1.2,
            0.9,
            0.45,
            0.1,
        )
        assert result.release_commanded.sec > 0
        assert set(feedback) <= {'planning', 'grasping', 'throwing'}
    finally:
        client.destroy()
