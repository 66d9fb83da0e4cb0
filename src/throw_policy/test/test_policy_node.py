"""policy_node through ROS: the env's state for the same scene, its refusals, and its
parameters' defaults (config/policy_node.yaml only). The nodes run on sim time (the YAML's
use_sim_time) from a /clock this test publishes and holds still, so a world model's age is
exact."""

import os
import shutil
import time

import numpy as np
import pytest
import rclpy
import yaml
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

import throw_sim.env
from throw_interfaces.msg import TrackedObject, WorldModel
from throw_interfaces.srv import GetWorldModel, PlanThrow
from throw_policy.agents import AnalyticController
from throw_policy.policy_node import SPECS, PolicyNode
from throw_core.analytic import AnalyticThrower
from throw_core.config import ConfigError, config_dir, load_config
from throw_core.ros_time import to_time
from throw_core.state import OBJECT_AWARE_STATE_SIZE, STATE_SIZE
from throw_sim.env import ThrowEnv

DOMAIN_ID = 171
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
SIM_NOW = 1000.0  # s: the sim time this test's /clock says, the whole time
MAX_AGE = load_config()["throw"]["stack"]["world_model_max_age"]


class FakeWorld:
    """A /world_model server answering whatever scene the test sets, stamped ``age`` s before
    SIM_NOW."""

    def __init__(self, node):
        self.node = node
        self.scene = None  # (basket_pos, basket_vel, obstacle_pos or None, tracked)
        self.age = 0.0
        node.create_service(GetWorldModel, "/world_model", self.answer)
        self.publisher = node.create_publisher(WorldModel, "/world_model/latest", 1)

    def answer(self, request, response):
        return self.fill(response)

    def publish(self) -> WorldModel:
        """The scene as perception_node's /world_model/latest."""
        msg = self.fill(WorldModel())
        self.publisher.publish(msg)
        return msg

    def fill(self, response):
        response.header.stamp = to_time(SIM_NOW - self.age)
        if self.scene is None:
            return response
        basket, velocity, obstacle, tracked = self.scene
        items = [(1, "basket", basket, velocity)] + (
            [(2, "obstacle", obstacle, np.zeros(3))] if obstacle is not None else []
        )
        for i, label, p, v in items:
            o = TrackedObject(id=i, label=label, tracked=tracked)
            o.header.stamp = response.header.stamp
            o.pose.position.x, o.pose.position.y, o.pose.position.z = (float(x) for x in p)
            o.velocity.x, o.velocity.y, o.velocity.z = (float(x) for x in v)
            response.objects.append(o)
        response.basket_tracked, response.basket_id = tracked, 1
        return response


def spin_until(executor, condition, timeout=10.0) -> bool:
    """Spin until ``condition()`` (a wait for discovery or delivery, never a measured time)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
        if condition():
            return True
    return False


def hold_clock(world_node, executor, nodes):
    """Publish /clock = SIM_NOW until every node's clock reads it."""
    clock_pub = world_node.create_publisher(Clock, "/clock", 10)

    def arrived():
        clock_pub.publish(Clock(clock=to_time(SIM_NOW)))
        return all(n.get_clock().now().nanoseconds == int(SIM_NOW * 1e9) for n in nodes)

    assert spin_until(executor, arrived), "the nodes did not take the test's /clock"


class ObjectAwareFake(AnalyticController):
    """Stands in for a trained object-aware model (sac_objects): reads the 24-D state, throws as
    the analytic controller. The node's state is under test, not a model."""

    name = "fake_objects"
    object_aware = True

    def act(self, obs):
        assert len(obs) == OBJECT_AWARE_STATE_SIZE
        return super().act(obs[:STATE_SIZE])


@pytest.fixture(scope="module")
def ros():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    world_node = rclpy.create_node("fake_world", context=context)
    fake = FakeWorld(world_node)
    nodes = {
        "analytic": PolicyNode(
            context=context, parameter_overrides=[Parameter("algo", value="analytic")]
        ),
        "missing": PolicyNode(
            context=context,
            namespace="missing",
            parameter_overrides=[
                Parameter("algo", value="sac"),
                Parameter("model_dir", value="/nonexistent"),
            ],
        ),
    }
    nodes["objects"] = PolicyNode(
        context=context,
        namespace="objects",
        parameter_overrides=[Parameter("algo", value="analytic")],
    )
    kernel = nodes["objects"].kernel
    nodes["objects"].planner.controller = ObjectAwareFake(
        AnalyticThrower.from_config(kernel, load_config())
    )
    client_node = rclpy.create_node("plan_client", context=context)
    executor = MultiThreadedExecutor(num_threads=3, context=context)
    for n in [world_node, client_node, *nodes.values()]:
        executor.add_node(n)
    assert all(n.get_parameter("use_sim_time").value for n in nodes.values())  # the YAML's
    hold_clock(world_node, executor, list(nodes.values()))
    # every node's /world_model client has found the fake's service (a node asks it only when
    # it is ready: before, a first request on a busy machine was refused as stale)
    found = [n.world_client for n in nodes.values()]
    assert spin_until(executor, lambda: all(c.service_is_ready() for c in found))
    yield fake, nodes, client_node, executor, context
    executor.shutdown()
    for n in [client_node, world_node, *nodes.values()]:
        n.destroy_node()
    rclpy.try_shutdown(context=context)


