"""How well can any of the critic's best throws do, knowing the object exactly, when where it
sits in the fingers is unknown? (issue 12: is 97 % unseen within reach?)

For each evaluation scene of one object (the seeds ``python -m throw_policy.evaluate`` gives it),
the landing critic's ``--top-k`` best candidates (throw_policy.select, the shipped
``sac_objects_select``) are thrown with the TRUE object -- its catalog shape, size and physics,
which no policy knows -- on ``--choose`` draws of the grasp's error (throw.yaml
gripper.grasp_jitter, drawn as the env draws it); the one landing the most is then thrown on
``--score`` other draws, so that its rate is not inflated by the choice. The selector's own pick
(the critic's best) is scored on the same draws. Ground truth is read here, as an upper bound:
no controller can use it.

    python results/ceiling/ceiling.py --task 1 --object peach --scenes 100 --top-k 64 \\
        --choose 10 --score 10 --json results/ceiling/task1_peach_k64.json

With ``--candidates uniform`` the candidates are instead the selector's pick and ``--top-k``
fixed uniform draws over the whole action box (the same for every scene): does any throw of
another style, far from the actor's, land these objects more surely?

Resumes from ``--json`` (the scenes done are kept).
"""

from __future__ import annotations

import argparse
import copy
import json
from pathlib import Path

import numpy as np
from tqdm import tqdm

from throw_core.config import load_config, select_objects
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from throw_sim.env import ThrowEnv


def summary(rows: list[dict]) -> dict:
    """The rates over the scenes done."""
    return {
        "scenes": len(rows),
        "as_evaluated": float(np.mean([r["as_evaluated"] for r in rows])),
        "selector_on_fresh_draws": float(np.mean([r["selector_score"] for r in rows])),
        "best_of_k_on_fresh_draws": float(np.mean([r["best_score"] for r in rows])),
        "scenes_best_lands_every_draw": int(sum(r["best_score"] == 1.0 for r in rows)),
    }


def write(out: Path, record: dict) -> None:
    """The record as JSON, one line per scene (each holds its 64 candidates' counts)."""
    head = json.dumps({k: v for k, v in record.items() if k != "scenes"}, indent=1)
    scenes = ",\n  ".join(json.dumps(row) for row in record["scenes"])
    out.write_text(f'{head[:-2]},\n "scenes": [\n  {scenes}\n ]\n}}\n')


def main(argv=None) -> int:
    """Run, print and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", type=int, default=1)
    parser.add_argument("--object", required=True, help="an unseen catalog object")
    parser.add_argument("--scenes", type=int, default=100)
    parser.add_argument("--top-k", type=int, default=64)
    parser.add_argument("--choose", type=int, default=10, help="grasp draws to choose on")
    parser.add_argument("--score", type=int, default=10, help="other grasp draws to score on")
    parser.add_argument(
        "--candidates",
        choices=("critic", "uniform"),
        default="critic",
        help="the critic's best, or the selector's pick and uniform draws over the action box",
    )
    parser.add_argument("--json", required=True)
    args = parser.parse_args(argv)

    cfg = load_config()
    chosen = select_objects(cfg["objects"], "unseen")
    env = ThrowEnv(task=args.task, objects=chosen, cfg=cfg, object_aware=True)
    select = load_controller("sac_objects_select", cfg, env.kernel, None, args.task)
    jitter = float(cfg["throw"]["gripper"]["grasp_jitter"])
    index = sorted(chosen).index(args.object)
    env.use_objects({args.object: chosen[args.object]})
    uniform = np.random.default_rng(0).uniform(-1.0, 1.0, (args.top_k, 4)).astype(np.float32)
    out = Path(args.json)
    rows = json.loads(out.read_text())["scenes"] if out.is_file() else []
    done = {r["seed"] for r in rows}
    for k in tqdm(range(args.scenes), desc=f"task {args.task} {args.object}"):
        seed = index * OBJECT_SEED_STRIDE + k
        if seed in done:
            continue
        obs, _ = env.reset(seed=seed)
        episode = copy.deepcopy(env.world.episode)
        actions, score = select.scores(obs)
        ranked = actions.numpy()[np.argsort(-score.numpy(), kind="stable")[: args.top_k]]
        if args.candidates == "uniform":
            ranked = np.concatenate([ranked[:1], uniform])
        as_evaluated = bool(env.step(ranked[0])[4]["outcome"]["success"])

        def lands(action, offset) -> bool:
            held = copy.deepcopy(episode)
            held.grasp_offset = tuple(float(v) for v in offset)
            env.reset(seed=seed, options={"episode": held})
            return bool(env.step(action)[4]["outcome"]["success"])

        # the env's draw: sigma per axis, half of it in depth
        rng = np.random.default_rng([seed, 12345])
        offsets = rng.normal(0.0, jitter, (args.choose + args.score, 3)) * (1.0, 1.0, 0.5)
        choose, fresh = offsets[: args.choose], offsets[args.choose :]
        on_choose = np.array([[lands(a, o) for o in choose] for a in ranked])
        best = int(np.argmax(on_choose.sum(axis=1)))  # ties: the critic's order
        rows.append(
            {
                "seed": seed,
                "as_evaluated": as_evaluated,
                "landed_on_choose": on_choose.sum(axis=1).tolist(),
                "best_rank": best,
                "best_score": float(np.mean([lands(ranked[best], o) for o in fresh])),
                "selector_score": float(np.mean([lands(ranked[0], o) for o in fresh])),
            }
        )
        write(out, {"args": vars(args), "summary": summary(rows), "scenes": rows})
    env.close()
    print(json.dumps(summary(rows), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
