"""Env Task 2, back_and_forth basket, sac_motion, the wait on: per rule that let a throw go, how
many landed and how far the decision's constant-velocity target was from the true basket at the
landing.  python results/basket_wait/decided_by.py LEAD EPISODES_PER_OBJECT  (e.g. 1.15 12)"""
import collections, sys, numpy as np
from throw_core.config import load_config, select_objects
from throw_sim.env import ThrowEnv
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
lead = float(sys.argv[1]); n = int(sys.argv[2])
cfg = load_config(); chosen = select_objects(cfg["objects"], "unseen")
env = ThrowEnv(task=2, objects=chosen, cfg=cfg, basket_motion="back_and_forth", wait=True, decision_lead=lead)
ctl = load_controller("sac_motion", cfg, env.kernel, None, 2)
rows = []
for index, name in enumerate(sorted(chosen)):
    env.use_objects({name: chosen[name]})
    for k in range(n):
        obs, ri = env.reset(seed=index * OBJECT_SEED_STRIDE + k)
        goal, vel = env._aim
        _, _, _, _, info = env.step(ctl.act(obs))
        o = info["outcome"]
        t_land = (o["release_time"] or 0) + (o["flight_time"] or 0)
        pred = np.asarray(goal[:2]) + np.asarray(vel[:2]) * t_land
        true = np.asarray(env.world.basket_centre(t_land))[:2]
        rows.append((ri.get("wait"), o["category"], float(np.linalg.norm(pred - true)), t_land, float(np.linalg.norm(vel[:2]))))
by = collections.defaultdict(list)
for r in rows: by[r[0]].append(r)
for code, rs in by.items():
    e = np.array([r[2] for r in rs]); ok = sum(r[1] == "success" for r in rs)
    print(f"{code}: {ok}/{len(rs)} landed; CV-of-effective vs true basket at landing: median {100*np.median(e):.1f} cm, p90 {100*np.quantile(e,.9):.1f} cm; t_land median {np.median([r[3] for r in rs]):.2f} s")
    print("   misses:", [(r[1], round(100*r[2],1), round(r[4],2)) for r in rs if r[1] != "success"])
