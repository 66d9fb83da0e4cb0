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
weights and input scaling), ``card.json`` (which actor it proposes with: ``actor``, a model
folder name, of ``actor_algo``: ``sac_objects`` unless named, or a SAC of the paper's 19-D
state, which proposes from the object-aware state's first 19 entries (``label --actor-algo``,
``fit --actor-algo``); the candidate set; the margin) and nothing of the actor.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch

from throw_core.ballistic import BallisticRelease
from throw_core.config import load_config
from throw_core.state import OBJECT_AWARE_STATE_SIZE, OBJECT_FEATURE_NAMES, STATE_SIZE

ACTION_SIZE = 4
SOURCE_ALGO = "sac_objects"
# Label scenes' seeds start here: far from evaluate's (< 10^7), distill's (5 x 10^7) and SB3's.
LABEL_SEED_BASE = 70_000_000
# The candidate family: offsets of the actor's mean at these spreads (normalised actions), and
# samples of the actor's own squashed Gaussian.
SPREADS = (0.05, 0.1, 0.2, 0.3)
# Uniform candidates are scored (and labelled) only if the kernel's ballistic landing lies this
# near the basket: no labelled throw landed from farther than 0.2 m (0.4 % from 0.15-0.2 m).
UNIFORM_REACH = 0.2


