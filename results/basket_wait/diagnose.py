"""Per-throw diagnosis of the wait rule in the env (ground truth read here only, to judge).

    python results/basket_wait/diagnose.py --motion hand [--wait] [--lead 0] [--per-object 20]

For each throw: the rule's answer, the wait, the true piece at the decision and the true
cruise age, whether the basket changed velocity between the decision and the landing, success.
"""

import argparse
import collections
import json

import numpy as np

from throw_core.config import load_config, select_objects
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from throw_sim.env import ThrowEnv

p = argparse.ArgumentParser()
p.add_argument("--motion", default="hand")
p.add_argument("--wait", action="store_true")
p.add_argument("--lead", type=float, default=0.0)
p.add_argument("--per-object", type=int, default=20)
p.add_argument("--algo", default="sac_motion")
p.add_argument("--json")
a = p.parse_args()
cfg = load_config()
chosen = select_objects(cfg["objects"], "unseen")
env = ThrowEnv(
    task=2, objects=chosen, cfg=cfg, basket_motion=a.motion, wait=a.wait, decision_lead=a.lead
)
ctl = load_controller(a.algo, cfg, env.kernel, None, 2)
rows = []
for i, name in enumerate(sorted(chosen)):
    env.use_objects({name: chosen[name]})
    for k in range(a.per_object):
        obs, info = env.reset(seed=i * OBJECT_SEED_STRIDE + k)
        w = env.world
        _, _, _, _, out = env.step(ctl.act(obs))
        t_r = out["params"]["t_r"]
        land = t_r + env.kernel.nominal_flight_time(float(np.hypot(*obs[5:7])))
        times = np.arange(-a.lead, land, 0.01)
        v = np.array([w.basket_velocity(t)[:2] for t in times])
        changed = bool(np.max(np.linalg.norm(v - v[0], axis=1)) > 0.01)
        # the landing error of the constant-velocity prediction from the decision
        p0 = w.basket_centre(-a.lead)[:2]
        pred = p0 + v[0] * (a.lead + land)
        err = float(np.linalg.norm(pred - w.basket_centre(land)[:2]))
        kind = age = None
        if w.episode.hand_seed is not None:
            hm = w.hand_motion()
            tm = -a.lead - w.episode.basket_motion_start
            pc = hm.piece(tm)
            kind = pc.kind
            age = tm - pc.t0
        rows.append(
            dict(
                object=name,
                k=k,
                success=out["is_success"],
                cat=out["outcome"]["category"],
                wait=info.get("wait"),
                waited=info.get("waited"),
                changed=changed,
                pred_err=err,
                piece=kind,
                true_age=age,
                speed=float(np.linalg.norm(v[0])),
                horizon=a.lead + land,
            )
        )
env.close()
n = len(rows)
print(f"{a.motion} wait={a.wait} lead={a.lead}: success {sum(r['success'] for r in rows)}/{n}")
for key in ("changed", "wait", "piece"):
    c = collections.defaultdict(lambda: [0, 0])
    for r in rows:
        c[r[key]][0] += r["success"]
        c[r[key]][1] += 1
    print(f"  by {key}: " + ", ".join(f"{k}: {s}/{t}" for k, (s, t) in sorted(c.items(), key=str)))
e = np.array([r["pred_err"] for r in rows])
print(
    f"  cv prediction error at landing: median {np.median(e):.3f} m, "
    f"p90 {np.percentile(e, 90):.3f}, share < 5 cm {np.mean(e < 0.05):.2f}"
)
s = np.array([r["success"] for r in rows])
for lo, hi in ((0, 0.03), (0.03, 0.06), (0.06, 0.1), (0.1, 9)):
    m = (e >= lo) & (e < hi)
    print(f"    err {lo:.2f}-{hi:.2f}: {s[m].sum()}/{m.sum()}")
if a.json:
    json.dump(rows, open(a.json, "w"), indent=1)
