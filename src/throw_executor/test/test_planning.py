"""The executor's planning core (no ROS): the pick poses put the TCP at the grasp (FK), every
planned trajectory keeps the UR5e limits (checked also by the simulator's own controller check),
and trajectories through the table or the obstacle are refused."""

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from throw_executor.planning import (
    Box,
    MotionPlanner,
    ObjectView,
    PlanError,
    Trajectory,
    arm_points,
    check_limits,
    peak_acceleration,
    profile_move,
    settings_from,
)
from throw_core.config import load_config
from throw_core.parameters import node_defaults
from throw_executor.executor_node import SPECS
from throw_core.kernel import SHOULDER
from throw_sim.sim_runner import CommandError, TrajectoryFollower
from throw_sim.world import grasp_point, object_extent

CFG = load_config()
# the executor's own settings (config/executor_node.yaml), as the sequence builds them
PARAMS = node_defaults("executor_node", SPECS)
SETTINGS = settings_from(PARAMS.__getitem__, CFG["throw"]["stack"]["home_aim"])
PLANNER = MotionPlanner(CFG, SETTINGS)
ACCELERATION = np.asarray(SETTINGS.acceleration_limit)
ARM = CFG["robot"]["ur5e"]
FOLLOWER = TrajectoryFollower(
    ARM["joint_names"],
    ARM["position_limit"],
    ARM["velocity_limit"],
    CFG["throw"]["trajectory_limits"],
)
LIMIT = np.asarray(ARM["velocity_limit"])
PICK = CFG["scene"]["pick_area"]
# config/throw.yaml, config/executor_node.yaml
LEAD, MARGIN = CFG["throw"]["stack"]["wind_up_time"], 0.1


def object_on_table(name: str, xy, yaw: float = 0.0) -> ObjectView:
    """What a perfect perception reports for a catalog object standing at xy (as the sim places
    it)."""
    spec = CFG["objects"][name]
    low, high = object_extent(spec)
    frame = np.array([xy[0], xy[1], -low[2]])
    grasp = frame + grasp_point(spec, CFG["robot"])
    grasp[:2] = xy  # top-down over the footprint centre (perception's rule)
    quat = (Rotation.from_euler("z", yaw) * Rotation.from_euler("x", math.pi)).as_quat()
    return ObjectView(frame + (low + high) / 2, high - low, grasp, quat)


def basket_xy(radius, azimuth_deg):
    a = math.radians(azimuth_deg)
    return np.array([radius * math.cos(a), radius * math.sin(a)])


def obstacle_before(basket) -> Box:
    """Task 3's obstacle: on the robot-basket line, 0.30 m before the basket (sim_runner's
    rule)."""
    line = basket / np.linalg.norm(basket)
    centre = basket - line * CFG["throw"]["tasks"][3]["obstacle_before_goal"]
    size = CFG["scene"]["obstacle"]["size"]
    yaw = math.atan2(line[1], line[0])
    return Box(
        np.array([centre[0], centre[1], size[2] / 2]),
        np.asarray(size, float),
        Rotation.from_euler("z", yaw).as_quat(),
    )


def sim_accepts(traj: Trajectory, q_start):
    """The simulated controller's own check (throw_sim.sim_runner.TrajectoryFollower.validate)."""
    FOLLOWER.validate(ARM["joint_names"], traj.points(), q_start)


def peak_fraction(traj: Trajectory, until: float | None = None) -> float:
    mask = np.ones(len(traj.times), bool) if until is None else traj.times <= until + 1e-9
    return float(np.max(np.abs(traj.velocities[mask]) / LIMIT))


