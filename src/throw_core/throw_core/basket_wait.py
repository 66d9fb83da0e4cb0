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
    previous: tuple[float, ...] = ()  # how long the completed cruises before it lasted, latest last
    manoeuvres: int = 0  # breaks seen in the watch's memory
    observed: float = 0.0  # s the watch has been observing

    @property
    def age(self) -> float:
        """How long the basket has been steady."""
        return self.now - self.start

    @property
    def speed(self) -> float:
        """The cruise's speed (m/s)."""
        return float(np.linalg.norm(self.velocity))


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

    def reset(self):
        """Forget everything (a new scene, or a clock that went back)."""
        self.t: list[float] = []
        self.xy: list[np.ndarray] = []
        self.first: float | None = None
        self.breaks: deque[float] = deque()
        self.cruises: deque[tuple[float, float]] = deque()  # (start, end) of completed ones
        self._velocity = np.zeros(2)

    def observe(self, t: float, xy) -> None:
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
        self._check_break()
        while self.breaks and self.breaks[0] < t - self.memory:
            self.breaks.popleft()
        while self.cruises and self.cruises[0][1] < t - self.memory:
            self.cruises.popleft()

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
        self.breaks.append(t[-1])
        keep = [i for i, ti in enumerate(t) if ti >= t[-1] - self.restart]
        self.t = [t[i] for i in keep]
        self.xy = [self.xy[i] for i in keep]
        _, self._velocity, _ = self._fit() if len(self.t) >= 2 else (None, np.zeros(2), None)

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
        )


def periodic_run(previous: tuple[float, ...], tolerance: float) -> float | None:
    """The run time of a basket whose last two completed cruises lasted the same (within the
    ``tolerance`` share): a basket pushed to and fro. None otherwise."""
    if len(previous) < 2:
        return None
    a, b = previous[-2], previous[-1]
    if abs(a - b) <= tolerance * max(a, b):
        return 0.5 * (a + b)
    return None


def decide(cruise: Cruise | None, horizon: float, waited: float, settings: dict) -> Decision:
    """Throw now, or wait for a more predictable moment (see the module text).

    ``horizon``: s from this decision to the landing; ``waited``: s this throw has waited
    already. Settings (config/basket_wait.yaml ``rule``): in order, the first that applies --

    - waited ``wait_max`` or more: throw (``at_bound: throw``) or refuse (``refuse``);
    - not observed for ``min_observed`` s, or in a stretch younger than ``min_age`` (it is
      manoeuvring, or the fit has too few samples): wait;
    - standing (slower than ``stand_speed``) after it moved: wait (it may set off);
    - its runs last a fixed time (two completed cruises alike, ``period_tolerance``): throw if
      the run outlasts the horizon from now; when its runs are shorter than the horizon, throw
      early in one (age up to ``early_max``); else wait;
    - steady for ``steady_age`` s or more, or never seen to manoeuvre: throw (a straight basket);
    - young in a cruise (age up to ``early_max``): throw; else wait (late in a cruise: the next
      manoeuvre may come before the landing).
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
    if cruise is None or cruise.observed < float(r["min_observed"]):
        return Decision(False, "unseen", "the basket has not been watched long enough")
    age, speed = cruise.age, cruise.speed
    if age < float(r["min_age"]):
        return Decision(
            False,
            "manoeuvring",
            f"the basket is manoeuvring (steady for {age:.2f} s, "
            f"{float(r['min_age']):.2f} s needed)",
        )
    if speed < float(r["stand_speed"]) and cruise.manoeuvres > 0 and age < float(r["steady_age"]):
        return Decision(False, "standing", "the basket stopped and may set off again")
    early = age <= float(r["early_max"])
    run = periodic_run(cruise.previous, float(r["period_tolerance"]))
    if run is not None:
        remaining = run - age
        if remaining >= horizon:
            return Decision(True, "periodic", f"runs of {run:.2f} s: {remaining:.2f} s left")
        if run < horizon and early:
            return Decision(True, "periodic_early", f"runs of {run:.2f} s, thrown early in one")
        return Decision(
            False,
            "turns_soon",
            f"the basket's runs last {run:.2f} s; it turns in {max(0.0, remaining):.2f} s, "
            f"before the landing {horizon:.2f} s ahead",
        )
    if age >= float(r["steady_age"]) or cruise.manoeuvres == 0:
        return Decision(True, "steady", f"steady for {age:.2f} s")
    if early:
        return Decision(True, "early", f"early in a cruise ({age:.2f} s steady)")
    return Decision(
        False,
        "late",
        f"late in a cruise ({age:.2f} s steady): it may manoeuvre before the landing "
        f"{horizon:.2f} s ahead",
    )


@dataclass
class WaitClock:
    """How long the current throw has waited: the first request of a throw starts it, a request
    more than ``gap`` s after the last one is a new throw's."""

    gap: float = 1.0
    first: float | None = None
    last: float | None = None

    def waited(self, now: float) -> float:
        """Seconds since this throw's first request (0 for a new throw's)."""
        if self.last is None or now - self.last > self.gap or now < self.last:
            self.first = now
        self.last = now
        return now - self.first
