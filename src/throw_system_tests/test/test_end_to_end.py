"""The node suite end to end, all in one process on its own domain: sim_node (half real time, 320 x
240 camera), perception_node, the real policy_node with the analytic controller, and executor_node
under ``hardware: sim`` (the sim's stamped gripper command; the default ur profile is
test_end_to_end_ur.py's). One /throw_object goal picks the coke can and throws it into a static
basket at (1.2, 0.1); the sim's ground truth (/sim/throw_outcome) must say it landed, and what the
executor measured of the can (perceived size, grasp width, held mass from the wrist F/T: the
object-aware policy's features) must match the sim's truth. Also: a goal with nothing to pick is
refused with its reason code, a cancelled goal (and a protective stop) stops the arm with the
object still in the hand, and the next goal throws it without a pick. (Moved from throw_executor's
test_executor_node.py, which now tests the executor's ROS wiring alone.)"""

import os
import time

import numpy as np
import pytest
from rclpy.parameter import Parameter

from throw_core.objects import object_extent
from throw_core.ros_time import to_seconds
from throw_interfaces.action import ThrowObject
from throw_system_tests.one_process_stack import (
    SCENE_TIMEOUT,
    START_MARGIN,
    WALL_TIMEOUT,
    assert_arm_still_and_object_held,
    describe_world,
    goal_until_aiming,
    in_sim,
    one_process_stack,
    result_of,
    scene_seen,
    send_goal,
    start_episode,
    wait_for,
    world_model,
)

DOMAIN_ID = 191
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"


@pytest.fixture(scope="module")
def stack():
    yield from one_process_stack(
        DOMAIN_ID,
        [Parameter("hardware", value="sim"), Parameter("start_margin", value=START_MARGIN)],
    )


def test_one_throw_lands_in_a_static_basket(stack):
    sim, node = stack["sim"], stack["executor"]
    # A slower gripper than the policy was trained with (20 ms): measured at the grasp, the release
    # is stamped by it, so the fingers still open when the policy planned.
    trained = sim.runner.nominal_gripper_latency
    assert sim.set_parameters([Parameter("gripper_latency", value=0.045)])[0].successful
    try:
        _throw_into_a_static_basket(stack, sim, node)
    finally:
        sim.set_parameters([Parameter("gripper_latency", value=trained)])


def test_a_generated_object_perception_does_not_know_is_picked_and_thrown(stack):
    # a held-out procedural object (config/objects_procedural_test.yaml): sim_node draws it from
    # that file, perception labels it against its own catalog only (unknown to it), the executor
    # measures it, and the thrown result and the sim's outcome come back
    sim, node = stack["sim"], stack["executor"]
    from throw_core.config import config_dir

    name = "proc1000_0133_box"
    start_episode(
        stack,
        task=1,
        object_name=name,
        object_set=str(config_dir() / "objects_procedural_test.yaml"),
        seed=4,
        basket_position=(1.2, 0.1),
    )
    assert wait_for(lambda: scene_seen(stack, "unknown"), SCENE_TIMEOUT), (
        f"perception never saw the box, unknown, on the table: {describe_world(stack)}"
    )
    stack["outcomes"].clear()
    phases = []
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    result = result_of(handle, WALL_TIMEOUT)
    assert result.success and result.reason == "", result.message
    assert wait_for(lambda: stack["outcomes"], SCENE_TIMEOUT), "no throw outcome from the sim"
    outcome = stack["outcomes"][0]
    assert sim.runner.world.episode.object_name == name  # the episode's, as the sim threw it
    print(f"\n{name}: {outcome.category}")
    _check_the_measured_object(sim, node, node.last_throw)


