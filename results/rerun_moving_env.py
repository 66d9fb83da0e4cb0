"""Re-run the moving-basket env cells the results page shows, on the current code (session 21:
the judge takes "at rest" in a moving basket relative to it, scene.yaml ``settle``).

Each results/{basket_wait,refine}/env_*.json records how it was run (algo, basket motion, the
wait, the decision's lead, the seeds' episodes per object). This runs each again with the same
arguments, writes it in place and prints the old and the new share landed; the old ones are kept
beside it as ``before_judge_<name>.json`` (the figures the folders' READMEs quote).

    python results/rerun_moving_env.py [--processes 2]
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


def rerun(path: Path) -> tuple[str, float, float]:
    """Evaluate one cell again; (name, before, after)."""
    from throw_policy import evaluate

    before = json.loads(path.read_text())
    kept = path.with_name("before_judge_" + path.name)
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
    args = parser.parse_args()
    paths = []
    for folder in ("basket_wait", "refine"):
        for path in sorted((HERE / folder).glob("env_*.json")):
            run = json.loads(path.read_text())
            if shown_moving_cell(path, run):
                paths.append(path)
    with mp.get_context("spawn").Pool(args.processes) as pool:
        for name, old, new in pool.imap_unordered(rerun, paths):
            print(f"{name}: {100 * old:.0f} -> {100 * new:.0f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