def plan(client_node, executor, service="/plan_throw", request=None):
    client = client_node.create_client(PlanThrow, service)
    assert client.wait_for_service(timeout_sec=5.0)
    future = client.call_async(request or PlanThrow.Request())
    end = time.monotonic() + 10
    while not future.done() and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
    client_node.destroy_client(client)
    return future.result()


@pytest.mark.parametrize("task", [1, 3])
def test_policy_node_state_equals_the_envs_state(ros, task):
    fake, nodes, client_node, executor, _ = ros
    env = ThrowEnv(task=task, cfg=load_config())
    try:
        for seed in range(3):
            obs, _ = env.reset(seed=seed)
            w = env.world
            fake.scene, fake.age = (
                (w.basket_centre(), w.basket_velocity(), w.obstacle_centre(), True),
                0.0,
            )
            response = plan(client_node, executor)
            assert response.success, response.message
            assert np.allclose(
                response.state, obs, atol=1e-5
            )  # float32 both; the stamp shifts nothing when static
            assert response.t_r < response.tau
            # a basket at rest: the kernel may start up to the whole lead time sooner
            assert response.start_slack == pytest.approx(
                load_config()["throw"]["stack"]["wind_up_time"]
            )
    finally:
        env.close()


def measured_request(size, grasp_width, held_mass) -> PlanThrow.Request:
    """A PlanThrow request carrying the executor's measurements of the held object."""
    request = PlanThrow.Request(grasp_width=float(grasp_width), held_mass=float(held_mass))
    request.object_size.x, request.object_size.y, request.object_size.z = (float(v) for v in size)
    return request


@pytest.mark.parametrize("task", [1, 3])
def test_an_object_aware_node_builds_the_envs_state_from_the_requests_measurements(
    ros, monkeypatch, task
):
    fake, nodes, client_node, executor, _ = ros
    # what the env measured (perceived box, opening, held mass): sent as the executor would
    raw = []
    real = throw_sim.env.object_features

    def recording(size, grasp_width, held_mass):
        raw.append((np.array(size, float), float(grasp_width), float(held_mass)))
        return real(size, grasp_width, held_mass)

    monkeypatch.setattr(throw_sim.env, "object_features", recording)
    env = ThrowEnv(task=task, cfg=load_config(), object_aware=True)
    try:
        for seed in range(3):
            obs, _ = env.reset(seed=seed)
            w = env.world
            fake.scene, fake.age = (
                (w.basket_centre(), w.basket_velocity(), w.obstacle_centre(), True),
                0.0,
            )
            response = plan(
                client_node, executor, "/objects/plan_throw", measured_request(*raw[-1])
            )
            assert response.success, response.message
            assert len(response.state) == OBJECT_AWARE_STATE_SIZE == len(obs)
            assert np.allclose(response.state, obs, atol=1e-5)
            assert np.allclose(response.state[STATE_SIZE:], obs[STATE_SIZE:], rtol=0, atol=1e-6)
            # the 19-D node, same scene and request: the paper's state, the measurements ignored
            plain = plan(client_node, executor, "/plan_throw", measured_request(*raw[-1]))
            assert plain.success and np.allclose(plain.state, obs[:STATE_SIZE], atol=1e-5)
    finally:
        env.close()


