"""Where a kernel throw lets go and where it comes down, from the kernel alone (ROS-free, no sim).

The release is the hand's point and velocity on the kernel's quintic at t_r plus the gripper's
open latency, in the plane the pan turns to (or, with a ``seat``, the point that far beyond the
hand along the tool axis: the held object's centre); the flight is a ballistic point from there
down to the analytic baseline's target height (throw.yaml ``analytic.target_height``). Drag is
left out, and so is the object's seat unless it is given: a few centimetres (test_ballistic.py
against the sim). Vectorised over throws: the landing critic
(throw_policy.select.ThrowFeatures) scores hundreds of candidates with it, and the swing
correction (kernel.SwingCorrection) picks the release that keeps the decision's range.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .kernel import KernelParams, ThrowKernel, release_shifts

# samples of the shoulder's range the hand's path is tabulated at (at pan 0)
TABLE_SAMPLES = 4001
# s: the release times seat_release weighs are this far apart
RELEASE_SEAT_STEP = 0.001


# the hand tables made so far, by arm geometry (DH table, posture, TCP offset)
_HAND_TABLES: dict[tuple, tuple[np.ndarray, ...]] = {}


def _hand_table(kernel: ThrowKernel) -> tuple[np.ndarray, ...]:
    """The hand at pan 0 over the shoulder's range of ``kernel``'s arm: the angles, the TCP's
    positions, the tool axis (the flange's z: where a top-down grasp's object hangs) and the
    derivatives of both by the angle. 4001 forward kinematics take ~0.25 s, so every sequence,
    env and featurizer of a process with the same geometry shares one (read-only) table."""
    key = (kernel.dh, tuple(float(v) for v in kernel.posture), float(kernel.tcp_offset))
    if key not in _HAND_TABLES:
        q = np.linspace(-math.pi - 0.2, 0.2, TABLE_SAMPLES)
        frames = [kernel.tcp_and_axis(kernel.joint_positions(0.0, v)) for v in q]
        tcp = np.array([f[0] for f in frames])
        axis = np.array([f[1] for f in frames])
        dtcp = np.gradient(tcp, q, axis=0)
        daxis = np.gradient(axis, q, axis=0)
        for array in (q, tcp, dtcp, axis, daxis):
            array.flags.writeable = False
        _HAND_TABLES[key] = (q, tcp, dtcp, axis, daxis)
    return _HAND_TABLES[key]


class BallisticRelease:
    """The kernel's release and the ballistic landing for one robot and throw config."""

    def __init__(self, kernel: ThrowKernel, cfg: dict):
        self.kernel = kernel
        self.latency = float(cfg["throw"]["gripper"]["open_latency"])
        self.gravity = -float(cfg["scene"]["physics"]["gravity"])  # m/s^2, > 0
        self.target_height = float(cfg["throw"]["analytic"]["target_height"])
        self.seat_max_shift = float(cfg["throw"]["stack"]["seat_max_release_shift"])
        # the hand and the tool axis at pan 0 over the shoulder's range, and their derivatives
        # by the shoulder angle
        self.q, self.tcp, self.dtcp, self.axis, self.daxis = _hand_table(kernel)

    def release(
        self,
        j_i: npt.ArrayLike,
        j_f: npt.ArrayLike,
        tau: npt.ArrayLike,
        t_r: npt.ArrayLike,
        pan: npt.ArrayLike,
        latency: float | None = None,
        seat: npt.ArrayLike = 0.0,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Release positions and velocities (n, 3 each, base frame) and moments (n,: s after the
        kernel's start, t_r + ``latency``, by default the trained open latency) of the kernel
        throws with these parameters (each broadcast to n), of the point ``seat`` m beyond the
        TCP along the tool axis (0: the TCP itself)."""
        j_i, j_f, tau, t_r, pan, seat = np.broadcast_arrays(
            *(np.atleast_1d(np.asarray(v, dtype=float)) for v in (j_i, j_f, tau, t_r, pan, seat))
        )
        t = t_r + (self.latency if latency is None else float(latency))
        u = np.clip(t / tau, 0.0, 1.0)
        q = j_i + (j_f - j_i) * (10 * u**3 - 15 * u**4 + 6 * u**5)
        qd = (j_f - j_i) / tau * (30 * u**2 - 60 * u**3 + 30 * u**4)
        pos0 = np.stack([np.interp(q, self.q, self.tcp[:, i]) for i in range(3)], 1)
        vel0 = np.stack([np.interp(q, self.q, self.dtcp[:, i]) for i in range(3)], 1) * qd[:, None]
        if np.any(seat != 0.0):
            axis = np.stack([np.interp(q, self.q, self.axis[:, i]) for i in range(3)], 1)
            daxis = np.stack([np.interp(q, self.q, self.daxis[:, i]) for i in range(3)], 1)
            pos0 = pos0 + seat[:, None] * axis
            vel0 = vel0 + seat[:, None] * daxis * qd[:, None]
        c, s = np.cos(pan), np.sin(pan)

        def turn(v: np.ndarray) -> np.ndarray:  # about z by the pan
            return np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1], v[:, 2]], 1)

        return turn(pos0), turn(vel0), t

    def seat_release(
        self,
        params: KernelParams,
        pan: float,
        trained_seat: float,
        seat: float,
        latency: float | None = None,
    ) -> float:
        """The release time t_r (s after the kernel's start) at which the throw ``params`` at
        ``pan`` lands an object held ``seat`` m beyond the TCP along the tool
        axis nearest to where t_r itself lands one held ``trained_seat`` m beyond it (the seat
        the policy learned with): within throw.yaml ``stack.seat_max_release_shift`` of t_r
        and the kernel's release range, in RELEASE_SEAT_STEP steps, ties to the smaller shift.
        Only the release moves: an object farther out leaves faster, and a later or sooner
        release in the same swing makes up for it along the throw (the seat lies in the
        throwing plane)."""
        if seat == trained_seat or self.seat_max_shift <= 0.0:
            return float(params.t_r)
        shape = (params.j_i, params.j_f, params.tau)
        aim, _ = self.flight(*self.release(*shape, params.t_r, pan, latency, trained_seat)[:2])
        shifts = release_shifts(self.seat_max_shift, RELEASE_SEAT_STEP)
        low, high = self.kernel.release_fraction_range * params.tau
        t_rs = np.clip(params.t_r + shifts, low, high)
        land, _ = self.flight(*self.release(*shape, t_rs, pan, latency, seat)[:2])
        return float(t_rs[int(np.argmin(np.linalg.norm(land - aim, axis=1)))])

    def flight(self, position: np.ndarray, velocity: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The landing (n, 2: x, y at the target height) and the flight time (n,) of points
        released at ``position`` with ``velocity`` (n, 3 each)."""
        g = self.gravity
        drop = np.maximum(position[:, 2] - self.target_height, 0.0)
        time = (velocity[:, 2] + np.sqrt(velocity[:, 2] ** 2 + 2 * g * drop)) / g
        return position[:, :2] + velocity[:, :2] * time[:, None], time

    def along_error(
        self,
        release: tuple[np.ndarray, np.ndarray, np.ndarray],
        basket: npt.ArrayLike,
        velocity: npt.ArrayLike,
    ) -> np.ndarray:
        """How far (m, n,) each throw lands beyond the basket along its horizontal heading, for
        throws released as ``release`` says (``release()``'s positions, velocities, moments):
        the basket at ``basket`` (x, y) at the kernel's start moving at ``velocity`` (x, y),
        where it is when the throw comes down."""
        position, v, t = release
        land, flight = self.flight(position, v)
        at = (
            np.asarray(basket, dtype=float)[:2]
            + np.asarray(velocity, dtype=float)[:2] * (t + flight)[:, None]
        )
        speed = np.maximum(np.linalg.norm(v[:, :2], axis=1), 1e-6)
        return ((land - at) * v[:, :2]).sum(1) / speed
