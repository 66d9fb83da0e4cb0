import time, numpy as np
from throw_core.config import load_config
from throw_sim.sim_runner import SimRunner
from throw_sim.render_worker import CameraWorker, snapshot
def main():
    cfg = load_config()
    W, H = 320, 240
    for mode, nice in (("worker", 0), ("worker", 10), ("in_process", 0), ("worker", 5)):
        r = SimRunner(cfg, object_set="unseen")
        r.start_episode(1, seed=3)
        worker = CameraWorker(cfg, W, H, nice=nice) if mode == "worker" else None
        cam_cost, step_cost, dropped = [], [], 0
        for i in range(240 * 8):
            t0 = time.monotonic(); r.step(); step_cost.append(time.monotonic() - t0)
            if worker is not None:
                worker.poll()
            if i % 8 == 0:
                t0 = time.monotonic()
                if worker is None:
                    r.world.render(W, H)
                else:
                    if not worker.submit(snapshot(r.world), r.time):
                        dropped += 1
                cam_cost.append(time.monotonic() - t0)
            # pace at ~real time, as sim_node does
            time.sleep(max(0.0, 1/240 - step_cost[-1]))
        if worker: worker.close()
        r.close()
        c = np.array(cam_cost) * 1e3
        print(f"{mode} nice {nice}: main-thread time per camera moment median {np.median(c):.2f} ms p95 {np.percentile(c,95):.2f} max {c.max():.2f}; step median {1e3*np.median(step_cost):.2f} ms; dropped {dropped}/{len(c)}")

if __name__ == "__main__":
    main()
