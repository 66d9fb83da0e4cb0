"""Search-distilled object-aware SAC: the actor taught the throws a search finds where it misses.

    python -m throw_policy.distill label --task 1 --scenes 8000 --out DIR [--from MODEL_DIR]
    python -m throw_policy.distill fit --task 1 --data DIR [--data DIR2 ...] --out MODEL_DIR

The oracle (throw_policy.oracle) found that nearly every miss of the object-aware SAC is landed by
another action chosen without the object's hidden physics: the learner, not the task, is the
limit. This is one step of expert iteration on that finding.

``label`` throws training scenes (the training pool and randomisation of ``sac_objects``, seeds
apart from the evaluation's) with the policy's action on ``--copies`` copies of the object: the
true one and others whose friction, restitution and rolling friction are drawn anew
(``throw_core.procedural.draw_hidden_physics``), because no sensor gives those before the
throw. Where the policy does not land every copy, actions about its own (then across the whole
box) are tried until one does, the nearest first; the label is the best found (the policy's own
when nothing beats it). Labels are written every 250 scenes and a run resumes from them.

``fit`` regresses the actor's deterministic action on the labels (every scene: the ones the
policy already lands keep it where it is) and writes a model the policy node and
``throw_policy.evaluate --algo sac_objects_distilled`` load. Labels use the sim's outcomes
(training, as every reward does); the policy reads only the measured state.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from throw_core.config import load_config
from throw_core.procedural import draw_hidden_physics
from throw_sim.env import ThrowEnv

from .agents import DEFAULT_OBJECTS, DEFAULT_RANDOMIZATION, default_model_dir, load_controller
from .oracle import lands
from .train import file_sha256

# Label scenes' seeds start here: far from evaluate's (object index x 100 000 + episode, under
# 10^7 for any set here) and from training's (SB3's seeded env stream).
LABEL_SEED_BASE = 50_000_000
SOURCE_ALGO = "sac_objects"


def _throw(env: ThrowEnv, seed: int, name: str, spec: dict, action) -> bool:
    """Whether ``action`` lands scene ``seed`` with object ``name`` having ``spec``. The pool
    entry is swapped in place, so that the seeded reset draws the same scene and randomisation
    as with the true object."""
    true = env.objects[name]
    env.objects[name] = spec
    try:
        return lands(env, seed, action)
    finally:
        env.objects[name] = true


def _score(env, seed, name, copies, action, need_first: bool = True) -> int:
    """How many copies ``action`` lands; with ``need_first``, 0 unless it lands the first (the
    true object: a cheap filter before the others are thrown)."""
    landed = 0
    for k, spec in enumerate(copies):
        hit = _throw(env, seed, name, spec, action)
        if k == 0 and need_first and not hit:
            return 0
        landed += hit
    return landed


def label_scene(env, controller, seed, rng, copies_n, local, random, std, rule="nearest"):
    """One scene's (state, policy action, label, policy's score, label's score, throws).

    ``rule`` nearest: the first candidate, nearest first, that lands every copy (else the best).
    elite: ``local`` candidates about the policy's (spread ``std``) each scored on every copy;
    the label is the policy's action moved to the mean of those that beat it, weighted by how
    many copies more they land -- a smoothed step up the landing rate, consistent between nearby
    scenes where a lucky single candidate is not (then the best candidate if that step is no
    better)."""
    obs, info = env.reset(seed=seed)
    name = info["episode"]["object_name"]
    spec = env.objects[name]
    first = np.asarray(controller.act(obs), dtype=float)
    copies = [spec] + [draw_hidden_physics(spec, rng) for _ in range(copies_n - 1)]
    first_score = _score(env, seed, name, copies, first, need_first=False)
    throws = copies_n
    best, best_score = first, first_score
    if first_score == copies_n:
        return obs, first, best, first_score, best_score, throws
    low, high = env.action_space.low, env.action_space.high
    if rule == "elite":
        tried = [
            np.clip(first + rng.normal(0.0, std, first.shape), low, high) for _ in range(local)
        ]
        scores = np.array([_score(env, seed, name, copies, a, need_first=False) for a in tried])
        throws += len(tried) * copies_n
        gain = np.maximum(0.0, scores - first_score)
        if gain.sum() > 0:
            step = first + (gain[:, None] * (np.asarray(tried) - first)).sum(0) / gain.sum()
            step_score = _score(env, seed, name, copies, step, need_first=False)
            throws += copies_n
            top = int(np.argmax(scores))
            best, best_score = (
                (step, step_score) if step_score >= scores[top] else (tried[top], scores[top])
            )
        return obs, first, best, first_score, best_score, throws
    # nearest first (rings of growing spread up to ``std``), so that the label is the
    # smallest change that lands
    spreads = np.linspace(std / local, std, local) if local else []
    tried = [np.clip(first + rng.normal(0.0, s, first.shape), low, high) for s in spreads]
    tried += [rng.uniform(low, high) for _ in range(random)]
    for action in tried:
        score = _score(env, seed, name, copies, action)
        throws += 1 if score == 0 else copies_n
        if score > best_score:
            best, best_score = action, score
        if best_score == copies_n:
            break
    return obs, first, best, first_score, best_score, throws


def source_env(
    task: int, cfg: dict, randomization: str | None = None, basket_motion: str = "straight"
) -> ThrowEnv:
    """The object-aware training env of SOURCE_ALGO (its objects, and its randomisation unless
    another profile is named; the Task 2 basket moving by ``basket_motion``): the scenes the
    labellers throw."""
    return ThrowEnv(
        task=task,
        objects=DEFAULT_OBJECTS[SOURCE_ALGO],
        cfg=cfg,
        randomization=randomization or DEFAULT_RANDOMIZATION[SOURCE_ALGO],
        object_aware=True,
        basket_motion=basket_motion,
    )


def load_rows(path: Path, keys) -> dict[str, list]:
    """A labeller's rows (one list per key), resumed from ``path`` (an .npz) when it exists."""
    if not path.is_file():
        return {k: [] for k in keys}
    saved = np.load(path)
    return {k: list(saved[k]) for k in keys}


