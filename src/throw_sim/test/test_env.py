"""The Gymnasium env: API conformance, determinism, randomisation and the paper's reward."""

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import throw_sim  # noqa: F401  (registers the ids)
from throw_core.analytic import AnalyticThrower
from throw_core.basket_motion import MOTIONS, load_motion_settings
from throw_sim.env import ThrowEnv
from throw_core.state import STATE_NAMES, STATE_SIZE, build_state
from throw_sim.world import EpisodeSpec


@pytest.fixture(scope="module")
def env(cfg):
    e = ThrowEnv(task=1, cfg=cfg)
    yield e
    e.close()


@pytest.mark.parametrize("task", [1, 2, 3])
def test_registered_ids_pass_the_env_checker(task):
    env = gym.make(f"ThrowBasket-Task{task}-v0")
    try:
        check_env(env.unwrapped, skip_render_check=True)
        assert env.observation_space.shape == (19,) and env.action_space.shape == (4,)
    finally:
        env.close()


def test_same_seed_same_outcome_whatever_came_before(cfg):
    action = np.array([0.2, -0.3, 0.1, 0.0], dtype=np.float32)
    first, second = ThrowEnv(task=2, cfg=cfg), ThrowEnv(task=2, cfg=cfg)
    try:
        for seed in (5, 6, 7):  # a different history in the second env
            second.reset(seed=seed)
            second.step(second.action_space.sample())
        results = []
        for e in (first, second):
            obs0, _ = e.reset(seed=42)
            obs1, reward, *_, info = e.step(action)
            results.append((obs0, obs1, reward, info["outcome"]["final_position"]))
        assert np.array_equal(results[0][0], results[1][0])
        assert np.array_equal(results[0][1], results[1][1])
        assert results[0][2] == results[1][2]
        assert results[0][3] == results[1][3]
    finally:
        first.close()
        second.close()


def test_pre_throw_state_follows_the_documented_layout(env):
    obs, info = env.reset(seed=3)
    names = dict(zip(STATE_NAMES, obs))
    assert names["j_i"] == names["j_f"] == pytest.approx(env.ready_shoulder)
    assert names["t_r"] == names["tau"] == 0.0
    # Task 1: none
    assert names["obs_x"] == names["obs_y"] == names["obs_z"] == names["obs_d"] == 0.0
    goal = env.world.basket_centre()
    assert np.allclose(obs[5:8], goal, atol=1e-6) and np.allclose(obs[8:11], 0.0)
    # The object in the hand: arm straight up in the throwing posture, aimed at the goal.
    hand = env.kernel.tcp_position(
        env.kernel.joint_positions(env.kernel.pan_for_aim(goal[:2]), env.ready_shoulder)
    )
    assert names["goal_d"] == pytest.approx(np.linalg.norm(goal - hand), abs=1e-5)
    assert names["goal_dx"] == pytest.approx(goal[0] - hand[0], abs=1e-5)


def test_goal_is_outside_the_arms_reach_and_in_front(cfg):
    e = ThrowEnv(task=2, cfg=cfg)
    try:
        for seed in range(60):
            obs, _ = e.reset(seed=seed)
            at_reference = obs[5:7] + obs[8:10] * cfg["throw"]["goal_region"]["reference_time"]
            low, high = cfg["throw"]["goal_region"]["radius"]
            for point in (obs[5:7], at_reference):
                assert low - 1e-6 <= np.linalg.norm(point) <= high + 1e-6
                assert np.linalg.norm(point) - 0.15 > 0.85  # the whole basket is out of reach
            speed = np.linalg.norm(obs[8:10])
            assert (
                cfg["throw"]["tasks"][2]["speed_range"][0] - 1e-6
                <= speed
                <= cfg["throw"]["tasks"][2]["speed_range"][1] + 1e-6
            )
    finally:
        e.close()


