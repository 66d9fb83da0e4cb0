"""The scene camera rendered in a worker process of its own, off the physics' thread (ROS-free).

A 320 x 240 TinyRenderer frame takes ~20 ms of CPU, and pybullet holds the GIL through it, so a
render in sim_node's thread stops the physics, the controllers and every callback (a gripper goal
waited up to ~30 ms behind one). A real cell's camera is a device of its own: its frames never
stop the gripper's driver. ``CameraWorker`` gives the sim that: a process (``spawn``) holding a
DIRECT ``ThrowWorld`` of the same configuration, the mirror. At a camera moment the sim takes a
``snapshot`` of the scene (each body's pose, the robot's joint positions, the object present with
its spec, so that the mirror spawns and removes it), hands it over (``submit``) and steps on; the
worker poses its mirror, renders, adds the episode's image noise and writes the frame into shared
memory; the sim publishes it (``poll``) stamped with the capture time, as a real camera delivers
a frame some ms after its exposure. The mirror renders what ``ThrowWorld.render`` renders for the
same scene, pixel for pixel (a test).

One frame is in the worker at a time: ``submit`` while it is still busy refuses (the caller drops
that frame and counts it), never queues. The worker ends when its pipe closes (``close``, or the
parent gone: EOF) and, on Linux, when the parent dies (PR_SET_PDEATHSIG).
"""

from __future__ import annotations

import array
import ctypes
import multiprocessing
import os
import signal
import time
from dataclasses import dataclass
from multiprocessing import shared_memory

import numpy as np

PDEATHSIG = 1  # prctl option PR_SET_PDEATHSIG (linux/prctl.h)


def snapshot(world, noise: tuple[float, float] = (0.0, 0.0)) -> dict:
    """What the mirror needs to render ``world``'s scene as it is now: the robot's joint positions,
    the basket's, the obstacle's and the object's base poses (centre-of-mass frames, as pybullet
    reports and resets them), the object's spec, and the image noise (rgb std in levels, depth
    std in m) to add."""
    pb = world.pb
    joints = range(pb.getNumJoints(world.robot_id))
    out = {
        "robot": [s[0] for s in pb.getJointStates(world.robot_id, list(joints))],
        "basket": pb.getBasePositionAndOrientation(world.basket_id),
        "obstacle": pb.getBasePositionAndOrientation(world.obstacle_id),
        "object": None,
        "noise": (float(noise[0]), float(noise[1])),
    }
    if world.object_id is not None and world.object_spec is not None:
        out["object"] = (world.object_spec, pb.getBasePositionAndOrientation(world.object_id))
    return out


class MirrorScene:
    """A ThrowWorld posed from snapshots (it never steps): the worker's copy of the scene."""

    def __init__(self, cfg: dict):
        from .world import ThrowWorld  # pybullet: only where it renders

        self.world = ThrowWorld(cfg)
        self.spec: dict | None = None

    def apply(self, snap: dict) -> None:
        """Pose the mirror as ``snap`` says; spawn, replace or remove its object."""
        w = self.world
        pb = w.pb
        for joint, q in enumerate(snap["robot"]):
            pb.resetJointState(w.robot_id, joint, q, 0.0)
        pb.resetBasePositionAndOrientation(w.basket_id, *snap["basket"])
        pb.resetBasePositionAndOrientation(w.obstacle_id, *snap["obstacle"])
        obj = snap["object"]
        if obj is None or obj[0] != self.spec:
            w.clear_object()
            self.spec = None
        if obj is not None:
            spec, pose = obj
            if w.object_id is None:
                w.object_spec = spec
                w.object_id = w.spawn_object(spec, [0, 0, -5])
                self.spec = spec
            pb.resetBasePositionAndOrientation(w.object_id, *pose)

    def render(self, width: int, height: int):
        """``ThrowWorld.render`` of the mirror."""
        return self.world.render(width, height)

    def close(self) -> None:
        """Disconnect the mirror's physics client."""
        self.world.close()


def add_image_noise(rgb, depth, rgb_std: float, depth_std: float, rng):
    """Gaussian noise per pixel: ``rgb_std`` levels on the colour (clipped to 0..255),
    ``depth_std`` m on the depth (sim_node's drawn image noise)."""
    if rgb_std > 0:
        noise = rng.standard_normal(rgb.shape, dtype=np.float32) * np.float32(rgb_std)
        rgb = np.clip(rgb.astype(np.float32) + noise, 0, 255).astype(np.uint8)
    if depth_std > 0:
        noise = rng.standard_normal(depth.shape, dtype=np.float32) * np.float32(depth_std)
        depth = depth.astype(np.float32) + noise
    return rgb, depth


def no_return(depth, far: float):
    """Depth (float32 m) with NaN where the ray met nothing before the far plane (REP 118)."""
    return np.where(depth >= far * 0.999, np.nan, depth).astype(np.float32)


def frame_bytes(width: int, height: int) -> tuple[int, int]:
    """Bytes of one rgb8 frame and of one 32FC1 depth frame."""
    return 3 * width * height, 4 * width * height


def _die_with_parent() -> None:
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # not Linux: the pipe's EOF ends it
        pass


