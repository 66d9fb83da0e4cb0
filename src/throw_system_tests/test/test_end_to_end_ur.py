"""The node suite end to end with the executor under ``hardware: ur``: it speaks only what a real
UR5e + Robotiq cell offers, and sim_node plays ur_robot_driver and the gripper controller --
FollowJointTrajectory on /scaled_joint_trajectory_controller/follow_joint_trajectory,
GripperCommand on /robotiq_gripper_controller/gripper_cmd, /speed_scaling_state_broadcaster/
speed_scaling -- beside its old topics (always, no parameter). The shape of test_end_to_end.py:
one process, its own domain, sim_node at half real time, perception_node, the policy with the
analytic controller, the executor. One goal picks the coke can and throws it into a static basket
(the sim's ground truth must say it landed); the release is the open goal this executor sends at
planned - measured latency on its own clock (no stamped command), so its figures are printed to
be measured. A cancelled goal holds the arm (the running FollowJointTrajectory goal cancelled)
with the object in the hand, and the next goal throws it."""

import os
import time

import pytest
from rclpy.parameter import Parameter

from throw_core.ros_time import to_seconds
from throw_interfaces.action import ThrowObject
from throw_system_tests.one_process_stack import (
    SCENE_TIMEOUT,
    START_MARGIN,
    WALL_TIMEOUT,
    assert_arm_still_and_object_held,
    describe_world,
    goal_until_aiming,
    one_process_stack,
    result_of,
    scene_seen,
    send_goal,
    start_episode,
    wait_for,
)

DOMAIN_ID = 181
# What the sim's speed scaling topic reads at full speed: ur_controllers' published source sends
# the factor x 100 (a percentage; its docs say 0..1), so the sim must send 100.0, as a real UR.
SPEED_SCALING_FULL = 100.0


os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"


@pytest.fixture(scope="module")
def stack():
    yield from one_process_stack(
        DOMAIN_ID,
        [
            Parameter("hardware", value="ur"),
            Parameter("speed_scaling_full", value=SPEED_SCALING_FULL),
            Parameter("start_margin", value=START_MARGIN),
        ],
    )


def test_one_throw_lands_in_a_static_basket(stack):
    sim, node = stack["sim"], stack["executor"]
    # A slower gripper than the policy was trained with (20 ms): measured at the grasp from the
    # close goal this executor sent, the release goal goes out that much before the planned moment.
    trained = sim.runner.nominal_gripper_latency
    assert sim.set_parameters([Parameter("gripper_latency", value=0.045)])[0].successful
    try:
        _throw_into_a_static_basket(stack, sim, node)
    finally:
        sim.set_parameters([Parameter("gripper_latency", value=trained)])


