"""The joint trajectory controller's goal rules, without ROS (throw_sim.jtc)."""

import numpy as np
import pytest

from throw_sim import jtc

JOINTS = ["a", "b"]


def _defaults():
    return jtc.Tolerances(np.array([0.2, 0.2]), np.array([0.1, 0.1]), np.array([0.2, 0.2]), 0.0)


def test_a_goal_tolerance_of_zero_keeps_the_default_and_minus_one_erases_it():
    tol, why = jtc.resolve_tolerances(
        _defaults(), JOINTS, [("a", -1.0, 0.0)], [("b", 0.05, -1.0)], 0.5
    )
    assert why is None
    assert tol.path.tolist() == [0.0, 0.2]
    assert tol.goal.tolist() == [0.1, 0.05]
    assert tol.goal_velocity.tolist() == [0.2, 0.0]
    assert tol.goal_time == 0.5


@pytest.mark.parametrize(
    "path, goal, goal_time",
    [
        ([("c", 0.1, 0.0)], [], 0.0),  # unknown joint
        ([], [("a", -2.0, 0.0)], 0.0),  # illegal negative
        ([], [], -3.0),
    ],
)
def test_a_bad_tolerance_falls_back_to_all_the_defaults(path, goal, goal_time):
    defaults = _defaults()
    tol, why = jtc.resolve_tolerances(defaults, JOINTS, path, goal, goal_time)
    assert tol is defaults and why


def test_the_monitor_aborts_off_the_path_succeeds_at_the_goal_and_times_out():
    tol = jtc.Tolerances(np.array([0.2, 0.2]), np.array([0.1, 0.1]), np.array([0.2, 0.2]), 0.3)
    monitor = jtc.GoalMonitor(tol, end_time=1.0)
    assert monitor.update(0.5, False, [0.1, 0.0], [1.0, 1.0]) is None
    assert monitor.update(0.6, False, [0.0, -0.25], [0.0, 0.0])[0] == jtc.PATH_TOLERANCE_VIOLATED
    monitor = jtc.GoalMonitor(tol, end_time=1.0)
    assert monitor.update(1.0, True, [0.05, 0.0], [0.0, 0.1])[0] == jtc.SUCCESSFUL
    monitor = jtc.GoalMonitor(tol, end_time=1.0)
    monitor.first = False
    assert monitor.update(1.2, True, [0.15, 0.0], [0.0, 0.0]) is None  # still waiting
    assert monitor.update(1.2, True, [0.0, 0.0], [0.5, 0.0]) is None  # still moving
    code, message = monitor.update(1.31, True, [0.15, 0.0], [0.0, 0.0])
    assert code == jtc.GOAL_TOLERANCE_VIOLATED and "exceeding by 0.31" in message


def test_goal_time_zero_waits_as_long_as_it_takes():
    monitor = jtc.GoalMonitor(_defaults(), end_time=1.0)
    monitor.first = False
    assert monitor.update(100.0, True, [0.5, 0.0], [0.0, 0.0]) is None


def test_check_goal_names_the_first_problem_with_its_code():
    p = jtc.GoalPoint
    with pytest.raises(jtc.GoalRefused) as info:
        jtc.check_goal(["a"], [p(1.0, [0.0])], 0.0, 5.0, JOINTS)
    assert info.value.code == jtc.INVALID_JOINTS
    with pytest.raises(jtc.GoalRefused) as info:
        jtc.check_goal(JOINTS, [p(1.0, [0.0, 0.0])], 3.0, 5.0, JOINTS)
    assert info.value.code == jtc.OLD_HEADER_TIMESTAMP
    jtc.check_goal(JOINTS, [p(1.0, [0.0, 0.0])], 4.5, 5.0, JOINTS)  # still running: taken
    with pytest.raises(jtc.GoalRefused) as info:
        jtc.check_goal(JOINTS, [p(1.0, [0.0, 0.0], [0.0])], 0.0, 5.0, JOINTS)
    assert info.value.code == jtc.INVALID_GOAL and "Mismatch" in str(info.value)


def test_a_goal_stamped_in_the_past_is_joined_now_and_one_of_zero_or_ahead_is_not():
    assert jtc.join(0.0, 5.0) is None  # zero: starts on arrival
    assert jtc.join(5.5, 5.0) is None  # ahead: starts then
    assert jtc.join(4.2, 5.0) == 5.0  # begun: joined now