class CandidateSet:
    """Fixed draws that turn an actor's (mean, log std) into candidate actions: the mean first,
    then ``samples`` draws of the actor's squashed Gaussian, then ``per_spread`` offsets of the
    mean at each of ``spreads`` (clipped to the action box), then ``uniform`` draws over the
    whole action box: throws of other styles than the actor's (flatter, slower, ...), of which
    only those the kernel lands within ``reach`` of the basket are scored (``near``). Drawn once
    from ``seed``; the uniform draws last, so that a set without them is as before."""

    def __init__(
        self,
        samples: int = 64,
        per_spread: int = 48,
        spreads=SPREADS,
        seed: int = 0,
        uniform: int = 0,
        reach: float = UNIFORM_REACH,
    ):
        if samples < 0 or per_spread < 0 or uniform < 0:
            raise ValueError("candidate counts must not be negative")
        if not reach > 0.0:
            raise ValueError(f"reach must be a positive distance (m), not {reach!r}")
        rng = np.random.default_rng(seed)
        self.samples, self.per_spread, self.spreads = int(samples), int(per_spread), tuple(spreads)
        self.eps = torch.as_tensor(rng.normal(size=(samples, ACTION_SIZE)), dtype=torch.float32)
        offsets = [rng.normal(0.0, s, (per_spread, ACTION_SIZE)) for s in self.spreads]
        self.offsets = torch.as_tensor(
            np.concatenate(offsets) if offsets else np.zeros((0, ACTION_SIZE)),
            dtype=torch.float32,
        )
        self.uniform = torch.as_tensor(
            rng.uniform(-1.0, 1.0, (int(uniform), ACTION_SIZE)), dtype=torch.float32
        )
        self.reach = float(reach)

    def __len__(self) -> int:
        return 1 + self.samples + len(self.offsets) + len(self.uniform)

    def describe(self) -> dict:
        """The set's settings, for a card."""
        spec = {"samples": self.samples, "per_spread": self.per_spread, "spreads": self.spreads}
        if len(self.uniform):
            spec |= {"uniform": len(self.uniform), "reach": self.reach}
        return spec

    def actions(self, mu: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
        """Candidates (len(self), 4) for one state's pre-squash mean and log std (each (1, 4))."""
        mean = torch.tanh(mu)
        parts = [mean]
        if self.samples:
            parts.append(torch.tanh(mu + log_std.exp() * self.eps))
        if len(self.offsets):
            parts.append(torch.clamp(mean + self.offsets, -1.0, 1.0))
        parts.append(self.uniform)
        return torch.cat(parts)

    def near(self, featurizer: ThrowFeatures, obs, actions: torch.Tensor) -> torch.Tensor:
        """Which of ``actions`` (from ``actions``) to score: every one about the actor, and the
        uniform draws whose ballistic landing lies within ``reach`` of the basket (the rest
        cannot land, and a critic never saw them)."""
        keep = torch.ones(len(actions), dtype=torch.bool)
        if len(self.uniform):
            tail = actions[-len(self.uniform) :]
            keep[-len(self.uniform) :] = torch.as_tensor(
                within_reach(featurizer, obs, tail.numpy(), self.reach)
            )
        return keep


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


def within_reach(featurizer, obs, actions: np.ndarray, reach: float) -> np.ndarray:
    """Whether each action's ballistic landing (ThrowFeatures' along and lateral errors) lies
    within ``reach`` (m) of the basket."""
    x = featurizer.features(obs, np.asarray(actions, dtype=float))
    return np.hypot(x[:, 0], x[:, 1]) <= reach


def draw_uniform(featurizer, obs, count: int, reach: float, rng) -> np.ndarray:
    """Up to ``count`` uniform draws over the action box that land within ``reach`` (labelling
    the selector's uniform candidates: the same kind it scores)."""
    pool = rng.uniform(-1.0, 1.0, (max(16 * count, 64), ACTION_SIZE))
    near = pool[within_reach(featurizer, obs, pool, reach)]
    return near[:count]


class ThrowFeatures:
    """What a candidate throw does, computed from the state and the action with the kernel alone
    (no sim): the release the arm gives the object (the quintic at t_r plus the gripper's open
    latency, the hand's velocity there), its ballistic arc down to the analytic baseline's target
    height, and so: the landing's error from the basket (along and across the throw), the speed
    it comes in with (horizontal, vertical), the flight time, the release height, and the arc's
    clearance over the obstacle (its top; 1 m when there is none), the landing's error and the
    throw's heading in the base frame (the basket stands square to it) and the basket's distance.
    With the object features
    these are the landing critic's inputs (``features``): the scene falls out of them, so that a
    critic learns how far a landing may be off for a ball coming in that fast, which holds in
    every scene, and not where the basket was."""

    NAMES = (
        "along_error",
        "lateral_error",
        "speed_h",
        "speed_down",
        "flight_time",
        "release_height",
        "obstacle_clearance",
        "obstacle_lateral",
        "error_x",
        "error_y",
        "heading_x",
        "heading_y",
        "goal_distance",
    )
    SIZE = len(NAMES) + len(OBJECT_FEATURE_NAMES)

    def __init__(self, kernel, cfg: dict):
        self.kernel = kernel
        self.ballistic = BallisticRelease(kernel, cfg)  # the release and the flight (throw_core)
        self.gravity = self.ballistic.gravity
        self.obstacle_half_height = float(cfg["scene"]["obstacle"]["size"][2]) / 2

    def _pan(self, goal, velocity, t_r):
        k = self.kernel
        lead = t_r + k.nominal_flight_time(math.hypot(goal[0], goal[1]))
        x, y = goal[0] + velocity[0] * lead, goal[1] + velocity[1] * lead
        r = np.maximum(np.hypot(x, y), abs(k.plane_offset) + 1e-3)
        heading = np.arctan2(y, x) - np.arcsin(k.plane_offset / r)
        offset = heading - k.forward_azimuth_at_zero_pan - k.forward_pan
        return k.forward_pan + np.arctan2(np.sin(offset), np.cos(offset))

    def release(self, obs: np.ndarray, actions: np.ndarray):
        """Release positions and velocities (n, 3 each) and release times (n,) of ``actions``."""
        k = self.kernel
        a = np.clip(np.asarray(actions, dtype=float).reshape(-1, ACTION_SIZE), -1.0, 1.0)

        def lerp(u, bounds):
            return bounds[0] + (u + 1.0) * 0.5 * (bounds[1] - bounds[0])

        j_i, j_f = lerp(a[:, 0], k.j_i_range), lerp(a[:, 1], k.j_f_range)
        tau = np.maximum(lerp(a[:, 2], k.tau_range), k.min_tau(j_i, j_f))
        t_r = lerp(a[:, 3], k.release_fraction_range) * tau
        return self.ballistic.release(j_i, j_f, tau, t_r, self._pan(obs[5:7], obs[8:10], t_r))

    def features(self, obs, actions) -> np.ndarray:
        """The critic's inputs (n, SIZE) for one 24-D state and candidate actions (n, 4)."""
        obs = np.asarray(obs, dtype=float).reshape(-1)
        pos, vel, t = self.release(obs, actions)
        g = self.gravity
        land, flight = self.ballistic.flight(pos, vel)
        basket = obs[5:7] + obs[8:10] * (t + flight)[:, None]
        speed_h = np.linalg.norm(vel[:, :2], axis=1)
        ahead = vel[:, :2] / np.maximum(speed_h, 1e-6)[:, None]
        err = land - basket
        along = (err * ahead).sum(1)
        lateral = ahead[:, 0] * err[:, 1] - ahead[:, 1] * err[:, 0]
        speed_down = g * flight - vel[:, 2]
        clearance, off = np.ones(len(t)), np.ones(len(t))
        if np.any(obs[2:5] != 0.0):
            rel = obs[2:4] - pos[:, :2]
            reach = (rel * ahead).sum(1) / np.maximum(speed_h, 1e-6)
            height = pos[:, 2] + vel[:, 2] * reach - 0.5 * g * reach**2
            clearance = height - (obs[4] + self.obstacle_half_height)
            off = ahead[:, 0] * rel[:, 1] - ahead[:, 1] * rel[:, 0]
        # the basket stands square to the base frame: where in it and from where it comes in
        # decide which wall or corner a rolling object meets
        physics = np.stack(
            [along, lateral, speed_h, speed_down, flight, pos[:, 2], clearance, off]
            + [err[:, 0], err[:, 1], ahead[:, 0], ahead[:, 1]]
            + [np.full(len(t), math.hypot(obs[5], obs[6]))],
            1,
        )
        return np.concatenate([physics, np.tile(obs[STATE_SIZE:], (len(t), 1))], 1)


INPUTS = ("state_action", "throw")  # the landing critic's input: raw (24 + 4) or ThrowFeatures


class LandingCritic(torch.nn.Module):
    """P(the throw lands | state, action): an MLP on scaled inputs, either the state and the
    action (``state_action``) or what the throw does (``throw``: ``ThrowFeatures``, which needs
    ``featurizer`` set, as ``load_featurizer`` does)."""

    def __init__(self, in_mean, in_std, hidden=(256, 256), inputs: str = "state_action"):
        super().__init__()
        if inputs not in INPUTS:
            raise ValueError(f"inputs must be one of {INPUTS}, not {inputs!r}")
        self.inputs = inputs
        size = OBJECT_AWARE_STATE_SIZE + ACTION_SIZE if inputs == "state_action" else None
        size = size or ThrowFeatures.SIZE
        self.register_buffer("in_mean", torch.as_tensor(in_mean, dtype=torch.float32))
        self.register_buffer("in_std", torch.as_tensor(in_std, dtype=torch.float32))
        if self.in_mean.shape != (size,) or self.in_std.shape != (size,):
            raise ValueError(f"input scaling must have {size} entries for {inputs}")
        layers, width = [], size
        for h in hidden:
            layers += [torch.nn.Linear(width, h), torch.nn.ReLU()]
            width = h
        layers.append(torch.nn.Linear(width, 1))
        self.net = torch.nn.Sequential(*layers)
        self.hidden = tuple(hidden)
        self.featurizer: ThrowFeatures | None = None

    def load_featurizer(self, kernel, cfg: dict):
        """Set the ThrowFeatures a ``throw`` critic computes its inputs with."""
        self.featurizer = ThrowFeatures(kernel, cfg)

    def encode(self, obs: np.ndarray, actions: torch.Tensor) -> torch.Tensor:
        """The unscaled inputs (n, size) for one state (24,) and candidates (n, 4)."""
        if self.inputs == "state_action":
            o = torch.as_tensor(np.asarray(obs, dtype=np.float32)).reshape(1, -1)
            return torch.cat([o.expand(len(actions), -1), torch.as_tensor(actions)], -1)
        if self.featurizer is None:
            raise RuntimeError("a throw-feature critic needs load_featurizer(kernel, cfg) first")
        x = self.featurizer.features(obs, np.asarray(actions, dtype=float))
        return torch.as_tensor(x, dtype=torch.float32)

    def logits(self, x: torch.Tensor) -> torch.Tensor:
        """Landing logits (n,) for unscaled inputs (n, size)."""
        return self.net((x - self.in_mean) / self.in_std).squeeze(-1)

    def forward(self, obs, actions):
        """Landing probabilities (n,) of candidates (n, 4) in one state (24,)."""
        return torch.sigmoid(self.logits(self.encode(obs, actions)))

    def save(self, path: Path):
        """Weights, scaling, widths and input kind in one torch file."""
        torch.save(
            {"hidden": self.hidden, "inputs": self.inputs, "state_dict": self.state_dict()}, path
        )

    @classmethod
    def load(cls, path: Path) -> LandingCritic:
        """A critic saved by ``save``."""
        saved = torch.load(path, map_location="cpu", weights_only=True)
        sd = saved["state_dict"]
        critic = cls(sd["in_mean"], sd["in_std"], tuple(saved["hidden"]), saved["inputs"])
        critic.load_state_dict(sd)
        critic.eval()
        return critic


def proposal(model, obs) -> tuple[torch.Tensor, torch.Tensor]:
    """The actor's Gaussian (mean, log std; each (1, 4), before the tanh) for an object-aware
    state: an actor of the paper's 19-D state (sac, sac_motion) reads the state's first entries,
    which are that state. No gradient."""
    size = model.observation_space.shape[0]
    with torch.no_grad():
        o = torch.as_tensor(np.asarray(obs, dtype=np.float32).reshape(-1)[:size])[None]
        mu, log_std, _ = model.policy.actor.get_action_dist_params(o)
    return mu, log_std


def select(scores: torch.Tensor, margin: float = 0.0) -> int:
    """The index of the best candidate; the first (the actor's mean) unless another scores more
    than ``margin`` above it. Raises ValueError on an empty or non-finite score vector."""
    scores = torch.as_tensor(scores).reshape(-1)
    if len(scores) == 0 or not bool(torch.all(torch.isfinite(scores))):
        raise ValueError("select: needs one or more finite scores")
    best = int(torch.argmax(scores))
    return best if float(scores[best]) > float(scores[0]) + margin else 0


# --- labelling ------------------------------------------------------------------------------
def hard_object(obs) -> bool:
    """Whether the measured object is one the policy misses most: round (its box's three sides
    within 1.5 cm: a ball) or light (under 100 g held)."""
    f = np.asarray(obs, dtype=float)[STATE_SIZE:]
    ball = abs(f[0] - f[2]) < 0.015 and abs(f[1] - f[2]) < 0.015
    return bool(ball or f[4] < 0.1)


def label(
    task: int,
    scenes: int,
    out: Path,
    actions: int = 6,
    model_dir: str | None = None,
    seed_base: int = LABEL_SEED_BASE,
    checkpoint: int = 200,
    progress: bool = True,
    randomization: str | None = None,
    others_kept: float = 1.0,
    actor_algo: str = SOURCE_ALGO,
    basket_motion: str = "straight",
    uniform: int = 0,
    reach: float = UNIFORM_REACH,
) -> dict:
    """Throw ``scenes`` training scenes, each with the actor's mean and ``actions`` - 1 drawn
    candidates, and ``uniform`` draws over the action box landing within ``reach`` of the
    basket (``draw_uniform``: the selector's uniform candidates); write (state, action, landed,
    reward, scene) to ``out``/throws.npz (resuming).
    ``actor_algo``: whose actor proposes (agents.SELECT_ACTORS; a 19-D one reads the state's
    first entries); ``basket_motion``: how the Task 2 basket moves (straight, back_and_forth,
    hand, mixed). ``randomization``: the env's profile (default: sac_objects' training one).
    ``others_kept``: the share of scenes kept whose measured object is none of the hard ones
    (``hard_object``: round or light); below 1 the hard ones are thrown more often. The
    choice reads only the measured features, so that what lands given the state is not
    biased, only which states."""
    from tqdm import tqdm

    from .agents import DEFAULT_OBJECTS, DEFAULT_RANDOMIZATION, check_select_actor, load_controller
    from .distill import load_rows, save_rows, source_env

    check_select_actor(actor_algo)
    cfg = load_config()
    env = source_env(task, cfg, randomization, basket_motion)
    model = load_controller(actor_algo, cfg, env.kernel, model_dir, task).model
    featurizer = ThrowFeatures(env.kernel, cfg)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "throws.npz"
    rows = load_rows(path, ("obs", "action", "landed", "reward", "scene"))
    done = len(set(rows["scene"]))
    rng = np.random.default_rng([seed_base, task, done])  # a resumed run draws on
    bar = tqdm(total=scenes, initial=done, desc=f"label task {task}", disable=not progress)
    started = time.time()
    skipped = 0
    i = max(rows["scene"], default=-1) + 1
    while done < scenes:
        seed = seed_base + i
        obs, _ = env.reset(seed=seed)
        if others_kept < 1.0 and not hard_object(obs) and rng.random() >= others_kept:
            skipped += 1
            i += 1
            continue
        mu, log_std = (t.numpy()[0] for t in proposal(model, obs))
        tried = np.concatenate([np.tanh(mu)[None], draw_candidates(mu, log_std, actions - 1, rng)])
        if uniform:
            tried = np.concatenate([tried, draw_uniform(featurizer, obs, uniform, reach, rng)])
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
        i += 1
        done += 1
        if done % checkpoint == 0 or done == scenes:
            save_rows(path, rows)
    bar.close()
    env.close()
    landed, scene = np.asarray(rows["landed"]), np.asarray(rows["scene"])
    first = np.r_[True, scene[1:] != scene[:-1]]
    summary = {
        "task": task,
        "scenes": scenes,
        "actions_per_scene": actions,
        "seed_base": seed_base,
        "actor_algo": actor_algo,
        "basket_motion": basket_motion,
        "objects": DEFAULT_OBJECTS[SOURCE_ALGO],
        "randomization": randomization or DEFAULT_RANDOMIZATION[SOURCE_ALGO],
        "others_kept": others_kept,
        "uniform_per_scene": uniform,
        "reach": reach,
        "skipped_this_run": skipped,
        "throws": int(len(landed)),
        "mean_action_lands": float(landed[first].mean()),
        "candidates_land": float(landed[~first].mean()) if (~first).any() else None,
        "wall_time_s_this_run": round(time.time() - started, 1),
    }
    (out / "throws.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


# --- fitting --------------------------------------------------------------------------------
def held_out(scene: np.ndarray, validation: float, seed: int) -> np.ndarray:
    """Which throws (a mask over ``scene``, each throw's scene id) ``fit`` holds out: a
    ``validation`` share of the scenes, drawn with ``seed``. Whole scenes, so that no held-out
    scene has throws in the training data."""
    scenes = np.unique(scene)
    rng = np.random.default_rng(seed)
    return np.isin(scene, rng.choice(scenes, int(round(validation * len(scenes))), False))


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
    inputs: str = "state_action",
    featurizer: ThrowFeatures | None = None,
    actor_algo: str = SOURCE_ALGO,
) -> dict:
    """Fit a LandingCritic (binary cross-entropy) on ``label``'s throws, a ``validation`` share
    of the scenes held out; keep the epoch of the lowest held-out loss; write ``landing.pt`` and
    ``card.json`` to ``out``."""
    from .train import env_hash_for, file_sha256

    sets = [np.load(Path(d) / "throws.npz") for d in data]
    obs = np.concatenate([s["obs"] for s in sets]).astype(np.float32)
    act = np.concatenate([s["action"] for s in sets]).astype(np.float32)
    landed = np.concatenate([s["landed"] for s in sets]).astype(np.float32)
    # scenes of different sets are different scenes
    scene = np.concatenate([s["scene"] + (k << 32) for k, s in enumerate(sets)])
    if inputs == "state_action":
        x = np.concatenate([obs, act], 1)
    else:
        if featurizer is None:
            raise ValueError("a throw-feature critic is fitted with a featurizer")
        x = np.empty((len(obs), ThrowFeatures.SIZE), dtype=np.float32)
        starts = np.flatnonzero(np.r_[True, scene[1:] != scene[:-1]])
        for a, b in zip(starts, np.r_[starts[1:], len(obs)]):  # one state per scene
            x[a:b] = featurizer.features(obs[a], act[a:b])
    held = held_out(scene, validation, seed)
    torch.manual_seed(seed)
    std = x[~held].std(0)
    critic = LandingCritic(x[~held].mean(0), np.where(std > 1e-6, std, 1.0), hidden, inputs)
    xt, yt = torch.as_tensor(x), torch.as_tensor(landed)
    mask = torch.as_tensor(~held)
    train, val = (xt[mask], yt[mask]), (xt[~mask], yt[~mask])
    optimiser = torch.optim.Adam(critic.parameters(), lr=learning_rate, weight_decay=weight_decay)
    bce = torch.nn.functional.binary_cross_entropy_with_logits
    best, best_state, history = float("inf"), None, []
    for epoch in range(epochs):
        critic.train()
        order = torch.randperm(len(train[0]))
        for start in range(0, len(order), batch_size):
            b = order[start : start + batch_size]
            loss = bce(critic.logits(train[0][b]), train[1][b])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        critic.eval()
        with torch.no_grad():
            val_loss = float(bce(critic.logits(val[0]), val[1])) if len(val[0]) else 0.0
        history.append(round(val_loss, 5))
        if val_loss < best:
            best, best_epoch = val_loss, epoch
            best_state = {k: v.clone() for k, v in critic.state_dict().items()}
    critic.load_state_dict(best_state)
    critic.eval()
    with torch.no_grad():
        p = torch.sigmoid(critic.logits(val[0])).numpy() if len(val[0]) else np.zeros(0)
    y = val[1].numpy()
    auc = _within_scene_auc(p, y, scene[held])
    out.mkdir(parents=True, exist_ok=True)
    critic.save(out / "landing.pt")
    candidates = candidates or CandidateSet()
    card = {
        "algorithm": "sac_objects_select",
        "critic": "landing",
        "inputs": inputs,
        "critic_file": "landing.pt",
        "model_file": "landing.pt",
        "env_config_hash": env_hash_for("sac_objects_select"),
        "critic_sha256": file_sha256(out / "landing.pt"),
        # evaluate writes the model's hash into its results: here the critic's
        "model_sha256": file_sha256(out / "landing.pt"),
        "actor": actor,
        "actor_algo": actor_algo,
        "candidates": candidates.describe() | {"seed": 0},
        "margin": margin,
        "data": [str(d) for d in data],
        "throws": int(len(landed)),
        "scenes": int(len(np.unique(scene))),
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
            # how well it ranks the candidates of one scene (what the selector asks of it)
            "validation_within_scene_auc": round(auc, 4),
        },
    }
    (out / "card.json").write_text(json.dumps(card, indent=2) + "\n")
    return card


