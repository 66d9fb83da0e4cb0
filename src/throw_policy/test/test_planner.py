"""The policy node's core: the same state as the training env, and a refusal for each reason."""

import numpy as np
import pytest

import throw_sim.env
from throw_core.config import load_config
from throw_core.state import OBJECT_AWARE_STATE_SIZE, STATE_SIZE
from throw_sim.env import ThrowEnv
from throw_policy.agents import AnalyticController
from throw_policy.planner import ObjectMeasurement, Refusal, ThrowPlanner, TrackView, WorldView
from throw_core.analytic import AnalyticThrower


class ObjectAwareFake(AnalyticController):
    """A stand-in for a trained object-aware model (none is needed to test the state): it reads
    the 24-D state, keeps what it was given and throws as the analytic controller."""

    name = "fake_objects"
    object_aware = True

    def __init__(self, thrower):
        super().__init__(thrower)
        self.seen = []

    def act(self, obs):
        assert len(obs) == OBJECT_AWARE_STATE_SIZE
        self.seen.append(np.array(obs))
        return super().act(obs[:STATE_SIZE])


def measured_env(monkeypatch, task, cfg):
    """An object-aware env that also hands out the raw measurements its features came from (the
    perceived box, the opening, the held mass): what the executor would send for the scene."""
    raw = []
    real = throw_sim.env.object_features

    def recording(size, grasp_width, held_mass):
        raw.append(ObjectMeasurement(np.array(size, float), float(grasp_width), float(held_mass)))
        return real(size, grasp_width, held_mass)

    monkeypatch.setattr(throw_sim.env, "object_features", recording)
    return ThrowEnv(task=task, cfg=cfg, object_aware=True), raw


@pytest.fixture(scope="module")
def setup():
    cfg = load_config()
    envs = {t: ThrowEnv(task=t, cfg=cfg) for t in (1, 2, 3)}
    kernel = envs[1].kernel
    controller = AnalyticController(AnalyticThrower.from_config(kernel, cfg))
    yield cfg, envs, kernel, controller
    for e in envs.values():
        e.close()


def waiting_planner(setup):
    """A planner with the wait for a predictable moment (config/basket_wait.yaml) and the
    stack's lead."""
    from throw_core.basket_wait import load_wait_settings

    cfg, _, kernel, controller = setup
    return ThrowPlanner(
        cfg,
        kernel,
        controller,
        max_age=0.2,
        lead_time=1.15,
        envelope_margin=0.05,
        wait_settings=load_wait_settings(cfg),
    )


def view_of(env, stamp=10.0):
    """The world model a perfect perception would give of the env's scene."""
    w = env.world
    tracks = [TrackView(1, "basket", w.basket_centre(), w.basket_velocity(), stamp)]
    if w.obstacle_centre() is not None:
        tracks.append(TrackView(2, "obstacle", w.obstacle_centre(), np.zeros(3), stamp))
    return WorldView(stamp=stamp, tracks=tracks, basket_id=1, basket_tracked=True)


@pytest.mark.parametrize("task", [1, 2, 3])
def test_the_planner_builds_the_envs_state_for_the_same_scene(setup, task):
    cfg, envs, kernel, controller = setup
    planner = ThrowPlanner(
        cfg, kernel, controller, max_age=0.2, lead_time=0.0, envelope_margin=0.05
    )
    for seed in range(5):
        obs, _ = envs[task].reset(seed=seed)
        plan = planner.plan(view_of(envs[task]), now=10.0)
        assert np.array_equal(plan.state, obs)
        assert np.array_equal(plan.state, obs) and plan.params.t_r < plan.params.tau


def test_start_slack_is_the_time_the_basket_takes_to_move_the_tolerance():
    from throw_policy.planner import start_slack

    assert start_slack([0.0, 0.0, 0.0], 0.005, 1.15) == 1.15  # at rest: the whole lead time
    assert start_slack([0.003, 0.0, 0.0], 0.005, 1.15) == 1.15  # 3.5 mm over the lead time
    assert start_slack([0.0, 0.25, 0.0], 0.005, 1.15) == pytest.approx(0.02)
    assert start_slack([0.03, 0.04, 0.5], 0.005, 1.15) == pytest.approx(0.1)  # z does not count
    assert start_slack([0.0, 0.0, 0.0], 0.0, 1.15) == 0.0  # no tolerance: never sooner


