"""Algorithms with the paper's settings, and controllers that turn a state into an env action."""

from __future__ import annotations

import math

import json
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import DDPG, SAC
from stable_baselines3.common.noise import NormalActionNoise

from throw_core.analytic import AnalyticThrower
from throw_core.state import OBJECT_AWARE_STATE_SIZE, STATE_SIZE

from .residual import ResidualPhysics

LEARNED = (
    "sac",
    "sac_dr",
    "ddpg",
    "bc",
    "residual",
    "multitask",
    "sac_objects",
    "sac_objects_distilled",
    "sac_objects_select",
    "sac_motion",
    "sac_robust",
)
ALGOS = LEARNED + ("analytic",)
SB3_CLASS = {
    "sac": SAC,
    "sac_dr": SAC,
    "ddpg": DDPG,
    "bc": SAC,
    "residual": SAC,
    "multitask": SAC,
    "sac_objects": SAC,
    "sac_objects_distilled": SAC,
    "sac_objects_select": SAC,
    "sac_motion": SAC,
    "sac_robust": SAC,
}
# sac_dr: SAC trained with the "objects" domain randomisation (config/randomization.yaml);
# sac_objects: SAC on the object-aware state, trained with what the full stack varies ("stack").
# sac_robust: SAC on the paper's state, warm-started from a trained Task 2 policy (--init-from)
# and trained on with the "stack" randomisation, the training twin of the full-stack evaluation's
# full_stack (issue 13: a straight-basket policy that holds up under that randomisation).
DEFAULT_RANDOMIZATION = {"sac_dr": "objects", "sac_objects": "stack", "sac_robust": "stack"}
# sac_objects_distilled: sac_objects' actor regressed on the throws a search found where it
# missed (throw_policy.distill); made by distill, not train.
# the object-aware state (throw_core.state.OBJECT_AWARE_STATE_SIZE); the others read the paper's
# sac_objects_select: sac_objects' actor proposes candidate actions, a critic picks one at the
# decision (throw_policy.select); its model folder holds the critic and names the actor.
OBJECT_AWARE = ("sac_objects", "sac_objects_distilled", "sac_objects_select")
# The SACs whose actor a selector may propose with (its card's actor_algo).
SELECT_ACTORS = ("sac_objects", "sac", "sac_motion", "sac_robust", "sac_dr")
SELECT_ACTOR_DEFAULT = "sac_objects"


def check_select_actor(actor_algo: str, where: str = "actor_algo") -> str:
    """``actor_algo`` if a selector may propose with it (SELECT_ACTORS); a ValueError otherwise."""
    if actor_algo not in SELECT_ACTORS:
        raise ValueError(f"{where} must be one of {SELECT_ACTORS}, not {actor_algo!r}")
    return actor_algo


# what an algorithm trains on when no --objects is given
DEFAULT_OBJECTS = {"sac_objects": "procedural+seen"}
# sac_motion: SAC on the paper's state, its Task 2 basket moving as the motion models say (each
# throw straight, back_and_forth or hand: config/basket_motion.yaml mixed); when no
# --basket-motion is given
DEFAULT_BASKET_MOTION = {"sac_motion": "mixed"}


def state_size(algo: str) -> int:
    """The length of the state ``algo``'s policy reads."""
    return OBJECT_AWARE_STATE_SIZE if algo in OBJECT_AWARE else STATE_SIZE


def build_model(algo: str, env, train_cfg: dict, seed: int):
    """A fresh SB3 model with the paper's hyper-parameters (BC reuses SAC's actor network)."""
    paper = train_cfg["paper"]
    n_envs = getattr(env, "num_envs", 1)
    common = dict(
        learning_rate=paper["learning_rate"],
        batch_size=paper["batch_size"],
        buffer_size=paper["buffer_size"],
        tau=paper["tau"],
        gamma=paper["gamma"],
        train_freq=paper["train_freq"],
        gradient_steps=paper["train_freq"] * n_envs,
        learning_starts=train_cfg["learning_starts"],
        seed=seed,
        device="cpu",
        verbose=0,
        policy_kwargs=dict(net_arch=list(paper["net_arch"]), activation_fn=torch.nn.ReLU),
    )
    if algo == "ddpg":
        noise = NormalActionNoise(np.zeros(4), np.full(4, train_cfg["ddpg_action_noise_std"]))
        return DDPG("MlpPolicy", env, action_noise=noise, **common)
    return SAC("MlpPolicy", env, **common)


