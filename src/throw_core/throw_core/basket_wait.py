"""Waiting for a predictable moment to throw at a moving basket (ROS-free; issue 13 item 3).

The throw is decided a horizon (the wind-up lead, the release time and the flight: ~1.2 s in
the env, ~2.5 s through the stack) before the object lands, and the decision predicts the basket
at constant velocity. A basket that turns, stops or changes speed inside the horizon is missed.
When it manoeuvres cannot be foreseen from its state now, but *when in a steady stretch* the
decision falls can be chosen: a person pushing a basket cruises 0.6-3 s between manoeuvres
(config/basket_motion.yaml ``hand``), a basket pushed to and fro runs a fixed time between two
reversals. So the decision waits, bounded, for a moment early in a cruise (or, for a basket
whose runs are seen to last a fixed time, one whose run outlasts the horizon).

Two parts, one place, used by the training env (throw_sim.env, ``wait``) and the policy node
(throw_policy.planner, ``basket_wait``) alike -- the env feeds the basket's positions (the
sim's, with perception's noise added), the node its world model's basket track:

- ``BasketWatch``: positions of the basket over time in, its current cruise out: when the
  steady stretch it is in began (a constant-velocity line fits the positions since then), its
  velocity, and how long the cruises before it lasted. Nothing but positions and their times.
- ``decide``: from the cruise, the horizon and how long it has waited: throw now or wait, and
  why. Settings: config/basket_wait.yaml.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

WAIT_FILE = "basket_wait.yaml"


def load_wait_settings(cfg: dict | None = None) -> dict:
    """config/basket_wait.yaml (``cfg["basket_wait"]`` when the loaded configuration holds it)."""
    if cfg is not None and cfg.get("basket_wait"):
        return cfg["basket_wait"]
    from .config import config_dir, load_yaml

    return load_yaml(config_dir() / WAIT_FILE)


@dataclass
class Cruise:
    """The steady stretch the basket is in, as the watch sees it at ``now``."""

    now: float
    start: float  # when the stretch began (s, the watch's clock)
    velocity: np.ndarray  # (2,) m/s, the fitted line's
    previous: tuple[float, ...] = ()  # the completed cruises' durations (s), latest last
    manoeuvres: int = 0  # breaks seen in the watch's memory
    observed: float = 0.0  # s the watch has been observing
    reversed: bool = False  # the completed cruise before it ran the other way along its line
    # the completed cruises' velocities ((2,) m/s, their fitted lines'), latest last
    previous_velocities: tuple[np.ndarray, ...] = ()

    @property
    def age(self) -> float:
        """How long the basket has been steady."""
        return self.now - self.start

    @property
    def speed(self) -> float:
        """The cruise's speed (m/s)."""
        return float(np.linalg.norm(self.velocity))

    @property
    def previous_speeds(self) -> tuple[float, ...]:
        """The completed cruises' speeds (m/s), latest last."""
        return tuple(float(np.linalg.norm(v)) for v in self.previous_velocities)


@dataclass
class Decision:
    """Throw now or wait, and why (``code`` short, ``why`` a sentence for a refusal or a log)."""

    throw: bool
    code: str
    why: str


