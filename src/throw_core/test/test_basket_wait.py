"""The wait for a predictable moment against scripted basket tracks (throw_core.basket_wait)."""

import copy

import numpy as np
import pytest

from throw_core.basket_motion import basket_travel
from throw_core.basket_wait import (
    BasketWatch,
    Cruise,
    decide,
    effective_target,
    irregular,
    load_wait_settings,
    turns_back,
)

RATE = 30.0
NOISE = 0.003  # m per axis: perception's basket


@pytest.fixture(scope="module")
def settings(cfg):
    return load_wait_settings(cfg)


def watch_track(settings, track, until, seed=0, start=0.0):
    """A watch fed ``track(t) -> xy`` from ``start`` to ``until`` at 30 Hz with 3 mm noise."""
    rng = np.random.default_rng(seed)
    watch = BasketWatch(settings)
    for t in np.arange(start, until, 1.0 / RATE):
        watch.observe(float(t), np.asarray(track(t)) + rng.normal(0.0, NOISE, 2))
    return watch


def confined_of(settings, watch):
    return watch.known_motion(settings["rule"])[1]


def answer(settings, watch, horizon=1.2, waited=0.0):
    """The rule's answer as the policy node and the env ask it: the path and where a confined
    basket stays, both from the watch."""
    return decide(
        watch.cruise(), horizon, waited, settings, watch.to_and_fro(), confined_of(settings, watch)
    )


def straight(t):
    return np.array([1.0, 0.0]) + np.array([0.15, 0.1]) * t


def to_and_fro(t, speed=0.2, half=0.3):
    x, _ = basket_travel(speed, half, max(0.0, t - 1.0))  # stands 1 s, then to and fro
    return np.array([1.0 + x, 0.2])


def turning(t):
    """Cruises at 0.2 m/s along x to t = 2, turns (constant acceleration) to 0.2 m/s along y by
    t = 3, cruises along y."""
    v0, v1 = np.array([0.2, 0.0]), np.array([0.0, 0.2])
    a = (v1 - v0) / 1.0
    p2 = np.array([1.0, 0.0]) + v0 * 2.0
    if t <= 2.0:
        return np.array([1.0, 0.0]) + v0 * t
    if t <= 3.0:
        dt = t - 2.0
        return p2 + v0 * dt + 0.5 * a * dt * dt
    p3 = p2 + v0 + 0.5 * a
    return p3 + v1 * (t - 3.0)


def test_a_basket_steady_all_along_is_thrown_at_at_once(settings):
    watch = watch_track(settings, straight, 4.0)
    d = answer(settings, watch)
    assert d.throw and d.code == "steady"
    assert np.allclose(watch.cruise().velocity, [0.15, 0.1], atol=0.01)


def test_a_static_basket_is_thrown_at_at_once(settings):
    d = answer(settings, watch_track(settings, lambda t: np.array([1.2, 0.1]), 2.0))
    assert d.throw and d.code == "static"


def test_nothing_is_decided_before_the_basket_was_watched(settings):
    d = answer(settings, watch_track(settings, straight, 0.5))
    assert not d.throw and d.code == "unseen"


def test_a_turning_basket_is_waited_for_and_thrown_at_early_in_its_next_cruise(settings):
    # a first cruise completed (after a start from standing) so that "early" applies
    def track(t):
        return turning(t) if t >= 0 else turning(0.0)

    late = answer(settings, watch_track(settings, track, 1.9, start=-1.0))
    assert not late.throw  # the basket set off 1.9 s ago: late in its first cruise, or waiting
    # as the turn begins: manoeuvring. (Mid-way through this gentle turn, 0.28 m/s^2, a 0.5 s
    # stretch of it fits a line within the noise and reads as a young cruise: a known limit,
    # results/basket_wait/README.md.)
    during = answer(settings, watch_track(settings, track, 2.5, start=-1.0))
    assert not during.throw and during.code == "manoeuvring"
    # after the turn: steady again; thrown within early_max of the cruise's start
    times = np.arange(3.0, 4.5, 0.1)
    answers = [answer(settings, watch_track(settings, track, t, start=-1.0)) for t in times]
    thrown = [t for t, d in zip(times, answers) if d.throw]
    assert thrown and 3.2 <= thrown[0] <= 3.0 + settings["rule"]["early_max"] + 0.2
    assert answers[list(times).index(thrown[0])].code == "early"
    # well into the cruise (past early_max): late, waited for while irregular_wait_max has not
    # run out; with the setting (0 s) a basket seen to turn off its line is thrown at once
    patient = copy.deepcopy(settings)
    patient["rule"]["irregular_wait_max"] = 10.0
    watch = watch_track(settings, track, 4.6, start=-1.0)
    d = answer(patient, watch)
    assert not d.throw and d.code == "late"
    d = answer(settings, watch)
    assert d.throw and d.code == "irregular"


