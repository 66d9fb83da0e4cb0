"""Geometry helpers: catalog extents, footprints, yaw and quaternions, the grasp rule (ROS-free)."""
from __future__ import annotations

import math

import cv2
import numpy as np


def rpy_matrix(rpy) -> np.ndarray:
    """Rotation matrix of roll, pitch, yaw (fixed axes x, y, z: R = Rz Ry Rx, as PyBullet)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def catalog_extent(spec: dict) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (min, max) of a catalog object's shapes in its upright frame
    (the rule of ``throw_sim.world.object_extent``, without PyBullet)."""
    lows, highs = [], []
    for shape in spec["shapes"]:
        if shape["type"] == "box":
            half = np.asarray(shape["size"], dtype=float) / 2
        elif shape["type"] == "sphere":
            half = np.full(3, float(shape["radius"]))
        else:
            extra = shape["radius"] if shape["type"] == "capsule" else 0.0
            half = np.array([shape["radius"], shape["radius"], shape["length"] / 2 + extra], dtype=float)
        half = np.abs(rpy_matrix(shape.get("rpy", (0, 0, 0)))) @ half
        centre = np.asarray(shape.get("position", (0, 0, 0)), dtype=float)
        lows.append(centre - half)
        highs.append(centre + half)
    return np.min(lows, axis=0), np.max(highs, axis=0)


def grasp_height(com_z: float, top: float, gripper_cfg: dict, floor: float | None = None) -> float:
    """Height of a top-down grasp: at the centre of mass, but no deeper than the fingers reach
    without the palm touching the top, and at least 1.5 cm below the top (``throw_sim.world.grasp_point``).
    With ``floor`` (the surface the object stands on), the fingertips also stay 5 mm above it: a flat
    object (the soap, 3 cm) is then held by the top of its sides instead of pressing the pads into the table."""
    tcp_to_palm = gripper_cfg["tcp_offset"] - gripper_cfg["palm_size"][2]
    z = float(np.clip(com_z, top - tcp_to_palm + 0.005, top - 0.015))
    if floor is not None:
        z = max(z, floor + gripper_cfg["finger_size"][2] / 2 + 0.005)
    return z


def yaw_quaternion(yaw: float) -> np.ndarray:
    """xyzw quaternion of a rotation by ``yaw`` about z."""
    return np.array([0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)])


def top_down_grasp_quaternion(yaw: float) -> np.ndarray:
    """xyzw quaternion of the tool frame for a top-down grasp: tool z straight down, tool x along
    ``yaw`` (the object's long side), tool y -- the fingers' closing axis -- across the short side.
    R = Rz(yaw) Rx(pi), i.e. ``throw_sim.world.GRASP_ROTATION`` applied to the object's yaw."""
    return np.array([math.cos(yaw / 2), math.sin(yaw / 2), 0.0, 0.0])


def wrap_half_turn(angle: float) -> float:
    """Angle in (-pi/2, pi/2]: a rectangle's yaw is defined up to half a turn."""
    a = (angle + math.pi / 2) % math.pi - math.pi / 2
    return math.pi / 2 if a <= -math.pi / 2 + 1e-12 else a


def footprint(xy: np.ndarray) -> tuple[np.ndarray, float, float, float]:
    """Minimum-area rectangle of horizontal points: centre (2,), long side, short side, yaw of the
    long side in (-pi/2, pi/2]."""
    pts = np.ascontiguousarray(xy, dtype=np.float32)
    if len(pts) < 3:
        centre = pts.mean(axis=0) if len(pts) else np.zeros(2, np.float32)
        return centre.astype(float), 0.0, 0.0, 0.0
    (cx, cy), _, _ = rect = cv2.minAreaRect(pts)
    corners = cv2.boxPoints(rect)
    e1, e2 = corners[1] - corners[0], corners[2] - corners[1]
    n1, n2 = float(np.hypot(*e1)), float(np.hypot(*e2))
    long_edge = e1 if n1 >= n2 else e2
    yaw = wrap_half_turn(math.atan2(float(long_edge[1]), float(long_edge[0])))
    return np.array([cx, cy], dtype=float), max(n1, n2), min(n1, n2), yaw


def axes(yaw: float) -> np.ndarray:
    """Unit vectors (2, 2) of the long and short sides of a footprint with this yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, s], [-s, c]])
