"""The free-running sim behind the sim node: trajectory refusals, execution, gripper latency,
grasping, and a whole pick-and-throw that lands."""

import math
from collections import deque

import numpy as np
import pytest
import yaml

from throw_core.config import ConfigError, config_dir, load_objects
from throw_core.kinematics import inverse_kinematics
from throw_core.objects import grasp_point
from throw_sim.sim_runner import CommandError, SimRunner


@pytest.fixture(scope="module")
def runner(cfg):
    r = SimRunner(cfg)
    yield r
    r.close()


def run_for(runner, seconds):
    for _ in range(int(round(seconds / runner.world.dt))):
        runner.step()


def move(runner, q_goal, duration):
    q_goal = np.asarray(q_goal, dtype=float)
    runner.command_trajectory(runner.joint_names, [(duration, q_goal, np.zeros(6))])
    run_for(runner, duration + 0.3)


@pytest.mark.parametrize(
    "make_points, reason",
    [
        (lambda q: [(1.0, q + np.r_[0, 0, 0, 0, 0, 7.0], None)], "beyond"),  # past +-360 deg
        (lambda q: [(0.1, q + np.r_[0, 1.0, 0, 0, 0, 0], None)], "over the limit"),  # 10 rad/s
        (lambda q: [(1.0, q, np.r_[0, 4.0, 0, 0, 0, 0])], "exceeds"),  # commanded 4 rad/s
        (lambda q: [(0.5, q, None), (0.5, q, None)], "increase"),
        (lambda q: [(0.0, q + 0.5, None)], "jump"),
        (lambda q: [(1.0, q[:5], None)], "6 finite"),
        (lambda q: [(1.0, q + np.r_[np.nan, 0, 0, 0, 0, 0], None)], "6 finite"),
        (lambda q: [], "no points"),
    ],
)
def test_over_limit_or_malformed_trajectories_are_refused_and_nothing_moves(
    runner, make_points, reason
):
    runner.start_episode(task=1, object_name="apple", seed=0)
    q0 = runner.arm_positions()
    with pytest.raises(CommandError, match=reason):
        runner.command_trajectory(runner.joint_names, make_points(q0))
    run_for(runner, 0.3)
    assert np.allclose(runner.arm_positions(), q0, atol=2e-3)


def test_wrong_joint_names_are_refused(runner):
    with pytest.raises(CommandError, match="six arm joints"):
        runner.command_trajectory(["a", "b", "c", "d", "e", "f"], [(1.0, np.zeros(6), None)])


def test_a_valid_trajectory_is_executed_within_the_speed_limit(runner):
    runner.start_episode(task=1, object_name="apple", seed=0)
    q0 = runner.arm_positions()
    goal = q0 + np.radians([30, -20, 25, 10, -15, 40])
    runner.world._max_joint_speed = 0.0
    move(runner, goal, 1.5)
    assert np.allclose(runner.arm_positions(), goal, atol=0.01)
    assert runner.world._max_joint_speed <= math.pi * 1.01


def test_joint_names_in_another_order_are_mapped(runner):
    runner.start_episode(task=1, object_name="apple", seed=0)
    q0 = runner.arm_positions()
    goal = q0 + np.radians([10, 0, 0, 0, 0, -20])
    names = list(reversed(runner.joint_names))
    runner.command_trajectory(names, [(1.0, goal[::-1], None)])
    run_for(runner, 1.3)
    assert np.allclose(runner.arm_positions(), goal, atol=0.01)


def test_gripper_commands_apply_after_the_latency(cfg):
    r = SimRunner(cfg, gripper_latency=0.05)
    try:
        r.start_episode(task=1, object_name="apple", seed=0)
        start = r._finger_opening()
        r.command_gripper(0.0)
        run_for(r, 0.045)
        assert r._finger_opening() == pytest.approx(start, abs=1e-4)  # not yet
        run_for(r, 0.1)
        assert r._finger_opening() < start - 0.005  # closing after 50 ms
        with pytest.raises(CommandError):
            r.command_gripper(0.5)
        with pytest.raises(CommandError):
            r.command_gripper(float("nan"))
    finally:
        r.close()


