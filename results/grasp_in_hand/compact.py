"""Compact a run's held_object.jsonl for the repository: the history kept within 50 ms of the
kernel's start and every 12th sample (10 Hz) elsewhere; written gzipped beside it
(held_object.jsonl.gz, which analyze.py reads when the plain file is absent).

    python results/grasp_in_hand/compact.py RUN_DIR
"""

import gzip
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from analyze import kernel_start  # noqa: E402

run = Path(sys.argv[1])
starts = {}
for line in (run / "throws.jsonl").read_text().splitlines():
    r = json.loads(line)
    starts[(r["object"], r["seed"])] = kernel_start(r)
out = []
for line in (run / "held_object.jsonl").read_text().splitlines():
    h = json.loads(line)
    t0 = starts.get((h["object"], h["seed"]))
    h["history"] = [
        row
        for i, row in enumerate(h["history"])
        if i % 12 == 0 or (t0 is not None and abs(row[0] - t0) <= 0.05)
    ]
    out.append(json.dumps(h))
(run / "held_object.jsonl.gz").write_bytes(gzip.compress(("\n".join(out) + "\n").encode()))
