"""Per object, median [min, max] of the held object's centre of mass in the TCP frame as the
pads closed (mm), the push and tilt before both pads touched, the most it moved in the hand
while held, the pose at the release against the grasp's, and the shoulder's lag behind its
setpoint at the kernel's start:

    python results/grasp_in_hand/in_hand_stats.py RUN_DIR [RUN_DIR ...]
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from analyze import at_kernel_start, kernel_start, load  # noqa: E402


def fmt(values, scale=1.0):
    """median [min, max] of values x scale."""
    v = np.asarray(values, dtype=float) * scale
    return f"{np.median(v):6.1f} [{v.min():6.1f}, {v.max():6.1f}]"


for run in sys.argv[1:]:
    throws, held = load(Path(run))
    print(f"== {run}")
    by = {}
    for key, h in held.items():
        r = throws.get(key)
        if r is None or not r.get("params"):
            continue
        t0 = kernel_start(r)
        q, _, sq, _, _, _ = at_kernel_start(h, t0)
        grasp, release = np.array(h["grasp"]["in_tcp"][:3]), np.array(h["release"]["in_tcp"][:3])
        by.setdefault(key[0], []).append(
            (
                *grasp,
                h["grasp"]["pushed_m"],
                h["grasp"]["tilt_deg"],
                h["max_shift_m"],
                np.linalg.norm(release - grasp),
                np.degrees(abs(q[1] - sq[1])),
            )
        )
    print(
        "object          n  x mm                 y mm                 z mm                 "
        "push mm              tilt deg             shift mm (max held)  "
        "release-grasp mm     shoulder lag at k0 deg"
    )
    for name, rows in sorted(by.items()):
        a = np.array(rows, dtype=float)
        cols = [fmt(a[:, i], 1000) for i in range(4)] + [fmt(a[:, 4])]
        cols += [
            fmt(a[:, 5], 1000),
            fmt(a[:, 6], 1000),
            f"{np.median(a[:, 7]):.3f} / {a[:, 7].max():.3f}",
        ]
        print(f"{name:<14} {len(rows):2d}  " + "  ".join(cols))
