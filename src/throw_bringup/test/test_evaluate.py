"""The full-stack evaluation's bookkeeping, without ROS: what a throw's record says and which
failure class it lands in (release timing against the commanded time, refusals by their reason
code, tracking), the legacy class of records written before the codes, and the settings file."""

import json
import random
import string
from types import SimpleNamespace

import pytest
import yaml

from throw_bringup.commander import Attempt, CommanderSettings
from throw_bringup.evaluate import (
    LEGACY_GRASP_SIGNS,
    LEGACY_REFUSAL_SIGNS,
    LEGACY_TRACKING_SIGNS,
    basket_turned,
    classify,
    classify_legacy_by_message,
    describe,
    load_settings,
    summarise,
)
from throw_core.config import ConfigError, config_dir, source_workspace
from throw_core.reasons import CODES, FAILURE_CLASS
from throw_core.ros_time import to_time

TRAINED_LATENCY, LEAD_TIME = 0.02, 1.5
SETTINGS = load_settings()
TOLERANCE = SETTINGS["timing_tolerance"]
WINDOW, STEP = SETTINGS["refusal_window"], SETTINGS["basket_turn_step"]


def record_of(attempt, truth=None):
    return describe(attempt, truth or {}, TRAINED_LATENCY, LEAD_TIME, WINDOW, STEP)


def thrown(release_commanded: float, opened: float, success: bool, t_r: float = 0.4):
    """A throw by an executor without latency calibration: planned = commanded + the trained
    latency."""
    result = SimpleNamespace(
        success=True,
        reason="",
        message="thrown",
        release_commanded=to_time(release_commanded),
        release_planned=to_time(release_commanded + TRAINED_LATENCY),
        gripper_latency_measured=-1.0,
        t_r=t_r,
        j_i=0.1,
        j_f=-0.2,
        tau=0.6,
        pan=0.0,
        decision_latency=0.002,
        release_send_delay=0.0,
    )
    outcome = SimpleNamespace(
        success=success,
        category="success" if success else "short",
        release_time=opened,
        flight_time=0.5,
    )
    return Attempt(
        episode=SimpleNamespace(message="", episode=3),
        status="success" if success else "missed",
        result=result,
        outcome=outcome,
        goal_time=90.0,
        done_time=103.0,
        aiming_time=97.0,
    )


def refused(reason: str, message: str = "why, for people"):
    result = SimpleNamespace(success=False, reason=reason, message=message, decision_latency=0.0)
    return Attempt(
        episode=SimpleNamespace(message=""), status="not_thrown", result=result, done_time=100.0
    )


def test_release_error_is_the_fingers_against_commanded_time_plus_the_episodes_latency():
    truth = {"randomization": {"open_latency": 0.05}}
    record = record_of(thrown(100.0, 100.053, False), truth)
    assert record["release_error"] == pytest.approx(0.003)  # the sim met its own latency
    assert record["release_deviation"] == pytest.approx(
        0.033
    )  # but not the one the policy planned for
    assert record["cycle_sim"] == pytest.approx(13.0)
    assert record["aiming_to_kernel"] == pytest.approx(
        100.0 - 0.4 - 97.0
    )  # kernel start = release - t_r
    assert classify(record, TOLERANCE) == "release_timing"


def test_with_a_measured_latency_the_deviation_is_against_the_planned_release():
    attempt = thrown(
        100.0 - 0.03, 100.0 + 0.02 + 0.001, False
    )  # stamped 30 ms early for a 50 ms gripper
    attempt.result.release_planned = to_time(100.02)  # kernel start + t_r + trained 20 ms
    attempt.result.gripper_latency_measured = 0.051
    record = record_of(attempt, {"randomization": {"open_latency": 0.05}})
    assert record["release_deviation"] == pytest.approx(0.001)
    assert record["release_error"] == pytest.approx(0.001)
    assert record["gripper_latency_error"] == pytest.approx(0.001)
    assert classify(record, TOLERANCE) == "parameters"


def test_a_miss_released_on_time_is_a_parameters_failure_and_a_landing_a_success():
    truth = {"randomization": {"open_latency": 0.02}}
    assert classify(record_of(thrown(100.0, 100.025, False), truth), TOLERANCE) == "parameters"
    assert classify(record_of(thrown(100.0, 100.09, True), truth), TOLERANCE) == "success"


@pytest.mark.parametrize("code", CODES)
def test_a_goal_not_thrown_is_classed_by_its_reason_code(code):
    record = record_of(refused(code))
    assert record["status"] == "not_thrown" and record["reason"] == code
    assert classify(record, TOLERANCE) == FAILURE_CLASS[code]


