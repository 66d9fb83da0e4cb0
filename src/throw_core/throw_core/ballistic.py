"""Where a kernel throw lets go and where it comes down, from the kernel alone (ROS-free, no sim).

The release is the hand's point and velocity on the kernel's quintic at t_r plus the gripper's
open latency, in the plane the pan turns to; the flight is a ballistic point from there down to
the analytic baseline's target height (throw.yaml ``analytic.target_height``). The object's
centre lies a little off the hand and drag is left out: a few centimetres
(test_ballistic.py against the sim). Vectorised over throws: the landing critic
(throw_policy.select.ThrowFeatures) scores hundreds of candidates with it, and the swing
correction (kernel.SwingCorrection) picks the release that keeps the decision's range.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .kernel import ThrowKernel

# samples of the shoulder's range the hand's path is tabulated at (at pan 0)
TABLE_SAMPLES = 4001


# the hand tables made so far, by arm geometry (DH table, posture, TCP offset)
_HAND_TABLES: dict[tuple, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _hand_table(kernel: ThrowKernel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The hand at pan 0 over the shoulder's range (angles, positions, their derivative by the
    angle) of ``kernel``'s arm: 4001 forward kinematics take ~0.25 s, so every sequence, env and
    featurizer of a process with the same geometry shares one (read-only) table."""
    key = (kernel.dh, tuple(float(v) for v in kernel.posture), float(kernel.tcp_offset))
    if key not in _HAND_TABLES:
        q = np.linspace(-math.pi - 0.2, 0.2, TABLE_SAMPLES)
        tcp = np.array([kernel.tcp_position(kernel.joint_positions(0.0, v)) for v in q])
        dtcp = np.gradient(tcp, q, axis=0)
        for array in (q, tcp, dtcp):
            array.flags.writeable = False
        _HAND_TABLES[key] = (q, tcp, dtcp)
    return _HAND_TABLES[key]


class BallisticRelease:
    """The kernel's release and the ballistic landing for one robot and throw config."""

    def __init__(self, kernel: ThrowKernel, cfg: dict):
        self.kernel = kernel
        self.latency = float(cfg["throw"]["gripper"]["open_latency"])
        self.gravity = -float(cfg["scene"]["physics"]["gravity"])  # m/s^2, > 0
        self.target_height = float(cfg["throw"]["analytic"]["target_height"])
        # the hand at pan 0 over the shoulder's range, and its derivative by the shoulder angle
        self.q, self.tcp, self.dtcp = _hand_table(kernel)

    def release(
        self,
        j_i: npt.ArrayLike,
        j_f: npt.ArrayLike,
        tau: npt.ArrayLike,
        t_r: npt.ArrayLike,
        pan: npt.ArrayLike,
        latency: float | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Release positions and velocities (n, 3 each, base frame) and moments (n,: s after the
        kernel's start, t_r + ``latency``, by default the trained open latency) of the kernel
        throws with these parameters (each broadcast to n)."""
        j_i, j_f, tau, t_r, pan = np.broadcast_arrays(
            *(np.atleast_1d(np.asarray(v, dtype=float)) for v in (j_i, j_f, tau, t_r, pan))
        )
        t = t_r + (self.latency if latency is None else float(latency))
        u = np.clip(t / tau, 0.0, 1.0)
        q = j_i + (j_f - j_i) * (10 * u**3 - 15 * u**4 + 6 * u**5)
        qd = (j_f - j_i) / tau * (30 * u**2 - 60 * u**3 + 30 * u**4)
        pos0 = np.stack([np.interp(q, self.q, self.tcp[:, i]) for i in range(3)], 1)
        vel0 = np.stack([np.interp(q, self.q, self.dtcp[:, i]) for i in range(3)], 1) * qd[:, None]
        c, s = np.cos(pan), np.sin(pan)

        def turn(v: np.ndarray) -> np.ndarray:  # about z by the pan
            return np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1], v[:, 2]], 1)

        return turn(pos0), turn(vel0), t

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