class BasketWatch:
    """Segments the basket's positions into steady stretches (see the module text).

    After each position the current stretch's samples are fitted with a constant-velocity line
    (least squares); when the mean residual of its newest ``break_window`` s is more than
    ``break_tolerance`` away from the line, the stretch has ended (the basket manoeuvres) and a
    new one begins with the newest ``restart`` s of samples. A stretch is a cruise once it is
    ``min_cruise`` s long; the durations of the completed cruises are kept (``memory`` s).
    """

    def __init__(self, settings: dict):
        s = settings["watch"] if "watch" in settings else settings
        self.memory = float(s["memory"])
        self.window = float(s["break_window"])
        self.tolerance = float(s["break_tolerance"])
        self.restart = float(s["restart"])
        self.min_cruise = float(s["min_cruise"])
        self.reset()

    def reset(self) -> None:
        """Forget everything (a new scene, or a clock that went back)."""
        self.t: list[float] = []
        self.xy: list[np.ndarray] = []
        self.first: float | None = None
        self.breaks: deque[float] = deque()
        self.cruises: deque[tuple[float, float]] = deque()  # (start, end) of completed ones
        self.lines: deque[Line] = deque()  # their fitted lines, the same order
        # every position of the last ``memory`` s (t, xy), stretches or not: ``confined``
        self.history: deque[tuple[float, np.ndarray]] = deque()
        self._velocity = np.zeros(2)

    def observe(self, t: float, xy: Sequence[float] | np.ndarray) -> None:
        """One position (m, the plane's x, y) at time t (s). A time not after the last one is
        ignored; one more than a second before it (a new episode, a clock reset) resets."""
        t = float(t)
        if self.t and t <= self.t[-1]:
            if t < self.t[-1] - 1.0:
                self.reset()
            else:
                return
        p = np.asarray(xy, dtype=float)[:2]
        if not np.all(np.isfinite(p)) or not math.isfinite(t):
            return
        if self.first is None:
            self.first = t
        self.t.append(t)
        self.xy.append(p)
        self.history.append((t, p))
        while self.history[0][0] < t - self.memory:
            self.history.popleft()
        self._check_break()
        while self.breaks and self.breaks[0] < t - self.memory:
            self.breaks.popleft()
        while self.cruises and self.cruises[0][1] < t - self.memory:
            self.cruises.popleft()
            self.lines.popleft()

    def _fit(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The stretch's line: its residuals (N, 2), velocity (2,) and times centred."""
        t = np.asarray(self.t)
        xy = np.asarray(self.xy)
        tc = t - t.mean()
        denom = float(tc @ tc)
        v = (tc @ (xy - xy.mean(axis=0))) / denom if denom > 0 else np.zeros(2)
        fitted = xy.mean(axis=0) + np.outer(tc, v)
        return xy - fitted, v, tc

    def _check_break(self):
        t = self.t
        if t[-1] - t[0] < 2 * self.window:
            if len(t) >= 2:
                _, self._velocity, _ = self._fit()
            return
        residual, v, _ = self._fit()
        self._velocity = v
        recent = np.asarray(t) >= t[-1] - self.window
        if float(np.linalg.norm(residual[recent].mean(axis=0))) <= self.tolerance:
            return
        # The stretch has ended: it was a cruise until its newest window began.
        end = t[-1] - self.window
        if end - t[0] >= self.min_cruise:
            self.cruises.append((t[0], end))
            before = [i for i, ti in enumerate(t) if ti < end]
            self.lines.append(fit_line([t[i] for i in before], [self.xy[i] for i in before]))
        self.breaks.append(t[-1])
        keep = [i for i, ti in enumerate(t) if ti >= t[-1] - self.restart]
        self.t = [t[i] for i in keep]
        self.xy = [self.xy[i] for i in keep]
        _, self._velocity, _ = self._fit() if len(self.t) >= 2 else (None, np.zeros(2), None)

    def line(self) -> "Line | None":
        """The current stretch's fitted line (None with fewer than two positions)."""
        if len(self.t) < 2:
            return None
        return fit_line(self.t, self.xy)

    def confined(
        self, window: float, span: float, turn_back: float, turns: int
    ) -> np.ndarray | None:
        """Where the basket is when it has stayed within ``span`` m (per axis, max - min) for the
        last ``window`` s, going back and forth: the mean of those positions (x, y). None when it
        has been watched for less than ``window`` s, went further, or turned back (by
        ``turn_back`` m along its widest axis: turns_back) fewer than ``turns`` times. A basket
        pushed to and fro over a path shortened to a few cm turns every few tenths of a second,
        too often for any cruise or path to be seen; it is best aimed at where it stays, as if
        at rest. One that stood (or turned once) and has just set off is within the span too,
        but it is leaving (hand: throws aimed at where such a basket stayed landed 16-29 %,
        results/refine/README.md "Session 22")."""
        if not self.history or self.history[-1][0] - self.history[0][0] < window:
            return None
        last = self.history[-1][0]
        recent = np.array([p for t, p in self.history if t >= last - window])
        if len(recent) < 2 or float((recent.max(axis=0) - recent.min(axis=0)).max()) > span:
            return None
        if turns_back(recent, turn_back) < turns:
            return None
        return recent.mean(axis=0)

    def known_motion(self, rule: dict) -> tuple["ToAndFro | None", np.ndarray | None]:
        """The to-and-fro path and where a confined basket stays (each or None), by the wait
        rule's settings (config/basket_wait.yaml ``rule``): what ``decide`` takes besides the
        cruise. The env and the policy node both ask it here."""
        path = self.to_and_fro(float(rule["period_tolerance"]))
        confined = self.confined(
            float(rule["confined_window"]),
            float(rule["confined_span"]),
            float(rule["confined_turn_back"]),
            int(rule["confined_turns"]),
        )
        return path, confined

    def to_and_fro(self, tolerance: float = 0.15, parallel: float = 0.95) -> "ToAndFro | None":
        """The basket's path when it is seen going to and fro: its two completed cruises before
        the current one and the current one run along one line at the same speed (within the
        ``tolerance`` share), each the other way (cosines below -``parallel``); the path's ends
        are where the fitted lines meet. None otherwise."""
        current = self.line()
        if current is None or len(self.lines) < 2 or self.t[-1] - self.t[0] < self.min_cruise:
            return None
        a, b = self.lines[-2], self.lines[-1]
        speeds = [float(np.linalg.norm(x.velocity)) for x in (a, b, current)]
        if min(speeds) <= 0 or (max(speeds) - min(speeds)) > tolerance * max(speeds):
            return None
        for x, y in ((a, b), (b, current)):
            cos = float(x.velocity @ y.velocity) / (
                np.linalg.norm(x.velocity) * np.linalg.norm(y.velocity)
            )
            if cos > -parallel:
                return None
        far, near = meeting(a, b), meeting(b, current)  # the end it heads for, the one it left
        if far is None or near is None:
            return None
        length = float(np.linalg.norm(far - near))
        if length <= 0.0:
            return None
        return ToAndFro(near, (far - near) / length, length, speeds[-1], current)

    def cruise(self) -> Cruise | None:
        """The current stretch (None before any position)."""
        if not self.t:
            return None
        return Cruise(
            now=self.t[-1],
            start=self.t[0],
            velocity=self._velocity.copy(),
            previous=tuple(end - start for start, end in self.cruises),
            manoeuvres=len(self.breaks),
            observed=self.t[-1] - self.first,
            reversed=self._reversed(),
            previous_velocities=tuple(x.velocity.copy() for x in self.lines),
        )

    def _reversed(self, parallel: float = 0.8) -> bool:
        current = self.line()
        if current is None or not self.lines or self.t[-1] - self.t[0] < self.window:
            return False
        last = self.lines[-1]
        a, b = float(np.linalg.norm(last.velocity)), float(np.linalg.norm(current.velocity))
        if min(a, b) <= 0:  # its speed not compared: a young cruise's is not yet accurate
            return False
        return float(last.velocity @ current.velocity) / (a * b) < -parallel


@dataclass(frozen=True)
class Line:
    """A fitted constant-velocity line: at ``t0`` at ``p0``, moving at ``velocity``."""

    t0: float
    p0: np.ndarray
    velocity: np.ndarray

    def at(self, t: float) -> np.ndarray:
        """Its position at time t."""
        return self.p0 + self.velocity * (t - self.t0)


def fit_line(times: Sequence[float], positions: Sequence[np.ndarray]) -> Line:
    """The least-squares constant-velocity line through positions (N, 2) at times (N,)."""
    t = np.asarray(times, dtype=float)
    xy = np.asarray(positions, dtype=float)
    tc = t - t.mean()
    denom = float(tc @ tc)
    v = (tc @ (xy - xy.mean(axis=0))) / denom if denom > 0 else np.zeros(2)
    return Line(float(t.mean()), xy.mean(axis=0), v)


def meeting(a: Line, b: Line) -> np.ndarray | None:
    """Where two lines of a to-and-fro path meet: the time at which their positions are closest
    (least squares), and the point midway between them then."""
    dv = a.velocity - b.velocity
    denom = float(dv @ dv)
    if denom <= 0:
        return None
    # a.at(t) - b.at(t) = c + dv t; closest at t = -(c . dv) / |dv|^2
    c = (a.p0 - a.velocity * a.t0) - (b.p0 - b.velocity * b.t0)
    t = -float(c @ dv) / denom
    return 0.5 * (a.at(t) + b.at(t))


@dataclass(frozen=True)
class ToAndFro:
    """A basket going to and fro between two ends at a constant speed (``BasketWatch.to_and_fro``):
    ``near`` the end it left last, ``axis`` the unit vector towards the other, ``length`` apart."""

    near: np.ndarray
    axis: np.ndarray
    length: float
    speed: float
    line: Line  # the current cruise's

    def state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity (2,) predicted at time t (reversing at each end)."""
        x = float((self.line.at(t) - self.near) @ self.axis)  # as if it went straight on
        period = 2 * self.length
        u = x % period
        if u <= self.length:
            return self.near + u * self.axis, self.speed * self.axis
        return self.near + (period - u) * self.axis, -self.speed * self.axis


def turns_back(positions: np.ndarray, distance: float, smoothing: int = 5) -> int:
    """How many times positions (N, 2), in time order, turned back along their widest axis by
    ``distance`` m or more from the furthest point before. Each position is first the mean of
    ``smoothing`` neighbours (3 mm of detection noise: 1.3 mm), so that noise does not turn."""
    centred = positions - positions.mean(axis=0)
    axis = np.linalg.svd(centred, full_matrices=False)[2][0]
    along = centred @ axis
    if len(along) >= smoothing:
        along = np.convolve(along, np.ones(smoothing) / smoothing, mode="valid")
    start, extreme, heading, turns = along[0], along[0], 0.0, 0
    for x in along[1:]:
        if heading == 0.0:  # not yet gone ``distance`` either way
            if abs(x - start) >= distance:
                heading, extreme = math.copysign(1.0, x - start), x
        elif (x - extreme) * heading > 0.0:
            extreme = x
        elif (extreme - x) * heading >= distance:
            turns, heading, extreme = turns + 1, -heading, x
    return turns


def effective_target(
    model: ToAndFro, kernel_start: float, lead: float
) -> tuple[np.ndarray, np.ndarray]:
    """The basket for the decision when its path is known: where it will be at the kernel's
    start, and the constant velocity that carries it from there to where it will be ``lead`` s
    later (the release and the flight: the aiming rule's lead, throw_core.kernel.aim_point), so
    that a state and an aim built at constant velocity meet it where it will really be."""
    start, _ = model.state(kernel_start)
    later, _ = model.state(kernel_start + lead)
    return start, (later - start) / max(lead, 1e-6)


def wait_target(
    decision: Decision,
    path: ToAndFro | None,
    confined: np.ndarray | None,
    kernel_start: float,
    lead: float,
) -> tuple[np.ndarray, np.ndarray] | None:
    """The basket for the decision when the watch knows better than constant velocity: along its
    to-and-fro ``path`` (effective_target), or, when ``decision`` threw for a ``confined`` basket,
    where it stays, at rest. None: the caller's constant-velocity prediction stands. The env and
    the policy node both build their target with it."""
    if path is not None:
        return effective_target(path, kernel_start, lead)
    if decision.code == "confined" and confined is not None:
        return np.asarray(confined, dtype=float), np.zeros(2)
    return None


def periodic_run(previous: tuple[float, ...], tolerance: float) -> float | None:
    """The run time of a basket whose last two completed cruises lasted the same (within the
    ``tolerance`` share): a basket pushed to and fro. None otherwise."""
    if len(previous) < 2:
        return None
    a, b = previous[-2], previous[-1]
    if abs(a - b) <= tolerance * max(a, b):
        return 0.5 * (a + b)
    return None


def irregular(cruise: Cruise, stand: float, tolerance: float, parallel: float = 0.95) -> bool:
    """Whether the basket has been seen to manoeuvre as no to-and-fro basket does: a moving
    cruise followed by a stop, by another speed (beyond the ``tolerance`` share) or by a turn
    off its line (the cosine of the two headings within +-``parallel``). Going back along the
    line at the same speed, or setting off from standing, is not irregular. Such a basket
    (config/basket_motion.yaml ``hand``) offers no predictable moment to wait for."""
    velocities = list(cruise.previous_velocities)
    for u, v in zip(velocities, velocities[1:]):
        su, sv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
        if su < stand:
            continue
        if sv < stand or abs(su - sv) > tolerance * max(su, sv):
            return True
        if abs(float(u @ v) / (su * sv)) < parallel:
            return True
    return False


def decide(
    cruise: Cruise | None,
    horizon: float,
    waited: float,
    settings: dict,
    path: ToAndFro | None = None,
    confined: np.ndarray | None = None,
) -> Decision:
    """Throw now, or wait for a more predictable moment (see the module text).

    ``horizon``: s from this decision to the landing; ``waited``: s this throw has waited
    already. Settings (config/basket_wait.yaml ``rule``): in order, the first that applies --

    - waited ``wait_max`` or more: throw (``at_bound: throw``) or refuse (``refuse``);
    - its to-and-fro ``path`` is known (BasketWatch.to_and_fro): throw (the prediction follows it
      through its reversals: effective_target);
    - ``confined`` (BasketWatch.confined: it stays within a few cm, turning back and forth)
      while moving or manoeuvring: throw, aimed at where it stays, at rest (the caller's
      target; ``confined``);
    - not observed for ``min_observed`` s, or in a stretch younger than ``min_age`` (it is
      manoeuvring, or the fit has too few samples): wait;
    - standing (slower than ``stand_speed``) and never seen to move: throw (a static basket);
      standing after it moved: wait (it may set off), up to ``steady_age``, unless it has been
      seen to manoeuvre ``irregular``-ly and has waited ``irregular_wait_max``: throw;
    - it has just turned back along its line at the same speed (``Cruise.reversed``) and its
      path is not known yet: wait for the path's other end (a basket pushed to and fro);
    - its runs last a fixed time (two completed cruises alike, ``period_tolerance``): throw if
      the run outlasts the horizon from now; when its runs are shorter than the horizon, throw
      early in one (age up to ``early_max``); else wait;
    - steady for ``steady_age`` s or more, or never seen to manoeuvre: throw (a straight basket);
    - young in a cruise (age up to ``early_max``) after ``early_after`` completed moving cruises
      at least (the first cruise after a start may be one of a basket pushed to and fro, whose
      path is worth waiting for): throw; else wait (late in a cruise: the next
      manoeuvre may come before the landing), unless it manoeuvres irregularly and has waited
      ``irregular_wait_max`` (throw: ``irregular``).
    """
    r = settings["rule"] if "rule" in settings else settings
    if waited >= float(r["wait_max"]):
        refuse = str(r.get("at_bound", "throw")) == "refuse"
        return Decision(
            not refuse,
            "bound",
            f"waited {waited:.1f} s (bound {float(r['wait_max']):.1f} s) for a moment early in "
            "a steady stretch of the basket" + ("" if refuse else ": thrown as it is"),
        )
    if path is not None:
        return Decision(
            True, "path", f"to and fro over {path.length:.2f} m at {path.speed:.2f} m/s"
        )
    if cruise is None or cruise.observed < float(r["min_observed"]):
        return Decision(False, "unseen", "the basket has not been watched long enough")
    age, speed = cruise.age, cruise.speed
    if confined is not None and (age < float(r["min_age"]) or speed >= float(r["stand_speed"])):
        return Decision(
            True,
            "confined",
            f"the basket moves within {float(r['confined_span']):.2f} m of "
            f"({confined[0]:.2f}, {confined[1]:.2f}): aimed there, at rest",
        )
    if age < float(r["min_age"]):
        return Decision(
            False,
            "manoeuvring",
            f"the basket is manoeuvring (steady for {age:.2f} s, "
            f"{float(r['min_age']):.2f} s needed)",
        )
    stand = float(r["stand_speed"])
    moved = any(v >= stand for v in cruise.previous_speeds)
    if speed < stand and not moved:  # a static basket (Task 1 and 3), or one yet to set off
        return Decision(True, "static", "the basket stands and has not been seen to move")
    # a basket seen to manoeuvre irregularly is thrown, after irregular_wait_max, where the rule
    # would wait for it to set off again or for an early moment in a cruise: neither comes
    # often enough to be worth waiting for (results/refine/README.md, "Session 22")
    give_up = waited >= float(r["irregular_wait_max"]) and irregular(
        cruise, stand, float(r["period_tolerance"])
    )
    if speed < stand and age < float(r["steady_age"]):
        if give_up:
            return Decision(True, "irregular", "the basket stopped; it manoeuvres irregularly")
        return Decision(False, "standing", "the basket stopped and may set off again")
    if cruise.reversed:
        return Decision(
            False,
            "reversed",
            "the basket turned back along its path: waiting to see the path's other end",
        )
    early = age <= float(r["early_max"])
    run = periodic_run(cruise.previous, float(r["period_tolerance"]))
    if run is not None:
        remaining = run - age
        if remaining >= horizon:
            return Decision(True, "periodic", f"runs of {run:.2f} s: {remaining:.2f} s left")
        if run < horizon and early and bool(r["periodic_early"]):
            return Decision(True, "periodic_early", f"runs of {run:.2f} s, thrown early in one")
        return Decision(
            False,
            "turns_soon",
            f"the basket's runs last {run:.2f} s; it turns in {max(0.0, remaining):.2f} s, "
            f"before the landing {horizon:.2f} s ahead",
        )
    if age >= float(r["steady_age"]) or cruise.manoeuvres == 0:
        return Decision(True, "steady", f"steady for {age:.2f} s")
    moving_before = sum(v >= stand for v in cruise.previous_speeds)
    if (
        early
        and moving_before >= int(r["early_after"])
        and horizon <= float(r["early_horizon_max"])
    ):
        return Decision(True, "early", f"early in a cruise ({age:.2f} s steady)")
    if give_up:
        return Decision(
            True, "irregular", f"late in a cruise ({age:.2f} s steady); it manoeuvres irregularly"
        )
    return Decision(
        False,
        "late",
        f"late in a cruise ({age:.2f} s steady): it may manoeuvre before the landing "
        f"{horizon:.2f} s ahead",
    )


@dataclass
class WaitClock:
    """How long the current throw has waited: the first request of a throw starts it, a request
    more than ``gap`` s after the last one is a new throw's (config/basket_wait.yaml
    rule.new_throw_gap). A plan given does not end it: the executor's two decisions of one
    throw (refine_lead) share one wait, as the env's one decision has one."""

    gap: float = 2.0
    first: float | None = None
    last: float | None = None

    def waited(self, now: float) -> float:
        """Seconds since this throw's first request (0 for a new throw's)."""
        if self.last is None or now - self.last > self.gap or now < self.last:
            self.first = now
        self.last = now
        return now - self.first
