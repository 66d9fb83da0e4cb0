"""The full-stack evaluation -- the paper's "real robot" (U-R) column: unseen objects, 20 throws
per object per task, through the four nodes (perception from rendered RGB-D, the executor's own
IK and timing), with domain randomisation the policies never saw in training (sim_node parameter
randomization, config/randomization.yaml: full_stack).

    ros2 run throw_bringup evaluate [--tasks 1 2 3] [--per-object 20] [--algo sac]
                                    [--objects unseen]
                                    [--basket-motion straight|back_and_forth|hand]
                                    [--out results/stack]

--objects: seen, unseen, all, procedural_test, names, or a path to an objects file (the schema
of config/objects.yaml; absolute, or relative to the current folder or the workspace), e.g. the
paper's real-robot objects: --objects config/objects_ur.yaml. sim_node draws the episodes from it
(its object_set); perception labels against config/objects.yaml only, so a file's new objects
are "unknown" to it, as new objects are to a robot. A bad file is refused before anything starts
(exit code 2), naming the file, the key and the reason.

``--basket-motion`` (throw_core.basket_motion): straight (the default) starts the straight basket
on a trigger when the executor starts aiming, as in training (sim_node basket_motion on_trigger);
back_and_forth and hand move from the episode's start (sim_node basket_motion of that name).

The options' defaults, the commander's waits and the other settings of the records:
config/evaluation.yaml (``evaluate``, ``commander``).

Every throw is one JSON line in <out>/throws.jsonl, written when it ends; a run that is stopped
resumes where it was (same seeds). Each line has the outcome (sim ground truth, read here only),
the failure class, the decision latency, the release timing, sim_node's counts of commands it
played and refused (its /diagnostics) and the node processes' memory, threads and file
descriptors (the soak figures); a thrown Task 2 record with the straight basket also has
"basket_truth", where the basket truly was at the decision, the kernel's start and the
landing (``basket_truth``: from the outcome's basket and the episode's truth; what the
decision's world model is judged against, e.g. results/task2_gap/replay.py). <out>/summary.json
is rewritten after every throw; `python -m throw_policy.results` puts it on docs/results.md.

Failure classes (the paper's failure analysis). A throw that was not thrown is classed by its
result's reason code (ThrowObject.Result.reason; throw_core.reasons.FAILURE_CLASS maps each code
to one of tracking, grasp, refused, cancelled, other), never by its message; records written
before the codes existed have no "reason" and keep their old class (classify_legacy_by_message):
  tracking        perception did not give a fresh basket/object when asked (stale, not seen)
  grasp           nothing picked (fingers closed on nothing, no graspable object)
  release_timing  thrown, missed, and the fingers opened more than --timing-tolerance from the
                  time the policy planned for (the trained gripper latency)
  parameters      thrown, missed, released on time: the throw parameters were wrong for this
                  object/scene (incl. obstacle hits)
  refused         the policy or the executor refused a move or the throw (a pick too near the
                  obstacle, limits, the basket outside the envelope)
  no_outcome      thrown but the sim reported no outcome in time
  cancelled       the goal was cancelled or ended by a protective stop
  other           any other cause (no joint states, a service gone, a move that did not arrive,
                  a goal rejected)
  basket_turned   a miss (or refusal) while the moving basket turned back at the end of its path
                  (back_and_forth), or turned, stopped or changed speed (hand), between the
                  decision and the landing: the constant-velocity prediction of the tracker and
                  the policy cannot foresee it (the training env's straight basket never turns)
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import statistics
import sys
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.executors import SingleThreadedExecutor

from throw_core import reasons
from throw_core.basket_motion import MOTIONS, HandMotion
from throw_core.config import ConfigError, load_config, object_set_argument, select_objects
from throw_core.parameters import node_defaults
from throw_core.ros_time import to_seconds
from throw_executor.executor_node import SPECS as EXECUTOR_SPECS
from throw_sim.world import basket_travel

from .bringup import Stack
from .commander import Attempt, ThrowCommander, load_section

# config/evaluation.yaml ``evaluate``: name -> type
SETTINGS = {
    "tasks": list,
    "per_object": int,
    "objects": str,
    "algo": str,
    "randomization": str,
    "image_width": int,
    "image_height": int,
    "rtf": float,
    "seed": int,
    "timing_tolerance": float,
    "refusal_window": float,
    "basket_turn_step": float,
    "process_figures_every": int,
}


def load_settings(directory: str | os.PathLike | None = None) -> dict:
    """config/evaluation.yaml ``evaluate`` (every key of SETTINGS, nothing else)."""
    return load_section("evaluate", SETTINGS, directory)


def basket_turned(
    basket: dict, start: float, end: float, step: float, cfg: dict | None = None
) -> bool:
    """Ground truth: did the basket's motion change direction between sim times start and end
    (looked at every ``step`` s)? A hand basket: did it change its velocity at all (a turn, a
    stop, a start or a change of speed; its motion drawn again from the episode's seed with
    ``cfg``, default the loaded configuration)?"""
    if basket.get("hand_seed") is not None:
        motion = HandMotion.from_config(
            basket["xy"], basket["velocity"], basket["hand_seed"], cfg or load_config()
        )
        return motion.manoeuvring(start - basket["start_time"], end - basket["start_time"])
    speed = float(sum(v * v for v in basket["velocity"]) ** 0.5)
    if speed == 0.0 or basket["half_length"] is None:
        return False
    t0, t1 = start - basket["start_time"], end - basket["start_time"]
    steps = max(2, int((t1 - t0) / step))
    signs = {
        basket_travel(speed, basket["half_length"], t0 + (t1 - t0) * i / steps)[1]
        for i in range(steps + 1)
    }
    return len(signs) > 1


def straight_basket_at(basket: dict, goal_at: list, stamp: float, t: float) -> list[float]:
    """Ground truth: where a straight basket (no back-and-forth path, no hand) was at sim time
    ``t``, from where the sim's outcome saw it (``goal_at``, x y, at ``stamp``) and its truth
    (``basket``: "xy" where it stood before it set off, "velocity"): carried back at its
    velocity, and standing at "xy" before it set off (the on-trigger basket waits there)."""
    v = [float(c) for c in basket["velocity"][:2]]
    p = [float(goal_at[i]) - v[i] * (stamp - t) for i in range(2)]
    w = [float(c) for c in basket["xy"][:2]]
    if (p[0] - w[0]) * v[0] + (p[1] - w[1]) * v[1] < 0.0:  # before it set off
        return w
    return p


def basket_truth(basket: dict, outcome, kernel_start: float, decided: float) -> dict | None:
    """Ground truth of a straight moving basket for the record (evaluation only): where it was
    at the decision, at the kernel's start and at the landing (outcome release + flight), and
    its velocity. None for a basket at rest, a turning one or an outcome without a stamp."""
    if (
        not any(basket.get("velocity") or [])
        or basket.get("half_length") is not None
        or basket.get("hand_seed") is not None
        or getattr(outcome, "goal_position", None) is None
        or getattr(outcome, "header", None) is None
    ):
        return None
    stamp = to_seconds(outcome.header.stamp)
    goal = [outcome.goal_position.x, outcome.goal_position.y]
    landing = outcome.release_time + max(0.0, outcome.flight_time)
    return {
        "velocity": [float(c) for c in basket["velocity"][:2]],
        "at_decision": straight_basket_at(basket, goal, stamp, decided),
        "at_kernel_start": straight_basket_at(basket, goal, stamp, kernel_start),
        "at_landing": straight_basket_at(basket, goal, stamp, landing),
        "landing_time": landing,
        "kernel_start": kernel_start,
    }


def classify(record: dict, tolerance: float) -> str:
    """The failure class of a record (or "success"). The status the commander decided (success,
    no_outcome, not_seen, missed) and the result's reason code decide it, never the message;
    a record without "reason" was written before the codes: classify_legacy_by_message."""
    if "reason" not in record:
        return classify_legacy_by_message(record, tolerance)
    status, reason = record["status"], reasons.check(record["reason"])
    if status == "success":
        return "success"
    if status == "no_outcome":
        return "no_outcome"
    if record.get("basket_turned") and (
        status == "missed" or (status == "not_thrown" and reason == "outside_envelope")
    ):
        return "basket_turned"
    if status == "not_seen":
        return "tracking"
    if status == "not_thrown":
        # "": a goal rejected, or a result without a code
        return reasons.FAILURE_CLASS.get(reason, "other")
    return _thrown_class(record, tolerance)


def _thrown_class(record: dict, tolerance: float) -> str:
    """A miss: released off the planned time (release_timing), else the parameters."""
    deviation = record.get("release_deviation")
    if deviation is not None and abs(deviation) > tolerance:
        return "release_timing"
    return "parameters"


# --- records from before the reason codes (no "reason" field) ---------------------------------
# Their class can only come from the message's words, as it did when they were written; kept so
# that the shipped results (results/*/throws.jsonl) and their page do not change. New records
# never take this path.
LEGACY_TRACKING_SIGNS = ("stale", "not seen", "not_tracked", "old (limit", "perception did not")
LEGACY_GRASP_SIGNS = ("closed on nothing", "no graspable", "cannot be picked", "grasp")
LEGACY_REFUSAL_SIGNS = ("outside_envelope", "refused", "limits", "too_fast")


def classify_legacy_by_message(record: dict, tolerance: float) -> str:
    """The class of a record written before the reason codes, by its message's words."""
    if record["status"] == "success":
        return "success"
    if record["status"] == "no_outcome":
        return "no_outcome"
    if (
        record.get("basket_turned")
        and record["status"] in ("missed", "not_thrown")
        and ("outside_envelope" in record.get("message", "") or record["status"] == "missed")
    ):
        return "basket_turned"
    message = record.get("message", "")
    if record["status"] == "not_seen" or any(s in message for s in LEGACY_TRACKING_SIGNS):
        return "tracking"
    if record["status"] == "not_thrown":
        if "refused (" in message or "policy refused" in message:
            # a planned move or throw refused by a check (obstacle, limits, envelope)
            return "refused"
        if any(s in message for s in LEGACY_GRASP_SIGNS):
            return "grasp"
        return "refused" if any(s in message for s in LEGACY_REFUSAL_SIGNS) else "other"
    return _thrown_class(record, tolerance)


