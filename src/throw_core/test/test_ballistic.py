"""The kernel's ballistic release against forward kinematics and projectile formulas, and the
swing correction's range (the release moved to keep the decision's offset from the basket)."""

import math

import numpy as np
import pytest

from throw_core.ballistic import BallisticRelease
from throw_core.kernel import QUINTIC_PEAK_RATE, SwingCorrection, ThrowKernel, quintic
from throw_core.kinematics import forward_kinematics


@pytest.fixture(scope="module")
def kernel(cfg):
    return ThrowKernel(cfg["robot"], cfg["throw"])


@pytest.fixture(scope="module")
def ballistic(kernel, cfg):
    return BallisticRelease(kernel, cfg)


def test_the_release_is_the_hand_on_the_quintic_at_t_r_plus_the_latency(kernel, ballistic):
    params = kernel.params_from_action([0.2, -0.3, 0.1, 0.4])
    pan, latency = 0.3, 0.02
    position, velocity, t = ballistic.release(
        params.j_i, params.j_f, params.tau, params.t_r, pan, latency
    )
    assert t[0] == pytest.approx(params.t_r + latency)
    q, qd = quintic(params.j_i, params.j_f, params.tau, t[0])
    hand = kernel.tcp_position(kernel.joint_positions(pan, float(q)))
    h = 1e-6  # the hand's velocity: its derivative along the shoulder times the shoulder's speed
    ahead = kernel.tcp_position(kernel.joint_positions(pan, float(q) + h))
    assert position[0] == pytest.approx(hand, abs=1e-4)
    assert velocity[0] == pytest.approx((ahead - hand) / h * float(qd), rel=1e-3, abs=1e-3)


def test_a_seat_is_the_point_that_far_beyond_the_hand_along_the_tool_axis(kernel, ballistic):
    params = kernel.params_from_action([-0.1, 0.2, -0.2, 0.3])
    pan, latency, seat = -0.4, 0.02, 0.025
    position, velocity, t = ballistic.release(
        params.j_i, params.j_f, params.tau, params.t_r, pan, latency, seat
    )
    q, qd = quintic(params.j_i, params.j_f, params.tau, t[0])

    def held(shoulder: float) -> np.ndarray:
        flange = forward_kinematics(kernel.dh, kernel.joint_positions(pan, shoulder))[-1]
        return flange[:3, 3] + (kernel.tcp_offset + seat) * flange[:3, 2]

    h = 1e-6
    assert position[0] == pytest.approx(held(float(q)), abs=1e-4)
    assert velocity[0] == pytest.approx(
        (held(float(q) + h) - held(float(q))) / h * float(qd), rel=1e-3, abs=1e-3
    )
    # farther out along the arm, so faster than the hand
    hand_speed = np.linalg.norm(ballistic.release(*params.as_dict().values(), pan, latency)[1])
    assert np.linalg.norm(velocity[0]) > hand_speed * 1.01


def test_the_release_moves_to_land_a_seat_farther_out_where_the_trained_seat_lands(
    kernel, ballistic
):
    params = kernel.params_from_action([0.0, 0.0, 0.0, -0.4])  # released on the rising arc
    pan = kernel.forward_pan
    shape = (params.j_i, params.j_f, params.tau)

    def landing(t_r: float, seat: float) -> np.ndarray:
        return ballistic.flight(*ballistic.release(*shape, t_r, pan, None, seat)[:2])[0][0]

    aim = landing(params.t_r, 0.0)
    assert ballistic.seat_release(params, pan, 0.01, 0.01) == params.t_r  # the trained seat
    t_r = ballistic.seat_release(params, pan, 0.0, 0.025)
    # as decided, the farther seat lands centimetres long; the moved release within 2 mm
    assert np.linalg.norm(landing(params.t_r, 0.025) - aim) > 0.02
    assert np.linalg.norm(landing(t_r, 0.025) - aim) < 0.002
    assert t_r < params.t_r  # sooner: the hand still rising, a lower, slower release
    # a seat nearer the hand than trained: later
    assert ballistic.seat_release(params, pan, 0.025, 0.0) > params.t_r
    # bounded by the configured shift, and by the kernel's release range
    far = ballistic.seat_release(params, pan, 0.0, 0.5)
    assert params.t_r - far == pytest.approx(ballistic.seat_max_shift)
    for fraction in np.linspace(-1.0, 1.0, 9):
        each = kernel.params_from_action([0.0, 0.0, 0.0, fraction])
        low, high = kernel.release_fraction_range * each.tau
        for seat in (-0.1, 0.1):
            assert low <= ballistic.seat_release(each, pan, 0.0, seat) <= high


def test_the_flight_is_a_projectile_down_to_the_target_height(ballistic):
    g, z = ballistic.gravity, ballistic.target_height
    position = np.array([[0.5, 0.2, z + 0.8], [0.0, 0.0, z]])
    velocity = np.array([[2.0, 0.0, 0.0], [1.0, 1.0, 3.0]])
    land, time = ballistic.flight(position, velocity)
    fall = math.sqrt(2 * 0.8 / g)  # dropped from 0.8 m above, no vertical speed
    up = 2 * 3.0 / g  # thrown up from the target height: back down to it
    assert time == pytest.approx([fall, up])
    assert land == pytest.approx(np.array([[0.5 + 2.0 * fall, 0.2], [up, up]]))


