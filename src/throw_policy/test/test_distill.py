"""Search-distillation of the object-aware SAC (throw_policy.distill): labels and the fit."""

import json

import numpy as np
import pytest

from throw_core.config import load_config
from throw_policy import distill
from throw_policy.agents import default_model_dir, load_controller
from throw_core.procedural import draw_hidden_physics as hidden_physics
from throw_sim.env import ThrowEnv


class Constant:
    """A controller that always throws the same action."""

    object_aware = True

    def __init__(self, action):
        self.action = np.asarray(action, dtype=float)

    def act(self, obs):
        return self.action


def label_env() -> ThrowEnv:
    """The env distill labels in: sac_objects' training pool and randomisation, Task 1."""
    return ThrowEnv(
        task=1,
        objects="procedural+seen",
        cfg=load_config(),
        randomization="stack",
        object_aware=True,
    )


@pytest.fixture(scope="module")
def env():
    made = label_env()
    yield made
    made.close()


def test_a_swapped_copy_is_thrown_in_the_same_scene_and_the_pool_is_restored(env):
    seed = distill.LABEL_SEED_BASE + 3
    obs, info = env.reset(seed=seed)
    name = info["episode"]["object_name"]
    true = env.objects[name]
    action = np.zeros(4)
    env.reset(seed=seed)
    plain = env.step(action.astype(np.float32))[4]["outcome"]
    # the true spec swapped in is the plain throw: the same scene, randomisation and outcome
    assert distill._throw(env, seed, name, true, action) == (plain["category"] == "success")
    env.reset(seed=seed)
    assert env.step(action.astype(np.float32))[4]["outcome"] == plain
    # another copy is thrown, and the pool holds the true object again afterwards
    distill._throw(env, seed, name, hidden_physics(true, np.random.default_rng(0)), action)
    assert env.objects[name] is true
    assert np.array_equal(env.reset(seed=seed)[0], obs)


def test_the_label_of_a_scene_a_bad_action_misses_lands_more_copies(env):
    bad = Constant(np.full(4, -1.0))  # the shortest, slowest throw: short of every basket
    rng = np.random.default_rng(0)
    seed = distill.LABEL_SEED_BASE + 11
    obs, first, label, first_score, label_score, throws = distill.label_scene(
        env, bad, seed, rng, copies_n=2, local=10, random=30, std=0.15
    )
    assert first_score == 0 and np.array_equal(first, bad.action)
    assert label_score > first_score and not np.array_equal(label, first)
    name = env.reset(seed=seed)[1]["episode"]["object_name"]
    assert distill._throw(env, seed, name, env.objects[name], label)  # lands the true object
    assert throws >= 2 + 1  # the policy's on both copies, then at least one candidate


def test_labels_resume_where_they_stopped(tmp_path):
    kwargs = dict(copies=1, local=1, random=1, progress=False)
    distill.label(1, 2, tmp_path, **kwargs)
    first = dict(np.load(tmp_path / "labels.npz"))
    summary = distill.label(1, 3, tmp_path, **kwargs)
    resumed = np.load(tmp_path / "labels.npz")
    assert len(resumed["obs"]) == 3 and summary["scenes"] == 3
    np.testing.assert_array_equal(resumed["obs"][:2], first["obs"])
    # the third scene is the one a run of three from scratch labels first at its index
    env = label_env()
    np.testing.assert_array_equal(
        env.reset(seed=distill.LABEL_SEED_BASE + 2)[0], resumed["obs"][2]
    )
    env.close()
    assert json.loads((tmp_path / "labels.json").read_text())["scenes"] == 3


def test_the_fit_moves_the_actor_to_the_labels_and_writes_a_loadable_model(tmp_path):
    cfg = load_config()
    env = label_env()
    shipped = load_controller("sac_objects", cfg, env.kernel, None, 1)
    obs = np.stack([env.reset(seed=s)[0] for s in range(64)])
    first = np.stack([shipped.act(o) for o in obs])
    target = np.clip(first + 0.3, -0.9, 0.9)  # a shift the actor does not make today
    data = tmp_path / "labels"
    data.mkdir()
    np.savez(
        data / "labels.npz",
        obs=obs,
        first=first,
        label=target,
        first_score=np.zeros(64),
        label_score=np.ones(64),
        throws=np.ones(64),
    )
    out = tmp_path / "model"
    card = distill.fit(1, [data], out, epochs=40, learning_rate=1e-3)
    fitted = load_controller("sac_objects_distilled", cfg, env.kernel, out, 1)
    after = np.stack([fitted.act(o) for o in obs])
    assert np.mean((after - target) ** 2) < 0.25 * np.mean((first - target) ** 2)
    assert card["algorithm"] == "sac_objects_distilled" and card["relabelled_scenes"] == 64
    assert card["distilled_from"] == default_model_dir("sac_objects", 1).name
    env.close()


def test_the_elite_rule_steps_toward_the_candidates_that_land_more(env):
    from throw_policy.oracle import search

    seed = distill.LABEL_SEED_BASE + 11
    name = env.reset(seed=seed)[1]["episode"]["object_name"]
    _, landing = search(env, seed, np.zeros(4), np.random.default_rng(0), 60, 0, 0.1)
    assert landing is not None
    # a policy that throws a little off a landing throw: the search about it finds better
    rng = np.random.default_rng(1)
    for shift in rng.normal(0.0, 0.12, (20, 4)):
        off = np.clip(landing + shift, -1, 1)
        if not distill._throw(env, seed, name, env.objects[name], off):
            break
    else:
        pytest.fail("no nearby action misses: pick another scene")
    obs, first, label, first_score, label_score, throws = distill.label_scene(
        env, Constant(off), seed, rng, copies_n=2, local=16, random=0, std=0.15, rule="elite"
    )
    assert throws == 2 + 16 * 2 + 2  # the policy's, every candidate and the step, on both copies
    assert label_score > first_score and np.all(np.abs(label) <= 1.0)