@pytest.mark.parametrize("name", sorted(CFG["objects"]))
def test_pick_poses_put_the_tcp_at_the_grasp_tool_down_elbow_up(name):
    yaw = 0.7
    obj = object_on_table(name, PICK["centre"], yaw)
    pre, grasp = PLANNER.pick_poses(obj)
    for q, height in ((grasp, 0.0), (pre, PLANNER.settings.pregrasp_height)):
        pose = PLANNER.tcp_at(q)
        assert np.allclose(pose[:3, 3], obj.grasp_position + [0, 0, height], atol=1e-3)
        assert pose[2, 2] == pytest.approx(-1.0, abs=1e-3)  # tool straight down
        closing = pose[:3, 1]  # the fingers' axis
        wanted = Rotation.from_quat(obj.grasp_orientation).as_matrix()[:, 1]
        assert abs(closing @ wanted) == pytest.approx(1.0, abs=1e-3)  # across the short side
        points, _, _ = arm_points(PLANNER.dh, q, PLANNER.tcp_offset)
        shoulder, elbow, wrist = points[0], points[3], points[6]  # origins of DH frames 1, 2, 3
        along = (elbow - shoulder) @ (wrist - shoulder) / np.sum((wrist - shoulder) ** 2)
        # elbow up: the elbow over the shoulder-wrist line
        assert elbow[2] > shoulder[2] + along * (wrist[2] - shoulder[2]) + 0.1
        assert points[:, 2].min() > 0.0
    # the descent is short and straight: the pre-grasp is on the grasp's branch
    assert np.max(np.abs(pre - grasp)) < math.radians(40)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    name=st.sampled_from(sorted(CFG["objects"])),
    dx=st.floats(-0.05, 0.05),
    dy=st.floats(-0.05, 0.05),
    yaw=st.floats(-math.pi / 2, math.pi / 2),
    action=st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4),
    radius=st.floats(*CFG["throw"]["goal_region"]["radius"]),
    azimuth=st.floats(*CFG["throw"]["goal_region"]["azimuth_deg"]),
    with_obstacle=st.booleans(),
    latency=st.floats(0.0, 0.1),
)
def test_every_planned_trajectory_keeps_the_ur5e_limits(
    name, dx, dy, yaw, action, radius, azimuth, with_obstacle, latency
):
    obj = object_on_table(name, np.asarray(PICK["centre"]) + [dx, dy], yaw)
    basket = basket_xy(radius, azimuth)
    obstacle = obstacle_before(basket) if with_obstacle else None
    home = PLANNER.home_pose()
    try:
        pick = PLANNER.plan_pick(home, obj, basket, obstacle)
    except PlanError as exc:
        # Only an obstacle right beside the object may block the pick (2.7% of 300 random Task 3
        # layouts): the hand or the held object would pass within the margin of it.
        assert (
            exc.reason == "obstacle"
            and np.linalg.norm(obstacle.centre[:2] - obj.position[:2]) < 0.3
        ), exc
        return
    moves = pick.moves()
    starts = [home] + [m.end for m in moves[:-1]]
    assert np.allclose(moves[len(pick.approach) - 1].end, pick.pre_grasp) and np.allclose(
        pick.descend.end, pick.grasp
    )
    for traj, q0 in zip(moves, starts):
        sim_accepts(traj, q0)
        assert peak_fraction(traj) <= SETTINGS.speed_fraction + 1e-9, traj.name
        assert np.all(peak_acceleration(traj) <= ACCELERATION * (1 + 1e-6)), traj.name
        # the first sample (at first_point) is where the acceleration from rest has taken it
        reach = 0.5 * ACCELERATION * SETTINGS.first_point**2
        assert np.all(np.abs(traj.positions[0] - q0) <= reach + 1e-9) and np.allclose(
            traj.velocities[-1], 0.0
        )
    # the lift and a direct move to the ready pose as one trajectory, from rest to rest
    blend = pick.lift_to_ready
    assert (blend is not None) == (len(pick.to_ready) == 1)
    if blend is not None:
        sim_accepts(blend, pick.grasp)
        assert peak_fraction(blend) <= SETTINGS.speed_fraction + 1e-9
        assert np.all(peak_acceleration(blend) <= ACCELERATION * (1 + 1e-6))
        assert np.allclose(blend.end, pick.ready) and np.allclose(blend.velocities[-1], 0.0)
        assert 0.0 < blend.blend_start <= pick.lift.duration + 1e-9
    kernel = PLANNER.kernel
    params = kernel.params_from_action(action)
    _, pan = kernel.aim_and_pan(np.r_[basket, 0.075], np.zeros(3), params.t_r)
    windup = LEAD - MARGIN - latency
    throw = PLANNER.windup_and_kernel(
        pick.ready, params, pan, windup, held=pick.held, obstacle=obstacle
    )
    sim_accepts(throw, pick.ready)
    assert throw.kernel_start == pytest.approx(windup)
    assert peak_fraction(throw, until=windup) <= SETTINGS.windup_speed_fraction + 1e-9  # wind-up
    wind = throw.times <= windup + 1e-9
    wind_up = Trajectory(
        "wind-up", throw.times[wind], throw.positions[wind], throw.velocities[wind]
    )
    assert np.all(peak_acceleration(wind_up) <= ACCELERATION * (1 + 1e-6))
    assert peak_fraction(throw) <= kernel.velocity_margin + 1e-9  # the kernel itself
    # the kernel part is the kernel: its start posture at kernel_start, on the 100 Hz grid, no gap
    k_times, k_q, k_qd = kernel.trajectory(params, pan, PLANNER.dt)
    in_kernel = throw.times > windup + 1e-9
    assert np.allclose(throw.times[in_kernel] - windup, k_times[1:])
    assert np.allclose(throw.positions[in_kernel], k_q[1:]) and np.allclose(
        throw.velocities[in_kernel], k_qd[1:]
    )
    at_start = np.argmin(np.abs(throw.times - windup))
    assert np.allclose(throw.positions[at_start], k_q[0]) and np.allclose(
        throw.velocities[at_start], 0.0
    )
    back = PLANNER.move("home", throw.end, home, obstacle=obstacle)
    sim_accepts(back, throw.end)
    assert peak_fraction(back) <= SETTINGS.speed_fraction + 1e-9
    assert np.all(peak_acceleration(back) <= ACCELERATION * (1 + 1e-6))