def save_rows(path: Path, rows: dict[str, list]) -> None:
    """Write the rows to ``path`` whole or not at all (a partial file, then a rename): a killed
    run resumes from its last checkpoint."""
    partial = path.with_suffix(".partial")
    with partial.open("wb") as file:
        np.savez(file, **{k: np.asarray(v) for k, v in rows.items()})
    partial.replace(path)


def label(
    task: int,
    scenes: int,
    out: Path,
    model_dir: str | None = None,
    copies: int = 3,
    local: int = 24,
    random: int = 16,
    std: float = 0.3,
    checkpoint: int = 250,
    seed_base: int = LABEL_SEED_BASE,
    progress: bool = True,
    rule: str = "nearest",
) -> dict:
    """Label ``scenes`` training scenes of ``task`` into ``out``/labels.npz (resuming)."""
    cfg = load_config()
    env = source_env(task, cfg)
    controller = load_controller(SOURCE_ALGO, cfg, env.kernel, model_dir, task)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "labels.npz"
    rows = load_rows(path, ("obs", "first", "label", "first_score", "label_score", "throws"))
    done = len(rows["obs"])
    rng = np.random.default_rng([seed_base, task, done])  # a resumed run draws on
    bar = tqdm(
        total=scenes,
        initial=done,
        desc=f"label task {task}",
        disable=not progress,
        file=sys.stderr,
    )
    started = time.time()
    for i in range(done, scenes):
        found = label_scene(env, controller, seed_base + i, rng, copies, local, random, std, rule)
        for key, value in zip(rows, found):
            rows[key].append(value)
        bar.update()
        if (i + 1) % checkpoint == 0 or i + 1 == scenes:
            save_rows(path, rows)
    bar.close()
    env.close()
    first_score, label_score = np.asarray(rows["first_score"]), np.asarray(rows["label_score"])
    summary = {
        "task": task,
        "scenes": scenes,
        "copies": copies,
        "search": {"rule": rule, "local": local, "random": random, "std": std},
        "source_model": str(model_dir or default_model_dir(SOURCE_ALGO, task)),
        "policy_lands_all_copies": float(np.mean(first_score == copies)),
        "label_lands_all_copies": float(np.mean(label_score == copies)),
        "relabelled": int(np.sum(label_score > first_score)),
        "throws": int(np.sum(rows["throws"])),
        "wall_time_s_this_run": round(time.time() - started, 1),
    }
    (out / "labels.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def fit(
    task: int,
    data: list[Path],
    out: Path,
    model_dir: str | None = None,
    epochs: int = 60,
    learning_rate: float = 1e-4,
    batch_size: int = 256,
    seed: int = 0,
) -> dict:
    """Regress ``sac_objects``' actor (deterministic action) on the labels; write the model."""
    from stable_baselines3 import SAC

    source = Path(model_dir) if model_dir else default_model_dir(SOURCE_ALGO, task)
    model = SAC.load(source / "model.zip", device="cpu")
    sets = [np.load(Path(d) / "labels.npz") for d in data]
    obs = torch.as_tensor(np.concatenate([s["obs"] for s in sets]), dtype=torch.float32)
    # tanh never reaches the box's edges, where uniform draws are clipped to
    target = torch.as_tensor(
        np.clip(np.concatenate([s["label"] for s in sets]), -0.995, 0.995), dtype=torch.float32
    )
    relabelled = np.concatenate([s["label_score"] > s["first_score"] for s in sets])
    torch.manual_seed(seed)
    actor = model.actor
    actor.set_training_mode(True)
    optimiser = torch.optim.Adam(actor.parameters(), lr=learning_rate)
    losses = []
    for _ in tqdm(range(epochs), desc=f"fit task {task}", file=sys.stderr):
        order = torch.randperm(len(obs))
        total = 0.0
        for start in range(0, len(obs), batch_size):
            batch = order[start : start + batch_size]
            loss = torch.nn.functional.mse_loss(
                actor(obs[batch], deterministic=True), target[batch]
            )
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            total += loss.item() * len(batch)
        losses.append(total / len(obs))
    actor.set_training_mode(False)
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / "model.zip")
    card = json.loads((source / "card.json").read_text())
    card.pop("evaluation", None)
    card.update(
        {
            "algorithm": "sac_objects_distilled",
            "distilled_from": str(source.name),
            "label_sets": [str(d) for d in data],
            "labelled_scenes": int(len(obs)),
            "relabelled_scenes": int(relabelled.sum()),
            "fit": {
                "epochs": epochs,
                "learning_rate": learning_rate,
                "batch_size": batch_size,
                "seed": seed,
                "final_mse": round(losses[-1], 6),
            },
        }
    )
    card["model_sha256"] = file_sha256(out / "model.zip")
    (out / "card.json").write_text(json.dumps(card, indent=2) + "\n")
    return card


