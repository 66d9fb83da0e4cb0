"""The world's physics against formulas: ballistic flight, catching, bounce-outs, obstacle,
basket motion."""

import math

import numpy as np
import pytest

from throw_sim.world import EpisodeSpec

G = 9.81


def ballistic_landing(p0, v0, z_land):
    """Time and horizontal position where a point launched at p0 with v0 reaches height z_land."""
    a, b, c = -0.5 * G, v0[2], p0[2] - z_land
    t = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    return t, np.array([p0[0] + v0[0] * t, p0[1] + v0[1] * t])


@pytest.mark.parametrize("velocity", [(2.5, 0.0, 1.5), (1.8, -0.6, 2.5), (3.2, 0.4, 0.5)])
def test_released_object_lands_where_projectile_physics_says(world, cfg, velocity):
    # basket out of the way
    world.setup(EpisodeSpec("apple", basket_xy=(-0.8, 1.2)), cfg["objects"])
    radius = cfg["objects"]["apple"]["shapes"][0]["radius"]
    start = np.array([0.2, 0.0, 1.0])
    outcome = world.launch("apple", cfg["objects"], start, velocity)
    t_expected, xy_expected = ballistic_landing(start, velocity, radius)
    # The sphere touches the table top (z = 0) directly below its centre.
    assert outcome.landing_point is not None
    assert np.linalg.norm(np.array(outcome.landing_point[:2]) - xy_expected) < 0.02  # 2 cm
    assert outcome.flight_time == pytest.approx(t_expected, abs=2 * world.dt)
    # Contact is found after the step that reaches the table: up to one step of penetration.
    impact_speed = math.hypot(velocity[2], G * t_expected)
    assert abs(outcome.landing_point[2]) < impact_speed * world.dt


def test_basket_catches_a_dropped_object(world, cfg):
    world.setup(EpisodeSpec("coke_can", basket_xy=(1.2, 0.2)), cfg["objects"])
    outcome = world.launch("coke_can", cfg["objects"], (1.2, 0.2, 0.5), (0.0, 0.0, 0.0))
    assert outcome.settled
    assert outcome.success and outcome.category == "success"
    assert np.linalg.norm(outcome.miss_vector) < world.success_radius


def test_an_object_at_rest_in_a_moving_basket_is_judged_when_it_rests_in_it(world, cfg):
    """At rest in a moving basket is at rest relative to it (scene.yaml settle): the can riding
    in a basket at 0.2 m/s is judged once it has stopped in it, long before the timeout (on the
    table's frame it never slows below settle.speed). One dropped beside it on the table rests
    on the table's frame, as before."""
    timeout = cfg["scene"]["settle"]["timeout_after_release"]
    v = (0.0, 0.2)
    world.setup(EpisodeSpec("coke_can", basket_xy=(1.2, 0.0), basket_velocity=v), cfg["objects"])
    caught = world.launch("coke_can", cfg["objects"], (1.2, 0.0, 0.3), (*v, 0.0))
    assert caught.settled and caught.success and caught.category == "success"
    assert caught.sim_time < 0.5 * timeout
    world.setup(EpisodeSpec("coke_can", basket_xy=(1.2, 0.0), basket_velocity=v), cfg["objects"])
    beside = world.launch("coke_can", cfg["objects"], (1.2, -0.3, 0.2), (0.0, 0.0, 0.0))
    assert beside.settled and not beside.success and beside.sim_time < 0.5 * timeout


def test_object_dropped_beside_the_basket_is_a_miss(world, cfg):
    world.setup(EpisodeSpec("coke_can", basket_xy=(1.2, 0.2)), cfg["objects"])
    outcome = world.launch("coke_can", cfg["objects"], (1.2, -0.2, 0.3), (0.0, 0.0, 0.0))
    assert not outcome.success
    assert outcome.miss_vector[1] == pytest.approx(-0.4, abs=0.05)


def test_bounce_out_counts_as_a_miss(world, cfg):
    world.setup(EpisodeSpec("apple", basket_xy=(1.2, 0.0)), cfg["objects"])
    bouncy = {k: dict(v) for k, v in cfg["objects"].items()}
    bouncy["apple"] = dict(bouncy["apple"], restitution=1.0)
    world.pb.changeDynamics(world.basket_id, -1, restitution=1.0)
    try:
        # Lands on the basket floor, then bounces high and out over the far wall.
        outcome = world.launch("apple", bouncy, (0.95, 0.0, 1.2), (0.6, 0.0, 0.0))
    finally:
        world.pb.changeDynamics(
            world.basket_id, -1, restitution=cfg["scene"]["basket"]["restitution"]
        )
    first_touch = np.array(outcome.landing_point[:2])
    # it went in first
    assert np.linalg.norm(first_touch - np.array([1.2, 0.0])) < world.success_radius
    assert not outcome.success
    assert outcome.category == "bounced_out"


