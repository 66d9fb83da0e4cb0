"""Decision-time rollouts: a landing critic's best candidates thrown in a physics model of the
perceived object, the one landing most often thrown for real (``sac_objects_rollout``).

The landing critic (throw_policy.select) ranks 257 candidate throws from what the kernel alone
says of each (the ballistic landing, the entry speed) and the five measured object features; what
the object does after it touches down (rolls to a corner, slides, bounces out) it has learnt from
8000 training scenes only. This module looks instead: it builds the scene the state describes in
its own PyBullet world (throw_sim.world.ThrowWorld: the cell's table, basket, obstacle and arm,
from config, the same model the simulator runs), puts in the hand an object made from the
measured features only (``model_object``: a sphere, an upright cylinder, a lying cylinder or a
box of the perceived size and the weighed mass) and plays the critic's ``top_k`` candidates on
``draws`` copies of it whose unmeasured physics (friction, restitution, rolling friction) are
drawn from the procedural generator's ranges (throw_core.procedural.draw_hidden_physics) and
whose place in the fingers is drawn from the grasp's error (throw.yaml gripper.grasp_jitter):
where a ball is held moves its release by centimetres and decides which corner it rolls to. The
candidate landing the most copies is thrown; ties go to the critic's order (its best first).

Nothing here reads the simulator's state: the inputs are the object-aware state (what perception,
the finger joint and the wrist F/T give) and the cell's configuration. The model is the
simulator's own physics engine with the cell's nominal parameters, so in simulation the model is
closer to the world than a real cell's would be; what it does not know (the object's true shape
and physics, the randomised latency and physics of the full stack) it draws or leaves nominal.
"""

from __future__ import annotations

import math

import numpy as np

from throw_core.config import validated_entry
from throw_core.procedural import draw_hidden_physics
from throw_core.state import OBJECT_AWARE_STATE_SIZE, STATE_SIZE
from throw_sim.world import EpisodeSpec, ThrowWorld

from throw_policy.agents import Controller

MODEL_NAME = "measured_object"
# Perceived sides agreeing within this ratio count as one length (the size noise is 5 mm per
# side: a 7 cm ball reads 6-8 cm).
ROUND_RATIO = 1.2
HALF_PI = math.pi / 2


def model_object(features, rng: np.random.Generator | None = None) -> dict:
    """An objects-schema entry from the five measured features (throw_core.state
    OBJECT_FEATURE_NAMES: long, short, height, grasp width, mass). Its shape from the perceived
    box: a sphere when the three sides agree (``ROUND_RATIO``), an upright cylinder when the
    footprint is square, a cylinder lying along x when the short side and the height agree (a
    bottle, a handle), else a box. Its size across the fingers is the grasp width (the finger
    joint reads it to 1 mm; the camera's box is good to 5 mm): whether a ball at rest in a corner
    has its centre inside the basket's circle turns on millimetres. Its physics:
    ``draw_hidden_physics`` with ``rng`` (the procedural ranges), or friction 0.6 / restitution
    0.15 without."""
    long_side, short_side, height, grasp, mass = (float(v) for v in features)
    long_side, short_side, height = (max(0.01, v) for v in (long_side, short_side, height))
    across = grasp if grasp > 0.005 else short_side  # no reading: the camera's short side
    sides = (long_side, short_side, height)
    if max(sides) / min(sides) < ROUND_RATIO:
        shapes, shape_class = [{"type": "sphere", "radius": across / 2}], "sphere"
    elif long_side / short_side < ROUND_RATIO:
        shapes = [{"type": "cylinder", "radius": across / 2, "length": height}]
        shape_class = "cylinder"
    elif max(short_side, height) / min(short_side, height) < ROUND_RATIO:
        shapes = [
            {"type": "cylinder", "radius": across / 2, "length": long_side, "rpy": [0, HALF_PI, 0]}
        ]
        shape_class = "long"
    else:
        shapes = [{"type": "box", "size": [max(long_side, across), across, height]}]
        shape_class = "box"
    # sides to 1 mm: the model world keeps one collision shape per geometry, so that alike
    # objects share one
    for shape in shapes:
        for key in ("radius", "length"):
            if key in shape:
                shape[key] = max(0.005, round(shape[key] / 0.001) * 0.001)
        if "size" in shape:
            shape["size"] = [max(0.01, round(v / 0.001) * 0.001) for v in shape["size"]]
    spec = {
        "set": "unseen",
        "shape_class": shape_class,
        "mass": max(0.005, mass),
        "com_offset": [0.0, 0.0, 0.0],
        "friction": 0.6,
        "restitution": 0.15,
        "colour": [0.5, 0.5, 0.5, 1.0],
        "shapes": shapes,
    }
    spec = validated_entry(MODEL_NAME, spec, "rollout.model_object")
    return draw_hidden_physics(spec, rng) if rng is not None else spec