class Controller:
    """Maps a state (19-D, or 24-D when ``object_aware``) to an env action in [-1, 1]^4."""

    name = "controller"
    object_aware = False

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The action for this state (each controller implements it)."""
        raise NotImplementedError

    def act_near(
        self, obs: np.ndarray, window: tuple[float, float]
    ) -> tuple[np.ndarray, int | None]:
        """The action for this state, its first entry (j_i, in action units) kept within
        ``window`` (low, high) where the controller has a choice, and how many of its
        candidates lay there (None: a controller of one action, which gives it as it is)."""
        return self.act(obs), None


class AnalyticController(Controller):
    """The analytic baseline: the ballistic prior alone (zeros where it has no solution)."""

    name = "analytic"

    def __init__(self, thrower: AnalyticThrower):
        self.residual = ResidualPhysics(thrower, 0.0)

    def act(self, obs):
        """The analytic thrower's action for this state."""
        return self.residual.prior(obs)


class PolicyController(Controller):
    """A trained SB3 actor, deterministic, no gradient; optionally as a residual on the prior."""

    def __init__(self, algo: str, model, residual: ResidualPhysics | None = None):
        self.name = algo
        self.model = model
        self.residual = residual
        self.object_aware = algo in OBJECT_AWARE

    def act(self, obs):
        """The actor's deterministic action, added to the prior for a residual policy."""
        with torch.no_grad():
            action, _ = self.model.predict(np.asarray(obs, dtype=np.float32), deterministic=True)
        if self.residual is not None:
            return self.residual.combine(obs, action)
        return np.asarray(action, dtype=np.float32)


class SelectController(Controller):
    """An actor's candidates scored by a critic, the best thrown (throw_policy.select): the
    SAC's own twin critics (min Q1, Q2) or a landing critic. One batched forward pass."""

    def __init__(self, algo: str, model, candidates, critic=None, margin: float = 0.0):
        self.name = algo
        self.model = model
        self.candidates = candidates
        self.critic = critic  # a select.LandingCritic; None: the SAC's twin critics
        self.margin = float(margin)
        self.object_aware = algo in OBJECT_AWARE
        # The selector reads the object-aware state; an actor of the paper's 19-D state (sac,
        # sac_motion) proposes from its first entries, which are that state.
        self.size = OBJECT_AWARE_STATE_SIZE
        self.actor_size = model.observation_space.shape[0]
        if self.actor_size not in (STATE_SIZE, OBJECT_AWARE_STATE_SIZE):
            raise ValueError(f"{algo}: an actor of {self.actor_size} inputs cannot propose")
        if critic is None and self.actor_size != OBJECT_AWARE_STATE_SIZE:
            raise ValueError(f"{algo}: the SAC critics score only an object-aware actor's state")

    def scores(self, obs) -> tuple[torch.Tensor, torch.Tensor]:
        """The candidates (n, 4) for this state and the critic's score of each (n,)."""
        obs = np.asarray(obs, dtype=np.float32).reshape(-1)
        if obs.shape != (self.size,) or not np.all(np.isfinite(obs)):
            raise ValueError(f"{self.name}: state must be {self.size} finite numbers")
        from .select import proposal

        mu, log_std = proposal(self.model, obs)
        with torch.no_grad():
            actions = self.candidates.actions(mu, log_std)
            if len(self.candidates.uniform):
                if self.critic is None or self.critic.featurizer is None:
                    raise ValueError(f"{self.name}: uniform candidates need a throw critic")
                actions = actions[self.candidates.near(self.critic.featurizer, obs, actions)]
            if self.critic is None:  # an object-aware actor: its state is the whole state
                many = torch.as_tensor(obs)[None].expand(len(actions), -1)
                score = torch.min(*self.model.policy.critic(many, actions)).squeeze(-1)
            else:
                score = self.critic(obs, actions)
        return actions, score

    def act(self, obs):
        """The candidate the critic scores best (the actor's mean unless one beats it by more
        than the margin)."""
        return self.act_near(obs, (-math.inf, math.inf))[0]

    def act_near(self, obs, window):
        """The best candidate whose j_i (the first action entry) lies within ``window`` (the
        actor's mean first, as in ``act``, when it lies there), and how many did; the best of
        all when none does. A refining decision asks so: near-equal candidates far apart would
        swap on a tracker's noise, and the arm cannot reach the other's start in time."""
        from .select import select

        low, high = (float(v) for v in window)
        actions, score = self.scores(obs)
        inside = torch.nonzero((actions[:, 0] >= low) & (actions[:, 0] <= high)).reshape(-1)
        count = len(inside)
        if count == 0:
            inside = torch.arange(len(actions))  # none within: the best of all
        # the margin favours the actor's mean: only where the mean is among them
        margin = self.margin if int(inside[0]) == 0 else 0.0
        best = int(inside[select(score[inside], margin)])
        return actions[best].numpy().astype(np.float32), count