def test_a_trajectory_through_the_table_is_refused():
    home = PLANNER.home_pose()
    down = home.copy()
    down[SHOULDER] = math.radians(-200)  # the straight arm swung down through the table top
    with pytest.raises(PlanError) as caught:
        PLANNER.move("into the table", home, down)
    assert caught.value.reason == "table" and "table" in str(caught.value)
    # the grasp descent may take the TCP low, nothing else may: a grasp 1 cm above the table
    obj = object_on_table("soap", PICK["centre"])
    obj.grasp_position[2] = 0.01
    pre, grasp = PLANNER.pick_poses(obj)
    PLANNER.move("descend", pre, grasp, low_tcp=True)
    with pytest.raises(PlanError, match="table"):
        PLANNER.move("descend", pre, grasp)


def _still(q) -> Trajectory:
    """The arm held at q for one sample (a pose checked as a trajectory)."""
    return Trajectory("held still", np.array([0.5]), np.asarray(q)[None, :], np.zeros((1, 6)))


def hand_next_to_obstacle(gap: float, closing_along_face: bool):
    """A can on the pick area, a Task 3 obstacle (yaw 0) whose near face is ``gap`` m beyond the
    can's axis, and the can's top-down grasp with the fingers opening along that face (world y)
    or at it (world x). Returns (grasp joint positions, obstacle, can)."""
    xy = np.asarray(PICK["centre"], float)
    size = np.asarray(CFG["scene"]["obstacle"]["size"], float)
    box = Box(np.array([xy[0] + gap + size[0] / 2, xy[1], size[2] / 2]), size)
    # Rz(a) Rx(pi): the fingers open along a - 90 deg
    can = object_on_table("coke_can", xy, 0.0 if closing_along_face else math.pi / 2)
    _, grasp = PLANNER.pick_poses(can)
    return grasp, box, can


def test_a_hand_opening_along_the_obstacle_may_come_nearer_than_one_opening_at_it():
    """The hand is a flat box (7 cm thick, 16 cm across the open fingers): 0.11 m from the face
    to the can's axis leaves 7.5 cm beside its thin side (over the 5 cm margin) and 2.8 cm before
    its wide one. Its cylinder (8.3 cm) refused both."""
    margin = SETTINGS.obstacle_margin
    half_x, half_y = PLANNER.arm.gripper_box()[1][:2]
    assert half_x + margin < 0.11 < half_y + margin
    for along, passes in ((True, True), (False, False)):
        grasp, box, _ = hand_next_to_obstacle(0.11, along)
        if passes:
            PLANNER.check_clearance(_still(grasp), obstacle=box, low_tcp=True)
        else:
            with pytest.raises(PlanError, match="obstacle"):
                PLANNER.check_clearance(_still(grasp), obstacle=box, low_tcp=True)
    # nearer than the thin side allows: refused whichever way the fingers open
    grasp, box, _ = hand_next_to_obstacle(half_x + margin - 0.01, True)
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.check_clearance(_still(grasp), obstacle=box, low_tcp=True)


