"""The Robotiq gripper controller's goal rules, ROS-free (gripper_controller.py adapts them).

As ros2_controllers' GripperActionController: a goal has REACHED when the opening is within
``goal_tolerance`` of it; it has STALLED (closed on an object) when the fingers have moved slower
than ``stall_velocity`` for ``stall_timeout`` short of it; both end the goal as succeeded, with
the result's ``reached_goal`` or ``stalled`` set. Feedback every ``1 / monitor_rate`` s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class GripperRules:
    """The controller's tolerances (config/robotiq_gripper_controller.yaml)."""

    stroke: float  # m, full opening between the pads
    goal_tolerance: float  # m
    stall_velocity: float  # m/s
    stall_timeout: float  # s
    monitor_rate: float  # Hz of feedback

    def refusal(self, position: float, max_effort: float) -> str | None:
        """Why a goal is rejected (None: accepted): an opening outside the stroke, or an effort
        that is not a non-negative number."""
        if not math.isfinite(position) or not 0.0 <= position <= self.stroke + 1e-9:
            return f"gripper position must lie in [0, {self.stroke:.3f}] m, got {position}"
        if not math.isfinite(max_effort) or max_effort < 0.0:
            return f"gripper max_effort must be a non-negative number, got {max_effort}"
        return None


class GripperGoalMonitor:
    """One accepted goal, fed the finger state as it comes (``update``)."""

    def __init__(self, rules: GripperRules, position: float, received: float):
        """``received``: the time the goal arrived (the stall clock starts then: the fingers do
        not move during the gripper's own latency)."""
        self.rules, self.position = rules, float(position)
        self.last_movement = float(received)
        self.next_feedback = float(received)

    def feedback_due(self, now: float) -> bool:
        """True once per feedback period."""
        if now + 1e-9 < self.next_feedback:
            return False
        self.next_feedback += 1.0 / self.rules.monitor_rate
        if self.next_feedback <= now:  # after a gap: the next one a period from now
            self.next_feedback = now + 1.0 / self.rules.monitor_rate
        return True

    def update(self, now: float, opening: float, rate: float) -> str | None:
        """``"reached"``, ``"stalled"`` or None (still going) at ``now`` with the fingers at
        ``opening`` m moving at ``rate`` m/s."""
        if abs(opening - self.position) < self.rules.goal_tolerance:
            return "reached"
        if abs(rate) > self.rules.stall_velocity:
            self.last_movement = now
        elif now - self.last_movement > self.rules.stall_timeout:
            return "stalled"
        return None