def test_the_plan_carries_the_start_slack_of_its_basket(setup):
    cfg, envs, kernel, controller = setup
    planner = ThrowPlanner(
        cfg, kernel, controller, 0.2, lead_time=1.15, envelope_margin=0.05, shift_tolerance=0.005
    )
    envs[1].reset(seed=0)
    assert planner.plan(view_of(envs[1]), now=10.0).start_slack == 1.15
    envs[2].reset(seed=0)
    speed = np.linalg.norm(envs[2].world.basket_velocity()[:2])
    assert speed > 0.04
    plan = planner.plan(view_of(envs[2]), now=10.0)
    assert plan.start_slack == pytest.approx(0.005 / speed)


def test_a_basket_tracked_slower_than_rest_speed_is_planned_at_rest_with_the_envs_state(setup):
    """A standing basket whose track carries the tracker's noise (8 mm/s): with rest_speed it is
    the env's standing basket (the same state, the whole lead as slack); without, or a basket
    moving faster than rest_speed, it keeps its velocity."""
    cfg, envs, kernel, controller = setup
    obs, _ = envs[1].reset(seed=3)
    view = view_of(envs[1])
    noisy = TrackView(1, "basket", view.tracks[0].position, np.array([0.006, -0.0053, 0.0]), 10.0)
    view = WorldView(stamp=10.0, tracks=[noisy], basket_id=1, basket_tracked=True)

    def planner(rest_speed):
        return ThrowPlanner(
            cfg, kernel, controller, 0.2, lead_time=1.15, envelope_margin=0.05,
            shift_tolerance=0.005, rest_speed=rest_speed,
        )  # fmt: skip

    at_rest = planner(0.02).plan(view, now=10.0)
    assert at_rest.tracked_speed == pytest.approx(np.hypot(0.006, 0.0053))
    assert at_rest.start_slack == 1.15
    assert np.allclose(at_rest.goal_at_start[:2], noisy.position[:2])
    assert np.array_equal(at_rest.state, obs)  # the env's standing basket
    moving = planner(0.0).plan(view, now=10.0)  # off: the noise is a velocity
    assert moving.start_slack < 1.15
    assert np.allclose(moving.goal_at_start[:2], noisy.position[:2] + noisy.velocity[:2] * 1.15)
    # with the wait on (a basket people move: its stops end), the refining decision judges it
    waiting = waiting_planner(setup)
    waiting.shift_tolerance, waiting.rest_speed = 0.005, 0.02
    assert not waiting.at_rest(at_rest.tracked_speed) and planner(0.02).at_rest(0.0079)
    # a basket moving faster than rest_speed keeps its velocity
    envs[2].reset(seed=0)
    fast = planner(0.02).plan(view_of(envs[2]), now=10.0)
    assert fast.start_slack < 1.15 and fast.tracked_speed > 0.04


def test_a_moving_basket_is_predicted_to_the_kernel_start(setup):
    cfg, envs, kernel, controller = setup
    envs[2].reset(seed=4)
    view = view_of(envs[2])
    planner = ThrowPlanner(
        cfg, kernel, controller, max_age=0.2, lead_time=1.5, envelope_margin=0.3
    )
    plan = planner.plan(view, now=10.05)
    expected = view.tracks[0].position + view.tracks[0].velocity * 1.55
    assert np.allclose(
        plan.goal_at_start[:2], expected[:2]
    ) and plan.kernel_start == pytest.approx(11.55)
    # a request's own lead (the executor's refining decision): predicted that far, no farther,
    # and a target at rest gets all of that lead as its slack
    short = planner.plan(view, now=10.05, lead_time=0.4)
    expected = view.tracks[0].position + view.tracks[0].velocity * 0.45
    assert np.allclose(short.goal_at_start[:2], expected[:2])
    assert short.kernel_start == pytest.approx(10.45)
    tolerant = ThrowPlanner(
        cfg, kernel, controller, 0.2, lead_time=1.15, envelope_margin=0.05, shift_tolerance=0.005
    )
    envs[1].reset(seed=0)
    assert tolerant.plan(view_of(envs[1]), now=10.0, lead_time=0.4).start_slack == 0.4
    for bad in (-0.1, float("nan"), float("inf")):
        with pytest.raises(Refusal) as refused:
            planner.plan(view, now=10.05, lead_time=bad)
        assert refused.value.reason == "bad_input" and "lead time" in str(refused.value)