def _featurizer(task: int) -> ThrowFeatures:
    """ThrowFeatures with the env's kernel and configuration."""
    from throw_sim.env import ThrowEnv

    cfg = load_config()
    env = ThrowEnv(task=task, objects="seen", cfg=cfg, object_aware=True)
    try:
        return ThrowFeatures(env.kernel, cfg)
    finally:
        env.close()


def _within_scene_auc(p: np.ndarray, y: np.ndarray, scene: np.ndarray) -> float:
    """The mean over scenes with landed and missed candidates of the probability that a landed
    one scores above a missed one (NaN when there is none)."""
    aucs = []
    for s in np.unique(scene):
        m = scene == s
        pos, neg = p[m][y[m] > 0.5], p[m][y[m] <= 0.5]
        if len(pos) and len(neg):
            aucs.append(float(np.mean(pos[:, None] > neg[None, :])))
    return float(np.mean(aucs)) if aucs else float("nan")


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
    lab.add_argument("--randomization", help="the env's profile (default: sac_objects')")
    lab.add_argument("--others-kept", type=float, default=1.0, help="share of easy scenes kept")
    lab.add_argument("--actor-algo", default=SOURCE_ALGO, help="whose actor proposes")
    lab.add_argument("--basket-motion", default="straight", help="the Task 2 basket's motion")
    lab.add_argument(
        "--uniform", type=int, default=0, help="uniform candidates per scene (within --reach)"
    )
    lab.add_argument("--reach", type=float, default=UNIFORM_REACH, help="m, see UNIFORM_REACH")
    fit_cmd = sub.add_parser("fit", help="fit a landing critic on labelled throws")
    fit_cmd.add_argument("--data", type=Path, nargs="+", required=True)
    fit_cmd.add_argument("--out", type=Path, required=True)
    fit_cmd.add_argument(
        "--actor", required=True, help="the model folder it proposes with (of --actor-algo)"
    )
    fit_cmd.add_argument("--actor-algo", default=SOURCE_ALGO, help="the actor's algorithm")
    fit_cmd.add_argument("--epochs", type=int, default=40)
    fit_cmd.add_argument("--learning-rate", type=float, default=1e-3)
    fit_cmd.add_argument("--hidden", type=int, nargs="+", default=[256, 256])
    fit_cmd.add_argument("--margin", type=float, default=0.0)
    fit_cmd.add_argument("--seed", type=int, default=0)
    fit_cmd.add_argument("--inputs", choices=INPUTS, default="throw")
    fit_cmd.add_argument("--task", type=int, default=1, choices=(1, 2, 3), help="for the kernel")
    fit_cmd.add_argument(
        "--uniform", type=int, default=0, help="uniform candidates the selector scores"
    )
    fit_cmd.add_argument("--reach", type=float, default=UNIFORM_REACH, help="m, see UNIFORM_REACH")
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
            inputs=args.inputs,
            featurizer=_featurizer(args.task) if args.inputs == "throw" else None,
            actor_algo=args.actor_algo,
            candidates=CandidateSet(uniform=args.uniform, reach=args.reach),
        )
        result.pop("fit")
    elif args.command == "label":
        if args.scenes < 1 or args.actions < 1 or args.uniform < 0:
            parser.error("--scenes and --actions must be positive, --uniform not negative")
        result = label(
            args.task,
            args.scenes,
            args.out,
            args.actions,
            args.model_dir,
            args.seed_base,
            randomization=args.randomization,
            others_kept=args.others_kept,
            actor_algo=args.actor_algo,
            basket_motion=args.basket_motion,
            uniform=args.uniform,
            reach=args.reach,
        )
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
