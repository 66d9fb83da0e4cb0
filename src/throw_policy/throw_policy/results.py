"""Regenerate docs/results.md: Table I of the paper beside ours, a bar chart and learning curves.

    python -m throw_policy.results [--episodes-per-object 100] [--processes 2]
                                   [--only sac,analytic] [--force]

Evaluates every trained model (models/<algo>_task<N>/, models/multitask_all_tasks/) and the
analytic baseline on Tasks 1-3 with seen and unseen objects, caching each cell as
results/<algo>_task<N>_<set>.json (recomputed when the model file changed, or with --force),
then writes docs/results.md, docs/results_bars.png and docs/learning_curves.png, and the
evaluation scores into each model card.
"""

from __future__ import annotations

import argparse
import csv
import json
import multiprocessing as mp
import sys
from pathlib import Path

from throw_core.config import source_workspace

from .agents import OBJECT_AWARE, default_model_dir
from .evaluate import FAILURES, evaluate

ROWS = (
    "sac",
    "sac_objects",
    "sac_objects_distilled",
    "sac_objects_select",
    "sac_dr",
    "sac_motion",
    "sac_robust",
    "ddpg",
    "bc",
    "residual",
    "multitask",
    "analytic",
)
ROW_NAMES = {
    "sac": "SAC",
    "sac_objects": "SAC, object-aware (+ size, grasp width, mass; procedural objects)",
    "sac_objects_distilled": "SAC, object-aware, search-distilled (throw_policy.distill)",
    "sac_objects_select": "SAC, object-aware + landing critic choosing among actor candidates",
    "sac_dr": "SAC + randomisation (T2: physics, latency, basket speed; T3: physics)",
    "sac_motion": "SAC + basket motion models (T2: straight, back-and-forth, hand baskets)",
    "sac_robust": "SAC + motion models, then the stack's randomisation (T2, straight basket)",
    "ddpg": "DDPG",
    "bc": "BC",
    "residual": "Residual physics (SAC + ballistic prior)",
    "multitask": "SAC, one policy for all tasks",
    "analytic": "Analytic (ballistic)",
}
PAPER = {
    "sac": [94, 91, 91, 86, 86, 83],
    "ddpg": [92, 81, 89, 86, 85, 77],
    "bc": [86, 81, 79, 73, 72, 67],
}
SETS = (("seen", "S-S"), ("unseen", "U-S"))
# The held-out procedural objects (config/objects_procedural_test.yaml, 200 objects): these rows,
# this many throws per object (2000 per task).
PROCEDURAL_ROWS = (
    "sac",
    "sac_objects",
    "sac_objects_distilled",
    "sac_objects_select",
    "residual",
    "analytic",
)
PROCEDURAL_EPISODES = 10


def workspace() -> Path:
    """The source workspace whose models/, results/ and docs/ this reads and writes."""
    return source_workspace()


def _cell_path(algo: str, task: int, objects: str) -> Path:
    return workspace() / "results" / f"{algo}_task{task}_{objects}.json"


def _model_sha(algo: str, task: int) -> str | None:
    card = default_model_dir(algo, task) / "card.json"
    return json.loads(card.read_text())["model_sha256"] if card.is_file() else None


def _has_model(algo: str, task: int) -> bool:
    if algo == "sac_objects_select":  # a critic and a card naming the actor (throw_policy.select)
        return (default_model_dir(algo, task) / "card.json").is_file()
    return algo == "analytic" or (default_model_dir(algo, task) / "model.zip").is_file()


def _run_cell(args) -> tuple[str, int, str, dict]:
    algo, task, objects, episodes, seed = args
    result = evaluate(algo, task, objects, episodes, seed, progress=False)
    path = _cell_path(algo, task, objects)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2) + "\n")
    return algo, task, objects, result


def _cached(algo: str, task: int, objects: str, episodes: int) -> dict | None:
    path = _cell_path(algo, task, objects)
    if not path.is_file():
        return None
    result = json.loads(path.read_text())
    if result["episodes_per_object"] != episodes or result.get("model_sha256") != _model_sha(
        algo, task
    ):
        return None
    return result


