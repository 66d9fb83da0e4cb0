"""Gymnasium environment: one throw per episode, the paper's state, action and reward.

``ThrowBasket-Task{1,2,3}-v0``: Task 1 static basket; Task 2 moving basket (random direction
and linear speed); Task 3 obstacle on the robot-basket line (+-5 cm in x).

``basket_motion`` says how the Task 2 basket moves (throw_core.basket_motion,
config/basket_motion.yaml): ``straight`` (the default; the paper's and the shipped models'),
``back_and_forth`` or ``hand``; for training ``mixed``: each episode one of them, drawn by its
share in config/basket_motion.yaml ``mixed``. Back_and_forth and hand are met midway: the
kernel starts a drawn time (``env.start_offset``) after the basket began to move. The pre-throw
observation describes the arm waiting in the ready pose with the object in hand (see
``throw_core.state``); the observation returned by ``step`` describes the finished throw.

``object_aware=True`` appends the held object's features (``throw_core.state.object_features``)
as the nodes measure them, computed from the same kind of inputs with the same functions: the
perceived box (the object's extent plus perception's size error), the pad opening the finger
joints read after the close (plus the encoder's error) and the mass ``held_mass`` finds in wrist
force samples (m g plus the sensor's noise per sample); settings in config/throw.yaml
``object_features``. Never the sim's truth directly.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from throw_core.basket_motion import (
    MIXED,
    back_and_forth_half_length,
    check_motion,
    load_motion_settings,
    mixed_shares,
)
from throw_core.basket_wait import BasketWatch, decide, load_wait_settings, wait_target
from throw_core.config import (
    load_config,
    load_randomization,
    randomized_object,
    select_object_mix,
)
from throw_core.envelope import Envelope
from throw_core.ballistic import BallisticRelease
from throw_core.kernel import SwingCorrection
from throw_core.objects import object_extent
from throw_core.state import (
    OBJECT_AWARE_STATE_SIZE,
    STATE_SIZE,
    build_state,
    held_mass,
    object_features,
    pre_throw_state,
)
from .world import EpisodeSpec, ThrowWorld

OBS_BOUND = 20.0  # every state entry stays well inside this (metres, m/s, rad, s)


def sample_episode(
    rng: np.random.Generator,
    throw_cfg: dict,
    task: int,
    object_names,
    basket_motion: str = "straight",
) -> EpisodeSpec:
    """One episode of a task with the paper's randomisation (the env and the sim node use it).

    A moving basket (Task 2) moves as ``basket_motion`` says, from the same sampled start and
    velocity whatever the motion: ``straight`` from its start on; ``back_and_forth`` about the
    point the straight basket reaches at the reference time, over the longest path (up to
    throw.yaml ``sim.basket_path_half_length`` either side) whose ends stay in the goal region;
    ``hand`` from its start, by a seed drawn last (the straight basket's draws stay as they
    were)."""
    check_motion(basket_motion)
    envelope = Envelope.from_config(throw_cfg)
    task_cfg = throw_cfg["tasks"][task]
    grasp_jitter = float(throw_cfg["gripper"]["grasp_jitter"])
    for _ in range(1000):
        reference = envelope.sample(rng)
        velocity = np.zeros(2)
        if task_cfg.get("moving_basket"):
            speed = rng.uniform(*task_cfg["speed_range"])
            heading = rng.uniform(-math.pi, math.pi)
            velocity = speed * np.array([math.cos(heading), math.sin(heading)])
        # The region must hold the basket from the decision until the object arrives:
        # it is there at the reference time and at the start of its straight path.
        # (Its azimuth is not checked: a moving basket may start a little to the side of the
        # sector; the policies were trained so.)
        start = reference - velocity * envelope.reference_time
        if envelope.within_radius(start):
            break
    else:
        raise RuntimeError(
            "goal_region: no basket path fits the region; widen it or slow the basket"
        )
    obstacle_xy, obstacle_yaw = None, 0.0
    if task_cfg.get("obstacle"):
        line = start / np.linalg.norm(start)
        centre = start - line * float(task_cfg["obstacle_before_goal"])
        centre[0] += rng.uniform(-1.0, 1.0) * float(task_cfg["obstacle_jitter_x"])
        obstacle_xy, obstacle_yaw = (
            (float(centre[0]), float(centre[1])),
            math.atan2(line[1], line[0]),
        )
    name = object_names[int(rng.integers(len(object_names)))]
    jitter = rng.normal(0.0, grasp_jitter, size=3) if grasp_jitter > 0 else np.zeros(3)
    jitter[2] *= 0.5  # the fingertips' depth varies less than the position across the top
    spec = EpisodeSpec(
        object_name=name,
        basket_xy=(float(start[0]), float(start[1])),
        basket_velocity=(float(velocity[0]), float(velocity[1])),
        obstacle_xy=obstacle_xy,
        obstacle_yaw=obstacle_yaw,
        grasp_offset=tuple(float(v) for v in jitter),
    )
    if not np.any(velocity):
        return spec
    if basket_motion == "back_and_forth":
        centre = start + velocity * envelope.reference_time
        spec.basket_path_half_length = back_and_forth_half_length(
            envelope, centre, velocity, float(throw_cfg["sim"]["basket_path_half_length"])
        )
        spec.basket_xy = (float(centre[0]), float(centre[1]))
    elif basket_motion == "hand":
        spec.hand_seed = int(rng.integers(2**63 - 1))
    return spec


class ThrowEnv(gym.Env):
    """One throw per episode in a ThrowWorld: ``reset`` lays out a sampled (or given) scene, and
    ``step`` plays the action as a kernel throw and ends the episode."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self,
        task: int = 1,
        objects: str | dict = "seen",
        config_dir: str | None = None,
        objects_file: str | None = None,
        render_mode: str | None = None,
        cfg: dict | None = None,
        randomization: str | dict | None = None,
        object_aware: bool = False,
        basket_motion: str = "straight",
        wait: bool = False,
        decision_lead: float = 0.0,
        swing_correction: bool = False,
        swing_look=None,
    ):
        super().__init__()
        if task not in (1, 2, 3):
            raise ValueError(f"task must be 1, 2 or 3, got {task!r}")
        self.cfg = cfg if cfg is not None else load_config(config_dir, objects_file)
        self.task = task
        self.basket_motion = check_motion(basket_motion, mixed=True)
        motion_settings = load_motion_settings(self.cfg)
        self.motion_start_offset = (
            None
            if basket_motion == "straight"
            else tuple(float(v) for v in motion_settings["env"]["start_offset"])
        )
        self.motion_mix = mixed_shares(motion_settings) if basket_motion == MIXED else None
        # The decision: taken decision_lead s before the kernel's start, the basket predicted at
        # constant velocity over it (the stack's wind-up: throw.yaml stack.wind_up_time); with
        # ``wait`` after waiting for a predictable moment (throw_core.basket_wait).
        self.decision_lead = float(decision_lead)
        if not self.decision_lead >= 0.0:
            raise ValueError(f"decision_lead must be >= 0 s, got {decision_lead!r}")
        self.wait_settings = load_wait_settings(self.cfg) if wait else None
        # A moving basket looked at again during the swing (the executor's swing_correction):
        # here its true position and velocity then, as the decision's are, unless
        # ``swing_look(world, t)`` says what is seen at t (position, velocity: a tracker's
        # what-if, results/refine/swing_tracked.py).
        self.swing = SwingCorrection.from_config(self.cfg) if swing_correction else None
        self.swing_look = swing_look or (lambda w, t: (w.basket_centre(t), w.basket_velocity(t)))
        self.moving = False
        self.aimed_along_path = False
        self.waited = 0.0
        self.wait_decision = None
        self.wait_watch = None
        self.use_objects(objects)
        self.randomization = load_randomization(randomization, config_dir)
        self.render_mode = render_mode
        self.world = ThrowWorld(self.cfg)
        self.kernel = self.world.kernel
        self.ballistic = BallisticRelease(self.kernel, self.cfg) if self.swing else None
        throw = self.cfg["throw"]
        self.open_latency = float(throw["gripper"]["open_latency"])
        self.rewards = throw["reward"]
        self.ready_shoulder = math.radians(throw["kernel"]["ready_shoulder_deg"])
        self.object_aware = bool(object_aware)
        self.sensing = throw["object_features"]
        size = OBJECT_AWARE_STATE_SIZE if self.object_aware else STATE_SIZE
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(size,), dtype=np.float32)
        self.features = None
        self.action_space = spaces.Box(-1.0, 1.0, shape=(4,), dtype=np.float32)
        self._pre_throw = None
        self.draws = {}

    def use_objects(self, objects: str | dict):
        """Throw these objects from now on: a selection (see ``select_objects``), a mix of
        selections joined by ``+`` (``procedural+seen``: each throw draws a selection by its
        share in config/procedural.yaml ``train.mix``, then an object in it), or a catalog
        dict."""
        groups = (
            [(1.0, objects)]
            if isinstance(objects, dict)
            else select_object_mix(self.cfg["objects"], objects)
        )
        self.objects = {k: v for _, group in groups for k, v in group.items()}
        self.object_names = sorted(self.objects)
        self.object_groups = [(share, sorted(group)) for share, group in groups]

    # --- sampling ---------------------------------------------------------------------------
    def sample_episode(self) -> EpisodeSpec:
        """A random episode of this env's task and objects, drawn from its ``np_random``."""
        names = self.object_names
        if len(self.object_groups) > 1:  # one draw more only for a mix: other envs' scenes stay
            shares = [share for share, _ in self.object_groups]
            names = self.object_groups[int(self.np_random.choice(len(shares), p=shares))][1]
        motion = self.basket_motion
        if self.motion_mix is not None:  # drawn first: the episode's scene follows its motion
            motions, shares = self.motion_mix
            motion = motions[int(self.np_random.choice(len(motions), p=shares))]
        episode = sample_episode(self.np_random, self.cfg["throw"], self.task, names, motion)
        if episode.basket_motion != "straight":  # met midway: one draw more
            episode.basket_motion_start = -float(self.np_random.uniform(*self.motion_start_offset))
        return episode

    def _observe(self, proprio, object_pos, timing) -> np.ndarray:
        return build_state(
            proprio,
            self.world.basket_centre(),
            self.world.basket_velocity(),
            object_pos,
            self.world.obstacle_centre(),
            timing,
            self.features,
        )

    def measure_object(self) -> np.ndarray:
        """The held object's features as the nodes measure them (see the module's doc), drawn
        with this env's ``np_random``."""
        rng, sensing, world = self.np_random, self.sensing, self.world
        low, high = object_extent(world.object_spec)
        size = np.maximum(0.0, (high - low) + rng.normal(0.0, sensing["size_noise_std"], 3))
        opening = world.grasp_opening() + rng.normal(0.0, sensing["grasp_width_noise_std"])
        gravity = -float(self.cfg["scene"]["physics"]["gravity"])
        weight = np.array([0.0, 0.0, world.object_mass() * gravity])
        samples = weight + rng.normal(
            0.0, sensing["force_noise_std"], (int(sensing["force_samples"]), 3)
        )
        return object_features(size, max(0.0, opening), held_mass(samples, gravity))

    # --- gym API ----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Lay out a new scene (``options["episode"]``, or a sampled one; randomisation drawn per
        episode); return the pre-throw observation and info."""
        super().reset(seed=seed)
        episode = (options or {}).get("episode") or self.sample_episode()
        # Drawn after the episode, and only when randomising: without it the seeds give the
        # same scenes.
        self.draws = {k: float(self.np_random.uniform(*b)) for k, b in self.randomization.items()}
        if self.draws.get("basket_speed_scale", 1.0) != 1.0:
            scale = self.draws["basket_speed_scale"]
            episode.basket_velocity = tuple(float(v) * scale for v in episode.basket_velocity)
        self.waited, self.wait_decision, self.wait_watch = 0.0, None, None
        moving = episode.basket_motion != "straight" and (
            any(episode.basket_velocity) or episode.hand_seed is not None
        )
        path = confined = None
        if moving and self.wait_settings is not None:
            self.waited, self.wait_decision, path, confined = self.wait_for_moment(episode)
        self.moving = moving
        if moving:  # the kernel starts after the wait and the lead; world time 0 is its start
            episode.basket_motion_start -= self.waited + self.decision_lead
        objects = self.objects
        if self.draws:
            objects = {
                episode.object_name: randomized_object(
                    self.objects[episode.object_name], self.draws
                )
            }
        self.world.setup(episode, objects)
        # measured after the draws above, and only when object-aware: the 19-D env's scenes stay
        # the ones its seeds always gave
        self.features = self.measure_object() if self.object_aware else None
        # The basket as the decision sees it: at the decision (decision_lead before the kernel's
        # start), carried at constant velocity to the start (exact for the straight basket).
        lead = self.decision_lead if moving else 0.0  # straight: the prediction is exact
        position, velocity = self.decision_basket(lead)
        goal = position + velocity * lead
        # the to-and-fro path the watch saw, through its reversals, or where a confined basket
        # stays (the watch's positions are the basket's own; world time 0 is the kernel's start)
        target = (
            None
            if self.wait_decision is None
            else wait_target(
                self.wait_decision, path, confined, self.waited + lead, self._aim_lead(goal)
            )
        )
        if target is not None:
            xy, vxy = target
            goal = np.array([xy[0], xy[1], goal[2]])
            velocity = np.array([vxy[0], vxy[1], 0.0])
        # an aim along the watch's path is left as it is by the swing correction (the executor's
        # rule: PlanThrow aimed_along_path)
        self.aimed_along_path = target is not None
        self._aim = (goal, velocity)
        obs = pre_throw_state(
            self.kernel,
            self.ready_shoulder,
            goal,
            velocity,
            self.world.obstacle_centre(),
            self.features,
        )
        self._pre_throw = obs
        info = {
            "episode": episode.__dict__.copy(),
            "task": self.task,
            "randomization": dict(self.draws),
        }
        if self.wait_decision is not None:
            info["waited"] = self.waited
            info["wait"] = self.wait_decision.code
        return obs, info

    def decision_basket(self, lead: float) -> tuple[np.ndarray, np.ndarray]:
        """The basket's centre and velocity (3,) as the decision sees them, ``lead`` s before the
        kernel's start: the truth (a tracker's what-if overrides this and ``watched_basket``:
        results/refine/decision_tracked.py)."""
        return self.world.basket_centre(-lead), self.world.basket_velocity(-lead)

    def watched_basket(self, t: float, rng, std: float) -> np.ndarray:
        """The basket's position (x, y) the wait's watch is given at t (s, the wait's clock): the
        sim's with perception's noise, i.e. a detection, as policy_node's watch is fed one
        (TrackedObject measured_position), not a filtered state."""
        return self.world.basket_centre(t)[:2] + rng.normal(0.0, std, 2)

    def _aim_lead(self, goal) -> float:
        """s from the kernel's start to the landing, as the decision assumes them: basket_wait's
        release_time and the kernel's nominal flight."""
        release = float(self.wait_settings["rule"]["release_time"])
        return release + self.kernel.nominal_flight_time(float(np.hypot(goal[0], goal[1])))

    def wait_for_moment(self, episode) -> tuple[float, object, object, object]:
        """How long the decision waits (s after the arm is ready) and the rule's last answer: the
        basket's positions (the sim's, with perception's noise; basket_wait.yaml ``env``) go to
        throw_core.basket_wait's BasketWatch, and its ``decide`` is asked every decision period,
        as the policy node does with its world model's basket track. Third and fourth: the
        to-and-fro path the watch saw (BasketWatch.to_and_fro) and where the basket stayed when
        confined (BasketWatch.confined), each or None."""
        settings = self.wait_settings
        env = settings["env"]
        world = self.world
        world.episode = episode  # basket_centre reads the episode only
        dt, period = 1.0 / float(env["rate"]), float(env["decision_period"])
        # Its own generator: the scenes and draws of the env's stay as without the wait.
        key = np.abs(np.r_[episode.basket_xy, episode.basket_velocity]) * 1e6
        rng = np.random.default_rng(key.astype(np.int64).tolist())
        watch = self.wait_watch = BasketWatch(settings)  # kept: what the decision saw
        distance = float(np.hypot(*episode.basket_xy))
        horizon = (
            self.decision_lead
            + float(settings["rule"]["release_time"])
            + self.kernel.nominal_flight_time(distance)
        )
        std = float(env["position_std"])
        t = min(0.0, episode.basket_motion_start) - float(env["history"])
        decision, waited = None, 0.0
        while True:
            while t <= waited + 1e-9:
                watch.observe(t, self.watched_basket(t, rng, std))
                t += dt
            path, confined = watch.known_motion(settings["rule"])
            decision = decide(watch.cruise(), horizon, waited, settings, path, confined)
            if decision.throw:
                return waited, decision, path, confined
            waited += period

    def step(self, action):
        """Throw with the action (scaled kernel parameters); return the finished throw's
        observation, the paper's reward, terminated and the outcome in info."""
        if self._pre_throw is None:
            raise RuntimeError("call reset() before step(): one throw per episode")
        params = self.kernel.params_from_action(action)
        goal, velocity = self._aim
        _, pan = self.kernel.aim_and_pan(goal, velocity, params.t_r)
        latency = self.draws.get("open_latency", self.open_latency)
        turn = self._swing_turn(params, pan, latency)
        outcome = self.world.throw(
            params, pan, latency, after_step=turn, release=None if turn is None else turn.release
        )
        if outcome.obstacle_contact:
            reward = float(self.rewards["obstacle_contact"])
        elif outcome.success:
            reward = float(self.rewards["success"])
        else:
            reward = -float(outcome.distance_to_goal)
        obs = self._observe(
            (params.j_i, params.j_f), outcome.final_position, (params.t_r, params.tau)
        )
        obs = np.clip(obs, -OBS_BOUND, OBS_BOUND)
        self._pre_throw = None
        info = {
            "is_success": outcome.success,
            "outcome": outcome.as_dict(),
            "params": params.as_dict(),
            "pan": pan,
            "object": self.world.episode.object_name,
        }
        if turn is not None:
            info["swing_turn"] = turn.turned
            info["release_shift"] = turn.release_shift
        return obs, reward, True, False, info

    def _swing_turn(self, params, pan: float, latency: float):
        """The after-step hook that turns the pan, and moves the release, during the swing
        (``swing``), or None."""
        window = (
            None
            if self.swing is None or not self.moving or self.aimed_along_path
            else self.swing.window(params.t_r + latency)
        )
        if window is None:
            return None
        swing, ballistic, decided, look = self.swing, self.ballistic, self._aim, self.swing_look

        class Turn:
            turn = None  # the SwingTurn, once the window began

            @property
            def turned(self) -> float:
                """rad the pan turned (0 before the window)."""
                return 0.0 if self.turn is None else self.turn.pan - pan

            @property
            def release_shift(self) -> float:
                """s the release moved (0 before the window)."""
                return 0.0 if self.turn is None else self.turn.t_r - params.t_r

            def release(self) -> float:
                """The release moment (s after the kernel's start): moved by the turn."""
                return params.t_r + latency if self.turn is None else self.turn.window[1]

            def __call__(self, world):
                if world.time < window[0]:
                    return
                if self.turn is None:  # the basket as it is when the turn begins
                    self.turn = swing.corrected(
                        ballistic,
                        params,
                        pan,
                        latency,
                        decided,
                        look(world, world.time),
                        world.time,
                        world.time + world.dt,
                    )
                t = world.time + world.dt
                q, qd = swing.pan_at(pan, self.turn.pan, self.turn.window, t)
                world.turn_pan(float(q), float(qd))

        return Turn()

    def render(self):
        """The scene camera's RGB image in rgb_array mode, else None."""
        if self.render_mode == "rgb_array":
            return self.world.render()[0]
        return None

    def close(self):
        """Disconnect the world's physics client."""
        self.world.close()
