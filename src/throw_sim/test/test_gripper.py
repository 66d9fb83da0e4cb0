"""The gripper controller's goal rules (throw_sim.gripper), ROS-free."""

import math

import pytest

from throw_core.parameters import node_defaults
from throw_sim.gripper import GripperGoalMonitor, GripperRules
from throw_sim.gripper_controller import SPECS

RULES = GripperRules(
    stroke=0.14, goal_tolerance=0.002, stall_velocity=0.001, stall_timeout=1.0, monitor_rate=20.0
)


def test_the_config_file_gives_every_parameter_within_its_range():
    defaults = node_defaults("robotiq_gripper_controller", SPECS)
    assert defaults["stall_timeout"] == 1.0 and defaults["goal_tolerance"] == 0.002


@pytest.mark.parametrize(
    "position, effort, why",
    [
        (math.nan, 10.0, "position"),
        (-0.001, 10.0, "position"),
        (0.15, 10.0, "position"),
        (0.07, -1.0, "max_effort"),
        (0.07, math.inf, "max_effort"),
    ],
)
def test_goals_outside_the_stroke_or_with_a_bad_effort_are_refused(position, effort, why):
    assert why in RULES.refusal(position, effort)


def test_goals_within_the_stroke_are_taken():
    assert RULES.refusal(0.0, 0.0) is None and RULES.refusal(0.14, 125.0) is None


def test_a_close_reaches_its_goal_when_within_tolerance():
    monitor = GripperGoalMonitor(RULES, 0.0, received=10.0)
    assert monitor.update(10.1, 0.14, 0.0) is None  # the latency: not moving yet, not stalled
    assert monitor.update(10.3, 0.05, -0.3) is None
    assert monitor.update(10.5, 0.0015, -0.3) == "reached"


def test_fingers_stopped_short_of_the_goal_stall_after_the_timeout():
    monitor = GripperGoalMonitor(RULES, 0.0, received=10.0)
    assert monitor.update(10.2, 0.10, -0.3) is None  # closing: its last motion
    assert monitor.update(10.3, 0.06, 0.0) is None  # on the object
    assert monitor.update(11.19, 0.06, 0.0) is None  # not yet the timeout after the last motion
    assert monitor.update(11.21, 0.06, 0.0) == "stalled"


def test_feedback_comes_once_a_period_and_picks_up_after_a_gap():
    monitor = GripperGoalMonitor(RULES, 0.0, received=0.0)
    due = [t for t in (0.0, 0.01, 0.05, 0.07, 0.10) if monitor.feedback_due(t)]
    assert due == [0.0, 0.05, 0.10]
    assert monitor.feedback_due(1.0) and not monitor.feedback_due(1.01)
    assert monitor.feedback_due(1.05)
