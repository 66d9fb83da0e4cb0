"""The main job: throws through the four nodes, each outcome from the sim's ground truth, a summary
and a video of the first throw.

    ros2 run throw_bringup demo [--throws 6] [--task 2] [--objects unseen] [--seed 0]
                                [--basket-motion back_and_forth|hand|straight] [--no-basket-wait]
                                [--algo ALGO]
                                [--video PATH]
                                [--bag DIR]   (a rosbag2 folder of the run; --bag '' for none)

--basket-motion: how the Task 2 basket moves (config/basket_motion.yaml). back_and_forth (the
default, as sim_node's own) and hand move from the episode's start; straight starts on a trigger
as the arm aims, at a constant velocity, as in training. With a basket that turns the policy
waits, bounded, for a predictable moment and aims a basket seen going to and fro along its path
(policy_node basket_wait; --no-basket-wait: throw at once), and the policy is the one trained on
baskets that turn and stop (sac_motion) unless --algo says otherwise; every other throw is the
policy node's own (config/policy_node.yaml algo).

--objects: seen, unseen, all, procedural_test, names, or a path to an objects file (the schema of
config/objects.yaml), e.g. config/objects_ur.yaml; sim_node draws the episodes from it (its
object_set). A bad file is refused before anything starts (exit code 2), naming the file, the key
and the reason.
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
from pathlib import Path

import cv2
import numpy as np
import rclpy
from rclpy.executors import SingleThreadedExecutor

from throw_core.config import ConfigError, load_config, object_set_argument, select_objects

from .bag_recorder import start_recorder, stop_recorder, wait_subscribed
from .bringup import Stack
from .commander import ThrowCommander


TURNING_BASKET_ALGO = "sac_motion"  # trained on straight, to-and-fro and hand-pushed baskets


def write_video(frames, path: Path, fps: float = 30.0) -> bool:
    """Write the (width, height, RGB bytes) frames of the first frame's size as an mp4; whether a
    non-empty file came out."""
    if not frames:
        return False
    width, height, _ = frames[0]
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (width, height))
    for w, h, data in frames:
        if (w, h) == (width, height):
            writer.write(
                cv2.cvtColor(np.frombuffer(data, np.uint8).reshape(h, w, 3), cv2.COLOR_RGB2BGR)
            )
    writer.release()
    return path.is_file() and path.stat().st_size > 0


def parse_args(argv=None):
    """The command line, checked; ``object_set`` is what sim_node and the episode requests get
    for ``--objects`` (a file as its absolute path). A bad ``--objects`` is a usage error naming
    the file, the key and the reason (exit code 2)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--throws", type=int, default=6)
    parser.add_argument("--task", type=int, default=3, choices=(1, 2, 3))
    parser.add_argument(
        "--objects",
        default="unseen",
        help="seen, unseen, all, procedural_test, names, or an objects file "
        "(e.g. config/objects_ur.yaml)",
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--basket-motion",
        choices=("back_and_forth", "hand", "straight"),
        default="back_and_forth",
        help="how the Task 2 basket moves: back_and_forth (default) and hand turn; straight "
        "starts on a trigger, as in training",
    )
    parser.add_argument(
        "--no-basket-wait",
        action="store_true",
        help="with a basket that turns, throw at once (no policy_node basket_wait)",
    )
    parser.add_argument(
        "--algo",
        default="",
        help="the policy (policy_node algo); default: sac_motion for a Task 2 basket that turns, "
        "else policy_node's own",
    )
    parser.add_argument("--video", default="outputs/demo/throw.mp4")
    parser.add_argument("--no-bringup", action="store_true", help="the nodes are already running")
    parser.add_argument("--bag", default="outputs/demo/bag", help="record the run here ('': none)")
    args = parser.parse_args(argv)
    if args.throws < 1:
        parser.error("--throws must be at least 1")
    catalog = load_config()["objects"]
    try:
        args.object_set = object_set_argument(args.objects)
        select_objects(catalog, args.object_set)
    except ConfigError as exc:
        parser.error(f"--objects {args.objects}: {exc}")
    return args


def stack_overrides(args) -> dict[str, list[str]]:
    """The nodes' parameters for the demo (over their config/<node>.yaml)."""
    turns = args.basket_motion != "straight"
    motion = args.basket_motion if turns else "on_trigger"
    wait = turns and not args.no_basket_wait
    # a basket that turns: the model trained on such baskets (results/refine/README.md)
    algo = args.algo or (TURNING_BASKET_ALGO if turns and args.task == 2 else "")
    return {
        "policy_node": [f"task:={args.task}"]
        + ([f"algo:={algo}"] if algo else [])
        + (["basket_wait:=true"] if wait else []),
        "sim_node": [f"basket_motion:={motion}", f"object_set:={args.object_set}"],
    }


def main(argv=None) -> int:
    """Command line: run the demo throws and print the summary (see the module text)."""
    args = parse_args(argv)
    stack = (
        None
        if args.no_bringup
        else Stack(stack_overrides(args), domain_id=int(os.environ.get("ROS_DOMAIN_ID", "42")))
    )
    rclpy.init()
    node = rclpy.create_node("throw_demo")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    counts = collections.Counter()
    video_written = False
    recorder = None
    try:
        if stack:
            stack.start()
        if args.bag:
            log_dir = Path.cwd() / "log" / "stack"
            recorder = start_recorder(Path(args.bag), log_dir, stack.env if stack else None)
            if not wait_subscribed(log_dir / "bag_record.log"):
                print("demo: the recorder has not subscribed to the camera yet; throwing anyway")
        commander = ThrowCommander(node, executor)
        # the straight basket sets off as the arm aims (sim: on_trigger); the others move already
        commander.trigger_basket = args.basket_motion == "straight"
        print("waiting for the nodes ...", flush=True)
        if not commander.wait_for_servers():
            print("demo: the node suite did not come up; see log/stack/*.log", file=sys.stderr)
            return 1
        print(
            f"Task {args.task}, {args.throws} throws through sim, perception, policy and "
            f"executor, objects: {args.objects}"
        )
        for i in range(args.throws):
            if stack:
                stack.check()
            record = not video_written
            commander.frames = (
                [] if record else None
            )  # from the episode's start: the scene, pick and throw
            attempt = commander.attempt(args.task, args.object_set, args.seed + i)
            name = attempt.episode.object_name
            if attempt.status in ("no_episode", "not_seen", "not_thrown"):
                counts[attempt.status] += 1
                commander.frames = None
                print(f"{i:>3} {name:<15} {attempt.status.replace('_', ' ')}: {attempt.message}")
                continue
            result = attempt.result
            counts[attempt.category] += 1
            print(
                f"{i:>3} {name:<15} {attempt.category:<12} j_i {np.degrees(result.j_i):6.1f} "
                f"j_f {np.degrees(result.j_f):6.1f} tau {result.tau:4.2f} t_r {result.t_r:4.2f} "
                f"decision {1000 * result.decision_latency_wall:5.1f} ms (wall)",
                flush=True,
            )
            if record and commander.frames is not None:
                frames, commander.frames = commander.frames, None
                video_written = write_video(frames, Path(args.video))
                if video_written:
                    print(f"    video of this throw: {args.video} ({len(frames)} frames)")
        n = args.throws
        print(
            f"\nsuccess {counts['success']}/{n} = {100 * counts['success'] / n:.0f}%   "
            + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()) if k != "success")
        )
    finally:
        if recorder is not None:
            stop_recorder(recorder)
            print(f"bag of the run: {args.bag} (ros2 bag info {args.bag})")
        node.destroy_node()
        rclpy.try_shutdown()
        if stack:
            stack.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