def test_task3_obstacle_lies_between_robot_and_basket(cfg):
    e = ThrowEnv(task=3, cfg=cfg)
    try:
        offsets = []
        for seed in range(40):
            obs, _ = e.reset(seed=seed)
            goal, obstacle = obs[5:7], obs[2:4]
            line = goal / np.linalg.norm(goal)
            nominal = goal - line * cfg["throw"]["tasks"][3]["obstacle_before_goal"]
            offsets.append(obstacle[0] - nominal[0])
            assert obstacle[1] == pytest.approx(nominal[1], abs=1e-6)  # jitter is along x only
            assert 0 < obstacle @ line < goal @ line
        assert max(np.abs(offsets)) <= 0.05 + 1e-6 and np.std(offsets) > 0.01
    finally:
        e.close()


def test_reward_is_one_for_a_success(env, cfg):
    obs, _ = env.reset(seed=11, options={"episode": EpisodeSpec("apple", basket_xy=(1.2, 0.1))})
    thrower = AnalyticThrower.from_config(env.kernel, env.cfg)
    _, reward, terminated, truncated, info = env.step(thrower.act(obs))
    assert info["is_success"] and reward == 1.0
    assert terminated and not truncated


def test_reward_is_minus_distance_for_a_miss(env):
    env.reset(seed=12, options={"episode": EpisodeSpec("apple", basket_xy=(1.2, 0.8))})
    # a feeble lob
    _, reward, *_, info = env.step(np.array([1.0, -1.0, 1.0, -1.0], dtype=np.float32))
    assert not info["is_success"]
    assert reward == pytest.approx(-info["outcome"]["distance_to_goal"])
    assert reward < -0.3


def test_reward_is_minus_ten_for_touching_the_obstacle(cfg):
    e = ThrowEnv(task=3, cfg=cfg)
    try:
        spec = EpisodeSpec("coke_can", basket_xy=(1.35, 0.0), obstacle_xy=(1.05, 0.0))
        # Aim the ballistic solver at the obstacle's top face instead of the basket.
        at_obstacle = AnalyticThrower(e.kernel, e.open_latency, target_height=0.2)
        params = at_obstacle.solve((1.05, 0.0, 0.11))
        action = e.kernel.action_from_params(params.j_i, params.j_f, params.tau, params.t_r)
        e.reset(seed=13, options={"episode": spec})
        _, reward, *_, info = e.step(action)
        assert info["outcome"]["obstacle_contact"] and info["outcome"]["category"] == "obstacle"
        assert reward == -10.0
        # The same scene thrown at the basket over the obstacle: no contact, no penalty.
        obs, _ = e.reset(seed=13, options={"episode": spec})
        _, reward, *_, info = e.step(AnalyticThrower.from_config(e.kernel, e.cfg).act(obs))
        assert not info["outcome"]["obstacle_contact"] and reward > -10.0
    finally:
        e.close()


def test_step_before_reset_is_refused(cfg):
    e = ThrowEnv(task=1, cfg=cfg)
    try:
        with pytest.raises(RuntimeError):
            e.step(np.zeros(4, dtype=np.float32))
    finally:
        e.close()


def test_build_state_refuses_non_finite_input():
    with pytest.raises(ValueError):
        build_state((0, 0), (1, 0, float("nan")), (0, 0, 0), (0, 0, 1))
    with pytest.raises(ValueError):
        build_state((0, 0), (1, 0), (0, 0, 0), (0, 0, 1))
    assert build_state((0, 0), (1, 0, 0), (0, 0, 0), (0, 0, 1)).shape == (STATE_SIZE,)


def test_unknown_task_is_refused(cfg):
    with pytest.raises(ValueError):
        ThrowEnv(task=4, cfg=cfg)


def test_measured_joint_speeds_stay_within_the_limit(cfg):
    e = ThrowEnv(task=1, cfg=cfg)
    try:
        rng = np.random.default_rng(4)
        actions = [[-1.0, 1.0, -1.0, 0.0], [-1.0, 1.0, -1.0, 1.0]] + list(
            rng.uniform(-1, 1, size=(10, 4))
        )
        for i, action in enumerate(actions):
            e.reset(seed=100 + i)
            _, _, _, _, info = e.step(np.asarray(action, dtype=np.float32))
            # 180 deg/s, 1% tracking overshoot
            assert info["outcome"]["max_joint_speed"] <= math.pi * 1.01
    finally:
        e.close()


