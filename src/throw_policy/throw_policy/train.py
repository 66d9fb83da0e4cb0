"""Train a throwing policy with stable-baselines3.

    python -m throw_policy.train --algo {sac,ddpg,residual,multitask} --task {1,2,3,all}
                                 --steps N --seed S --out DIR [--n-envs K] [--objects seen]

One env step is one throw. Writes to DIR: model.zip, card.json, progress.csv (success against
throws: the training rate over the last 100 throws and the deterministic policy on fixed seeds),
successes.npz (state-action pairs of the successful training throws, for behaviour cloning), and
checkpoint/ (model + replay buffer every ``checkpoint_every`` throws). Run the same command again
to resume from the checkpoint.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import stable_baselines3
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

from throw_core.analytic import AnalyticThrower
from throw_core.basket_motion import TRAINING_MOTIONS, load_motion_settings
from throw_core.config import analytic_config_hash, config_dir, config_hash, load_config, load_yaml
from throw_sim.env import ThrowEnv
from throw_core.kernel import ThrowKernel

from .agents import (
    DEFAULT_BASKET_MOTION,
    DEFAULT_OBJECTS,
    DEFAULT_RANDOMIZATION,
    OBJECT_AWARE,
    SB3_CLASS,
    build_model,
)
from .envs import MixedTaskEnv, ResidualEnv, ResidualPhysics

CSV_FIELDS = ("throws", "train_success_last100", "eval_success", "eval_mean_reward", "wall_s")


def load_training_config() -> dict:
    """The training hyperparameters (config/training.yaml)."""
    return load_yaml(config_dir() / "training.yaml")


def make_env(
    task,
    objects: str,
    algo: str,
    residual_scale: float,
    randomization: str | None = None,
    basket_motion: str = "straight",
):
    """A single env (not vectorised) for this task and algorithm."""
    cfg = load_config()
    aware = algo in OBJECT_AWARE
    if task == "all":
        env = MixedTaskEnv(
            objects=objects,
            cfg=cfg,
            randomization=randomization,
            object_aware=aware,
            basket_motion=basket_motion,
        )
    else:
        env = ThrowEnv(
            task=int(task),
            objects=objects,
            cfg=cfg,
            randomization=randomization,
            object_aware=aware,
            basket_motion=basket_motion,
        )
    if algo == "residual":
        kernel = ThrowKernel(cfg["robot"], cfg["throw"])
        env = ResidualEnv(
            env, ResidualPhysics(AnalyticThrower.from_config(kernel, cfg), residual_scale)
        )
    return env


def _env_factory(task, objects, algo, residual_scale, randomization, basket_motion="straight"):
    def factory():
        torch.set_num_threads(1)
        return Monitor(
            make_env(task, objects, algo, residual_scale, randomization, basket_motion),
            info_keywords=("is_success",),
        )

    return factory


def evaluate_model(model, env, episodes: int, seed: int) -> tuple[float, float]:
    """Success rate and mean reward of the deterministic policy on fixed seeds."""
    successes, rewards = 0, []
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        action, _ = model.predict(obs, deterministic=True)
        _, reward, _, _, info = env.step(action)
        successes += bool(info["is_success"])
        rewards.append(reward)
    return successes / episodes, float(np.mean(rewards))


class ThrowLog(BaseCallback):
    """Learning curve to CSV, checkpoints with the replay buffer, successes for BC."""

    def __init__(self, out: Path, eval_env, train_cfg: dict, wall_before: float, env_hash: str):
        super().__init__()
        self.env_hash = env_hash
        self.out = out
        self.eval_env = eval_env
        self.cfg = train_cfg
        self.wall_before = wall_before
        self.started = time.time()
        self.next_eval = 0
        self.next_checkpoint = 0

    def wall(self) -> float:
        """Wall seconds of training so far, including the runs before a resume."""
        return self.wall_before + time.time() - self.started

    def _on_training_start(self):
        every, ck = self.cfg["eval_every"], self.cfg["checkpoint_every"]
        if self.num_timesteps == 0:
            self.log_point()  # the curve starts at the untrained policy
        self.next_eval = (self.num_timesteps // every + 1) * every
        self.next_checkpoint = (self.num_timesteps // ck + 1) * ck

    def _on_step(self) -> bool:
        if self.num_timesteps >= self.next_eval:
            self.log_point()
            self.next_eval += self.cfg["eval_every"]
        if self.num_timesteps >= self.next_checkpoint:
            self.checkpoint()
            self.next_checkpoint += self.cfg["checkpoint_every"]
        return True

    def log_point(self):
        """Evaluate the policy and append a learning-curve row to progress.csv."""
        recent = [e["is_success"] for e in list(self.model.ep_info_buffer)[-100:]]
        rate, reward = evaluate_model(
            self.model, self.eval_env, self.cfg["eval_episodes"], self.cfg["eval_seed"]
        )
        row = {
            "throws": self.num_timesteps,
            "train_success_last100": round(float(np.mean(recent)), 4) if recent else "",
            "eval_success": round(rate, 4),
            "eval_mean_reward": round(reward, 4),
            "wall_s": round(self.wall(), 1),
        }
        path = self.out / "progress.csv"
        new = not path.exists()
        with path.open("a", newline="") as handle:
            writer = csv.DictWriter(handle, CSV_FIELDS)
            if new:
                writer.writeheader()
            writer.writerow(row)

    def checkpoint(self):
        """Save the model, its replay buffer and the throws, wall time and config hash to resume
        from."""
        ck = self.out / "checkpoint"
        ck.mkdir(parents=True, exist_ok=True)
        self.model.save(ck / "model.zip")
        self.model.save_replay_buffer(ck / "replay_buffer.pkl")
        (ck / "state.json").write_text(
            json.dumps(
                {
                    "throws": self.num_timesteps,
                    "wall_s": self.wall(),
                    "env_config_hash": self.env_hash,
                }
            )
        )


def successes_from_buffer(model) -> tuple[np.ndarray, np.ndarray]:
    """(states, actions) of the successful throws in the replay buffer (reward == +1)."""
    buf = model.replay_buffer
    n = buf.buffer_size if buf.full else buf.pos
    rewards = buf.rewards[:n].reshape(-1)
    mask = rewards == 1.0
    obs = buf.observations[:n].reshape(-1, buf.observations.shape[-1])[mask]
    actions = buf.actions[:n].reshape(-1, buf.actions.shape[-1])[mask]
    return obs.astype(np.float32), actions.astype(np.float32)


def file_sha256(path: Path) -> str:
    """SHA-256 hex digest of the file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _trim_progress(path: Path, throws: int):
    """On resume, drop learning-curve rows written after the checkpoint."""
    if not path.exists():
        return
    with path.open() as handle:
        rows = [r for r in csv.DictReader(handle) if int(r["throws"]) <= throws]
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, CSV_FIELDS)
        writer.writeheader()
        writer.writerows(rows)


