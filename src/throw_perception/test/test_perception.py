"""Perception against the simulator's ground truth (which only the tests read).

Tolerances, and why:
* basket and obstacle centres: 5 mm. A pixel covers 4-5 mm at the 2.3-2.9 m these boxes stand from
  the camera; the known-size box fit places the seen edges to a pixel (measured: under 1 mm on the
  renderer's exact depth, also when the obstacle hides part of the basket or the image border cuts
  it).
* objects on the table: 1 cm. The footprint and top height of the visible surface give the centre
  to a pixel for boxes and cylinders; a sphere hides its far side (corrected with the catalog
  diameter once labelled) and the banana's low rounded ends hide unevenly (measured worst 7 mm
  along the view).
"""

import math

import numpy as np
import pytest
from throw_core.config import config_dir, load_objects
from throw_sim.world import EpisodeSpec, grasp_point, object_extent

from throw_perception import Perception
from throw_perception.geometry import catalog_extent, top_down_grasp_quaternion, yaw_quaternion
from throw_perception.labelling import UNKNOWN

BOX_TOL = 0.005
OBJECT_TOL = 0.010
PICK_XY = (0.45, -0.35)  # where the robot would pick from: in front of it, in view
READY = [0.0, -math.pi / 2, 0.0, 0.0, math.pi / 2, math.pi / 2]  # arm up, the throwing posture


def _quat_matrix(q) -> np.ndarray:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _task3_layout(basket_xy, before=0.30):
    """Obstacle on the robot-basket line, ``before`` metres short of the basket (as ThrowEnv)."""
    line = np.asarray(basket_xy) / np.linalg.norm(basket_xy)
    centre = np.asarray(basket_xy) - line * before
    return (float(centre[0]), float(centre[1])), math.atan2(line[1], line[0])


@pytest.fixture(scope="module")
def scene(sim, cfg):
    """Basket, obstacle in front of it and the milk box where the robot picks; one frame."""
    basket_xy = (1.25, 0.20)
    obstacle_xy, obstacle_yaw = _task3_layout(basket_xy)
    sim.world.setup(
        EpisodeSpec("milk_box", basket_xy, obstacle_xy=obstacle_xy, obstacle_yaw=obstacle_yaw),
        cfg["objects"],
    )
    body = sim.place("milk_box", PICK_XY, yaw=0.4)
    sim.step(0.2)
    truth = {
        "basket": np.array([*basket_xy, cfg["scene"]["basket"]["size"][2] / 2]),
        "obstacle": np.array([*obstacle_xy, cfg["scene"]["obstacle"]["size"][2] / 2]),
        "obstacle_yaw": obstacle_yaw,
        "object": sim.object_centre(body, "milk_box"),
        "object_yaw": 0.4,
    }
    assert sim.in_view([truth["basket"], truth["obstacle"], truth["object"]]), (
        "move the scene into view"
    )
    frame = sim.frame()
    sim.world.pb.removeBody(body)
    return frame, truth


def test_catalog_extent_is_the_simulators(cfg):
    """Perception and the sim share one implementation (throw_core.objects; checked against
    PyBullet's own geometry in throw_sim/test/test_shared_geometry.py): no second copy to drift."""
    assert catalog_extent is object_extent


def test_quaternions_are_what_they_say():
    for yaw in (-1.2, 0.0, 0.7, 1.5):
        r = _quat_matrix(yaw_quaternion(yaw))
        np.testing.assert_allclose(r[:, 0], [math.cos(yaw), math.sin(yaw), 0], atol=1e-12)
        g = _quat_matrix(top_down_grasp_quaternion(yaw))
        np.testing.assert_allclose(g[:, 2], [0, 0, -1], atol=1e-12)  # tool z down
        np.testing.assert_allclose(
            g[:, 0], [math.cos(yaw), math.sin(yaw), 0], atol=1e-12
        )  # along long side
        np.testing.assert_allclose(np.linalg.det(g), 1.0, atol=1e-12)


