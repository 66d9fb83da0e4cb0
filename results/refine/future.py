"""How much of the hand basket's miss is the unforeseeable future? (issue 13, hand >= 85)

Task 2, unseen objects, the hand basket, the decision at the kernel's start (lead 0: the
basket's true position and velocity then), paired seeds, three aims:

- ``cv_state``: the state as the env gives it (the policy leads the basket itself): what
  ``evaluate --basket-motion hand --decision-lead 0`` throws;
- ``static_at_cv_prediction``: the policy told of a basket at rest where the constant-velocity
  prediction puts it at the landing (release + nominal flight, iterated on the policy's t_r);
- ``static_at_true_future``: the same, at rest where the basket truly is at the landing -- the
  future read from the simulator, which nothing can know: an upper bound.

The second and third differ only in knowing the future; the first and second in how the policy
leads a moving basket.

    python results/refine/future.py --algo sac_motion --per-object 40 \\
        --json results/refine/future_hand.json
"""

from __future__ import annotations

import argparse
import collections
import json

import numpy as np
from tqdm import tqdm

from throw_core.config import load_config, select_objects
from throw_core.state import pre_throw_state
from throw_policy.agents import load_controller
from throw_policy.evaluate import OBJECT_SEED_STRIDE
from throw_sim.env import ThrowEnv


def main(argv=None) -> int:
    """Run, print and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--algo", default="sac_motion")
    parser.add_argument("--per-object", type=int, default=40)
    parser.add_argument("--json", required=True)
    args = parser.parse_args(argv)
    cfg = load_config()
    chosen = select_objects(cfg["objects"], "unseen")
    env = ThrowEnv(task=2, objects=chosen, cfg=cfg, basket_motion="hand", decision_lead=0.0)
    policy = load_controller(args.algo, cfg, env.kernel, None, 2)

    def at_rest_at(where, seed) -> bool:
        obs, _ = env.reset(seed=seed)
        goal, velocity = env._aim
        action = policy.act(obs)
        for _ in range(3):  # the landing time depends on the answer's t_r
            t_r = env.kernel.params_from_action(action).t_r
            landing = t_r + env.kernel.nominal_flight_time(float(np.hypot(*goal[:2])))
            target = np.array([*where(goal, velocity, landing)[:2], goal[2]])
            env._aim = (target, np.zeros(3))
            state = pre_throw_state(
                env.kernel,
                env.ready_shoulder,
                target,
                np.zeros(3),
                env.world.obstacle_centre(),
                env.features,
            )
            action = policy.act(state)
        return bool(env.step(action)[4]["outcome"]["success"])

    landed = collections.defaultdict(list)
    bar = tqdm(total=args.per_object * len(chosen), desc="hand basket, three aims")
    for index, name in enumerate(sorted(chosen)):
        env.use_objects({name: chosen[name]})
        for k in range(args.per_object):
            seed = index * OBJECT_SEED_STRIDE + k
            obs, _ = env.reset(seed=seed)
            landed["cv_state"].append(bool(env.step(policy.act(obs))[4]["outcome"]["success"]))
            landed["static_at_cv_prediction"].append(at_rest_at(lambda g, v, t: g + v * t, seed))
            landed["static_at_true_future"].append(
                at_rest_at(lambda g, v, t: env.world.basket_centre(t), seed)  # ground truth
            )
            bar.update()
    bar.close()
    env.close()
    record = {
        "args": vars(args),
        "throws": len(landed["cv_state"]),
        "success_rate": {k: float(np.mean(v)) for k, v in landed.items()},
    }
    with open(args.json, "w") as f:
        json.dump(record, f, indent=1)
        f.write("\n")
    print(json.dumps(record["success_rate"], indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