# --- end of the legacy path ------------------------------------------------------------------


def describe(
    attempt: Attempt,
    truth: dict,
    trained_latency: float,
    lead_time: float,
    refusal_window: float,
    turn_step: float,
    cfg: dict | None = None,
) -> dict:
    """The record of one attempt: status, reason code, message, parameters, timing (the sim's
    outcome against the commanded release), and whether the basket turned back while the throw
    was on its way (looked at every ``turn_step`` s)."""
    draws = truth.get("randomization", {})
    record = {
        "randomization": draws,
        "status": attempt.status,
        "reason": attempt.reason,
        "message": attempt.message,
    }
    if attempt.status == "not_seen":
        return record
    result = attempt.result
    # the window the policy predicted over: from the decision (or the refusals, late in the goal:
    # refusal_window before its end) to the landing (or the goal's end)
    decided, window_end = attempt.done_time - refusal_window, attempt.done_time
    if result is not None and result.decision_latency > 0:
        record["decision_latency"] = result.decision_latency
    names = list(getattr(result, "phase_names", None) or [])
    if names:  # the executor's cycle by phase (sim s; results before it had none)
        record["phases"] = dict(zip(names, (float(v) for v in result.phase_seconds)))
    if result is not None and result.success:
        commanded = to_seconds(result.release_commanded)
        planned = to_seconds(result.release_planned)  # kernel start + t_r + the trained latency
        decided = planned - trained_latency - result.t_r - lead_time
        record.update(
            params=[result.j_i, result.j_f, result.tau, result.t_r, result.pan],
            cycle_sim=attempt.done_time - attempt.goal_time,
        )
        if attempt.aiming_time is not None:  # the basket's trigger -> the kernel's start
            record["aiming_to_kernel"] = decided + lead_time - attempt.aiming_time
        if result.release_send_delay > 0.0:  # ur: how late the open goal went out (wall s)
            record["release_send_delay"] = result.release_send_delay
        measured = result.gripper_latency_measured
        latency = draws.get("open_latency", trained_latency)
        if measured >= 0.0:  # the executor's measurement at the grasp vs the sim's draw
            record.update(
                gripper_latency_measured=measured, gripper_latency_error=measured - latency
            )
        outcome = attempt.outcome
        if outcome is not None:
            window_end = outcome.release_time + max(0.0, outcome.flight_time)  # the landing
            record["category"] = outcome.category
            # the sim's own timing: fingers vs commanded time + this episode's latency
            record["release_error"] = outcome.release_time - commanded - latency
            # what the policy met: fingers vs the time it planned for
            record["release_deviation"] = outcome.release_time - planned
            if truth.get("basket"):
                # the basket's ground truth at the decision, the kernel's start and the landing
                # (evaluation only: what the decision's world model is judged against)
                where = basket_truth(
                    truth["basket"], outcome, planned - trained_latency - result.t_r, decided
                )
                if where is not None:
                    record["basket_truth"] = where
    if truth.get("basket"):
        record["basket_turned"] = basket_turned(
            truth["basket"], decided, window_end, turn_step, cfg
        )
    return record