def _throw_into_a_static_basket(stack, sim, node):
    start_episode(stack, task=1, object_name="coke_can", seed=2, basket_position=(1.2, 0.1))
    scene = wait_for(lambda: scene_seen(stack, "coke_can"), SCENE_TIMEOUT)
    assert scene, f"perception never saw the basket and the can: {describe_world(stack)}"
    stack["outcomes"].clear()
    phases = []
    wall = time.monotonic()
    handle = send_goal(stack, phases, object_id=0, target_id=0)
    result = result_of(handle, WALL_TIMEOUT)
    wall = time.monotonic() - wall
    t = node.last_throw
    assert result.success and result.reason == "", (result.message, t)
    assert wait_for(lambda: stack["outcomes"], SCENE_TIMEOUT), "no throw outcome from the sim"
    outcome = stack["outcomes"][0]
    seen = [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]]
    assert seen == ["planning", "grasping", "lifting", "aiming", "throwing", "returning"]
    # every move went to the driver as a FollowJointTrajectory goal with the UR joint names
    goals = node.robot.goals
    # approach, descend, lift+to_ready (one trajectory), wind-up+kernel, home
    assert len(goals) >= 5 and all(g.trajectory.joint_names == node.joint_names for g in goals)
    stamped = [g for g in goals if to_seconds(g.trajectory.header.stamp) > 0.0]
    assert len(stamped) == 1  # the wind-up and the kernel, one goal
    assert to_seconds(stamped[0].trajectory.header.stamp) == pytest.approx(
        t["trajectory_start"], abs=1e-6
    )
    # the kernel at decision + lead time less the advance a basket at rest allows (PlanThrow
    # start_slack): as soon as this throw's shortest wind-up does
    advance = t["kernel_advance"]
    assert 0.0 < advance <= node.lead_time + 1e-9, t
    assert t["kernel_start"] == pytest.approx(t["decision"] + node.lead_time - advance)
    assert t["kernel_start"] > t["trajectory_start"]
    # the release: the open goal SENT at planned - measured (release_commanded = when it was
    # sent; release_send_delay = how late against the moment, on the executor's clock map)
    latency, measured = sim.runner.gripper_latency, result.gripper_latency_measured
    planned = to_seconds(result.release_planned)
    sent = to_seconds(result.release_commanded)
    assert planned == pytest.approx(t["kernel_start"] + result.t_r + node.trained_latency)
    # (release_commanded is a builtin_interfaces/Time: nanoseconds, hence the 1 ns)
    assert sent == pytest.approx(t["release_sent"], abs=1e-9)
    assert sent - t["release_intended"] == pytest.approx(result.release_send_delay, abs=1e-9)
    print(
        f"\nur throw: {outcome.category}; open goal sent "
        f"{1000 * result.release_send_delay:+.2f} ms after its moment (executor's clock map); "
        f"fingers opened "
        f"{1000 * (outcome.release_time - planned):+.1f} ms from the planned kernel + t_r + "
        f"{1000 * node.trained_latency:.0f} ms (gripper {1000 * latency:.0f} ms, measured "
        f"{1000 * measured:.1f} ms: the action's transit is in it); decision latency "
        f"{1000 * result.decision_latency:.1f} ms; cycle {t['home'] - t['accepted']:.2f} s sim, "
        f"{wall:.1f} s wall; the sim held its clock for perception {stack['paced'].holds} times"
    )
    # How close the measurement and the release come to the gripper's latency and the plan is a
    # wall-clock figure: the goals' transit and the /clock -> wall map's error grow with the
    # host's load (five nodes share one GIL here; CI at load ~6 saw the close measured 37 ms
    # long). It is printed above and measured by the full-stack evaluation under `ur`
    # (results/stack_ur_column, docs/results.md); the scheduler and the probe are asserted on
    # deterministic clocks in test_ur.py and test_latency.py. Asserted here what holds at any
    # load: the latency was measured at this close and trusted (so the release used it), the
    # open goal went out at or after its moment, and the fingers opened after it was sent.
    assert 0.0 < measured < node.get_parameter("max_gripper_latency").value
    assert result.release_send_delay >= 0.0
    assert outcome.release_time > sent
    assert outcome.success, (
        f"{outcome.category}: landed {outcome.landing_point}, rest {outcome.final_position}"
    )


def test_a_cancelled_goal_stops_the_arm_and_keeps_the_object_for_the_next_goal(stack):
    sim, node = stack["sim"], stack["executor"]
    handle = goal_until_aiming(stack, seed=4, basket_position=(1.2, 0.0))
    cancel = handle.cancel_goal_async()
    assert wait_for(cancel.done, 10.0)
    result = result_of(handle, 20.0)
    assert not result.success and result.reason == ThrowObject.Result.REASON_CANCELLED
    assert "kept in the hand" in result.message and sim.runner.held
    assert len(node.robot.goals[-1].trajectory.points) == 1  # the hold, as a goal
    assert_arm_still_and_object_held(sim)
    stack["outcomes"].clear()
    phases = []
    result = result_of(send_goal(stack, phases, object_id=0, target_id=0), WALL_TIMEOUT)
    assert result.success, result.message
    assert [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]] == [
        "planning",
        "aiming",
        "throwing",
        "returning",
    ]
    landed = wait_for(lambda: stack["outcomes"], SCENE_TIMEOUT) and stack["outcomes"][0].success
    assert landed, stack["outcomes"]


def test_the_sim_publishes_full_speed_scaling_as_ur_controllers_does(stack):
    # A refusal at < 100% through the sim needs a sim-side slider (its name not known yet); the
    # refusal itself is test_ur_robot.py's (fake driver) and test_ur.py's (the sequence).
    node = stack["executor"]
    assert wait_for(lambda: node.robot.speed_scaling is not None, 10.0)
    assert node.robot.speed_scaling == pytest.approx(SPEED_SCALING_FULL), (
        "sim_node's speed scaling at full speed is not what ur_controllers publishes"
    )