def test_a_stamped_gripper_command_acts_at_its_stamp_and_a_stop_calls_it_off(cfg):
    r = SimRunner(cfg, gripper_latency=0.02)
    try:
        r.start_episode(task=1, object_name="apple", seed=0)
        start, at = r._finger_opening(), r.time + 0.3
        r.command_gripper(0.0, at=at)
        applied = None
        while applied is None and r.time < at + 0.2:
            r.step()
            if r.pending_gripper == deque():
                applied = r.time
        # acted on at the stamp plus the latency, to the physics step
        assert at + 0.02 <= applied <= at + 0.02 + 2 * r.world.dt
        assert r._finger_opening() < start
        # a later command replaces one not acted on yet; a protective stop calls a scheduled
        # one off
        r.command_gripper(0.14, at=r.time + 0.5)
        r.command_gripper(0.0, at=r.time + 1.0)
        assert len(r.pending_gripper) == 1
        r.stop_arm()
        assert not r.pending_gripper
        with pytest.raises(CommandError, match="finite"):
            r.command_gripper(0.1, at=float("inf"))
    finally:
        r.close()


def test_a_command_stamped_a_moment_past_still_acts_its_latency_after_the_stamp(cfg):
    # the gripper controller stamps a goal with its arrival; sim_node takes it in a few ms later
    r = SimRunner(cfg, gripper_latency=0.05)
    try:
        r.start_episode(task=1, object_name="apple", seed=0)
        for _ in range(10):
            r.step()
        received = r.time - 0.03  # 30 ms before this step, within the 50 ms latency
        r.command_gripper(0.0, at=received)
        assert r.pending_gripper[0][0] == pytest.approx(received + 0.05)
        late = r.time - 0.08  # its latency already past: at once, not later still
        r.command_gripper(0.0, at=late)
        assert r.pending_gripper[0][0] == pytest.approx(r.time)
        r.command_gripper(0.0)  # unstamped: on arrival, then the latency
        assert r.pending_gripper[0][0] == pytest.approx(r.time + 0.05)
    finally:
        r.close()


def pick(runner, truth=None):
    """Top-down grasp of the object on the table with the DH IK (test's own planner), at
    ``truth`` (default: the object's centre of mass)."""
    truth = runner.ground_truth()["object"]["position"] if truth is None else truth
    k = runner.kernel
    seed = np.radians([math.degrees(math.atan2(truth[1], truth[0])) + 180, -80, 100, -110, -90, 0])
    down = np.diag([1.0, -1.0, -1.0])
    poses = []
    for height in (0.15, 0.0):
        target = np.eye(4)
        target[:3, :3] = down
        target[:3, 3] = [truth[0], truth[1], truth[2] + height]
        seed = inverse_kinematics(k.dh, target, seed, k.tcp_offset)
        poses.append(seed)
    move(runner, poses[0], 2.0)
    move(runner, poses[1], 1.0)
    runner.command_gripper(0.0)
    run_for(runner, 1.0)
    return poses


def test_closing_on_an_object_grasps_it_and_lifting_carries_it(runner):
    runner.start_episode(task=1, object_name="coke_can", seed=1)
    poses = pick(runner)
    assert runner.held
    move(runner, poses[0], 1.0)
    assert runner.ground_truth()["object"]["position"][2] > 0.12  # lifted off the table


def test_a_close_on_the_held_object_stalls_on_it_and_keeps_it(runner):
    """The executor calls a scheduled open off with a close (a cancel, a protective stop): the
    pads stay on the object, as a real gripper's stall on it, and it stays in the hand."""
    runner.start_episode(task=1, object_name="coke_can", seed=1)
    poses = pick(runner)
    assert runner.held
    opening = runner.finger_state()[0]
    runner.command_gripper(0.0)
    run_for(runner, 1.0)
    assert runner.held and runner.finger_state()[0] == pytest.approx(opening, abs=0.002)
    move(runner, poses[0], 1.0)
    assert runner.ground_truth()["object"]["position"][2] > 0.12  # still carried


def test_the_held_objects_record_gives_its_pose_in_the_hand_and_the_release(cfg):
    """Evaluation only: with record_held on, a release appends the object's centre of mass in the
    TCP frame as the pads closed (picked at the centre of mass: at the TCP, within the pads'
    give), its most movement in the hand and the release velocities; nothing without it."""
    runner = SimRunner(cfg)  # its own: the module's runner's later throw depends on its history
    try:
        _held_record(runner)
    finally:
        runner.close()


