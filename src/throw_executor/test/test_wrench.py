"""The held mass from wrist force samples (wrench.estimate_held_mass): each force turned into
base_link with the joint state nearest in time, the window's samples only, holes bridged with the
tool's velocity change, and "not measured" (None, with why) whenever the samples cannot say it.
No ROS."""

import numpy as np
import pytest

from throw_core.config import load_config
from throw_core.kernel import ThrowKernel
from throw_core.kinematics import forward_kinematics
from throw_core.state import held_mass
from throw_core.kinematics import tool_pose
from throw_executor.wrench import MAX_JOINT_GAP, WrenchRecord, estimate_held_mass

CFG = load_config()
DH = ThrowKernel(CFG["robot"], CFG["throw"]).dh
G = 9.81
DOWN = np.radians([0.0, -80.0, 100.0, -110.0, -90.0, 0.0])  # tool pointing down
TILTED = DOWN + np.radians([0.0, 0.0, 0.0, 60.0, 0.0, 0.0])  # wrist 1 turned: tool 60 deg off
STILL = np.zeros(6)
TCP = ThrowKernel(CFG["robot"], CFG["throw"]).tcp_offset


def in_tool0(q, mass):
    """The force a held ``mass`` at rest puts on the sensor, in tool0."""
    return forward_kinematics(DH, q)[-1][:3, :3].T @ np.array([0.0, 0.0, -mass * G])


def test_each_force_is_turned_with_the_joint_state_nearest_in_time():
    down, tilted = in_tool0(DOWN, 0.5), in_tool0(TILTED, 0.5)
    record = WrenchRecord(
        forces=[(0.002, down), (0.004, down), (0.006, tilted), (0.008, tilted)],
        joints=[(0.01, TILTED, STILL), (0.0, DOWN, STILL)],  # out of order: sorted by stamp
    )
    estimate = estimate_held_mass(record, DH, G, 0.0, 0.01, min_samples=4)
    assert estimate.mass == pytest.approx(0.5, abs=1e-9) and estimate.samples == 4
    # the same forces paired the other way round would not add up to the weight
    swapped = WrenchRecord(record.forces, [(0.0, TILTED, STILL), (0.01, DOWN, STILL)])
    assert abs(estimate_held_mass(swapped, DH, G, 0.0, 0.01, 4).mass - 0.5) > 0.1


def test_only_the_windows_finite_samples_with_a_near_joint_state_count():
    rate = 120.0
    stamps = np.arange(0.0, 1.0 + 1e-9, 1 / rate)
    forces = [(t, in_tool0(DOWN, 0.3)) for t in stamps]
    # outside the window (the object still on the table, the throw): other readings
    forces += [(-0.5, np.array([0.0, 0.0, 50.0])), (1.5, np.array([80.0, 0.0, 0.0]))]
    forces.append((0.5, np.array([np.nan, 0.0, 0.0])))  # a broken sample
    joints = [(t, DOWN, STILL) for t in np.arange(-1.0, 2.0, 0.01)]
    estimate = estimate_held_mass(WrenchRecord(forces, joints), DH, G, 0.0, 1.0, 10)
    assert estimate.mass == pytest.approx(0.3, abs=1e-9) and estimate.samples == len(stamps)
    # joint states only up to 0.5 s: later forces have no orientation and are not used, which
    # leaves the second half of the move without samples
    early = [joint for joint in joints if joint[0] <= 0.5]
    estimate = estimate_held_mass(WrenchRecord(forces, early), DH, G, 0.0, 1.0, 10)
    last = early[-1][0]
    assert estimate.samples == sum(1 for t in stamps if t <= last + MAX_JOINT_GAP)
    # at rest the second half's force is the first half's: bridged, the mass is right
    assert estimate.mass == pytest.approx(0.3, abs=1e-9)
    assert estimate.uncovered == pytest.approx(1.0 - last - MAX_JOINT_GAP, abs=0.011)


@pytest.mark.parametrize(
    "forces, joints, min_samples, why",
    [
        ([], [(0.0, DOWN, STILL)], 1, "no wrench samples"),
        ([(0.5, in_tool0(DOWN, 0.3))], [], 1, "no joint states"),
        (
            [(t, in_tool0(DOWN, 0.3)) for t in np.arange(0.0, 1.0, 0.01)],
            [(0.0, DOWN, STILL)],
            5,
            "fewer",
        ),
        (  # joint states without velocities cannot bridge a hole: not used
            [(0.5, in_tool0(DOWN, 0.3))],
            [(0.5, DOWN, np.zeros(3))],
            1,
            "no joint states",
        ),
    ],
)
def test_samples_that_cannot_say_the_mass_leave_it_not_measured(forces, joints, min_samples, why):
    estimate = estimate_held_mass(WrenchRecord(forces, joints), DH, G, 0.0, 1.0, min_samples)
    assert estimate.mass is None and why in estimate.why


