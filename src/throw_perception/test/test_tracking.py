"""The world model: Kalman-filter tracks, association, loss and timeout; on synthetic detections
and on frames rendered while the simulated basket moves."""

import math

import numpy as np
import pytest
from throw_sim.world import EpisodeSpec

from throw_perception import WorldModel
from throw_perception.bench_tracking import detection as _det

FPS = 30.0


def test_constant_velocity_converges_on_noisy_detections(pcfg):
    rng = np.random.default_rng(0)
    wm = WorldModel(pcfg["tracking"])
    start, velocity = np.array([1.2, 0.1, 0.075]), np.array([0.2, -0.1, 0.0])
    for i in range(31):
        t = i / FPS
        tracks = wm.update([_det(start + velocity * t + rng.normal(0, 0.004, 3))], t)
    assert len(tracks) == 1 and tracks[0].basket and tracks[0].tracked
    track = tracks[0]
    assert np.linalg.norm(track.position - (start + velocity * 1.0)) < 0.006
    assert np.linalg.norm(track.velocity - velocity) < 0.03
    assert track.covariance.shape == (6, 6) and np.all(np.linalg.eigvalsh(track.covariance) > 0)
    assert track.hits == 31 and track.first_seen == 0.0 and track.last_seen == pytest.approx(1.0)


def test_snapshot_predicts_without_changing_the_filter(pcfg):
    wm = WorldModel(pcfg["tracking"])
    for i in range(20):
        wm.update([_det([1.0 + 0.3 * i / FPS, 0.0, 0.075])], i / FPS)
    now = 19 / FPS
    ahead = wm.snapshot(now + 0.1)[0]
    again = wm.snapshot(now + 0.1)[0]
    np.testing.assert_array_equal(ahead.position, again.position)
    assert ahead.position[0] == pytest.approx(
        wm.snapshot(now)[0].position[0] + 0.1 * ahead.velocity[0]
    )
    assert np.trace(ahead.covariance) > np.trace(wm.snapshot(now)[0].covariance)
    # a long silence: reported, but no longer tracked
    assert wm.snapshot(now + 0.1)[0].tracked
    assert not wm.snapshot(now + pcfg["tracking"]["stale_after"] + 0.05)[0].tracked


def test_association_gates_kinds_and_far_detections(pcfg):
    wm = WorldModel(pcfg["tracking"])
    wm.update(
        [
            _det([1.0, 0.0, 0.075]),
            _det([0.9, 0.0, 0.11], kind="obstacle"),
            _det([0.45, -0.35, 0.05], kind="object", label="coke_can"),
        ],
        0.0,
    )
    ids = {t.kind: t.id for t in wm.snapshot()}
    # the obstacle's detection lands next to the object: kinds never mix, far jumps start new
    # tracks
    tracks = wm.update(
        [
            _det([1.002, 0.0, 0.075]),
            _det([0.9, 0.0, 0.11], kind="obstacle"),
            _det([0.45, -0.35, 0.05], kind="object", label="coke_can"),
            _det([0.45, 0.60, 0.05], kind="object", label="apple"),
        ],
        1 / FPS,
    )
    assert {t.kind: t.id for t in tracks if t.hits == 2} == ids
    assert len(tracks) == 4 and sorted(t.hits for t in tracks) == [1, 2, 2, 2]
    assert [t.label for t in tracks if t.hits == 1] == ["apple"]


def test_unseen_tracks_coast_then_drop(pcfg):
    cfg = pcfg["tracking"]
    wm = WorldModel(cfg)
    for i in range(15):
        wm.update([_det([1.0 + 0.2 * i / FPS, 0.0, 0.075])], i / FPS)
    last = 14 / FPS
    coasting = wm.update([], last + 0.5)[0]
    assert not coasting.tracked and coasting.last_seen == pytest.approx(last)
    assert coasting.position[0] == pytest.approx(
        1.0 + 0.2 * (last + 0.5), abs=0.01
    )  # predicted on
    assert wm.update([], last + cfg["timeout"] - 0.01)
    assert wm.update([], last + cfg["timeout"] + 0.01) == []


def test_labels_are_smoothed_over_frames(pcfg):
    wm = WorldModel(pcfg["tracking"])
    pos = [0.45, -0.35, 0.05]
    wm.update(
        [_det(pos, kind="object", label="beer_can", scores={"beer_can": 0.9, "banana": 0.1})], 0.0
    )
    for i in range(1, 7):
        track = wm.update(
            [_det(pos, kind="object", label="banana", scores={"beer_can": 0.05, "banana": 0.95})],
            i / FPS,
        )[0]
    assert track.label == "banana" and 0.6 < track.label_confidence < 0.8
    one_off = wm.update(
        [_det(pos, kind="object", label="beer_can", scores={"beer_can": 1.0})], 7 / FPS
    )[0]
    assert one_off.label == "banana"  # one odd frame does not flip it


