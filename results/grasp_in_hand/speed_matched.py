"""The env's throw of each record's parameters with the env's grasp, with the stack's pose in
the hand, and with that pose and the kernel slowed (tau, t_r x k) to the env grasp's release
speed (k from the two replays: ground truth, a what-if, not a fix the executor could make):

    python results/grasp_in_hand/speed_matched.py RUN_DIR [RUN_DIR ...]
"""

import sys
from pathlib import Path
import numpy as np

sys.path.insert(0, "results/grasp_in_hand")
from analyze import load, replay
from throw_core.config import load_config
from throw_sim.sim_runner import SimRunner

cfg = load_config()
runner = SimRunner(cfg, object_set="unseen", randomization="full_stack")
tally = np.zeros(4, int)
for run in sys.argv[1:]:
    throws, held = load(Path(run))
    for key in sorted(throws):
        r, h = throws[key], held.get(key)
        if h is None or not r.get("params"):
            continue
        env, _ = replay(runner, r)
        mine, _ = replay(runner, r, in_tcp=h["grasp"]["in_tcp"])
        k = np.linalg.norm(mine.release_velocity) / np.linalg.norm(env.release_velocity)
        r2 = dict(r)
        p = list(r["params"])
        p[2] *= k
        p[3] *= k
        r2["params"] = p
        comp, _ = replay(runner, r2, in_tcp=h["grasp"]["in_tcp"])
        tally += [r["class"] == "success", env.success, mine.success, comp.success]
        print(
            f"{key[0]:<14} {key[1]} stack {r['class'][:7]:<8} env {env.category[:7]:<8} stackpose {mine.category[:7]:<8} k {k:.4f} scaled {comp.category[:7]:<8} v {np.linalg.norm(env.release_velocity):.3f} {np.linalg.norm(comp.release_velocity):.3f}"
        )
print("stack, env, env+stack pose, env+stack pose+time scaled:", tally)
