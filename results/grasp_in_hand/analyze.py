"""The held object in the hand, stack against env (evaluation only: ground truth).

    python results/grasp_in_hand/analyze.py RUN_DIR [RUN_DIR ...]

RUN_DIR: an `evaluate --held-object-log` folder (throws.jsonl + held_object.jsonl). For each
throw: the object's centre of mass in the TCP frame when the pads closed (mm), how far the pads
pushed it and how much it tilted before both touched, the most it moved in the hand while held,
the arm's state at the kernel's start (shoulder lag behind the setpoint, speed), the release
velocity; beside it the training env's throw of the same parameters, pan and object (its grasp:
``ThrowWorld.grasp_in_hand``, no grasp jitter) and the env's throw with the stack's in-hand pose
(``in_stack_pose``): whether the pose in the hand alone turns the outcome.
"""

from __future__ import annotations

import gzip
import json
import re
import sys
from pathlib import Path

import numpy as np
import pybullet as pb

from throw_core.config import load_config
from throw_core.kernel import KernelParams
from throw_sim.sim_runner import SimRunner
from throw_sim.world import IDENTITY_FRAME


def load(run: Path):
    """(throws by (object, seed), held-object records by (object, seed)) of a run folder."""
    throws = {}
    for line in (run / "throws.jsonl").read_text().splitlines():
        r = json.loads(line)
        throws[(r["object"], r["seed"])] = r
    held = {}
    path, packed = run / "held_object.jsonl", run / "held_object.jsonl.gz"
    text = path.read_text() if path.is_file() else None
    if text is None and packed.is_file():
        text = gzip.decompress(packed.read_bytes()).decode()
    if text:
        for line in text.splitlines():
            h = json.loads(line)
            if "grasp" in h:  # (the log's contact lines are not held records)
                held[(h["object"], h["seed"])] = h
    return throws, held


def kernel_start(record) -> float | None:
    """The kernel's start (sim s) from the record's message."""
    m = re.search(r"kernel started at ([0-9.]+) s", record.get("message", ""))
    return float(m.group(1)) if m else None


def at_kernel_start(held, t0):
    """The history sample nearest the kernel's start: (q, qd, setpoint q, setpoint qd, in_tcp)."""
    hist = held["history"]
    row = min(hist, key=lambda h: abs(h[0] - t0))
    v = row[1:]
    return (
        np.array(v[0:6]),
        np.array(v[6:12]),
        np.array(v[12:18], dtype=float),
        np.array(v[18:24], dtype=float),
        np.array(v[24:31]),
        row[0] - t0,
    )


def replay(runner: SimRunner, record, in_tcp=None):
    """The env's throw of the record's parameters and object (ThrowWorld.throw); ``in_tcp``
    (x y z qx qy qz qw, the object's centre of mass in the TCP frame): held there instead of the
    env's grasp."""
    cfg = runner.cfg
    runner.start_episode(
        record["task"],
        object_name=record["object"],
        seed=record["seed"],
        basket_motion="on_trigger",
    )
    w = runner.world
    w.episode.grasp_offset = (0.0, 0.0, 0.0)
    w.clear_object()
    j_i, j_f, tau, t_r, pan = record["params"]
    params = KernelParams(j_i, j_f, tau, t_r)
    if in_tcp is not None:

        def grasp_in_hand(q):
            w._set_arm(q)
            for joint in w.finger_joints:
                w.pb.resetJointState(w.robot_id, joint, w.grasp_opening() / 2, 0.0)
            w._command_fingers(w.grasp_opening() / 2)
            tcp_pos, tcp_orn = w.pb.getLinkState(
                w.robot_id, w.tcp_link, computeForwardKinematics=1
            )[4:6]
            pos, orn = pb.multiplyTransforms(tcp_pos, tcp_orn, in_tcp[:3], in_tcp[3:])
            w.object_id = w.spawn_object(w.object_spec, [0, 0, -5])
            w.pb.resetBasePositionAndOrientation(w.object_id, pos, orn)
            w.pb.resetBaseVelocity(w.object_id, [0, 0, 0], [0, 0, 0])
            w.hold_object(
                parent_frame=(list(in_tcp[:3]), list(in_tcp[3:])), child_frame=IDENTITY_FRAME
            )

        w.grasp_in_hand = grasp_in_hand
    env_pose = {}

    def after(world):
        if "in_tcp" not in env_pose and world.grasp_constraint is not None:
            tcp_pos, tcp_orn = world.pb.getLinkState(
                world.robot_id, world.tcp_link, computeForwardKinematics=1
            )[4:6]
            obj_pos, obj_orn = world.pb.getBasePositionAndOrientation(world.object_id)
            ip, io = world.pb.invertTransform(tcp_pos, tcp_orn)
            env_pose["in_tcp"] = world.pb.multiplyTransforms(ip, io, obj_pos, obj_orn)

    out = w.throw(params, pan, float(cfg["throw"]["gripper"]["open_latency"]), after_step=after)
    if in_tcp is not None:
        del w.grasp_in_hand
    return out, env_pose.get("in_tcp")


def main(runs):
    """Print the table and the tally of each run folder."""
    cfg = load_config()
    runner = SimRunner(cfg, object_set="unseen", randomization="full_stack")
    for run in runs:
        tally = {}
        throws, held = load(Path(run))
        print(f"== {run}")
        print(
            "object          seed  stack  grasp in TCP mm (x y z)   push mm tilt  shift mm "
            "| lag@k0 deg  qd@k0 | v_rel stack m/s  | env: v_rel  outcome | env w/ stack pose"
        )
        for key in sorted(throws):
            r = throws[key]
            h = held.get(key)
            if h is None or not r.get("params"):
                continue
            g = h["grasp"]
            p = np.array(g["in_tcp"][:3]) * 1000
            t0 = kernel_start(r)
            lag = qd0 = float("nan")
            if t0 is not None:
                q, qd, sq, sqd, pose, dt = at_kernel_start(h, t0)
                lag = np.degrees(q[1] - sq[1])
                qd0 = qd[1]
            v = np.array(h["release"]["object_velocity"])
            env, env_pose = replay(runner, r)
            ve = np.array(env.release_velocity)
            mine, _ = replay(runner, r, in_tcp=g["in_tcp"])
            vm = np.array(mine.release_velocity)
            row = tally.setdefault(key[0], np.zeros(4, dtype=int))
            row += [r["class"] == "success", env.success, mine.success, 1]
            pose = np.round(np.array(env_pose[0]) * 1000, 1).tolist() if env_pose else None
            print(
                f"{key[0]:<14} {key[1]:5d} {r['class'][:7]:<7}"
                f" {p[0]:6.1f} {p[1]:6.1f} {p[2]:6.1f}  {1000 * (g['pushed_m'] or 0):6.1f}"
                f" {g['tilt_deg']:4.1f} {1000 * h['max_shift_m']:6.2f}"
                f" | {lag:6.2f} {qd0:6.3f} | {np.linalg.norm(v):.3f}"
                f" | {np.linalg.norm(ve):.3f} {env.category[:8]:<8} env pose mm {pose}"
                f" | {np.linalg.norm(vm):.3f} {mine.category[:8]}"
            )

        print(
            "landed: object, stack, env (its grasp), env with the stack's pose in the hand, of n"
        )
        for name, (a, b, c, n) in sorted(tally.items()):
            print(f"  {name:<14} {a:3d} {b:3d} {c:3d}  of {n}")
        total = sum(tally.values())
        print(f"  {'all':<14} {total[0]:3d} {total[1]:3d} {total[2]:3d}  of {total[3]}")


if __name__ == "__main__":
    main(sys.argv[1:])