def process_figures(stack: Stack) -> dict:
    """RSS (kB), threads and open file descriptors of each node process (Linux /proc)."""
    out = {}
    for name, proc in stack.processes:
        try:
            status = Path(f"/proc/{proc.pid}/status").read_text().splitlines()
            fields = dict(line.split(":", 1) for line in status if ":" in line)
            out[name] = {
                "rss_kb": int(fields["VmRSS"].split()[0]),
                "threads": int(fields["Threads"]),
                "fds": len(os.listdir(f"/proc/{proc.pid}/fd")),
            }
        except (OSError, KeyError, ValueError):
            out[name] = None
    return out


def summarise(records: list[dict], args) -> dict:
    """Figures per task. Classes are derived again from each record's fields (a record's own
    "class" is the classification of the version that wrote it)."""
    records = [dict(r, **{"class": classify(r, args.timing_tolerance)}) for r in records]
    by_task = {}
    for task in sorted({r["task"] for r in records}):
        rows = [r for r in records if r["task"] == task]
        classes = collections.Counter(r["class"] for r in rows)
        thrown = [r for r in rows if r["status"] in ("success", "missed")]
        deviations = [
            abs(r["release_error"]) for r in thrown if r.get("release_error") is not None
        ]
        latencies = [r["decision_latency"] for r in rows if r.get("decision_latency") is not None]
        cycles = [r["cycle_sim"] for r in thrown if r.get("cycle_sim")]
        phases = phase_quantiles(thrown)
        by_task[str(task)] = {
            "throws": len(rows),
            "success": classes["success"],
            "success_rate": classes["success"] / len(rows) if rows else None,
            "failures": {k: v for k, v in sorted(classes.items()) if k != "success"},
            "per_object": {
                o: sum(r["class"] == "success" for r in rows if r["object"] == o)
                for o in sorted({r["object"] for r in rows})
            },
            "release_error_ms": _quantiles([1000 * d for d in deviations]),
            # the fingers against the release the policy planned for (what gripper latency costs
            # it)
            "release_deviation_ms": _quantiles(
                [
                    1000 * abs(r["release_deviation"])
                    for r in thrown
                    if r.get("release_deviation") is not None
                ]
            ),
            "gripper_latency_error_ms": _quantiles(
                [
                    1000 * abs(r["gripper_latency_error"])
                    for r in rows
                    if r.get("gripper_latency_error") is not None
                ]
            ),
            "decision_latency_ms": _quantiles([1000 * d for d in latencies]),
            "cycle_sim_s": _quantiles(cycles),
        }
        if phases:  # records written before the breakdown have none: no key
            by_task[str(task)]["phases_s"] = phases
    # Soak figures over the longest run of throws in one start of the node suite.
    runs = collections.Counter(r.get("stack_run") for r in records)
    longest = max(runs, key=runs.get) if runs else None
    # sim_node's controller counts since its start: the last record of each start holds that
    # start's total
    last_counts = {}
    for r in records:
        if r.get("sim_counts"):
            last_counts[r.get("stack_run")] = r["sim_counts"]
    controller = {
        k: sum(c.get(k, 0) for c in last_counts.values())
        for k in ("trajectories_played", "trajectories_refused", "gripper_commands_refused")
    }
    controller["throws_counted"] = sum(runs[run] for run in last_counts)
    figures = [
        r["processes"] for r in records if r.get("processes") and r.get("stack_run") == longest
    ]
    soak = {}
    if figures:
        for name in figures[0]:
            series = [f[name] for f in figures if f.get(name)]
            if series:
                soak[name] = {
                    k: {
                        "first": series[0][k],
                        "last": series[-1][k],
                        "max": max(s[k] for s in series),
                    }
                    for k in ("rss_kb", "threads", "fds")
                }
    protocol = {
        "objects": args.objects,
        "per_object": args.per_object,
        "algo": args.algo,
        "randomization": args.randomization,
        "image": [args.image_width, args.image_height],
        "real_time_factor": args.rtf,
        "timing_tolerance_s": args.timing_tolerance,
        "seed": args.seed,
        # per record: runs before the executor measured its gripper had none
        "latency_calibration": sorted({r.get("latency_calibration", False) for r in records}),
    }
    if any("hardware" in r for r in records):  # runs before the ur profile existed: all sim
        protocol["hardware"] = sorted({r.get("hardware", "sim") for r in records})
    if any("basket_motion" in r for r in records):  # runs before the option: all straight
        protocol["basket_motion"] = sorted({r.get("basket_motion", "straight") for r in records})
    for key in (
        "basket_filter",
        "predictable_sigma_max",
        "basket_wait",
        "refine_lead",
        "swing_correction",
    ):
        if any(key in r for r in records):
            protocol[key] = sorted({r.get(key) for r in records}, key=str)
    return {
        "protocol": protocol,
        "tasks": by_task,
        "throws": len(records),
        "soak": soak,
        "soak_throws": runs[longest] if runs else 0,
        "node_suite_starts": len(runs),
        "sim_controller": controller,
    }