def test_world_model_finds_basket_obstacle_and_object(perception, intrinsics, scene):
    (rgb, depth, stamp, q), truth = scene
    detections = perception.process(rgb, depth, intrinsics, stamp, q)
    kinds = sorted(d.kind for d in detections)
    assert kinds == ["basket", "object", "obstacle"], [
        (d.kind, d.label, d.position) for d in detections
    ]
    by_kind = {d.kind: d for d in detections}
    basket, obstacle, milk = by_kind["basket"], by_kind["obstacle"], by_kind["object"]
    assert np.linalg.norm(basket.position - truth["basket"]) <= BOX_TOL
    assert np.linalg.norm(obstacle.position - truth["obstacle"]) <= BOX_TOL
    assert np.linalg.norm(milk.position - truth["object"]) <= OBJECT_TOL
    # obstacle yaw: its x side (0.10 m, along the throw line) faces the basket; symmetric by half a
    # turn
    assert abs(math.remainder(obstacle.yaw - truth["obstacle_yaw"], math.pi)) < math.radians(2)
    assert abs(math.remainder(milk.yaw - truth["object_yaw"], math.pi)) < math.radians(5)
    np.testing.assert_allclose(basket.size, [0.30, 0.30, 0.15])
    np.testing.assert_allclose(obstacle.size, [0.10, 0.15, 0.22])
    np.testing.assert_allclose(milk.size, [0.065, 0.045, 0.11], atol=0.008)
    assert milk.label == "milk_box" and milk.label_confidence > 0.9
    assert basket.grasp_position is None and not basket.graspable and milk.graspable


def test_without_joint_positions_the_grey_arm_is_still_left_out(perception, intrinsics, scene):
    (rgb, depth, stamp, _), _ = scene
    detections = perception.process(rgb, depth, intrinsics, stamp, None)
    assert sorted(d.kind for d in detections) == ["basket", "object", "obstacle"]


