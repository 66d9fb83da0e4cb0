"""Re-run the moving-basket env cells the results page shows, on the current code (session 21:
the judge takes "at rest" in a moving basket relative to it, scene.yaml ``settle``; session 22:
a confined basket turns back twice, basket_wait.yaml ``confined_turns``).

Each results/{basket_wait,refine}/env_*.json records how it was run (algo, basket motion, the
wait, the decision's lead, the seeds' episodes per object). This runs each again with the same
arguments, writes it in place and prints the old and the new share landed; the old ones are kept
beside it as ``<keep-as><name>.json`` (the figures the folders' READMEs quote; session 21's
``before_judge_``, session 22's ``before_turns_``). ``--motion``/``--wait-only`` pick the cells
a change can touch.

    python results/rerun_moving_env.py [--processes 2] [--keep-as before_judge_] \
        [--motion hand] [--wait-only]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import shutil
from pathlib import Path

from throw_policy.results import shown_moving_cell

HERE = Path(__file__).resolve().parent


def command(run: dict, out: Path) -> list[str]:
    """The evaluate arguments that made ``run``."""
    args = [
        "--algo", run["algo"], "--task", "2", "--objects", "unseen",
        "--episodes-per-object", str(run["episodes_per_object"]),
        "--basket-motion", run["basket_motion"],
        "--decision-lead", str(run.get("decision_lead", 0.0)), "--json", str(out),
    ]  # fmt: skip
    if run.get("wait"):
        args.append("--wait")
    return args


def rerun(job: tuple[Path, str]) -> tuple[str, float, float]:
    """Evaluate one cell again, the old one kept with the prefix; (name, before, after)."""
    from throw_policy import evaluate

    path, keep_as = job
    before = json.loads(path.read_text())
    kept = path.with_name(keep_as + path.name)
    if not kept.exists():
        shutil.copy(path, kept)
    old = json.loads(kept.read_text())
    evaluate.main(command(before, path))
    after = json.loads(path.read_text())
    return str(path.relative_to(HERE)), old["success_rate"], after["success_rate"]


def main() -> int:
    """Run every shown cell, in ``--processes`` processes."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--keep-as", default="before_judge_", help="the old JSON's prefix")
    parser.add_argument("--motion", help="only the cells of this basket motion")
    parser.add_argument("--wait-only", action="store_true", help="only the cells with the wait")
    args = parser.parse_args()
    paths = []
    for folder in ("basket_wait", "refine"):
        for path in sorted((HERE / folder).glob("env_*.json")):
            run = json.loads(path.read_text())
            if not shown_moving_cell(path, run):
                continue
            if args.motion and run["basket_motion"] != args.motion:
                continue
            if args.wait_only and not run.get("wait"):
                continue
            paths.append((path, args.keep_as))
    with mp.get_context("spawn").Pool(args.processes) as pool:
        for name, old, new in pool.imap_unordered(rerun, paths):
            print(f"{name}: {100 * old:.0f} -> {100 * new:.0f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
