"""The action-space search behind the reachable-success bound (throw_policy.oracle)."""

import numpy as np

from throw_core.config import load_config, select_objects
from throw_policy.oracle import oracle, search
from throw_sim.env import ThrowEnv


def test_the_search_finds_a_throw_that_lands_a_scene_a_bad_action_misses():
    cfg = load_config()
    env = ThrowEnv(task=1, objects=select_objects(cfg["objects"], "coke_can"), cfg=cfg)
    bad = np.full(4, -1.0)  # the shortest, slowest throw: far short of the basket
    env.reset(seed=7)
    assert env.step(bad.astype(np.float32))[4]["outcome"]["category"] != "success"
    tried, found = search(env, 7, bad, np.random.default_rng(0), random=40, local=0, std=0.1)
    assert found is not None and 1 <= tried <= 40
    env.reset(seed=7)  # the same scene again: the action it returned lands it
    assert env.step(found.astype(np.float32))[4]["outcome"]["category"] == "success"
    # nothing to try: nothing found, and the count says so
    assert search(env, 7, bad, np.random.default_rng(0), random=0, local=0, std=0.1) == (0, None)
    env.close()


def test_without_a_search_the_bound_is_the_success_rate():
    result = oracle("analytic", 1, "coke_can,soap", 2, random=0, local=0, progress=False)
    assert result["throws"] == 4 and result["misses_another_action_lands"] == 0
    assert result["reachable_rate"] == result["success_rate"]
    assert sum(result["misses_no_action_lands"].values()) == result["misses"]