def collect(
    episodes: int,
    processes: int,
    only: set[str] | None,
    force: bool,
    seed: int = 0,
    tasks: set[int] | None = None,
) -> dict:
    """Every (algo, task, objects) cell with a model: from the cache, or evaluated in
    ``processes`` processes when missing, stale, or forced (``force``, or in ``only``), the
    forcing limited to ``tasks`` when given."""
    cells, todo = {}, []
    for algo in ROWS:
        for task in (1, 2, 3):
            if not _has_model(algo, task):
                continue
            sets = [(objects, episodes) for objects, _ in SETS]
            if algo in PROCEDURAL_ROWS:
                sets.append(("procedural_test", PROCEDURAL_EPISODES))
            forced = (force or bool(only and algo in only)) and (tasks is None or task in tasks)
            for objects, per_object in sets:
                cached = None if forced else _cached(algo, task, objects, per_object)
                if cached is not None:
                    cells[(algo, task, objects)] = cached
                else:
                    todo.append((algo, task, objects, per_object, seed))
    if todo:
        print(f"evaluating {len(todo)} cells with {processes} processes", file=sys.stderr)
        with mp.get_context("spawn").Pool(processes) as pool:
            for algo, task, objects, result in pool.imap_unordered(_run_cell, todo):
                print(
                    f"  {algo} task {task} {objects}: {100 * result['success_rate']:.1f}%",
                    file=sys.stderr,
                )
                cells[(algo, task, objects)] = result
    return cells


def _fmt(value) -> str:
    return "—" if value is None else f"{value:.0f}"


def _learning_curves() -> dict[str, list[dict]]:
    curves = {}
    for path in sorted((workspace() / "models").glob("*/progress.csv")):
        if not (path.parent / "card.json").is_file():
            continue  # still training
        with path.open() as handle:
            curves[path.parent.name] = list(csv.DictReader(handle))
    return curves


def first_reaching(rows: list[dict], level: float) -> int | None:
    """Throws at the first learning-curve row whose eval success reaches ``level``, or None."""
    for row in rows:
        if float(row["eval_success"]) >= level:
            return int(row["throws"])
    return None


