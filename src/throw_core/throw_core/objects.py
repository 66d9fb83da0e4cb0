"""Geometry of catalog objects: extents and the top-down grasp point (ROS-free).

The one home of these facts: the simulated world (where it puts the object in the fingers and on
the table), perception (what size a labelled object has, how deep to grasp) and the tests all read
them here. A catalog entry is one of ``throw_core.config.load_objects``'s: shapes in the object's
frame (upright), ``com_offset`` the centre of mass in that frame.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

# A top-down grasp keeps the tip of the grasp at least this far below the object's top, and the
# palm this far above it (m): the pads need something to hold, the palm must not touch.
GRASP_BELOW_TOP = 0.015
PALM_CLEARANCE = 0.005
# Rolling and spinning friction (m: Bullet's resisting torque per newton of normal force) of an
# object that does not give its own (objects schema: rolling_friction, spinning_friction).
DEFAULT_ROLLING_FRICTION = 0.001
DEFAULT_SPINNING_FRICTION = 0.001
# With a known floor (the surface the object stands on), the fingertips stay this far above it.
FINGERTIP_FLOOR_CLEARANCE = 0.005


def rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    """Rotation matrix of roll, pitch, yaw (fixed axes x, y, z: R = Rz Ry Rx), computed as Bullet
    does (``getQuaternionFromEuler`` then ``getMatrixFromQuaternion``), so that the sim's extents,
    grasp points and thus its throws stay bit-identical to what PyBullet's own calls gave."""
    roll, pitch, yaw = (float(v) for v in rpy)
    # pybullet's getQuaternionFromEuler: half angles, product of the three, normalised
    phi, theta, psi = roll / 2.0, pitch / 2.0, yaw / 2.0
    cr, sr, cp, sp = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    cy, sy = math.cos(psi), math.sin(psi)
    q = [
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    ]
    norm = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    x, y, z, w = (v / norm for v in q)
    # btMatrix3x3::setRotation(q)
    s = 2.0 / (x * x + y * y + z * z + w * w)
    xs, ys, zs = x * s, y * s, z * s
    wx, wy, wz = w * xs, w * ys, w * zs
    xx, xy, xz = x * xs, x * ys, x * zs
    yy, yz, zz = y * ys, y * zs, z * zs
    return np.array(
        [
            [1.0 - (yy + zz), xy - wz, xz + wy],
            [xy + wz, 1.0 - (xx + zz), yz - wx],
            [xz - wy, yz + wx, 1.0 - (xx + yy)],
        ]
    )


def shape_half_extent(shape: dict) -> np.ndarray:
    """Half sizes (3,) of one catalog shape along its own axes (a cylinder's and a capsule's
    length along z; a capsule's caps included)."""
    if shape["type"] == "box":
        return np.asarray(shape["size"], dtype=float) / 2
    if shape["type"] == "sphere":
        return np.full(3, float(shape["radius"]))
    extra = shape["radius"] if shape["type"] == "capsule" else 0.0
    return np.array([shape["radius"], shape["radius"], shape["length"] / 2 + extra], dtype=float)


def object_extent(spec: dict) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (min, max), each (3,), of an object's shapes in its own frame
    (upright)."""
    lows, highs = [], []
    for shape in spec["shapes"]:
        half = np.abs(rpy_matrix(shape.get("rpy", (0.0, 0.0, 0.0)))) @ shape_half_extent(shape)
        centre = np.asarray(shape.get("position", (0.0, 0.0, 0.0)), dtype=float)
        lows.append(centre - half)
        highs.append(centre + half)
    return np.min(lows, axis=0), np.max(highs, axis=0)


def grasp_height(com_z: float, top: float, gripper_cfg: dict, floor: float | None = None) -> float:
    """Height of a top-down grasp (the TCP): at the centre of mass, but no deeper than the fingers
    reach without the palm touching the top, and at least ``GRASP_BELOW_TOP`` below the top. With
    ``floor`` (the surface the object stands on), the fingertips also stay above it: a flat object
    (the soap, 3 cm) is then held by the top of its sides instead of pressing the pads into the
    table. All heights in one frame (the object's, or the base frame)."""
    tcp_to_palm = gripper_cfg["tcp_offset"] - gripper_cfg["palm_size"][2]
    z = float(np.clip(com_z, top - tcp_to_palm + PALM_CLEARANCE, top - GRASP_BELOW_TOP))
    if floor is not None:
        z = max(z, floor + gripper_cfg["finger_size"][2] / 2 + FINGERTIP_FLOOR_CLEARANCE)
    return z


def grasp_seat(com_z: float, top: float, gripper_cfg: dict) -> float:
    """How far beyond the TCP along the tool axis (m; the tool points down at a top-down grasp)
    the object's centre of mass sits where the training world holds it (``grasp_point``:
    ``grasp_height`` with no floor); held at a height z, it sits z - com_z beyond. A flat object
    picked from the table is held higher than that (the fingertips kept off the table), its
    centre farther out along the arm when it swings: a faster, farther release for the same
    parameters (throw_core.ballistic ``seat_release`` makes up for it). Heights in one frame."""
    return grasp_height(com_z, top, gripper_cfg) - com_z


def grasp_point(spec: dict, robot_cfg: dict) -> np.ndarray:
    """Intended top-down grasp point (3,) in the object frame: over the centre of mass, at
    ``grasp_height`` (the simulated world's grasp: no floor, the object is already in the air)."""
    _, high = object_extent(spec)
    com = np.asarray(spec["com_offset"], dtype=float)
    return np.array([com[0], com[1], grasp_height(com[2], float(high[2]), robot_cfg["gripper"])])


def grasp_width(spec: dict) -> float:
    """Width (m) of the object across the fingers of a top-down grasp along its x axis: its
    extent along y (the fingers close across it)."""
    low, high = object_extent(spec)
    return float(high[1] - low[1])
