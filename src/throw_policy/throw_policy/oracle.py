"""How many of a controller's misses could any throw have landed? A search over the action space.

    python -m throw_policy.oracle --algo sac_objects --task 1 --objects procedural_test
        [--episodes-per-object 10] [--seed 0] [--random 100] [--local 60] [--json OUT]
        [--blind-draws K]

For every seeded throw of ``throw_policy.evaluate`` (the same seeds: the same scenes, object
physics and sensor noise) that the controller misses, the same scene is thrown again with other
actions -- ``--random`` drawn uniformly from the whole action box, then ``--local`` drawn about
the controller's own action (a Gaussian of ``--local-std`` in the normalised actions) -- until
one lands. A miss no action lands is out of every policy's reach with this kernel, basket and
success rule: the success rate with those removed is an upper bound (to the search's
resolution) on what any controller can reach on these scenes.

That search knows the object's friction, restitution and rolling friction, which no sensor gives
before the throw. ``--blind-draws K`` also searches each miss without them: every candidate is
thrown on K copies of the object whose hidden physics are drawn anew from the procedural
generator's ranges (throw_core.procedural), and the candidate landing most of them (the policy's
own action breaking ties) is then judged on the true object. The misses such an action lands
are the ones a policy reading only what the robot measures could land. An evaluation tool: it
replays the sim's scenes and reads its outcomes (ground truth), which no node ever does.
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

from throw_core import procedural
from throw_core.config import load_config, select_objects
from throw_sim.env import ThrowEnv

from .agents import ALGOS, OBJECT_AWARE, load_controller
from .evaluate import OBJECT_SEED_STRIDE


def candidates(env: ThrowEnv, first: np.ndarray, rng, random: int, local: int, std: float):
    """Actions to try instead of ``first``: ``random`` uniform over the action box, then
    ``local`` about ``first`` (Gaussian, ``std`` in the normalised actions)."""
    low, high = env.action_space.low, env.action_space.high
    found = [rng.uniform(low, high) for _ in range(random)]
    return found + [
        np.clip(first + rng.normal(0.0, std, first.shape), low, high) for _ in range(local)
    ]


def lands(env: ThrowEnv, seed: int, action: np.ndarray) -> bool:
    """Whether ``action`` lands scene ``seed`` of ``env`` (its objects as they are now)."""
    env.reset(seed=seed)
    _, _, _, _, info = env.step(np.asarray(action, dtype=np.float32))
    return info["outcome"]["category"] == "success"


def search(env: ThrowEnv, seed: int, first: np.ndarray, rng, random: int, local: int, std: float):
    """Throws of the scene ``seed`` with other actions until one lands: (the number of throws
    it took, the landing action) or (all of them, None)."""
    tried = candidates(env, first, rng, random, local, std)
    for count, action in enumerate(tried, 1):
        if lands(env, seed, action):
            return count, action
    return len(tried), None


def blind_search(
    env: ThrowEnv,
    seed: int,
    name: str,
    spec: dict,
    first: np.ndarray,
    rng,
    draws: int,
    random: int,
    local: int,
    std: float,
) -> bool:
    """Whether the action that lands most of ``draws`` copies of the object with its hidden
    physics drawn anew (``procedural.draw_hidden_physics``) lands the true object in scene
    ``seed``."""
    tried = [first] + candidates(env, first, rng, random, local, std)
    copies = [procedural.draw_hidden_physics(spec, rng) for _ in range(draws)]
    scores = np.zeros(len(tried))
    for copy in copies:
        env.use_objects({name: copy})
        for c, action in enumerate(tried):
            scores[c] += lands(env, seed, action)
    best = tried[int(np.argmax(scores))]  # the first best: the policy's own on a tie
    env.use_objects({name: spec})
    return lands(env, seed, best)


def oracle(
    algo: str,
    task: int,
    objects: str,
    episodes_per_object: int,
    seed: int = 0,
    random: int = 100,
    local: int = 60,
    local_std: float = 0.15,
    progress: bool = True,
    blind_draws: int = 0,
) -> dict:
    """The controller's misses on ``evaluate``'s seeds and which of them another action lands."""
    cfg = load_config()
    chosen = select_objects(cfg["objects"], objects)
    env = ThrowEnv(task=task, objects=chosen, cfg=cfg, object_aware=algo in OBJECT_AWARE)
    controller = load_controller(algo, cfg, env.kernel, None, task)
    rng = np.random.default_rng(seed)
    total, landed, rescued = 0, 0, 0
    unreachable = collections.Counter()  # category of the misses no action landed
    rescued_by = collections.Counter()
    blind_landed = 0  # misses an action chosen without the hidden physics lands
    per_class = collections.defaultdict(lambda: collections.Counter())
    bar = tqdm(
        total=episodes_per_object * len(chosen),
        desc=f"oracle {algo} task {task} {objects}",
        disable=not progress,
        file=sys.stderr,
    )
    for index, name in enumerate(sorted(chosen)):
        env.use_objects({name: chosen[name]})
        shape = chosen[name].get("shape_class", "catalog")
        for k in range(episodes_per_object):
            episode = seed + index * OBJECT_SEED_STRIDE + k
            obs, _ = env.reset(seed=episode)
            action = np.asarray(controller.act(obs), dtype=float)
            _, _, _, _, info = env.step(action.astype(np.float32))
            category = info["outcome"]["category"]
            total += 1
            per_class[shape]["throws"] += 1
            if category == "success":
                landed += 1
                per_class[shape]["landed"] += 1
            else:
                tried, found = search(env, episode, action, rng, random, local, local_std)
                if found is not None:
                    rescued += 1
                    rescued_by["random" if tried <= random else "local"] += 1
                    per_class[shape]["rescued"] += 1
                else:
                    unreachable[category] += 1
                    per_class[shape]["unreachable"] += 1
                if blind_draws and found is not None:
                    blind_landed += blind_search(
                        env,
                        episode,
                        name,
                        chosen[name],
                        action,
                        rng,
                        blind_draws,
                        random // 2,
                        local // 2,
                        local_std,
                    )
            bar.update()
    bar.close()
    env.close()
    return {
        "algo": algo,
        "task": task,
        "objects": objects,
        "episodes_per_object": episodes_per_object,
        "seed": seed,
        "search": {"random": random, "local": local, "local_std": local_std},
        "throws": total,
        "success_rate": landed / total,
        "reachable_rate": (landed + rescued) / total,
        "misses": total - landed,
        "misses_another_action_lands": rescued,
        "found_by": dict(rescued_by),
        "misses_no_action_lands": dict(unreachable),
        "blind_draws": blind_draws,
        # None without --blind-draws: not searched
        "misses_a_blind_choice_lands": blind_landed if blind_draws else None,
        "blind_reachable_rate": (landed + blind_landed) / total if blind_draws else None,
        "per_class": {
            shape: {
                "throws": c["throws"],
                "success_rate": c["landed"] / c["throws"],
                "reachable_rate": (c["landed"] + c["rescued"]) / c["throws"],
            }
            for shape, c in sorted(per_class.items())
        },
    }


def main(argv=None) -> int:
    """Command line: the search over one cell (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--algo", required=True, choices=ALGOS)
    parser.add_argument("--task", required=True, type=int, choices=(1, 2, 3))
    parser.add_argument("--objects", default="procedural_test")
    parser.add_argument("--episodes-per-object", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--random", type=int, default=100, help="uniform actions per miss")
    parser.add_argument("--local", type=int, default=60, help="actions about the policy's")
    parser.add_argument("--local-std", type=float, default=0.15)
    parser.add_argument(
        "--blind-draws",
        type=int,
        default=0,
        help="also search each miss on K draws of the hidden physics (half the candidates)",
    )
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    if args.episodes_per_object < 1 or args.random < 0 or args.local < 0:
        parser.error("--episodes-per-object must be positive, --random/--local not negative")
    result = oracle(
        args.algo,
        args.task,
        args.objects,
        args.episodes_per_object,
        args.seed,
        args.random,
        args.local,
        args.local_std,
        blind_draws=args.blind_draws,
    )
    print(
        f"{args.algo} task {args.task} {args.objects}: success "
        f"{100 * result['success_rate']:.1f}%, reachable by some action "
        f"{100 * result['reachable_rate']:.1f}% "
        f"({result['misses_another_action_lands']} of {result['misses']} misses landed by "
        f"another action; no action landed {result['misses_no_action_lands']})",
        file=sys.stderr,
    )
    if args.blind_draws:
        print(
            f"  chosen without the hidden physics ({args.blind_draws} draws): "
            f"{result['misses_a_blind_choice_lands']} misses landed, reachable "
            f"{100 * result['blind_reachable_rate']:.1f}%",
            file=sys.stderr,
        )
    text = json.dumps(result, indent=2)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