def default_model_dir(algo: str, task) -> Path:
    """Where the shipped model of ``algo`` for ``task`` is (share/throw_policy/models when
    installed)."""
    from throw_core.config import shipped_models_dir

    name = f"{algo}_all_tasks" if algo == "multitask" else f"{algo}_task{task}"
    return shipped_models_dir() / name


def load_controller(
    algo: str, cfg: dict, kernel, model_dir: str | Path | None = None, task=None
) -> Controller:
    """The controller of ``algo``: the analytic baseline, or a trained model from ``model_dir``
    (the shipped one for ``task`` by default) checked against the env's state and action sizes."""
    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; choose one of {ALGOS}")
    thrower = AnalyticThrower.from_config(kernel, cfg)
    if algo == "analytic":
        return AnalyticController(thrower)
    model_dir = Path(model_dir) if model_dir else default_model_dir(algo, task)
    if algo == "sac_objects_select":
        return _load_select(algo, cfg, kernel, model_dir, task)
    path = model_dir / "model.zip"
    if not path.is_file():
        raise FileNotFoundError(
            f"no trained model at {path}: train one with python -m throw_policy.train"
        )
    model = SB3_CLASS[algo].load(path, device="cpu")
    size = state_size(algo)
    if model.observation_space.shape != (size,) or model.action_space.shape != (4,):
        raise ValueError(
            f"{path}: model has observation {model.observation_space.shape} and action "
            f"{model.action_space.shape}; {algo} needs ({size},) and (4,)"
        )
    residual = None
    if algo == "residual":
        card = json.loads((model_dir / "card.json").read_text())
        residual = ResidualPhysics(thrower, card["residual_scale"])
    return PolicyController(algo, model, residual)


def _load_select(algo: str, cfg: dict, kernel, model_dir: Path, task) -> SelectController:
    """A SelectController from a select model folder: its card names the actor (a model folder,
    relative to the shipped models, of ``actor_algo``: sac_objects unless named) and the
    critic."""
    from .select import UNIFORM_REACH, CandidateSet, LandingCritic

    card_path = model_dir / "card.json"
    if not card_path.is_file():
        raise FileNotFoundError(
            f"no selector at {card_path}: fit one with python -m throw_policy.select"
        )
    card = json.loads(card_path.read_text())
    actor_dir = Path(card["actor"])
    if not actor_dir.is_absolute():
        from throw_core.config import shipped_models_dir

        actor_dir = shipped_models_dir() / actor_dir
    actor_algo = check_select_actor(
        card.get("actor_algo", SELECT_ACTOR_DEFAULT), f"{card_path}: actor_algo"
    )
    base = load_controller(actor_algo, cfg, kernel, actor_dir, task)
    spec = card["candidates"]
    candidates = CandidateSet(
        spec["samples"],
        spec["per_spread"],
        tuple(spec["spreads"]),
        spec.get("seed", 0),
        spec.get("uniform", 0),
        spec.get("reach", UNIFORM_REACH),
    )
    critic = None
    if card["critic"] == "landing":
        critic = LandingCritic.load(model_dir / card["critic_file"])
        critic.load_featurizer(kernel, cfg)
    elif card["critic"] != "sac":
        raise ValueError(f"{card_path}: critic must be 'landing' or 'sac', not {card['critic']!r}")
    return SelectController(algo, base.model, candidates, critic, card.get("margin", 0.0))
