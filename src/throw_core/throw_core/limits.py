"""The one check of a joint trajectory against the UR5e's limits (ROS-free).

The simulated controller (``throw_sim.sim_runner.TrajectoryFollower``) refuses a trajectory that
fails it, and the executor (``throw_executor.planning``) runs the same check before it sends one,
with the same tolerances (``trajectory_limits`` in config/throw.yaml): a plan the executor accepts
is never refused by the controller, and the other way round.

Checked, for points at increasing ``time_from_start`` with positions and optional velocities:
finite numbers; times increasing (a first point at time 0 only where the arm already is); every
position within the position limits; every commanded velocity, and the speed implied between
consecutive points (straight lines), within the speed limits; and the cubic Hermite curve a joint
trajectory controller draws between points that both carry velocities (from the arm at rest)
within the speed limits to ``curve_tolerance``, at its exact peak on each segment, and within the
position limits, at its exact extremes (a curve can overshoot the points it joins). A refusal
is a ``Failure`` with code ``bad_input`` (malformed) or ``limits``, its message naming the point
and the joint.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .reasons import Failure

# Hermite curve inputs: numbers or arrays that broadcast together.
_ArrayOrFloat = float | np.ndarray
# Rows of a trajectory's points: an (N, J) array or a sequence of N rows of J numbers.
_Rows = np.ndarray | Sequence[Sequence[float]]


@dataclass(frozen=True)
class JointLimits:
    """Position and speed limits of the arm's joints and the tolerances of the check."""

    joint_names: tuple[str, ...]
    position: np.ndarray  # (J,) rad, symmetric: |q| <= position
    velocity: np.ndarray  # (J,) rad/s
    velocity_tolerance: float  # share over the limit a velocity may be (rounding)
    curve_tolerance: float  # share over the limit the Hermite curve may reach
    start_tolerance: float  # rad: how close a point at time 0 must be to the arm

    @classmethod
    def from_config(cls, cfg: dict) -> "JointLimits":
        """The UR5e's limits (robot.yaml) with the check's tolerances (throw.yaml
        ``trajectory_limits``)."""
        arm = cfg["robot"]["ur5e"]
        return cls.from_arrays(
            arm["joint_names"],
            arm["position_limit"],
            arm["velocity_limit"],
            cfg["throw"]["trajectory_limits"],
        )

    @staticmethod
    def from_arrays(
        joint_names: Sequence[str],
        position_limit: Sequence[float],
        velocity_limit: Sequence[float],
        tolerances: dict,
    ) -> "JointLimits":
        """Limits of the named joints with the tolerances of ``trajectory_limits`` (throw.yaml)."""
        position = np.asarray(position_limit, dtype=float)
        velocity = np.asarray(velocity_limit, dtype=float)
        names = tuple(joint_names)
        if position.shape != (len(names),) or velocity.shape != (len(names),):
            raise ValueError("one position and one velocity limit per joint")
        if np.any(position <= 0) or np.any(velocity <= 0):
            raise ValueError("limits must be positive")
        values = [
            float(tolerances[k])
            for k in ("velocity_tolerance", "curve_tolerance", "start_tolerance")
        ]
        if not all(math.isfinite(v) and v >= 0 for v in values):
            raise ValueError(f"trajectory_limits tolerances must be non-negative, got {values}")
        return JointLimits(names, position, velocity, values[0], values[1], values[2])


def hermite_velocity(
    s: _ArrayOrFloat,
    h: _ArrayOrFloat,
    q0: _ArrayOrFloat,
    q1: _ArrayOrFloat,
    v0: _ArrayOrFloat,
    v1: _ArrayOrFloat,
) -> _ArrayOrFloat:
    """Velocity of the cubic Hermite curve from (q0, v0) to (q1, v1) over a segment of ``h``
    seconds, at the segment's share ``s`` in [0, 1] (arrays broadcast)."""
    d00, d10 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1
    d01, d11 = -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
    return (d00 * q0 + d01 * q1) / h + d10 * v0 + d11 * v1


def hermite_position(
    s: _ArrayOrFloat,
    h: _ArrayOrFloat,
    q0: _ArrayOrFloat,
    q1: _ArrayOrFloat,
    v0: _ArrayOrFloat,
    v1: _ArrayOrFloat,
) -> _ArrayOrFloat:
    """Position of the same curve at share ``s``."""
    h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
    h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
    return h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1


def _rows(values: _Rows, n: int, n_joints: int, name: str, what: str) -> np.ndarray:
    """(n, n_joints) floats from an array or a sequence of rows; bad_input naming the point."""
    if isinstance(values, np.ndarray) and values.shape == (n, n_joints):
        return values.astype(float, copy=False)
    if len(values) != n:
        raise Failure("bad_input", f"{name}: {len(values)} rows of {what} for {n} points")
    out = np.empty((n, n_joints))
    for i, row in enumerate(values):
        try:
            r = np.asarray(row, dtype=float)
        except (TypeError, ValueError):
            r = np.empty(0)
        if r.shape != (n_joints,):
            raise Failure(
                "bad_input", f"{name}: point {i}: needs {n_joints} finite {what} and a finite time"
            )
        out[i] = r
    return out


