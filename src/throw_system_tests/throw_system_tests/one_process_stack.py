"""The node suite in one process, for the end-to-end tests of both hardware profiles: sim_node at
half real time with a 320 x 240 camera and its gripper controller, perception_node, policy_node
with the analytic controller and executor_node, each spun in its own thread (as if in its own
process, but for the GIL), plus a probe node; and the helpers the tests drive it with."""

import math
import os
import sys
import threading
import time
from typing import Iterator

import numpy as np
import rclpy
from rclpy.action import ActionClient
from rclpy.executors import MultiThreadedExecutor, SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import QoSDurabilityPolicy, QoSProfile, QoSReliabilityPolicy

from throw_core.parameters import node_defaults
from throw_executor.executor_node import SPECS as EXECUTOR_SPECS
from throw_executor.executor_node import ExecutorNode
from throw_interfaces.action import ThrowObject
from throw_interfaces.msg import ThrowOutcome
from throw_interfaces.srv import GetWorldModel

WALL_TIMEOUT = 120.0  # s for one whole throw (about 17 s of sim time) on a loaded machine
# s (wall) for perception to see a new scene, or for the sim's outcome of a throw that ended
SCENE_TIMEOUT = 30.0
# Five nodes share one interpreter here: every callback waits for the GIL, which the sim holds for
# whole physics steps and camera renders. At half real time the others keep up (measured in the
# tests' prints).
REAL_TIME_FACTOR = float(os.environ.get("EXECUTOR_TEST_RTF", "0.5"))
# Four nodes share this process's GIL: the executor's clock lags the sim's by up to 150 ms here
# (printed by test_end_to_end.py), so the tests stamp the throw further ahead than the 0.1 s
# default (start_margin 0.2 s).
START_MARGIN = 0.2
# s of sim time: the sim holds its clock while its last frame is further than this ahead of the
# last frame perception has processed. In one interpreter perception's pace is the GIL's, not its
# own: on a loaded CI machine (another package's tests beside these) frames were processed
# 0.3-0.65 s behind and goals failed stale_world_model (limit 0.25 s). Held, the world model a
# decision sees is at most this + one frame period (1/15 s) + a tick old. Perception's own speed is
# measured in the full-stack evaluation, where each node has its own process.
PERCEPTION_LAG_MAX = 0.1
# s (wall): the longest one hold lasts, so a frame lost on the way cannot stop the clock
PERCEPTION_HOLD_MAX = 1.0


class PerceptionPacedSim:
    """The sim's ``hold_clock`` for this harness: hold the clock (no physics step, no /clock)
    while perception lags the sim's last frame by more than PERCEPTION_LAG_MAX, a deterministic
    pace for the shared interpreter. The sim re-bases its pacing where a hold ends."""

    def __init__(self, sim, perception):
        self.sim, self.perception = sim, perception
        self.hold_started = None  # wall s
        self.gave_up_at = None  # perception's last frame when a hold ran out
        self.holds = 0  # printed by the tests: how often perception was waited for
        sim.hold_clock = self

    def behind(self) -> float:
        """Sim s by which perception's last processed frame trails the sim's last frame (0 when
        either is missing, or when time went back: a restarted sim)."""
        sent, processed = self.sim.last_frame_stamp, self.perception.last_update
        if sent is None or processed is None:
            return 0.0
        return max(0.0, sent - processed)

    def __call__(self) -> bool:
        """Whether the sim's clock stands this tick: perception lags, and this hold has not yet
        lasted PERCEPTION_HOLD_MAX of wall time (then no new hold until perception processes a
        new frame, so that a lost frame cannot stop the clock)."""
        now = time.monotonic()
        processed = self.perception.last_update
        if self.behind() > PERCEPTION_LAG_MAX and processed != self.gave_up_at:
            if self.hold_started is None:
                self.hold_started = now
                self.holds += 1
            if now - self.hold_started < PERCEPTION_HOLD_MAX:
                return True
            self.gave_up_at = processed
        self.hold_started = None
        return False


