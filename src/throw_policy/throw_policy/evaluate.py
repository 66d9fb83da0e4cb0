"""Evaluate a controller: success rate per object, failure breakdown, JSON.

    python -m throw_policy.evaluate --algo ALGO (one of throw_policy.agents.ALGOS)
        --task {1,2,3} [--objects seen|unseen|procedural_test|PATH] [--episodes-per-object 100]
        [--seed 0] [--json OUT] [--model DIR] [--basket-motion straight|back_and_forth|hand]

``--basket-motion`` says how the Task 2 basket moves (throw_core.basket_motion,
config/basket_motion.yaml): straight (the default, as in training), back_and_forth, or hand (a
person pushing it: stops, turns, speed changes). Each seed gives the same start and velocity
whatever the motion.

``sac_objects`` and ``sac_objects_distilled`` read the object-aware state (the env measures the
held object's features); objects with a ``shape_class`` (the procedural sets) are also
summarised per class.

Every object gets the same seeds whatever the algorithm, so rows of the results table are
paired comparisons. Ground truth (the sim's outcome) is read here and only here.
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from throw_core.basket_motion import MOTIONS
from throw_core.config import load_config, select_objects
from throw_sim.env import ThrowEnv

from throw_core.state import OBJECT_FEATURE_NAMES, STATE_SIZE

from .agents import ALGOS, OBJECT_AWARE, default_model_dir, load_controller

FAILURES = ("obstacle", "in_corner", "short", "long", "lateral", "bounced_out")
OBJECT_SEED_STRIDE = 100_000


def evaluate(
    algo: str,
    task: int,
    objects: str = "seen",
    episodes_per_object: int = 100,
    seed: int = 0,
    model_dir: str | None = None,
    progress: bool = True,
    cfg: dict | None = None,
    randomization: str | None = None,
    basket_motion: str = "straight",
    blind: str | None = None,
    wait: bool = False,
    decision_lead: float = 0.0,
    swing_correction: bool = False,
) -> dict:
    """Success rate, per-object outcomes, failure counts and mean miss of ``algo`` on ``task``:
    ``episodes_per_object`` seeded throws of each chosen object, the basket moving as
    ``basket_motion`` says. ``blind``: an object feature (throw_core.state.OBJECT_FEATURE_NAMES)
    the object-aware policy does not get: it reads that feature's mean over the training pool
    instead (how much the policy leans on it)."""
    cfg = cfg or load_config()
    chosen = select_objects(cfg["objects"], objects)
    env = ThrowEnv(
        task=task,
        objects=chosen,
        cfg=cfg,
        randomization=randomization,
        object_aware=algo in OBJECT_AWARE,
        basket_motion=basket_motion,
        wait=wait,
        decision_lead=decision_lead,
        swing_correction=swing_correction,
    )
    controller = load_controller(algo, cfg, env.kernel, model_dir, task)
    blind_index, blind_value = None, 0.0
    if blind is not None:
        if not controller.object_aware:
            raise ValueError(f"--blind needs an object-aware algorithm, not {algo}")
        if blind not in OBJECT_FEATURE_NAMES:
            raise ValueError(f"--blind must be one of {OBJECT_FEATURE_NAMES}, got {blind!r}")
        blind_index = STATE_SIZE + OBJECT_FEATURE_NAMES.index(blind)
        blind_value = _pool_mean_feature(cfg, task, blind_index)
    per_object = {}
    failures = collections.Counter()
    misses = []
    waits, wait_codes = [], collections.Counter()
    started = time.time()
    bar = tqdm(
        total=episodes_per_object * len(chosen),
        desc=f"{algo} task {task} {objects}",
        disable=not progress,
        file=sys.stderr,
        leave=False,
    )
    for index, name in enumerate(sorted(chosen)):
        env.use_objects({name: chosen[name]})
        counts = collections.Counter()
        for k in range(episodes_per_object):
            obs, reset_info = env.reset(seed=seed + index * OBJECT_SEED_STRIDE + k)
            if "wait" in reset_info:
                waits.append(reset_info["waited"])
                wait_codes[reset_info["wait"]] += 1
            if blind_index is not None:
                obs = obs.copy()
                obs[blind_index] = blind_value
            _, _, _, _, info = env.step(controller.act(obs))
            category = info["outcome"]["category"]
            counts[category] += 1
            if category != "success":
                failures[category] += 1
                misses.append(float(np.hypot(*info["outcome"]["miss_vector"])))
            bar.update()
        per_object[name] = {
            "success_rate": counts["success"] / episodes_per_object,
            "episodes": episodes_per_object,
            "outcomes": dict(sorted(counts.items())),
        }
    bar.close()
    env.close()
    total = episodes_per_object * len(chosen)
    successes = sum(p["outcomes"].get("success", 0) for p in per_object.values())
    result = {
        "algo": algo,
        "task": task,
        "objects": objects,
        "episodes_per_object": episodes_per_object,
        "seed": seed,
        "randomization": randomization or "none",
        **({"blind": blind, "blind_value": blind_value} if blind else {}),
        "basket_motion": basket_motion,
        "decision_lead": decision_lead,
        **({"swing_correction": True} if swing_correction else {}),
        **(
            {
                "wait": {
                    "mean_s": float(np.mean(waits)) if waits else 0.0,
                    "max_s": float(np.max(waits)) if waits else 0.0,
                    "decided_by": dict(sorted(wait_codes.items())),
                }
            }
            if wait
            else {}
        ),
        "success_rate": successes / total,
        "episodes": total,
        "per_object": per_object,
        "failures": {name: failures.get(name, 0) for name in FAILURES},
        "per_class": _per_class(chosen, per_object),
        "mean_miss_distance_m": float(np.mean(misses)) if misses else 0.0,
        "wall_s": round(time.time() - started, 1),
    }
    if algo != "analytic":
        card = Path(model_dir or default_model_dir(algo, task)) / "card.json"
        if card.is_file():
            card = json.loads(card.read_text())
            if "model_sha256" in card:  # a selector with the SAC's own critic has no file
                result["model_sha256"] = card["model_sha256"]
    return result


def _pool_mean_feature(cfg: dict, task: int, index: int, throws: int = 400) -> float:
    """The mean of one state entry over the object-aware training pool (its first throws)."""
    env = ThrowEnv(task=task, objects="procedural+seen", cfg=cfg, object_aware=True)
    try:
        return float(np.mean([env.reset(seed=90_000 + i)[0][index] for i in range(throws)]))
    finally:
        env.close()


def _per_class(chosen: dict, per_object: dict) -> dict:
    """Success per ``shape_class`` (objects without one count as ``catalog``)."""
    classes = collections.defaultdict(lambda: [0, 0])
    for name, p in per_object.items():
        tally = classes[chosen[name].get("shape_class", "catalog")]
        tally[0] += p["outcomes"].get("success", 0)
        tally[1] += p["episodes"]
    return {
        c: {"success_rate": won / total, "episodes": total}
        for c, (won, total) in sorted(classes.items())
    }


def main(argv=None) -> int:
    """Command line: evaluate a controller and print or write its results (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--algo", required=True, choices=ALGOS)
    parser.add_argument("--task", required=True, type=int, choices=(1, 2, 3))
    parser.add_argument(
        "--objects",
        default="seen",
        help="seen, unseen, procedural_test, comma-separated names, or an objects YAML",
    )
    parser.add_argument("--episodes-per-object", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", type=Path, help="write the result here")
    parser.add_argument("--model", help="model folder (default models/<algo>_task<N>)")
    parser.add_argument("--randomization", help="evaluate under a domain randomisation profile")
    parser.add_argument(
        "--blind",
        choices=OBJECT_FEATURE_NAMES,
        help="an object feature the object-aware policy gets as its training-pool mean",
    )
    parser.add_argument(
        "--basket-motion",
        choices=MOTIONS,
        default="straight",
        help="how the Task 2 basket moves (config/basket_motion.yaml)",
    )
    parser.add_argument(
        "--wait",
        action="store_true",
        help="the decision waits for a predictable moment (config/basket_wait.yaml)",
    )
    parser.add_argument(
        "--decision-lead",
        type=float,
        default=0.0,
        help="s from the decision to the kernel's start, the basket predicted at constant "
        "velocity over it (the stack's: throw.yaml stack.wind_up_time, 1.15)",
    )
    parser.add_argument(
        "--swing-correction",
        action="store_true",
        help="a moving basket looked at again during the swing, the pan turned onto it and "
        "the release moved to keep the range (throw.yaml swing_correction; the executor's "
        "switch of that name)",
    )
    args = parser.parse_args(argv)
    if args.episodes_per_object < 1:
        parser.error("--episodes-per-object must be positive")
    try:
        result = evaluate(
            args.algo,
            args.task,
            args.objects,
            args.episodes_per_object,
            args.seed,
            args.model,
            randomization=args.randomization,
            basket_motion=args.basket_motion,
            blind=args.blind,
            wait=args.wait,
            decision_lead=args.decision_lead,
            swing_correction=args.swing_correction,
        )
    except (FileNotFoundError, ValueError) as exc:
        print(f"evaluate: error: {exc}", file=sys.stderr)
        return 2
    motion = "" if args.basket_motion == "straight" else f" ({args.basket_motion} basket)"
    print(
        f"{args.algo} task {args.task} {args.objects}{motion}: success "
        f"{100 * result['success_rate']:.1f}% of {result['episodes']} throws",
        file=sys.stderr,
    )
    if len(result["per_object"]) <= 20:
        for name, p in result["per_object"].items():
            print(
                f"  {name:<16} {100 * p['success_rate']:5.1f}%  {p['outcomes']}", file=sys.stderr
            )
    for name, p in result["per_class"].items():
        print(
            f"  class {name:<10} {100 * p['success_rate']:5.1f}%  of {p['episodes']}",
            file=sys.stderr,
        )
    if "wait" in result:
        print(f"  wait {result['wait']}", file=sys.stderr)
    print(
        f"  failures {result['failures']}, "
        f"mean miss {100 * result['mean_miss_distance_m']:.1f} cm",
        file=sys.stderr,
    )
    text = json.dumps(result, indent=2)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(text + "\n")
    print(json.dumps({"success_rate": result["success_rate"], "episodes": result["episodes"]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
