"""Decision-time selection (throw_policy.select): candidates, the argmax, the landing critic."""

import json
import types

import numpy as np
import pytest
import torch

from throw_core.state import OBJECT_AWARE_STATE_SIZE, STATE_SIZE
from throw_policy import select
from throw_policy.agents import Controller, SelectController

TARGET = torch.tensor([0.3, -0.2, 0.5, 0.1])


class Actor:
    """An actor of fixed (mean, log std) whatever the state."""

    def __init__(self, mu=(0.0, 0.0, 0.0, 0.0), log_std=(-1.0, -1.0, -1.0, -1.0)):
        self.mu = torch.tensor([mu], dtype=torch.float32)
        self.log_std = torch.tensor([log_std], dtype=torch.float32)

    def get_action_dist_params(self, obs):
        return self.mu, self.log_std, {}


def twin(obs, actions):
    """Twin critics peaked at TARGET, the second lower by a constant: min is the second."""
    q = -((actions - TARGET) ** 2).sum(-1, keepdim=True)
    return q, q - 0.1


def fake_model(actor=None, critic=twin, size=OBJECT_AWARE_STATE_SIZE):
    space = types.SimpleNamespace(shape=(size,))
    policy = types.SimpleNamespace(actor=actor or Actor(), critic=critic)
    return types.SimpleNamespace(policy=policy, observation_space=space)


def obs():
    return np.linspace(-1, 1, OBJECT_AWARE_STATE_SIZE).astype(np.float32)


def test_select_returns_the_argmax_and_keeps_the_mean_within_the_margin():
    assert select.select(torch.tensor([0.1, 0.5, 0.3])) == 1
    assert select.select(torch.tensor([0.5, 0.5, 0.3])) == 0  # a tie: the actor's mean
    assert select.select(torch.tensor([0.40, 0.45]), margin=0.1) == 0
    assert select.select(torch.tensor([0.40, 0.55]), margin=0.1) == 1


@pytest.mark.parametrize("bad", [[], [0.1, float("nan")], [float("inf")]])
def test_select_refuses_empty_or_non_finite_scores(bad):
    with pytest.raises(ValueError):
        select.select(torch.tensor(bad))


def test_the_candidate_set_is_the_same_every_time_the_mean_first_inside_the_box():
    a, b = select.CandidateSet(8, 5, seed=3), select.CandidateSet(8, 5, seed=3)
    mu, log_std = torch.tensor([[0.2, 3.0, -0.1, 0.0]]), torch.full((1, 4), -1.0)
    first, second = a.actions(mu, log_std), b.actions(mu, log_std)
    assert len(a) == 1 + 8 + 5 * len(select.SPREADS) == len(first)
    assert torch.equal(first, second)
    assert torch.allclose(first[0], torch.tanh(mu[0]))
    assert float(first.abs().max()) <= 1.0
    with pytest.raises(ValueError):
        select.CandidateSet(-1, 4)


def test_the_controller_throws_the_candidate_the_twin_critics_min_scores_best():
    controller = SelectController("sac_objects_select", fake_model(), select.CandidateSet())
    actions, score = controller.scores(obs())
    expected = torch.min(*twin(None, actions)).squeeze(-1)
    assert torch.allclose(score, expected)
    chosen = controller.act(obs())
    assert np.allclose(chosen, actions[int(torch.argmax(expected))].numpy())
    # nearer the critic's peak than the actor's mean (tanh(0) = 0) is
    assert np.linalg.norm(chosen - TARGET.numpy()) < np.linalg.norm(TARGET.numpy())
    assert controller.object_aware


def test_with_a_landing_critic_it_throws_the_most_likely_candidate():
    critic = select.LandingCritic(np.zeros(28), np.ones(28), (8,))
    controller = SelectController(
        "sac_objects_select", fake_model(), select.CandidateSet(16, 8), critic
    )
    actions, score = controller.scores(obs())
    with torch.no_grad():
        inputs = torch.cat([torch.as_tensor(obs())[None].expand(len(actions), -1), actions], 1)
        expected = torch.sigmoid(critic.net(inputs).squeeze(-1))
    assert torch.allclose(score, expected)
    assert np.allclose(controller.act(obs()), actions[int(torch.argmax(expected))].numpy())