def hermite_peak_speed(
    h: _ArrayOrFloat, q0: _ArrayOrFloat, q1: _ArrayOrFloat, v0: _ArrayOrFloat, v1: _ArrayOrFloat
) -> _ArrayOrFloat:
    """Highest |velocity| of the Hermite curve over each whole segment (arrays broadcast): the
    velocity is quadratic in s, so it is at an end or at the parabola's vertex. Exact, where a
    few samples per segment would miss the peak (8 samples see 98% of a rest-to-rest cubic's)."""
    a = 6 * (q0 - q1) / h + 3 * (v0 + v1)  # velocity = a s^2 + b s + v0
    b = -6 * (q0 - q1) / h - 4 * v0 - 2 * v1
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(a != 0, -b / (2 * a), 0.0)
    vertex = np.clip(np.nan_to_num(vertex), 0.0, 1.0)
    return np.maximum(
        np.maximum(np.abs(v0), np.abs(v1)), np.abs(hermite_velocity(vertex, h, q0, q1, v0, v1))
    )


def hermite_peak_position(
    h: _ArrayOrFloat, q0: _ArrayOrFloat, q1: _ArrayOrFloat, v0: _ArrayOrFloat, v1: _ArrayOrFloat
) -> _ArrayOrFloat:
    """Highest |position| of the Hermite curve over each whole segment (arrays broadcast): at an
    end or where the velocity (quadratic in s) is zero inside the segment. Exact."""
    a = 6 * (q0 - q1) / h + 3 * (v0 + v1)  # velocity = a s^2 + b s + v0
    b = -6 * (q0 - q1) / h - 4 * v0 - 2 * v1
    a, b, v0_ = np.broadcast_arrays(np.asarray(a, float), np.asarray(b, float), np.asarray(v0))
    peak = np.maximum(np.abs(q0), np.abs(q1)) + np.zeros_like(a)
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = np.sqrt(np.maximum(b * b - 4 * a * v0_, 0.0))
        quadratic = np.abs(a) > 1e-12
        roots = [
            np.where(quadratic, (-b + disc) / (2 * a), np.where(b != 0, -v0_ / b, -1.0)),
            np.where(quadratic, (-b - disc) / (2 * a), -1.0),
        ]
    real = b * b - 4 * a * v0_ >= 0
    for s in roots:
        s = np.nan_to_num(s, nan=-1.0)
        inside = real & (s > 0.0) & (s < 1.0)
        at = np.abs(hermite_position(np.where(inside, s, 0.0), h, q0, q1, v0, v1))
        peak = np.where(inside, np.maximum(peak, at), peak)
    return peak


