"""Paired outcomes of runs keyed by (task, object, seed): both / lost / gained / neither for
each run against the first, and the landed count of each on the seeds all of them threw.

    python results/grasp_in_hand/pair.py RUN_A/throws.jsonl RUN_B/throws.jsonl [...]
"""

import json
import sys


def load(path):
    """Records by (task, object, seed)."""
    out = {}
    for line in open(path):
        r = json.loads(line)
        out[(r["task"], r["object"], r["seed"])] = r["class"] == "success"
    return out


runs = [load(p) for p in sys.argv[1:]]
common = set.intersection(*(set(r) for r in runs))
print(f"{len(common)} throws in all runs")
for path, run in zip(sys.argv[1:], runs):
    print(f"  {sum(run[k] for k in common):3d} landed  {path}")
base = runs[0]
for path, run in zip(sys.argv[2:], runs[1:]):
    both = sum(base[k] and run[k] for k in common)
    lost = sorted(k[1:] for k in common if base[k] and not run[k])
    gained = sorted(k[1:] for k in common if run[k] and not base[k])
    neither = sum(not base[k] and not run[k] for k in common)
    print(f"{path} against {sys.argv[1]}: both {both} / lost {len(lost)} / gained {len(gained)}")
    print(f"  / neither {neither}; lost {lost}; gained {gained}")