def test_near_a_start_it_throws_the_best_candidate_whose_j_i_lies_within_reach():
    """The twin critics peak at j_i 0.3 (action units); kept to [-0.1, 0.1] the controller
    throws the best candidate there, not the overall best, and says how many lay there; a window
    with none gives the overall best (the executor then moves the arm to its start)."""
    controller = SelectController("sac_objects_select", fake_model(), select.CandidateSet())
    actions, score = controller.scores(obs())
    best = actions[int(torch.argmax(score))].numpy()
    assert best[0] > 0.1  # the overall best lies outside the window
    chosen, count = controller.act_near(obs(), (-0.1, 0.1))
    inside = (actions[:, 0] >= -0.1) & (actions[:, 0] <= 0.1)
    assert count == int(inside.sum()) > 1
    expected = actions[inside][int(torch.argmax(score[inside]))].numpy()
    assert np.allclose(chosen, expected) and -0.1 <= chosen[0] <= 0.1
    # a window holding the overall best gives it
    chosen, _ = controller.act_near(obs(), (best[0] - 0.01, best[0] + 0.01))
    assert np.allclose(chosen, best)
    # none within: the best of all
    chosen, count = controller.act_near(obs(), (5.0, 6.0))
    assert count == 0 and np.allclose(chosen, best)


def test_near_a_start_the_mean_keeps_its_margin_only_where_it_lies_within():
    """margin favours the actor's mean (tanh(0) = 0): inside the window it is thrown unless a
    candidate there beats it by the margin; a window without it takes the best there."""
    controller = SelectController(
        "sac_objects_select", fake_model(), select.CandidateSet(), margin=10.0
    )
    chosen, _ = controller.act_near(obs(), (-0.2, 0.2))
    assert np.allclose(chosen, 0.0)
    chosen, count = controller.act_near(obs(), (0.2, 0.4))
    assert count > 0 and 0.2 <= chosen[0] <= 0.4


def test_a_controller_of_one_action_ignores_the_start():
    class One(Controller):
        def act(self, obs):
            return np.full(4, 0.7, dtype=np.float32)

    chosen, count = One().act_near(obs(), (-0.1, 0.1))
    assert count is None and np.allclose(chosen, 0.7)


class SeeingActor(Actor):
    """An actor whose mean is its state's first entry on every action: what it was given."""

    def __init__(self, size):
        super().__init__()
        self.size, self.seen = size, []

    def get_action_dist_params(self, obs):
        assert obs.shape == (1, self.size)  # a model of that many inputs would refuse others
        self.seen.append(obs.clone())
        return obs[:, :1].expand(1, 4) * 0 + 0.2, self.log_std, {}


def test_a_19_d_actor_proposes_from_the_states_first_entries_and_the_critic_sees_all_24():
    actor = SeeingActor(STATE_SIZE)
    critic = select.LandingCritic(np.zeros(28), np.ones(28), (8,))
    model = fake_model(actor, critic=None, size=STATE_SIZE)
    controller = SelectController("sac_objects_select", model, select.CandidateSet(4, 2), critic)
    state = obs()
    actions, score = controller.scores(state)
    assert torch.equal(actor.seen[-1][0], torch.as_tensor(state[:STATE_SIZE]))
    with torch.no_grad():
        inputs = torch.cat([torch.as_tensor(state)[None].expand(len(actions), -1), actions], 1)
        assert torch.allclose(score, torch.sigmoid(critic.net(inputs).squeeze(-1)))
    with pytest.raises(ValueError):  # the object-aware state is what the selector reads
        controller.act(state[:STATE_SIZE])


def test_the_sac_critics_cannot_score_a_19_d_actors_candidates_and_odd_actors_are_refused():
    with pytest.raises(ValueError, match="object-aware"):
        SelectController("sac_objects_select", fake_model(size=STATE_SIZE), select.CandidateSet())
    with pytest.raises(ValueError, match="cannot propose"):
        SelectController("sac_objects_select", fake_model(size=7), select.CandidateSet())


@pytest.mark.parametrize("bad", [np.zeros(19), np.full(OBJECT_AWARE_STATE_SIZE, np.nan)])
def test_the_controller_refuses_a_malformed_state(bad):
    controller = SelectController("sac_objects_select", fake_model(), select.CandidateSet())
    with pytest.raises(ValueError):
        controller.act(bad)


