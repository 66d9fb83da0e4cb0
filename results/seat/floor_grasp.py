"""What-if (env): the objects held where the executor holds them, and the seat made up for.

The training world (throw_sim.world.grasp_in_hand, throw_core.objects.grasp_point) holds each
object at its centre of mass, clipped to the fingers' reach. The executor picks it from the
table, so it keeps the fingertips off the table (perception's grasp: grasp_height with the
floor): a flat object is held higher, its centre farther out along the arm when it swings (the
soap: 25 mm). This runs `python -m throw_policy.evaluate` with the env holding objects so, and,
with --compensate, the throw made up for the seat as the executor makes up for it:

  release  the release moved (throw_core.ballistic seat_release, what the executor does)
  tau      the whole kernel slowed or sped, tau and t_r x k, k in 0.94-1.06 (not built)

The seats come from the catalog here (the executor's from perception's box: the same numbers
for these objects). Evaluation-only: it patches the env.

    python results/seat/floor_grasp.py [--compensate release|tau] -- <evaluate arguments>
"""

import argparse
import dataclasses
import sys

import numpy as np

import throw_sim.env as env_module
import throw_sim.world as world_module
from throw_core.ballistic import BallisticRelease
from throw_core.objects import grasp_height, grasp_seat, object_extent

parser = argparse.ArgumentParser()
parser.add_argument("--compensate", choices=["none", "release", "tau"], default="none")
args, rest = parser.parse_known_args()
rest = [a for a in rest if a != "--"]


def grasp_from_the_table(spec: dict, robot_cfg: dict) -> np.ndarray:
    """The executor's grasp point in the object frame: its fingertips above the object's bottom."""
    low, high = object_extent(spec)
    com = np.asarray(spec["com_offset"], dtype=float)
    z = grasp_height(com[2], float(high[2]), robot_cfg["gripper"], floor=float(low[2]))
    return np.array([com[0], com[1], z])


world_module.grasp_point = grasp_from_the_table
step = env_module.ThrowEnv.step
moved = []


def seated_step(self, action):
    """ThrowEnv.step with the throw made up for the seat (--compensate)."""
    spec, robot = self.world.object_spec, self.cfg["robot"]
    com, top = float(spec["com_offset"][2]), float(object_extent(spec)[1][2])
    trained = grasp_seat(com, top, robot["gripper"])
    held = float(grasp_from_the_table(spec, robot)[2]) - com
    if args.compensate == "none" or held == trained:
        return step(self, action)
    ballistic = BallisticRelease(self.kernel, self.cfg)
    latency = self.draws.get("open_latency", self.open_latency)
    to_params = self.kernel.params_from_action

    def seated(a):
        p = to_params(a)
        goal, velocity = self._aim
        _, pan = self.kernel.aim_and_pan(goal, velocity, p.t_r)
        if args.compensate == "release":
            t_r = ballistic.seat_release(p, pan, trained, held, latency)
            moved.append(t_r - p.t_r)
            return dataclasses.replace(p, t_r=t_r)
        shape = (p.j_i, p.j_f)
        decided = ballistic.release(*shape, p.tau, p.t_r, pan, latency, trained)
        aim, _ = ballistic.flight(*decided[:2])
        k = np.linspace(0.94, 1.06, 241)
        k = k[p.tau * k >= self.kernel.min_tau(*shape)]
        land, _ = ballistic.flight(
            *ballistic.release(*shape, p.tau * k, p.t_r * k, pan, latency, held)[:2]
        )
        best = float(k[int(np.argmin(np.linalg.norm(land - aim, axis=1)))])
        moved.append(best)
        return dataclasses.replace(p, tau=p.tau * best, t_r=p.t_r * best)

    self.kernel.params_from_action = seated
    try:
        return step(self, action)
    finally:
        del self.kernel.params_from_action


env_module.ThrowEnv.step = seated_step
from throw_policy import evaluate  # noqa: E402

sys.argv = ["evaluate", *rest]
evaluate.main()
if moved:
    m = np.asarray(moved)
    what = "release moved (s)" if args.compensate == "release" else "kernel scaled (k)"
    print(
        f"{what} on {len(m)} throws of a seat other than training's: median {np.median(m):+.4f},"
        f" min {m.min():+.4f}, max {m.max():+.4f}"
    )
