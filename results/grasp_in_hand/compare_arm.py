"""The arm's joint states at the kernel's start (against the setpoint) and at the release,
stack (held_object.jsonl's history) against the env's throw of the same parameters:

    python results/grasp_in_hand/compare_arm.py RUN_DIR [RUN_DIR ...]
"""

import sys
import numpy as np

sys.path.insert(0, "results/grasp_in_hand")
from analyze import load, kernel_start, at_kernel_start
from throw_core.config import load_config
from throw_sim.sim_runner import SimRunner
import pybullet as pb

cfg = load_config()
runner = SimRunner(cfg, object_set="unseen", randomization="full_stack")
for run in sys.argv[1:]:
    throws, held = load(__import__("pathlib").Path(run))
    print("==", run)
    for key in sorted(throws):
        r, h = throws[key], held.get(key)
        if h is None or not r.get("params"):
            continue
        t0 = kernel_start(r)
        q, qd, sq, sqd, pose, dt = at_kernel_start(h, t0)
        rel = h["release"]
        # env arm state at release
        states = {}
        w = runner.world

        def grab(world):
            if world.grasp_constraint is not None:
                s = pb.getJointStates(world.robot_id, world.arm_joints, physicsClientId=world.cid)
                states["q"] = [x[0] for x in s]
                states["qd"] = [x[1] for x in s]
                states["t"] = world.time

        # patch after_step via replay: replicate minimal
        from throw_core.kernel import KernelParams

        runner.start_episode(
            1, object_name=r["object"], seed=r["seed"], basket_motion="on_trigger"
        )
        w.episode.grasp_offset = (0.0, 0.0, 0.0)
        w.clear_object()
        j_i, j_f, tau, t_r, pan = r["params"]
        out = w.throw(KernelParams(j_i, j_f, tau, t_r), pan, 0.02, after_step=grab)
        print(
            f"{key[0]:<14} {key[1]} {r['class'][:7]:<7} k0: dq(deg) {np.round(np.degrees(q - sq), 2).tolist()} qd {np.round(qd, 3).tolist()}"
        )
        print(
            f"   release t={rel['time'] - t0:.4f} stack qd {np.round(rel['qd'], 3).tolist()} q {np.round(np.degrees(rel['q']), 2).tolist()}"
        )
        print(
            f"   release t={states['t']:.4f} env   qd {np.round(states['qd'], 3).tolist()} q {np.round(np.degrees(states['q']), 2).tolist()}"
        )