def test_randomisation_changes_the_object_per_throw_reproducibly(cfg):
    from throw_core.config import ConfigError

    e1 = ThrowEnv(task=1, cfg=cfg, randomization="objects")
    e2 = ThrowEnv(task=1, cfg=cfg, randomization="objects")
    try:
        masses = []
        for seed in range(6):
            _, info1 = e1.reset(seed=seed)
            _, info2 = e2.reset(seed=seed)
            assert info1["randomization"] == info2["randomization"]
            name = e1.world.episode.object_name
            assert e1.world.object_spec["mass"] == pytest.approx(
                cfg["objects"][name]["mass"] * info1["randomization"]["mass_scale"]
            )
            masses.append(info1["randomization"]["mass_scale"])
        assert 0.8 <= min(masses) and max(masses) <= 1.2 and np.std(masses) > 0.01
    finally:
        e1.close()
        e2.close()
    with pytest.raises(ConfigError):
        ThrowEnv(task=1, cfg=cfg, randomization="no_such_profile")


# --- the object-aware env ------------------------------------------------------------------------
def test_the_object_aware_state_measures_the_held_object_close_to_its_truth(cfg):
    from throw_core.objects import grasp_width, object_extent
    from throw_core.state import OBJECT_AWARE_STATE_SIZE

    env = ThrowEnv(task=1, cfg=cfg, objects="procedural_test", object_aware=True)
    try:
        assert env.observation_space.shape == (OBJECT_AWARE_STATE_SIZE,)
        sensing = cfg["throw"]["object_features"]
        errors = []
        for seed in range(40):
            obs, _ = env.reset(seed=seed)
            spec = env.world.object_spec
            low, high = object_extent(spec)
            size = high - low
            truth = [max(size[:2]), min(size[:2]), size[2], min(0.14, grasp_width(spec))]
            truth.append(spec["mass"])
            errors.append(obs[STATE_SIZE:] - np.array(truth))
            assert env.observation_space.contains(obs)
        errors = np.array(errors)
        # noise as configured, no bias: within 4 sigma of the truth, means near zero
        size_std, width_std = sensing["size_noise_std"], sensing["grasp_width_noise_std"]
        mass_std = sensing["force_noise_std"] / 9.81 / np.sqrt(sensing["force_samples"])
        bounds = np.array([size_std, size_std, size_std, width_std, mass_std])
        assert np.all(np.abs(errors) < 4 * bounds + 1e-6)
        assert np.all(np.abs(errors.mean(axis=0)) < 1.5 * bounds)
        assert np.all(errors.std(axis=0) > 0.3 * bounds)  # measured, not copied from the truth
    finally:
        env.close()


def test_the_object_aware_env_throws_the_scenes_of_the_papers_env(cfg):
    # the same seeds give the same scene and the same first 19 entries: the features are drawn
    # after everything else, so the 19-D env's seeds keep their scenes
    plain = ThrowEnv(task=2, cfg=cfg, objects="unseen")
    aware = ThrowEnv(task=2, cfg=cfg, objects="unseen", object_aware=True)
    try:
        for seed in (0, 5, 9):
            a, info_a = plain.reset(seed=seed)
            b, info_b = aware.reset(seed=seed)
            assert info_a["episode"] == info_b["episode"]
            assert np.array_equal(a, b[:STATE_SIZE])
    finally:
        plain.close()
        aware.close()


def test_a_mix_of_object_selections_draws_each_by_its_share(cfg):
    from throw_core.config import procedural_settings

    env = ThrowEnv(task=1, cfg=cfg, objects="procedural+seen")
    try:
        seen = {n for n, o in cfg["objects"].items() if o["set"] == "seen"}
        draws = [env.sample_episode().object_name for _ in range(1000)]
        share = sum(name in seen for name in draws) / len(draws)
        expected = procedural_settings()["train"]["mix"]["seen"]
        assert share == pytest.approx(expected, abs=0.05)
        assert len(set(draws) - seen) > 500  # the pool, not a few of it
    finally:
        env.close()
    with pytest.raises(ValueError, match="train.mix"):
        ThrowEnv(task=1, cfg=cfg, objects="procedural+unseen")


