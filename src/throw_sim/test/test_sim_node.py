"""sim_node through ROS: images, joint states, refusals and execution of trajectories, episodes,
and the installed executable starting and publishing. Own domain id, localhost discovery."""

import os
import shutil
import subprocess
import time

import numpy as np
import pytest
import yaml

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter, parameter_value_to_python
from rcl_interfaces.srv import GetParameters
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image, JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from throw_interfaces.srv import StartEpisode
from throw_core.config import ConfigError, config_dir
from throw_sim.sim_node import SPECS, SimNode
from test_render_worker import alive  # the same check of a worker process

DOMAIN_ID = 111
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"


@pytest.fixture(scope="module")
def ros():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    sim = SimNode(
        context=context,
        parameter_overrides=[
            Parameter("image_width", value=160),
            Parameter("image_height", value=120),
            Parameter("real_time_factor", value=0.0),
            Parameter("start_task", value=1),
        ],
    )
    probe = rclpy.create_node("probe", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(sim)
    executor.add_node(probe)
    inbox = {"rgb": [], "depth": [], "info": [], "joints": [], "diagnostics": []}
    probe.create_subscription(
        Image, "/camera/color/image_raw", inbox["rgb"].append, qos_profile_sensor_data
    )
    probe.create_subscription(
        Image, "/camera/depth/image_raw", inbox["depth"].append, qos_profile_sensor_data
    )
    probe.create_subscription(
        CameraInfo, "/camera/color/camera_info", inbox["info"].append, qos_profile_sensor_data
    )
    probe.create_subscription(JointState, "/joint_states", inbox["joints"].append, 10)
    probe.create_subscription(DiagnosticArray, "/diagnostics", inbox["diagnostics"].append, 10)
    trajectory_pub = probe.create_publisher(JointTrajectory, "/arm/joint_trajectory", 10)
    yield sim, probe, executor, inbox, trajectory_pub
    executor.shutdown()
    probe.destroy_node()
    sim.destroy_node()
    rclpy.try_shutdown(context=context)


def spin_until(executor, condition, timeout=15.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
        if condition():
            return True
    return False


def test_images_carry_the_right_encodings_sizes_and_frames(ros):
    sim, probe, executor, inbox, _ = ros
    assert spin_until(executor, lambda: inbox["rgb"] and inbox["depth"] and inbox["info"])
    rgb, depth, info = inbox["rgb"][-1], inbox["depth"][-1], inbox["info"][-1]
    assert (rgb.encoding, rgb.width, rgb.height, rgb.step, len(rgb.data)) == (
        "rgb8",
        160,
        120,
        480,
        160 * 120 * 3,
    )
    assert (depth.encoding, depth.width, depth.height, len(depth.data)) == (
        "32FC1",
        160,
        120,
        160 * 120 * 4,
    )
    assert (
        rgb.header.frame_id
        == depth.header.frame_id
        == info.header.frame_id
        == "camera_color_optical_frame"
    )
    values = np.frombuffer(bytes(depth.data), dtype=np.float32)
    finite = values[np.isfinite(values)]
    # metres
    assert finite.size > 0.5 * values.size and 0.3 <= finite.min() and finite.max() <= 6.0
    fx = info.k[0]
    assert fx == pytest.approx(160 / (2 * np.tan(np.radians(58.0) / 2)))
    assert (info.width, info.height) == (160, 120)


def _arm(msg: JointState, names):
    return np.array([msg.position[msg.name.index(n)] for n in names])


def _send(pub, names, q, seconds):
    msg = JointTrajectory(joint_names=names)
    point = JointTrajectoryPoint(positions=[float(v) for v in q], velocities=[0.0] * 6)
    point.time_from_start.sec = int(seconds)
    point.time_from_start.nanosec = int((seconds % 1) * 1e9)
    msg.points = [point]
    pub.publish(msg)


def _counts(msg: DiagnosticArray) -> dict:
    (status,) = [s for s in msg.status if s.name == "sim_node: controller"]
    return {kv.key: int(kv.value) for kv in status.values}


def test_over_limit_trajectory_is_refused_and_a_valid_one_executed(ros):
    sim, probe, executor, inbox, pub = ros
    names = sim.runner.joint_names
    assert spin_until(executor, lambda: len(inbox["joints"]) > 3 and inbox["diagnostics"])
    before = _counts(inbox["diagnostics"][-1])
    q0 = _arm(inbox["joints"][-1], names)
    too_fast = q0 + np.r_[0.0, 1.5, 0, 0, 0, 0]  # 1.5 rad in 0.2 s: 7.5 rad/s
    _send(pub, names, too_fast, 0.2)
    t_sent = sim.runner.time
    assert spin_until(executor, lambda: sim.runner.time > t_sent + 1.0)
    assert np.allclose(_arm(inbox["joints"][-1], names), q0, atol=2e-3)  # refused: did not move
    goal = q0 + np.radians([20, 10, -15, 0, 0, 30])
    _send(pub, names, goal, 1.0)
    t_sent = sim.runner.time
    assert spin_until(executor, lambda: sim.runner.time > t_sent + 1.5)
    assert np.allclose(_arm(inbox["joints"][-1], names), goal, atol=0.01)
    # /diagnostics counts both, once a sim second
    assert spin_until(executor, lambda: inbox["diagnostics"][-1].header.stamp.sec > t_sent + 2)
    after, status = _counts(inbox["diagnostics"][-1]), inbox["diagnostics"][-1].status[0]
    assert after["trajectories_refused"] - before["trajectories_refused"] == 1
    assert after["trajectories_played"] - before["trajectories_played"] == 1
    assert status.level == status.WARN and "refused" in status.message


def custom(position, velocity):
    request = StartEpisode.Request(task=2, seed=1, custom_basket=True)
    request.basket_position.x, request.basket_position.y = position
    request.basket_velocity.x, request.basket_velocity.y = velocity
    return request


def test_start_episode_service_answers_and_refuses_bad_requests(ros):
    sim, probe, executor, _, _ = ros
    client = probe.create_client(StartEpisode, "/sim/start_episode")
    assert client.wait_for_service(timeout_sec=5.0)
    for request, ok in (
        (StartEpisode.Request(task=2, object_name="soap", seed=3), True),
        (StartEpisode.Request(task=7), False),
        (StartEpisode.Request(task=1, object_name="anvil"), False),
        (StartEpisode.Request(task=1, object_set="nonsense"), False),
        (custom((float("nan"), 0.0), (0.0, 0.0)), False),
        (custom((1.2, 0.0), (float("inf"), 0.0)), False),
        (custom((50.0, 0.0), (0.0, 0.0)), False),  # off the table
        (custom((0.3, 0.0), (0.0, 0.0)), False),  # within the arm's reach
        (custom((1.2, 0.0), (3.0, 0.0)), False),  # over 1 m/s
        (custom((1.2, 0.1), (0.0, 0.1)), True),
    ):
        future = client.call_async(request)
        assert spin_until(executor, future.done)
        assert future.result().success is ok, (request, future.result().message)
        assert ok or future.result().message
    assert sim.runner.world.episode.basket_velocity != (0.0, 0.0)  # the last Task 2 episode moves
    assert sim.runner.world.episode.basket_xy == pytest.approx((1.2, 0.1))


def test_ros2_run_throw_sim_sim_node_starts_and_publishes(tmp_path):
    ros2 = shutil.which("ros2")
    assert ros2, "no ros2 command on PATH: source env.sh (it provides one where ros2cli is absent)"
    env = dict(
        os.environ, ROS_DOMAIN_ID=str(DOMAIN_ID + 1), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST"
    )
    proc = subprocess.Popen(
        [
            ros2,
            "run",
            "throw_sim",
            "sim_node",
            "--ros-args",
            "-p",
            "image_width:=64",
            "-p",
            "image_height:=48",
            "-p",
            "start_task:=1",
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )
    try:
        context = rclpy.Context()
        rclpy.init(context=context, domain_id=DOMAIN_ID + 1)
        node = rclpy.create_node("probe_exe", context=context)
        got = []
        node.create_subscription(JointState, "/joint_states", got.append, 10)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        assert spin_until(executor, lambda: len(got) > 5, timeout=30.0), (
            "no joint states from the sim_node process"
        )
        assert proc.poll() is None
        # Started without --params-file: it runs on config/sim_node.yaml's values all the same
        # (the code's own defaults, clock_rate 240 and basket_lead_in 2.0, were what ran before).
        names = ["clock_rate", "basket_lead_in", "camera_rate", "image_width"]
        client = node.create_client(GetParameters, "/sim_node/get_parameters")
        assert client.wait_for_service(timeout_sec=10.0)
        future = client.call_async(GetParameters.Request(names=names))
        assert spin_until(executor, future.done)
        got_values = [parameter_value_to_python(v) for v in future.result().values]
        expected = _yaml_parameters()
        assert got_values == [
            expected["clock_rate"],
            expected["basket_lead_in"],
            expected["camera_rate"],
            64,
        ]  # -p still wins
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


def test_stamps_never_jump_back_at_whole_seconds():
    from throw_core.ros_time import to_time as stamp

    for t in (0.9999999999, 1.0, 2.9999999996, 3.0000000004, 0.004166666666666667 * 240):
        s = stamp(t)
        assert 0 <= s.nanosec < 1_000_000_000
        assert abs(s.sec + s.nanosec * 1e-9 - t) < 1e-9


def test_invalid_parameters_are_refused_with_a_reason_and_valid_ones_taken(ros):
    sim = ros[0]
    for name, value in (
        ("camera_rate", -1.0),
        ("real_time_factor", 1e6),
        ("randomization", "hurricane"),
        ("basket_motion", "sideways"),
        ("gripper_latency", 5.0),
        ("camera_drop", 1.5),
    ):
        result = sim.set_parameters([Parameter(name, value=value)])[0]
        assert not result.successful, name
        assert sim.get_parameter(name).value != value
    assert sim.set_parameters([Parameter("randomization", value="full_stack")])[0].successful
    assert "open_latency" in sim.runner.randomization
    assert sim.set_parameters([Parameter("randomization", value="none")])[0].successful
    assert sim.runner.randomization == {}


def _yaml_parameters() -> dict:
    path = config_dir() / "sim_node.yaml"
    return yaml.safe_load(path.read_text())["sim_node"]["ros__parameters"]


def test_every_parameter_starts_with_its_value_in_the_yaml(ros):
    context = ros[0].context
    sim = SimNode(context=context, namespace="fresh", start_parameter_services=False)
    try:
        expected = _yaml_parameters()
        assert set(expected) == set(SPECS)
        for name, value in expected.items():
            got = sim.get_parameter(name).value
            assert got == value and type(got) is type(value), name
            assert sim.describe_parameter(name).read_only == SPECS[name].read_only, name
    finally:
        sim.destroy_node()


@pytest.mark.parametrize("missing", sorted(SPECS))
def test_a_yaml_without_a_parameter_is_refused_with_its_name(ros, tmp_path, monkeypatch, missing):
    shutil.copytree(config_dir(), tmp_path, dirs_exist_ok=True)
    path = tmp_path / "sim_node.yaml"
    data = yaml.safe_load(path.read_text())
    del data["sim_node"]["ros__parameters"][missing]
    path.write_text(yaml.safe_dump(data))
    monkeypatch.setenv("THROW_CONFIG_DIR", str(tmp_path))
    with pytest.raises(ConfigError, match=rf"no default for {missing}\b"):
        SimNode(context=ros[0].context, namespace="bad", start_parameter_services=False)


@pytest.mark.parametrize(
    "name, value", [("basket_motion", "sideways"), ("randomization", "hurricane")]
)
def test_a_bad_value_in_the_yaml_is_refused_at_start_with_the_reason(
    ros, tmp_path, monkeypatch, name, value
):
    shutil.copytree(config_dir(), tmp_path, dirs_exist_ok=True)
    path = tmp_path / "sim_node.yaml"
    data = yaml.safe_load(path.read_text())
    data["sim_node"]["ros__parameters"][name] = value
    path.write_text(yaml.safe_dump(data))
    monkeypatch.setenv("THROW_CONFIG_DIR", str(tmp_path))
    with pytest.raises(ConfigError, match=value):
        SimNode(context=ros[0].context, namespace="bad", start_parameter_services=False)


# --- object_set: any objects file ------------------------------------------------------------

USER_OBJECTS = {
    "purple_brick": {
        "set": "unseen",
        "mass": 0.15,
        "colour": [0.45, 0.15, 0.60, 1.0],
        "shapes": [{"type": "box", "size": [0.06, 0.05, 0.08]}],
    }
}
BAD_OBJECTS = {"purple_brick": dict(USER_OBJECTS["purple_brick"], mass=-1)}
WHY_BAD = "objects.purple_brick.mass: expected a positive number, got -1"


def _objects_file(tmp_path, objects, name):
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"objects": objects}))
    return str(path)