def scene_of(obs) -> EpisodeSpec:
    """The scene the state describes (throw_core.state's layout): the basket at the kernel's
    start and its velocity (moving straight on), the obstacle's centre, its long side across the
    line from the base (as the scenes are laid out)."""
    obs = np.asarray(obs, dtype=float)
    obstacle = obs[2:5]
    obstacle_xy = None if not np.any(obstacle) else (float(obstacle[0]), float(obstacle[1]))
    return EpisodeSpec(
        object_name=MODEL_NAME,
        basket_xy=(float(obs[5]), float(obs[6])),
        basket_velocity=(float(obs[8]), float(obs[9])),
        obstacle_xy=obstacle_xy,
        obstacle_yaw=0.0 if obstacle_xy is None else math.atan2(obstacle[1], obstacle[0]),
    )


class RolloutScorer:
    """Throws candidate actions in a model world and counts how many copies of the measured
    object each lands."""

    def __init__(self, cfg: dict, draws: int = 4, seed: int = 0):
        if draws < 1:
            raise ValueError(f"rollouts: draws must be >= 1, got {draws!r}")
        self.cfg = cfg
        self.draws = int(draws)
        self.seed = int(seed)
        self.world = ThrowWorld(cfg)
        self.kernel = self.world.kernel
        self.open_latency = float(cfg["throw"]["gripper"]["open_latency"])
        # the grasp's error (std per axis, half of it in depth), as the scenes draw it
        self.grasp_jitter = float(cfg["throw"]["gripper"]["grasp_jitter"])

    def _rng(self, obs) -> np.random.Generator:
        # a state always gets the same copies (so a seed always gives the same throw)
        key = np.frombuffer(np.asarray(obs, dtype=np.float32).tobytes(), dtype=np.uint32)
        return np.random.default_rng([self.seed, *key.tolist()])

    def landings(self, obs, actions) -> np.ndarray:
        """How many of ``draws`` copies each action (n, 4) lands: one number per action, the
        same copies for every action (a paired comparison)."""
        obs = np.asarray(obs, dtype=float).reshape(-1)
        if obs.shape != (OBJECT_AWARE_STATE_SIZE,):
            raise ValueError(f"rollouts need the object-aware state, got {obs.shape}")
        rng = self._rng(obs)
        scene = scene_of(obs)
        counts = np.zeros(len(actions))
        for _ in range(self.draws):
            copy = model_object(obs[STATE_SIZE:], rng)
            # where in the fingers it sits is not measured either: a landing turns on it
            scene.grasp_offset = tuple(rng.normal(0.0, self.grasp_jitter, 3) * (1.0, 1.0, 0.5))
            counts += [self.lands(obs, scene, copy, action) for action in actions]
        return counts

    def lands(self, obs, scene: EpisodeSpec, spec: dict, action) -> bool:
        """Whether ``action`` lands ``spec`` (held as ``scene`` says) in the model world, aimed at
        the basket the state ``obs`` gives; False for a throw beyond the UR5e's limits."""
        params = self.kernel.params_from_action(np.asarray(action, dtype=float))
        _, pan = self.kernel.aim_and_pan(np.asarray(obs[5:8]), np.asarray(obs[8:11]), params.t_r)
        self.world.setup(scene, {MODEL_NAME: spec})
        try:
            outcome = self.world.throw(params, pan, self.open_latency)
        except ValueError:  # beyond the UR5e's limits: never thrown
            return False
        return bool(outcome.success and not outcome.obstacle_contact)

    def close(self):
        """Disconnect the model world's physics client."""
        self.world.close()


class RolloutController(Controller):
    """A SelectController's ``top_k`` best candidates scored by ``RolloutScorer``; the critic's
    own best wins every tie."""

    def __init__(self, select, scorer: RolloutScorer, top_k: int = 8):
        if top_k < 1:
            raise ValueError(f"rollouts: top_k must be >= 1, got {top_k!r}")
        self.name = "sac_objects_rollout"
        self.select = select
        self.scorer = scorer
        self.top_k = int(top_k)
        self.object_aware = True

    def ranked(self, obs) -> np.ndarray:
        """The critic's ``top_k`` candidates, best first (the selector's choice first)."""
        actions, score = self.select.scores(obs)
        order = np.argsort(-score.numpy(), kind="stable")[: self.top_k]
        return actions.numpy()[order]

    def act(self, obs):
        """The candidate landing the most model copies (the critic's order breaks ties)."""
        ranked = self.ranked(obs)
        counts = self.scorer.landings(obs, ranked)
        return ranked[int(np.argmax(counts))].astype(np.float32)