def _quintic_move(duration: float, rate: float, mass: float):
    """A rest-to-rest quintic of every joint (0.8 rad each) from DOWN, sampled at ``rate``: the
    joint states (t, q, qd) and the exact wrist forces m (g - a) of a mass at the TCP, in tool0."""
    t = np.arange(0.0, duration + 1e-9, 1.0 / rate)
    s = t / duration
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    rate_of = (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
    delta = np.full(6, 0.8)
    qs = [DOWN + delta * v for v in shape]
    qds = [delta * v for v in rate_of]
    p = np.array([tool_pose(DH, q, TCP)[:3, 3] for q in qs])
    a = np.gradient(np.gradient(p, t, axis=0), t, axis=0)
    a[0] = a[-1] = 0.0
    forces = [
        forward_kinematics(DH, q)[-1][:3, :3].T @ (mass * (np.array([0.0, 0.0, -G]) - ai))
        for q, ai in zip(qs, a)
    ]
    return t, list(zip(t, qs, qds)), forces


@pytest.mark.parametrize("hole", [(0.3, 0.65), (1.2, 1.9), (0.0, 0.5), (1.6, 2.0)])
def test_a_hole_in_the_samples_is_bridged_by_the_tools_velocity_change(hole):
    """Samples lost while the arm speeds up or slows down (or at the window's ends): the
    estimate stays within 0.5 % where the mean of what arrived is off by more."""
    mass = 0.4
    t, joints, forces = _quintic_move(2.0, 120.0, mass)
    full = WrenchRecord(list(zip(t, forces)), joints)
    assert estimate_held_mass(full, DH, G, 0.0, 2.0, 10, TCP).mass == pytest.approx(mass, rel=1e-3)
    kept = [(ti, f) for ti, f in zip(t, forces) if not hole[0] <= ti < hole[1]]
    estimate = estimate_held_mass(WrenchRecord(kept, joints), DH, G, 0.0, 2.0, 10, TCP)
    assert estimate.mass == pytest.approx(mass, rel=5e-3)
    assert estimate.uncovered == pytest.approx(hole[1] - hole[0], abs=0.02)
    naive = held_mass(
        [forward_kinematics(DH, joints[round(ti * 120)][1])[-1][:3, :3] @ f for ti, f in kept], G
    )
    if hole[0] > 0.0 and hole[1] < 2.0:  # inside the move: the hidden acceleration biases it
        assert abs(naive - mass) > abs(estimate.mass - mass)


@pytest.mark.parametrize("window", [(0.5, 2.0), (0.0, 1.3), (0.4, 1.5)])
def test_a_window_that_starts_or_ends_in_motion_still_weighs_right(window):
    """The window need not be rest to rest: the TCP's velocity change from the first sample to
    the last is taken out. The plain mean of the same samples is off by the mean acceleration."""
    mass = 0.25
    t, joints, forces = _quintic_move(2.0, 120.0, mass)
    record = WrenchRecord(list(zip(t, forces)), joints)
    estimate = estimate_held_mass(record, DH, G, *window, 10, TCP)
    assert estimate.mass == pytest.approx(mass, rel=5e-3)
    inside = [(ti, f) for ti, f in zip(t, forces) if window[0] <= ti <= window[1]]
    naive = held_mass(
        [forward_kinematics(DH, joints[round(ti * 120)][1])[-1][:3, :3] @ f for ti, f in inside], G
    )
    assert abs(naive - mass) > 2 * abs(estimate.mass - mass)


def test_a_light_objects_noisy_estimate_is_the_envs_statistic_never_negative():
    """The env's state holds |mean force| / g (throw_core.state.held_mass): for a 10 g object
    under the sensor's noise that is a small positive mass, and so is the executor's, for the
    same samples at rest (each sample integrated over the step before it: all but the first)."""
    rng = np.random.default_rng(4)
    stamps = np.arange(0.0, 1.0 + 1e-9, 1 / 120.0)
    for mass in (0.0, 0.01, 0.03):
        forces = [(t, in_tool0(DOWN, mass) + rng.normal(0.0, 3.5, 3)) for t in stamps]
        joints = [(t, DOWN, STILL) for t in stamps]
        estimate = estimate_held_mass(WrenchRecord(forces, joints), DH, G, 0.0, 1.0, 10)
        assert estimate.mass >= 0.0
        to_base = forward_kinematics(DH, DOWN)[-1][:3, :3]
        env_statistic = held_mass([to_base @ f for _, f in forces[1:]], G)
        assert estimate.mass == pytest.approx(env_statistic, rel=1e-9)