def _worker_main(conn, cfg: dict, width: int, height: int, shm_name: str, seed, nice: int):
    """The worker: pose the mirror from each snapshot, render, add the noise, write the frame to
    the shared memory, answer ("frame", render seconds). Ends on EOF or on None."""
    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's: it closes the pipe
    if nice:
        try:
            os.nice(nice)
        except OSError:
            pass
    shm = shared_memory.SharedMemory(name=shm_name)
    n_rgb, n_depth = frame_bytes(width, height)
    rgb_out = np.ndarray((height, width, 3), dtype=np.uint8, buffer=shm.buf[:n_rgb])
    depth_out = np.ndarray((height, width), dtype=np.float32, buffer=shm.buf[n_rgb:])
    mirror = MirrorScene(cfg)
    far = float(cfg["scene"]["camera"]["far"])
    rng = np.random.default_rng(seed)
    conn.send(("ready", os.getpid()))
    try:
        while True:
            try:
                snap = conn.recv()
            except (EOFError, OSError):
                break
            if snap is None:
                break
            start = time.monotonic()
            mirror.apply(snap)
            rgb, depth = mirror.render(width, height)
            rgb, depth = add_image_noise(rgb, depth, *snap["noise"], rng)
            rgb_out[...] = rgb
            depth_out[...] = no_return(depth, far)
            try:
                conn.send(("frame", time.monotonic() - start))
            except (BrokenPipeError, OSError):
                break
    finally:
        del rgb_out, depth_out
        shm.close()
        mirror.close()


@dataclass
class Frame:
    """A frame back from the worker: its capture time (the caller's, as submitted), the colour
    (H, W, 3 uint8) and depth (H, W float32 m, NaN: no return) pixels as bytes (array('B'), what
    sensor_msgs/Image takes as it is), the worker's render time and the wall time from submit to
    collection (s)."""

    stamp: float
    rgb: array.array
    depth: array.array
    render_seconds: float
    delay_seconds: float


class WorkerGone(RuntimeError):
    """The render worker ended (crashed or was killed)."""


class CameraWorker:
    """The camera's render worker process and its shared frame buffer (see the module)."""

    def __init__(
        self,
        cfg: dict,
        width: int,
        height: int,
        seed=0,
        nice: int = 0,
        start_timeout: float = 60.0,
    ):
        """Start the worker (``spawn``: a new interpreter; it imports pybullet and builds its
        mirror, a second or two) and wait for it to say it is ready. ``seed``: its image noise's
        generator; ``nice``: added to its niceness."""
        self.width, self.height = int(width), int(height)
        self.n_rgb, self.n_depth = frame_bytes(self.width, self.height)
        self.shm = shared_memory.SharedMemory(create=True, size=self.n_rgb + self.n_depth)
        ctx = multiprocessing.get_context("spawn")
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(
            target=_worker_main,
            args=(child, cfg, self.width, self.height, self.shm.name, seed, int(nice)),
            name="camera_render",
            daemon=True,
        )
        self.pending: tuple[float, float] | None = None  # (capture stamp, wall submitted)
        self.closed = False
        try:
            self.process.start()
            child.close()
            if not self.conn.poll(start_timeout):
                raise WorkerGone(f"the render worker was not ready within {start_timeout} s")
            kind, self.pid = self.conn.recv()
        except (EOFError, OSError) as exc:
            self.close()
            raise WorkerGone(f"the render worker ended as it started: {exc!r}") from None
        except BaseException:
            self.close()
            raise

    @property
    def busy(self) -> bool:
        """True while a frame is being rendered (not collected yet)."""
        return self.pending is not None

    def submit(self, snap: dict, stamp: float) -> bool:
        """Hand a snapshot captured at ``stamp`` to the worker; False (nothing sent) while it is
        still busy with the last one. Raises WorkerGone when it ended."""
        if self.pending is not None:
            return False
        try:
            self.conn.send(snap)
        except (BrokenPipeError, OSError) as exc:
            raise WorkerGone(f"the render worker is gone: {exc}") from None
        self.pending = (float(stamp), time.monotonic())
        return True

    def poll(self, timeout: float = 0.0) -> Frame | None:
        """The frame in the worker if it is done (waiting up to ``timeout`` wall s for it), else
        None. Raises WorkerGone when the worker ended."""
        if self.pending is None:
            return None
        try:
            if not self.conn.poll(timeout):
                if not self.process.is_alive():
                    code = self.process.exitcode
                    raise WorkerGone(f"the render worker ended (exit code {code})")
                return None
            kind, render_seconds = self.conn.recv()
        except (EOFError, OSError) as exc:
            raise WorkerGone(f"the render worker is gone: {exc!r}") from None
        stamp, submitted = self.pending
        buf = self.shm.buf
        rgb, depth = array.array("B"), array.array("B")
        rgb.frombytes(buf[: self.n_rgb])
        depth.frombytes(buf[self.n_rgb : self.n_rgb + self.n_depth])
        frame = Frame(
            stamp,
            rgb,
            depth,
            float(render_seconds),
            time.monotonic() - submitted,
        )
        self.pending = None
        return frame

    def arrays(self, frame: Frame):
        """The frame's colour (H, W, 3) uint8 and depth (H, W) float32 as arrays (views)."""
        rgb = np.frombuffer(frame.rgb, dtype=np.uint8).reshape(self.height, self.width, 3)
        depth = np.frombuffer(frame.depth, dtype=np.float32).reshape(self.height, self.width)
        return rgb, depth

    def close(self, timeout: float = 5.0) -> None:
        """End the worker (it is killed if it has not ended ``timeout`` s later) and free the
        shared memory. Safe to call twice."""
        if self.closed:
            return
        self.closed = True
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        self.conn.close()
        if self.process.pid is not None:
            self.process.join(timeout)
            if self.process.is_alive():
                self.process.kill()
                self.process.join(timeout)
        self.shm.close()
        try:
            self.shm.unlink()
        except FileNotFoundError:
            pass