def _held_record(runner):
    runner.start_episode(task=1, object_name="coke_can", seed=1)
    pick(runner)
    runner.command_gripper(0.14)
    run_for(runner, 0.2)
    assert not runner.held and not runner.held_records  # off by default
    runner.record_held = True
    runner.start_episode(task=1, object_name="coke_can", seed=1)
    poses = pick(runner)
    move(runner, poses[0], 1.0)
    runner.command_gripper(0.14)
    run_for(runner, 0.1)
    (record,) = [r for r in runner.held_records if "grasp" in r]
    # this test's pick goes down to the centre of mass, deeper than the executor's grasp: the
    # palm touches the can's top (recorded once); nothing else is touched (the base stands on the
    # table, the pads' grasp is not a touch)
    touches = [(r["contact"], r["link"]) for r in runner.held_records if "contact" in r]
    assert touches == [("object", "gripper_palm")]
    # each trajectory's tracking: the most each joint fell behind its setpoint (the test's moves
    # are slow: well under a degree)
    tracking = [r for r in runner.held_records if "tracking" in r]
    assert len(tracking) >= 2
    assert all(max(abs(e) for e in r["max_error"]) < math.radians(2.0) for r in tracking)
    assert record["seed"] == 1 and record["object"] == "coke_can"
    assert np.linalg.norm(record["grasp"]["in_tcp"][:3]) < 0.01
    assert record["grasp"]["tilt_deg"] < 5.0 and record["max_shift_m"] < 0.01
    release = record["release"]
    assert release["time"] > record["grasp"]["time"]
    assert len(release["object_velocity"]) == 3 and len(release["q"]) == 6
    assert record["history"] and len(record["history"][-1]) == 1 + 4 * 6 + 3 + 4


def test_pick_and_kernel_throw_through_the_runner_lands_in_a_static_basket(runner, cfg):
    from throw_core.analytic import AnalyticThrower

    runner.start_episode(task=1, object_name="coke_can", seed=2, basket_position=(1.2, 0.1))
    pick(runner)
    assert runner.held
    goal = runner.world.basket_centre()
    params = AnalyticThrower.from_config(runner.kernel, cfg).solve(goal)
    _, pan = runner.kernel.aim_and_pan(goal, np.zeros(3), params.t_r)
    start_q, _ = runner.kernel.sample(params, pan, 0.0)
    move(runner, runner.kernel.joint_positions(pan, -math.pi / 2), 3.0)  # the ready pose first
    move(runner, start_q, 2.0)
    times, q, qd = runner.kernel.trajectory(params, pan, 0.01)
    runner.command_trajectory(runner.joint_names, list(zip(times[1:], q[1:], qd[1:])))
    start = runner.time
    released = False
    outcome = None
    while runner.time - start < 6.0 and outcome is None:
        if not released and runner.time - start >= params.t_r:
            runner.command_gripper(0.14)
            released = True
        runner.step()
        outcome = runner.poll_outcome()
    assert outcome is not None and outcome.release_time is not None
    assert outcome.success, outcome.category


def test_randomised_episodes_draw_within_the_profile_and_keep_the_scene(cfg):
    plain, randomised = SimRunner(cfg), SimRunner(cfg, randomization="full_stack")
    try:
        for seed in range(5):
            a = plain.start_episode(task=2, object_set="unseen", seed=seed)
            b = randomised.start_episode(task=2, object_set="unseen", seed=seed)
            draws = b["randomization"]
            assert set(draws) == {
                "mass_scale",
                "friction_scale",
                "restitution_add",
                "open_latency",
                "basket_speed_scale",
                "depth_noise_std",
                "rgb_noise_std",
            }
            assert 0.8 <= draws["mass_scale"] <= 1.2 and 0.0 <= draws["open_latency"] <= 0.06
            # the same scene, the basket faster or slower by the drawn scale
            assert a["object_name"] == b["object_name"]
            assert b["spec"].basket_xy == pytest.approx(a["spec"].basket_xy)
            assert np.asarray(b["spec"].basket_velocity) == pytest.approx(
                np.asarray(a["spec"].basket_velocity) * draws["basket_speed_scale"]
            )
            mass = randomised.world.pb.getDynamicsInfo(randomised.world.object_id, -1)[0]
            assert mass == pytest.approx(
                cfg["objects"][b["object_name"]]["mass"] * draws["mass_scale"]
            )
            assert randomised.gripper_latency == draws["open_latency"]
        assert (
            plain.draws == {} and plain.gripper_latency == cfg["throw"]["gripper"]["open_latency"]
        )
    finally:
        plain.close()
        randomised.close()


