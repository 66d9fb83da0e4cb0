"""Decision-time action selection for the object-aware SAC: the actor proposes, a critic picks.

    python -m throw_policy.select label --task 1 --scenes 4000 --out DIR [--actions 6]
    python -m throw_policy.select fit --data DIR [DIR ...] --out MODEL_DIR
    python -m throw_policy.evaluate --algo sac_objects_select --task 1 --objects unseen

At the decision the controller (``SelectController``) draws a fixed set of candidate actions
about ``sac_objects``' actor -- its mean, samples of its own Gaussian, and offsets of the mean
at a few spreads (``CandidateSet``: the same draws every decision, so that a seed gives the same
throw) -- scores each with a critic in one batched forward pass and throws the best. It reads
only the object-aware state (what the robot measures); nothing about the object's friction,
restitution or rolling resistance: a critic trained over the procedural distribution with
those drawn per object already averages over them.

Two critics can score:
- ``sac``: the trained SAC's own twin critics (min Q1, Q2; Q of a one-step episode is the
  expected reward);
- a landing critic (``LandingCritic``, a small MLP giving the probability that the throw lands)
  fitted by ``fit`` on throws that ``label`` makes: training scenes (the ``sac_objects``
  pool and randomisation, seeds from 70 000 000, apart from evaluate's and distill's), each thrown
  with the actor's mean and ``--actions`` - 1 candidates drawn from the same family the selector
  scores, labelled by the sim's outcome (training data, as every reward is). A classifier of the
  exact candidate distribution the selector will rank, not a regression onto single lucky
  throws (what sank the distillation, results/distill).

The model folder (``models/sac_objects_select_task<N>``) holds ``landing.pt`` (the critic's
weights and input scaling), ``card.json`` (which actor it proposes with: ``actor``, a
``sac_objects`` model folder name; the candidate set; the margin) and nothing of the actor.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from throw_core.config import load_config
from throw_core.state import OBJECT_AWARE_STATE_SIZE

ACTION_SIZE = 4
SOURCE_ALGO = "sac_objects"
# Label scenes' seeds start here: far from evaluate's (< 10^7), distill's (5 x 10^7) and SB3's.
LABEL_SEED_BASE = 70_000_000
# The candidate family: offsets of the actor's mean at these spreads (normalised actions), and
# samples of the actor's own squashed Gaussian.
SPREADS = (0.05, 0.1, 0.2, 0.3)


class CandidateSet:
    """Fixed draws that turn an actor's (mean, log std) into candidate actions: the mean first,
    then ``samples`` draws of the actor's squashed Gaussian, then ``per_spread`` offsets of the
    mean at each of ``spreads`` (clipped to the action box). Drawn once from ``seed``."""

    def __init__(self, samples: int = 64, per_spread: int = 48, spreads=SPREADS, seed: int = 0):
        if samples < 0 or per_spread < 0:
            raise ValueError("candidate counts must not be negative")
        rng = np.random.default_rng(seed)
        self.samples, self.per_spread, self.spreads = int(samples), int(per_spread), tuple(spreads)
        self.eps = torch.as_tensor(rng.normal(size=(samples, ACTION_SIZE)), dtype=torch.float32)
        offsets = [rng.normal(0.0, s, (per_spread, ACTION_SIZE)) for s in self.spreads]
        self.offsets = torch.as_tensor(
            np.concatenate(offsets) if offsets else np.zeros((0, ACTION_SIZE)),
            dtype=torch.float32,
        )

    def __len__(self) -> int:
        return 1 + self.samples + len(self.offsets)

    def describe(self) -> dict:
        """The set's settings, for a card."""
        return {"samples": self.samples, "per_spread": self.per_spread, "spreads": self.spreads}

    def actions(self, mu: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
        """Candidates (len(self), 4) for one state's pre-squash mean and log std (each (1, 4))."""
        mean = torch.tanh(mu)
        parts = [mean]
        if self.samples:
            parts.append(torch.tanh(mu + log_std.exp() * self.eps))
        if len(self.offsets):
            parts.append(torch.clamp(mean + self.offsets, -1.0, 1.0))
        return torch.cat(parts)


def draw_candidates(mu: np.ndarray, log_std: np.ndarray, count: int, rng) -> np.ndarray:
    """``count`` random members of the candidate family for labelling: each an actor sample or
    an offset of the mean at one of ``SPREADS``, chosen evenly."""
    out = np.empty((count, ACTION_SIZE))
    kinds = rng.integers(0, 1 + len(SPREADS), count)
    for i, kind in enumerate(kinds):
        if kind == 0:
            out[i] = np.tanh(mu + np.exp(log_std) * rng.normal(size=ACTION_SIZE))
        else:
            spread = SPREADS[kind - 1]
            out[i] = np.clip(np.tanh(mu) + rng.normal(0.0, spread, ACTION_SIZE), -1.0, 1.0)
    return out


class LandingCritic(torch.nn.Module):
    """P(the throw lands | state, action): an MLP on the scaled state and the action."""

    def __init__(self, obs_mean, obs_std, hidden=(256, 256)):
        super().__init__()
        self.register_buffer("obs_mean", torch.as_tensor(obs_mean, dtype=torch.float32))
        self.register_buffer("obs_std", torch.as_tensor(obs_std, dtype=torch.float32))
        layers, width = [], OBJECT_AWARE_STATE_SIZE + ACTION_SIZE
        for h in hidden:
            layers += [torch.nn.Linear(width, h), torch.nn.ReLU()]
            width = h
        layers.append(torch.nn.Linear(width, 1))
        self.net = torch.nn.Sequential(*layers)
        self.hidden = tuple(hidden)

    def logits(self, obs: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """Landing logits (n,) for states (n, 24) and actions (n, 4)."""
        x = torch.cat([(obs - self.obs_mean) / self.obs_std, actions], dim=-1)
        return self.net(x).squeeze(-1)

    def forward(self, obs, actions):
        """Landing probabilities (n,)."""
        return torch.sigmoid(self.logits(obs, actions))

    def save(self, path: Path):
        """Weights, scaling and widths in one torch file."""
        torch.save({"hidden": self.hidden, "state_dict": self.state_dict()}, path)

    @classmethod
    def load(cls, path: Path) -> LandingCritic:
        """A critic saved by ``save``."""
        saved = torch.load(path, map_location="cpu", weights_only=True)
        sd = saved["state_dict"]
        critic = cls(sd["obs_mean"], sd["obs_std"], tuple(saved["hidden"]))
        critic.load_state_dict(sd)
        critic.eval()
        return critic


def select(scores: torch.Tensor, margin: float = 0.0) -> int:
    """The index of the best candidate; the first (the actor's mean) unless another scores more
    than ``margin`` above it. Raises ValueError on an empty or non-finite score vector."""
    scores = torch.as_tensor(scores).reshape(-1)
    if len(scores) == 0 or not bool(torch.all(torch.isfinite(scores))):
        raise ValueError("select: needs one or more finite scores")
    best = int(torch.argmax(scores))
    return best if float(scores[best]) > float(scores[0]) + margin else 0


# --- labelling ------------------------------------------------------------------------------
def label(
    task: int,
    scenes: int,
    out: Path,
    actions: int = 6,
    model_dir: str | None = None,
    seed_base: int = LABEL_SEED_BASE,
    checkpoint: int = 200,
    progress: bool = True,
) -> dict:
    """Throw ``scenes`` training scenes, each with the actor's mean and ``actions`` - 1 drawn
    candidates; write (state, action, landed, reward, scene) to ``out``/throws.npz (resuming)."""
    from tqdm import tqdm

    from throw_sim.env import ThrowEnv

    from .agents import DEFAULT_OBJECTS, DEFAULT_RANDOMIZATION, load_controller

    cfg = load_config()
    env = ThrowEnv(
        task=task,
        objects=DEFAULT_OBJECTS[SOURCE_ALGO],
        cfg=cfg,
        randomization=DEFAULT_RANDOMIZATION[SOURCE_ALGO],
        object_aware=True,
    )
    actor = load_controller(SOURCE_ALGO, cfg, env.kernel, model_dir, task).model.policy.actor
    out.mkdir(parents=True, exist_ok=True)
    path = out / "throws.npz"
    keys = ("obs", "action", "landed", "reward", "scene")
    rows = {k: [] for k in keys}
    if path.is_file():
        saved = np.load(path)
        rows = {k: list(saved[k]) for k in keys}
    done = len(set(rows["scene"]))
    rng = np.random.default_rng([seed_base, task, done])  # a resumed run draws on
    bar = tqdm(total=scenes, initial=done, desc=f"label task {task}", disable=not progress)
    started = time.time()
    for i in range(done, scenes):
        seed = seed_base + i
        obs, _ = env.reset(seed=seed)
        with torch.no_grad():
            mu, log_std, _ = actor.get_action_dist_params(torch.as_tensor(obs)[None])
        mu, log_std = mu.numpy()[0], log_std.numpy()[0]
        tried = np.concatenate([np.tanh(mu)[None], draw_candidates(mu, log_std, actions - 1, rng)])
        for k, action in enumerate(tried):
            if k:
                env.reset(seed=seed)
            _, reward, _, _, info = env.step(action.astype(np.float32))
            rows["obs"].append(obs)
            rows["action"].append(action.astype(np.float32))
            rows["landed"].append(info["outcome"]["category"] == "success")
            rows["reward"].append(reward)
            rows["scene"].append(i)
        bar.update()
        if (i + 1) % checkpoint == 0 or i + 1 == scenes:  # whole or not at all: a kill resumes
            partial = path.with_suffix(".partial")
            with partial.open("wb") as file:
                np.savez(file, **{k: np.asarray(v) for k, v in rows.items()})
            partial.replace(path)
    bar.close()
    env.close()
    landed, scene = np.asarray(rows["landed"]), np.asarray(rows["scene"])
    first = np.r_[True, scene[1:] != scene[:-1]]
    summary = {
        "task": task,
        "scenes": scenes,
        "actions_per_scene": actions,
        "seed_base": seed_base,
        "objects": DEFAULT_OBJECTS[SOURCE_ALGO],
        "randomization": DEFAULT_RANDOMIZATION[SOURCE_ALGO],
        "throws": int(len(landed)),
        "mean_action_lands": float(landed[first].mean()),
        "candidates_land": float(landed[~first].mean()) if (~first).any() else None,
        "wall_time_s_this_run": round(time.time() - started, 1),
    }
    (out / "throws.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


# --- fitting --------------------------------------------------------------------------------
def fit(
    data: list[Path],
    out: Path,
    actor: str,
    epochs: int = 40,
    learning_rate: float = 1e-3,
    batch_size: int = 512,
    hidden=(256, 256),
    weight_decay: float = 1e-5,
    validation: float = 0.1,
    seed: int = 0,
    margin: float = 0.0,
    candidates: CandidateSet | None = None,
) -> dict:
    """Fit a LandingCritic (binary cross-entropy) on ``label``'s throws, a ``validation`` share
    of the scenes held out; keep the epoch of the lowest held-out loss; write ``landing.pt`` and
    ``card.json`` to ``out``."""
    from .train import file_sha256

    sets = [np.load(Path(d) / "throws.npz") for d in data]
    obs = np.concatenate([s["obs"] for s in sets]).astype(np.float32)
    act = np.concatenate([s["action"] for s in sets]).astype(np.float32)
    landed = np.concatenate([s["landed"] for s in sets]).astype(np.float32)
    # scenes of different sets are different scenes
    scene = np.concatenate([s["scene"] + (k << 32) for k, s in enumerate(sets)])
    rng = np.random.default_rng(seed)
    scenes = np.unique(scene)
    held = np.isin(scene, rng.choice(scenes, int(round(validation * len(scenes))), False))
    torch.manual_seed(seed)
    std = obs[~held].std(0)
    critic = LandingCritic(obs[~held].mean(0), np.where(std > 1e-6, std, 1.0), hidden)
    tensors = [torch.as_tensor(a) for a in (obs, act, landed)]
    train = [t[torch.as_tensor(~held)] for t in tensors]
    val = [t[torch.as_tensor(held)] for t in tensors]
    optimiser = torch.optim.Adam(critic.parameters(), lr=learning_rate, weight_decay=weight_decay)
    bce = torch.nn.functional.binary_cross_entropy_with_logits
    best, best_state, history = float("inf"), None, []
    for epoch in range(epochs):
        critic.train()
        order = torch.randperm(len(train[0]))
        for start in range(0, len(order), batch_size):
            b = order[start : start + batch_size]
            loss = bce(critic.logits(train[0][b], train[1][b]), train[2][b])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        critic.eval()
        with torch.no_grad():
            val_loss = float(bce(critic.logits(val[0], val[1]), val[2])) if len(val[0]) else 0.0
        history.append(round(val_loss, 5))
        if val_loss < best:
            best, best_epoch = val_loss, epoch
            best_state = {k: v.clone() for k, v in critic.state_dict().items()}
    critic.load_state_dict(best_state)
    critic.eval()
    with torch.no_grad():
        p = critic(val[0], val[1]).numpy() if len(val[0]) else np.zeros(0)
    y = val[2].numpy()
    out.mkdir(parents=True, exist_ok=True)
    critic.save(out / "landing.pt")
    candidates = candidates or CandidateSet()
    card = {
        "algorithm": "sac_objects_select",
        "critic": "landing",
        "critic_file": "landing.pt",
        "critic_sha256": file_sha256(out / "landing.pt"),
        # evaluate writes the model's hash into its results: here the critic's
        "model_sha256": file_sha256(out / "landing.pt"),
        "actor": actor,
        "candidates": candidates.describe() | {"seed": 0},
        "margin": margin,
        "data": [str(d) for d in data],
        "throws": int(len(landed)),
        "scenes": int(len(scenes)),
        "landed_share": round(float(landed.mean()), 4),
        "fit": {
            "epochs": epochs,
            "best_epoch": best_epoch,
            "learning_rate": learning_rate,
            "batch_size": batch_size,
            "hidden": list(hidden),
            "weight_decay": weight_decay,
            "validation_share": validation,
            "seed": seed,
            "validation_bce": round(best, 5),
            "validation_bce_per_epoch": history,
            "validation_accuracy": round(float(np.mean((p > 0.5) == (y > 0.5))), 4),
            "validation_brier": round(float(np.mean((p - y) ** 2)), 5),
        },
    }
    (out / "card.json").write_text(json.dumps(card, indent=2) + "\n")
    return card


def main(argv=None) -> int:
    """Command line: ``label`` or ``fit`` (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    lab = sub.add_parser("label", help="throw training scenes with candidate actions")
    lab.add_argument("--task", type=int, required=True, choices=(1, 2, 3))
    lab.add_argument("--scenes", type=int, required=True)
    lab.add_argument("--out", type=Path, required=True)
    lab.add_argument("--actions", type=int, default=6, help="throws per scene (mean first)")
    lab.add_argument("--from", dest="model_dir", help="the actor (default: shipped sac_objects)")
    lab.add_argument("--seed-base", type=int, default=LABEL_SEED_BASE)
    fit_cmd = sub.add_parser("fit", help="fit a landing critic on labelled throws")
    fit_cmd.add_argument("--data", type=Path, nargs="+", required=True)
    fit_cmd.add_argument("--out", type=Path, required=True)
    fit_cmd.add_argument(
        "--actor", required=True, help="the sac_objects model folder it proposes with"
    )
    fit_cmd.add_argument("--epochs", type=int, default=40)
    fit_cmd.add_argument("--learning-rate", type=float, default=1e-3)
    fit_cmd.add_argument("--hidden", type=int, nargs="+", default=[256, 256])
    fit_cmd.add_argument("--margin", type=float, default=0.0)
    fit_cmd.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    if args.command == "fit":
        result = fit(
            args.data,
            args.out,
            args.actor,
            args.epochs,
            args.learning_rate,
            hidden=tuple(args.hidden),
            seed=args.seed,
            margin=args.margin,
        )
        result.pop("fit")
    elif args.command == "label":
        if args.scenes < 1 or args.actions < 1:
            parser.error("--scenes and --actions must be positive")
        result = label(
            args.task, args.scenes, args.out, args.actions, args.model_dir, args.seed_base
        )
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