def phase_quantiles(records: list[dict]) -> dict:
    """The quantiles of each phase of the cycle (sim s) over the records that have the breakdown,
    the phases in the executor's order (first seen first); {} when none has it."""
    names: dict[str, None] = {}
    for r in records:
        names.update(dict.fromkeys(r.get("phases") or {}))
    return {
        name: _quantiles([r["phases"][name] for r in records if name in (r.get("phases") or {})])
        for name in names
    }


def _quantiles(values):
    if not values:
        return None
    values = sorted(values)
    return {
        "median": statistics.median(values),
        "p95": values[min(len(values) - 1, int(0.95 * len(values)))],
        "max": values[-1],
        "n": len(values),
    }


def parse_args(argv=None, settings: dict | None = None):
    """The command line, checked. Besides the options: ``object_set``, what the nodes and the
    episode requests get for ``--objects`` (a file as its absolute path: sim_node and this
    process may not share a current folder), and ``object_names``, the objects it holds, in
    order. A bad ``--objects`` (no such file, a key the schema refuses, an unknown name) is a
    usage error: the message names the file, the key and the reason; exit code 2."""
    settings = load_settings() if settings is None else settings
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--tasks", type=int, nargs="+", default=settings["tasks"], choices=(1, 2, 3)
    )
    parser.add_argument(
        "--per-object", type=int, default=settings["per_object"], help="throws per object per task"
    )
    parser.add_argument(
        "--objects",
        default=settings["objects"],
        help="seen, unseen, all, procedural_test, names, or an objects file "
        "(e.g. config/objects_ur.yaml: the paper's real-robot objects)",
    )
    parser.add_argument("--algo", default=settings["algo"])
    parser.add_argument(
        "--randomization",
        default=settings["randomization"],
        help="profile of config/randomization.yaml",
    )
    parser.add_argument(
        "--image-width",
        type=int,
        default=settings["image_width"],
        help="the Xtion's QVGA mode (see README)",
    )
    parser.add_argument("--image-height", type=int, default=settings["image_height"])
    parser.add_argument(
        "--rtf", type=float, default=settings["rtf"], help="requested real-time factor of the sim"
    )
    parser.add_argument(
        "--timing-tolerance",
        type=float,
        default=settings["timing_tolerance"],
        help="s: a miss released further than this from the planned time is a timing failure",
    )
    parser.add_argument(
        "--basket-motion",
        choices=MOTIONS,
        default="straight",
        help="how the Task 2 basket moves (config/basket_motion.yaml): straight starts on a "
        "trigger as in training; back_and_forth and hand move from the episode's start",
    )
    parser.add_argument(
        "--basket-filter",
        choices=("cv", "imm"),
        help="perception_node basket_filter: the basket's tracker (default perception.yaml's)",
    )
    parser.add_argument(
        "--predictable-sigma-max",
        type=float,
        help="policy_node predictable_sigma_max: refuse (and wait for) a basket this uncertain "
        "at the landing, m (default policy_node.yaml's: off)",
    )
    parser.add_argument(
        "--basket-wait",
        action="store_true",
        help="policy_node basket_wait: wait, bounded, for a predictable moment to throw at a "
        "moving basket, and aim one seen going to and fro along its path "
        "(config/basket_wait.yaml)",
    )
    parser.add_argument(
        "--out", help="results folder (default results/stack, results/stack_<motion> for others)"
    )
    parser.add_argument("--seed", type=int, default=settings["seed"])
    parser.add_argument(
        "--only-seeds",
        type=int,
        nargs="+",
        help="throw only the plan's throws of these seeds (a paired subset of a run: the seeds "
        "of --seed, --tasks and --per-object, e.g. the throws another run lost)",
    )
    parser.add_argument(
        "--held-object-log",
        action="store_true",
        help="evaluation only: sim_node appends the held object's ground truth of each throw "
        "(its pose in the TCP frame from the grasp to the release, the release velocities) "
        "to <out>/held_object.jsonl",
    )
    parser.add_argument(
        "--hardware",
        choices=("sim", "ur"),
        # the executor's own default (config/executor_node.yaml), so the evaluation runs what a
        # user's bringup runs
        default=node_defaults("executor_node", EXECUTOR_SPECS)["hardware"],
        help="the executor's hardware profile: ur (the UR driver's and the gripper controller's "
        "actions only, the release timed by the executor) or sim (stamped gripper command); "
        "default: config/executor_node.yaml's",
    )
    parser.add_argument(
        "--refine-lead",
        type=float,
        default=node_defaults("executor_node", EXECUTOR_SPECS)["refine_lead"],
        help="s: the executor's refining decision for a moving basket (refine_lead; 0: one "
        "decision with the whole lead); default: config/executor_node.yaml's",
    )
    parser.add_argument(
        "--swing-correction",
        action=argparse.BooleanOptionalAction,
        default=node_defaults("executor_node", EXECUTOR_SPECS)["swing_correction"],
        help="the executor's swing correction at a moving basket (swing_correction); default: "
        "config/executor_node.yaml's",
    )
    parser.add_argument(
        "--no-latency-calibration",
        action="store_true",
        help="the executor stamps the release by the trained gripper latency, not the measured "
        "one",
    )
    args = parser.parse_args(argv)
    if args.per_object < 1:
        parser.error("--per-object must be at least 1")
    catalog = load_config()["objects"]
    try:
        args.object_set = object_set_argument(args.objects)
        args.object_names = sorted(select_objects(catalog, args.object_set))
    except ConfigError as exc:
        parser.error(f"--objects {args.objects}: {exc}")
    if args.out is None:
        suffix = "" if args.basket_motion == "straight" else f"_{args.basket_motion}"
        args.out = f"results/stack{suffix}"
    return args