def test_a_can_whose_grasp_the_obstacle_blocks_is_grasped_along_the_obstacle_s_face():
    """Perception's grasp of a round object has the fingers opening at the obstacle: the pick
    takes the aligned grasp instead; an elongated footprint, or tolerance 0, gets none."""
    _, box, can = hand_next_to_obstacle(0.11, False)
    aligned = PLANNER.aligned_grasps(can, box)
    assert len(aligned) == 2
    for view in aligned:  # the closing axis (tool y) parallel to a face of the yaw-0 box
        closing = Rotation.from_quat(view.grasp_orientation).apply([0.0, 1.0, 0.0])
        assert min(abs(closing[0]), abs(closing[1])) == pytest.approx(0.0, abs=1e-9)
    plan = PLANNER.plan_pick(PLANNER.home_pose(), can, (1.2, 0.1), obstacle=box)
    closing = PLANNER.tcp_at(plan.grasp)[:3, 1]
    assert abs(closing[1]) == pytest.approx(1.0, abs=1e-6)  # along the face (world y)
    strict = MotionPlanner(CFG, replace(SETTINGS, aligned_grasp_tolerance=0.0))
    assert strict.aligned_grasps(can, box) == []
    with pytest.raises(PlanError) as caught:
        strict.plan_pick(strict.home_pose(), can, (1.2, 0.1), obstacle=box)
    assert caught.value.reason == "obstacle"
    soap = object_on_table("soap", PICK["centre"])  # 9 x 5.5 cm
    assert PLANNER.aligned_grasps(soap, box) == [] and PLANNER.aligned_grasps(can, None) == []


def test_a_trajectory_through_the_obstacle_is_refused():
    obj = object_on_table("coke_can", PICK["centre"])
    home = PLANNER.home_pose()
    pre, _ = PLANNER.pick_poses(obj)
    # a box around the approach's mid-point (wrist), then one right over the pick area
    mid = PLANNER.tcp_at((home + pre) / 2)[:3, 3]
    box = Box(mid, np.array([0.15, 0.10, 0.22]))
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.move("approach", home, pre, obstacle=box)
    # the pick goes another way (another grasp solution, or over the transit pose), or not at all
    try:
        plan = PLANNER.plan_pick(home, obj, (1.2, 0.1), obstacle=box)
    except PlanError as exc:
        assert exc.reason == "obstacle"
    else:
        for move in plan.moves():
            PLANNER.check_clearance(move, obstacle=box, low_tcp=move.name in ("descend", "lift"))
    box = Box(np.r_[obj.grasp_position[:2], 0.3], np.array([0.15, 0.10, 0.22]))
    with pytest.raises(PlanError) as caught:
        PLANNER.plan_pick(home, obj, (1.2, 0.1), obstacle=box)
    assert caught.value.reason == "obstacle"
    # and in the throwing plane: the kernel's swing
    kernel = PLANNER.kernel
    params = kernel.params_from_action([0, 0, 0, 0])
    pan = kernel.pan_for_aim((1.2, 0.1))
    ready = PLANNER.ready_pose((1.2, 0.1))
    swing = kernel.tcp_position(kernel.joint_positions(pan, (params.j_i + params.j_f) / 2))
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.windup_and_kernel(
            ready, params, pan, 1.4, obstacle=Box(swing, np.array([0.1, 0.1, 0.1]))
        )
    # the real Task 3 obstacle is clear of everything
    PLANNER.windup_and_kernel(
        ready, params, pan, 1.4, obstacle=obstacle_before(np.array([1.2, 0.1]))
    )


def test_limits_are_checked_as_the_controller_checks_them():
    q0 = PLANNER.home_pose()
    fast = profile_move("fast", q0, q0 + np.r_[0, 0, 0, 0, 0, 2.0], 0.5, 0.01)  # peak 7.5 rad/s
    with pytest.raises(PlanError, match="limits|rad/s") as caught:
        check_limits(fast, q0, PLANNER.limits)
    assert caught.value.reason == "limits"
    with pytest.raises(CommandError):
        sim_accepts(fast, q0)
    # elbow past 180 deg
    beyond = profile_move("beyond", q0, q0 + np.r_[0, 0, 3.5, 0, 0, 0], 5.0, 0.01)
    with pytest.raises(PlanError, match="beyond"):
        check_limits(beyond, q0, PLANNER.limits)
    slow = profile_move("slow", q0, q0 + np.r_[0.3, 0, 0, 0, 0, 0.5], 2.0, 0.01)
    check_limits(slow, q0, PLANNER.limits)
    sim_accepts(slow, q0)


