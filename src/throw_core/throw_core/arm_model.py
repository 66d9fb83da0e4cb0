"""The arm's geometry, from the DH table and the link radii (ROS-free).

One model, three users: throw_sim's URDF (its collision and visual cylinders), perception's robot
mask (which 3-D points belong to the arm) and the executor's clearance checks (points along the
arm, each with a radius, against the table and the obstacle).

The model: a base cylinder; per DH link i, in the link's own frame (DH frame i turned by q_i about
z, i.e. the URDF link frame), a cylinder along d_i (z) and one along a_i (x), of the link's radius;
a joint housing at each link origin (1.15 r wide, 2.2 r long about z: drawn, and masked, but not
a collision shape); and the gripper after the Robotiq 2F-140 (palm box and two fingers).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .kinematics import DHTable, forward_kinematics, rot_z

# The base column (m). Not in robot.yaml: that file is part of the trained models' config hash,
# and these numbers are only geometry that the models never saw change.
BASE_RADIUS = 0.075
BASE_HEIGHT = 0.06
# A joint housing, relative to its link's radius.
HOUSING_RADIUS_SCALE = 1.15
HOUSING_HALF_LENGTH_SCALE = 1.1
_EPS = 1e-6  # a DH length below this has no cylinder


@dataclass(frozen=True)
class Cylinder:
    """A cylinder from ``start`` to ``end`` (3,) in its link's frame, ``radius`` thick.

    ``link``: -1 the base, 0..5 the DH links; ``kind``: "base", "segment" (collision and visual)
    or "housing" (visual only)."""

    link: int
    start: np.ndarray
    end: np.ndarray
    radius: float
    kind: str

    @property
    def length(self) -> float:
        """Distance from start to end (m)."""
        return float(np.linalg.norm(self.end - self.start))

    @property
    def centre(self) -> np.ndarray:
        """Midpoint of the axis."""
        return (self.start + self.end) / 2


class ArmModel:
    """The UR5e's links as cylinders and the gripper's size, built from ``robot.yaml``."""

    def __init__(self, robot_cfg: dict):
        arm, grip = robot_cfg["ur5e"], robot_cfg["gripper"]
        self.dh = DHTable.from_config(arm["dh"])
        self.link_radius = [float(r) for r in arm["link_radius"]]
        self.tcp_offset = float(grip["tcp_offset"])
        self.palm_size = np.asarray(grip["palm_size"], dtype=float)
        self.finger_size = np.asarray(grip["finger_size"], dtype=float)
        self.stroke = float(grip["stroke"])
        # The hand as a cylinder about the tool axis: the palm's half diagonal across.
        self.hand_radius = math.hypot(self.palm_size[0] / 2, self.palm_size[1] / 2)
        self.base = Cylinder(
            -1, np.zeros(3), np.array([0.0, 0.0, BASE_HEIGHT]), BASE_RADIUS, "base"
        )

    # --- the links in their own frames (the URDF) ---------------------------------------------
    def link_cylinders(self, i: int, housing: bool = True) -> list[Cylinder]:
        """Link i's cylinders in its frame: along d_i (z), then along a_i (x) from there, and
        (``housing``) the joint housing about the origin."""
        d, a, r = self.dh.d[i], self.dh.a[i], self.link_radius[i]
        top = np.array([0.0, 0.0, d])
        out = []
        if abs(d) > _EPS:
            out.append(Cylinder(i, np.zeros(3), top, r, "segment"))
        if abs(a) > _EPS:
            out.append(Cylinder(i, top, np.array([a, 0.0, d]), r, "segment"))
        if housing:
            half = HOUSING_HALF_LENGTH_SCALE * r
            out.append(
                Cylinder(
                    i,
                    np.array([0.0, 0.0, -half]),
                    np.array([0.0, 0.0, half]),
                    HOUSING_RADIUS_SCALE * r,
                    "housing",
                )
            )
        return out

    def gripper_box(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) (3,) of the gripper in the flange frame, fingers fully open: the palm and
        the fingers, from the flange to the fingertips (z along the approach axis)."""
        half_y = max(self.palm_size[1] / 2, self.stroke / 2 + self.finger_size[1])
        half_x = max(self.palm_size[0] / 2, self.finger_size[0] / 2)
        return (
            np.array([-half_x, -half_y, 0.0]),
            np.array([half_x, half_y, self.tcp_offset + self.finger_size[2] / 2]),
        )

    # --- posed ---------------------------------------------------------------------------------
    def link_frames(self, q: Sequence[float]) -> list[np.ndarray]:
        """4x4 frames of the links 0..5 at joint positions q (DH frame i turned by q_i)."""
        frames = forward_kinematics(self.dh, q)
        return [frames[i] @ rot_z(q[i]) for i in range(6)]

    def flange(self, q: Sequence[float]) -> np.ndarray:
        """4x4 pose of the tool flange (DH frame 6) at joint positions q."""
        return forward_kinematics(self.dh, q)[-1]

    def capsules(
        self, q: Sequence[float], margin: float = 0.0
    ) -> list[tuple[np.ndarray, np.ndarray, float]]:
        """(start, end, radius + margin) in the base frame of the base, every link cylinder and
        every housing at joint positions q (the gripper is the box of ``gripper_box``)."""
        out = [(self.base.start.copy(), self.base.end.copy(), self.base.radius + margin)]
        for i, link in enumerate(self.link_frames(q)):
            for c in self.link_cylinders(i):
                out.append((_in_frame(link, c.start), _in_frame(link, c.end), c.radius + margin))
        return out

    # --- points along the arm (the executor's checks) -----------------------------------------
    def chain_pieces(self) -> list[int]:
        """The link of each straight piece of the point chain (``chain_pieces``)."""
        return chain_pieces(self.dh)

    def chain_radius(self, per_link: int = 3) -> np.ndarray:
        """Radius (M,) of each point of ``chain_points``: its link's cylinder, the hand's for the
        hand's points and the TCP."""
        radius = [
            self.hand_radius if k == HAND else self.link_radius[k] for k in chain_pieces(self.dh)
        ]
        return np.concatenate([np.repeat(radius, per_link), [self.hand_radius]])

    def chain_points(
        self, frames: np.ndarray, per_link: int = 3
    ) -> tuple[np.ndarray, np.ndarray, int]:
        """``chain_points`` of this arm."""
        return chain_points(self.dh, self.tcp_offset, frames, per_link)

    def hand_spread(self) -> tuple[np.ndarray, float]:
        """The hand as a flat box, not a cylinder as wide as its widest side: offsets (K,) along
        the flange's y (the closing axis) at which each hand point of ``chain_points`` is
        repeated, and the radius (m) of those points. Together they cover the gripper box's
        cross-section (``gripper_box``: 2 x half_x by 2 x half_y) with the radius of its thin
        side, so a hand whose fingers open along an obstacle's face may come nearer it than
        ``hand_radius`` allows."""
        low, high = self.gripper_box()
        half_x, half_y = float(high[0]), float(high[1])
        pitch = half_x  # the points' spacing along y: about the box's thickness
        count = max(1, math.ceil(2 * half_y / pitch - 1e-9))
        step = 2 * half_y / count  # each point covers a slice of the y extent this long
        offsets = -half_y + step * (np.arange(count) + 0.5)
        return offsets, float(math.hypot(half_x, step / 2))