def moving_cruise(*velocities):
    """A cruise at 0.2 m/s along x after completed cruises of these velocities (m/s)."""
    vs = tuple(np.asarray(v, dtype=float) for v in velocities)
    return Cruise(
        now=10.0,
        start=9.0,
        velocity=np.array([0.2, 0.0]),
        previous=tuple(1.0 for _ in vs),
        manoeuvres=len(vs),
        observed=10.0,
        previous_velocities=vs,
    )


def test_irregular_is_a_stop_a_turn_or_a_speed_change_not_a_reversal_or_a_start(settings):
    stand = settings["rule"]["stand_speed"]
    tolerance = settings["rule"]["period_tolerance"]

    def check(*velocities):
        return irregular(moving_cruise(*velocities), stand, tolerance)

    assert not check()  # nothing seen yet
    assert not check((0.0, 0.0), (0.2, 0.0))  # set off from standing
    assert not check((0.2, 0.0), (-0.21, 0.0), (0.2, 0.01))  # to and fro at one speed
    assert check((0.2, 0.0), (0.0, 0.0))  # a stop
    assert check((0.2, 0.0), (0.0, 0.2))  # a turn of 90 deg
    assert check((0.2, 0.0), (0.3, 0.0))  # a speed change of a third


def test_a_basket_going_to_and_fro_is_predicted_through_its_reversals(settings):
    # speed 0.2 over +-0.3 m: a run lasts 3 s, the reversals at t = 2.5, 5.5, 8.5 ...
    reversed_only = answer(settings, watch_track(settings, to_and_fro, 3.2))
    assert not reversed_only.throw and reversed_only.code == "reversed"
    watch = watch_track(settings, to_and_fro, 6.5)
    path = watch.to_and_fro()
    assert path is not None
    assert path.length == pytest.approx(0.6, abs=0.02)
    assert path.speed == pytest.approx(0.2, abs=0.01)
    d = answer(settings, watch, horizon=2.5)
    assert d.throw and d.code == "path"
    for t in (7.0, 8.4, 8.9, 9.5):  # through the reversal at 8.5, up to 3 s ahead
        predicted, _ = path.state(t)
        assert np.linalg.norm(predicted - to_and_fro(t)) < 0.025, t
    # the decision's target: at the kernel's start, and a velocity that reaches the landing
    start, velocity = effective_target(path, 8.0, 1.0)
    assert np.linalg.norm(start - to_and_fro(8.0)) < 0.025
    assert np.linalg.norm(start + velocity * 1.0 - to_and_fro(9.0)) < 0.025


def test_a_basket_going_to_and_fro_over_a_few_cm_is_aimed_at_where_it_stays(settings):
    # a to-and-fro path shortened to +-2 cm (sample_episode keeps the basket in the envelope):
    # at 0.15 m/s it turns every 0.27 s, no cruise lasts; the mean of the last 3 s is where it is
    def jitter(t):
        return to_and_fro(t, speed=0.15, half=0.02)

    window = settings["rule"]["confined_window"]
    early = watch_track(settings, jitter, window - 0.2)  # watched too briefly to tell
    assert confined_of(settings, early) is None
    watch = watch_track(settings, jitter, 5.0)
    centre = confined_of(settings, watch)
    truth = np.mean([jitter(t) for t in np.arange(5.0 - window, 5.0, 0.01)], axis=0)
    assert centre is not None and np.linalg.norm(centre - truth) < 0.005
    d = answer(settings, watch, horizon=2.3)
    assert d.throw and d.code == "confined"


def test_a_basket_going_one_way_or_standing_is_not_taken_as_confined(settings):
    going = watch_track(settings, straight, 5.0)
    assert confined_of(settings, going) is None
    assert answer(settings, going).code == "steady"
    slow = watch_track(settings, lambda t: np.array([1.0, 0.0]) + np.array([0.03, 0.0]) * t, 5.0)
    assert confined_of(settings, slow) is None  # 9 cm in 3 s: over the 6 cm span
    # standing: within the span, but it never turns back; a basket at rest is the static rule's
    standing = watch_track(settings, lambda t: np.array([1.2, 0.1]), 5.0)
    assert confined_of(settings, standing) is None
    assert answer(settings, standing).code == "static"