def test_a_wind_up_too_short_for_the_lead_time_is_refused():
    kernel = PLANNER.kernel
    params = kernel.params_from_action([-1, 0, 0, 0])  # j_i = -175 deg: the widest wind-up
    ready = PLANNER.ready_pose((1.2, 0.0))
    with pytest.raises(PlanError) as caught:
        PLANNER.windup_and_kernel(ready, params, kernel.pan_for_aim((1.2, 0.0)), 0.6)
    assert caught.value.reason == "too_fast" and "lead time" in str(caught.value)


@pytest.mark.parametrize("action", [[-1, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0], [0.3, 0, 0, 0]])
def test_the_shortest_wind_up_is_planned_and_anything_shorter_refused(action):
    """shortest_windup against the limits: a wind-up of that duration passes every check, one
    3 % shorter is refused (too fast for the speed or the acceleration limit)."""
    kernel = PLANNER.kernel
    params = kernel.params_from_action(action)
    aim = (1.2, 0.3)
    ready = PLANNER.ready_pose(aim)
    pan = kernel.pan_for_aim((1.0, -0.2))  # the base turns too
    shortest = PLANNER.shortest_windup(ready, params, pan)
    throw = PLANNER.windup_and_kernel(ready, params, pan, shortest)
    assert throw.kernel_start == pytest.approx(shortest)
    with pytest.raises(PlanError) as caught:
        PLANNER.windup_and_kernel(ready, params, pan, 0.97 * shortest)
    assert caught.value.reason in ("too_fast", "limits")
    # the widest wind-up (85 deg of shoulder, 7 rad/s^2, 95 % of 180 deg/s): ~0.92 s (throw.yaml)
    if action[0] == -1:
        assert 0.9 < shortest < 0.99


@pytest.mark.parametrize("joint, duration", [(1, 0.25), (1, 0.6), (0, 0.25), (1, 1.2)])
def test_the_wind_up_reach_is_the_widest_move_windup_accepts_in_that_time(joint, duration):
    """windup_reach against windup's own rules: the reach in ``duration`` is accepted, 2 % more
    refused (too fast); a short wind-up's reach is the triangle's a T^2 / 4 under the joint's
    acceleration limit, a long one's is bounded by the speed; no time, no reach."""
    ready = PLANNER.ready_pose((1.2, 0.0))
    reach = PLANNER.windup_reach(joint, duration)
    assert reach > 0
    q_to = ready.copy()
    q_to[joint] += reach
    PLANNER.windup(ready, q_to, duration)
    q_to[joint] = ready[joint] + 1.02 * reach
    with pytest.raises(PlanError) as caught:
        PLANNER.windup(ready, q_to, duration)
    assert caught.value.reason == "too_fast"
    accel = PLANNER.acceleration_limit[joint]
    speed = PLANNER.settings.windup_speed_fraction * PLANNER.velocity_limit[joint]
    assert reach <= min(accel * duration**2 / 4, speed * duration) * (1 + 1e-6)
    if duration == 0.25:
        assert reach == pytest.approx(accel * duration**2 / 4, rel=0.03)
    assert PLANNER.windup_reach(joint, PLANNER.dt) == 0.0


def test_bad_grasps_and_parameters_are_refused():
    obj = object_on_table("apple", PICK["centre"])
    obj.grasp_orientation = np.array([0.0, 0.0, 0.0, 1.0])  # tool z up
    with pytest.raises(PlanError, match="top-down"):
        PLANNER.pick_poses(obj)
    far = object_on_table("apple", (1.5, 0.0))
    with pytest.raises(PlanError) as caught:
        PLANNER.pick_poses(far)
    assert caught.value.reason == "ik"
    kernel = PLANNER.kernel
    good = kernel.params_from_action([0, 0, 0, 0])
    ready = PLANNER.ready_pose((1.2, 0.0))
    for bad in (
        good.__class__(good.j_i, good.j_f, good.tau, good.tau + 0.1),  # released after the end
        good.__class__(good.j_i, good.j_f, 0.1, 0.05),  # faster than the shoulder goes
        good.__class__(float("nan"), good.j_f, good.tau, good.t_r),
    ):
        with pytest.raises(PlanError):
            PLANNER.windup_and_kernel(ready, bad, 0.0, 1.4)