def test_a_replacement_joined_mid_swing_goes_on_from_the_arms_state_without_a_jump(cfg):
    """A pan turn sent while a ramp plays (a stamp in the past): the follower goes from where the
    arm is and how fast it moves to the new points, its setpoints continuous; the same points
    from rest at the join are refused."""
    from throw_sim.sim_runner import CommandError, TrajectoryFollower

    arm = cfg["robot"]["ur5e"]
    follower = TrajectoryFollower(arm["joint_names"], np.asarray(arm["position_limit"]),
                                  np.asarray(arm["velocity_limit"]),
                                  cfg["throw"]["trajectory_limits"])  # fmt: skip
    t = np.linspace(0.01, 1.0, 100)
    s = t / 1.0
    q = np.zeros((100, 6))
    qd = np.zeros((100, 6))
    q[:, 1] = -2.5 + 1.5 * (10 * s**3 - 15 * s**4 + 6 * s**5)  # the shoulder swings 1.5 rad
    qd[:, 1] = 1.5 * (30 * s**2 - 60 * s**3 + 30 * s**4)
    points = list(zip(t, q, qd))
    q_start = q[0] - qd[0] * 0.01
    follower.start(follower.validate(arm["joint_names"], points, q_start), 10.0, q_start)
    joined = 10.505  # half way: the shoulder at its fastest
    q_arm, qd_arm = follower.setpoint(joined)
    turned_q, turned_qd = q.copy(), qd.copy()
    u = np.clip((t - 0.55) / 0.3, 0, 1)
    turned_q[:, 0] = 0.2 * (10 * u**3 - 15 * u**4 + 6 * u**5)  # the pan turns 0.2 rad
    turned_qd[:, 0] = 0.2 * (30 * u**2 - 60 * u**3 + 30 * u**4) / 0.3
    ahead = t > joined - 10.0
    rest = list(zip(t[ahead], turned_q[ahead], turned_qd[ahead]))
    checked = follower.validate(arm["joint_names"], rest, q_arm, joined - 10.0, qd_arm)
    # the physics lags the join (it arrived on the pace line, ahead of the last step): until
    # then the arm goes on with the trajectory replaced, not held
    lagging = np.arange(joined - 0.1, joined, 1 / 240)
    replaced = [follower.peek(now) for now in lagging]
    follower.start(checked, 10.0, q_arm, still_before_start=True, joined=joined, qd_now=qd_arm)
    for now, (q_old, qd_old) in zip(lagging, replaced):
        q_set, qd_set = follower.setpoint(now)
        assert q_set == pytest.approx(q_old) and qd_set == pytest.approx(qd_old)
        assert qd_set[1] > 1.0  # the swing goes on
    assert follower.setpoint(joined)[0] == pytest.approx(q_arm, abs=1e-6)
    assert follower.setpoint(joined)[1] == pytest.approx(qd_arm, abs=1e-6)
    before = None
    for now in np.arange(joined, 11.0, 1 / 500):
        q_set, qd_set = follower.setpoint(now)
        if before is not None:
            assert np.max(np.abs(q_set - before)) < 3.2 / 500  # no jump: under the speed limit
        before = q_set
        assert np.all(np.abs(qd_set) <= np.asarray(arm["velocity_limit"]) * 1.01)
    assert follower.setpoint(11.0)[0] == pytest.approx(turned_q[-1], abs=1e-9)
    with pytest.raises(CommandError):  # from rest where the swinging arm is: it cannot
        follower.validate(arm["joint_names"], rest, q_arm, joined - 10.0)


def test_peeking_at_the_setpoint_ahead_leaves_the_trajectory_as_it_was(cfg):
    from throw_sim.sim_runner import TrajectoryFollower

    arm = cfg["robot"]["ur5e"]
    follower = TrajectoryFollower(arm["joint_names"], np.asarray(arm["position_limit"]),
                                  np.asarray(arm["velocity_limit"]),
                                  cfg["throw"]["trajectory_limits"])  # fmt: skip
    t = np.linspace(0.1, 1.0, 10)
    q = np.zeros((10, 6))
    q[:, 0] = np.linspace(0.05, 0.5, 10)
    follower.start(follower.validate(arm["joint_names"], list(zip(t, q, [None] * 10)),
                                     np.zeros(6)), 0.0, np.zeros(6))  # fmt: skip
    ahead = follower.peek(0.75)
    assert ahead[0][0] == pytest.approx(0.375)
    assert follower.setpoint(0.2)[0][0] == pytest.approx(0.1)  # still there after the peek
