"""Procedural objects: within what the gripper takes, seeded, in the schema, and the committed
held-out set is what its seed generates."""

import collections

import numpy as np
import pytest

from throw_core import procedural
from throw_core.config import (
    ConfigError,
    config_dir,
    load_objects,
    procedural_settings,
    select_objects,
)
from throw_core.objects import object_extent


@pytest.fixture(scope="module")
def pool():
    return procedural.generate_set(7, 600)


def test_every_object_lies_within_what_the_gripper_takes(pool):
    for name, spec in pool.items():
        low, high = object_extent(spec)
        size = high - low
        assert 0.019 <= max(size[0], size[1]) <= 0.25 + 1e-9, name
        assert procedural.MIN_ACROSS_GRASP - 1e-9 <= size[1] <= procedural.MAX_ACROSS_GRASP, name
        assert size[2] <= 0.26, name
        assert 0.01 <= spec["mass"] <= 0.8
        assert 0.2 <= spec["friction"] <= 1.0 and 0.0 <= spec["restitution"] <= 0.8
        assert np.all(low <= spec["com_offset"]) and np.all(spec["com_offset"] <= high), name


def test_the_classes_the_issue_names_all_come_with_their_shares(pool):
    counts = collections.Counter(spec["shape_class"] for spec in pool.values())
    assert set(counts) == set(procedural.CLASSES)
    for cls, share in procedural.CLASSES.items():
        assert counts[cls] / len(pool) == pytest.approx(share, abs=0.05), cls
    bouncy = sum(spec["restitution"] >= 0.3 for spec in pool.values()) / len(pool)
    assert bouncy == pytest.approx(procedural.BOUNCY_SHARE, abs=0.05)
    flat = [s for s in pool.values() if s["shape_class"] == "box"]
    assert any(np.subtract(*object_extent(s)[::-1])[2] < 0.04 for s in flat)  # flat things
    masses = [s["mass"] for s in pool.values()]
    assert min(masses) < 0.03 and max(masses) > 0.5  # light and heavy


def test_round_objects_roll_harder_than_the_default_and_by_their_radius(pool):
    spheres = [s for s in pool.values() if s["shape_class"] == "sphere"]
    for s in spheres:
        crr = s["rolling_friction"] / s["shapes"][0]["radius"]
        assert procedural.ROLLING_CRR[0] - 0.002 <= crr <= procedural.ROLLING_CRR[1] + 0.002
    boxes = [s for s in pool.values() if s["shape_class"] == "box"]
    assert all(s["rolling_friction"] == procedural.DEFAULT_ROLLING_FRICTION for s in boxes)


def test_a_seed_gives_the_same_set_and_another_seed_another(pool):
    assert procedural.generate_set(7, 600) == pool
    other = procedural.generate_set(8, 600)
    assert set(other).isdisjoint(pool)
    assert [s["mass"] for s in other.values()] != [s["mass"] for s in pool.values()]


def test_a_written_set_loads_back_through_the_schema(tmp_path, pool):
    path = tmp_path / "objects.yaml"
    procedural.write_catalog(dict(list(pool.items())[:50]), path, "a header")
    loaded = load_objects(path)
    assert len(loaded) == 50
    for name, entry in loaded.items():
        assert entry["mass"] == pool[name]["mass"]
        assert entry["rolling_friction"] == pool[name]["rolling_friction"]
        assert entry["shape_class"] == pool[name]["shape_class"]


def test_the_committed_held_out_set_is_what_its_seed_generates():
    test = procedural_settings()["test"]
    committed = load_objects(config_dir() / test["file"])
    generated = procedural.generate_set(int(test["seed"]), int(test["count"]))
    assert list(committed) == list(generated)
    for name, spec in generated.items():
        assert committed[name]["shapes"] == [
            {"position": [0.0, 0.0, 0.0], "rpy": [0.0, 0.0, 0.0], **s} for s in spec["shapes"]
        ]
        assert committed[name]["mass"] == spec["mass"]


def test_the_training_pool_never_holds_a_held_out_object():
    train = select_objects({}, "procedural")
    test = select_objects({}, "procedural_test")
    assert len(train) == procedural_settings()["train"]["count"] and len(test) == 200
    assert set(train).isdisjoint(test)

    # no object of one is in the other under another name (a shape alone may recur: 0.1 mm)
    def key(s):
        return repr((s["shapes"], s["mass"], s["friction"], s["restitution"]))

    seen = {key(s) for s in train.values()}
    assert not any(key(s) in seen for s in test.values())


def test_unknown_class_and_empty_sets_are_refused():
    with pytest.raises(ValueError, match="shape_class"):
        procedural.generate_object(np.random.default_rng(0), "cone")
    with pytest.raises(ValueError, match="count"):
        procedural.generate_set(1, 0)


@pytest.mark.parametrize("key", ["rolling_friction", "spinning_friction"])
@pytest.mark.parametrize("value", [-0.001, 0.5, True, "a lot"])
def test_bad_rolling_friction_is_refused_with_file_and_key(tmp_path, key, value):
    path = tmp_path / "objects.yaml"
    spec = {"mass": 0.1, key: value, "shapes": [{"type": "sphere", "radius": 0.03}]}
    import yaml

    path.write_text(yaml.safe_dump({"objects": {"ball": spec}}))
    with pytest.raises(ConfigError, match=f"objects.yaml: objects.ball.{key}"):
        load_objects(path)


def test_entries_without_the_optional_keys_stay_as_they_were(tmp_path):
    # the catalog's entries (and so the env hash on the shipped model cards) do not change
    entry = load_objects(config_dir() / "objects.yaml")["peach"]
    assert "rolling_friction" not in entry and "shape_class" not in entry


def test_the_full_stack_procedural_objects_are_the_first_of_the_held_out_set():
    from throw_core.config import config_dir

    stack = load_objects(config_dir() / "objects_procedural_stack.yaml")
    test = select_objects({}, "procedural_test")
    assert len(stack) == 20 and list(stack) == list(test)[:20]
    assert all(stack[name] == test[name] for name in stack)


HIDDEN = ("friction", "restitution", "rolling_friction")


def test_blind_draws_change_only_what_no_sensor_measures():
    hidden_physics = procedural.draw_hidden_physics
    rng = np.random.default_rng(1)
    sphere = procedural.generate_object(np.random.default_rng(2), "sphere")
    box = procedural.generate_object(np.random.default_rng(3), "box")
    for spec in (sphere, box):
        draws = [hidden_physics(spec, rng) for _ in range(200)]
        for drawn in draws:
            assert {k: v for k, v in drawn.items() if k not in HIDDEN} == {
                k: v for k, v in spec.items() if k not in HIDDEN
            }
            assert (
                procedural.FRICTION_RANGE[0] <= drawn["friction"] <= procedural.FRICTION_RANGE[1]
            )
            assert 0.0 <= drawn["restitution"] <= procedural.BOUNCY_RESTITUTION[1]
        assert len({d["friction"] for d in draws}) == len(draws)  # drawn anew each time
    radius = sphere["shapes"][0]["radius"]
    rolling = [hidden_physics(sphere, rng)["rolling_friction"] / radius for _ in range(200)]
    assert procedural.ROLLING_CRR[0] <= min(rolling) and max(rolling) <= procedural.ROLLING_CRR[1]
    assert hidden_physics(box, rng)["rolling_friction"] == box["rolling_friction"]  # flat: kept