# --- long objects ------------------------------------------------------------------------------
def test_the_held_box_s_lowest_point_is_its_lowest_corner_for_any_tool_pose():
    from throw_executor.planning import Held

    held = Held(below=0.02, above=0.005, radius=0.13, half_x=0.125, half_y=0.015)
    rng = np.random.default_rng(0)
    rotations = Rotation.random(200, random_state=1).as_matrix()
    tcp = rng.uniform(-0.5, 0.5, (200, 3))
    corners = np.array(
        [[sx * 0.125, sy * 0.015, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-0.005, 0.02)]
    )
    brute = (tcp[:, None, :] + np.einsum("nij,kj->nki", rotations, corners))[:, :, 2].min(axis=1)
    assert np.allclose(held.lowest(tcp, rotations), brute)
    capsule = Held(below=0.02, above=0.005, radius=0.13)  # no box: the capsule's bottom
    assert np.all(capsule.lowest(tcp, rotations) <= brute + 1e-12)


def test_the_held_box_s_surface_points_cover_every_face_within_the_grid_s_reach():
    from throw_executor.planning import HELD_GRID, Held

    held = Held(below=0.02, above=0.005, radius=0.13, half_x=0.125, half_y=0.015)
    rotation = Rotation.from_euler("xyz", [0.3, -0.7, 1.1]).as_matrix()
    tcp = np.array([0.4, -0.2, 0.3])
    samples = held.surface(tcp[None], rotation[None], HELD_GRID)[0]
    local = (samples - tcp) @ rotation  # back in the tool frame: on the box's faces
    half = np.array([0.125, 0.015, 0.0125])
    centre = np.array([0.0, 0.0, 0.0075])
    offset = np.abs(local - centre)
    assert np.all(offset <= half + 1e-12)
    assert np.allclose(np.max(offset / half, axis=1), 1.0)  # each on a face
    # random points of the faces: each within the grid's reach of a sample
    rng = np.random.default_rng(3)
    face_points = rng.uniform(-1, 1, (2000, 3)) * half
    axis = rng.integers(3, size=2000)
    face_points[np.arange(2000), axis] = np.sign(rng.uniform(-1, 1, 2000)) * half[axis]
    world = tcp + (face_points + centre) @ rotation.T
    gaps = np.linalg.norm(world[:, None, :] - samples[None, :, :], axis=2).min(axis=1)
    assert gaps.max() <= HELD_GRID / math.sqrt(2) + 1e-12
    with pytest.raises(ValueError, match="half sides"):
        Held(below=0.02, above=0.005, radius=0.13).surface(tcp[None], rotation[None], 0.02)


def _bar_beside_obstacle(gap: float, end_on: bool):
    """A 25 x 3 x 2.5 cm bar on the pick area held top-down, and a Task 3 obstacle (yaw 0) whose
    near face is ``gap`` m beyond the bar's centre along world x: the bar lies across x (its
    long side facing the obstacle) or along it (``end_on``: its end pointing at it). Returns the
    pre-grasp and grasp joint positions, the obstacle, and the bar as held."""
    xy = np.asarray(PICK["centre"], float)
    size = np.asarray(CFG["scene"]["obstacle"]["size"], float)
    box = Box(np.array([xy[0] + gap + size[0] / 2, xy[1], size[2] / 2]), size)
    bar = _flat_bar(xy, 0.0 if end_on else math.pi / 2)
    pre, grasp = PLANNER.pick_poses(bar)
    return pre, grasp, box, bar.held()


def test_a_held_bar_is_kept_clear_of_the_obstacle_by_its_box_not_its_capsule():
    """Held at the pre-grasp: the bar's capsule is as thick as its half diagonal (12.6 cm), so
    beside the obstacle with its long side 13.5 cm from the face it was refused though its box
    clears it by 13.5 cm; end on, its end 4 cm from the face is within the 5 cm margin."""
    margin = SETTINGS.obstacle_margin
    pre, _, box, held = _bar_beside_obstacle(0.15, end_on=False)
    assert held.radius + margin > 0.15  # the capsule alone would refuse this
    PLANNER.check_clearance(_still(pre), held=held, obstacle=box)
    capsule = replace(held, half_x=None, half_y=None)
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.check_clearance(_still(pre), held=capsule, obstacle=box)
    pre, _, box, held = _bar_beside_obstacle(0.125 + margin - 0.01, end_on=True)
    with pytest.raises(PlanError, match="obstacle") as caught:
        PLANNER.check_clearance(_still(pre), held=held, obstacle=box)
    assert "within 0.04" in str(caught.value)  # the box's end, not the capsule's axis
    pre, _, box, held = _bar_beside_obstacle(0.125 + margin + 0.03, end_on=True)
    PLANNER.check_clearance(_still(pre), held=held, obstacle=box)


