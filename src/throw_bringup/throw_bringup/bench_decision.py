"""Decision latency: from the /plan_throw request (the executor's decision) through the policy
node's /world_model call and the actor to the throw parameters, as the caller sees it.

    ros2 run throw_bringup bench_decision [--requests 200] [--task 2] [--algo sac]
        [--model-dir DIR]

Starts sim_node (a Task N episode, basket tracked), perception_node and policy_node (own
processes, this ROS_DOMAIN_ID, localhost), waits until a plan succeeds, then sends --requests
requests one after another and prints the wall-clock median, p95 and max of the answered ones,
and the share refused; in the same run, interleaved, as many /world_model calls alone (the one hop
the policy node makes inside a decision). The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

import rclpy
from rclpy.executors import SingleThreadedExecutor

from throw_interfaces.srv import GetWorldModel, PlanThrow, StartEpisode

from .bringup import Stack
from .commander import probe_request  # a nominal held object: an object-aware policy answers too


def call(node, executor, client, request, timeout=10.0):
    """Call a service and spin until its answer, or None after ``timeout`` seconds."""
    future = client.call_async(request)
    end = time.monotonic() + timeout
    while not future.done() and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.001)
    return future.result() if future.done() else None


def main(argv=None) -> int:
    """Command line: measure the decision latency (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--requests", type=int, default=200)
    parser.add_argument("--task", type=int, default=2, choices=(1, 2, 3))
    parser.add_argument("--algo", default="sac")
    parser.add_argument("--model-dir", default="", help="the policy node's model_dir")
    args = parser.parse_args(argv)
    policy = [f"task:={args.task}", f"algo:={args.algo}"]
    if args.model_dir:
        policy.append(f"model_dir:={os.path.abspath(args.model_dir)}")
    stack = Stack(
        {
            "sim_node": [f"start_task:={args.task}"],
            "policy_node": policy,
        },
        with_executor=False,
        domain_id=int(os.environ.get("ROS_DOMAIN_ID", "42")),
    )
    rclpy.init()
    node = rclpy.create_node("bench_decision")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        stack.start()
        plan_client = node.create_client(PlanThrow, "/plan_throw")
        episode_client = node.create_client(StartEpisode, "/sim/start_episode")
        if not (
            plan_client.wait_for_service(timeout_sec=60)
            and episode_client.wait_for_service(timeout_sec=60)
        ):
            print("bench_decision: the nodes did not come up; see log/stack", file=sys.stderr)
            return 1
        end = time.monotonic() + 60
        while time.monotonic() < end:
            answer = call(node, executor, plan_client, probe_request())
            if answer is not None and answer.success:
                break
            time.sleep(0.2)
        else:
            print("bench_decision: the policy never answered with a plan", file=sys.stderr)
            return 1
        world_client = node.create_client(GetWorldModel, "/world_model")
        world_client.wait_for_service(timeout_sec=10)
        latencies, refused, world_calls = [], 0, []
        for _ in range(args.requests):
            start = time.perf_counter()
            if call(node, executor, world_client, GetWorldModel.Request()) is not None:
                world_calls.append(time.perf_counter() - start)
            start = time.perf_counter()
            answer = call(node, executor, plan_client, probe_request())
            elapsed = time.perf_counter() - start
            if answer is not None and answer.success:
                latencies.append(elapsed)
            else:
                refused += 1
        latencies.sort()
        figures = {
            "requests": args.requests,
            "answered": len(latencies),
            "refused": refused,
            "median_ms": 1000 * statistics.median(latencies) if latencies else None,
            "p95_ms": 1000 * latencies[int(0.95 * (len(latencies) - 1))] if latencies else None,
            "max_ms": 1000 * latencies[-1] if latencies else None,
            "task": args.task,
            "algo": args.algo,
            "model_dir": args.model_dir or None,
            "world_model_call_median_ms": 1000 * statistics.median(world_calls)
            if world_calls
            else None,
        }
        print(
            f"decision latency (/plan_throw request -> parameters, wall clock, {len(latencies)} "
            f"answered, {refused} refused): median {figures['median_ms']:.2f} ms, p95 "
            f"{figures['p95_ms']:.2f} ms, max {figures['max_ms']:.2f} ms; a /world_model call "
            f"alone: median {figures['world_model_call_median_ms']:.2f} ms"
        )
        print(json.dumps(figures))
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stack.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
