"""Paired: the selector and the selector with rollouts (rollout.py) on the evaluation's seeds."""

import argparse
import json
import sys
import time
import numpy as np
from tqdm import tqdm
from throw_core.config import load_config, select_objects
from throw_sim.env import ThrowEnv
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from rollout import RolloutController, RolloutScorer  # beside this file

ap = argparse.ArgumentParser()
ap.add_argument("--task", type=int, default=1)
ap.add_argument("--objects", default="unseen")
ap.add_argument("--only", nargs="*")
ap.add_argument("--episodes", type=int, default=100)
ap.add_argument("--top-k", type=int, default=8)
ap.add_argument("--draws", type=int, default=4)
ap.add_argument("--randomization", default=None)
ap.add_argument("--out")
a = ap.parse_args()
cfg = load_config()
chosen = select_objects(cfg["objects"], a.objects)
env = ThrowEnv(
    task=a.task, objects=chosen, cfg=cfg, object_aware=True, randomization=a.randomization
)
sel = load_controller("sac_objects_select", cfg, env.kernel, None, a.task)
ctl = RolloutController(sel, RolloutScorer(cfg, draws=a.draws), top_k=a.top_k)
rows = []
names = sorted(chosen)
todo = [n for n in names if not a.only or n in a.only]
bar = tqdm(total=len(todo) * a.episodes, file=sys.stderr)
t_dec = []
for index, name in enumerate(names):
    if name not in todo:
        continue
    env.use_objects({name: chosen[name]})
    for k in range(a.episodes):
        seed = index * OBJECT_SEED_STRIDE + k
        obs, _ = env.reset(seed=seed)
        base = sel.act(obs)
        t0 = time.perf_counter()
        act = ctl.act(obs)
        t_dec.append(time.perf_counter() - t0)
        _, _, _, _, info = env.step(base)
        s_base = info["outcome"]["category"]
        if np.allclose(act, base):
            s_roll = s_base
        else:
            env.reset(seed=seed)
            _, _, _, _, info = env.step(act)
            s_roll = info["outcome"]["category"]
        rows.append(
            {
                "object": name,
                "seed": seed,
                "select": s_base,
                "rollout": s_roll,
                "changed": not np.allclose(act, base),
            }
        )
        bar.update()
        if len(rows) % 20 == 0:
            b = np.mean([r["select"] == "success" for r in rows])
            r_ = np.mean([r["rollout"] == "success" for r in rows])
            bar.set_postfix(sel=f"{b:.3f}", roll=f"{r_:.3f}")
bar.close()
summary = {}
for name in todo:
    rs = [r for r in rows if r["object"] == name]
    summary[name] = {
        "select": sum(r["select"] == "success" for r in rs),
        "rollout": sum(r["rollout"] == "success" for r in rs),
        "changed": sum(r["changed"] for r in rs),
        "n": len(rs),
    }
tot = {
    "select": sum(v["select"] for v in summary.values()),
    "rollout": sum(v["rollout"] for v in summary.values()),
    "n": len(rows),
}
out = {
    "args": vars(a),
    "per_object": summary,
    "total": tot,
    "decision_s_median": float(np.median(t_dec)),
    "decision_s_p95": float(np.percentile(t_dec, 95)),
    "rows": rows,
}
print(json.dumps({k: v for k, v in out.items() if k != "rows"}, indent=1))
if a.out:
    json.dump(out, open(a.out, "w"), indent=1)