def plot(cells: dict, curves: dict, docs: Path):
    """Write the success bar chart and the learning curves as PNGs to ``docs``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    labels = [f"T{t} {short}" for t in (1, 2, 3) for _, short in SETS]
    algos = [a for a in ROWS if any(k[0] == a for k in cells)]
    fig, ax = plt.subplots(figsize=(11, 4.5))
    width = 0.8 / (len(algos) + 1)
    x = np.arange(len(labels))
    for i, algo in enumerate(algos):
        values = [
            100 * cells[(algo, t, s)]["success_rate"] if (algo, t, s) in cells else 0
            for t in (1, 2, 3)
            for s, _ in SETS
        ]
        ax.bar(x + i * width, values, width, label=ROW_NAMES[algo])
    ax.bar(
        x + len(algos) * width,
        PAPER["sac"],
        width,
        label="paper: SAC",
        color="lightgrey",
        hatch="//",
    )
    ax.set_xticks(x + width * len(algos) / 2, labels)
    ax.set_ylim(0, 100)
    ax.set_ylabel("success %")
    ax.legend(fontsize=7, ncol=4, loc="lower center")
    ax.set_title("Throwing success in simulation (100 throws per object, 5 objects per cell)")
    fig.tight_layout()
    fig.savefig(docs / "results_bars.png", dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, rows in curves.items():
        ax.plot(
            [int(r["throws"]) for r in rows],
            [100 * float(r["eval_success"]) for r in rows],
            label=name,
        )
    ax.axhline(90, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("training throws")
    ax.set_ylabel("success % (deterministic policy, 50 fixed seen-object throws)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=8)
    ax.set_title("Learning curves")
    fig.tight_layout()
    fig.savefig(docs / "learning_curves.png", dpi=110)
    plt.close(fig)


def write_markdown(cells: dict, curves: dict, episodes: int, docs: Path):
    """Write docs/results.md from the cells, the learning curves and the full-stack results."""
    lines = [
        "# Results",
        "",
        "Regenerate with `python -m throw_policy.results` (or `make results`); every number below "
        "comes",
        "from the JSON files in `results/` that this command writes (the full-stack section: from",
        "`results/stack/`, written by `ros2 run throw_bringup evaluate`, i.e. `make "
        "results-stack`).",
        "",
        f"Protocol: {episodes} throws per object, five seen objects (S-S) or five unseen objects "
        "(U-S) per",
        "cell, the same seeds for every row; success = the object comes to rest inside the "
        "cylinder fitted in",
        "the basket. Models were trained on seen objects only (the object-aware SAC also on the "
        "2000-object",
        "procedural pool, `config/procedural.yaml`, with the full stack's randomisation).",
        "",
        "## Table I — success % (ours, with the paper's numbers beside)",
        "",
        "| method | T1 S-S | T1 U-S | T2 S-S | T2 U-S | T3 S-S | T3 U-S |",
        "|---|---|---|---|---|---|---|",
    ]
    for algo in ROWS:
        values = [
            100 * cells[(algo, t, s)]["success_rate"] if (algo, t, s) in cells else None
            for t in (1, 2, 3)
            for s, _ in SETS
        ]
        if all(v is None for v in values) and algo not in PAPER:
            continue  # no model shipped (sac_objects_distilled: results/distill/README.md)
        lines.append(f"| {ROW_NAMES[algo]} | " + " | ".join(_fmt(v) for v in values) + " |")
        if algo in PAPER:
            lines.append(
                f"| *paper: {ROW_NAMES[algo]}* | "
                + " | ".join(f"*{v}*" for v in PAPER[algo])
                + " |"
            )
    lines += ["", *procedural_section(cells)]
    lines += [
        "",
        "![success per cell](results_bars.png)",
        "",
        "## Failures",
        "",
        "| method | task | objects | " + " | ".join(FAILURES) + " | mean miss (cm) |",
        "|---|---|---|" + "---|" * (len(FAILURES) + 1),
    ]
    for (algo, task, objects), r in sorted(
        cells.items(), key=lambda kv: (ROWS.index(kv[0][0]), kv[0][1], kv[0][2])
    ):
        lines.append(
            f"| {algo} | {task} | {objects} | "
            + " | ".join(str(r["failures"][f]) for f in FAILURES)
            + f" | {100 * r['mean_miss_distance_m']:.1f} |"
        )
    lines += [
        "",
        "## Learning curves",
        "",
        "![learning curves](learning_curves.png)",
        "",
        "| model | throws trained | first eval >= 90% at | first eval >= 95% at | final eval |",
        "|---|---|---|---|---|",
    ]
    for name, rows in curves.items():
        if not rows:
            continue
        at90, at95 = first_reaching(rows, 0.9), first_reaching(rows, 0.95)
        lines.append(
            f"| {name} | {rows[-1]['throws']} | {'—' if at90 is None else at90} | "
            f"{'—' if at95 is None else at95} | {100 * float(rows[-1]['eval_success']):.0f}% |"
        )
    moving = moving_basket_section(workspace() / "results")
    if moving:
        lines += ["", *moving]
    lines += ["", *full_stack_section(workspace() / "results" / "stack" / "summary.json")]
    followups = full_stack_followups(workspace() / "results")
    if followups:
        lines += ["", *followups]
    lines += ["", *soak_section(workspace() / "results" / "soak", docs)]
    lines += ["", *goals_and_verdict(cells, curves)]
    (docs / "results.md").write_text("\n".join(lines) + "\n")


PAPER_REAL_ROBOT = {1: 90, 2: 85, 3: 80}  # the paper's U-R column, %
STACK_GOALS = {1: 92, 2: 90, 3: 88}  # issue 5's goals, %
STACK_FAILURES = (
    "tracking",
    "grasp",
    "release_timing",
    "parameters",
    "basket_turned",
    "refused",
    "no_outcome",
    "other",
)


def shown_moving_cell(path: Path, run: dict) -> bool:
    """Whether the moving-basket table shows results/{basket_wait,refine}/env_*.json ``run``:
    unrandomised, and of the newest rules (not a wait before the confined rule, not a variant of
    a rule's setting)."""
    if run.get("randomization") not in (None, "none") or "early_horizon_max" in path.name:
        return False
    return not (
        run.get("wait") and "confined" not in path.name and path.parent.name == "basket_wait"
    )


def moving_basket_section(results: Path) -> list[str]:
    """Task 2 in the env against how the basket moves, the wait and the decision's lead
    (results/basket_wait/env_*.json, results/refine/env_*.json: 100 throws each, unseen objects,
    no randomisation); the newest rules' rows only (the older ones are in their READMEs)."""
    rows: dict[tuple, dict] = {}
    for folder in ("basket_wait", "refine"):
        for path in sorted((results / folder).glob("env_*.json")):
            run = json.loads(path.read_text())
            if not shown_moving_cell(path, run):
                continue
            key = (run["basket_motion"], bool(run.get("wait")), run.get("algo"))
            rows.setdefault(key, {})[float(run.get("decision_lead", 0.0))] = run
    if not rows:
        return []
    leads = sorted({lead for by_lead in rows.values() for lead in by_lead})
    out = [
        "## Moving baskets (Task 2, env): success against the decision's lead",
        "",
        "Unseen objects, 100 throws per cell, the same seeds; the lead is the time from the "
        "decision to the kernel's start (the stack's: 1.15 s with one decision, 0.4 s with the "
        "executor's refining decision, `refine_lead`). "
        "`python -m throw_policy.evaluate --algo A --task 2 --objects unseen "
        "--episodes-per-object 20 --basket-motion M [--wait] --decision-lead L`; "
        "[results/refine](../results/refine/README.md).",
        "",
        "| basket | wait | policy | " + " | ".join(f"lead {lead:g} s" for lead in leads) + " |",
        "|---|---|---|" + "---|" * len(leads),
    ]
    for (motion, wait, algo), by_lead in sorted(rows.items()):
        cells = [
            f"{100 * by_lead[lead]['success_rate']:.0f}" if lead in by_lead else "—"
            for lead in leads
        ]
        out.append(
            f"| {motion} | {'yes' if wait else 'no'} | {algo} | " + " | ".join(cells) + " |"
        )
    return out


def full_stack_followups(results: Path) -> list[str]:
    """Further full-stack runs (results/stack_<name>/summary.json): what each step bought."""
    out = []
    for path in sorted(results.glob("stack_*/summary.json")):
        summary = json.loads(path.read_text())
        proto = summary["protocol"]
        if not out:
            out = [
                "### Further full-stack runs (same protocol, same seeds)",
                "",
                "Gripper latency calibration: the executor stamps the release by the latency it "
                "measured at the grasp instead of the trained 20 ms (README, executor_node). "
                "Release deviation: the fingers against the release the policy planned (kernel "
                "start + t_r + 20 ms). A moving basket's throws are judged when the object rests "
                "in it, relative to it, since session 21 (the `_judge` runs and later); before, "
                "at a 3 s timeout (results/refine/README.md, \"Session 21\").",
                "",
                "| run | policy | objects | hardware profile | real-time factor | latency "
                "calibration | basket (Task 2) | task | throws | success % | release deviation "
                "ms (median / p95) | misses |",
                "|---|---|---|---|---|---|---|---|---|---|---|---|",
            ]
        calibrated = "yes" if proto.get("latency_calibration") == [True] else "no"
        hardware = ", ".join(proto.get("hardware", ["sim"]))
        basket = ", ".join(proto.get("basket_motion", ["straight"]))
        if proto.get("basket_wait") == [True]:
            basket += " + wait"
        refine = [lead for lead in proto.get("refine_lead", []) if lead]
        if refine:  # the executor's refining decision (runs before it: none)
            basket += " + refine " + "/".join(f"{lead:g}" for lead in refine) + " s"
        if proto.get("swing_correction") == [True]:  # runs before it: none
            basket += " + swing correction"
        for task, row in sorted(summary["tasks"].items()):
            dev = row.get("release_deviation_ms")
            out.append(
                f"| {path.parent.name} | {proto['algo']} | {proto.get('objects', 'unseen')} | "
                f"{hardware} | "
                f"{proto.get('real_time_factor', '—')} | {calibrated} | {basket} | {task} | "
                f"{row['throws']} | {100 * row['success_rate']:.1f} | "
                + (f"{dev['median']:.1f} / {dev['p95']:.1f}" if dev else "—")
                + " | "
                + ", ".join(f"{k} {v}" for k, v in row["failures"].items())
                + " |"
            )
    return out


def _process_table(soak: dict) -> list[str]:
    out = ["| node | RSS MB | threads | file descriptors |", "|---|---|---|---|"]
    for name, f in soak.items():
        out.append(
            f"| {name} | {f['rss_kb']['first'] / 1024:.0f} / {f['rss_kb']['last'] / 1024:.0f} / "
            f"{f['rss_kb']['max'] / 1024:.0f} | {f['threads']['first']} / {f['threads']['last']} "
            f"/ {f['threads']['max']} | {f['fds']['first']} / {f['fds']['last']} / "
            f"{f['fds']['max']} |"
        )
    return out


def soak_section(soak_dir: Path, docs: Path) -> list[str]:
    """The soak (results/soak/: one start of the node suite, every throw in a row) with a plot of
    each node's memory over the throws."""
    summary_path, throws_path = soak_dir / "summary.json", soak_dir / "throws.jsonl"
    out = ["## Soak — consecutive throws in one start of the node suite", ""]
    if not summary_path.is_file():
        return out + [
            "Not run yet: `ros2 run throw_bringup evaluate --seed 7000 --out results/soak` (about "
            "50 min)."
        ]
    summary = json.loads(summary_path.read_text())
    records = [json.loads(line) for line in throws_path.read_text().splitlines() if line.strip()]
    starts = summary["node_suite_starts"]
    controller = summary.get("sim_controller", {})
    planned = 5 * summary["protocol"]["per_object"] * len(summary["tasks"])
    ended = (
        "No node process ended (the evaluation checks every node before every throw and stops "
        "when one has)."
        if starts == 1 and summary["throws"] >= planned
        else f"**Incomplete or interrupted**: {summary['throws']} of {planned} throws, {starts} "
        "starts."
    )
    out += [
        f"`results/soak/`: {summary['throws']} throws in {starts} "
        f"start{'s' if starts != 1 else ''} of the four nodes (longest run "
        f"{summary['soak_throws']} in a row), the full-stack protocol above with other seeds "
        f"(`--seed {summary['protocol'].get('seed', '?')}`) and the executor's gripper latency "
        "calibration "
        + (
            "on"
            if summary["protocol"].get("latency_calibration") == [True]
            else "off (it came later)"
        )
        + ", so it is also a second sample of that column: "
        + ", ".join(
            f"Task {t} {row['success']}/{row['throws']}"
            for t, row in sorted(summary["tasks"].items())
        )
        + f". {ended} sim_node's controller "
        f"(its `/diagnostics`): {controller.get('trajectories_played', 0)} trajectories played, "
        f"{controller.get('trajectories_refused', 0)} refused for the UR5e's limits, "
        f"{controller.get('gripper_commands_refused', 0)} gripper commands refused, over "
        f"{controller.get('throws_counted', 0)} throws.",
        "",
        "Per node, first / last / max sample (every 10th throw):",
        "",
        *_process_table(summary.get("soak", {})),
    ]
    samples = [(i, r["processes"]) for i, r in enumerate(records) if r.get("processes")]
    if len(samples) >= 2:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 4))
        for name in samples[0][1]:
            points = [(i, p[name]["rss_kb"] / 1024) for i, p in samples if p.get(name)]
            ax.plot([i + 1 for i, _ in points], [m for _, m in points], marker=".", label=name)
        for i in range(1, len(records)):  # policy_node loads that task's model here
            if records[i]["task"] != records[i - 1]["task"]:
                ax.axvline(i + 1, color="grey", lw=0.8, ls="--")
                ax.text(i + 2, 20, f"Task {records[i]['task']}", fontsize=8, color="grey")
        ax.set_xlabel("throw")
        ax.set_ylabel("resident memory, MB")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
        ax.set_title("Soak: node memory over consecutive throws")
        fig.tight_layout()
        fig.savefig(docs / "soak_memory.png", dpi=110)
        plt.close(fig)
        out += ["", "![node memory over the soak](soak_memory.png)"]
    return out


