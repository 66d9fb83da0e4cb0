"""What decides where a missed ball ends: its physics, or where it sits in the fingers?

    python results/rollout/what_decides.py [--object peach] [--task 1] [--top-k 12]
        [--json results/rollout/what_decides_task1_peach.json]

For every throw of the object the selector missed in ``task1_<object>_grasp_width.json`` (the
evaluation's seeds), the landing critic's ``top_k`` candidates are thrown four ways:
  truth          the env's scene as evaluated (ground truth: this is an evaluation tool)
  true_no_offset the true object (catalog physics), held exactly where the fingers aim
  true_offset    the true object, held with the episode's grasp error (the env's own draw)
  model_offset   the object made from the measured features (rollout.model_object), with the
                 true physics and the episode's grasp error
and each way's outcomes are compared with the truth, candidate by candidate.
"""

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from throw_core.config import load_config, select_objects
from throw_policy.agents import load_controller
from throw_sim.env import ThrowEnv

sys.path.insert(0, str(Path(__file__).parent))
from rollout import RolloutController, RolloutScorer, model_object, scene_of  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
ap.add_argument("--object", default="peach")
ap.add_argument("--task", type=int, default=1)
ap.add_argument("--top-k", type=int, default=12)
ap.add_argument("--json")
a = ap.parse_args()
here = Path(__file__).parent
rows = json.loads((here / f"task{a.task}_{a.object}_grasp_width.json").read_text())["rows"]
cfg = load_config()
chosen = select_objects(cfg["objects"], "unseen")
env = ThrowEnv(task=a.task, objects=chosen, cfg=cfg, object_aware=True)
env.use_objects({a.object: chosen[a.object]})
select = load_controller("sac_objects_select", cfg, env.kernel, None, a.task)
scorer = RolloutScorer(cfg, draws=1)
ranked_of = RolloutController(select, scorer, top_k=a.top_k).ranked
true_spec = chosen[a.object]


def modelled(obs, spec, offset):
    """Each candidate thrown in the model world with ``spec`` held at ``offset``."""
    scene = dataclasses.replace(scene_of(obs), grasp_offset=offset)
    return [int(scorer.lands(obs, scene, spec, action)) for action in ranked_of(obs)]


ways = ("true_no_offset", "true_offset", "model_offset")
agree = {w: 0 for w in ways}
total, scenes = 0, []
for row in rows:
    if row["select"] == "success":
        continue
    obs, info = env.reset(seed=row["seed"])
    offset = tuple(info["episode"]["grasp_offset"])
    truth = []
    for action in ranked_of(obs):
        env.reset(seed=row["seed"])
        truth.append(int(env.step(action.astype(np.float32))[4]["outcome"]["success"]))
    model = dict(model_object(obs[19:]))
    model.update(
        friction=true_spec["friction"],
        restitution=true_spec["restitution"],
        rolling_friction=true_spec.get("rolling_friction", 0.001),
    )
    out = {
        "true_no_offset": modelled(obs, true_spec, (0.0, 0.0, 0.0)),
        "true_offset": modelled(obs, true_spec, offset),
        "model_offset": modelled(obs, model, offset),
    }
    for w in ways:
        agree[w] += sum(int(x == y) for x, y in zip(out[w], truth))
    total += len(truth)
    scenes.append({"seed": row["seed"], "grasp_offset": offset, "truth": truth, **out})
    print(
        row["seed"],
        "truth",
        "".join(map(str, truth)),
        *(f"{w} {''.join(map(str, out[w]))}" for w in ways),
    )
summary = {w: agree[w] / total for w in ways}
print("agreement with the truth per candidate:", {w: round(v, 3) for w, v in summary.items()})
if a.json:
    Path(a.json).write_text(
        json.dumps(
            {"args": vars(a), "agreement": summary, "throws": total, "scenes": scenes}, indent=1
        )
        + "\n"
    )