def stack_overrides(args, first_task: int) -> dict[str, list[str]]:
    """The nodes' parameters for this evaluation (over their config/<node>.yaml)."""
    return {
        "sim_node": [
            f"randomization:={args.randomization}",
            f"real_time_factor:={args.rtf}",
            f"image_width:={args.image_width}",
            f"image_height:={args.image_height}",
            f"object_set:={args.object_set}",
            # the straight basket waits for the trigger (it sets off as in training)
            "basket_motion:="
            + ("on_trigger" if args.basket_motion == "straight" else args.basket_motion),
        ]
        + (
            [f"held_object_log:={Path(args.out).resolve() / 'held_object.jsonl'}"]
            if getattr(args, "held_object_log", False)
            else []
        ),
        "policy_node": [f"algo:={args.algo}", f"task:={first_task}"]
        + (
            []
            if getattr(args, "predictable_sigma_max", None) is None
            else [f"predictable_sigma_max:={args.predictable_sigma_max}"]
        )
        + (["basket_wait:=true"] if getattr(args, "basket_wait", False) else []),
        **(
            {"perception_node": [f"basket_filter:={args.basket_filter}"]}
            if getattr(args, "basket_filter", None)
            else {}
        ),
        "executor_node": [
            f"gripper_latency_calibration:={str(not args.no_latency_calibration).lower()}",
            f"hardware:={args.hardware}",
            f"refine_lead:={float(args.refine_lead)}",
            f"swing_correction:={str(bool(args.swing_correction)).lower()}",
        ],
    }


