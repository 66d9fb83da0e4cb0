import json, sys, numpy as np
def q(v):
    v=np.abs(np.asarray(v))*1e3
    return f"median {np.median(v):5.1f} p95 {np.percentile(v,95):5.1f} max {v.max():5.1f} ms (n={len(v)})" if len(v) else "-"
for f in sys.argv[1:]:
    rs=[json.loads(l) for l in open(f+'/throws.jsonl')]
    dev=[r['release_deviation'] for r in rs if r.get('release_deviation') is not None]
    gle=[r['gripper_latency_error'] for r in rs if r.get('gripper_latency_error') is not None]
    err=[r['release_error'] for r in rs if r.get('release_error') is not None]
    sd=[r['release_send_delay'] for r in rs if r.get('release_send_delay') is not None]
    cyc=[r['cycle_sim'] for r in rs if r.get('cycle_sim')]
    succ=sum(r['class']=='success' for r in rs)
    wall=[r['wall_s'] for r in rs if r.get('wall_s')]
    print(f"{f}: success {succ}/{len(rs)}  cycle median {np.median(cyc):.2f} s  wall/throw median {np.median(wall):.1f} s")
    print("  release_deviation    ", q(dev))
    print("  gripper_latency_error", q(gle))
    print("  release_error        ", q(err))
    if sd: print("  release_send_delay   ", q(sd))
    print("  classes", {c: sum(r['class']==c for r in rs) for c in set(r['class'] for r in rs)})