def one_process_stack(domain_id: int, executor_overrides: list) -> Iterator[dict]:
    """The six nodes in this process on ``domain_id``, each spun in its own thread; the
    executor with ``executor_overrides`` on top of sim time. Yields what the tests use."""
    # Hand the GIL over every 1 ms instead of 5: the executor's clock callback waits less behind
    # the sim's stepping and perception's image processing (the release timing depends on it).
    switch = sys.getswitchinterval()
    sys.setswitchinterval(0.001)
    from throw_perception.perception_node import PerceptionNode
    from throw_policy.policy_node import PolicyNode
    from throw_sim.gripper_controller import GripperController
    from throw_sim.sim_node import SimNode

    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain_id)
    sim_time = [Parameter("use_sim_time", value=True)]
    sim = SimNode(
        context=context,
        parameter_overrides=[
            Parameter("image_width", value=320),
            Parameter("image_height", value=240),
            Parameter("camera_rate", value=15.0),
            Parameter("real_time_factor", value=REAL_TIME_FACTOR),
            # The camera in sim_node's thread with 20 ms ticks, as this harness was proven with:
            # with the render worker, frames reached perception here 0.3-0.47 s old (limit
            # 0.25 s) in one CI of three and a goal failed stale_world_model; why in one shared
            # interpreter is not found. The worker is tested in test_sim_node and runs in every
            # full-stack evaluation (separate processes).
            Parameter("camera_worker", value=False),
            Parameter("max_wall_per_tick", value=0.02),
        ],
    )
    # not at real-time priority: that would be every thread of this process, the sim's too
    in_process = [Parameter("process_priority", value=0), Parameter("process_nice", value=0)]
    gripper = GripperController(context=context, parameter_overrides=sim_time + in_process)
    perception = PerceptionNode(context=context, parameter_overrides=sim_time)
    paced = PerceptionPacedSim(sim, perception)
    policy = PolicyNode(
        context=context, parameter_overrides=sim_time + [Parameter("algo", value="analytic")]
    )
    executor_node = ExecutorNode(
        context=context,
        parameter_overrides=sim_time + list(executor_overrides),
    )
    probe = rclpy.create_node("probe", context=context)
    outcomes = []
    latched = QoSProfile(
        depth=100,
        reliability=QoSReliabilityPolicy.RELIABLE,
        durability=QoSDurabilityPolicy.TRANSIENT_LOCAL,
    )
    probe.create_subscription(ThrowOutcome, "/sim/throw_outcome", outcomes.append, latched)
    world_client = probe.create_client(GetWorldModel, "/world_model")
    action_client = ActionClient(probe, ThrowObject, "/throw_object")
    # When the simulated controller received each trajectory, and the start it was stamped with.
    received = []
    command = sim.runner.command_trajectory

    def recording(joint_names, points, start_time=None):
        received.append((sim.runner.time, start_time, len(points), executor_node.sim_now))
        return command(joint_names, points, start_time=start_time)

    sim.runner.command_trajectory = recording
    # Each node spins in its own thread, as if in its own process (but for the GIL).
    nodes = (sim, gripper, perception, policy, executor_node, probe)
    spinners = [
        SingleThreadedExecutor(context=context),
        SingleThreadedExecutor(context=context),
        SingleThreadedExecutor(context=context),
        MultiThreadedExecutor(num_threads=2, context=context),
        MultiThreadedExecutor(num_threads=3, context=context),
        SingleThreadedExecutor(context=context),
    ]
    threads = []
    for node, spinner in zip(nodes, spinners):
        spinner.add_node(node)
        threads.append(threading.Thread(target=spinner.spin, daemon=True))
        threads[-1].start()
    yield dict(
        sim=sim,
        executor=executor_node,
        probe=probe,
        outcomes=outcomes,
        world_client=world_client,
        action_client=action_client,
        received=received,
        paced=paced,
    )
    for spinner in spinners:
        spinner.shutdown()
    for thread in threads:
        thread.join(timeout=5.0)
    for node in reversed(nodes):
        node.destroy_node()
    rclpy.try_shutdown(context=context)
    sys.setswitchinterval(switch)