def test_a_refining_start_goes_to_the_controller_as_a_window_of_j_i_in_action_units(setup):
    """PlanThrow start_shoulder, start_reach: the planner hands a choosing controller the j_i
    window [shoulder - reach, shoulder + reach] in action units (act_near) and the plan says how
    many candidates lay there; no start (or a reach of 0) asks ``act``; a start that is not a
    number is refused as bad_input."""
    cfg, envs, kernel, controller = setup

    class Choosing(AnalyticController):
        windows = []

        def act_near(self, obs, window):
            self.windows.append(window)
            return self.act(obs), 7

    chooser = Choosing(AnalyticThrower.from_config(kernel, cfg))
    planner = ThrowPlanner(cfg, kernel, chooser, 0.2, lead_time=1.15, envelope_margin=0.05)
    envs[2].reset(seed=0)
    view = view_of(envs[2])
    shoulder, reach = -2.4, 0.1
    plan = planner.plan(view, now=10.0, lead_time=0.4, start=(shoulder, reach))
    ((low, high),) = chooser.windows
    assert kernel.params_from_action([low, 0, 0, 0]).j_i == pytest.approx(shoulder - reach)
    assert kernel.params_from_action([high, 0, 0, 0]).j_i == pytest.approx(shoulder + reach)
    assert plan.near_start == 7
    assert planner.plan(view, now=10.0, lead_time=0.4, start=(shoulder, 0.0)).near_start is None
    assert planner.plan(view, now=10.0).near_start is None and len(chooser.windows) == 1
    for bad in ((float("nan"), 0.1), (shoulder, float("inf"))):
        with pytest.raises(Refusal) as refused:
            planner.plan(view, now=10.0, lead_time=0.4, start=bad)
        assert refused.value.reason == "bad_input"


def test_refusals_each_say_why(setup):
    cfg, envs, kernel, controller = setup
    envs[1].reset(seed=1)
    good = view_of(envs[1])
    planner = ThrowPlanner(
        cfg, kernel, controller, max_age=0.2, lead_time=0.0, envelope_margin=0.05
    )
    cases = [
        (ThrowPlanner(cfg, kernel, None, 0.2, 0.0, 0.05), good, 10.0, 0, "model_not_loaded"),
        (planner, good, 10.5, 0, "stale_world_model"),
        (planner, WorldView(stamp=10.0, tracks=[], basket_id=0), 10.0, 0, "basket_not_tracked"),
        (
            planner,
            WorldView(
                stamp=10.0,
                tracks=[
                    TrackView(
                        1, "basket", good.tracks[0].position, np.zeros(3), 9.0, tracked=False
                    )
                ],
                basket_id=1,
                basket_tracked=False,
            ),
            10.0,
            0,
            "basket_not_tracked",
        ),
        (planner, good, 10.0, 9, "no_such_target"),
        (
            planner,
            WorldView(
                stamp=10.0,
                tracks=[TrackView(1, "basket", np.array([3.0, 0.0, 0.075]), np.zeros(3), 10.0)],
                basket_id=1,
                basket_tracked=True,
            ),
            10.0,
            0,
            "outside_envelope",
        ),
        (
            planner,
            WorldView(
                stamp=10.0,
                tracks=[TrackView(1, "basket", np.array([1.2, np.nan, 0.075]), np.zeros(3), 10.0)],
                basket_id=1,
                basket_tracked=True,
            ),
            10.0,
            0,
            "bad_input",
        ),
        (planner, good, float("nan"), 0, "bad_input"),
    ]
    for p, view, now, target, reason in cases:
        with pytest.raises(Refusal) as caught:
            p.plan(view, now, target)
        assert caught.value.reason == reason and str(caught.value)


