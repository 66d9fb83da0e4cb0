"""Paired Task 2 outcomes of two full-stack runs on the seeds both threw.

    python results/task2_gap/pair.py A/throws.jsonl B/throws.jsonl
"""

import collections
import json
import sys


def load(path):
    """Task 2 records by seed."""
    rows = (json.loads(line) for line in open(path) if line.strip())
    return {r["seed"]: r for r in rows if r["task"] == 2}


a, b = (load(p) for p in sys.argv[1:3])
seeds = sorted(set(a) & set(b))
both = collections.Counter(
    (a[s]["class"] == "success", b[s]["class"] == "success") for s in seeds
)
print(f"{len(seeds)} seeds: A {sum(a[s]['class'] == 'success' for s in seeds)}, "
      f"B {sum(b[s]['class'] == 'success' for s in seeds)}; both {both[True, True]}, "
      f"lost {both[True, False]}, gained {both[False, True]}, neither {both[False, False]}")
for s in seeds:
    if a[s]["class"] != b[s]["class"]:
        print(f"  {s} {a[s]['object']:<15} A {a[s]['class']}/{a[s].get('category')}"
              f"  B {b[s]['class']}/{b[s].get('category')}")
