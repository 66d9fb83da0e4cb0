"""Training, behaviour cloning, model cards and the shipped models (quick versions)."""

import json
import math

import numpy as np
import pytest
from stable_baselines3 import SAC

from throw_core.config import analytic_config_hash, config_hash, source_workspace, load_config
from throw_sim.env import ThrowEnv
from throw_policy.agents import load_controller
from throw_policy.bc import build_dataset, train_bc
from throw_policy.evaluate import evaluate
from throw_policy.train import env_hash_for, file_sha256, train

WORKSPACE = source_workspace()
SMOKE = {
    "learning_starts": 100,
    "eval_every": 100,
    "eval_episodes": 5,
    "checkpoint_every": 1000,
    "paper": {"buffer_size": 5000},
}


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("sac_smoke")
    card = train("sac", 1, 250, seed=0, out=out, n_envs=1, progress_bar=False, overrides=SMOKE)
    return out, card


def test_training_smoke_run_writes_a_loadable_model_and_its_card(smoke_run):
    out, card = smoke_run
    model = SAC.load(out / "model.zip", device="cpu")
    action, _ = model.predict(np.zeros(19, dtype=np.float32), deterministic=True)
    assert action.shape == (4,) and np.all(np.abs(action) <= 1)
    assert card["throws_trained"] == 250 and card["model_sha256"] == file_sha256(out / "model.zip")
    assert card["env_config_hash"] == config_hash(load_config())
    rows = (out / "progress.csv").read_text().splitlines()
    assert rows[0].startswith("throws,") and [r.split(",")[0] for r in rows[1:4]] == [
        "0",
        "100",
        "200",
    ]
    data = np.load(out / "successes.npz")
    assert data["obs"].shape[1] == 19 and len(data["obs"]) == card["successful_training_throws"]


def test_training_on_a_hand_basket_says_so_on_its_card(tmp_path):
    card = train(
        "sac", 2, 120, 0, tmp_path, 1, progress_bar=False, overrides=SMOKE, basket_motion="hand"
    )
    assert card["basket_motion"] == "hand" and card["throws_trained"] == 120
    # its env hash is not the straight basket's: a straight model's run does not resume it
    assert card["env_config_hash"] != config_hash(load_config())


def test_training_resumes_from_its_checkpoint(smoke_run, tmp_path):
    out, _ = smoke_run
    card = train("sac", 1, 320, seed=0, out=out, n_envs=1, progress_bar=False, overrides=SMOKE)
    assert card["throws_trained"] == 320
    throws = [int(r.split(",")[0]) for r in (out / "progress.csv").read_text().splitlines()[1:]]
    assert throws == sorted(throws) and len(throws) == len(set(throws))  # no duplicated rows


def test_an_object_aware_smoke_run_trains_on_procedural_objects(tmp_path):
    card = train(
        "sac_objects",
        1,
        150,
        seed=0,
        out=tmp_path,
        n_envs=1,
        objects="procedural+seen",
        progress_bar=False,
        overrides=SMOKE,
        randomization="stack",
    )
    assert card["state_size"] == 24 and card["objects"] == "procedural+seen"
    assert card["env_config_hash"] == env_hash_for("sac_objects") != config_hash(load_config())
    cfg = load_config()
    env = ThrowEnv(task=1, cfg=cfg)
    try:
        controller = load_controller("sac_objects", cfg, env.kernel, tmp_path)
        assert controller.object_aware
        with pytest.raises(ValueError, match=r"needs \(19,\)"):
            load_controller("sac", cfg, env.kernel, tmp_path)  # a 24-D model is no 19-D one
    finally:
        env.close()
    data = np.load(tmp_path / "successes.npz")
    assert data["obs"].shape[1] == 24
    # another task starts from this model: its throws count, the card says where it started
    out = tmp_path / "task3"
    card3 = train(
        "sac_objects",
        3,
        200,
        seed=1,
        out=out,
        n_envs=1,
        objects="procedural+seen",
        progress_bar=False,
        overrides=SMOKE,
        init_from=tmp_path,
    )
    assert card3["throws_trained"] == 200 and card3["task"] == 3
    assert card3["init_from"] == {
        "model": tmp_path.name,
        "model_sha256": card["model_sha256"],
        "task": 1,
    }


def test_bc_dataset_keeps_only_what_the_sources_hold(tmp_path):
    rng = np.random.default_rng(0)
    for name, n in (("a", 30), ("b", 50)):
        (tmp_path / name).mkdir()
        np.savez(
            tmp_path / name / "successes.npz",
            obs=rng.normal(size=(n, 19)).astype(np.float32),
            actions=rng.uniform(-1, 1, size=(n, 4)).astype(np.float32),
        )
    states, actions, provenance = build_dataset([tmp_path / "a", tmp_path / "b"], limit=60, seed=1)
    assert states.shape == (60, 19) and actions.shape == (60, 4)
    assert [p["successes"] for p in provenance] == [30, 50]
    states, _, _ = build_dataset([tmp_path / "a"], limit=1000, seed=1)
    assert len(states) == 30
    with pytest.raises(FileNotFoundError):
        build_dataset([tmp_path / "missing"], limit=10, seed=0)