def test_a_saved_landing_critic_loads_the_same(tmp_path):
    torch.manual_seed(0)
    critic = select.LandingCritic(np.arange(28.0), np.full(28, 2.0), (16, 8))
    critic.save(tmp_path / "landing.pt")
    loaded = select.LandingCritic.load(tmp_path / "landing.pt")
    o, a = obs(), torch.rand(5, 4) * 2 - 1
    assert torch.allclose(critic(o, a), loaded(o, a))
    with pytest.raises(ValueError):
        select.LandingCritic(np.zeros(24), np.ones(24))  # not the 28 inputs of state_action
    with pytest.raises(RuntimeError):  # a throw-feature critic without its featurizer
        size = select.ThrowFeatures.SIZE
        select.LandingCritic(np.zeros(size), np.ones(size), (8,), "throw")(o, a)


def test_fit_learns_which_actions_land_and_the_selector_uses_it(tmp_path):
    # synthetic throws: an action lands when its first component is positive
    rng = np.random.default_rng(0)
    n = 3000
    states = rng.normal(size=(n, OBJECT_AWARE_STATE_SIZE)).astype(np.float32)
    actions = rng.uniform(-1, 1, (n, 4)).astype(np.float32)
    data = tmp_path / "data"
    data.mkdir()
    np.savez(
        data / "throws.npz",
        obs=states,
        action=actions,
        landed=actions[:, 0] > 0,
        reward=np.zeros(n),
        scene=np.arange(n) // 6,
    )
    card = select.fit([data], tmp_path / "model", actor="sac_objects_task1", epochs=15)
    assert (tmp_path / "model" / "landing.pt").is_file()
    saved = json.loads((tmp_path / "model" / "card.json").read_text())
    assert saved["critic"] == "landing" and saved["actor"] == "sac_objects_task1"
    assert card["fit"]["validation_accuracy"] > 0.9
    critic = select.LandingCritic.load(tmp_path / "model" / "landing.pt")
    # an actor whose mean throws a[0] = tanh(-0.5) < 0: a miss the selector should avoid
    actor = Actor(mu=(-0.5, 0.0, 0.0, 0.0), log_std=(0.0, 0.0, 0.0, 0.0))
    controller = SelectController(
        "sac_objects_select", fake_model(actor), select.CandidateSet(), critic
    )
    assert controller.act(obs())[0] > 0


@pytest.fixture(scope="module")
def env():
    from throw_core.config import load_config
    from throw_sim.env import ThrowEnv

    made = ThrowEnv(task=3, objects="seen", cfg=load_config(), object_aware=True)
    yield made
    made.close()


def test_throw_features_release_where_and_when_the_sim_does(env):
    from throw_core.config import load_config

    features = select.ThrowFeatures(env.kernel, load_config())
    rng = np.random.default_rng(1)
    for seed in range(4):
        state, _ = env.reset(seed=seed)
        action = rng.uniform(-1, 1, 4).astype(np.float32)
        outcome = env.step(action)[4]["outcome"]
        position, velocity, t = features.release(state, action[None])
        assert t[0] == pytest.approx(outcome["release_time"], abs=0.005)
        # the hand's point and speed; the object's centre lies a little off it
        assert np.linalg.norm(position[0] - outcome["release_position"]) < 0.12
        assert np.linalg.norm(velocity[0] - outcome["release_velocity"]) < 0.25
        x = features.features(state, np.stack([action, -action]))
        assert x.shape == (2, select.ThrowFeatures.SIZE) and np.all(np.isfinite(x))
        assert np.allclose(x[:, -5:], state[-5:])  # the object features, as measured


def test_a_landing_critic_of_throw_features_is_fitted_and_selects(env, tmp_path):
    from throw_core.config import load_config

    featurizer = select.ThrowFeatures(env.kernel, load_config())
    rng = np.random.default_rng(2)
    states, actions, landed, scenes = [], [], [], []
    for scene in range(60):
        state, _ = env.reset(seed=scene)
        for _ in range(6):
            action = rng.uniform(-1, 1, 4).astype(np.float32)
            states.append(state)
            actions.append(action)
            # "lands" when the ballistic landing is within 10 cm along the throw
            landed.append(abs(featurizer.features(state, action[None])[0, 0]) < 0.1)
            scenes.append(scene)
    data = tmp_path / "data"
    data.mkdir()
    np.savez(data / "throws.npz", obs=states, action=actions, landed=landed,
             reward=np.zeros(len(landed)), scene=scenes)  # fmt: skip
    card = select.fit([data], tmp_path / "m", "sac_objects_task1", epochs=30,
                      inputs="throw", featurizer=featurizer)  # fmt: skip
    assert card["inputs"] == "throw"
    critic = select.LandingCritic.load(tmp_path / "m" / "landing.pt")
    critic.load_featurizer(env.kernel, load_config())
    state, _ = env.reset(seed=100)
    controller = SelectController(
        "sac_objects_select", fake_model(), select.CandidateSet(), critic
    )
    chosen = controller.act(state)
    assert abs(featurizer.features(state, chosen[None])[0, 0]) < 0.2