def test_a_rejected_goal_is_other_and_an_unknown_code_an_error():
    rejected = Attempt(episode=SimpleNamespace(message=""), status="not_thrown", done_time=100.0)
    record = record_of(rejected)
    assert record["reason"] == "" and classify(record, TOLERANCE) == "other"
    with pytest.raises(ValueError, match="nonsense"):
        classify(dict(record, reason="nonsense"), TOLERANCE)


def test_a_scene_not_seen_is_a_tracking_failure():
    record = record_of(Attempt(episode=SimpleNamespace(message=""), status="not_seen"))
    assert record["reason"] == "" and classify(record, TOLERANCE) == "tracking"


def test_a_refusal_while_the_basket_turned_is_basket_turned_only_for_the_envelope():
    # 0.2 m/s over +-0.3 m from t = 96 s: it turns at 97.5 s, inside the refusal's window
    truth = {"basket": {"velocity": [0.2, 0.0], "half_length": 0.3, "start_time": 96.0}}
    assert classify(record_of(refused("outside_envelope"), truth), TOLERANCE) == "basket_turned"
    assert classify(record_of(refused("limits"), truth), TOLERANCE) == "refused"
    assert classify(record_of(thrown(100.0, 100.025, False), truth), TOLERANCE) == "basket_turned"


def _attempts():
    """One attempt of every kind the commander records: each code refused, thrown (success, miss
    on time, miss off time), no outcome, not seen, rejected, and the basket turning."""
    turning = {"basket": {"velocity": [0.2, 0.0], "half_length": 0.3, "start_time": 96.0}}
    still = {"randomization": {"open_latency": 0.02}}
    out = [(refused(code), {}) for code in CODES]
    out += [
        (refused(code), turning) for code in ("outside_envelope", "obstacle", "stale_world_model")
    ]
    out += [
        (thrown(100.0, 100.09, True), still),
        (thrown(100.0, 100.025, False), still),
        (thrown(100.0, 100.2, False), still),
        (thrown(100.0, 100.025, False), turning),
    ]
    no_outcome = thrown(100.0, 100.02, True)
    no_outcome.status, no_outcome.outcome = "no_outcome", None
    out += [
        (no_outcome, still),
        (Attempt(episode=SimpleNamespace(message=""), status="not_seen"), {}),
        (Attempt(episode=SimpleNamespace(message=""), status="not_thrown", done_time=100.0), {}),
    ]
    return out


def test_no_rewording_of_any_message_moves_a_record_to_another_class():
    rng = random.Random(10)
    # words the classification by message reacted to, so that a reworded message would move
    # records if the class still came from the text
    words = [
        *LEGACY_TRACKING_SIGNS,
        *LEGACY_GRASP_SIGNS,
        *LEGACY_REFUSAL_SIGNS,
        "refused (",
        "policy refused",
        "kept in the hand",
    ]
    before = [classify(record_of(a, truth), TOLERANCE) for a, truth in _attempts()]
    assert set(before) >= {
        "success",
        "parameters",
        "release_timing",
        "no_outcome",
        "tracking",
        "grasp",
        "refused",
        "cancelled",
        "other",
        "basket_turned",
    }
    moved_by_text = 0
    for _ in range(20):
        reworded = []
        for attempt, truth in _attempts():
            text = " ".join(
                rng.choice(words)
                if rng.random() < 0.5
                else "".join(rng.choices(string.ascii_letters + " ():_", k=12))
                for _ in range(rng.randint(1, 4))
            )
            if attempt.result is not None:
                attempt.result.message = text
            attempt.episode.message = text
            reworded.append(record_of(attempt, truth))
            if attempt.result is not None:
                assert reworded[-1]["message"] == text  # the record carries the new message
        assert [classify(r, TOLERANCE) for r in reworded] == before
        # the same records without their code would have moved: the test can tell
        legacy = [
            classify_legacy_by_message({k: v for k, v in r.items() if k != "reason"}, TOLERANCE)
            for r in reworded
        ]
        moved_by_text += sum(a != b for a, b in zip(legacy, before))
    assert moved_by_text > 0


@pytest.mark.parametrize(
    "message, expected",
    [
        ("policy refused: stale_world_model: the world model is 4.3 s old", "tracking"),
        ("refused (obstacle within 0.05 m of the approach)", "refused"),
        ("fingers closed on nothing", "grasp"),
        ("something nobody foresaw", "other"),
    ],
)
def test_records_from_before_the_codes_keep_their_class_by_message(message, expected):
    record = {"status": "not_thrown", "message": message, "randomization": {}}  # no "reason"
    assert classify(record, TOLERANCE) == classify_legacy_by_message(record, TOLERANCE) == expected


