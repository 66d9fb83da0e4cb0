"""The camera's render worker (throw_sim.render_worker), ROS-free: its frames are the in-process
render's, pixel for pixel; it renders one frame at a time; it ends with its parent."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from throw_sim.render_worker import CameraWorker, MirrorScene, no_return, snapshot
from throw_sim.sim_runner import SimRunner
from throw_sim.world import ThrowWorld

WIDTH, HEIGHT = 160, 120


def alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.fixture(scope="module")
def runner(cfg):
    """A Task 3 scene (basket and obstacle placed) with the object on the table."""
    r = SimRunner(cfg, object_set="seen")
    r.start_episode(3, object_name="coke_can", seed=5)
    yield r
    r.close()


def _pose_arm(runner, shoulder: float, opening: float):
    """The arm over the table with the fingers at ``opening`` (m between the pads)."""
    w = runner.world
    q = np.array(runner.home, dtype=float)
    q[1] = shoulder
    w._set_arm(q)
    for joint in w.finger_joints:
        w.pb.resetJointState(w.robot_id, joint, opening / 2, 0.0)


def _same_frame(expected, got, far):
    rgb, depth = expected
    assert got[0].dtype == np.uint8 and got[0].shape == (HEIGHT, WIDTH, 3)
    assert np.array_equal(rgb, got[0])
    assert np.array_equal(no_return(depth, far), got[1], equal_nan=True)


def test_the_mirror_renders_what_the_world_renders(cfg, runner):
    w = runner.world
    far = cfg["scene"]["camera"]["far"]
    mirror = MirrorScene(cfg)
    try:
        for shoulder, opening in ((-1.2, 0.14), (-0.9, 0.06)):
            _pose_arm(runner, shoulder, opening)
            for _ in range(5):
                runner.step()  # the arm's links and the object where the physics put them
            mirror.apply(snapshot(w))
            rgb, depth = mirror.render(WIDTH, HEIGHT)
            _same_frame(w.render(WIDTH, HEIGHT), (rgb, no_return(depth, far)), far)
        # the object gone (an episode's end): the mirror's too
        spec, body = w.object_spec, w.object_id
        pose = w.pb.getBasePositionAndOrientation(body)
        runner.clear_object()
        mirror.apply(snapshot(w))
        assert mirror.world.object_id is None
        rgb, depth = mirror.render(WIDTH, HEIGHT)
        _same_frame(w.render(WIDTH, HEIGHT), (rgb, no_return(depth, far)), far)
        # and back (a new episode's object)
        w.object_spec = spec
        w.object_id = w.spawn_object(spec, list(pose[0]), list(pose[1]))
        mirror.apply(snapshot(w))
        assert mirror.world.object_id is not None
        rgb, depth = mirror.render(WIDTH, HEIGHT)
        _same_frame(w.render(WIDTH, HEIGHT), (rgb, no_return(depth, far)), far)
    finally:
        mirror.close()


def test_the_worker_renders_what_the_world_renders_one_frame_at_a_time(cfg, runner):
    w = runner.world
    far = cfg["scene"]["camera"]["far"]
    _pose_arm(runner, -1.0, 0.1)
    runner.step()
    worker = CameraWorker(cfg, WIDTH, HEIGHT)
    try:
        assert alive(worker.pid)
        assert worker.poll() is None  # nothing submitted
        assert worker.submit(snapshot(w), 12.5)
        assert worker.busy
        assert not worker.submit(snapshot(w), 12.6)  # busy: refused, not queued
        frame = worker.poll(timeout=30.0)
        assert frame is not None and not worker.busy
        assert frame.stamp == 12.5 and frame.render_seconds > 0 and frame.delay_seconds > 0
        _same_frame(w.render(WIDTH, HEIGHT), worker.arrays(frame), far)
        # the scene changed: the next frame shows it
        _pose_arm(runner, -1.4, 0.14)
        runner.step()
        assert worker.submit(snapshot(w), 13.0)
        frame = worker.poll(timeout=30.0)
        _same_frame(w.render(WIDTH, HEIGHT), worker.arrays(frame), far)
        # noise, as sim_node draws it per episode: a noisy frame, the same shape
        assert worker.submit(snapshot(w, noise=(5.0, 0.01)), 13.1)
        rgb, depth = worker.arrays(worker.poll(timeout=30.0))
        clean, _ = w.render(WIDTH, HEIGHT)
        assert rgb.shape == clean.shape and not np.array_equal(rgb, clean)
        assert np.nanmax(np.abs(rgb.astype(int) - clean.astype(int))) < 60
    finally:
        worker.close()
    assert not alive(worker.pid)
    worker.close()  # twice: nothing


def test_a_world_without_the_object_renders_in_the_worker(cfg):
    world = ThrowWorld(cfg)
    try:
        worker = CameraWorker(cfg, WIDTH, HEIGHT)
        try:
            assert worker.submit(snapshot(world), 0.0)
            _same_frame(
                world.render(WIDTH, HEIGHT),
                worker.arrays(worker.poll(timeout=30.0)),
                cfg["scene"]["camera"]["far"],
            )
        finally:
            worker.close()
    finally:
        world.close()


PARENT = """
import sys, time
from throw_core.config import load_config
from throw_sim.render_worker import CameraWorker
worker = CameraWorker(load_config(), 32, 24)
print(worker.pid, flush=True)
time.sleep(600)
"""


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_the_worker_ends_when_its_parent_dies(how):
    parent = subprocess.Popen(
        [sys.executable, "-c", PARENT], stdout=subprocess.PIPE, text=True, env=dict(os.environ)
    )
    try:
        pid = int(parent.stdout.readline())
        assert alive(pid)
        parent.send_signal(how)
        parent.wait(30)
        deadline = time.monotonic() + 10
        while alive(pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not alive(pid), "the render worker outlived its parent"
    finally:
        if parent.poll() is None:
            parent.kill()
            parent.wait()


def test_a_worker_that_cannot_start_says_so():
    from throw_sim.render_worker import WorkerGone

    with pytest.raises(WorkerGone, match="ended as it started"):
        CameraWorker({"scene": {}}, 32, 24, start_timeout=60.0)  # no world in this config
