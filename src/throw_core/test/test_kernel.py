"""Kernel and kinematics: limits, mappings, aiming, the DH reach against the datasheet."""

import math

import numpy as np
import pytest

from throw_core.kernel import QUINTIC_PEAK_RATE, ThrowKernel, quintic, quintic_scalar
from throw_core.kinematics import forward_kinematics


@pytest.fixture(scope="module")
def kernel(cfg):
    return ThrowKernel(cfg["robot"], cfg["throw"])


def test_random_actions_never_command_more_than_the_joint_limits(kernel):
    rng = np.random.default_rng(0)
    corners = np.array(np.meshgrid(*[[-1.0, 1.0]] * 4)).reshape(4, -1).T
    for action in np.vstack([rng.uniform(-1, 1, size=(400, 4)), corners]):
        params = kernel.params_from_action(action)
        assert params.t_r < params.tau
        times, q, qd = kernel.trajectory(params, pan=0.3, dt=1 / 240)
        assert np.max(np.abs(qd)) <= kernel.velocity_limit[1] * kernel.velocity_margin + 1e-9
        assert kernel.within_limits(q, qd)


def test_tau_is_lengthened_only_when_the_speed_limit_demands_it(kernel):
    fast = kernel.params_from_action([-1.0, 1.0, -1.0, 0.0])  # widest swing, shortest tau
    assert fast.tau_lengthened
    assert QUINTIC_PEAK_RATE * (fast.j_f - fast.j_i) / fast.tau == pytest.approx(
        kernel.velocity_margin * math.pi, rel=1e-9
    )
    slow = kernel.params_from_action([1.0, -1.0, 1.0, 0.0])  # narrowest swing, longest tau
    assert not slow.tau_lengthened and slow.tau == pytest.approx(kernel.tau_range[1])


def test_action_and_parameters_map_both_ways(kernel):
    rng = np.random.default_rng(1)
    for action in rng.uniform(-1, 1, size=(50, 4)):
        p = kernel.params_from_action(action)
        if p.tau_lengthened:
            continue
        back = kernel.action_from_params(p.j_i, p.j_f, p.tau, p.t_r)
        assert np.allclose(back, action, atol=1e-5)


@pytest.mark.parametrize("bad", [[0, 0, 0], [0, 0, 0, float("nan")], [0, 0, float("inf"), 0]])
def test_bad_actions_are_refused(kernel, bad):
    with pytest.raises(ValueError):
        kernel.params_from_action(bad)


def test_quintic_starts_and_ends_at_rest_and_peaks_mid_way():
    q, qd = quintic(-2.0, -1.0, 0.8, np.array([0.0, 0.4, 0.8]))
    assert np.allclose(q, [-2.0, -1.5, -1.0]) and np.allclose(qd[[0, 2]], 0.0)
    assert qd[1] == pytest.approx(QUINTIC_PEAK_RATE * 1.0 / 0.8)
    for t in (0.0, 0.13, 0.4, 0.77, 1.0):
        assert np.allclose(
            quintic_scalar(-2.0, -1.0, 0.8, t), [float(v) for v in quintic(-2.0, -1.0, 0.8, t)]
        )


@pytest.mark.parametrize("aim", [(1.2, 0.0), (1.0, 0.6), (1.3, -0.8), (0.9, 0.2)])
def test_pan_puts_the_aim_point_in_the_throwing_plane(kernel, aim):
    pan = kernel.pan_for_aim(aim)
    # Two hand positions of the swing span the plane together with the vertical.
    a = kernel.tcp_position(kernel.joint_positions(pan, math.radians(-140)))
    b = kernel.tcp_position(kernel.joint_positions(pan, math.radians(-60)))
    direction = (b - a)[:2] / np.linalg.norm((b - a)[:2])
    normal = np.array([-direction[1], direction[0]])
    assert abs(normal @ (np.asarray(aim) - a[:2])) < 1e-6
    assert direction @ (np.asarray(aim) - a[:2]) > 0  # thrown toward it, not away


def test_pan_has_no_seam_in_front_of_the_robot(kernel, cfg):
    """Aims sweeping across the front half-plane ask for pans that change smoothly (a seam at y = 0
    once asked the base for a 307 degree wind-up) and that the base joint can reach."""
    limit = cfg["robot"]["ur5e"]["position_limit"][0]
    for x in (0.4, 1.0, 1.5):
        pans = np.array([kernel.pan_for_aim((x, y)) for y in np.linspace(-2.0, 2.0, 401)])
        assert np.max(np.abs(np.diff(pans))) < math.radians(5)
        assert np.all(np.abs(pans) <= limit)
    assert kernel.pan_for_aim((1.0, 0.0)) == pytest.approx(kernel.forward_pan)


def test_dh_reach_matches_the_ur5e_datasheet(kernel):
    # Straight up: shoulder height + upper arm + forearm + wrist offsets (UR's 0.85 m reach is
    # measured from the shoulder axis to the wrist centre in the horizontal).
    frames = forward_kinematics(kernel.dh, [0, -math.pi / 2, 0, 0, 0, 0])
    assert frames[3][2, 3] == pytest.approx(0.1625 + 0.425 + 0.3922)
    horizontal = forward_kinematics(kernel.dh, [0, 0, 0, 0, 0, 0])
    assert abs(horizontal[4][0, 3]) == pytest.approx(0.8172, abs=1e-4)


def test_the_swing_correction_aims_at_the_basket_seen_late_and_ends_at_rest(kernel, cfg):
    from throw_core.kernel import SwingCorrection

    swing = SwingCorrection.from_config(cfg)
    params = kernel.params_from_action([0.0, 0.0, 0.0, 0.5])
    goal, velocity = np.array([1.2, 0.1, 0.0]), np.array([0.0, 0.2, 0.0])
    _, pan = kernel.aim_and_pan(goal, velocity, params.t_r)
    # the basket as predicted: no turn
    at = 0.4
    assert swing.target_pan(kernel, params.t_r, pan, goal + velocity * at, velocity, at) == (
        pytest.approx(pan, abs=1e-12)
    )
    # it stopped: the pan turns to where it stands, as the aim rule would have from the start
    stopped = goal + velocity * at
    target = swing.target_pan(kernel, params.t_r, pan, stopped, np.zeros(3), at)
    assert target == pytest.approx(kernel.aim_and_pan(stopped, np.zeros(3), params.t_r)[1])
    assert 0.0 < pan - target <= swing.max_turn
    # a turn beyond the bound is clipped to it
    far = np.array([1.2, -0.6, 0.0])
    assert swing.target_pan(kernel, params.t_r, pan, far, np.zeros(3), at) == pytest.approx(
        pan - swing.max_turn
    )
    window = swing.window(0.6)
    assert window == pytest.approx((0.6 - swing.before_release, 0.6))
    assert swing.window(swing.before_release / 2) is None  # it would begin before the kernel
    q, qd = swing.pan_at(pan, target, window, np.array([0.0, window[0], window[1], 0.9]))
    assert q == pytest.approx([pan, pan, target, target]) and qd == pytest.approx(0.0, abs=1e-12)
    peak = QUINTIC_PEAK_RATE * swing.max_turn / swing.before_release
    assert peak < kernel.velocity_limit[0]  # the largest turn stays under the pan's limit
    with pytest.raises(ValueError):
        SwingCorrection(0.0, 0.1)
