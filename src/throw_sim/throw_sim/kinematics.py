"""UR5e forward kinematics from the standard Denavit-Hartenberg table (ROS-free).

The same table builds the simulated robot (``robot_model``) and serves every
planner that needs FK, so the model and the math cannot drift apart.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DHTable:
    """Standard DH parameters: link i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)."""

    d: tuple[float, ...]
    a: tuple[float, ...]
    alpha: tuple[float, ...]

    @classmethod
    def from_config(cls, cfg: dict) -> "DHTable":
        return cls(tuple(cfg["d"]), tuple(cfg["a"]), tuple(cfg["alpha"]))

    def fixed_part(self, i: int) -> np.ndarray:
        """Tz(d_i) Tx(a_i) Rx(alpha_i): the joint-independent part of link i."""
        ca, sa = np.cos(self.alpha[i]), np.sin(self.alpha[i])
        return np.array([
            [1.0, 0.0, 0.0, self.a[i]],
            [0.0, ca, -sa, 0.0],
            [0.0, sa, ca, self.d[i]],
            [0.0, 0.0, 0.0, 1.0],
        ])


def rot_z(theta: float) -> np.ndarray:
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def forward_kinematics(dh: DHTable, q, base: np.ndarray | None = None) -> list[np.ndarray]:
    """Frames 0..6 (base, then DH frame after each joint) as 4x4 matrices."""
    frame = np.eye(4) if base is None else np.asarray(base, dtype=float)
    frames = [frame]
    for i, qi in enumerate(q):
        frame = frame @ rot_z(qi) @ dh.fixed_part(i)
        frames.append(frame)
    return frames


def tool_pose(dh: DHTable, q, tcp_offset: float, base: np.ndarray | None = None) -> np.ndarray:
    """Pose of the tool centre point, ``tcp_offset`` metres along the flange z axis."""
    flange = forward_kinematics(dh, q, base)[-1]
    offset = np.eye(4)
    offset[2, 3] = tcp_offset
    return flange @ offset


def joint_axis_jacobian_column(dh: DHTable, q, joint: int, point: np.ndarray,
                               base: np.ndarray | None = None) -> np.ndarray:
    """Linear velocity of ``point`` per unit speed of revolute ``joint``: z_j x (p - o_j)."""
    frames = forward_kinematics(dh, q, base)
    # Joint j turns about z of frame j (the frame before its own rotation).
    axis_frame = frames[joint]
    z_axis, origin = axis_frame[:3, 2], axis_frame[:3, 3]
    return np.cross(z_axis, np.asarray(point, dtype=float) - origin)