def check_trajectory(
    limits: JointLimits,
    times: Sequence[float],
    positions: _Rows,
    velocities: np.ndarray | Sequence[Sequence[float] | None] | None,
    q_start: Sequence[float],
    name: str = "trajectory",
    joined_at: float = 0.0,
    qd_start: Sequence[float] | None = None,
) -> None:
    """Refuse (raise ``Failure``) a trajectory the controller must not play; see the module text.

    ``times`` (N,) s from the start; ``positions`` (N, J) rad in ``limits.joint_names``' order;
    ``velocities`` (N, J) rad/s, or None (no point has any), or a sequence with None for a point
    without (its neighbouring segments are then straight lines); ``q_start`` (J,) where the arm
    is when the trajectory starts (at rest). A trajectory that replaces one being played (a
    stamp in the past) is joined ``joined_at`` s after its start, the arm at ``q_start`` moving
    at ``qd_start``: its first segment runs from there (the controller's point before the
    trajectory)."""
    joints = limits.joint_names
    n_joints = len(joints)
    t = np.asarray(times, dtype=float).reshape(-1)
    if len(t) == 0:
        raise Failure("bad_input", f"{name}: the trajectory has no points")
    q = _rows(positions, len(t), n_joints, name, "positions")
    if isinstance(velocities, np.ndarray) and velocities.shape == q.shape:
        has_v, qd = np.ones(len(t), dtype=bool), velocities.astype(float, copy=False)
    else:
        if velocities is None:
            velocities = [None] * len(t)
        if len(velocities) != len(t):
            raise Failure(
                "bad_input", f"{name}: {len(velocities)} velocity rows for {len(t)} points"
            )
        has_v = np.array([v is not None and len(v) > 0 for v in velocities])
        qd = np.zeros_like(q)
        for i in np.flatnonzero(has_v):
            row = np.asarray(velocities[i], dtype=float)
            if row.shape != (n_joints,):
                raise Failure(
                    "bad_input",
                    f"{name}: point {i}: velocities must be {n_joints} finite numbers or none",
                )
            qd[i] = row
    bad_v = ~np.all(np.isfinite(qd), axis=1)
    if np.any(bad_v):
        i = int(np.argmax(bad_v))
        raise Failure(
            "bad_input", f"{name}: point {i}: velocities must be {n_joints} finite numbers or none"
        )
    bad = ~(np.all(np.isfinite(q), axis=1) & np.isfinite(t))
    if np.any(bad):
        i = int(np.argmax(bad))
        raise Failure(
            "bad_input", f"{name}: point {i}: needs {n_joints} finite positions and a finite time"
        )
    start = np.asarray(q_start, dtype=float)
    start_v = np.zeros(n_joints) if qd_start is None else np.asarray(qd_start, dtype=float)
    if start_v.shape != (n_joints,) or not np.all(np.isfinite(start_v)):
        raise Failure("bad_input", f"{name}: the arm's velocity must be {n_joints} numbers")
    h = np.diff(np.concatenate([[float(joined_at)], t]))
    # time 0 is allowed for the first point only (then it must be where the arm is)
    backwards = (h < 0) | ((h == 0) & (np.arange(len(t)) > 0))
    if np.any(backwards):
        i = int(np.argmax(backwards))
        raise Failure(
            "limits",
            f"{name}: point {i}: time_from_start must increase "
            f"({t[i]:.4f} s after {t[i - 1] if i else float(joined_at):.4f} s)",
        )
    if h[0] == 0 and np.any(np.abs(q[0] - start) > limits.start_tolerance):
        j = int(np.argmax(np.abs(q[0] - start)))
        raise Failure(
            "limits",
            f"{name}: point 0 at time 0 is away from where the arm is "
            f"({joints[j]} by {q[0, j] - start[j]:+.4f} rad): it would jump",
        )
    over = np.abs(q) > limits.position
    if np.any(over):
        i, j = (int(k) for k in np.argwhere(over)[0])
        raise Failure(
            "limits",
            f"{name}: point {i}: {joints[j]} position {q[i, j]:.3f} rad "
            f"({math.degrees(q[i, j]):.1f} deg) is beyond "
            f"+-{limits.position[j]:.3f} rad",
        )
    ratio = np.abs(qd) / limits.velocity
    if np.any(ratio > 1 + limits.velocity_tolerance):
        i, j = (int(k) for k in np.unravel_index(np.argmax(ratio), ratio.shape))
        raise Failure(
            "limits",
            f"{name}: point {i}: {joints[j]} velocity {qd[i, j]:.3f} rad/s "
            f"exceeds the limit {limits.velocity[j]:.3f}",
        )
    prev_q = np.vstack([start, q[:-1]])
    moving = h > 0
    implied = np.zeros_like(q)
    implied[moving] = np.abs(q[moving] - prev_q[moving]) / h[moving, None] / limits.velocity
    if np.any(implied > 1 + limits.velocity_tolerance):
        i, j = (int(k) for k in np.unravel_index(np.argmax(implied), implied.shape))
        raise Failure(
            "limits",
            f"{name}: point {i}: {joints[j]} would move at "
            f"{implied[i, j] * limits.velocity[j]:.3f} rad/s from the point "
            f"before, over the limit {limits.velocity[j]:.3f}",
        )
    # The curve: segments whose both ends carry velocities (the start is the arm at rest).
    prev_v = np.vstack([start_v, qd[:-1]])
    curved = moving & has_v & np.r_[True, has_v[:-1]]
    if not np.any(curved):
        return
    hc, q0, q1, v0, v1 = h[curved, None], prev_q[curved], q[curved], prev_v[curved], qd[curved]
    index = np.flatnonzero(curved)
    curve = hermite_peak_speed(hc, q0, q1, v0, v1) / limits.velocity
    reach = hermite_peak_position(hc, q0, q1, v0, v1)
    if np.any(reach > limits.position):
        k = int(np.argmax((reach > limits.position).any(axis=1)))
        j = int(np.argmax(reach[k] - limits.position))
        raise Failure(
            "limits",
            f"{name}: point {index[k]}: the curve to it from the point before takes "
            f"{joints[j]} to {reach[k, j]:.3f} rad, beyond +-{limits.position[j]:.3f} rad",
        )
    if np.any(curve > 1 + limits.curve_tolerance):
        # the first segment over the limit, at its fastest joint
        k = int(np.argmax((curve > 1 + limits.curve_tolerance).any(axis=1)))
        j = int(np.argmax(curve[k]))
        raise Failure(
            "limits",
            f"{name}: point {index[k]}: the curve to it from the point before "
            f"takes {joints[j]} to {curve[k, j] * limits.velocity[j]:.3f} "
            f"rad/s, over the limit {limits.velocity[j]:.3f} "
            f"(+{limits.curve_tolerance:.0%} allowed)",
        )