def _run_basket(
    sim, cfg, perception, intrinsics, pcfg, start_xy, velocity, seconds, depth_noise=0.0
):
    """Render a frame every 1/30 s while the world steps; returns per-frame (t, track, truth pos,
    vel, det). ``depth_noise``: std (m) of Gaussian depth noise at 2.5 m, growing with
    z^2 (structured light)."""
    sim.world.setup(
        EpisodeSpec("apple", start_xy, basket_velocity=tuple(velocity)), cfg["objects"]
    )
    wm = WorldModel(pcfg["tracking"])
    rng = np.random.default_rng(1)
    rows = []
    for _ in range(int(round(seconds * FPS)) + 1):
        rgb, depth, stamp, q = sim.frame()
        if depth_noise:
            depth = (
                depth + rng.normal(0, 1, depth.shape) * depth_noise * (depth / 2.5) ** 2
            ).astype(np.float32)
        detections = perception.process(rgb, depth, intrinsics, stamp, q)
        wm.update(detections, stamp)
        pos, vel = sim.body_state(sim.world.basket_id)
        rows.append((stamp, wm.basket(), pos, vel, [d for d in detections if d.kind == "basket"]))
        sim.step(1 / FPS)
    return rows


@pytest.mark.parametrize(
    "speed, heading_deg, depth_noise",
    [(0.1, 30.0, 0.0), (0.2, 135.0, 0.0), (0.3, 250.0, 0.0), (0.3, 60.0, 0.005)],
)
def test_kalman_velocity_converges_for_a_moving_basket(
    sim, cfg, perception, intrinsics, pcfg, speed, heading_deg, depth_noise
):
    """Aims of the issue: after 0.5 s, position RMS <= 1 cm and velocity RMS <= 2 cm/s. The
    renderer's depth is exact (detections within 0.1 mm), so one run adds 5 mm of depth noise for
    the filter to work on."""
    heading = math.radians(heading_deg)
    velocity = speed * np.array([math.cos(heading), math.sin(heading)])
    rows = _run_basket(
        sim, cfg, perception, intrinsics, pcfg, (1.2, 0.1), velocity, 1.0, depth_noise
    )
    assert all(r[4] for r in rows), "the basket must be seen in every frame"
    late = [r for r in rows if r[0] >= 0.5 - 1e-9]
    pos_err = np.array([np.linalg.norm(r[1].position - r[2]) for r in late])
    vel_err = np.array([np.linalg.norm(r[1].velocity - r[3]) for r in late])
    pos_rms, vel_rms = math.sqrt(np.mean(pos_err**2)), math.sqrt(np.mean(vel_err**2))
    print(
        f"basket {speed} m/s, depth noise {depth_noise * 1000:.0f} mm: after 0.5 s position RMS "
        f"{pos_rms * 1000:.2f} mm, velocity RMS {vel_rms * 100:.2f} cm/s"
    )
    assert pos_rms <= 0.01 and vel_rms <= 0.02
    assert all(r[1].tracked for r in rows) and len({r[1].id for r in rows if r[1].basket}) == 1


def test_a_basket_leaving_the_view_coasts_then_is_dropped(sim, cfg, perception, intrinsics, pcfg):
    """Carried toward the camera at 0.3 m/s past the image's lower edge (y = -1.01 at x = 1.0)."""
    timeout = pcfg["tracking"]["timeout"]
    velocity = (0.0, -0.3)
    sim.world.setup(EpisodeSpec("apple", (1.0, -0.7), basket_velocity=velocity), cfg["objects"])
    wm = WorldModel(pcfg["tracking"])
    seen_until, frame = None, None
    for i in range(int(3.2 * FPS)):
        if seen_until is None:  # once it is gone the scene holds still: reuse the frame
            frame = sim.frame()
            truth = sim.body_state(sim.world.basket_id)[0]
            sim.step(1 / FPS)
        rgb, depth, _, q = frame
        stamp = i / FPS
        detections = perception.process(rgb, depth, intrinsics, stamp, q)
        tracks = wm.update(detections, stamp)
        baskets = [t for t in tracks if t.basket]
        has_basket = any(d.kind == "basket" for d in detections)
        if has_basket:
            assert len(baskets) == 1 and baskets[0].tracked
            # partly cut by the image border: the known-size fit still holds the centre
            assert np.linalg.norm(baskets[0].position[:2] - truth[:2]) < 0.02
        elif seen_until is None:
            assert i > 0, "the basket must start in view"
            seen_until = (i - 1) / FPS
        if seen_until is not None and not has_basket:
            if stamp - seen_until <= timeout:
                assert len(baskets) == 1 and not baskets[0].tracked
                assert baskets[0].last_seen == pytest.approx(seen_until)
                expected_y = -0.7 + velocity[1] * stamp
                assert baskets[0].position[1] == pytest.approx(expected_y, abs=0.03)  # coasting on
            else:
                assert baskets == [], "dropped after the timeout"
    assert seen_until is not None and 3.2 - 1 / FPS - seen_until > timeout


def test_a_track_reports_its_last_detection_unfiltered_beside_its_filtered_state(pcfg):
    """Track.measured (TrackedObject measured_position) is the centre of the last detection
    matched, as it came; the position is the filter's. A track not matched in the latest frame
    keeps its last detection's."""
    rng = np.random.default_rng(1)
    wm = WorldModel(pcfg["tracking"])
    for i in range(20):
        seen = np.array([1.0 + 0.3 * i / FPS, 0.0, 0.075]) + rng.normal(0, 0.004, 3)
        track = wm.update([_det(seen)], i / FPS)[0]
        np.testing.assert_array_equal(track.measured, seen)
    assert np.linalg.norm(track.position - seen) > 1e-4  # filtered: not the detection itself
    coasting = wm.update([], 20 / FPS)[0]
    np.testing.assert_array_equal(coasting.measured, seen)
    assert coasting.last_seen == pytest.approx(19 / FPS)