HAND = 6  # the piece of the point chain from the flange to the TCP


def _two_cylinders(dh: DHTable, i: int) -> bool:
    return abs(dh.d[i]) > _EPS and abs(dh.a[i]) > _EPS


def chain_pieces(dh: DHTable) -> list[int]:
    """The link of each straight piece of the point chain, from the shoulder (link 1) on: one
    per cylinder of links 1..5 (link 0, the column from the base to the shoulder, stands still),
    then the hand (``HAND``)."""
    pieces = []
    for i in range(1, 6):
        pieces += [i, i] if _two_cylinders(dh, i) else [i]
    return pieces + [HAND]


def chain_points(
    dh: DHTable, tcp_offset: float, frames: np.ndarray, per_link: int = 3
) -> tuple[np.ndarray, np.ndarray, int]:
    """Points standing for the arm, from its DH frames (N, 7, 4, 4) (``batch_frames``): along each
    piece of the chain (``chain_pieces``: the axes of the link cylinders), ``per_link`` evenly
    spaced from its start on, and the TCP last. Returns (points (N, M, 3), wrist mask (M,): the
    pieces of links 4 and 5 and the hand, and the TCP; the TCP's index)."""
    origins = frames[:, 1:, :3, 3]  # DH frames 1..6: link i starts at i
    corners = [origins[:, 0]]
    for i in range(1, 6):
        if _two_cylinders(dh, i):  # the bend between the d and the a cylinder
            corners.append(origins[:, i - 1] + dh.d[i] * frames[:, i, :3, 2])
        corners.append(origins[:, i])
    tcp = frames[:, -1, :3, 3] + tcp_offset * frames[:, -1, :3, 2]
    chain = np.stack(corners + [tcp], axis=1)  # (N, K, 3)
    s = np.linspace(0.0, 1.0, per_link, endpoint=False)
    step = chain[:, 1:, None] - chain[:, :-1, None]
    between = chain[:, :-1, None] + s[None, None, :, None] * step
    points = np.concatenate([between.reshape(len(chain), -1, 3), tcp[:, None]], axis=1)
    wrist = np.concatenate([np.repeat(np.asarray(chain_pieces(dh)) >= 4, per_link), [True]])
    return points, wrist, points.shape[1] - 1


def _in_frame(frame: np.ndarray, p: np.ndarray) -> np.ndarray:
    """A link-frame point in the base frame: the origin plus z, x and y in that order (the
    order the DH segments are laid out in: d along z, then a along x)."""
    return frame[:3, 3] + p[2] * frame[:3, 2] + p[0] * frame[:3, 0] + p[1] * frame[:3, 1]


def batch_frames(dh: DHTable, positions: npt.ArrayLike) -> np.ndarray:
    """DH frames 0..6 for many joint vectors at once: (N, 7, 4, 4) (``forward_kinematics`` per
    row)."""
    q = np.atleast_2d(np.asarray(positions, dtype=float))
    n = len(q)
    frames = np.empty((n, 7, 4, 4))
    frames[:, 0] = np.eye(4)
    for i in range(6):
        c, s = np.cos(q[:, i]), np.sin(q[:, i])
        rz = np.zeros((n, 4, 4))
        rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1] = c, -s, s, c
        rz[:, 2, 2] = rz[:, 3, 3] = 1.0
        frames[:, i + 1] = frames[:, i] @ rz @ dh.fixed_part(i)
    return frames