def _phase_table(tasks: dict) -> list[str]:
    """The cycle by phase (the executor's, sim s, thrown goals): one row a phase, median / p95 per
    task; no table when no task's records have the breakdown (runs before it)."""
    with_phases = {t: row["phases_s"] for t, row in sorted(tasks.items()) if row.get("phases_s")}
    if not with_phases:
        return []
    names: dict[str, None] = {}
    for phases in with_phases.values():
        names.update(dict.fromkeys(phases))
    out = [
        "",
        "Cycle by phase, s of sim time (median / p95 over the thrown goals; the phases tile the "
        "executor's goal from its acceptance to home, docs/speed.md says what bounds each):",
        "",
        "| phase | " + " | ".join(f"task {t}" for t in with_phases) + " |",
        "|---|" + "---|" * len(with_phases),
    ]
    for name in names:
        cells = []
        for phases in with_phases.values():
            q = phases.get(name)
            cells.append(f"{q['median']:.2f} / {q['p95']:.2f}" if q else "—")
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    totals = []
    for phases in with_phases.values():
        totals.append(f"{sum(q['median'] for q in phases.values()):.2f}")
    out.append("| sum of the medians | " + " | ".join(totals) + " |")
    return out


def full_stack_section(summary_path: Path) -> list[str]:
    """The paper's "real robot" (U-R) column, from the full-stack evaluation's summary."""
    out = ["## Full stack — the paper's real-robot (U-R) column", ""]
    if not summary_path.is_file():
        return out + ["Not run yet: `make results-stack` (about 80 min for 300 throws)."]
    summary = json.loads(summary_path.read_text())
    proto = summary["protocol"]
    out += [
        "Through the four nodes: perception from rendered RGB-D "
        f"({proto['image'][0]}x{proto['image'][1]}), the executor's own IK, grasp and release "
        f"timing, the {proto['algo'].upper()} policy trained on clean sim with seen objects. "
        f"{proto['objects'].capitalize()} objects, {proto['per_object']} throws per object per "
        f"task, domain randomisation `{proto['randomization']}` (config/randomization.yaml) that "
        "training never saw. A moving basket (Task 2) sets off as the arm aims and moves "
        "straight on. The executor's gripper latency calibration: "
        + (
            "on (the release stamped by the latency measured at the grasp)"
            if proto.get("latency_calibration") == [True]
            else "off"
        )
        + ".",
        "",
        "| task | throws | success % | paper real robot % | goal % | goal | "
        + " | ".join(STACK_FAILURES)
        + " |",
        "|---|---|---|---|---|---|" + "---|" * len(STACK_FAILURES),
    ]
    for task, row in sorted(summary["tasks"].items()):
        t = int(task)
        rate = 100 * row["success_rate"]
        complete = row["throws"] >= 5 * proto["per_object"]
        verdict = ("met" if rate >= STACK_GOALS[t] else "not met") if complete else "incomplete"
        out.append(
            f"| {t} | {row['throws']} | {rate:.1f} | {PAPER_REAL_ROBOT[t]} | {STACK_GOALS[t]} | "
            f"**{verdict}** | "
            + " | ".join(str(row["failures"].get(f, 0)) for f in STACK_FAILURES)
            + " |"
        )
    out += [
        "",
        "| task | per object (successes) | release error vs command + latency, ms (median / p95 / "
        "max) | release deviation vs the policy's plan, ms (median / p95) | decision latency, ms "
        "of sim time (median / p95) | cycle per throw, s of sim time (median) |",
        "|---|---|---|---|---|---|",
    ]
    for task, row in sorted(summary["tasks"].items()):
        rel, dec, cyc = row["release_error_ms"], row["decision_latency_ms"], row["cycle_sim_s"]
        dev = row.get("release_deviation_ms")
        out.append(
            f"| {task} | "
            + ", ".join(f"{o} {n}" for o, n in row["per_object"].items())
            + " | "
            + (f"{rel['median']:.1f} / {rel['p95']:.1f} / {rel['max']:.1f}" if rel else "—")
            + " | "
            + (f"{dev['median']:.1f} / {dev['p95']:.1f}" if dev else "—")
            + " | "
            + (f"{dec['median']:.0f} / {dec['p95']:.0f}" if dec else "—")
            + " | "
            + (f"{cyc['median']:.1f}" if cyc else "—")
            + " |"
        )
    out += _phase_table(summary["tasks"])
    if summary.get("soak"):
        starts = summary["node_suite_starts"]
        out += [
            "",
            "Soak: the longest run of throws in one start of the node suite was "
            f"{summary['soak_throws']} consecutive throws"
            + (
                f" ({starts} starts for the {summary['throws']} throws: the evaluation was "
                "stopped and resumed)"
                if starts > 1
                else ""
            )
            + ". Per node over that run, first / last / max sample (every 10th throw):",
            "",
            *_process_table(summary["soak"]),
        ]
    out += [
        "",
        "Failure classes: tracking = no fresh basket/object when asked; grasp = nothing picked; "
        "release_timing = a miss whose fingers opened more than "
        f"{1000 * proto['timing_tolerance_s']:.0f} ms from the time the policy planned for (the "
        "randomised gripper latency vs the 20 ms it was trained with); parameters = a miss "
        "released on time; basket_turned = a miss while the basket changed direction; refused = "
        "a check refused a move or the throw (a pick too near the obstacle, limits, the basket "
        "outside the envelope).",
    ]
    return out