@pytest.mark.parametrize("index", range(10))
def test_each_catalog_object_alone_is_labelled(sim, cfg, perception, intrinsics, index):
    names = list(cfg["objects"])
    assert len(names) == 10
    name = names[index]
    yaw = 0.35 * index  # a different heading each
    sim.world.setup(EpisodeSpec(name, (5.0, 5.0)), cfg["objects"])  # basket far out of view
    body = sim.place(name, PICK_XY, yaw=yaw)
    try:
        sim.step(0.15)
        truth = sim.object_centre(body, name)
        assert sim.in_view([truth])
        rgb, depth, stamp, q = sim.frame()
        detections = perception.process(rgb, depth, intrinsics, stamp, q)
        assert len(detections) == 1, [(d.kind, d.label, d.position) for d in detections]
        det = detections[0]
        assert (det.kind, det.label) == ("object", name), det.label_scores
        assert det.label_confidence > 0.9
        assert np.linalg.norm(det.position - truth) <= OBJECT_TOL
        # grasp: the simulator's rule with the object's true geometry, in the world
        spec = cfg["objects"][name]
        com, orn = sim.world.pb.getBasePositionAndOrientation(body)
        info = sim.world.pb.getDynamicsInfo(body, -1)
        rot = (
            np.array(sim.world.pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
            @ np.array(sim.world.pb.getMatrixFromQuaternion(info[4])).reshape(3, 3).T
        )
        origin = np.asarray(com) - rot @ np.asarray(info[3])
        intended = origin + rot @ grasp_point(spec, cfg["robot"])
        # ... with the fingertips 5 mm above the table (flat objects: soap, banana)
        intended[2] = max(intended[2], cfg["robot"]["gripper"]["finger_size"][2] / 2 + 0.005)
        # xy: over the centroid (the catalog's CoM offset is at most 12 mm off it); z: the rule
        assert np.linalg.norm(det.grasp_position[:2] - intended[:2]) <= OBJECT_TOL + 0.012
        assert abs(det.grasp_position[2] - intended[2]) <= OBJECT_TOL
        low, high = catalog_extent(spec)
        assert det.graspable and det.grasp_width <= cfg["robot"]["gripper"]["stroke"]
        assert abs(det.grasp_width - (high[1] - low[1])) <= 0.012  # the fingers close across y
        tool = _quat_matrix(det.grasp_orientation)
        np.testing.assert_allclose(tool[:, 2], [0, 0, -1], atol=1e-9)
    finally:
        sim.world.pb.removeBody(body)


def test_another_catalog_and_an_unknown_object(sim, cfg, pcfg, intrinsics, tmp_path):
    """Labels come from whichever catalog file is given; what is in none is "unknown"."""
    cube = {
        "set": "unseen",
        "mass": 0.2,
        "colour": [0.45, 0.15, 0.60, 1.0],
        "shapes": [{"type": "box", "size": [0.08, 0.08, 0.08]}],
    }
    text = "objects:\n  purple_cube: " + repr(cube).replace("'", "") + "\n"
    path = tmp_path / "objects.yaml"
    path.write_text(text)
    other = load_objects(path)
    both = dict(cfg["objects"], **other)
    sim.world.setup(EpisodeSpec("coke_can", (5.0, 5.0)), cfg["objects"])
    cube_spec = dict(other["purple_cube"], name="purple_cube")
    low, _ = catalog_extent(cube_spec)
    body = sim.world.spawn_object(cube_spec, [PICK_XY[0], PICK_XY[1], -low[2] + 0.001])
    try:
        sim.step(0.15)
        rgb, depth, stamp, q = sim.frame()
        seen_default = Perception(cfg, pcfg).process(rgb, depth, intrinsics, stamp, q)
        seen_other = Perception(cfg, pcfg, catalog=both).process(rgb, depth, intrinsics, stamp, q)
    finally:
        sim.world.pb.removeBody(body)
    assert [d.label for d in seen_default] == [UNKNOWN]
    assert [d.label for d in seen_other] == ["purple_cube"] and seen_other[
        0
    ].label_confidence > 0.9


def test_a_small_object_is_seen_in_a_half_resolution_image(sim, cfg, pcfg, intrinsics, tmp_path):
    """A 4 cm box (the held-out procedural set's smallest, ~100 px at 640 x 480) in the
    evaluation's 320 x 240 image (the full frame halved): min_pixels scales with the pixel
    count, so it is found there too; an unscaled 25 px would hide it (it did, in every frame of
    the full-stack runs)."""
    import copy

    from throw_perception.camera import scene_camera

    perception = Perception(cfg, pcfg)
    half = scene_camera(cfg["scene"], intrinsics.width // 2, intrinsics.height // 2)[0]
    assert perception.min_pixels(half.width, half.height) == round(
        pcfg["segmentation"]["min_pixels"] / 4
    )
    unscaled_cfg = copy.deepcopy(cfg)  # its camera's full resolution is the half one
    unscaled_cfg["scene"]["camera"].update(width=half.width, height=half.height)
    unscaled = Perception(unscaled_cfg, pcfg)
    box = {
        "set": "unseen",
        "mass": 0.013,
        "colour": [0.55, 0.85, 0.45, 1.0],
        "shapes": [{"type": "box", "size": [0.040, 0.036, 0.034]}],
    }
    path = tmp_path / "box.yaml"
    path.write_text("objects:\n  green_box: " + repr(box).replace("'", "") + "\n")
    spec = dict(load_objects(path)["green_box"], name="green_box")
    low, _ = catalog_extent(spec)
    sim.world.setup(EpisodeSpec("coke_can", (5.0, 5.0)), cfg["objects"])
    body = sim.world.spawn_object(spec, [PICK_XY[0], PICK_XY[1], -low[2] + 0.001])
    try:
        sim.step(0.15)
        rgb, depth, stamp, q = sim.frame()
    finally:
        sim.world.pb.removeBody(body)
    small = (rgb[::2, ::2].copy(), depth[::2, ::2].copy())

    def found(p, image, k):
        return [
            d
            for d in p.process(*image, k, stamp, q)
            if d.kind == "object" and np.linalg.norm(d.position[:2] - PICK_XY) < 0.03
        ]

    assert found(perception, (rgb, depth), intrinsics)
    assert found(perception, small, half)
    assert not found(unscaled, small, half)


UR_OBJECTS = load_objects(config_dir() / "objects_ur.yaml")
# near a catalog object in colour and size: perception may take them for it (white and about a
# milk box's size; kraft brown and about a peach's size)
NEAREST = {"hello_kitty": "milk_box", "small_box": "peach"}


@pytest.mark.parametrize("name", sorted(UR_OBJECTS))
def test_the_papers_real_robot_objects_are_new_to_it_and_still_graspable(
    sim, cfg, perception, intrinsics, name
):
    """config/objects_ur.yaml's objects, with perception knowing config/objects.yaml only (as the
    full-stack evaluation runs them): each is one object, labelled unknown (or taken for the
    catalog object it resembles), and given a top-down grasp across its y over its footprint."""
    spec = dict(UR_OBJECTS[name], name=name)
    sim.world.setup(EpisodeSpec("coke_can", (5.0, 5.0)), cfg["objects"])  # basket out of view
    low, high = catalog_extent(spec)
    body = sim.world.spawn_object(spec, [PICK_XY[0], PICK_XY[1], -low[2] + 0.001])
    try:
        sim.step(0.15)
        rgb, depth, stamp, q = sim.frame()
        detections = perception.process(rgb, depth, intrinsics, stamp, q)
        com, _ = sim.world.pb.getBasePositionAndOrientation(body)
    finally:
        sim.world.pb.removeBody(body)
    assert [d.kind for d in detections] == ["object"], [(d.kind, d.label) for d in detections]
    det = detections[0]
    assert det.label in (UNKNOWN, NEAREST.get(name, UNKNOWN)), det.label_scores
    frame = np.asarray(com) - np.asarray(spec["com_offset"])  # upright: the frame's origin
    footprint_centre = frame[:2] + (low[:2] + high[:2]) / 2
    assert np.linalg.norm(det.grasp_position[:2] - footprint_centre) <= 0.02
    assert det.graspable and det.grasp_width <= cfg["robot"]["gripper"]["stroke"]
    assert abs(det.grasp_width - (high[1] - low[1])) <= 0.02  # the fingers close across y


def test_the_swinging_arm_leaves_nothing_behind_and_hides_nothing(
    sim, cfg, perception, intrinsics
):
    """The shoulder sweeps the throw's arc over three objects: only they (and the basket) are
    seen."""
    names = ["bottle", "banana", "apple"]
    sim.world.setup(EpisodeSpec(names[0], (1.25, 0.2)), cfg["objects"])
    bodies = [sim.place(n, (0.45 + 0.15 * i, -0.35), yaw=0.4 * i) for i, n in enumerate(names)]
    try:
        for shoulder_deg in (-160.0, -125.0, -90.0, -55.0, -20.0):
            q = list(READY)
            q[1] = math.radians(shoulder_deg)
            sim.hold(q)
            sim.step(0.1)
            rgb, depth, stamp, joints = sim.frame()
            for given in (joints, None):  # with proprioception, and with the grey-blob fallback
                labels = sorted(
                    d.label for d in perception.process(rgb, depth, intrinsics, stamp, given)
                )
                assert labels == sorted(names + ["basket"]), (shoulder_deg, given is None, labels)
    finally:
        for body in bodies:
            sim.world.pb.removeBody(body)
        sim.hold(READY)
