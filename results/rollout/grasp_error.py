"""Does the grasp's error make the misses? The evaluation with the env's grasp error removed.

    python results/rollout/grasp_error.py {y,all,none} TASK OBJECTS ALGO [EPISODES_PER_OBJECT]

y: the error across the pads removed (a parallel gripper centres what it holds); all: no grasp
error at all; none: the env as it is. Same seeds as ``python -m throw_policy.evaluate``.
"""

import sys

import throw_sim.env as env_module
from throw_policy.evaluate import evaluate

axis = sys.argv[1]
if axis not in ("y", "all", "none"):
    sys.exit("the first argument is y, all or none")
sample_episode = env_module.sample_episode


def without_error(rng, throw_cfg, task, names, basket_motion="straight"):
    """The env's episode, drawn as always, its grasp error then removed as asked."""
    episode = sample_episode(rng, throw_cfg, task, names, basket_motion)
    offset = list(episode.grasp_offset)
    if axis == "y":
        offset[1] = 0.0
    elif axis == "all":
        offset = [0.0, 0.0, 0.0]
    episode.grasp_offset = tuple(offset)
    return episode


env_module.sample_episode = without_error
task, objects, algo = int(sys.argv[2]), sys.argv[3], sys.argv[4]
episodes = int(sys.argv[5]) if len(sys.argv) > 5 else 100
result = evaluate(algo, task, objects, episodes, progress=False)
per_object = {k: v["success_rate"] for k, v in result["per_object"].items()}
print(axis, task, objects, algo, result["success_rate"], per_object)