def goals_and_verdict(cells: dict, curves: dict) -> list[str]:
    """The issue's goals, checked against the numbers above, and which learner is best."""
    out = ["## Goals", ""]
    sac = [cells.get(("sac", t, s)) for t in (1, 2, 3) for s, _ in SETS]
    if all(sac):
        low = min(r["success_rate"] for r in sac)
        worst = min(
            ((t, s) for t in (1, 2, 3) for s, _ in SETS),
            key=lambda k: cells[("sac",) + k]["success_rate"],
        )
        out.append(
            f"- SAC >= 95% on every S-S and U-S cell: **{'met' if low >= 0.95 else 'not met'}** "
            f"(lowest {100 * low:.1f}%, Task {worst[0]} {worst[1]} objects)."
        )
    else:
        out.append("- SAC >= 95% on every cell: not all SAC cells are evaluated yet.")
    rows = curves.get("sac_task3")
    if rows:
        first = first_reaching(rows, 0.9)
        out.append(
            "- SAC >= 90% on Task 3 within 10k throws: "
            f"**{'met' if first is not None and first <= 10000 else 'not met'}** (the learning "
            f"curve first reached 90% at {first} throws; the paper trained 50k)."
        )
    for algo in OBJECT_AWARE:
        name = ROW_NAMES[algo].split(" (")[0]
        if all((algo, t, s) in cells for t in (1, 2, 3) for s, _ in SETS):
            unseen = min(cells[(algo, t, "unseen")]["success_rate"] for t in (1, 2, 3))
            seen = min(cells[(algo, t, "seen")]["success_rate"] for t in (1, 2, 3))
            out.append(
                f"- {name} >= 97% on every unseen cell: "
                f"**{'met' if unseen >= 0.97 else 'not met'}** (lowest {100 * unseen:.1f}%); no "
                f"seen cell below 99%: **{'met' if seen >= 0.99 else 'not met'}** (lowest "
                f"{100 * seen:.1f}%)."
            )
        proc = [cells.get((algo, t, "procedural_test")) for t in (1, 2, 3)]
        if all(proc):
            low = min(r["success_rate"] for r in proc)
            out.append(
                f"- {name} >= 95% per task on the held-out procedural set: "
                f"**{'met' if low >= 0.95 else 'not met'}** (lowest {100 * low:.1f}%)."
            )
    out += ["", "## Which is best", ""]
    means = {}
    for algo in ROWS:
        own = [
            cells[(algo, t, s)]["success_rate"]
            for t in (1, 2, 3)
            for s, _ in SETS
            if (algo, t, s) in cells
        ]
        if own:
            means[algo] = (sum(own) / len(own), len(own))
    for algo, (mean, n) in sorted(means.items(), key=lambda kv: -kv[1][0]):
        out.append(f"- {ROW_NAMES[algo]}: mean {100 * mean:.1f}% over {n} cells")
    out += [
        "",
        "Means over different sets of cells are not strictly comparable; compare cell by cell "
        "above.",
        "Every learner ranks above the analytic controller, whose misses are what a ballistic "
        "model cannot",
        "know: how objects bounce and roll after they land. The learners' remaining misses on "
        "unseen objects",
        "are mostly `in_corner`: the 19-D state holds nothing about the object, so one throw "
        "must serve spheres,",
        "cans and soap alike. Giving the policy what the robot measures of the object (size, "
        "grasp width, mass)",
        "and training it on 2000 procedural objects did not change that: the object-aware SAC "
        "lands no more",
        "unseen or procedural objects than the 19-D one (spheres and slippery boxes still end in "
        "corners; what",
        "decides it, friction, restitution and rolling resistance, is not among the features). "
        "SAC is the",
        "strongest single learner; the residual learner needs the fewest",
        "failed throws to get there (it starts at the analytic controller's level), which matters "
        "more on a",
        "real robot than the last percent.",
    ]
    return out