def test_bc_fits_the_actor_to_the_successes(tmp_path):
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(600, 19)).astype(np.float32)
    actions = np.tanh(obs[:, :4] * 0.5).astype(np.float32)  # a learnable mapping
    (tmp_path / "src").mkdir()
    np.savez(tmp_path / "src" / "successes.npz", obs=obs, actions=actions)
    card = train_bc(1, [tmp_path / "src"], tmp_path / "bc", seed=0, bc_overrides={"epochs": 30})
    assert card["fit"]["train_mse"] < 0.2 * card["fit"]["first_epoch_train_mse"]
    assert card["fit"]["validation_mse"] < 0.05
    assert card["dataset"]["pairs"] == 600


def test_missing_or_misshapen_models_are_refused(tmp_path, cfg_kernel):
    cfg, kernel = cfg_kernel
    with pytest.raises(FileNotFoundError):
        load_controller("sac", cfg, kernel, tmp_path / "nowhere")
    import gymnasium as gym

    wrong = SAC("MlpPolicy", gym.make("Pendulum-v1"), device="cpu", buffer_size=10)
    (tmp_path / "wrong").mkdir()
    wrong.save(tmp_path / "wrong" / "model.zip")
    with pytest.raises(ValueError):
        load_controller("sac", cfg, kernel, tmp_path / "wrong")


def test_sac_robust_goes_on_from_a_trained_sac_with_the_stack_randomisation(tmp_path):
    """sac_robust: a 19-D SAC that starts from another SAC's model (here a straight Task 2
    smoke run) and trains on with its default randomisation, the full stack's training twin."""
    source = tmp_path / "sac_task2"
    first = train("sac", 2, 120, 0, source, 1, progress_bar=False, overrides=SMOKE)
    out = tmp_path / "sac_robust_task2"
    card = train(
        "sac_robust", 2, 180, 1, out, 1, progress_bar=False, overrides=SMOKE, init_from=source
    )
    assert card["algorithm"] == "sac_robust" and card["randomization"] == "stack"
    assert card["basket_motion"] == "straight" and card["state_size"] == 19
    assert card["throws_trained"] == 180
    assert card["init_from"] == {
        "model": source.name,
        "model_sha256": first["model_sha256"],
        "task": 2,
    }
    # the randomisation is not part of the env hash: the straight basket's, as sac's
    assert card["env_config_hash"] == env_hash_for("sac_robust") == config_hash(load_config())
    cfg = load_config()
    env = ThrowEnv(task=2, cfg=cfg)
    try:
        controller = load_controller("sac_robust", cfg, env.kernel, out)
        assert controller.name == "sac_robust" and not controller.object_aware
        obs, _ = env.reset(seed=3)
        action = controller.act(obs)
        assert action.shape == (4,) and np.all(np.abs(action) <= 1)
    finally:
        env.close()


@pytest.fixture(scope="module")
def cfg_kernel():
    cfg = load_config()
    env = ThrowEnv(task=1, cfg=cfg)
    yield cfg, env.kernel
    env.close()


SHIPPED = sorted(p.parent for p in (WORKSPACE / "models").glob("*/card.json"))


@pytest.mark.parametrize("model_dir", SHIPPED, ids=[p.name for p in SHIPPED])
def test_model_cards_match_their_files(model_dir):
    card = json.loads((model_dir / "card.json").read_text())
    assert file_sha256(model_dir / card["model_file"]) == card["model_sha256"]
    motion = card.get("basket_motion", "straight")
    assert card["env_config_hash"] == env_hash_for(card["algorithm"], motion), (
        "trained on another env config: retrain"
    )
    if "prior_config_hash" in card:
        assert card["prior_config_hash"] == analytic_config_hash(load_config()), (
            "the analytic prior changed"
        )


SAC_MODELS = [p for p in SHIPPED if p.name.startswith("sac_task")]


@pytest.mark.parametrize("model_dir", SAC_MODELS, ids=[p.name for p in SAC_MODELS])
def test_shipped_sac_models_score_what_the_results_page_reports(model_dir):
    task = int(model_dir.name[-1])
    reported = WORKSPACE / "results" / f"sac_task{task}_seen.json"
    assert reported.is_file(), (
        "results/ lacks this model's evaluation: run python -m throw_policy.results"
    )
    p = json.loads(reported.read_text())["success_rate"]
    sample = evaluate("sac", task, "seen", episodes_per_object=8, seed=777, progress=False)
    n = sample["episodes"]
    # A fresh sample of 40 throws against the 500 behind the table: binomial spread plus a margin.
    assert abs(sample["success_rate"] - p) <= 3 * math.sqrt(max(p * (1 - p), 0.02) / n) + 0.05


def test_evaluate_plays_the_basket_motion_it_is_given(capsys):
    """--basket-motion reaches the env: a hand basket's throws, recorded as such."""
    from throw_policy.evaluate import main

    args = "--algo analytic --task 2 --objects apple --episodes-per-object 2 --basket-motion hand"
    assert main(args.split()) == 0
    assert "(hand basket)" in capsys.readouterr().err
    result = evaluate("analytic", 2, "apple", 2, progress=False, basket_motion="back_and_forth")
    assert result["basket_motion"] == "back_and_forth" and result["episodes"] == 2
    with pytest.raises(SystemExit):
        main(["--algo", "analytic", "--task", "2", "--basket-motion", "sideways"])