@pytest.mark.parametrize("task", [1, 3])
def test_an_object_aware_planner_builds_the_envs_state_from_the_same_measurements(
    setup, monkeypatch, task
):
    cfg, _, kernel, _ = setup
    fake = ObjectAwareFake(AnalyticThrower.from_config(kernel, cfg))
    planner = ThrowPlanner(cfg, kernel, fake, max_age=0.2, lead_time=0.0, envelope_margin=0.05)
    env, raw = measured_env(monkeypatch, task, cfg)
    try:
        for seed in range(4):
            obs, _ = env.reset(seed=seed)
            assert obs.shape == (OBJECT_AWARE_STATE_SIZE,)
            plan = planner.plan(view_of(env), now=10.0, measured=raw[-1])
            assert np.array_equal(plan.state, obs)
            assert np.array_equal(fake.seen[-1], obs)  # what the controller read
            # the features are the measurements', not some other object's: a heavier one differs
            heavier = ObjectMeasurement(raw[-1].size, raw[-1].grasp_width, raw[-1].held_mass + 0.1)
            other = planner.plan(view_of(env), now=10.0, measured=heavier)
            assert other.state[-1] == pytest.approx(obs[-1] + 0.1, abs=1e-6)
            assert np.array_equal(other.state[:-1], obs[:-1])
    finally:
        env.close()


def test_an_object_aware_planner_refuses_a_missing_or_bad_measurement(setup):
    cfg, envs, kernel, controller = setup
    envs[1].reset(seed=2)
    view = view_of(envs[1])
    fake = ObjectAwareFake(AnalyticThrower.from_config(kernel, cfg))
    planner = ThrowPlanner(cfg, kernel, fake, max_age=0.2, lead_time=0.0, envelope_margin=0.05)
    good = ObjectMeasurement(np.array([0.066, 0.07, 0.12]), 0.065, 0.35)
    assert planner.plan(view, 10.0, measured=good).state.shape == (OBJECT_AWARE_STATE_SIZE,)
    missing = {
        "size": "perceived size",
        "grasp_width": "grasp width",
        "held_mass": "held mass",
    }
    for key, words in missing.items():
        lacking = ObjectMeasurement(**{**vars(good), key: None})
        with pytest.raises(Refusal) as caught:
            planner.plan(view, 10.0, measured=lacking)
        assert caught.value.reason == "no_object_features" and words in str(caught.value)
        others = [w for k, w in missing.items() if k != key]
        assert not any(w in str(caught.value) for w in others)  # names only what is missing
    with pytest.raises(Refusal) as caught:
        planner.plan(view, 10.0)  # nothing measured at all: all three named
    assert caught.value.reason == "no_object_features"
    assert all(w in str(caught.value) for w in missing.values())
    # refused as that even when the world model is stale too: asking again will not measure it
    with pytest.raises(Refusal) as caught:
        planner.plan(view, 99.0)
    assert caught.value.reason == "no_object_features"
    for bad in (
        ObjectMeasurement(np.array([0.066, np.nan, 0.12]), 0.065, 0.35),
        ObjectMeasurement(np.array([0.066, 0.07]), 0.065, 0.35),
        ObjectMeasurement(good.size, 0.065, float("inf")),
    ):
        with pytest.raises(Refusal) as caught:
            planner.plan(view, 10.0, measured=bad)
        assert caught.value.reason == "bad_input", bad
    assert len(fake.seen) == 1  # no refused request reached the controller
    # a 19-D controller ignores the measurements, missing or malformed
    plain = ThrowPlanner(cfg, kernel, controller, 0.2, 0.0, 0.05)
    for measured in (None, ObjectMeasurement(), ObjectMeasurement(np.full(3, np.nan), -1, -1)):
        assert plain.plan(view, 10.0, measured=measured).state.shape == (STATE_SIZE,)


# --- waiting for a predictable moment (issue 13 item 3) ------------------------------------
IMM_SIGMA_MAX = 0.0625  # m: policy_node.yaml's figure for the IMM (2 sigma inside the basket)


