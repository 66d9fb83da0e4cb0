"""Would turning the pan during the swing save the hand basket's throws? (issue 13, hand >= 85)

A what-if in the training env, not a controller. Task 2, unseen objects, the hand basket, the
policy's decision ``--lead`` s before the kernel's start (as ``evaluate --decision-lead``), paired
seeds. With ``--correct-before C`` the kernel is played as decided, except that at C s before
the release the pan is re-aimed at the basket's constant-velocity prediction from its TRUE
position and velocity then (no tracking lag or noise: an upper bound for a tracker), turning
along a quintic that ends at rest at the release, so that the object leaves with the kernel's
velocity in the new plane. The range (t_r, the swing) is not corrected. Turns larger than
``--max-turn`` are clipped.

    python results/refine/swing.py --lead 0.4 --correct-before 0.25 --json OUT.json
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from tqdm import tqdm

from throw_core.config import load_config, select_objects
from throw_core.kernel import PAN, quintic_scalar
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from throw_sim.env import ThrowEnv


def main(argv=None) -> int:
    """Run, print and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--algo", default="sac_motion")
    parser.add_argument("--per-object", type=int, default=20)
    parser.add_argument("--lead", type=float, default=0.4)
    parser.add_argument("--correct-before", type=float, default=None, help="s before release")
    parser.add_argument("--max-turn", type=float, default=0.3, help="rad")
    parser.add_argument("--basket-motion", default="hand")
    parser.add_argument("--wait", action="store_true", help="the decision waits (basket_wait)")
    parser.add_argument("--json", required=True)
    args = parser.parse_args(argv)
    cfg = load_config()
    chosen = select_objects(cfg["objects"], "unseen")
    env = ThrowEnv(
        task=2,
        objects=chosen,
        cfg=cfg,
        basket_motion=args.basket_motion,
        wait=args.wait,
        decision_lead=args.lead,
    )
    policy = load_controller(args.algo, cfg, env.kernel, None, 2)
    kernel, world = env.kernel, env.world
    latency = float(cfg["throw"]["gripper"]["open_latency"])
    rows = []
    for index, name in enumerate(tqdm(sorted(chosen), desc="objects")):
        for k in range(args.per_object):
            seed = index * OBJECT_SEED_STRIDE + k
            obs, _ = env.reset(seed=seed)
            params = kernel.params_from_action(policy.act(obs))
            goal, velocity = env._aim
            _, pan0 = kernel.aim_and_pan(goal, velocity, params.t_r)
            release = params.t_r + latency
            start = release - (args.correct_before or 0.0)
            turn = {"pan": pan0}

            def hook(w, params=params, pan0=pan0, release=release, start=start, turn=turn):
                if args.correct_before is None or start <= 0.0 or w.time < start:
                    return
                if "target" not in turn:  # the basket now, carried back to the kernel's start
                    b, v = w.basket_centre(w.time), w.basket_velocity(w.time)
                    _, pan = kernel.aim_and_pan(b - v * w.time, v, params.t_r)
                    delta = np.arctan2(np.sin(pan - pan0), np.cos(pan - pan0))
                    turn["target"] = pan0 + float(np.clip(delta, -args.max_turn, args.max_turn))
                q, qd = quintic_scalar(pan0, turn["target"], release - start, w.time - start)
                w._command_joint(PAN, q, qd)

            outcome = world.throw(params, pan0, latency, after_step=hook)
            rows.append(
                {
                    "seed": seed,
                    "object": name,
                    "success": bool(outcome.success),
                    "category": outcome.category,
                    "turn": float(turn.get("target", pan0) - pan0),
                    "max_joint_speed": float(world._max_joint_speed),
                }
            )
    env.close()
    landed = float(np.mean([r["success"] for r in rows]))
    result = {"args": vars(args), "landed": landed, "throws": len(rows), "rows": rows}
    with open(args.json, "w") as f:
        json.dump(result, f)
    print(json.dumps({"landed": landed, "throws": len(rows)}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