def test_a_basket_that_stood_and_sets_off_is_not_confined_though_within_the_span(settings):
    # the hand basket's dwell, then a push: 3 s within 6 cm, but leaving (hand: such throws
    # aimed at where it stood landed 16-29 %)
    def dwell_then_go(t):
        return np.array([1.2, 0.1]) + np.array([0.2, 0.0]) * max(0.0, t - 4.8)

    leaving = watch_track(settings, dwell_then_go, 5.0)
    assert confined_of(settings, leaving) is None

    # one turn within the span (back and off again) is not yet going to and fro either
    def back_once(t):  # stands, 2.5 cm out at 0.1 m/s, then back 5 cm: one turn, 5 cm span
        x = 0.1 * min(max(t - 4.0, 0.0), 0.25) - 0.1 * max(t - 4.25, 0.0)
        return np.array([1.2 + x, 0.1])

    once = watch_track(settings, back_once, 5.0)
    assert turns_back(np.array([p for _, p in once.history]), 0.008) <= 1
    assert confined_of(settings, once) is None


def test_turns_back_counts_reversals_and_not_noise():
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 3.0, 1.0 / RATE)
    still = np.column_stack([np.full_like(t, 1.0), np.zeros_like(t)]) + rng.normal(
        0, NOISE, (len(t), 2)
    )
    assert turns_back(still, 0.008) == 0
    # a triangle wave of +-2 cm turning every 0.5 s: 5 turns in 3 s
    phase = (t % 1.0) / 1.0
    x = np.where(phase < 0.5, -0.02 + 0.08 * phase, 0.06 - 0.08 * phase)
    wave = np.column_stack([1.0 + x, 0.5 * x]) + rng.normal(0, NOISE, (len(t), 2))
    assert turns_back(wave, 0.008) == 5


def cruise_at_10_s(age, previous, previous_speeds):
    """A basket at 0.2 m/s along x, ``age`` s into its cruise at t = 10 s, watched since 0, after
    the completed cruises ``previous`` (s) at ``previous_speeds`` (m/s) along x."""
    return Cruise(
        now=10.0,
        start=10.0 - age,
        velocity=np.array([0.2, 0.0]),
        previous=previous,
        manoeuvres=len(previous),
        observed=10.0,
        previous_velocities=tuple(np.array([v, 0.0]) for v in previous_speeds),
    )


def test_early_throws_only_when_the_landing_is_near_and_short_runs_are_waited_out(settings):
    rule = settings["rule"]
    # young in a cruise after one completed moving cruise: early for the env's horizon only
    cruise = cruise_at_10_s(age=0.3, previous=(1.4, 0.9), previous_speeds=(0.0, 0.15))
    near = decide(cruise, rule["early_horizon_max"], 0.0, settings)
    assert near.throw and near.code == "early"
    far = decide(cruise, rule["early_horizon_max"] + 1.0, 0.0, settings)
    assert not far.throw and far.code == "late"
    # runs of 2 s, shorter than a 2.5 s horizon: wait for the path (periodic_early false)
    periodic = cruise_at_10_s(age=0.4, previous=(2.0, 2.0), previous_speeds=(0.2, 0.2))
    d = decide(periodic, 2.5, 0.0, settings)
    assert not d.throw and d.code == "turns_soon"
    old_rule = copy.deepcopy(settings)
    old_rule["rule"]["periodic_early"] = True
    assert decide(periodic, 2.5, 0.0, old_rule).code == "periodic_early"


def test_the_wait_is_bounded(settings):
    watch = watch_track(settings, to_and_fro, 3.2)
    bound = float(settings["rule"]["wait_max"])
    assert not answer(settings, watch, waited=bound - 0.1).throw
    d = answer(settings, watch, waited=bound)
    assert d.throw and d.code == "bound"
    refusing = copy.deepcopy(settings)
    refusing["rule"]["at_bound"] = "refuse"
    d = answer(refusing, watch, waited=bound)
    assert not d.throw and d.code == "bound" and "waited" in d.why


def test_the_watch_forgets_a_clock_that_went_back(settings):
    watch = watch_track(settings, straight, 4.0)
    watch.observe(0.5, straight(0.5))
    assert watch.cruise().observed == 0.0


def test_one_throws_requests_share_one_wait_and_a_pause_starts_a_new_one(settings):
    """WaitClock: requests a retry apart, and the executor's second (refining) decision under a
    second after its first, count from the throw's first request; one after a pause longer than
    rule.new_throw_gap (the next throw's, after a pick) starts from 0."""
    from throw_core.basket_wait import WaitClock

    gap = float(settings["rule"]["new_throw_gap"])
    clock = WaitClock(gap)
    assert clock.waited(10.0) == 0.0
    for k in range(1, 61):  # retries every 0.1 s keep it going
        assert clock.waited(10.0 + 0.1 * k) == pytest.approx(0.1 * k)
    assert clock.waited(16.0 + 0.9) == pytest.approx(6.9)  # the refining decision
    assert clock.waited(16.9 + gap + 0.5) == 0.0  # the next throw, after a pick
    assert clock.waited(16.9 + gap + 0.4) == 0.0  # a clock that went back: a new wait too