def test_an_object_aware_node_refuses_a_request_without_a_measurement_and_keeps_serving(ros):
    fake, nodes, client_node, executor, _ = ros
    fake.scene, fake.age = (np.array([1.2, 0.0, 0.075]), np.zeros(3), None, True), 0.0
    size, width, mass = (0.07, 0.066, 0.12), 0.065, 0.35
    cases = {
        "perceived size": measured_request((0.0, 0.0, 0.0), width, mass),
        "grasp width": measured_request(size, -1.0, mass),
        "held mass": measured_request(size, width, -1.0),
    }
    for words, request in cases.items():
        response = plan(client_node, executor, "/objects/plan_throw", request)
        assert not response.success and response.reason == "no_object_features", response
        assert words in response.message and len(response.state) == 0
    # an unfilled request measured nothing; a stale world model does not hide that
    fake.age = 5.0
    response = plan(client_node, executor, "/objects/plan_throw")
    assert response.reason == PlanThrow.Response.REASON_NO_OBJECT_FEATURES, response
    assert all(words in response.message for words in cases)
    fake.age = 0.0
    response = plan(
        client_node, executor, "/objects/plan_throw", measured_request(size, width, np.nan)
    )
    assert response.reason == "bad_input", response
    response = plan(
        client_node, executor, "/objects/plan_throw", measured_request(size, width, mass)
    )
    assert response.success and len(response.state) == OBJECT_AWARE_STATE_SIZE, response.message
    assert response.state[-1] == pytest.approx(mass) and response.state[-5] == pytest.approx(0.07)


def test_refusals_reach_the_caller_with_their_reason(ros):
    fake, nodes, client_node, executor, _ = ros
    fake.scene, fake.age = (np.array([1.2, 0.0, 0.075]), np.zeros(3), None, True), 5.0
    assert plan(client_node, executor).reason == "stale_world_model"
    fake.scene, fake.age = (np.array([1.2, 0.0, 0.075]), np.zeros(3), None, False), 0.0
    assert plan(client_node, executor).reason == "basket_not_tracked"
    fake.scene = (np.array([3.0, 0.0, 0.075]), np.zeros(3), None, True)
    assert plan(client_node, executor).reason == "outside_envelope"
    fake.scene = (np.array([1.2, 0.0, 0.075]), np.zeros(3), None, True)
    response = plan(client_node, executor, "/missing/plan_throw")
    assert not response.success and response.reason == "model_not_loaded"
    assert plan(client_node, executor).success  # and the node still serves


def test_a_refining_start_reaches_the_controller_and_a_bad_one_is_refused(ros):
    """PlanThrow start_shoulder / start_reach go to the controller as its j_i window (act_near)
    and the answer says how many candidates lay there; a reach of 0 asks act; a reach that is
    not a number is refused as bad_input, and the node serves on."""
    fake, nodes, client_node, executor, _ = ros
    node = nodes["analytic"]
    analytic = node.planner.controller
    windows = []

    class Choosing(AnalyticController):
        def act_near(self, obs, window):
            windows.append(window)
            return self.act(obs), 3

    node.planner.controller = Choosing(AnalyticThrower.from_config(node.kernel, load_config()))
    try:
        fake.scene, fake.age = (np.array([1.2, 0.0, 0.075]), np.zeros(3), None, True), 0.0
        request = PlanThrow.Request(lead_time=0.4, start_shoulder=-2.4, start_reach=0.1)
        response = plan(client_node, executor, request=request)
        assert response.success and "3 candidates near the start" in response.message
        ((low, high),) = windows
        kernel = node.kernel
        assert kernel.params_from_action([low, 0, 0, 0]).j_i == pytest.approx(-2.5)
        assert kernel.params_from_action([high, 0, 0, 0]).j_i == pytest.approx(-2.3)
        response = plan(client_node, executor, request=PlanThrow.Request(lead_time=0.4))
        assert response.success and "near the start" not in response.message
        bad = PlanThrow.Request(lead_time=0.4, start_shoulder=-2.4, start_reach=float("nan"))
        response = plan(client_node, executor, request=bad)
        assert not response.success and response.reason == "bad_input"
        assert plan(client_node, executor).success
    finally:
        node.planner.controller = analytic


def test_the_model_is_switched_on_set_and_a_bad_one_refused_with_the_reason(ros, tmp_path):
    _, nodes, _, _, _ = ros
    node = nodes["missing"]
    assert node.planner.controller is None
    ok = node.set_parameters(
        [
            Parameter("model_dir", value=""),
            Parameter("algo", value="sac"),
            Parameter("task", value=1),
        ]
    )
    assert all(r.successful for r in ok)
    assert node.planner.controller is not None and node.get_parameter("task").value == 1
    loaded = node.planner.controller
    (tmp_path / "model.zip").write_bytes(b"not a zip")
    for bad in (
        [Parameter("algo", value="nonsense")],
        [Parameter("model_dir", value=str(tmp_path))],
        [Parameter("task", value=7)],
    ):
        result = node.set_parameters(bad)[0]
        assert not result.successful and result.reason, bad
        assert node.planner.controller is loaded  # the loaded model stays
    assert (
        node.get_parameter("algo").value == "sac" and node.get_parameter("model_dir").value == ""
    )


