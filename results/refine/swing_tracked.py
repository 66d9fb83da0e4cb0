"""How much of the swing correction's gain does perception's basket tracker keep? (issue 13)

A what-if in the training env. The swing correction (``ThrowEnv(swing_correction=True)``: the
pan turned and the release moved, throw.yaml ``swing_correction``) sees the basket at its look
through perception's tracker instead of as it truly is. Detections of the true basket centre
come at ``--fps`` with ``--noise`` m of Gaussian noise per axis, from ``--history`` s before the
look. perception's WorldModel folds them in (perception.yaml ``tracking``, its basket filter
``--filter``). The newest frame is ``--age`` s old at the look, and the track is predicted to
the look. ``--filter truth`` is the env's own look. The decision is the env's as always. Task 2,
unseen objects, evaluate's throws (20 per object, the same seeds).

    python results/refine/swing_tracked.py --filter {truth,cv,imm} [--wait] \
        [--randomization full_stack_calibrated] --json OUT.json
"""

from __future__ import annotations

import argparse
import copy

import numpy as np
import yaml
from tqdm import tqdm

from throw_core.basket_wait import load_wait_settings
from throw_core.config import load_config, select_objects
from throw_perception.bench_tracking import detection
from throw_perception.config import load_perception_config
from throw_perception.tracking import WorldModel, named_basket
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from throw_sim.env import ThrowEnv

from swing import write_rows  # results/refine/swing.py, beside this script


def tracked_look(tracking: dict, kind: str, fps: float, noise: float, age: float, history: float):
    """A ``swing_look(world, t)`` that sees the basket through a fresh WorldModel."""
    settings = copy.deepcopy(tracking)
    settings["filter"] = dict(settings["filter"], basket=kind)
    std = float(settings["measurement_std"]["basket"])
    rng = np.random.default_rng(0)  # one stream over the run: the same throws, the same noise

    def look(world, t: float):
        model = WorldModel(settings)
        for stamp in np.arange(t - history, t - age + 1e-9, 1.0 / fps):
            seen = world.basket_centre(float(stamp)) + rng.normal(0.0, noise, 3)
            model.update([detection(seen, std=std)], float(stamp))
        # the basket as perception_node names it, predicted to the look (this script's rows
        # before session 21 took WorldModel.basket: a lost old track after a sharp turn)
        track = named_basket(model.snapshot(t))
        if track is None:  # lost: the truth would be a lie, so the decision's aim stands
            return world.basket_centre(t), world.basket_velocity(t)
        velocity = np.array([track.velocity[0], track.velocity[1], 0.0])
        return np.asarray(track.position, dtype=float), velocity

    return look


def add_env_arguments(parser: argparse.ArgumentParser) -> None:
    """The policy, the throws, the basket and the detections (this script's and
    decision_tracked.py's)."""
    parser.add_argument("--algo", default="sac_motion")
    parser.add_argument("--per-object", type=int, default=20)
    parser.add_argument("--lead", type=float, default=0.4)
    parser.add_argument("--basket-motion", default="hand")
    parser.add_argument("--wait", action="store_true", help="the decision waits (basket_wait)")
    parser.add_argument("--randomization", help="a config/randomization.yaml profile")
    parser.add_argument("--fps", type=float, default=30.0)
    parser.add_argument("--noise", type=float, default=0.003, help="m per axis")
    parser.add_argument(
        "--rule",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="config/basket_wait.yaml rule settings replaced (e.g. confined_turns=0)",
    )


def env_settings(args, cfg: dict, chosen: dict, look) -> dict:
    """ThrowEnv's keywords for Task 2 with the swing correction, from the arguments (the wait
    rule's ``--rule`` replacements in a copy of the configuration)."""
    if args.rule:
        cfg = copy.deepcopy(cfg)
        wait = copy.deepcopy(load_wait_settings(cfg))
        for item in args.rule:
            key, value = item.split("=", 1)
            if key not in wait["rule"]:
                raise SystemExit(f"--rule {item}: basket_wait.yaml rule has no {key!r}")
            wait["rule"][key] = type(wait["rule"][key])(yaml.safe_load(value))
        cfg["basket_wait"] = wait
    return dict(
        task=2,
        objects=chosen,
        cfg=cfg,
        basket_motion=args.basket_motion,
        wait=args.wait,
        decision_lead=args.lead,
        swing_correction=True,
        swing_look=look,
        randomization=args.randomization,
    )


def throw_all(env, args, cfg: dict, chosen: dict, extra) -> None:
    """evaluate's throws (``args.per_object`` seeds per object, its seed stride) by ``args.algo``,
    one row each (seed, object, success, category and ``extra(reset_info, step_info)``'s
    fields), written to ``args.json``; the env closed."""
    policy = load_controller(args.algo, cfg, env.kernel, None, 2)
    per_object = args.per_object
    rows = []
    for index, name in enumerate(tqdm(sorted(chosen), desc="objects")):
        env.use_objects({name: chosen[name]})
        for k in range(per_object):
            seed = index * OBJECT_SEED_STRIDE + k
            obs, reset_info = env.reset(seed=seed)
            info = env.step(policy.act(obs))[4]
            row = {
                "seed": seed,
                "object": name,
                "success": bool(info["is_success"]),
                "category": info["outcome"]["category"],
            }
            rows.append(row | extra(reset_info, info))
    env.close()
    write_rows(args, rows)


def swing_fields(_, info: dict) -> dict:
    """A row's swing correction: the pan's turn and the release's shift."""
    return {
        "turn": float(info.get("swing_turn", 0.0)),
        "release_shift": float(info.get("release_shift", 0.0)),
    }


def main(argv=None) -> int:
    """Run, print and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--filter", choices=("truth", "cv", "imm"), required=True)
    add_env_arguments(parser)
    parser.add_argument(
        "--age", type=float, default=0.04, help="s, the newest frame's at the look"
    )
    parser.add_argument("--history", type=float, default=4.0, help="s of frames before the look")
    parser.add_argument("--json", required=True)
    args = parser.parse_args(argv)
    cfg = load_config()
    chosen = select_objects(cfg["objects"], "unseen")
    look = None
    if args.filter != "truth":
        tracking = load_perception_config()["tracking"]
        look = tracked_look(tracking, args.filter, args.fps, args.noise, args.age, args.history)
    env = ThrowEnv(**env_settings(args, cfg, chosen, look))
    throw_all(env, args, cfg, chosen, swing_fields)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