def _throw_into_a_static_basket(stack, sim, node):
    start_episode(stack, task=1, object_name="coke_can", seed=2, basket_position=(1.2, 0.1))
    scene = wait_for(lambda: scene_seen(stack, "coke_can"), SCENE_TIMEOUT)
    assert scene, f"perception never saw the basket and the can: {describe_world(stack)}"
    stack["outcomes"].clear()
    stack["received"].clear()
    phases = []
    wall = time.monotonic()
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    result_future = handle.get_result_async()
    lags = []  # how far the executor's clock is behind the sim's

    def lagging():
        if node.sim_now is not None:
            lags.append(sim.runner.time - node.sim_now)
        return result_future.done()

    assert wait_for(lagging, WALL_TIMEOUT), f"no result; phases so far {phases}"
    result = result_future.result().result
    wall = time.monotonic() - wall
    lags = np.array(lags)
    print(
        f"\nexecutor clock behind the sim: median {1000 * np.median(lags):.1f} ms, p95 "
        f"{1000 * np.percentile(lags, 95):.1f} ms, max {1000 * lags.max():.1f} ms"
    )
    t = node.last_throw
    assert result.success and result.reason == "", (result.message, t, stack["received"])
    assert wait_for(lambda: stack["outcomes"], SCENE_TIMEOUT), "no throw outcome from the sim"
    outcome = stack["outcomes"][0]
    # the phases in order
    seen = [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]]
    assert seen == ["planning", "grasping", "lifting", "aiming", "throwing", "returning"]
    # the wind-up and the kernel as one trajectory, started when stamped
    throw = [r for r in stack["received"] if r[1] is not None]
    assert len(throw) == 1 and throw[0][0] <= throw[0][1] + 1e-9, (t, stack["received"])
    # the kernel at decision + lead time less the advance a basket at rest allows (PlanThrow
    # start_slack): as soon as this throw's shortest wind-up does
    advance = t["kernel_advance"]
    assert 0.0 < advance <= node.lead_time + 1e-9, t
    assert t["kernel_start"] == pytest.approx(t["decision"] + node.lead_time - advance)
    assert t["kernel_start"] > t["trajectory_start"]
    assert to_seconds(result.release_commanded) == pytest.approx(t["release_sent"])
    latency, measured, step = (
        sim.runner.gripper_latency,
        result.gripper_latency_measured,
        sim.runner.world.dt,
    )
    planned = to_seconds(result.release_planned)
    print(
        f"\nthrow: {outcome.category}, fingers opened "
        f"{1000 * (outcome.release_time - planned):+.1f} ms from the "
        f"planned kernel + t_r + {1000 * node.trained_latency:.0f} ms "
        f"(gripper {1000 * latency:.0f} ms, measured "
        f"{1000 * measured:.1f} ms); trajectory received "
        f"{1000 * (throw[0][1] - throw[0][0]):.1f} ms before its start; "
        f"decision latency {1000 * result.decision_latency:.1f} ms (sim), "
        f"{1000 * result.decision_latency_wall:.1f} ms (wall); cycle "
        f"{t['home'] - t['accepted']:.2f} s sim, {wall:.1f} s wall"
    )
    assert planned == pytest.approx(t["kernel_start"] + result.t_r + node.trained_latency)
    # measured at the grasp to the physics step the sim acted on (it acts at the first step at or
    # after stamp + latency), to the probe's precision on the sim's fingers: 1 ms, as
    # throw_executor's test_latency pins it. The fingers are physics joints: a line through two
    # samples of their motion is not exact to the ns (CI saw 44.9985 ms for 45 ms, 0.45 um of
    # finger travel), so a bound tighter than the probe's own claim would test the solver.
    assert latency - 0.001 <= measured <= latency + step + 0.001
    # The open is stamped planned - measured and the sim's gripper acts on it then, however late
    # the clock reaches this process: the fingers let go the gripper's latency later, i.e. at the
    # planned time to the physics step (and the measurement's quantisation).
    assert t["release_sent"] == pytest.approx(planned - measured)
    assert -1e-9 <= outcome.release_time - t["release_sent"] - latency <= step + 1e-9
    assert abs(outcome.release_time - planned) <= step + 0.001
    assert outcome.success, (
        f"{outcome.category}: landed {outcome.landing_point}, rest {outcome.final_position}"
    )
    _check_the_measured_object(sim, node, t)