def test_a_bar_lying_nearer_the_obstacle_than_the_margin_is_lifted_straight_up_not_nearer():
    """Its end 2 cm from the obstacle where it lies (the margin is 5 cm): the lift straight up
    and on up 15 cm more are planned (it comes no nearer); the same bar held there with no
    record of where it lay is refused, and so is a lift that leans 4 cm toward the obstacle."""
    pre, grasp, box, held = _bar_beside_obstacle(0.125 + 0.02, end_on=True)
    at_grasp = PLANNER.tcp_at(grasp)
    lying = replace(held, rest=(at_grasp[:3, 3], at_grasp[:3, :3]))
    PLANNER.move("lift", grasp, pre, held=lying, obstacle=box, low_tcp=True)
    quat = Rotation.from_matrix(at_grasp[:3, :3]).as_quat()
    high = PLANNER.grasp_solution(at_grasp[:3, 3] + [0.0, 0.0, 0.3], quat, seed=pre)
    PLANNER.move("up", pre, high, held=lying, obstacle=box)
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.move("lift", grasp, pre, held=held, obstacle=box, low_tcp=True)
    bar = _flat_bar(np.asarray(PICK["centre"], float) + [0.04, 0.0], 0.0)
    leaning, _ = PLANNER.pick_poses(bar)
    with pytest.raises(PlanError, match="obstacle"):
        PLANNER.move("lift", grasp, leaning, held=lying, obstacle=box, low_tcp=True)


def test_a_straight_move_keeps_the_tcp_on_the_line_and_the_arm_in_its_limits():
    """The pre-grasp to 0.5 m over it: the joint-space move strays 4 cm sideways, the straight
    one under a millimetre, its tool turned under a milliradian, every sample within the limits
    the controller checks and under the acceleration limit; from a pose 5 mrad off, the same;
    a move that turns the tool 17 deg is not a straight one, refused."""
    obj = object_on_table("soap", PICK["centre"])
    pre, _ = PLANNER.pick_poses(obj)
    top = PLANNER.tcp_at(pre)
    quat = Rotation.from_matrix(top[:3, :3]).as_quat()
    high = PLANNER.grasp_solution(top[:3, 3] + [0.0, 0.0, 0.5 - top[2, 3]], quat, seed=pre)

    def stray(traj):
        xy = np.array([PLANNER.tcp_at(q)[:2, 3] for q in traj.positions])
        return float(np.max(np.linalg.norm(xy - top[:2, 3], axis=1)))

    joint_space = PLANNER.profile("up", pre, high)
    straight = PLANNER.move("up", pre, high, straight=True)
    assert straight.straight and stray(joint_space) > 0.02 and stray(straight) < 0.001
    turns = [
        Rotation.from_matrix(top[:3, :3].T @ PLANNER.tcp_at(q)[:3, :3]).magnitude()
        for q in straight.positions
    ]
    assert max(turns) < 1e-3
    assert np.allclose(straight.positions[-1], high)
    sim_accepts(straight, pre)
    assert np.all(peak_acceleration(straight) <= ACCELERATION * (1 + 1e-6))
    assert peak_fraction(straight) <= SETTINGS.speed_fraction + 1e-9
    # from where the arm stands, a few mrad off the planned pose: turned along the way
    off = pre.copy()
    off[5] += 0.005
    nudged = PLANNER.move("up", off, high, straight=True)
    assert np.allclose(nudged.positions[-1], high) and stray(nudged) < 0.001
    turned = high.copy()
    turned[5] += 0.3
    with pytest.raises(PlanError, match="turns the tool 17.2 deg"):
        PLANNER.straight_profile("up", pre, turned)


def test_a_bar_lying_2_cm_from_the_obstacle_is_picked_straight_up_through_the_transit_pose():
    _, _, box, _ = _bar_beside_obstacle(0.125 + 0.02, end_on=True)
    bar = _flat_bar(np.asarray(PICK["centre"], float), 0.0)
    plan = PLANNER.plan_pick(PLANNER.home_pose(), bar, basket_xy(1.2, 10.0), obstacle=box)
    assert [m.name for m in plan.moves() if m.straight] == ["approach (down)", "to_ready (up)"]