def test_the_along_error_is_the_landing_beyond_the_basket_where_it_will_be(kernel, ballistic):
    params = kernel.params_from_action([0.0, 0.0, 0.0, 0.5])
    pan = 0.2
    release = ballistic.release(params.j_i, params.j_f, params.tau, params.t_r, pan)
    position, velocity, t = release
    land, flight = ballistic.flight(position, velocity)
    heading = velocity[0, :2] / np.linalg.norm(velocity[0, :2])
    assert ballistic.along_error(release, land[0], np.zeros(2))[0] == pytest.approx(0.0, abs=1e-9)
    farther = land[0] + 0.1 * heading
    assert ballistic.along_error(release, farther, np.zeros(2))[0] == pytest.approx(-0.1)
    side = land[0] + 0.1 * np.array([-heading[1], heading[0]])  # beside it: no along error
    assert ballistic.along_error(release, side, np.zeros(2))[0] == pytest.approx(0.0, abs=1e-9)
    # a basket moving along the throw is met where it is at the landing
    v = 0.3 * heading
    back = land[0] - v * (t[0] + flight[0])
    assert ballistic.along_error(release, back, v)[0] == pytest.approx(0.0, abs=1e-9)


def range_case(kernel, ballistic, swing, along):
    """A throw decided at a basket moving across the throw at 0.2 m/s; the basket then seen
    ``along`` m farther along the throw than predicted. Returns (params, pan, latency,
    decided, seen, seen_at, turn)."""
    params = kernel.params_from_action([0.0, 0.0, 0.0, 0.3])
    latency = 0.02
    goal = np.array([1.2, 0.1, 0.0])
    velocity = np.array([0.0, 0.2, 0.0])
    _, pan = kernel.aim_and_pan(goal, velocity, params.t_r)
    _, v, _ = ballistic.release(params.j_i, params.j_f, params.tau, params.t_r, pan, latency)
    heading = v[0, :2] / np.linalg.norm(v[0, :2])
    seen_at = params.t_r + latency - swing.before_release
    seen = goal + velocity * seen_at
    seen[:2] += along * heading
    turn = swing.corrected(
        ballistic, params, pan, latency, (goal, velocity), (seen, velocity), seen_at, seen_at
    )
    return params, pan, latency, (goal, velocity), (seen, velocity), seen_at, turn


def test_the_release_moves_to_keep_the_decisions_range_to_the_basket_seen(kernel, ballistic, cfg):
    swing = SwingCorrection.from_config(cfg)
    assert swing.max_release_shift > 0
    # seen where predicted: the throw as decided
    params, pan, latency, _, _, _, turn = range_case(kernel, ballistic, swing, 0.0)
    assert turn.t_r == params.t_r and turn.pan == pytest.approx(pan, abs=1e-9)
    assert turn.window == pytest.approx(swing.window(params.t_r + latency))
    # seen 8 cm farther along the throw: the release moves (its landing with it), within the
    # bound, so that the landing lies where the decision's did from its basket
    params, pan, latency, decided, seen, seen_at, turn = range_case(kernel, ballistic, swing, 0.08)
    shape = (params.j_i, params.j_f, params.tau)

    def along(t_r, pan_, basket):
        return ballistic.along_error(ballistic.release(*shape, t_r, pan_, latency), *basket)[0]

    intended = along(params.t_r, pan, decided)
    at_start = (seen[0] - seen[1] * seen_at, seen[1])
    kept = along(params.t_r, turn.pan, at_start)
    moved = along(turn.t_r, turn.pan, at_start)
    assert kept == pytest.approx(intended - 0.08, abs=0.01)  # unmoved it would land 8 cm short
    assert abs(moved - intended) < 0.01
    assert 0.0 < abs(turn.t_r - params.t_r) <= swing.max_release_shift + 1e-12
    assert turn.window == pytest.approx((params.t_r + latency - swing.before_release,
                                         turn.t_r + latency))  # fmt: skip
    # far beyond what the bound can reach: the bound
    _, _, _, _, _, _, far = range_case(kernel, ballistic, swing, 1.0)
    assert abs(far.t_r - params.t_r) == pytest.approx(swing.max_release_shift)
    # without the decision's basket the range is not known: the release stays
    unknown = swing.corrected(ballistic, params, pan, latency, None, seen, seen_at, seen_at)
    assert unknown.t_r == params.t_r and unknown.pan == pytest.approx(turn.pan, abs=0.02)
    # without a shift allowed, the pan alone turns
    pan_only = SwingCorrection(swing.before_release, swing.max_turn)
    _, _, _, _, _, _, alone = range_case(kernel, ballistic, pan_only, 0.08)
    assert alone.t_r == params.t_r


def test_a_moved_release_never_makes_the_turn_faster_than_the_pans_limit(kernel, ballistic, cfg):
    swing = SwingCorrection.from_config(cfg)
    slow = SwingCorrection(swing.before_release, swing.max_turn, swing.max_release_shift, 1.0)
    for along in (-0.3, -0.1, 0.1, 0.3):
        params, pan, latency, decided, seen, seen_at, turn = range_case(
            kernel, ballistic, slow, along
        )
        duration = turn.window[1] - turn.window[0]
        assert QUINTIC_PEAK_RATE * abs(turn.pan - pan) <= 1.0 * duration + 1e-9
        # and the release stays within the kernel's release range
        low, high = kernel.release_fraction_range * params.tau
        assert low - 1e-12 <= turn.t_r <= high + 1e-12
    with pytest.raises(ValueError):
        SwingCorrection(0.25, 0.3, 0.25)  # a shift as long as the window
