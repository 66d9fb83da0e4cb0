"""The trajectory-limits check: crafted trajectories within the limits pass, each kind of
violation is refused with its code and the point and joint named."""

import math

import numpy as np
import pytest

from throw_core.limits import (
    JointLimits,
    check_trajectory,
    hermite_peak_position,
    hermite_peak_speed,
    hermite_position,
    hermite_velocity,
)
from throw_core.reasons import Failure

NAMES = ("j0", "j1", "j2", "j3", "j4", "j5")
TOL = {"velocity_tolerance": 1e-6, "curve_tolerance": 0.01, "start_tolerance": 1e-3}
LIMITS = JointLimits.from_arrays(
    NAMES, [2 * math.pi] * 2 + [math.pi] + [2 * math.pi] * 3, [math.pi] * 6, TOL
)
Q0 = np.zeros(6)


def ramp(joint=1, delta=1.0, duration=2.0, n=50):
    """A rest-to-rest minimum-jerk move of one joint, sampled with velocities (peak 1.875 x
    the mean speed)."""
    t = np.linspace(duration / n, duration, n)
    s = t / duration
    q = np.zeros((n, 6))
    qd = np.zeros((n, 6))
    q[:, joint] = delta * (10 * s**3 - 15 * s**4 + 6 * s**5)
    qd[:, joint] = delta * (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
    return t, q, qd


def refused(times, q, qd, code="limits", q_start=Q0):
    with pytest.raises(Failure) as caught:
        check_trajectory(LIMITS, times, q, qd, q_start, name="test")
    assert caught.value.reason == code
    return str(caught.value)


def test_the_config_holds_the_tolerances(cfg):
    limits = JointLimits.from_config(cfg)
    assert limits.joint_names == tuple(cfg["robot"]["ur5e"]["joint_names"])
    assert limits.curve_tolerance == cfg["throw"]["trajectory_limits"]["curve_tolerance"]


def test_within_the_limits_is_accepted_with_and_without_velocities():
    t, q, qd = ramp(delta=3.0, duration=2.0)  # peak 2.81 rad/s < pi
    check_trajectory(LIMITS, t, q, qd, Q0)
    check_trajectory(LIMITS, t, q, None, Q0)
    check_trajectory(LIMITS, t, q, [None] * len(t), Q0)
    # a first point at time 0 where the arm is
    check_trajectory(LIMITS, np.r_[0.0, t], np.vstack([Q0, q]), np.vstack([np.zeros(6), qd]), Q0)


def test_a_position_beyond_its_limit_names_point_and_joint():
    t, q, qd = ramp(joint=2, delta=3.3, duration=4.0)  # the elbow past +-pi
    message = refused(t, q, qd)
    first = int(np.argmax(np.abs(q[:, 2]) > math.pi))
    assert f"point {first}: j2 position" in message and "beyond" in message


def test_a_commanded_velocity_over_the_limit_names_point_and_joint():
    t, q, qd = ramp(joint=4, delta=1.0, duration=2.0)
    qd[7, 4] = math.pi * 1.001
    assert "point 7: j4 velocity" in refused(t, q, qd)
    qd[7, 4] = math.pi * (1 + 1e-7)  # rounding: within the tolerance
    check_trajectory(LIMITS, t, q, qd, Q0)


def test_an_implied_speed_between_points_over_the_limit_is_refused():
    t = np.array([0.1])
    q = np.zeros((1, 6))
    q[0, 3] = 0.4  # 4 rad/s straight from the start
    message = refused(t, q, None)
    assert "point 0: j3 would move at 4.000 rad/s" in message
    q[0, 3] = 0.3  # 3 rad/s
    check_trajectory(LIMITS, t, q, None, Q0)


def test_the_hermite_curve_between_points_is_checked_at_its_peak_to_its_tolerance():
    # 0.3 rad in 0.1 s (mean 3 rad/s) from rest to rest: the curve's speed is 6 s (1 - s) x 3,
    # 4.5 rad/s at s = 1/2
    t, q, qd = np.array([0.1]), np.zeros((1, 6)), np.zeros((1, 6))
    q[0, 5] = 0.3
    message = refused(t, q, qd)
    assert "point 0: the curve" in message and "j5 to 4.500 rad/s" in message
    check_trajectory(LIMITS, t, q, None, Q0)  # as a straight line it is within the limit
    # a peak 0.5% over the limit passes the 1% tolerance, 1.5% over does not (8 samples a
    # segment would have seen only 98% of it, and let it pass)
    for over, ok in ((1.005, True), (1.015, False)):
        q[0, 5] = math.pi * over * 0.1 / 1.5
        if ok:
            check_trajectory(LIMITS, t, q, qd, Q0)
        else:
            refused(t, q, qd)


def test_the_peak_speed_is_the_curves_maximum():
    rng = np.random.default_rng(5)
    h, q0, q1, v0, v1 = rng.uniform(0.05, 1.0, 300), *rng.normal(0, 1, (4, 300))
    s = np.linspace(0.0, 1.0, 2001)[:, None]
    dense = np.abs(hermite_velocity(s, h, q0, q1, v0, v1)).max(axis=0)
    peak = hermite_peak_speed(h, q0, q1, v0, v1)
    assert np.all(peak >= dense - 1e-12) and np.allclose(peak, dense, rtol=1e-5)


def test_hermite_helpers_match_their_end_conditions():
    h, q0, q1, v0, v1 = 0.5, 0.2, 1.0, -0.3, 0.7
    assert hermite_position(0.0, h, q0, q1, v0, v1) == pytest.approx(q0)
    assert hermite_position(1.0, h, q0, q1, v0, v1) == pytest.approx(q1)
    assert hermite_velocity(0.0, h, q0, q1, v0, v1) == pytest.approx(v0)
    assert hermite_velocity(1.0, h, q0, q1, v0, v1) == pytest.approx(v1)
    eps = 1e-6
    numeric = (
        hermite_position(0.3 + eps, h, q0, q1, v0, v1)
        - hermite_position(0.3 - eps, h, q0, q1, v0, v1)
    ) / (2 * eps * h)
    assert hermite_velocity(0.3, h, q0, q1, v0, v1) == pytest.approx(numeric, rel=1e-6)


def test_times_must_increase_and_time_zero_must_not_jump():
    t, q, qd = ramp()
    t2 = t.copy()
    t2[5] = t2[4]
    assert "point 5: time_from_start must increase" in refused(t2, q, qd)
    t2[5] = t2[4] - 0.01
    assert "point 5" in refused(t2, q, qd)
    q_jump = np.zeros((1, 6))
    q_jump[0, 1] = 0.01
    assert "j1" in refused([0.0], q_jump, None) and "jump" in refused([0.0], q_jump, None)
    assert "time_from_start" in refused([-0.1], np.zeros((1, 6)), None)


@pytest.mark.parametrize(
    "make",
    [
        lambda t, q, qd: (t, q[:, :5], qd),
        lambda t, q, qd: (t, np.where(np.arange(6) == 2, np.nan, q), qd),
        lambda t, q, qd: (np.r_[t[:-1], np.inf], q, qd),
        lambda t, q, qd: (t, q, [r if i != 3 else np.r_[r[:5], np.nan] for i, r in enumerate(qd)]),
        lambda t, q, qd: ([], np.zeros((0, 6)), None),
    ],
)
def test_malformed_trajectories_are_bad_input(make):
    t, q, qd = ramp()
    refused(*make(t, q, qd), code="bad_input")


def test_the_curve_s_peak_position_is_its_highest_sampled_one():
    rng = np.random.default_rng(4)
    h = rng.uniform(0.05, 2.0, (500, 1))
    q0, q1 = rng.uniform(-3, 3, (500, 6)), rng.uniform(-3, 3, (500, 6))
    v0, v1 = rng.uniform(-4, 4, (500, 6)), rng.uniform(-4, 4, (500, 6))
    s = np.linspace(0.0, 1.0, 4001)[:, None, None]
    sampled = np.abs(hermite_position(s, h, q0, q1, v0, v1)).max(axis=0)
    exact = hermite_peak_position(h, q0, q1, v0, v1)
    assert np.all(exact >= sampled - 1e-12) and np.allclose(exact, sampled, atol=1e-5)


def test_a_curve_that_overshoots_the_position_limit_between_its_points_is_refused():
    # both points within the limit, the second reached while already coming back: the cubic
    # between them goes past the limit (what the controller's property test found)
    limit = LIMITS.position[1]
    start = np.array([0.0, limit - 0.05, 0.0, 0.0, 0.0, 0.0])
    end = [start + [0.0, 0.04, 0.0, 0.0, 0.0, 0.0]]
    coming_back = [[0.0, -1.0, 0.0, 0.0, 0.0, 0.0]]
    with pytest.raises(Failure, match=r"curve to it from the point before takes j1 to 6\.4"):
        check_trajectory(LIMITS, [1.0], end, coming_back, start)
    check_trajectory(LIMITS, [1.0], end, [[0.0] * 6], start)  # arriving at rest: within


def test_a_trajectory_joined_mid_motion_is_checked_from_the_arms_state_then():
    """A replacement joined 1 s into a ramp: its first segment starts from where the arm is and
    how fast it moves then (the controller's point before the trajectory), not from rest at
    time 0."""
    t, q, qd = ramp(delta=3.0, duration=2.0)
    k = 25  # t[k - 1] = 1.0 s: the arm there, at the ramp's own speed
    rest_t, rest_q, rest_qd = t[k:], q[k:], qd[k:]
    check_trajectory(LIMITS, rest_t, rest_q, rest_qd, q[k - 1], joined_at=t[k - 1],
                     qd_start=qd[k - 1])  # fmt: skip
    # joined at that moment but as if the arm were at rest there: the curve to the first point
    # (0.04 s later, at 2.8 rad/s) must peak at 3.7 rad/s, over the limit
    with pytest.raises(Failure, match="the curve to it"):
        check_trajectory(LIMITS, rest_t, rest_q, rest_qd, q[k - 1], joined_at=t[k - 1])
    # a first point at or before the moment it is joined cannot be played
    with pytest.raises(Failure, match="must increase"):
        check_trajectory(LIMITS, rest_t, rest_q, rest_qd, q[k - 1], joined_at=t[k] + 0.01,
                         qd_start=qd[k - 1])  # fmt: skip
    with pytest.raises(Failure, match="velocity must be"):
        check_trajectory(LIMITS, rest_t, rest_q, rest_qd, q[k - 1], joined_at=t[k - 1],
                         qd_start=[0.0, math.nan, 0, 0, 0, 0])  # fmt: skip