# --- how the Task 2 basket moves (throw_core.basket_motion) -------------------------------------


def test_an_unknown_basket_motion_is_refused(cfg):
    with pytest.raises(ValueError, match="straight, back_and_forth, hand"):
        ThrowEnv(task=2, cfg=cfg, basket_motion="sideways")


def test_every_motion_starts_from_the_straight_baskets_scene(cfg):
    """A seed gives the same object, grasp, start and velocity whatever the motion; the straight
    basket (the default) is met at its start, the others midway."""
    envs = {m: ThrowEnv(task=2, cfg=cfg, basket_motion=m) for m in MOTIONS}
    try:
        assert ThrowEnv(task=2, cfg=cfg).basket_motion == "straight"
        for seed in range(5):
            episodes = {m: e.reset(seed=seed)[1]["episode"] for m, e in envs.items()}
            straight, to_and_fro, hand = (episodes[m] for m in MOTIONS)
            for other in (hand, to_and_fro):
                for key in ("object_name", "grasp_offset", "basket_velocity"):
                    assert other[key] == straight[key]
            assert hand["basket_xy"] == straight["basket_xy"]
            assert straight["basket_motion_start"] == 0.0 and straight["hand_seed"] is None
            assert hand["hand_seed"] is not None and hand["basket_path_half_length"] is None
            assert to_and_fro["basket_path_half_length"] > 0.0
            for other in (hand, to_and_fro):
                low, high = load_motion_settings(cfg)["env"]["start_offset"]
                assert low <= -other["basket_motion_start"] <= high
    finally:
        for e in envs.values():
            e.close()


def test_the_mixed_env_draws_each_throws_motion_by_its_share_seeded(cfg):
    """basket_motion mixed: each episode one of the motions (seeded: the same seeds, the same
    draws), each in about its share of basket_motion.yaml mixed."""
    from throw_core.basket_motion import mixed_shares

    def motions(env, seeds):
        return [env.reset(seed=s)[1]["episode"] for s in seeds]

    envs = [ThrowEnv(task=2, cfg=cfg, basket_motion="mixed") for _ in range(2)]
    try:
        first, again = (motions(e, range(60)) for e in envs)
        assert first == again
        kinds = [
            "hand"
            if e["hand_seed"] is not None
            else "straight"
            if e["basket_path_half_length"] is None
            else "back_and_forth"
            for e in first
        ]
        names, shares = mixed_shares(load_motion_settings(cfg))
        for name, share in zip(names, shares):
            assert abs(kinds.count(name) / len(kinds) - share) < 0.2, kinds
        for episode, kind in zip(first, kinds):  # the straight one is met at its start
            assert (episode["basket_motion_start"] == 0.0) == (kind == "straight")
    finally:
        for e in envs:
            e.close()


@pytest.mark.parametrize("motion", ["back_and_forth", "hand"])
def test_the_env_and_the_sim_play_the_same_motion_for_a_seed(cfg, motion):
    """The sim node's basket starts with its episode, the env's kernel a drawn offset later: at
    the same time since the motion began, the two baskets are at the same place."""
    from throw_sim.sim_runner import SimRunner

    env, runner = ThrowEnv(task=2, cfg=cfg, objects="unseen", basket_motion=motion), None
    try:
        runner = SimRunner(cfg, object_set="unseen")
        for seed in (3, 4):
            _, info = env.reset(seed=seed)
            spec = runner.start_episode(task=2, seed=seed, basket_motion=motion)["spec"]
            episode = info["episode"]
            for key in ("basket_xy", "basket_velocity", "basket_path_half_length", "hand_seed"):
                assert episode[key] == getattr(spec, key)
            offset = -episode["basket_motion_start"]
            for t in (0.0, 0.7, 2.9):
                assert env.world.basket_centre(t) == pytest.approx(
                    runner.world.basket_centre(t + offset), abs=1e-12
                )
                assert env.world.basket_velocity(t) == pytest.approx(
                    runner.world.basket_velocity(t + offset), abs=1e-12
                )
    finally:
        env.close()
        if runner is not None:
            runner.close()