def test_labels_of_a_19_d_actor_are_its_own_mean_first_on_a_turning_basket(tmp_path):
    from throw_core.config import load_config
    from throw_sim.env import ThrowEnv

    from throw_policy.agents import load_controller

    summary = select.label(2, 2, tmp_path, actions=2, actor_algo="sac",
                           basket_motion="back_and_forth", progress=False)  # fmt: skip
    assert summary["actor_algo"] == "sac" and summary["basket_motion"] == "back_and_forth"
    rows = np.load(tmp_path / "throws.npz")
    assert rows["obs"].shape == (4, OBJECT_AWARE_STATE_SIZE)  # the critic reads all 24
    cfg = load_config()
    env = ThrowEnv(task=2, objects="seen", cfg=cfg)
    try:
        sac = load_controller("sac", cfg, env.kernel, None, 2)
    finally:
        env.close()
    for first in (0, 2):  # each scene's first throw: the actor's mean on the 19-D part
        expected = sac.act(rows["obs"][first][:STATE_SIZE])
        assert np.allclose(rows["action"][first], expected, atol=1e-5)
    with pytest.raises(ValueError, match="actor_algo"):
        select.label(2, 1, tmp_path / "x", actor_algo="ddpg", progress=False)


def test_uniform_candidates_come_last_and_leave_the_actors_draws_as_they_were():
    plain, wide = select.CandidateSet(8, 5, seed=3), select.CandidateSet(8, 5, seed=3, uniform=40)
    mu, log_std = torch.tensor([[0.2, 3.0, -0.1, 0.0]]), torch.full((1, 4), -1.0)
    a, b = plain.actions(mu, log_std), wide.actions(mu, log_std)
    assert len(wide) == len(plain) + 40 == len(b)
    assert torch.equal(b[: len(a)], a)
    tail = b[len(a) :]
    assert float(tail.abs().max()) <= 1.0 and float(tail.std(0).min()) > 0.4  # the whole box
    assert wide.describe()["uniform"] == 40 and "uniform" not in plain.describe()
    with pytest.raises(ValueError):
        select.CandidateSet(uniform=-1)
    with pytest.raises(ValueError):
        select.CandidateSet(uniform=4, reach=0.0)


def test_only_uniform_candidates_landing_within_reach_are_scored(env):
    from throw_core.config import load_config

    featurizer = select.ThrowFeatures(env.kernel, load_config())
    critic = select.LandingCritic(np.zeros(select.ThrowFeatures.SIZE),
                                  np.ones(select.ThrowFeatures.SIZE), (8,), "throw")  # fmt: skip
    critic.featurizer = featurizer
    candidates = select.CandidateSet(4, 2, uniform=300, reach=0.15)
    controller = SelectController("sac_objects_select", fake_model(), candidates, critic)
    state, _ = env.reset(seed=5)
    actions, score = controller.scores(state)
    about_actor = 1 + 4 + 2 * len(select.SPREADS)
    everything = candidates.actions(*select.proposal(fake_model(), state))
    assert torch.equal(actions[:about_actor], everything[:about_actor])  # the actor's: all kept
    x = featurizer.features(state, everything[about_actor:].numpy())
    error = np.hypot(x[:, 0], x[:, 1])
    kept = actions[about_actor:].numpy()
    assert 0 < len(kept) < 300 and len(kept) == int(np.sum(error <= 0.15))
    y = featurizer.features(state, kept)
    assert np.all(np.hypot(y[:, 0], y[:, 1]) <= 0.15) and len(score) == len(actions)
    # labelling draws the same kind
    drawn = select.draw_uniform(featurizer, state, 12, 0.15, np.random.default_rng(0))
    z = featurizer.features(state, drawn)
    assert len(drawn) == 12 and np.all(np.hypot(z[:, 0], z[:, 1]) <= 0.15)
    # the SAC's twin critics have no ballistic features to gate them with
    sac_scored = SelectController("sac_objects_select", fake_model(), candidates)
    with pytest.raises(ValueError, match="uniform"):
        sac_scored.scores(state)