def procedural_section(cells: dict) -> list[str]:
    """Success on the held-out procedural objects, per task and per shape class."""
    rows = [
        a for a in PROCEDURAL_ROWS if any((a, t, "procedural_test") in cells for t in (1, 2, 3))
    ]
    if not rows:
        return []
    out = [
        "## Objects outside the catalog (held-out procedural set)",
        "",
        f"200 generated objects (`config/objects_procedural_test.yaml`, never trained on), "
        f"{PROCEDURAL_EPISODES} throws each per task; `python -m throw_policy.evaluate --algo A "
        "--task T --objects procedural_test --episodes-per-object 10`.",
        "",
        "| method | T1 | T2 | T3 |",
        "|---|---|---|---|",
    ]
    for algo in rows:
        values = [
            100 * cells[(algo, t, "procedural_test")]["success_rate"]
            if (algo, t, "procedural_test") in cells
            else None
            for t in (1, 2, 3)
        ]
        out.append(f"| {ROW_NAMES[algo]} | " + " | ".join(_fmt(v) for v in values) + " |")
    classes = sorted(
        {c for k, r in cells.items() if k[2] == "procedural_test" for c in r.get("per_class", {})}
    )
    if classes:
        out += [
            "",
            "Per shape class, tasks 1 / 2 / 3 (%):",
            "",
            "| method | " + " | ".join(classes) + " |",
            "|---|" + "---|" * len(classes),
        ]
        for algo in rows:
            per = []
            for c in classes:
                rates = [
                    cells[(algo, t, "procedural_test")]["per_class"].get(c, {}).get("success_rate")
                    if (algo, t, "procedural_test") in cells
                    else None
                    for t in (1, 2, 3)
                ]
                per.append(" / ".join(_fmt(None if r is None else 100 * r) for r in rates))
            out.append(f"| {ROW_NAMES[algo]} | " + " | ".join(per) + " |")
    return out