def imm_covariance(turn_rate_deg: float, seconds: float, seed: int = 0) -> np.ndarray:
    """The covariance perception's IMM tracker gives a basket seen at 30 Hz (3 mm noise) going
    0.2 m/s straight for 3 s, then turning at ``turn_rate_deg`` deg/s, after ``seconds`` s."""
    import copy
    import math

    from throw_perception.bench_tracking import detection
    from throw_perception.config import load_perception_config
    from throw_perception.tracking import WorldModel

    tracking = copy.deepcopy(load_perception_config()["tracking"])
    tracking["filter"] = dict(tracking["filter"], basket="imm")
    world, rng = WorldModel(tracking), np.random.default_rng(seed)
    std = tracking["measurement_std"]["basket"]
    p, dt, t = np.array([1.0, -0.3]), 1 / 30, 0.0
    while t < seconds:
        heading = 0.5 + max(0.0, t - 3.0) * math.radians(turn_rate_deg)
        p = p + 0.2 * np.array([math.cos(heading), math.sin(heading)]) * dt
        t += dt
        world.update([detection(p + rng.normal(0.0, 0.003, 2), std=std)], t)
    return world.basket(t).covariance


def test_landing_sigma_carries_the_velocity_uncertainty_to_the_landing():
    from throw_policy.planner import landing_sigma

    p = np.diag([1e-4, 4e-4, 0.0, 0.01**2, 0.02**2, 0.0])
    assert landing_sigma(p, 0.0) == pytest.approx(0.02)
    assert landing_sigma(p, 2.0) == pytest.approx(np.sqrt(4e-4 + 4 * 0.02**2))
    assert landing_sigma(p.reshape(36), 2.0) == landing_sigma(p, 2.0)
    for bad in (np.full((6, 6), np.nan), np.eye(3)):
        with pytest.raises(ValueError):
            landing_sigma(bad, 1.0)


def moving_view(env, covariance, stamp=10.0):
    view = view_of(env, stamp)
    view.tracks[0].covariance = covariance
    return view


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_turning_basket_is_refused_and_a_steady_one_thrown_at(setup, seed):
    cfg, envs, kernel, controller = setup
    envs[2].reset(seed=seed)
    planner = ThrowPlanner(cfg, kernel, controller, 0.2, 1.3, 0.3, sigma_max=IMM_SIGMA_MAX)
    steady = imm_covariance(90.0, 2.9, seed)  # 2.9 s of straight motion
    plan = planner.plan(moving_view(envs[2], steady), now=10.0)
    assert 0.0 < plan.landing_sigma <= IMM_SIGMA_MAX
    turning = imm_covariance(90.0, 3.5, seed)  # half a second into a 90 deg/s turn
    with pytest.raises(Refusal) as refused:
        planner.plan(moving_view(envs[2], turning), now=10.0)
    assert refused.value.reason == "unpredictable_basket"
    assert "uncertain by" in str(refused.value) and "manoeuvring" in str(refused.value)
    # off (0): the same turning basket is thrown at, its uncertainty reported
    planner.sigma_max = 0.0
    assert planner.plan(moving_view(envs[2], turning), now=10.0).landing_sigma > IMM_SIGMA_MAX


def test_the_landing_horizon_runs_from_the_stamp_to_the_nominal_landing(setup):
    cfg, envs, kernel, controller = setup
    envs[2].reset(seed=3)
    velocity_only = np.diag([0.0, 0.0, 0.0, 0.01**2, 0.01**2, 0.0])
    planner = ThrowPlanner(cfg, kernel, controller, 0.2, 1.3, 0.3)
    plan = planner.plan(moving_view(envs[2], velocity_only, stamp=9.9), now=10.0)
    flight = kernel.nominal_flight_time(np.hypot(*plan.goal_at_start[:2]))
    horizon = plan.kernel_start + plan.params.t_r - 9.9 + flight
    assert plan.landing_sigma == pytest.approx(0.01 * horizon)
    # without a covariance (a world view that does not carry one) nothing is checked
    assert planner.plan(view_of(envs[2]), now=10.0).landing_sigma is None