def _shipped_runs():
    results = source_workspace() / "results"
    return sorted(
        p.parent for p in results.glob("*/throws.jsonl") if (p.parent / "summary.json").is_file()
    )


@pytest.mark.parametrize("run", _shipped_runs(), ids=lambda p: p.name)
def test_the_shipped_results_summarise_as_they_did(run):
    """results/*/throws.jsonl give their summary.json again: the results page does not change
    (the runs written before the codes through the legacy classes, the later ones by code)."""
    lines = (run / "throws.jsonl").read_text().splitlines()
    records = [json.loads(line) for line in lines if line.strip()]
    # a run is written wholly before the codes (legacy classes) or wholly after (by code)
    assert records and len({"reason" in r for r in records}) == 1
    summary = json.loads((run / "summary.json").read_text())
    p = summary["protocol"]
    args = SimpleNamespace(
        objects=p["objects"],
        per_object=p["per_object"],
        algo=p["algo"],
        randomization=p["randomization"],
        image_width=p["image"][0],
        image_height=p["image"][1],
        rtf=p["real_time_factor"],
        timing_tolerance=p["timing_tolerance_s"],
        seed=p["seed"],
    )
    assert summarise(records, args) == summary


def test_basket_turned_only_when_the_window_spans_the_end_of_its_path():
    # 0.2 m/s over +-0.3 m from t = 10 s: the first turn 1.5 s after the start, the next 3 s later
    basket = {"velocity": [0.2, 0.0], "half_length": 0.3, "start_time": 10.0}
    assert basket_turned(basket, 11.0, 12.0, STEP)
    assert not basket_turned(basket, 11.6, 14.4, STEP)
    assert basket_turned(basket, 14.0, 15.0, STEP)
    # straight on never turns
    assert not basket_turned(dict(basket, half_length=None), 11.0, 20.0, STEP)


def test_a_hand_basket_turned_when_its_velocity_changed_in_the_window():
    """The hand basket's motion is drawn again from the truth's seed: a window inside one of its
    cruises did not turn, one that spans the next manoeuvre did."""
    from throw_core.basket_motion import HandMotion
    from throw_core.config import load_config

    cfg = load_config()
    basket = {
        "xy": [1.2, 0.0],
        "velocity": [0.1, 0.05],
        "half_length": None,
        "start_time": 50.0,
        "motion": "hand",
        "hand_seed": 11,
    }
    motion = HandMotion.from_config(basket["xy"], basket["velocity"], 11, cfg)
    motion.state(20.0)
    cruise = next(p for p in motion.pieces if p.kind == "cruise" and p.duration > 0.4)
    start = 50.0 + cruise.t0
    assert not basket_turned(basket, start + 0.1, start + cruise.duration - 0.1, STEP, cfg)
    assert basket_turned(basket, start + 0.1, start + cruise.duration + 0.1, STEP, cfg)


def test_the_settings_file_has_every_setting_and_refuses_a_missing_or_unknown_one(tmp_path):
    assert CommanderSettings.load().throw_timeout > 0
    data = yaml.safe_load((config_dir() / "evaluation.yaml").read_text())
    for section, key in (("commander", "throw_timeout"), ("evaluate", "refusal_window")):
        broken = json.loads(json.dumps(data))
        del broken[section][key]
        (tmp_path / "evaluation.yaml").write_text(yaml.safe_dump(broken))
        with pytest.raises(ConfigError, match=f"no value for {key}"):
            (CommanderSettings.load if section == "commander" else load_settings)(tmp_path)
    broken = json.loads(json.dumps(data))
    broken["evaluate"]["retries"] = 3
    (tmp_path / "evaluation.yaml").write_text(yaml.safe_dump(broken))
    with pytest.raises(ConfigError, match="unknown key.*retries"):
        load_settings(tmp_path)
    broken = json.loads(json.dumps(data))
    broken["commander"]["throw_timeout"] = -1.0
    (tmp_path / "evaluation.yaml").write_text(yaml.safe_dump(broken))
    with pytest.raises(ConfigError, match="throw_timeout must be a positive number"):
        CommanderSettings.load(tmp_path)
    broken["commander"]["throw_timeout"] = 120  # an integer is a number too
    (tmp_path / "evaluation.yaml").write_text(yaml.safe_dump(broken))
    assert CommanderSettings.load(tmp_path).throw_timeout == 120.0