def _check_the_measured_object(sim, node, t):
    """What the executor measured of the can and sent with /plan_throw (an object-aware policy's
    features), against the sim's truth -- read here to check, never by the nodes."""
    measured, world = node.sequence.measured, sim.runner.world
    low, high = object_extent(world.object_spec)
    # perception's box: depth noise and voxels of a few mm
    assert np.allclose(sorted(measured.size[:2]), sorted((high - low)[:2]), atol=0.015)
    assert measured.grasp_width == pytest.approx(min((high - low)[:2]), abs=0.004)
    # the held mass is measured even when samples were lost on the way (the holes are bridged)
    assert measured.held_mass is not None and "wrench_samples" in t, t
    samples = t["wrench_samples"]
    noise = sim.get_parameter("force_noise_std").value
    sigma = noise / 9.81 / np.sqrt(samples)
    print(
        f"\nmeasured: size {np.round(measured.size, 3)} (extent {np.round(high - low, 3)}), "
        f"grasp width {measured.grasp_width:.4f} m, held mass {measured.held_mass:.3f} kg from "
        f"{samples} wrench samples, {t['wrench_uncovered']:.2f} s without one (truth "
        f"{world.object_mass():.3f} kg, sigma {sigma:.3f})"
    )
    # the wrist F/T over the lift to the ready pose: noise, and the sim's inertial force per step
    assert measured.held_mass == pytest.approx(world.object_mass(), abs=4 * sigma + 0.01)


def test_a_goal_without_anything_to_pick_is_refused_with_the_reason(stack):
    start_episode(stack, task=1, object_name="apple", seed=3, basket_position=(1.2, 0.0))
    in_sim(
        stack, stack["sim"].runner.clear_object
    )  # nothing left on the table (the track goes after 1 s)

    def nothing_to_pick_but_basket_seen():
        world = world_model(stack)
        return world.basket_tracked and not any(
            o.label not in ("basket", "obstacle") for o in world.objects
        )

    assert wait_for(nothing_to_pick_but_basket_seen, SCENE_TIMEOUT)
    phases = []
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    result_future = handle.get_result_async()
    assert wait_for(result_future.done, 20.0)
    result = result_future.result().result
    assert not result.success and result.reason == ThrowObject.Result.REASON_NO_GRASPABLE_OBJECT
    assert "not moved" in result.message
    # unknown object and target ids: refused with their codes and the id named, and the node
    # keeps serving
    for fields, reason, text in (
        ({"object_id": 9999, "target_id": 0}, ThrowObject.Result.REASON_NOT_GRASPABLE, "9999"),
        ({"object_id": 0, "target_id": 8888}, ThrowObject.Result.REASON_NO_SUCH_TARGET, "8888"),
    ):
        handle = send_goal(stack, [], **fields)
        result_future = handle.get_result_async()
        assert wait_for(result_future.done, 20.0)
        result = result_future.result().result
        assert not result.success and result.reason == reason and text in result.message, (
            result.message
        )


def test_a_cancelled_goal_stops_the_arm_and_keeps_the_object_for_the_next_goal(stack):
    sim = stack["sim"]
    handle = goal_until_aiming(stack, seed=4, basket_position=(1.2, 0.0))
    cancel = handle.cancel_goal_async()
    assert wait_for(cancel.done, 10.0)
    result = result_of(handle, 20.0)
    assert not result.success and result.reason == ThrowObject.Result.REASON_CANCELLED
    assert "kept in the hand" in result.message
    assert sim.runner.held
    assert_arm_still_and_object_held(sim)
    # the next goal throws the object in the hand: no pick
    stack["outcomes"].clear()
    phases = []
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    result_future = handle.get_result_async()
    assert wait_for(result_future.done, WALL_TIMEOUT), phases
    result = result_future.result().result
    assert result.success, result.message
    assert [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]] == [
        "planning",
        "aiming",
        "throwing",
        "returning",
    ]
    landed = wait_for(lambda: stack["outcomes"], SCENE_TIMEOUT) and stack["outcomes"][0].success
    assert landed, stack["outcomes"]


def test_a_protective_stop_ends_the_goal_holds_the_arm_and_keeps_the_object(stack):
    from std_srvs.srv import Trigger

    sim, probe = stack["sim"], stack["probe"]
    handle = goal_until_aiming(stack, seed=5, basket_position=(1.2, 0.1))
    client = probe.create_client(Trigger, "/protective_stop")
    assert client.wait_for_service(timeout_sec=10.0)
    answer = client.call_async(Trigger.Request())
    assert wait_for(answer.done, 10.0) and answer.result().success
    result = result_of(handle, 20.0)
    assert not result.success and result.reason == ThrowObject.Result.REASON_PROTECTIVE_STOP
    assert "kept in the hand" in result.message
    assert_arm_still_and_object_held(sim)
    # the node keeps serving: the next goal throws the object in the hand
    result = result_of(send_goal(stack, [], object_id=0, target_id=0), WALL_TIMEOUT)
    assert result.success, result.message
    probe.destroy_client(client)