def test_the_wait_refuses_a_manoeuvring_basket_and_aims_a_to_and_fro_one_along_its_path(setup):
    """policy_node basket_wait: the planner feeds its watch from the world models and refuses
    (unpredictable_basket, saying why) until the rule of throw_core.basket_wait says throw; a
    basket seen going to and fro is aimed where its path takes it, past its reversal."""
    from throw_core.basket_motion import basket_travel

    planner = waiting_planner(setup)
    cfg, _, kernel, _ = setup
    speed, half = 0.2, 0.3  # runs of 3 s; stands 1 s, then reverses at 2.5, 5.5, 8.5 s ...

    def world(t):
        x, sign = basket_travel(speed, half, max(0.0, t - 1.0))
        position = np.array([1.0 + x, 0.2, 0.1])
        velocity = np.array([sign * speed if t > 1.0 else 0.0, 0.0, 0.0])
        return WorldView(t, [TrackView(1, "basket", position, velocity, t)], 1, True)

    rng = np.random.default_rng(0)
    answers = {}
    for k in range(int(7.0 * 30)):
        t = k / 30
        w = world(t)
        w.tracks[0].position = w.tracks[0].position + np.r_[rng.normal(0, 0.003, 2), 0.0]
        planner.observe(w)
        if k % 3 == 0 and t > 2.9:
            try:
                answers[round(t, 1)] = planner.plan(w, now=t).wait
            except Refusal as exc:
                assert exc.reason == "unpredictable_basket"
                answers[round(t, 1)] = "refused: " + str(exc)
    # just after the first reversal: waits for the path's other end
    assert answers[3.2].startswith("refused") and "turned back" in answers[3.2]
    # after the second: thrown, aimed along the path
    assert answers[6.5] == "path"
    plan = planner.plan(world(7.0), now=7.0)
    assert plan.aimed_along_path  # the executor's swing correction leaves this aim alone
    landing = 7.0 + 1.15 + planner.aim_lead(plan.goal_at_start)
    x, _ = basket_travel(speed, half, landing - 1.0)  # reversed at 8.5 s, before the landing
    assert (
        np.linalg.norm(
            plan.aim[:2]
            - kernel.aim_point(plan.goal_at_start, plan.state[8:11], plan.params.t_r)[:2]
        )
        < 1e-6
    )
    expected = np.array([1.0 + x, 0.2])
    nominal = plan.goal_at_start[:2] + plan.state[8:10] * planner.aim_lead(plan.goal_at_start)
    assert np.linalg.norm(nominal - expected) < 0.03


def test_a_moving_basket_is_thrown_at_wherever_the_env_trains_one_and_refused_beyond(setup):
    """The env's Task 2 baskets come in from beside the sector (sample_episode checks the
    sector reference_time on, not at the kernel's start): the planner plans every one of them,
    and still refuses one that is leaving the sector or standing beside it."""
    cfg, envs, kernel, controller = setup
    planner = ThrowPlanner(cfg, kernel, controller, 0.2, lead_time=0.0, envelope_margin=0.05)
    beside = 0
    for seed in range(200):
        obs, _ = envs[2].reset(seed=seed)
        view = view_of(envs[2])
        beside += not planner.envelope.contains(view.tracks[0].position[:2], 0.05)
        assert np.array_equal(planner.plan(view, now=10.0).state, obs)
    assert beside > 0  # some of them: what the sector alone refused
    # at 50 deg, 1.2 m out: beside the sector; heading in, thrown at; heading out or at rest, not
    xy = 1.2 * np.array([np.cos(np.radians(50.0)), np.sin(np.radians(50.0))])
    inward = np.array([0.1, -0.2, 0.0])
    for velocity, thrown in ((inward, True), (-inward, False), (np.zeros(3), False)):
        view = WorldView(
            stamp=10.0,
            tracks=[TrackView(1, "basket", np.array([*xy, 0.075]), velocity, 10.0)],
            basket_id=1,
            basket_tracked=True,
        )
        if thrown:
            planner.plan(view, now=10.0)
        else:
            with pytest.raises(Refusal) as caught:
                planner.plan(view, now=10.0)
            assert caught.value.reason == "outside_envelope"


