"""A batch of throws with the analytic controller: per-throw outcomes, a summary and a picture.

    throw_demo [--throws 10] [--task 3] [--objects seen|unseen|all|NAMES|PATH] [--seed 0] [--out DIR]
"""
from __future__ import annotations

import argparse
import collections
import math
import sys
from pathlib import Path

import cv2
import numpy as np

from .analytic import AnalyticThrower, NoSolution
from .env import ThrowEnv

FILMSTRIP_TIMES = (0.25, 0.5, 0.75, 1.0)   # shares of the throw's duration shown in the picture


def save_picture(env: ThrowEnv, params, pan: float, path: Path, width: int = 480, height: int = 360) -> dict:
    """Replay one throw, render four moments and the object's path, write a PNG."""
    frames, times = [], []
    total = env.kernel.duration(params) + 0.8
    wanted = [share * total for share in FILMSTRIP_TIMES]

    def grab(world):
        if wanted and world.time >= wanted[0]:
            wanted.pop(0)
            frames.append(world.render(width, height)[0].copy())
            times.append(world.time)

    outcome = env.world.throw(params, pan, env.open_latency, record_every=2, after_step=grab)
    while len(frames) < len(FILMSTRIP_TIMES):
        frames.append(env.world.render(width, height)[0].copy())
        times.append(env.world.time)
    path_px = env.world.project(outcome.trajectory, width, height).astype(np.int32) if outcome.trajectory else None
    tiles = []
    for frame, t in zip(frames, times):
        tile = cv2.cvtColor(frame, cv2.COLOR_RGB2BGR)
        if path_px is not None:
            cv2.polylines(tile, [path_px.reshape(-1, 1, 2)], False, (0, 200, 255), 2, cv2.LINE_AA)
        cv2.putText(tile, f"t = {t:.2f} s", (10, 25), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (20, 20, 20), 2, cv2.LINE_AA)
        tiles.append(tile)
    image = np.vstack([np.hstack(tiles[:2]), np.hstack(tiles[2:])])
    banner = f"{env.world.episode.object_name}: {outcome.category}"
    cv2.putText(image, banner, (10, image.shape[0] - 15), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2, cv2.LINE_AA)
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), image)
    return outcome.as_dict()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--throws", type=int, default=10)
    parser.add_argument("--task", type=int, default=3, choices=(1, 2, 3))
    parser.add_argument("--objects", default="all", help="seen, unseen, all, comma-separated names, or a YAML path")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default="outputs/demo", help="folder for the picture")
    args = parser.parse_args(argv)
    if args.throws < 1:
        parser.error("--throws must be at least 1")
    env = ThrowEnv(task=args.task, objects=args.objects)
    thrower = AnalyticThrower.from_config(env.kernel, env.cfg)
    counts = collections.Counter()
    picture = None
    print(f"Task {args.task}, {args.throws} throws, analytic controller, objects: {args.objects}")
    print(f"{'#':>3} {'object':<15} {'basket (x, y) m':<16} {'speed':>6} {'j_i':>6} {'j_f':>6} {'tau':>5} "
          f"{'t_r':>5}  {'outcome':<12} {'miss cm':>7} {'flight s':>8}")
    for i in range(args.throws):
        obs, info = env.reset(seed=args.seed + i)
        try:
            action = thrower.act(obs)
        except NoSolution as exc:
            counts["no_solution"] += 1
            print(f"{i:>3} {info['episode']['object_name']:<15} no solution: {exc}")
            continue
        params = env.kernel.params_from_action(action)
        if picture is None:    # keep the first throw's scene to replay it for the picture
            picture_seed, picture_params = args.seed + i, params
        _, _, _, _, step_info = env.step(action)
        o = step_info["outcome"]
        counts[o["category"]] += 1
        goal = obs[5:7]
        speed = float(np.linalg.norm(obs[8:10]))
        flight = f"{o['flight_time']:.2f}" if o["flight_time"] is not None else "-"
        print(f"{i:>3} {step_info['object']:<15} ({goal[0]:5.2f}, {goal[1]:5.2f})   {speed:6.2f} "
              f"{math.degrees(params.j_i):6.1f} {math.degrees(params.j_f):6.1f} {params.tau:5.2f} {params.t_r:5.2f}  "
              f"{o['category']:<12} {100 * float(np.hypot(*o['miss_vector'])):7.1f} {flight:>8}")
        if picture is None:
            picture = True
    successes = counts["success"]
    print(f"\nsuccess {successes}/{args.throws} = {100 * successes / args.throws:.0f}%   "
          + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()) if k != "success"))
    if picture:
        env.reset(seed=picture_seed)
        aim = env.kernel.aim_point(env.world.basket_centre(), env.world.basket_velocity(), picture_params.t_r)
        path = Path(args.out) / f"throw_task{args.task}.png"
        save_picture(env, picture_params, env.kernel.pan_for_aim(aim[:2]), path)
        print(f"picture of throw 0: {path}")
    env.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