def _flat_bar(xy, yaw=0.0) -> ObjectView:
    """A 25 cm x 3 cm x 2.5 cm bar lying on the table (a ruler, a spatula)."""
    size = np.array([0.25, 0.03, 0.025])
    grasp = np.array([xy[0], xy[1], 0.0125])
    quat = (Rotation.from_euler("z", yaw) * Rotation.from_euler("x", math.pi)).as_quat()
    return ObjectView(np.array([xy[0], xy[1], 0.0125]), size, grasp, quat)


@pytest.mark.parametrize("yaw", [0.0, 0.7, -1.2])
def test_a_25_cm_long_flat_object_is_picked_and_kept_clear_of_the_table(yaw):
    obj = _flat_bar((0.5, -0.45), yaw)
    target = basket_xy(1.2, 10.0)
    plan = PLANNER.plan_pick(PLANNER.home_pose(), obj, target)  # no PlanError: picked
    held = plan.held
    # where it lay: the grasp's TCP (the obstacle check lets it rise from there no nearer)
    assert np.allclose(held.rest[0], PLANNER.tcp_at(plan.grasp)[:3, 3])
    clearance = PLANNER.settings.table_clearance
    for leg in plan.to_ready:
        from throw_core.arm_model import batch_frames, chain_points

        frames = batch_frames(PLANNER.dh, leg.positions)
        points, _, tcp = chain_points(PLANNER.dh, PLANNER.tcp_offset, frames)
        lowest = held.lowest(points[:, tcp], frames[:, -1, :3, :3])
        assert lowest.min() >= clearance - 1e-9, leg.name


def test_without_the_flipped_wrist_grasp_the_pick_stays_on_the_wrist_down_branch():
    """flipped_wrist_grasp (config/executor_node.yaml, a switch to the slow cycle's grasp): on,
    the pick from home takes the wrist-flipped branch (wrist 2 at +90 deg as in the throwing
    posture: no wrist-2 turn to the ready pose); off, every candidate is on the wrist-down branch
    (wrist 2 near -90 deg) and the pick still plans."""
    import dataclasses

    obj = object_on_table("coke_can", PICK["centre"])
    home, target = PLANNER.home_pose(), basket_xy(1.2, 10.0)
    flipped = PLANNER.plan_pick(home, obj, target)
    assert abs(math.degrees(flipped.grasp[4]) - 90.0) < 30.0
    assert abs(flipped.grasp[4] - flipped.ready[4]) < math.radians(30.0)
    down = MotionPlanner(CFG, dataclasses.replace(SETTINGS, flipped_wrist_grasp=False))
    via = (home, down.ready_pose(target))
    candidates = down.grasp_candidates(obj.grasp_position, obj.grasp_orientation, via)

    def wrist_down(q):  # wrist 2 at -90 deg, or a whole turn from it
        return abs(math.remainder(q[4] + math.pi / 2, 2 * math.pi)) < math.radians(30.0)

    assert candidates and all(wrist_down(q) for q in candidates)
    assert wrist_down(down.plan_pick(home, obj, target).grasp)


def test_the_seats_of_a_flat_object_picked_from_the_table_and_of_one_held_at_its_centre():
    """Held.seats: a 3 cm bar grasped as perception grasps it (the fingertips kept off the
    table) sits 25 mm farther out along the tool axis than the training world holds it (at its
    centre); an object grasped at its centre sits where training held it."""
    from throw_core.objects import grasp_height

    gripper = CFG["robot"]["gripper"]
    size = np.array([0.09, 0.055, 0.03])
    quat = Rotation.from_euler("x", math.pi).as_quat()
    grasp_z = grasp_height(0.015, 0.03, gripper, floor=0.0)  # perception's rule
    soap = ObjectView(np.array([0.5, -0.4, 0.015]), size, np.array([0.5, -0.4, grasp_z]), quat)
    trained, held = soap.held().seats(gripper)
    assert trained == pytest.approx(0.0)
    assert held == pytest.approx(0.025)
    at_centre = replace(soap, grasp_position=np.array([0.5, -0.4, 0.015]))
    assert at_centre.held().seats(gripper) == pytest.approx((0.0, 0.0))
