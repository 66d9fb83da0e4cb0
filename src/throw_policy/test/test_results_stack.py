"""The results page's full-stack section from a summary: the cycle-by-phase table when the
summary has the breakdown, and none (no error) for runs written before it."""

import json

from throw_core.config import source_workspace
from throw_policy.results import full_stack_section

SHIPPED = source_workspace() / "results" / "stack" / "summary.json"


def test_a_summary_without_the_breakdown_has_no_phase_table():
    lines = full_stack_section(SHIPPED)
    assert lines and not any("Cycle by phase" in line for line in lines)


def test_a_summary_with_the_breakdown_shows_the_phases_median_and_p95(tmp_path):
    summary = json.loads(SHIPPED.read_text())
    phases = {
        "perceive_plan": {"median": 0.05, "p95": 0.1, "max": 0.1, "n": 3},
        "approach": {"median": 2.0, "p95": 2.5, "max": 2.5, "n": 3},
    }
    summary["tasks"]["1"]["phases_s"] = phases
    path = tmp_path / "summary.json"
    path.write_text(json.dumps(summary))
    lines = full_stack_section(path)
    assert "| phase | task 1 |" in lines  # only the tasks that have it
    assert "| perceive_plan | 0.05 / 0.10 |" in lines
    assert "| approach | 2.00 / 2.50 |" in lines
    assert "| sum of the medians | 2.05 |" in lines


def test_the_further_runs_say_how_the_task_2_basket_moved_waited_and_was_refined(tmp_path):
    """The further runs' table names each run's basket: its motion, the wait and the executor's
    refining lead when the records carry one; runs from before those options read straight."""
    from throw_policy.results import full_stack_followups

    summary = json.loads(SHIPPED.read_text())
    for name, extra in (
        ("stack_plain", {}),
        ("stack_turning", {"basket_motion": ["hand"], "basket_wait": [True]}),
        (
            "stack_refined",
            {"basket_motion": ["hand"], "basket_wait": [True], "refine_lead": [0.4]},
        ),
        ("stack_refine_off", {"refine_lead": [0.0]}),
    ):
        run = dict(summary, protocol=dict(summary["protocol"], **extra))
        (tmp_path / name).mkdir()
        (tmp_path / name / "summary.json").write_text(json.dumps(run))
    rows = {line.split(" | ")[0][2:]: line for line in full_stack_followups(tmp_path)[5:]}
    assert " | straight | " in rows["stack_plain"]
    assert " | hand + wait | " in rows["stack_turning"]
    assert " | hand + wait + refine 0.4 s | " in rows["stack_refined"]
    assert " | straight | " in rows["stack_refine_off"]


def test_the_moving_basket_table_has_a_column_per_lead_and_leaves_out_randomised_runs(tmp_path):
    from throw_policy.results import moving_basket_section

    def run(folder, name, lead, rate, **extra):
        (tmp_path / folder).mkdir(exist_ok=True)
        body = dict(algo="sac_motion", basket_motion="hand", decision_lead=lead, success_rate=rate)
        (tmp_path / folder / name).write_text(json.dumps(dict(body, **extra)))

    assert moving_basket_section(tmp_path) == []
    run("refine", "env_hand_lead0.4.json", 0.4, 0.53, randomization="none")
    run("refine", "env_hand_lead0.4_wait.json", 0.4, 0.66, wait={"mean_s": 5.4})
    run("basket_wait", "env_hand_lead1.15.json", 1.15, 0.25)
    run("refine", "env_hand_lead0.4_rand.json", 0.4, 0.10, randomization="full_stack")
    lines = moving_basket_section(tmp_path)
    assert "| basket | wait | policy | lead 0.4 s | lead 1.15 s |" in lines
    assert "| hand | no | sac_motion | 53 | 25 |" in lines
    assert "| hand | yes | sac_motion | 66 | — |" in lines
    assert not any("| 10 |" in line for line in lines)
