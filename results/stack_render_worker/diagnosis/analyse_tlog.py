import json, re, sys, numpy as np
tlog = json.load(open(sys.argv[1]))
exlog = open(sys.argv[2]).read()
called = [float(x) for x in re.findall(r"TLOG called ([0-9.]+)", exlog)]
goals = [e for e in tlog if e[0] == "gripper_goal"]
ticks = np.array([e[2] for e in tlog if e[0] == "tick"])
renders = np.array([e[2] for e in tlog if e[0] == "render"])
def q(a):
    a=np.asarray(a)*1e3
    return f"n={len(a)} median {np.median(a):.2f} p95 {np.percentile(a,95):.2f} max {a.max():.2f} ms" if len(a) else "none"
print("ticks", q(ticks)); print("renders", q(renders)); print("goals logged", len(goals), "sends logged", len(called))
waits = []
for c in called:
    after = [g[1] for g in goals if g[1] >= c - 0.001]
    if after:
        waits.append(min(after) - c)
print("gripper goal wait (executor send -> sim goal callback):", q(waits))
print(sorted(round(w*1e3,1) for w in waits))