def test_a_moving_baskets_path_stays_in_the_goal_region(cfg):
    """Both ends of the back-and-forth path lie in the region's radius and azimuth bounds (the
    policy refuses a basket outside them): once only the radius was kept. A centre close to the
    edge keeps the shortest path, 2 cm either side: that much slack."""
    region = cfg["throw"]["goal_region"]
    r = SimRunner(cfg)
    try:
        for seed in range(60):
            spec = r.start_episode(task=2, seed=seed)["spec"]
            direction = np.asarray(spec.basket_velocity) / np.linalg.norm(spec.basket_velocity)
            for sign in (-1, 1):
                end = np.asarray(spec.basket_xy) + sign * spec.basket_path_half_length * direction
                assert (
                    region["radius"][0] - 0.02 <= np.linalg.norm(end) <= region["radius"][1] + 0.02
                )
                azimuth = math.degrees(math.atan2(end[1], end[0]))
                assert (
                    region["azimuth_deg"][0] - 1.2 <= azimuth <= region["azimuth_deg"][1] + 1.2
                ), seed
    finally:
        r.close()


def test_a_triggered_basket_stands_until_moved_then_reaches_its_start_after_the_lead_in(cfg):
    r = SimRunner(cfg)
    try:
        reference = r.start_episode(task=2, seed=4)[
            "spec"
        ]  # back and forth, for the sampled start
        r2 = SimRunner(cfg)
        try:
            info = r2.start_episode(task=2, seed=4, basket_motion="on_trigger", basket_lead_in=1.5)
            spec = info["spec"]
            assert spec.basket_path_half_length is None
            waiting = r2.world.basket_centre().copy()
            run_for(r2, 0.5)
            assert r2.world.basket_centre() == pytest.approx(waiting)  # stands
            assert np.all(r2.world.basket_velocity() == 0)
            assert r2.move_basket() and not r2.move_basket()
            run_for(r2, 1.5)
            # sample_episode's start: one reference time before the back-and-forth path's centre
            velocity = np.asarray(spec.basket_velocity)
            start = (
                np.asarray(reference.basket_xy)
                - velocity * cfg["throw"]["goal_region"]["reference_time"]
            )
            assert r2.world.basket_centre()[:2] == pytest.approx(
                start, abs=2 * np.linalg.norm(velocity) * r2.world.dt
            )
            assert r2.world.basket_velocity()[:2] == pytest.approx(velocity)
        finally:
            r2.close()
        with pytest.raises(CommandError):
            r.start_episode(task=2, seed=4, basket_motion="sideways")
    finally:
        r.close()


def test_a_straight_basket_sets_off_with_its_episode_and_passes_its_start_after_the_lead_in(
    cfg,
):
    """basket_motion straight: on_trigger's basket without the trigger."""
    triggered, straight = SimRunner(cfg), SimRunner(cfg)
    try:
        waiting = triggered.start_episode(
            task=2, seed=4, basket_motion="on_trigger", basket_lead_in=1.5
        )["spec"]
        spec = straight.start_episode(
            task=2, seed=4, basket_motion="straight", basket_lead_in=1.5
        )["spec"]
        assert spec.basket_xy == waiting.basket_xy and spec.basket_motion == "straight"
        assert spec.basket_motion_start == pytest.approx(straight.basket_delay)
        assert not straight.move_basket()  # nothing waits
        assert triggered.move_basket()
        run_for(straight, 1.0)
        run_for(triggered, 1.0)
        assert straight.world.basket_centre() == pytest.approx(triggered.world.basket_centre())
        assert straight.world.basket_velocity()[:2] == pytest.approx(spec.basket_velocity)
    finally:
        triggered.close()
        straight.close()


def test_a_hand_basket_moves_from_the_episodes_start_as_its_seed_says(cfg):
    from throw_core.basket_motion import HandMotion

    r = SimRunner(cfg)
    try:
        spec = r.start_episode(task=2, seed=6, basket_motion="hand")["spec"]
        assert spec.basket_motion == "hand" and spec.basket_motion_start == 0.0
        motion = HandMotion.from_config(spec.basket_xy, spec.basket_velocity, spec.hand_seed, cfg)
        run_for(r, 2.0)
        xy, v = motion.state(r.world.time)
        assert r.world.basket_centre()[:2] == pytest.approx(xy)
        assert r.world.basket_velocity()[:2] == pytest.approx(v)
        # the basket body follows its commanded centre (the hold constraint), within a few mm
        body, _ = r.world.pb.getBasePositionAndOrientation(r.world.basket_id)
        assert np.asarray(body)[:2] == pytest.approx(xy, abs=0.01)
        # Task 1's basket stands, whatever the motion
        spec = r.start_episode(task=1, seed=6, basket_motion="hand")["spec"]
        assert spec.hand_seed is None and spec.basket_motion == "straight"
    finally:
        r.close()