def wait_for(condition, timeout):
    """Poll condition() every 10 ms for up to ``timeout`` wall s; True once it held."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.01)
    return False


def in_sim(stack, function):
    """Run function() in the sim node's callback group (never during a physics tick), wait for
    it."""
    sim, done, timer = stack["sim"], threading.Event(), []

    def once():
        # the spin thread may fire the timer before create_timer has returned here: the next
        # firing runs it (a NameError here ended the spin thread and every test after it)
        if not timer or done.is_set():
            return
        timer[0].cancel()
        try:
            function()
        finally:
            done.set()

    timer.append(sim.create_timer(0.001, once))
    assert done.wait(10.0)
    sim.destroy_timer(timer[0])


def start_episode(stack, **kwargs):
    """Start an episode in the sim (between its physics ticks)."""
    in_sim(stack, lambda: stack["sim"].runner.start_episode(**kwargs))


def world_model(stack):
    """The world model, asked of perception over /world_model."""
    client = stack["world_client"]
    assert client.wait_for_service(timeout_sec=10.0)
    future = client.call_async(GetWorldModel.Request())
    assert wait_for(future.done, 10.0)
    return future.result()


# m (xy) from where the sim placed the object: perception's box centre, not the body's origin
PLACED_TOLERANCE = 0.05


def scene_seen(stack, label: str | None = None):
    """The basket is tracked, and so is an object (``label``, if given) where the sim placed this
    episode's object. Not any object: an earlier throw's object may still be tracked in the
    basket, and on a loaded machine the first world model after a new scene can still carry
    tracks of the arm seen moving before it (``unknown``, tracked on a frame taken before the
    scene was laid out; a CI run sent its goal on one and the executor rightly found nothing
    graspable)."""
    placed = stack["sim"].runner.placed_pose
    if placed is None:
        return False
    response = world_model(stack)
    return response.basket_tracked and any(
        o.label not in ("basket", "obstacle")
        and (label is None or o.label == label)
        and o.tracked
        and math.hypot(o.pose.position.x - placed[0][0], o.pose.position.y - placed[0][1])
        < PLACED_TOLERANCE
        for o in response.objects
    )


def describe_world(stack) -> str:
    """The world model in one line, for a failed wait's message."""
    response = world_model(stack)
    return f"basket tracked {response.basket_tracked}; " + "; ".join(
        f"{o.label} {o.id} {'tracked' if o.tracked else 'lost'} at "
        f"({o.pose.position.x:.2f}, {o.pose.position.y:.2f}, {o.pose.position.z:.2f})"
        for o in response.objects
    )


def send_goal(stack, feedback, **fields):
    """Send a /throw_object goal (feedback phases appended); the accepted handle."""
    client = stack["action_client"]
    assert client.wait_for_server(timeout_sec=10.0)
    future = client.send_goal_async(
        ThrowObject.Goal(**fields), feedback_callback=lambda m: feedback.append(m.feedback.phase)
    )
    assert wait_for(future.done, 10.0)
    handle = future.result()
    assert handle.accepted
    return handle


def result_of(handle, timeout):
    """The goal's result, waited for up to ``timeout`` wall s."""
    future = handle.get_result_async()
    assert wait_for(future.done, timeout)
    return future.result().result


def goal_until_aiming(stack, seed, basket_position):
    """A coke can on the table and a goal, returned once the arm heads for the ready pose."""
    start_episode(
        stack, task=1, object_name="coke_can", seed=seed, basket_position=basket_position
    )
    assert wait_for(lambda: scene_seen(stack, "coke_can"), SCENE_TIMEOUT), describe_world(stack)
    phases = []
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    assert wait_for(lambda: "aiming" in phases, WALL_TIMEOUT), phases
    return handle


# rad/s: an arm at rest, as the executor judges it (its settled_speed)
AT_REST_SPEED = node_defaults("executor_node", EXECUTOR_SPECS)["settled_speed"]


def assert_arm_still_and_object_held(sim):
    """The arm comes to rest (the hold slows it down over the executor's stop_time: a result that
    reached this test before the sim played that out, e.g. with its clock held for perception,
    found it still moving), then half a sim second later has not moved, the object in the
    hand."""
    assert wait_for(lambda: np.abs(sim.runner.arm_state()[1]).max() < AT_REST_SPEED, 20.0), (
        "the arm never came to rest"
    )
    at_stop = sim.runner.arm_positions()
    t0 = sim.runner.time
    assert wait_for(lambda: sim.runner.time > t0 + 0.5, 20.0)
    assert abs(sim.runner.arm_positions() - at_stop).max() < 0.05 and sim.runner.held