def test_obstacle_contact_is_detected(world, cfg):
    world.setup(
        EpisodeSpec("coke_can", basket_xy=(1.5, 0.0), obstacle_xy=(1.0, 0.0)), cfg["objects"]
    )
    outcome = world.launch("coke_can", cfg["objects"], (0.6, 0.0, 0.15), (2.0, 0.0, 0.5))
    assert outcome.obstacle_contact
    assert outcome.category == "obstacle"


def test_object_passing_over_the_obstacle_does_not_touch_it(world, cfg):
    world.setup(
        EpisodeSpec("coke_can", basket_xy=(1.5, 0.0), obstacle_xy=(1.0, 0.0)), cfg["objects"]
    )
    outcome = world.launch("coke_can", cfg["objects"], (0.6, 0.0, 0.6), (2.0, 0.0, 1.0))
    assert not outcome.obstacle_contact


@pytest.mark.parametrize("velocity", [(0.25, 0.0), (-0.1, 0.2), (0.05, -0.05)])
def test_moving_basket_follows_the_commanded_velocity(world, cfg, velocity):
    world.setup(
        EpisodeSpec("apple", basket_xy=(1.2, 0.0), basket_velocity=velocity), cfg["objects"]
    )
    for _ in range(int(0.5 / world.dt)):
        world._step()
    start_pos = np.array(world.pb.getBasePositionAndOrientation(world.basket_id)[0])
    for _ in range(int(1.0 / world.dt)):
        world._step()
    end_pos = np.array(world.pb.getBasePositionAndOrientation(world.basket_id)[0])
    measured = (end_pos - start_pos)[:2] / 1.0
    assert np.allclose(measured, velocity, atol=0.003)  # m/s
    assert np.linalg.norm(end_pos[:2] - world.basket_centre()[:2]) < 0.005  # on its commanded path
    assert abs(end_pos[2] - world.basket_height / 2) < 0.005  # and level


def test_thrown_object_leaves_with_the_hand_velocity(world, cfg):
    """No velocity is set by hand: at release the object moves as the hand did (rigid grasp)."""
    from throw_core.kernel import KernelParams
    from throw_core.kinematics import joint_axis_jacobian_column

    world.setup(EpisodeSpec("coke_can", basket_xy=(1.2, 0.0)), cfg["objects"])
    k = world.kernel
    params = KernelParams(math.radians(-150), math.radians(-60), 1.0, 0.5)
    pan = k.pan_for_aim((1.2, 0.0))
    outcome = world.throw(params, pan, open_latency=0.0)
    assert outcome.release_velocity is not None
    # Hand speed at release from the commanded profile (peak of the quintic at t = tau/2).
    rate = 1.875 * (params.j_f - params.j_i) / params.tau
    q = k.joint_positions(pan, (params.j_i + params.j_f) / 2)
    expected = joint_axis_jacobian_column(k.dh, q, 1, np.array(outcome.release_position)) * rate
    assert np.linalg.norm(np.array(outcome.release_velocity) - expected) < 0.1 * np.linalg.norm(
        expected
    )


def test_an_object_at_rest_in_a_corner_is_outside_the_inscribed_cylinder(world, cfg):
    """The paper's rule: success is inside the cylinder fitted in the basket, so a corner is a
    miss — reported as in_corner, not as a bounce-out."""
    world.setup(EpisodeSpec("peach", basket_xy=(1.2, 0.0)), cfg["objects"])
    # The peach (r 3.5 cm) against both walls of a corner: its centre is sqrt(2) (0.125 - 0.035)
    # = 0.127 m from the basket's axis, just outside the 0.125 m cylinder.
    corner = (1.2 + 0.089, 0.0 + 0.089, 0.06)
    outcome = world.launch("peach", cfg["objects"], corner, (0.0, 0.0, 0.0))
    assert world.inside_walls(outcome.final_position)
    assert not outcome.success and outcome.category == "in_corner"
    assert np.hypot(*outcome.miss_vector) > world.success_radius
