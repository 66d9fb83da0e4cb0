"""The env's Task 2 success with the wait rule's settings changed (config/basket_wait.yaml).

python results/basket_wait/sweep.py --motion hand --lead 0 rule.early_max=99 ...
"""

import argparse
import copy

from throw_core.config import load_config
from throw_policy.evaluate import evaluate

p = argparse.ArgumentParser()
p.add_argument("--motion", default="hand")
p.add_argument("--lead", type=float, default=0.0)
p.add_argument("--per-object", type=int, default=20)
p.add_argument("overrides", nargs="*")
a = p.parse_args()
cfg = copy.deepcopy(load_config())
for o in a.overrides:
    key, value = o.split("=")
    section, name = key.split(".")
    kind = type(cfg["basket_wait"][section].get(name, 0.0))
    cfg["basket_wait"][section][name] = value if name == "at_bound" else kind(value)
r = evaluate(
    "sac_motion",
    2,
    "unseen",
    a.per_object,
    cfg=cfg,
    basket_motion=a.motion,
    wait=True,
    decision_lead=a.lead,
    progress=False,
)
print(
    f"{a.motion} lead {a.lead} {' '.join(a.overrides)}: {100 * r['success_rate']:.0f}% "
    f"wait {r['wait']}"
)