def test_a_wait_that_ends_in_a_refusal_goes_on_and_is_not_started_again(setup):
    """A basket that keeps manoeuvring is waited for up to the wait's bound and then thrown at
    as it is; when that throw is refused for another reason (here: the basket is beyond the
    envelope), the next request is still at the bound -- the wait does not start again from 0,
    which would refuse it as unpredictable for another whole wait (seen in the stack: the
    executor's predictable_wait ran out first)."""
    planner = waiting_planner(setup)
    bound = float(planner.wait_settings["rule"]["wait_max"])
    rng = np.random.default_rng(3)
    position, heading = np.array([2.6, 0.0, 0.1]), 0.0  # well beyond the envelope (1.45 m)
    answers = []
    for k in range(int((bound + 2.0) * 30)):
        t = k / 30
        if k % 7 == 0:  # a new heading every 0.23 s: never steady for min_age
            heading = rng.uniform(-np.pi, np.pi)
        velocity = 0.3 * np.array([np.cos(heading), np.sin(heading), 0.0])
        position = position + velocity / 30
        seen = position + np.r_[rng.normal(0, 0.003, 2), 0.0]
        w = WorldView(t, [TrackView(1, "basket", seen, velocity, t)], 1, True)
        planner.observe(w)
        if k % 3 == 0 and t > 1.0:
            try:
                planner.plan(w, now=t)
                answers.append((t, "given"))
            except Refusal as exc:
                answers.append((t, exc.reason))
    waited = [reason for t, reason in answers if t < 1.0 + bound - 0.2]
    assert waited and set(waited) == {"unpredictable_basket"}
    after = [reason for t, reason in answers if t > 1.0 + bound + 0.2]
    assert after and set(after) == {"outside_envelope"}


def test_the_wait_watches_the_basket_detections_not_the_filter_s_state(setup):
    """policy_node basket_wait feeds its watch each track's newest detection (TrackedObject
    measured_position, at the track's stamp), as the env feeds it positions with perception's
    noise: the watch fits its own lines between manoeuvres, and the filter's state lags each one
    (the to-and-fro basket in the env: 87 of 100 landed fed the state, 92 fed the detections,
    results/refine/decision_tracked.py). Through perception's own cv filter, which loses this
    basket at each reversal and starts a new track, the path is still seen. A track without a
    measurement feeds its state, predicted to the world model's stamp."""
    from throw_core.basket_motion import basket_travel
    from throw_perception import WorldModel
    from throw_perception.bench_tracking import detection
    from throw_perception.config import load_perception_config
    from throw_perception.tracking import named_basket

    tracking = load_perception_config()["tracking"]
    speed, half = 0.2, 0.3  # as in the test above: reverses at 2.5, 5.5, 8.5 s
    planner = waiting_planner(setup)
    model = WorldModel(tracking)
    rng = np.random.default_rng(0)
    answers = {}
    for k in range(int(7.0 * 30)):
        t = k / 30
        x, _ = basket_travel(speed, half, max(0.0, t - 1.0))
        seen = np.array([1.0 + x, 0.2, 0.075]) + np.r_[rng.normal(0, 0.003, 2), 0.0]
        tracks = model.update([detection(seen, std=0.004)], t)
        track = named_basket(tracks)  # the basket perception_node names
        view = TrackView(
            track.id, "basket", track.position, track.velocity, track.last_seen,
            measured=track.measured,
        )  # fmt: skip
        w = WorldView(t, [view], track.id, True)
        planner.observe(w)
        assert planner.watch.t[-1] == t and np.array_equal(planner.watch.xy[-1], seen[:2])
        if k % 3 == 0 and t > 2.9:
            try:
                answers[round(t, 1)] = planner.plan(w, now=t).wait
            except Refusal as exc:
                assert exc.reason == "unpredictable_basket"
                answers[round(t, 1)] = "refused"
    assert answers[3.2] == "refused" and answers[6.5] == "path"
    # no measurement: the state, predicted from the track's stamp to the world model's
    state = TrackView(1, "basket", np.array([1.2, 0.1, 0.075]), np.array([0.2, 0.0, 0.0]), 8.0)
    planner.observe(WorldView(8.1, [state], 1, True))
    assert planner.watch.t[-1] == 8.1
    np.testing.assert_allclose(planner.watch.xy[-1], [1.22, 0.1])