def env_hash_for(algo: str, basket_motion: str | None = None) -> str:
    """The hash of the env configuration ``algo`` trains on (for its model card): the env's,
    for an object-aware model also how the features are measured and the procedural pool
    (config/throw.yaml object_features, config/procedural.yaml), and for a basket that does not
    go straight (``basket_motion``, by default the algorithm's: DEFAULT_BASKET_MOTION) also how
    it moves (config/basket_motion.yaml)."""
    from throw_core.config import procedural_settings

    env_hash = config_hash(load_config())
    if algo in OBJECT_AWARE:
        extra = {"object_features": load_config()["throw"]["object_features"]}
        extra["procedural"] = procedural_settings()
        blob = json.dumps([env_hash, extra], sort_keys=True).encode()
        env_hash = hashlib.sha256(blob).hexdigest()[:16]
    motion = basket_motion or DEFAULT_BASKET_MOTION.get(algo, "straight")
    if motion != "straight":  # its env also reads how the basket moves
        blob = json.dumps([env_hash, motion, load_motion_settings()], sort_keys=True)
        env_hash = hashlib.sha256(blob.encode()).hexdigest()[:16]
    return env_hash


def train(
    algo: str,
    task,
    steps: int,
    seed: int,
    out: Path,
    n_envs: int,
    objects: str = "seen",
    progress_bar: bool = True,
    overrides: dict | None = None,
    randomization: str | None = None,
    init_from: Path | None = None,
    basket_motion: str = "straight",
) -> dict:
    """Train (or resume) and write the model, its card and its learning curve to ``out``.
    ``overrides`` replaces training.yaml entries (``paper`` entries merge), e.g. for smoke runs.
    ``init_from``: a model (its folder) of the same algorithm to start from instead of a fresh
    one (its throws count as trained; its replay buffer is not taken). ``basket_motion``: how
    the Task 2 basket moves in training (throw_core.basket_motion); the learning curve's env
    keeps the straight one."""
    train_cfg = load_training_config()
    # the configuration the model is trained on, read now
    env_hash = env_hash_for(algo, basket_motion)
    for key, value in (overrides or {}).items():
        train_cfg[key] = train_cfg[key] | value if key == "paper" else value
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    scale = float(train_cfg["residual_scale"])
    randomization = randomization or DEFAULT_RANDOMIZATION.get(algo)
    factories = [
        _env_factory(task, objects, algo, scale, randomization, basket_motion)
        for _ in range(n_envs)
    ]
    vec = SubprocVecEnv(factories, start_method="spawn") if n_envs > 1 else DummyVecEnv(factories)
    vec.seed(seed)
    eval_env = make_env(task, objects, algo, scale)  # the learning curve: clean sim, seen objects
    ck = out / "checkpoint"
    wall_before = 0.0
    if (ck / "model.zip").is_file():
        model = SB3_CLASS[algo].load(ck / "model.zip", env=vec, device="cpu")
        model.load_replay_buffer(ck / "replay_buffer.pkl")
        state = json.loads((ck / "state.json").read_text())
        if state.get("env_config_hash", env_hash) != env_hash:
            raise SystemExit(
                f"{ck}: trained on env config {state['env_config_hash']}, the config is now "
                f"{env_hash}; start a new run (another --out) instead of resuming"
            )
        wall_before = float(state["wall_s"])
        _trim_progress(out / "progress.csv", model.num_timesteps)
        print(f"resuming {out} at {model.num_timesteps} throws", file=sys.stderr)
    elif init_from is not None:
        model = SB3_CLASS[algo].load(Path(init_from) / "model.zip", env=vec, device="cpu")
        model.set_random_seed(seed)
        (out / "progress.csv").unlink(missing_ok=True)
        print(f"starting from {init_from} ({model.num_timesteps} throws)", file=sys.stderr)
    else:
        model = build_model(algo, vec, train_cfg, seed)
        (out / "progress.csv").unlink(missing_ok=True)
    # SB3 would make a new empty folder in the temp dir at every learn() for a logger we do not
    # read (progress.csv is the learning curve): a logger with no outputs
    model.set_logger(Logger(folder=None, output_formats=[]))
    callback = ThrowLog(out, eval_env, train_cfg, wall_before, env_hash)
    remaining = max(0, steps - model.num_timesteps)
    if remaining:
        model.learn(
            remaining, callback=callback, reset_num_timesteps=False, progress_bar=progress_bar
        )
        callback.log_point()
        callback.checkpoint()
    model.save(out / "model.zip")
    obs, actions = successes_from_buffer(model)
    np.savez_compressed(out / "successes.npz", obs=obs, actions=actions)
    last = list(csv.DictReader((out / "progress.csv").open()))[-1]
    card = {
        "algorithm": algo,
        "task": task,
        "objects": objects,
        "randomization": randomization or "none",
        "basket_motion": basket_motion,
        "state_size": int(vec.observation_space.shape[0]),
        "throws_trained": int(model.num_timesteps),
        "seed": seed,
        "n_envs": n_envs,
        "wall_time_s": round(callback.wall(), 1),
        "env_config_hash": env_hash,
        "model_file": "model.zip",
        "model_sha256": file_sha256(out / "model.zip"),
        "final_eval_success_seen": float(last["eval_success"]),
        "final_eval_episodes": int(train_cfg["eval_episodes"]),
        "successful_training_throws": int(len(obs)),
        "hyperparameters": train_cfg["paper"] | {"learning_starts": train_cfg["learning_starts"]},
        "versions": {
            "stable_baselines3": stable_baselines3.__version__,
            "torch": torch.__version__,
            "python": platform.python_version(),
        },
    }
    if init_from is not None:
        source = Path(init_from)
        source_card = source / "card.json"
        card["init_from"] = {
            "model": source.name,
            "model_sha256": file_sha256(source / "model.zip"),
            "task": json.loads(source_card.read_text())["task"] if source_card.is_file() else None,
        }
    if algo == "residual":
        card["residual_scale"] = scale
        card["prior_config_hash"] = analytic_config_hash(load_config())
    if algo == "ddpg":
        card["action_noise_std"] = train_cfg["ddpg_action_noise_std"]
    (out / "card.json").write_text(json.dumps(card, indent=2) + "\n")
    vec.close()
    eval_env.close()
    return card