def test_the_latest_world_model_is_used_within_the_age_limit_and_the_service_asked_beyond(ros):
    fake, nodes, client_node, executor, _ = ros
    node = nodes["analytic"]
    assert node.planner.max_age == MAX_AGE  # config/throw.yaml stack.world_model_max_age
    env = ThrowEnv(task=1, cfg=load_config())
    try:
        obs, _ = env.reset(seed=5)
        w = env.world
        scene = (w.basket_centre(), w.basket_velocity(), w.obstacle_centre(), True)
        # The clock stands at SIM_NOW: these ages are what the node computes, to the nanosecond.
        for age, from_latest in ((MAX_AGE - 0.001, True), (MAX_AGE + 0.001, False)):
            fake.scene, fake.age = scene, age

            def taken():  # published until the node has it (however long discovery takes)
                sent = fake.publish()
                return node.latest is not None and node.latest.header.stamp == sent.header.stamp

            assert spin_until(executor, taken)
            fake.scene, fake.age = None, 0.0  # the service answers a fresh, empty world
            response = plan(client_node, executor)
            if from_latest:
                assert response.success, response.message
                assert np.allclose(response.state, obs, atol=1e-5)
            else:
                assert not response.success and response.reason == "basket_not_tracked", response
    finally:
        node.latest = None  # the other tests go through the service
        env.close()


def _yaml_parameters() -> dict:
    path = config_dir() / "policy_node.yaml"
    return yaml.safe_load(path.read_text())["policy_node"]["ros__parameters"]


def test_every_parameter_starts_with_its_value_in_the_yaml(ros):
    context = ros[-1]
    node = PolicyNode(context=context, namespace="fresh", start_parameter_services=False)
    try:
        expected = _yaml_parameters()
        assert set(expected) == set(SPECS) | {"use_sim_time"}
        for name, value in expected.items():
            got = node.get_parameter(name).value
            assert got == value and type(got) is type(value), name
        assert node.get_clock().ros_time_is_active  # use_sim_time: true reached rclpy's clock
    finally:
        node.destroy_node()


@pytest.mark.parametrize("missing", sorted(SPECS))
def test_a_yaml_without_a_parameter_is_refused_with_its_name(ros, tmp_path, monkeypatch, missing):
    context = ros[-1]
    shutil.copytree(config_dir(), tmp_path, dirs_exist_ok=True)
    path = tmp_path / "policy_node.yaml"
    data = yaml.safe_load(path.read_text())
    del data["policy_node"]["ros__parameters"][missing]
    path.write_text(yaml.safe_dump(data))
    monkeypatch.setenv("THROW_CONFIG_DIR", str(tmp_path))
    with pytest.raises(ConfigError, match=rf"no default for {missing}\b"):
        PolicyNode(context=context, namespace="bad", start_parameter_services=False)


def test_a_value_given_at_start_still_wins_over_the_yaml(ros):
    context = ros[-1]
    node = PolicyNode(
        context=context,
        namespace="given",
        start_parameter_services=False,
        parameter_overrides=[
            Parameter("use_sim_time", value=False),
            Parameter("envelope_margin", value=0.2),
        ],
    )
    try:
        assert node.get_parameter("use_sim_time").value is False
        assert node.get_clock().ros_time_is_active is False  # rclpy's time source follows
        assert node.get_parameter("envelope_margin").value == 0.2
        assert node.planner.envelope_margin == 0.2
    finally:
        node.destroy_node()


def test_the_world_view_carries_each_tracks_detection_and_no_detection_for_the_default():
    """world_view: a track's measured_position reaches the planner as its ``measured``; the
    message's default (0, 0, 0), the robot's base, where nothing is ever detected, is "not
    sent" (None), so a perception that does not fill it leaves the wait's watch on the state."""
    from throw_policy.policy_node import world_view

    answer = GetWorldModel.Response()
    answer.header.stamp = to_time(10.0)
    seen, unsent = TrackedObject(id=1, label="basket"), TrackedObject(id=2, label="obstacle")
    seen.measured_position.x, seen.measured_position.y, seen.measured_position.z = 1.2, -0.1, 0.07
    seen.pose.position.x = 1.25
    answer.objects = [seen, unsent]
    view = world_view(answer)
    np.testing.assert_array_equal(view.tracks[0].measured, [1.2, -0.1, 0.07])
    assert view.tracks[0].position[0] == 1.25  # the filter's state beside it
    assert view.tracks[1].measured is None
