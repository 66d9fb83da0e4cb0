"""Why a plan or a throw did not happen: one code per cause, read by programs; messages are for
people.

The codes are the values of the ``reason`` field of PlanThrow's response and ThrowObject's result
(their constants in throw_interfaces mirror this table; a test checks that they agree). The
policy's codes pass through the executor unchanged, so a refusal keeps its cause from where it
happened. Each code names the class the full-stack evaluation counts it in (``FAILURE_CLASS``):
rewording a message can never move a throw from one class to another.
"""

from __future__ import annotations

from dataclasses import dataclass

NONE = ""  # success: no reason

# code: (meaning, the evaluation's failure class)
REASONS: dict[str, tuple[str, str]] = {
    # the policy (PlanThrow) and the checks the executor makes before it moves
    "bad_input": ("an input is not finite or malformed", "refused"),
    "model_not_loaded": ("no policy model is loaded", "other"),
    "basket_not_tracked": ("the basket (or target) is not seen now", "tracking"),
    "no_such_target": ("no track has the requested target id", "tracking"),
    "stale_world_model": ("the world model is older than its limit", "tracking"),
    "outside_envelope": ("the target will be outside the throwing envelope", "refused"),
    "no_solution": ("no throw reaches the target (analytic controller)", "refused"),
    # a decision that waits for a predictable moment (policy_node predictable_sigma_max)
    "unpredictable_basket": (
        "the basket's predicted position at the landing is too uncertain (it is manoeuvring)",
        "refused",
    ),
    # an object-aware policy never guesses what the robot did not measure of the held object
    "no_object_features": (
        "an object-aware policy is loaded and the request lacks a measured object feature "
        "(perceived size, grasp width or held mass)",
        "refused",
    ),
    # the executor's motion checks (throw_executor.planning.PlanError)
    "ik": ("no joint solution reaches a pose", "refused"),
    "limits": ("a trajectory would exceed the UR5e's joint limits", "refused"),
    "table": ("the arm or the held object would come too close to the table", "refused"),
    "obstacle": ("the arm or the held object would come too close to the obstacle", "refused"),
    "too_fast": ("the decision came too late for the wind-up", "refused"),
    # the executor's sequence
    "no_graspable_object": ("no object in the world model can be picked", "grasp"),
    "not_graspable": ("the requested object cannot be picked (width, reach, grasp pose)", "grasp"),
    "grasp_failed": ("the fingers closed on nothing", "grasp"),
    "no_joint_states": ("no (or incomplete) joint states from the robot", "other"),
    "service_unavailable": (
        "a service the executor needs is not available or did not answer",
        "other",
    ),
    "motion_failed": ("a move did not arrive within its timeout", "other"),
    "trajectory_rejected": (
        "the trajectory controller rejected a move's goal (not active, or the goal invalid for "
        "it: beyond a limit from where the arm was when it arrived)",
        "other",
    ),
    "speed_scaling": (
        "the robot's speed scaling is below 1.0: a throw would not leave as planned",
        "other",
    ),
    "cancelled": ("the client cancelled the goal", "cancelled"),
    "protective_stop": ("a protective stop ended the goal", "cancelled"),
    "internal_error": ("a bug in the executor (the arm was stopped)", "other"),
}
CODES = tuple(REASONS)
FAILURE_CLASS = {code: klass for code, (_, klass) in REASONS.items()}
# Refusals of the policy that time may lift (the next frames, a basket coming back into the
# envelope, a basket done manoeuvring): the executor asks again for as long as the named setting
# allows.
RETRIED_BY = {
    "basket_not_tracked": "transient_wait",
    "stale_world_model": "transient_wait",
    "outside_envelope": "envelope_wait",
    "unpredictable_basket": "predictable_wait",
}
# The waits whose time runs over consecutive refusals of theirs only: another answer between
# two transient refusals (seconds of waiting for a predictable basket, say) starts it anew. The
# others run from their first refusal in the decision.
CONSECUTIVE_WAITS = frozenset({"transient_wait"})


def check(code: str) -> str:
    """``code`` if it is a known reason (or NONE); a ValueError otherwise (a typo must not
    pass)."""
    if code != NONE and code not in REASONS:
        raise ValueError(f"unknown reason code {code!r}; known: {', '.join(CODES)}")
    return code


@dataclass
class Failure(Exception):
    """A refusal or failure with its code (for programs) and message (for people)."""

    reason: str
    message: str

    def __post_init__(self):
        check(self.reason)
        super().__init__(self.message)

    def __str__(self) -> str:
        return self.message