def throw_plan(args) -> list[tuple[int, str, int]]:
    """The evaluation's throws, in order, as (task, object, seed): --per-object throws of each
    object for each task; the seeds are fixed by the position, so that runs pair throw by throw."""
    plan = [
        (task, name, args.seed + 1000 * task + 100 * k + i)
        for task in args.tasks
        for k, name in enumerate(args.object_names)
        for i in range(args.per_object)
    ]
    only = getattr(args, "only_seeds", None)
    return plan if not only else [p for p in plan if p[2] in set(only)]


class Suite:
    """The node suite of a run -- bringup.Stack with stack_overrides(args), on this environment's
    ROS_DOMAIN_ID -- with this process's node, its ThrowCommander and sim_node's controller
    counts (its /diagnostics). A context manager: on leaving, the node and the suite are stopped.
    ``throw`` makes one throw's record. Used by evaluate and bench_throughput."""

    def __init__(self, args, log_dir, first_task: int, name: str = "throw_evaluate"):
        self.args, self.name = args, name
        self.settings = load_settings()  # the defaults: config/evaluation.yaml evaluate
        self.cfg = load_config()
        self.trained_latency = float(self.cfg["throw"]["gripper"]["open_latency"])
        self.lead_time = float(self.cfg["throw"]["stack"]["wind_up_time"])
        domain = int(os.environ.get("ROS_DOMAIN_ID", "42"))
        self.stack = Stack(stack_overrides(args, first_task), log_dir=log_dir, domain_id=domain)
        self.sim_counts: dict[str, int] = {}
        self.task_loaded: int | None = None
        self.node = self.executor = self.commander = None

    def __enter__(self) -> Suite:
        rclpy.init()
        self.node = rclpy.create_node(self.name)
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, 10)
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        try:
            self.stack.start()
            self.commander = ThrowCommander(self.node, self.executor)
            self.commander.trigger_basket = self.args.basket_motion == "straight"
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def __exit__(self, *exc) -> None:
        self.node.destroy_node()
        rclpy.try_shutdown()
        self.stack.stop()

    def _on_diagnostics(self, msg) -> None:
        for status in msg.status:
            if status.name == "sim_node: controller":
                self.sim_counts.clear()
                self.sim_counts.update((kv.key, int(kv.value)) for kv in status.values)

    def ready(self) -> bool:
        """Whether the suite's servers came up (the commander's servers_timeout)."""
        return self.commander.wait_for_servers()

    def throw(self, task: int, name: str, seed: int, run: int) -> tuple[dict, Attempt]:
        """One throw of ``name`` in a Task ``task`` episode of ``seed`` (the policy for the task
        loaded first): its record (without the processes' figures) and the commander's
        attempt."""
        args = self.args
        self.stack.check()
        if task != self.task_loaded:
            refused = self.commander.set_parameters(
                "policy_node", {"algo": args.algo, "task": task}
            )
            if refused:
                raise RuntimeError(
                    f"policy_node did not load {args.algo} for task {task}: {refused}"
                )
            self.task_loaded = task
        wall = time.monotonic()
        record = {
            "task": task,
            "object": name,
            "seed": seed,
            "stack_run": run,
            "latency_calibration": not args.no_latency_calibration,
            "hardware": args.hardware,
            "basket_motion": args.basket_motion,
            "refine_lead": float(args.refine_lead),  # the executor's, for a moving basket
            "swing_correction": bool(args.swing_correction),
        }
        if getattr(args, "basket_filter", None):
            record["basket_filter"] = args.basket_filter
        if getattr(args, "predictable_sigma_max", None) is not None:
            record["predictable_sigma_max"] = args.predictable_sigma_max
        if getattr(args, "basket_wait", False):
            record["basket_wait"] = True
        attempt = self.commander.attempt(task, args.object_set, seed, object_name=name)
        if attempt.status == "no_episode":
            raise RuntimeError(f"episode refused: {attempt.message}")
        truth = json.loads(attempt.episode.truth or "{}")
        record.update(
            describe(
                attempt,
                truth,
                self.trained_latency,
                self.lead_time,
                self.settings["refusal_window"],
                self.settings["basket_turn_step"],
                self.cfg,
            )
        )
        record["class"] = classify(record, args.timing_tolerance)
        record["wall_s"] = time.monotonic() - wall
        record["sim_counts"] = dict(self.sim_counts)
        return record, attempt


