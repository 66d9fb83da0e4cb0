"""The arm model against the DH table: cylinders where the segments are, points on their axes."""

import numpy as np
import pytest

from throw_core.arm_model import HAND, ArmModel, batch_frames, chain_points
from throw_core.kinematics import forward_kinematics, tool_pose


@pytest.fixture(scope="module")
def arm(cfg):
    return ArmModel(cfg["robot"])


def distance_to_segment(p, a, b):
    t = np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(p - (a + t * (b - a)))


def test_link_cylinders_follow_the_dh_lengths(arm, cfg):
    dh = cfg["robot"]["ur5e"]["dh"]
    for i in range(6):
        segments = [c for c in arm.link_cylinders(i) if c.kind == "segment"]
        lengths = sorted(c.length for c in segments)
        expected = sorted(abs(v) for v in (dh["d"][i], dh["a"][i]) if abs(v) > 1e-6)
        assert lengths == pytest.approx(expected)
        assert all(c.radius == cfg["robot"]["ur5e"]["link_radius"][i] for c in segments)
        housing = [c for c in arm.link_cylinders(i) if c.kind == "housing"]
        assert len(housing) == 1 and housing[0].length == pytest.approx(2.2 * arm.link_radius[i])
        assert np.allclose(housing[0].centre, 0.0)


def test_posed_cylinders_join_the_dh_frame_origins(arm):
    rng = np.random.default_rng(2)
    for q in rng.uniform(-3, 3, (20, 6)):
        frames = forward_kinematics(arm.dh, q)
        caps = arm.capsules(q)
        assert np.allclose(caps[0][1], [0, 0, 0.06])  # the base column
        ends = [tuple(np.round(c[1], 9)) for c in caps]
        for k in range(1, 7):  # every frame origin is an end
            assert tuple(np.round(frames[k][:3, 3], 9)) in ends, k


def test_chain_points_lie_on_the_link_axes_and_end_at_the_tcp(arm, cfg):
    rng = np.random.default_rng(4)
    qs = rng.uniform(-3, 3, (10, 6))
    points, wrist, tcp = chain_points(arm.dh, arm.tcp_offset, batch_frames(arm.dh, qs))
    radius = arm.chain_radius()
    pieces = arm.chain_pieces()
    assert points.shape[1] == len(radius) == 3 * len(pieces) + 1 and tcp == points.shape[1] - 1
    assert pieces[-1] == HAND and wrist.sum() == 3 * 3 + 1  # links 4, 5, the hand; the TCP
    for n, q in enumerate(qs):
        assert np.allclose(points[n, tcp], tool_pose(arm.dh, q, arm.tcp_offset)[:3, 3])
        axes = [
            (a, b) for a, b, r in arm.capsules(q)[1:] if r < 0.07 and np.linalg.norm(b - a) > 0.09
        ]  # the link cylinders
        flange = forward_kinematics(arm.dh, q)[-1]
        for p, r, piece in zip(points[n, :-1], radius[:-1], np.repeat(pieces, 3)):
            if piece == HAND:  # on the tool axis, between the flange and the TCP
                assert distance_to_segment(p, flange[:3, 3], points[n, tcp]) < 1e-9
                palm = np.asarray(cfg["robot"]["gripper"]["palm_size"][:2])
                assert r == pytest.approx(np.hypot(*palm / 2))
            else:
                assert min(distance_to_segment(p, a, b) for a, b in axes) < 1e-9
                assert r == arm.link_radius[piece]


def test_batch_frames_equal_forward_kinematics(arm):
    q = np.random.default_rng(6).uniform(-3, 3, (5, 6))
    frames = batch_frames(arm.dh, q)
    for n in range(5):
        assert np.allclose(frames[n], np.array(forward_kinematics(arm.dh, q[n])))


def test_gripper_box_holds_palm_and_open_fingers(arm, cfg):
    grip = cfg["robot"]["gripper"]
    low, high = arm.gripper_box()
    assert high[1] == pytest.approx(grip["stroke"] / 2 + grip["finger_size"][1])
    assert high[0] == pytest.approx(grip["palm_size"][0] / 2) and low[2] == 0.0
    assert high[2] == pytest.approx(grip["tcp_offset"] + grip["finger_size"][2] / 2)


def test_the_hand_spread_covers_the_gripper_box_with_its_thin_side(arm):
    """Every point of the gripper box's cross-section (across the approach axis) lies within the
    spread's radius of one of its points on the closing axis; the radius is the thin side's, not
    the cylinder's."""
    offsets, radius = arm.hand_spread()
    low, high = arm.gripper_box()
    xs = np.linspace(low[0], high[0], 15)
    ys = np.linspace(low[1], high[1], 41)
    grid = np.array([(x, y) for x in xs for y in ys])
    centres = np.stack([np.zeros_like(offsets), offsets], axis=1)
    nearest = np.linalg.norm(grid[:, None, :] - centres[None, :, :], axis=2).min(axis=1)
    assert np.all(nearest <= radius + 1e-12)
    assert high[0] <= radius < arm.hand_radius / 2
    assert np.all(np.diff(offsets) > 0) and offsets[0] == pytest.approx(-offsets[-1])