def test_a_hand_basket_moves_in_the_throw_as_its_motion_says(cfg):
    env = ThrowEnv(task=2, cfg=cfg, basket_motion="hand")
    try:
        obs, info = env.reset(seed=9)
        motion = env.world.hand_motion()
        start = -info["episode"]["basket_motion_start"]
        xy, v = motion.state(start)
        names = dict(zip(STATE_NAMES, obs))
        assert [names["goal_x"], names["goal_y"]] == pytest.approx(xy, abs=1e-6)
        assert [names["goal_vx"], names["goal_vy"]] == pytest.approx(v, abs=1e-6)
        _, _, _, _, step = env.step(np.zeros(4, dtype=np.float32))
        outcome = step["outcome"]
        # judged against where the hand took the basket by then
        t = outcome["sim_time"]
        assert outcome["goal_position"][:2] == pytest.approx(motion.state(start + t)[0])
    finally:
        env.close()


def test_the_swing_correction_turns_the_pan_onto_the_basket_seen_late(cfg):
    """A hand basket's pan turns during the swing onto the basket as it is then, within the
    bound, and the release moves to keep the range; without the switch neither. (The straight
    basket's prediction is exact in the env: it has nothing to correct.)"""
    from throw_core.kernel import PAN, SwingCorrection

    swing = SwingCorrection.from_config(cfg)
    action = np.array([0.0, 0.0, -0.5, 0.8], dtype=np.float32)  # a late release: a window
    env = ThrowEnv(task=2, objects="seen", cfg=cfg, basket_motion="hand", decision_lead=0.4,
                   swing_correction=True)  # fmt: skip
    plain = ThrowEnv(task=2, objects="seen", cfg=cfg, basket_motion="hand", decision_lead=0.4)
    try:
        turns, shifts = [], []
        for seed in range(6):
            env.reset(seed=seed)
            info = env.step(action)[4]
            pan_end = env.world.pb.getJointState(env.world.robot_id, env.world.arm_joints[PAN])
            assert pan_end[0] == pytest.approx(info["pan"] + info["swing_turn"], abs=0.01)
            turns.append(abs(info["swing_turn"]))
            # the release moved with it, within the bound, and the fingers opened then
            shift = info["release_shift"]
            shifts.append(abs(shift))
            assert abs(shift) <= swing.max_release_shift + 1e-12
            latency = env.draws.get("open_latency", env.open_latency)
            assert info["outcome"]["release_time"] == pytest.approx(
                info["params"]["t_r"] + latency + shift, abs=1.5 * env.world.dt
            )
            plain.reset(seed=seed)
            assert "swing_turn" not in plain.step(action)[4]
            pan_plain = plain.world.pb.getJointState(
                plain.world.robot_id, plain.world.arm_joints[PAN]
            )
            assert pan_plain[0] == pytest.approx(info["pan"], abs=0.01)
        assert max(turns) > 0.03 and max(turns) <= swing.max_turn + 1e-9
        assert max(shifts) > 0.0
        env.reset(seed=0)
        env.moving = False  # a basket at rest: nothing to correct
        assert "swing_turn" not in env.step(action)[4]
    finally:
        env.close()
        plain.close()


def test_the_swing_corrections_look_can_be_a_trackers(cfg):
    """``swing_look`` says what the correction sees: a look that shows the basket where the
    decision predicted it turns nothing and moves no release."""

    def as_decided(world, t):
        goal, velocity = env._aim
        return goal + velocity * t, velocity

    action = np.array([0.0, 0.0, -0.5, 0.8], dtype=np.float32)
    env = ThrowEnv(task=2, objects="seen", cfg=cfg, basket_motion="hand", decision_lead=0.4,
                   swing_correction=True, swing_look=as_decided)  # fmt: skip
    try:
        for seed in range(3):
            env.reset(seed=seed)
            info = env.step(action)[4]
            assert info["swing_turn"] == pytest.approx(0.0, abs=1e-9)
            assert info["release_shift"] == 0.0
    finally:
        env.close()
