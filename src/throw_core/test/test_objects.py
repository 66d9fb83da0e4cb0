"""Catalog geometry: extents and the grasp point against hand-worked formulas."""

import math

import numpy as np
import pytest

from throw_core.objects import (
    grasp_height,
    grasp_point,
    grasp_seat,
    grasp_width,
    object_extent,
    rpy_matrix,
)

GRIPPER = {
    "tcp_offset": 0.165,
    "palm_size": [0.07, 0.15, 0.11],
    "finger_size": [0.025, 0.012, 0.07],
}


def spec(*shapes, com=(0.0, 0.0, 0.0)):
    full = [{"position": [0.0, 0.0, 0.0], "rpy": [0.0, 0.0, 0.0]} | s for s in shapes]
    return {"shapes": full, "com_offset": list(com)}


def test_rpy_matrix_is_rz_ry_rx_and_a_rotation():
    rng = np.random.default_rng(3)
    for _ in range(50):
        r, p, y = rng.uniform(-3, 3, 3)
        rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
        ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
        rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
        m = rpy_matrix((r, p, y))
        assert np.allclose(m, rz @ ry @ rx, atol=1e-12)
        assert np.allclose(m @ m.T, np.eye(3), atol=1e-12)


def test_extent_of_each_shape_type():
    box = {"type": "box", "size": [0.1, 0.2, 0.3], "position": [0.01, 0, 0.15]}
    low, high = object_extent(spec(box))
    assert np.allclose(low, [-0.04, -0.1, 0.0]) and np.allclose(high, [0.06, 0.1, 0.3])
    low, high = object_extent(spec({"type": "sphere", "radius": 0.04}))
    assert np.allclose(low, -0.04) and np.allclose(high, 0.04)
    low, high = object_extent(spec({"type": "cylinder", "radius": 0.03, "length": 0.12}))
    assert np.allclose(high, [0.03, 0.03, 0.06])
    low, high = object_extent(spec({"type": "capsule", "radius": 0.02, "length": 0.1}))
    assert np.allclose(high, [0.02, 0.02, 0.07])  # the caps add a radius at each end


def test_a_lying_cylinder_swaps_its_axes_and_several_shapes_take_the_union():
    lying = {"type": "cylinder", "radius": 0.02, "length": 0.2, "rpy": [0.0, math.pi / 2, 0.0]}
    low, high = object_extent(spec(lying))
    assert np.allclose(high, [0.1, 0.02, 0.02], atol=1e-12)
    tilted = {"type": "box", "size": [0.1, 0.1, 0.0], "rpy": [0.0, 0.0, math.pi / 4]}
    _, high = object_extent(spec(tilted))
    assert high[0] == pytest.approx(0.1 / math.sqrt(2))  # the square's half diagonal
    two = spec(
        {"type": "sphere", "radius": 0.03, "position": [0, 0, 0.03]},
        {"type": "box", "size": [0.02, 0.02, 0.04], "position": [0, 0, 0.08]},
    )
    low, high = object_extent(two)
    assert np.allclose(low, [-0.03, -0.03, 0.0]) and np.allclose(high, [0.03, 0.03, 0.1])
    assert grasp_width(two) == pytest.approx(0.06)


def test_grasp_point_at_the_centre_of_mass_clipped_below_the_top_and_above_the_palm():
    def box(height, com):
        return spec(
            {"type": "box", "size": [0.06, 0.06, height], "position": [0, 0, height / 2]}, com=com
        )

    tall = box(0.3, (0.01, -0.02, 0.1))
    # tcp to palm 0.055: the TCP goes at most 0.05 below the top (0.3)
    assert np.allclose(grasp_point(tall, {"gripper": GRIPPER}), [0.01, -0.02, 0.25])
    flat = box(0.02, (0, 0, 0.01))
    assert grasp_point(flat, {"gripper": GRIPPER})[2] == pytest.approx(0.02 - 0.015)
    mid = box(0.06, (0, 0, 0.03))
    assert grasp_point(mid, {"gripper": GRIPPER})[2] == pytest.approx(0.03)


def test_grasp_height_keeps_the_fingertips_above_a_floor():
    # top 0.03: without a floor 0.015; the fingertips (0.035 below the TCP) need 0.04
    assert grasp_height(0.015, 0.03, GRIPPER) == pytest.approx(0.015)
    assert grasp_height(0.015, 0.03, GRIPPER, floor=0.0) == pytest.approx(0.035 + 0.005)


def test_a_flat_object_picked_from_the_table_sits_farther_out_than_in_training(cfg):
    soap = cfg["objects"]["soap"]  # a 3 cm bar: the env holds it at its centre
    gripper = cfg["robot"]["gripper"]
    low, high = object_extent(soap)
    com = float(soap["com_offset"][2])
    trained = grasp_seat(com, float(high[2]), gripper)
    assert trained == pytest.approx(grasp_point(soap, cfg["robot"])[2] - com)
    from_table = grasp_height(com, float(high[2]), gripper, floor=float(low[2]))
    held = from_table - com  # held at that height
    assert trained == pytest.approx(0.0)
    assert held == pytest.approx(0.025)  # the fingertips kept off the table
    # a can is held alike both ways
    can = cfg["objects"]["coke_can"]
    low, high = object_extent(can)
    com = float(can["com_offset"][2])
    z = grasp_height(com, float(high[2]), gripper, floor=float(low[2]))
    assert z - com == pytest.approx(grasp_seat(com, float(high[2]), gripper))


def test_the_catalog_objects_have_their_grasp_inside_them(cfg):
    for name, entry in cfg["objects"].items():
        low, high = object_extent(entry)
        g = grasp_point(entry, cfg["robot"])
        assert np.all(low[:2] <= g[:2]) and np.all(g[:2] <= high[:2]), name
        assert low[2] < g[2] <= high[2] - 0.015 + 1e-12, name