PHASE_NAMES = ["perceive_plan", "approach", "grasp", "lift", "to_ready", "decide", "kernel"]


def _summary_args():
    return SimpleNamespace(
        objects="unseen",
        per_object=20,
        algo="sac",
        randomization="full_stack",
        image_width=320,
        image_height=240,
        rtf=1.0,
        timing_tolerance=TOLERANCE,
        seed=0,
    )


def test_the_records_carry_the_cycle_by_phase_and_the_summary_its_quantiles_per_phase():
    records = []
    for k in range(20):
        attempt = thrown(100.0, 100.02, success=k % 4 != 0)
        attempt.result.phase_names = PHASE_NAMES
        attempt.result.phase_seconds = [0.1 * k + i for i in range(len(PHASE_NAMES))]
        record = record_of(attempt, {"randomization": {"open_latency": 0.02}})
        assert list(record["phases"]) == PHASE_NAMES  # in the executor's order
        records.append(dict(record, task=1, object="can", stack_run=1))
    # a goal not thrown (its phases up to where it ended) is left out of the quantiles
    refusal = refused("grasp_failed")
    refusal.result.phase_names, refusal.result.phase_seconds = ["perceive_plan"], [50.0]
    records.append(dict(record_of(refusal), task=1, object="can", stack_run=1))
    phases = summarise(records, _summary_args())["tasks"]["1"]["phases_s"]
    assert list(phases) == PHASE_NAMES
    for i, name in enumerate(PHASE_NAMES):
        values = sorted(0.1 * k + i for k in range(20))
        assert phases[name]["median"] == pytest.approx((values[9] + values[10]) / 2)
        assert phases[name]["p95"] == pytest.approx(values[19])  # int(0.95 * 20) = 19
        assert phases[name]["max"] == pytest.approx(values[-1])
        assert phases[name]["n"] == 20


def test_records_without_the_breakdown_give_no_phases_in_the_summary():
    record = record_of(thrown(100.0, 100.02, True), {"randomization": {"open_latency": 0.02}})
    assert "phases" not in record  # a result without phase_names (an older executor)
    summary = summarise([dict(record, task=1, object="can", stack_run=1)], _summary_args())
    assert "phases_s" not in summary["tasks"]["1"]


def test_a_straight_baskets_truth_is_carried_back_from_the_outcome_and_waits_before_it_set_off():
    """The record's basket_truth: the outcome's basket carried back at the truth's velocity to
    the decision, the kernel's start and the landing; before it set off it stood where it
    waited."""
    attempt = thrown(100.0, 100.02, False, t_r=0.4)  # kernel start 99.6, decision LEAD_TIME before
    attempt.outcome.header = SimpleNamespace(stamp=to_time(102.0))
    attempt.outcome.goal_position = SimpleNamespace(x=1.3, y=0.2, z=0.075)
    # it waited at (0.7, 0.2) and moves at 0.1 m/s in x: it set off at 96.0
    truth = {
        "basket": {
            "xy": [0.7, 0.2],
            "velocity": [0.1, 0.0],
            "half_length": None,
            "start_time": 0.0,
        }
    }
    where = record_of(attempt, truth)["basket_truth"]
    assert where["at_kernel_start"] == pytest.approx([1.3 - 0.1 * 2.4, 0.2])
    assert where["at_decision"] == pytest.approx([1.3 - 0.1 * (102.0 - 99.6 + LEAD_TIME), 0.2])
    assert where["at_landing"] == pytest.approx([1.3 - 0.1 * (102.0 - 100.52), 0.2])
    assert where["velocity"] == [0.1, 0.0]
    # set off only at 99.0 (it stood at 1.0 until then): at the decision (98.1) it was still there
    truth["basket"]["xy"] = [1.0, 0.2]
    where = record_of(attempt, truth)["basket_truth"]
    assert where["at_decision"] == [1.0, 0.2]
    assert where["at_kernel_start"] == pytest.approx([1.06, 0.2])


def test_no_basket_truth_for_a_basket_at_rest_or_one_on_a_path():
    attempt = thrown(100.0, 100.02, False)
    attempt.outcome.header = SimpleNamespace(stamp=to_time(102.0))
    attempt.outcome.goal_position = SimpleNamespace(x=1.3, y=0.2, z=0.075)
    for basket in (
        {"xy": [1.3, 0.2], "velocity": [0.0, 0.0], "half_length": None, "start_time": 0.0},
        {"xy": [1.3, 0.2], "velocity": [0.1, 0.0], "half_length": 0.3, "start_time": 0.0},
    ):
        assert "basket_truth" not in record_of(attempt, {"basket": basket})
