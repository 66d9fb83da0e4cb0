"""Two landing critics compared on scenes neither was fitted on: the held-out scenes of the newer
fit (``select.held_out``, the split ``select.fit`` makes, seed 0) that come from the new label
sets (the first ``--new-sets`` of ``--data``, given in the newer fit's order).

    python results/select/compare_critics.py --task 3 \
        --data DATA_D DATA_C DATA_B DATA_A --new-sets 2 \
        --models results/select/landing_throw_d_task3 models/sac_objects_select_task3
"""

import argparse
from pathlib import Path

import numpy as np
import torch

from throw_core.config import load_config
from throw_sim.env import ThrowEnv
from throw_policy.agents import load_controller
from throw_policy.select import _within_scene_auc, held_out

ap = argparse.ArgumentParser()
ap.add_argument("--task", type=int)
ap.add_argument("--data", nargs="+")
ap.add_argument("--new-sets", type=int, default=2)
ap.add_argument("--models", nargs="+")
ap.add_argument("--validation", type=float, default=0.1)
a = ap.parse_args()
sets = [np.load(Path(d) / "throws.npz") for d in a.data]
obs = np.concatenate([s["obs"] for s in sets]).astype(np.float32)
act = np.concatenate([s["action"] for s in sets]).astype(np.float32)
y = np.concatenate([s["landed"] for s in sets]).astype(np.float32)
scene = np.concatenate([s["scene"] + (k << 32) for k, s in enumerate(sets)])
held = held_out(scene, a.validation, 0)
new = (scene >> 32) < a.new_sets
m = held & new
print("held-out throws from the new sets:", int(m.sum()), "scenes", len(np.unique(scene[m])))
cfg = load_config()
env = ThrowEnv(task=a.task, objects="unseen", cfg=cfg, object_aware=True)
idx = np.flatnonzero(m)
starts = np.flatnonzero(np.r_[True, scene[idx][1:] != scene[idx][:-1]])
for md in a.models:
    crit = load_controller("sac_objects_select", cfg, env.kernel, md, a.task).critic
    p = np.empty(len(idx))
    with torch.no_grad():
        for s0, s1 in zip(starts, np.r_[starts[1:], len(idx)]):
            rows = idx[s0:s1]
            p[s0:s1] = crit(obs[rows[0]], torch.as_tensor(act[rows])).numpy()
    pc = np.clip(p, 1e-6, 1 - 1e-6)
    yy = y[idx]
    bce = float(-np.mean(yy * np.log(pc) + (1 - yy) * np.log(1 - pc)))
    print(
        md,
        "bce %.4f" % bce,
        "brier %.4f" % float(np.mean((p - yy) ** 2)),
        "auc %.4f" % _within_scene_auc(p, yy, scene[idx]),
    )