def main(argv=None) -> int:
    """Command line: train a policy (see the module text)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--algo",
        required=True,
        choices=(
            "sac",
            "sac_dr",
            "ddpg",
            "residual",
            "multitask",
            "sac_objects",
            "sac_motion",
            "sac_robust",
        ),
        help="multitask = SAC on --task all (one policy for Tasks 1-3); "
        "sac_dr = SAC with the 'objects' randomisation; sac_objects = SAC on the object-aware "
        "state (default objects procedural+seen, randomisation stack); sac_motion = SAC on the "
        "paper's state with the basket motion models (default --basket-motion mixed); "
        "sac_robust = SAC on the paper's state with the 'stack' randomisation, meant to go on "
        "from a trained policy (--init-from)",
    )
    parser.add_argument(
        "--randomization", help="domain randomisation profile (config/randomization.yaml)"
    )
    parser.add_argument("--task", required=True, choices=("1", "2", "3", "all"))
    parser.add_argument("--steps", type=int, required=True, help="training throws")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument(
        "--n-envs", type=int, default=os.cpu_count() or 1, help="parallel envs (processes)"
    )
    parser.add_argument("--objects", help="object selection (default seen; see ThrowEnv)")
    parser.add_argument(
        "--basket-motion",
        choices=TRAINING_MOTIONS,
        default=None,
        help="how the Task 2 basket moves in training (config/basket_motion.yaml; mixed: each "
        "throw one motion by its share; default straight, mixed for sac_motion)",
    )
    parser.add_argument("--no-progress", action="store_true")
    parser.add_argument(
        "--init-from", type=Path, help="start from this model folder (same algorithm)"
    )
    args = parser.parse_args(argv)
    if args.steps < 1 or args.n_envs < 1:
        parser.error("--steps and --n-envs must be positive")
    if (args.algo == "multitask") != (args.task == "all") and args.algo != "sac_objects":
        parser.error("--algo multitask goes with --task all, and only with it")
    task = args.task if args.task == "all" else int(args.task)
    objects = args.objects or DEFAULT_OBJECTS.get(args.algo, "seen")
    card = train(
        args.algo,
        task,
        args.steps,
        args.seed,
        args.out,
        args.n_envs,
        objects,
        progress_bar=not args.no_progress,
        randomization=args.randomization,
        init_from=args.init_from,
        basket_motion=args.basket_motion or DEFAULT_BASKET_MOTION.get(args.algo, "straight"),
    )
    print(json.dumps(card))
    return 0


if __name__ == "__main__":
    sys.exit(main())
