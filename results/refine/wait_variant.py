"""Env eval with a basket_wait rule override: python wait_variant.py KEY=VALUE ... -- evaluate args"""
import sys
import throw_sim.env as E
from throw_core import basket_wait as B
i = sys.argv.index("--")
overrides = dict(a.split("=") for a in sys.argv[1:i])
real = B.load_wait_settings
def patched(cfg=None):
    s = real(cfg)
    s = {k: dict(v) if isinstance(v, dict) else v for k, v in s.items()}
    for k, v in overrides.items():
        s["rule"][k] = type(s["rule"][k])(v) if not isinstance(s["rule"][k], bool) else v == "true"
    return s
E.load_wait_settings = patched
sys.argv = ["evaluate"] + sys.argv[i + 1:]
from throw_policy import evaluate
evaluate.main()