def update_cards(cells: dict):
    """Record each trained model's evaluated success rates in its card.json."""
    for (algo, task, objects), result in cells.items():
        if algo == "analytic":
            continue
        card_path = default_model_dir(algo, task) / "card.json"
        if not card_path.is_file():
            continue
        card = json.loads(card_path.read_text())
        evaluation = card.setdefault("evaluation", {})
        label = dict(SETS).get(objects, objects)  # S-S, U-S or procedural_test
        key = f"task{task} {label}" if algo == "multitask" else label
        evaluation[key] = round(result["success_rate"], 4)
        if objects in dict(SETS):
            evaluation["episodes_per_object"] = result["episodes_per_object"]
        else:
            evaluation[f"{objects} episodes_per_object"] = result["episodes_per_object"]
        card_path.write_text(json.dumps(card, indent=2) + "\n")


def main(argv=None) -> int:
    """Command line: evaluate what is missing and regenerate docs/results.md."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--episodes-per-object", type=int, default=100)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument(
        "--only", help="comma-separated rows to re-evaluate; others come from the cache"
    )
    parser.add_argument("--force", action="store_true", help="re-evaluate every cell")
    parser.add_argument(
        "--tasks", help="comma-separated tasks that --force or --only re-evaluate (default: all)"
    )
    args = parser.parse_args(argv)
    only = set(args.only.split(",")) if args.only else None
    tasks = {int(t) for t in args.tasks.split(",")} if args.tasks else None
    cells = collect(args.episodes_per_object, args.processes, only, args.force, tasks=tasks)
    curves = _learning_curves()
    docs = workspace() / "docs"
    docs.mkdir(exist_ok=True)
    plot(cells, curves, docs)
    write_markdown(cells, curves, args.episodes_per_object, docs)
    update_cards(cells)
    print(f"wrote {docs / 'results.md'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
