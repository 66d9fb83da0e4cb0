"""The policy node's decision compute without ROS: ThrowPlanner.plan (state, controller, aim) with
one torch thread as policy_node sets, 300 times on one Task 1 world model and a measured 7 cm,
150 g ball. Prints median / p95 / max of the plan's compute_seconds per algorithm.

    python results/select/bench_plan.py
"""

import numpy as np
import torch

from throw_core.config import load_config
from throw_policy.agents import load_controller
from throw_policy.planner import ObjectMeasurement, ThrowPlanner, TrackView, WorldView
from throw_sim.env import ThrowEnv

torch.set_num_threads(1)
cfg = load_config()
env = ThrowEnv(task=1, objects="unseen", cfg=cfg, object_aware=True)
basket = TrackView(1, "basket", np.array([1.2, 0.1, 0.075]), np.zeros(3), 0.0)
world = WorldView(stamp=0.0, tracks=[basket], basket_id=1, basket_tracked=True)
ball = ObjectMeasurement(size=np.array([0.07, 0.07, 0.07]), grasp_width=0.07, held_mass=0.15)
for algo in ("sac_objects", "sac_objects_select"):
    controller = load_controller(algo, cfg, env.kernel, None, 1)
    planner = ThrowPlanner(cfg, env.kernel, controller, 1.0, 0.13, 0.05)
    ms = 1000 * np.array(
        [planner.plan(world, 0.0, measured=ball).compute_seconds for _ in range(300)]
    )
    print(
        f"{algo}: plan median {np.median(ms):.2f} ms, p95 {np.percentile(ms, 95):.2f} ms, "
        f"max {ms.max():.2f} ms"
    )
