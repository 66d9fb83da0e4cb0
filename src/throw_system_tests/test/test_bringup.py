"""Bringup: the nodes come up as processes, answer, and are all ended again."""

import os
import time

import rclpy
from rclpy.executors import SingleThreadedExecutor

from throw_bringup.bringup import Stack
from throw_interfaces.srv import GetWorldModel, PlanThrow

DOMAIN_ID = 185  # and 186; unique in the workspace (colcon tests packages in parallel)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"


def call(node, executor, srv_type, name, timeout=60.0):
    client = node.create_client(srv_type, name)
    end = time.monotonic() + timeout
    while not client.service_is_ready() and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.1)
    assert client.service_is_ready(), f"{name} did not come up"
    future = client.call_async(srv_type.Request())
    while not future.done() and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.05)
    return future.result()


def test_stack_starts_answers_and_stops(tmp_path):
    stack = Stack(
        {"sim_node": ["start_task:=1", "image_width:=320", "image_height:=240"]},
        with_executor=False,
        log_dir=tmp_path,
        domain_id=DOMAIN_ID,
    )
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID)
    node = rclpy.create_node("bringup_probe", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        stack.start()
        processes = [p for _, p in stack.processes]
        names = [name for name, _ in stack.processes]
        assert names == ["sim_node", "gripper_controller", "perception_node", "policy_node"]
        world = call(node, executor, GetWorldModel, "/world_model")
        assert world is not None
        end = time.monotonic() + 30
        plan = call(node, executor, PlanThrow, "/plan_throw")
        while not plan.success and time.monotonic() < end:  # until perception has seen the basket
            time.sleep(0.5)
            plan = call(node, executor, PlanThrow, "/plan_throw")
        assert plan.success, plan.message
        stack.check()
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        stack.stop()
    assert all(p.poll() is not None for p in processes)
    assert (tmp_path / "sim_node.log").is_file()


def test_perception_and_sim_restarts_are_survived(tmp_path):
    """The quick two of `ros2 run throw_bringup faults`: perception ended while the arm aims (the
    policy refuses, the arm stops holding the object, the next goal throws it once perception is
    back), then sim_node ended and started again (the others go on; the next throw lands)."""
    from throw_bringup.commander import ThrowCommander
    from throw_bringup.faults import Faults

    stack = Stack(
        {"sim_node": ["image_width:=320", "image_height:=240"], "policy_node": ["task:=1"]},
        log_dir=tmp_path,
        domain_id=DOMAIN_ID + 1,
    )
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID + 1)
    node = rclpy.create_node("faults_probe", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        stack.start()
        commander = ThrowCommander(node, executor)
        assert commander.wait_for_servers(), "the node suite did not come up"
        faults = Faults(stack, commander)
        # Thrown after each fault is asserted, not landed: whether it lands is physics, measured
        # over many throws by the faults run.
        unthrown = ("not thrown", "not_seen", "no_outcome", "no_episode")
        perception = faults.perception_restart(seed=9000)
        # by code and phases (the messages are for people): ended for the lost perception after
        # the pick, and the next goal threw the kept object without picking
        assert perception["refused_for_lost_perception"] and perception["object_kept"], perception
        assert perception["arm_still_after_abort"] and perception["perception_back"], perception
        assert not perception["next_throw"].startswith(unthrown), perception
        sim = faults.sim_restart(seed=9001)
        # the others answered a goal with the restarted sim's world (reconnected); whether that
        # first goal throws is left to the faults run: 1 of 5 CI runs saw only out-of-reach unknown
        # tracks
        assert sim["sim_back"] and not sim["next_throw"].startswith(
            ("no_episode", "not_seen", "sim_node did not")
        ), sim
        assert "goal rejected" not in sim["next_throw"], sim
        stack.check()
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        stack.stop()
    for name in ("perception_node", "sim_node"):  # each log kept both starts
        assert (tmp_path / f"{name}.log").read_text().count(" started: ") == 2