def main(argv=None) -> int:
    """Command line: ``label`` or ``fit`` (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    lab = sub.add_parser("label", help="search training scenes for better throws")
    lab.add_argument("--task", type=int, required=True, choices=(1, 2, 3))
    lab.add_argument("--scenes", type=int, required=True)
    lab.add_argument("--out", type=Path, required=True)
    lab.add_argument("--from", dest="model_dir", help="the model to improve (default: shipped)")
    lab.add_argument("--copies", type=int, default=3)
    lab.add_argument("--local", type=int, default=24)
    lab.add_argument("--random", type=int, default=16)
    lab.add_argument("--std", type=float, default=0.3, help="the widest ring about the policy's")
    lab.add_argument("--seed-base", type=int, default=LABEL_SEED_BASE)
    lab.add_argument("--rule", choices=("nearest", "elite"), default="nearest")
    fit_cmd = sub.add_parser("fit", help="regress the actor on the labels")
    fit_cmd.add_argument("--task", type=int, required=True, choices=(1, 2, 3))
    fit_cmd.add_argument("--data", type=Path, nargs="+", required=True)
    fit_cmd.add_argument("--out", type=Path, required=True)
    fit_cmd.add_argument("--from", dest="model_dir")
    fit_cmd.add_argument("--epochs", type=int, default=60)
    fit_cmd.add_argument("--learning-rate", type=float, default=1e-4)
    args = parser.parse_args(argv)
    if args.command == "label":
        if args.scenes < 1 or args.copies < 1:
            parser.error("--scenes and --copies must be positive")
        result = label(
            args.task,
            args.scenes,
            args.out,
            args.model_dir,
            args.copies,
            args.local,
            args.random,
            args.std,
            seed_base=args.seed_base,
            rule=args.rule,
        )
    else:
        result = fit(
            args.task, args.data, args.out, args.model_dir, args.epochs, args.learning_rate
        )
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