def main(argv=None) -> int:
    """Command line: run (or resume) the full-stack evaluation; write its records and summary."""
    settings = load_settings()  # the defaults: config/evaluation.yaml evaluate
    args = parse_args(argv, settings)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    throws_file = out / "throws.jsonl"
    records = (
        [json.loads(line) for line in throws_file.read_text().splitlines() if line.strip()]
        if throws_file.is_file()
        else []
    )
    # a record without basket_motion was written before the option: the straight basket
    others = {r.get("basket_motion", "straight") for r in records} - {args.basket_motion}
    if others:
        print(
            f"evaluate: error: {throws_file} holds throws with the basket "
            f"{', '.join(sorted(others))}: give --basket-motion {args.basket_motion} "
            "another --out",
            file=sys.stderr,
        )
        return 2
    done = {(r["task"], r["object"], r["seed"]) for r in records}
    plan = throw_plan(args)
    todo = [p for p in plan if p not in done]
    print(
        f"full-stack evaluation: {len(plan)} throws ({len(plan) - len(todo)} done before), "
        f"objects {', '.join(args.object_names)}; log in {throws_file}",
        flush=True,
    )
    if not todo:
        (out / "summary.json").write_text(json.dumps(summarise(records, args), indent=1) + "\n")
        return 0

    started = time.monotonic()
    run = 1 + max((r.get("stack_run", 0) for r in records), default=0)
    try:
        with Suite(args, out / "logs", todo[0][0]) as suite:
            if not suite.ready():
                print(
                    f"evaluate: the node suite did not come up; see {out / 'logs'}",
                    file=sys.stderr,
                )
                return 1
            for n, (task, name, seed) in enumerate(todo):
                record, _ = suite.throw(task, name, seed, run)
                if n % settings["process_figures_every"] == 0 or n == len(todo) - 1:
                    record["processes"] = process_figures(suite.stack)
                records.append(record)
                with throws_file.open("a") as f:
                    f.write(json.dumps(record) + "\n")
                (out / "summary.json").write_text(
                    json.dumps(summarise(records, args), indent=1) + "\n"
                )
                rate = sum(r["class"] == "success" for r in records if r["task"] == task) / max(
                    1, sum(r["task"] == task for r in records)
                )
                eta = (time.monotonic() - started) / (n + 1) * (len(todo) - n - 1)
                print(
                    f"[{len(plan) - len(todo) + n + 1}/{len(plan)}] task {task} {name:<12} "
                    f"{record['class']:<14} task {task} so far {100 * rate:5.1f}%  "
                    f"({record['wall_s']:.0f} s, eta {eta / 60:.0f} min)",
                    flush=True,
                )
    except KeyboardInterrupt:
        print("evaluate: stopped; run again to resume", file=sys.stderr)
        return 130
    summary = summarise(records, args)
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    for task, row in summary["tasks"].items():
        print(
            f"Task {task}: {row['success']}/{row['throws']} = {100 * row['success_rate']:.1f}%  "
            f"failures {row['failures']}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
