"""From a world model to throw parameters: the policy node's core (ROS-free).

The state is built by ``throw_core.state.pre_throw_state``, the function the training env uses.
The basket is predicted (constant velocity, from the tracker) to the moment the kernel will
start: the decision is taken with the arm in the ready pose, and the executor needs
``lead_time`` seconds to wind up to j_i first. Refusals say why, and never guess.

An object-aware controller (``Controller.object_aware``: the 24-D state) also reads the held
object's features, ``throw_core.state.object_features`` of what the executor measured and sent
(``ObjectMeasurement``: perception's box before the pick, the pad opening after the close, the
wrist F/T's held mass); a measurement missing is refused (``no_object_features``), never filled
in. A 19-D controller ignores them.

Waiting for a predictable moment (issue 13 item 3): with ``sigma_max`` > 0 the plan is refused
(``unpredictable_basket``, retried by the executor for ``predictable_wait`` s: throw_core.reasons
RETRIED_BY) when the basket's predicted position at the landing is too uncertain: the track's
covariance (perception's; for the IMM filter it holds the spread between its constant-velocity,
manoeuvring and stationary models, large while the basket turns, stops or starts) carried with
the constant-velocity prediction the plan aims by, from the world model's stamp to the planned
landing (``landing_sigma``). A track without a covariance is not checked.

The bounded wait for a predictable moment (``wait_settings``, config/basket_wait.yaml; the
policy node's ``basket_wait``): the basket track's positions, fed to ``observe`` with every
world model, go to throw_core.basket_wait's BasketWatch, and its ``decide`` -- the function the
training env's wait uses -- says throw now or wait (refused ``unpredictable_basket`` with why;
the executor asks again). A basket seen going to and fro is aimed at where its path takes it
(throw_core.basket_wait.effective_target), reversals included.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from throw_core import reasons
from throw_core.basket_wait import BasketWatch, WaitClock, decide, wait_target
from throw_core.envelope import Envelope
from throw_core.kernel import KernelParams, ThrowKernel
from throw_core.state import object_features, pre_throw_state

from .agents import Controller


class Refusal(ValueError):
    """The planner will not give throw parameters; ``reason`` is a throw_core.reasons code."""

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reasons.check(reason)


@dataclass
class TrackView:
    """One track of the world model as the planner sees it (base frame, sim time)."""

    id: int
    label: str
    position: np.ndarray
    velocity: np.ndarray
    stamp: float
    tracked: bool = True
    covariance: np.ndarray | None = None  # (6, 6) over (x, y, z, vx, vy, vz); None: not known
    measured: np.ndarray | None = None  # (3,) the last detection's centre at ``stamp``


@dataclass
class WorldView:
    """The world model at one stamp: its tracks and which of them is the basket."""

    stamp: float  # when the world model was last updated (sim time)
    tracks: list[TrackView] = field(default_factory=list)
    basket_id: int = 0
    basket_tracked: bool = False


@dataclass
class ObjectMeasurement:
    """What the robot measured of the object in its hand (PlanThrow's request); None = not
    measured. Base frame, metres and kilograms."""

    size: np.ndarray | None = None  # perception's box before the pick: full lengths (3,)
    grasp_width: float | None = None  # pad opening after the close
    held_mass: float | None = None  # from the wrist F/T sensor


# how each measurement is named in a refusal: the request's field and what "not measured" is there
MEASUREMENT_NAMES = {
    "size": "the perceived size (object_size all zeros)",
    "grasp_width": "the grasp width (grasp_width negative)",
    "held_mass": "the held mass (held_mass negative)",
}


@dataclass
class ThrowPlan:
    """A planned throw: the kernel parameters, where it aims and the state it was decided on."""

    params: KernelParams
    pan: float
    aim: np.ndarray
    state: np.ndarray  # 19-D, or 24-D for an object-aware controller
    goal_at_start: np.ndarray  # predicted basket centre when the kernel starts
    kernel_start: float  # sim time the kernel is planned to start
    compute_seconds: float  # wall time of this decision
    landing_sigma: float | None = None  # m, see landing_sigma (None: no covariance)
    start_slack: float = 0.0  # s the kernel may start sooner (start_slack)
    wait: str | None = None  # the wait rule's answer (basket_wait's Decision.code), None: off
    aimed_along_path: bool = False  # the aim is the wait's path or confined target (wait_target)
    near_start: int | None = None  # candidates within a refining start's reach (act_near)
    tracked_speed: float = math.nan  # m/s of the target's track, before rest_speed


def start_slack(velocity, shift_tolerance: float, lead_time: float) -> float:
    """Seconds a throw planned for a target moving at ``velocity`` (m/s, the table plane's part
    counts) may start sooner with the target no more than ``shift_tolerance`` m from where the
    plan predicted it: shift_tolerance / speed, at most ``lead_time`` (a target at rest: the
    whole lead time), 0 without a tolerance."""
    if shift_tolerance <= 0:
        return 0.0
    speed = math.hypot(float(velocity[0]), float(velocity[1]))
    if speed * lead_time <= shift_tolerance:
        return float(lead_time)
    return float(shift_tolerance / speed)


def landing_sigma(covariance, horizon: float) -> float:
    """The standard deviation (m, along its worst direction in the table plane) of a position
    predicted ``horizon`` s ahead at constant velocity from a state of this (6, 6) covariance
    over (x, y, z, vx, vy, vz): the largest eigenvalue's root of the xy block of F P F^T.
    ValueError on a malformed or non-finite covariance or a negative horizon."""
    p = np.asarray(covariance, dtype=float)
    if p.shape == (36,):
        p = p.reshape(6, 6)
    if p.shape != (6, 6) or not np.all(np.isfinite(p)):
        raise ValueError(f"covariance must be 6 x 6 finite numbers, got shape {p.shape}")
    if not horizon >= 0:
        raise ValueError(f"horizon must be >= 0 s, got {horizon!r}")
    f = np.eye(6)
    f[:3, 3:] = horizon * np.eye(3)
    xy = (f @ p @ f.T)[:2, :2]
    xy = 0.5 * (xy + xy.T)
    return float(math.sqrt(max(0.0, float(np.linalg.eigvalsh(xy).max()))))


class ThrowPlanner:
    """Turns a world model into a throw plan with the controller, or refuses with a reason code."""

    def __init__(
        self,
        cfg: dict,
        kernel: ThrowKernel,
        controller: Controller | None,
        max_age: float,
        lead_time: float,
        envelope_margin: float,
        sigma_max: float = 0.0,
        wait_settings: dict | None = None,
        shift_tolerance: float = 0.0,
        rest_speed: float = 0.0,
    ):
        """``sigma_max``: the largest landing_sigma (m) thrown at; 0 throws whatever it is.
        ``wait_settings``: config/basket_wait.yaml to wait for a predictable moment; None: off.
        ``shift_tolerance``: m the target may move if the kernel starts sooner (start_slack).
        ``rest_speed``: m/s; a target tracked slower than this is taken as at rest (its velocity
        zero in the prediction, the state, the aim and start_slack), unless the wait is on; 0:
        never."""
        self.kernel = kernel
        self.shift_tolerance = float(shift_tolerance)
        self.rest_speed = float(rest_speed)
        self.set_wait(wait_settings)
        self.sigma_max = float(sigma_max)
        self.controller = controller
        self.max_age = float(max_age)
        self.lead_time = float(lead_time)
        self.envelope_margin = float(envelope_margin)
        self.ready_shoulder = math.radians(cfg["throw"]["kernel"]["ready_shoulder_deg"])
        self.envelope = Envelope.from_config(cfg["throw"])
        self.basket_centre_height = cfg["scene"]["basket"]["size"][2] / 2

    def set_wait(self, wait_settings: dict | None) -> None:
        """Turn the wait on (with these settings, its watch starting afresh) or off (None)."""
        self.wait_settings = wait_settings
        self.watch = BasketWatch(wait_settings) if wait_settings else None
        gap = float(wait_settings["rule"]["new_throw_gap"]) if wait_settings else 2.0
        self.wait_clock = WaitClock(gap)

    def observe(self, world: WorldView) -> None:
        """Feed the basket's newest detection to the wait's watch (no-op when off): its centre at
        the track's stamp, unfiltered, as the training env feeds it. The watch fits its own lines
        between manoeuvres, and the filter's state lags each one: fed that, the to-and-fro basket's
        path was fitted to rounded reversals, its ends and speed off (87 of 100 env throws landed
        against 92, results/refine/decision_tracked). Without a measurement (None: not sent) the
        track's state, predicted to the world model's stamp."""
        if self.watch is None or not world.basket_tracked:
            return
        basket = next((t for t in world.tracks if t.id == world.basket_id), None)
        if basket is None or not basket.tracked:
            return
        if basket.measured is not None and np.all(np.isfinite(basket.measured)):
            self.watch.observe(basket.stamp, np.asarray(basket.measured, float)[:2])
            return
        position = np.asarray(basket.position, float) + np.asarray(basket.velocity, float) * (
            world.stamp - basket.stamp
        )
        self.watch.observe(world.stamp, position[:2])

    def in_envelope(self, xy, velocity=None) -> bool:
        """The throwing envelope (throw_core.envelope), widened by the planner's margin; a basket
        moving at ``velocity`` also where the training env's episodes hold one
        (Envelope.holds_moving: within the radii, inside the sector reference_time later)."""
        if self.envelope.contains(xy, self.envelope_margin):
            return True
        return velocity is not None and self.envelope.holds_moving(
            xy, velocity, self.envelope_margin
        )

    def features(self, measured: ObjectMeasurement | None) -> np.ndarray | None:
        """The held object's features for an object-aware controller (None for a 19-D one, which
        ignores the measurements); raises Refusal no_object_features naming each missing
        measurement, or bad_input for a malformed one."""
        if self.controller is None or not self.controller.object_aware:
            return None
        measured = measured or ObjectMeasurement()
        missing = [
            text for key, text in MEASUREMENT_NAMES.items() if getattr(measured, key) is None
        ]
        if missing:
            raise Refusal(
                "no_object_features",
                f"the object-aware policy ({self.controller.name}) needs what the robot measured "
                f"of the held object; the request lacks {', '.join(missing)}",
            )
        try:
            return object_features(measured.size, measured.grasp_width, measured.held_mass)
        except (TypeError, ValueError) as exc:
            raise Refusal("bad_input", str(exc)) from None

    def plan(
        self,
        world: WorldView,
        now: float,
        target_id: int = 0,
        measured: ObjectMeasurement | None = None,
        lead_time: float | None = None,
        start: tuple[float, float] | None = None,
    ) -> ThrowPlan:
        """Plan a throw at the basket (or track ``target_id``) predicted to the kernel's start,
        ``lead_time`` after ``now`` (None: this planner's whole lead, a decision at the ready
        pose), with the held object's ``measured`` features when the controller is
        object-aware; ``start``: (the shoulder's j_i the arm will be at, how far from it its
        wind-up reaches, rad) of a refining decision, which a choosing controller keeps to
        (``Controller.act_near``; None or a reach <= 0: any start). Raises Refusal when the
        inputs do not allow one."""
        started = time.perf_counter()
        if self.controller is None:
            raise Refusal("model_not_loaded", "no policy model is loaded")
        lead = self.lead_time if lead_time is None else lead_time
        if not (isinstance(lead, (int, float)) and math.isfinite(lead) and lead >= 0.0):
            raise Refusal("bad_input", f"the lead time must be a number >= 0 s, got {lead!r}")
        lead = float(lead)
        if start is not None and not all(
            isinstance(v, (int, float)) and math.isfinite(v) for v in start
        ):
            raise Refusal(
                "bad_input", f"the start's shoulder and reach must be numbers: {start!r}"
            )
        # first: a missing measurement stays missing however long the executor asks again
        features = self.features(measured)
        if not math.isfinite(now) or not math.isfinite(world.stamp):
            raise Refusal(
                "bad_input", "the clock or the world model's stamp is not a finite number"
            )
        age = now - world.stamp
        if age > self.max_age:
            raise Refusal(
                "stale_world_model",
                f"the world model is {age:.3f} s old (limit {self.max_age:.3f} s)",
            )
        wanted = target_id or world.basket_id
        basket = next((t for t in world.tracks if t.id == wanted), None)
        if basket is None:
            if target_id:
                raise Refusal("no_such_target", f"no tracked object has id {target_id}")
            raise Refusal("basket_not_tracked", "the world model has no basket")
        if not basket.tracked or (wanted == world.basket_id and not world.basket_tracked):
            raise Refusal(
                "basket_not_tracked", f"the basket (id {basket.id}) is not currently seen"
            )
        position, velocity = np.asarray(basket.position, float), np.asarray(basket.velocity, float)
        if not (np.all(np.isfinite(position)) and np.all(np.isfinite(velocity))):
            raise Refusal("bad_input", "the basket's position or velocity is not finite")
        kernel_start = now + lead
        tracked_speed = math.hypot(float(velocity[0]), float(velocity[1]))
        if self.at_rest(tracked_speed):
            # the tracker's noise on a target at rest: extrapolated over the ~2.3 s to the
            # landing, it would move the aim and make a standing basket a moving one
            velocity = np.zeros(3)
        # Poses in the world model are predicted to its stamp (the latest frame), not to each
        # track's last measurement: extrapolate from there.
        goal = position + velocity * (kernel_start - world.stamp)
        goal[2] = self.basket_centre_height
        velocity = np.array([velocity[0], velocity[1], 0.0])
        wait, along_path = None, False
        if self.watch is not None and wanted == world.basket_id:
            self.observe(world)
            decision, path, confined = self.check_wait(now, goal, lead)
            wait = decision.code
            target = wait_target(decision, path, confined, kernel_start, self.aim_lead(goal))
            if target is not None:
                xy, vxy = target
                goal = np.array([xy[0], xy[1], goal[2]])
                velocity = np.array([vxy[0], vxy[1], 0.0])
                along_path = True
        if not self.in_envelope(goal[:2], velocity[:2]):
            raise Refusal(
                "outside_envelope",
                f"the basket will be at ({goal[0]:.2f}, {goal[1]:.2f}) m, outside the "
                f"throwing envelope ({self.envelope.describe(self.envelope_margin)})",
            )
        obstacle = next((t for t in world.tracks if t.label == "obstacle" and t.tracked), None)
        state = pre_throw_state(
            self.kernel,
            self.ready_shoulder,
            goal,
            velocity,
            None if obstacle is None else np.asarray(obstacle.position, float),
            features,
        )
        near = None  # candidates within the start's reach (None: not asked, or one action)
        if start is not None and start[1] > 0.0:
            window = tuple(
                self.kernel.action_from_j_i(start[0] + side * start[1]) for side in (-1.0, 1.0)
            )
            action, near = self.controller.act_near(state, window)
        else:
            action = self.controller.act(state)
        params = self.kernel.params_from_action(action)
        aim, pan = self.kernel.aim_and_pan(goal, velocity, params.t_r)
        sigma = self.check_predictable(basket, goal, kernel_start + params.t_r - world.stamp)
        return ThrowPlan(
            params,
            pan,
            aim,
            state,
            goal,
            kernel_start,
            time.perf_counter() - started,
            sigma,
            start_slack=start_slack(velocity, self.shift_tolerance, lead),
            tracked_speed=tracked_speed,
            wait=wait,
            aimed_along_path=along_path,
            near_start=near,
        )

    def at_rest(self, tracked_speed: float) -> bool:
        """Whether a target tracked at ``tracked_speed`` m/s is planned at rest (``rest_speed``).
        Not while the wait is on: a basket people move stops only to set off again, and the
        executor's refining decision, made ~1 s later, sees it go (the hand basket's stops
        taken as at rest landed 21 of 41, results/stack_ur_task2_hand_rest)."""
        return self.watch is None and tracked_speed < self.rest_speed

    def aim_lead(self, goal) -> float:
        """s from the kernel's start to the landing as the wait assumes them (basket_wait.yaml
        rule.release_time and the kernel's nominal flight): the env's ``_aim_lead``."""
        release = float(self.wait_settings["rule"]["release_time"])
        return release + self.kernel.nominal_flight_time(math.hypot(goal[0], goal[1]))

    def check_wait(self, now: float, goal, lead: float | None = None):
        """The wait rule's answer for a decision at ``now`` whose kernel starts ``lead`` s later
        (None: the whole lead), the to-and-fro path seen and where a basket confined to a few cm
        stays (each or None); raises Refusal unpredictable_basket when it says wait."""
        path, confined = self.watch.known_motion(self.wait_settings["rule"])
        horizon = (self.lead_time if lead is None else lead) + self.aim_lead(goal)
        waited = self.wait_clock.waited(now)
        decision = decide(self.watch.cruise(), horizon, waited, self.wait_settings, path, confined)
        if not decision.throw:
            raise Refusal(
                "unpredictable_basket", f"waiting for a predictable moment: {decision.why}"
            )
        return decision, path, confined

    def check_predictable(self, basket: TrackView, goal, to_release: float) -> float | None:
        """The landing_sigma of the basket's track from the world model's stamp to the landing
        (``to_release`` s to the release, then the kernel's nominal flight to ``goal``); raises
        Refusal unpredictable_basket above ``sigma_max`` (when it is > 0), bad_input for a
        malformed covariance. None when the track carries no covariance."""
        if basket.covariance is None:
            return None
        flight = self.kernel.nominal_flight_time(math.hypot(goal[0], goal[1]))
        horizon = max(0.0, to_release) + flight
        try:
            sigma = landing_sigma(basket.covariance, horizon)
        except ValueError as exc:
            raise Refusal("bad_input", f"the basket's covariance: {exc}") from None
        if self.sigma_max > 0 and sigma > self.sigma_max:
            raise Refusal(
                "unpredictable_basket",
                f"the basket's position at the landing, {horizon:.2f} s ahead, is uncertain by "
                f"{100 * sigma:.1f} cm (limit {100 * self.sigma_max:.1f} cm): it is manoeuvring "
                "(turning, stopping or starting) or not yet tracked long enough",
            )
        return sigma