def test_object_set_takes_a_user_file_while_running_and_refuses_a_bad_one(ros, tmp_path):
    sim, probe, executor, _, _ = ros
    good = _objects_file(tmp_path, USER_OBJECTS, "my_objects.yaml")
    bad = _objects_file(tmp_path, BAD_OBJECTS, "bad.yaml")
    client = probe.create_client(StartEpisode, "/sim/start_episode")
    assert client.wait_for_service(timeout_sec=5.0)

    def start(**fields):
        future = client.call_async(StartEpisode.Request(task=1, seed=2, **fields))
        assert spin_until(executor, future.done)
        return future.result()

    answer = start(object_name="purple_brick")  # not in the default catalog
    assert not answer.success and "unknown object 'purple_brick'" in answer.message
    try:
        assert sim.set_parameters([Parameter("object_set", value=good)])[0].successful
        answer = start(object_name="purple_brick")
        assert answer.success and answer.object_name == "purple_brick", answer.message
        assert start().object_name == "purple_brick"  # drawn from it
        result = sim.set_parameters([Parameter("object_set", value=bad)])[0]
        assert not result.successful
        assert bad in result.reason and WHY_BAD in result.reason, result.reason
        assert sim.get_parameter("object_set").value == good  # the old value is kept ...
        assert start(object_name="purple_brick").success  # ... and still used
        answer = start(object_set=bad)  # a request naming the bad file
        assert not answer.success and bad in answer.message and WHY_BAD in answer.message
        result = sim.set_parameters([Parameter("object_set", value=str(tmp_path / "no.yaml"))])[0]
        assert not result.successful and "no.yaml: no such file" in result.reason
    finally:
        assert sim.set_parameters([Parameter("object_set", value="all")])[0].successful