def test_any_trajectory_the_controller_accepts_keeps_the_ur5e_limits(cfg):
    """Property (hypothesis): random trajectories -- near or beyond the limits, with or without
    velocities -- are either refused, or every setpoint the controller then plays is within the
    position limits and, to the 1% the curve check allows, the speed limit."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    from throw_sim.sim_runner import TrajectoryFollower

    arm = cfg["robot"]["ur5e"]
    position_limit, velocity_limit = (
        np.asarray(arm["position_limit"]),
        np.asarray(arm["velocity_limit"]),
    )
    counts = {"accepted": 0, "refused": 0}
    joint = st.floats(-1.2, 1.2)
    point = st.tuples(
        st.floats(0.01, 1.5),
        st.lists(joint, min_size=6, max_size=6),
        st.one_of(st.none(), st.lists(st.floats(-1.2, 1.2), min_size=6, max_size=6)),
    )

    @settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(
        start=st.lists(st.floats(-0.9, 0.9), min_size=6, max_size=6),
        scale=st.floats(0.5, 6.5),
        points=st.lists(point, min_size=1, max_size=4),
    )
    def check(start, scale, points):
        follower = TrajectoryFollower(
            arm["joint_names"], position_limit, velocity_limit, cfg["throw"]["trajectory_limits"]
        )
        q_now = np.asarray(start) * position_limit
        t, trajectory = 0.0, []
        for dt, q, v in points:
            t += dt
            trajectory.append(
                (
                    t,
                    q_now + np.asarray(q) * scale,
                    None if v is None else np.asarray(v) * velocity_limit * scale / 3,
                )
            )
        try:
            checked = follower.validate(arm["joint_names"], trajectory, q_now)
        except CommandError:
            counts["refused"] += 1
            return
        counts["accepted"] += 1
        follower.start(checked, 0.0, q_now)
        for s in np.arange(0.0, t + 0.05, 1 / 240):
            q, qd = follower.setpoint(s)
            assert np.all(np.abs(q) <= position_limit + 1e-9)
            assert np.all(np.abs(qd) <= velocity_limit * 1.01 + 1e-9)

    check()
    print(
        f"\ntrajectories tried: {sum(counts.values())} "
        f"({counts['accepted']} accepted, {counts['refused']} refused)"
    )
    assert counts["accepted"] > 20 and counts["refused"] > 20


@pytest.mark.parametrize("late_start", [True, False])
def test_a_triggered_basket_that_must_wait_far_out_sets_off_at_once_or_late(cfg, late_start):
    """Baskets heading away from the robot would wait on the arm's side: they wait beyond its
    reach. With basket_late_start they set off later and still pass their sampled start
    basket_lead_in after the trigger; without, they set off at the trigger and pass it sooner,
    on the same line at the same speed."""
    plain, triggered = SimRunner(cfg), SimRunner(cfg)
    try:
        delayed = 0
        for seed in range(40):
            reference = plain.start_episode(task=2, seed=seed)["spec"]
            spec = triggered.start_episode(
                task=2,
                seed=seed,
                basket_motion="on_trigger",
                basket_lead_in=5.0,
                basket_late_start=late_start,
            )["spec"]
            velocity = np.asarray(spec.basket_velocity)
            start = (
                np.asarray(reference.basket_xy)
                - velocity * cfg["throw"]["goal_region"]["reference_time"]
            )
            assert (
                np.linalg.norm(spec.basket_xy)
                >= cfg["throw"]["sim"]["basket_wait_min_radius"] - 1e-9
            )
            t0 = triggered.world.time
            assert triggered.move_basket()
            waited_near = not np.allclose(spec.basket_xy, start - velocity * 5.0)
            delayed += waited_near
            if late_start or not waited_near:
                assert triggered.basket_delay == pytest.approx(
                    5.0
                    - np.linalg.norm(start - np.asarray(spec.basket_xy)) / np.linalg.norm(velocity)
                )
                at = triggered.world.basket_centre(t0 + 5.0)[:2]
                assert at == pytest.approx(start, abs=1e-6), seed
            else:  # it set off at the trigger: moving at once, past its start at 5 s
                assert triggered.basket_delay == 0.0
                assert triggered.world.basket_centre(t0 + 0.5)[:2] == pytest.approx(
                    np.asarray(spec.basket_xy) + velocity * 0.5, abs=1e-6
                )
                beyond = triggered.world.basket_centre(t0 + 5.0)[:2] - start
                assert float(beyond @ velocity) > 0.0, seed
        assert delayed > 0
    finally:
        plain.close()
        triggered.close()


# --- object sets: any objects file -----------------------------------------------------------

USER_OBJECT = {
    "set": "unseen",
    "mass": 0.15,
    "colour": [0.45, 0.15, 0.60, 1.0],
    "shapes": [{"type": "box", "size": [0.06, 0.05, 0.08]}],
}


def objects_file(tmp_path, objects: dict, name: str = "my_objects.yaml") -> str:
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"objects": objects}))
    return str(path)


def test_an_episode_of_an_object_only_in_a_user_file_starts(cfg, tmp_path):
    path = objects_file(tmp_path, {"purple_brick": USER_OBJECT})
    r = SimRunner(cfg, object_set=path)
    try:
        for name in ("purple_brick", ""):  # by name, and drawn from the runner's set
            assert r.start_episode(1, name, seed=3)["object_name"] == "purple_brick"
            assert r.ground_truth()["object"]["name"] == "purple_brick"
        pick(r)  # it is on the table, and the fingers take it
        assert r.held
        # the set's names are the file's own: a catalog object is not one of them
        with pytest.raises(CommandError, match=r"'apple'; object set .*my_objects\.yaml"):
            r.start_episode(1, "apple", seed=3)
        # an episode may name another set
        assert r.start_episode(1, "apple", "all", seed=3)["object_name"] == "apple"
    finally:
        r.close()
    r = SimRunner(cfg)  # the catalog's objects by default; a request names the file
    try:
        info = r.start_episode(1, "purple_brick", path, seed=3)
        assert info["object_name"] == "purple_brick"
        with pytest.raises(CommandError, match=r"unknown object 'purple_brick'; object set 'all'"):
            r.start_episode(1, "purple_brick", seed=3)
    finally:
        r.close()


def test_a_bad_objects_file_is_refused_naming_the_file_the_key_and_the_reason(cfg, tmp_path):
    bad = objects_file(tmp_path, {"purple_brick": dict(USER_OBJECT, mass=-1)}, "bad.yaml")
    why = r"bad\.yaml: objects\.purple_brick\.mass: expected a positive number, got -1"
    with pytest.raises(ConfigError, match=why):
        SimRunner(cfg, object_set=bad)
    with pytest.raises(ConfigError, match=r"missing\.yaml: no such file"):
        SimRunner(cfg, object_set=str(tmp_path / "missing.yaml"))
    r = SimRunner(cfg, object_set="seen")
    try:
        with pytest.raises(ConfigError, match=why):
            r.use_object_set(bad)
        assert r.object_set == "seen"  # kept
        assert cfg["objects"][r.start_episode(1, seed=0)["object_name"]]["set"] == "seen"
        with pytest.raises(ConfigError, match=why):  # an episode's own set: refused as well
            r.start_episode(1, "", bad, seed=0)
    finally:
        r.close()


UR_OBJECTS = load_objects(config_dir() / "objects_ur.yaml")


@pytest.fixture(scope="module")
def ur_runner(cfg):
    r = SimRunner(cfg, object_set=str(config_dir() / "objects_ur.yaml"))
    yield r
    r.close()


@pytest.mark.parametrize("name", sorted(UR_OBJECTS))
def test_each_real_robot_object_is_picked_at_its_grasp_point_and_lifted(ur_runner, cfg, name):
    """The paper's U-R objects (config/objects_ur.yaml) in the fingers of the 2F-140: closed
    across y at the grasp point (throw_core.objects, the fingertips above the table as
    perception's grasp keeps them), held and lifted off the table."""
    r = ur_runner
    r.start_episode(task=1, object_name=name, seed=4)
    run_for(r, 0.2)  # settled
    spec = UR_OBJECTS[name]
    frame = np.asarray(r.ground_truth()["object"]["position"]) - np.asarray(spec["com_offset"])
    target = frame + grasp_point(spec, cfg["robot"])
    target[2] = max(target[2], cfg["robot"]["gripper"]["finger_size"][2] / 2 + 0.005)
    poses = pick(r, target)
    assert r.held, name
    move(r, poses[0], 1.0)
    assert r.held and r.ground_truth()["object"]["position"][2] > 0.1, name
