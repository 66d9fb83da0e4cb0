"""What the on-trigger basket's timing does to Task 2, modelled in the env (evaluation only).

    python results/task2_gap/protocol.py RUN/throws.jsonl --lead-in L [--aiming-to-kernel A]
                                         [--no-delay] [--no-randomization]

Each Task 2 seed of a run (its object and randomisation draws): sim_node's on_trigger basket
(sim_runner.start_episode with basket_lead_in L), the kernel starting A s after the trigger (the
fast cycle's aiming-to-kernel: 2.35 s, the median of its throws without a wait), the decision
1.15 s (stack.wind_up_time) before it on the basket's TRUE state then, carried at constant
velocity to the kernel's start (a perfect tracker: what the timing alone costs). Refused when
that prediction lies outside the envelope (+ the planner's 0.05 m margin); else thrown in the
env's world with the policy's answer. ``--no-delay``: a basket whose waiting spot was pulled in
(travel < L) sets off at the trigger anyway (it passes its sampled start L - travel s before the
kernel starts), instead of waiting L - travel s.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys

import numpy as np

from throw_core.config import load_config, randomized_object, select_objects
from throw_core.envelope import Envelope
from throw_core.state import pre_throw_state
from throw_policy.agents import load_controller
from throw_sim.env import sample_episode
from throw_sim.world import EpisodeSpec, ThrowWorld


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("throws")
    ap.add_argument("--lead-in", type=float, required=True)
    ap.add_argument("--aiming-to-kernel", type=float, default=2.35)
    ap.add_argument("--lead", type=float, default=1.15)
    ap.add_argument("--no-delay", action="store_true")
    ap.add_argument("--no-randomization", action="store_true")
    ap.add_argument(
        "--trained-region",
        action="store_true",
        help="accept a moving basket as the env's episodes hold it: within the radii at the "
        "kernel's start and in the sector reference_time later (+ the margin)",
    )
    args = ap.parse_args(argv)
    cfg = load_config()
    catalog = select_objects(cfg["objects"], "all")
    world = ThrowWorld(cfg)
    kernel = world.kernel
    envelope = Envelope.from_config(cfg["throw"])
    controller = load_controller("sac", cfg, kernel, None, 2)
    ready = math.radians(cfg["throw"]["kernel"]["ready_shoulder_deg"])
    height = cfg["scene"]["basket"]["size"][2] / 2
    latency0 = cfg["throw"]["gripper"]["open_latency"]
    tally = collections.Counter()
    young = collections.Counter()
    for line in open(args.throws):
        r = json.loads(line)
        if r.get("task") != 2:
            continue
        draws = {} if args.no_randomization else r["randomization"]
        spec = sample_episode(
            np.random.default_rng(r["seed"]), cfg["throw"], 2, [r["object"]], "straight"
        )
        v = np.asarray(spec.basket_velocity) * draws.get("basket_speed_scale", 1.0)
        start = np.asarray(spec.basket_xy)
        travel = args.lead_in
        while (
            travel > 0.05
            and np.linalg.norm(start - v * travel) < cfg["throw"]["sim"]["basket_wait_min_radius"]
        ):
            travel *= 0.9
        wait_at = start - v * travel
        sets_off = 0.0 if args.no_delay else args.lead_in - travel  # s after the trigger
        k0 = args.aiming_to_kernel
        decided = k0 - args.lead

        def at(t):  # (position, velocity) t s after the trigger
            moving = t >= sets_off
            return wait_at + v * max(0.0, t - sets_off), (v if moving else np.zeros(2))

        p_d, v_d = at(decided)
        goal_xy = p_d + v_d * args.lead
        moved = decided - sets_off
        group = "moving >= 0.6 s at the decision" if moved >= 0.6 else "young or standing"
        inside = envelope.contains(goal_xy, 0.05) or (
            args.trained_region
            and envelope.within_radius(goal_xy, 0.05)
            and envelope.contains(goal_xy + v_d * envelope.reference_time, 0.05)
        )
        if not inside:
            tally["refused"] += 1
            young[group, "refused"] += 1
            continue
        goal, vel = np.array([*goal_xy, height]), np.array([*v_d, 0.0])
        params = kernel.params_from_action(
            controller.act(pre_throw_state(kernel, ready, goal, vel))
        )
        _, pan = kernel.aim_and_pan(goal, vel, params.t_r)
        scene = EpisodeSpec(
            object_name=r["object"],
            basket_xy=(float(wait_at[0]), float(wait_at[1])),
            basket_velocity=(float(v[0]), float(v[1])),
            grasp_offset=spec.grasp_offset,
            basket_motion_start=float(sets_off - k0),
        )
        world.setup(scene, {r["object"]: randomized_object(catalog[r["object"]], draws)})
        out = world.throw(params, pan, draws.get("open_latency", latency0))
        tally[out.category] += 1
        young[group, "landed" if out.success else "missed"] += 1
    n = sum(tally.values())
    print(
        f"lead_in {args.lead_in} s, aiming-to-kernel {args.aiming_to_kernel} s, "
        f"{'no delay' if args.no_delay else 'delayed start'}"
        f"{', no randomisation' if args.no_randomization else ''}"
        f"{', the trained region' if args.trained_region else ''}: "
        f"landed {tally['success']} of {n}; {dict(tally)}; {dict(young)}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