def test_a_bad_objects_file_is_refused_at_start_with_the_file_key_and_reason(ros, tmp_path):
    bad = _objects_file(tmp_path, BAD_OBJECTS, "bad.yaml")
    with pytest.raises(ConfigError, match=r"sim_node parameter object_set: .*bad\.yaml: ") as exc:
        SimNode(
            context=ros[0].context,
            namespace="bad_objects",
            parameter_overrides=[Parameter("object_set", value=bad)],
            start_parameter_services=False,
        )
    assert WHY_BAD in str(exc.value)


def test_the_executable_started_on_a_bad_objects_file_exits_with_the_reason(tmp_path):
    bad = _objects_file(tmp_path, BAD_OBJECTS, "bad.yaml")
    env = dict(
        os.environ, ROS_DOMAIN_ID=str(DOMAIN_ID + 1), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST"
    )
    done = subprocess.run(
        [shutil.which("ros2"), "run", "throw_sim", "sim_node", "--ros-args", "-p"]
        + [f"object_set:={bad}"],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 1
    assert f"sim_node: sim_node parameter object_set: {bad}: {WHY_BAD}" in done.stderr
    assert "Traceback" not in done.stderr


def _descendants(pid: int) -> list[int]:
    """Every process below ``pid`` (Linux /proc)."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        try:
            tasks = os.listdir(f"/proc/{p}/task")
        except FileNotFoundError:
            continue
        for task in tasks:
            try:
                with open(f"/proc/{p}/task/{task}/children") as f:
                    children = [int(c) for c in f.read().split()]
            except FileNotFoundError:
                continue
            out += children
            todo += children
    return out


def test_the_camera_renders_in_a_worker_and_frames_carry_their_capture_time(ros):
    sim, probe, executor, inbox, _ = ros
    assert sim.camera is not None and alive(sim.camera.pid)  # camera_worker: true (the YAML)
    inbox["rgb"].clear()
    assert spin_until(executor, lambda: len(inbox["rgb"]) >= 5)
    period = 1.0 / sim._param("camera_rate")
    dt = sim.runner.world.dt
    for msg in inbox["rgb"]:
        t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        # a camera moment: the first physics step at or after a multiple of the period
        assert (t % period) < dt + 1e-6 or period - (t % period) < 1e-6
    # at real_time_factor 0 the node waits for the worker: no frame is dropped
    assert sim.camera_counts["frames_dropped_busy"] == 0
    assert sim.camera_counts["frames_published"] >= 5


def _sim_node_process(domain: int):
    from ament_index_python.packages import get_package_prefix

    exe = os.path.join(get_package_prefix("throw_sim"), "lib", "throw_sim", "sim_node")
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    args = ["--ros-args", "-p", "image_width:=64", "-p", "image_height:=48"]
    return subprocess.Popen(
        [exe, *args], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )


@pytest.mark.parametrize("how", ["SIGINT", "SIGKILL"])
def test_the_render_worker_ends_with_the_sim_node_process(how):
    import signal

    proc = _sim_node_process(DOMAIN_ID + 2)
    try:
        deadline = time.monotonic() + 60
        children = []
        while time.monotonic() < deadline and proc.poll() is None:
            children = _descendants(proc.pid)
            if any(
                "multiprocessing" in _cmdline(c) and "spawn_main" in _cmdline(c) for c in children
            ):
                break
            time.sleep(0.2)
        assert any("spawn_main" in _cmdline(c) for c in children), "no render worker started"
        time.sleep(1.0)  # the node up and spinning
        proc.send_signal(getattr(signal, how))
        proc.wait(timeout=20)
        deadline = time.monotonic() + 10
        while any(alive(c) for c in children) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [c for c in children if alive(c)], f"left behind after {how}: {children}"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def _cmdline(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace")
    except FileNotFoundError:
        return ""


def test_without_the_worker_the_node_renders_in_its_own_thread():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID + 3)
    sim = SimNode(
        context=context,
        parameter_overrides=[
            Parameter("image_width", value=64),
            Parameter("image_height", value=48),
            Parameter("real_time_factor", value=0.0),
            Parameter("camera_worker", value=False),
        ],
    )
    try:
        probe = rclpy.create_node("probe_no_worker", context=context)
        got = []
        probe.create_subscription(
            Image, "/camera/color/image_raw", got.append, qos_profile_sensor_data
        )
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(sim)
        executor.add_node(probe)
        assert sim.camera is None
        assert spin_until(executor, lambda: len(got) >= 2)
        assert (got[-1].width, got[-1].height, len(got[-1].data)) == (64, 48, 64 * 48 * 3)
        executor.shutdown()
        probe.destroy_node()
    finally:
        sim.destroy_node()
        rclpy.try_shutdown(context=context)


def test_a_held_clock_stands_still_and_its_pacing_restarts_where_it_stood(ros):
    sim, _, executor, inbox, _ = ros
    assert sim.hold_clock is None  # a launched node is never held
    spin_until(executor, lambda: len(inbox["rgb"]) >= 1)
    assert sim.last_frame_stamp is not None  # the last frame's capture time, kept by the node
    asked, sent = [], []
    sim.hold_clock = lambda: asked.append(sim.runner.time) or True
    publish = sim.clock_pub.publish
    sim.clock_pub.publish = sent.append  # what the node sends on /clock, counted at the source
    try:
        held_at = sim.runner.time
        for _ in range(20):
            sim._tick()
        assert len(asked) == 20 and sim.runner.time == held_at  # no physics step
        assert sent == []  # no /clock tick either
        assert sim.sim_origin == held_at  # the pace line re-based on the standing clock
        sim.hold_clock = lambda: False
        # released: it steps again (real_time_factor 0: each tick steps until its wall budget,
        # at least once) and its /clock ticks resume at the first one due. Ticked until the
        # physics passes that moment, not for a wall time: one tick of a busy machine may take a
        # single step, short of it (CI saw that).
        due = sim.next_clock
        for _ in range(1000):
            sim._tick()
            if sim.runner.time + 1e-9 >= due:
                break
        assert sim.runner.time > held_at and sent
    finally:
        sim.hold_clock = None
        sim.clock_pub.publish = publish
