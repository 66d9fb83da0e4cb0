"""Where the full stack's Task 2 loses its throws: each thrown Task 2 record of a full-stack run
replayed in the training env's world on its own scene (evaluation only: ground truth).

    python results/task2_gap/replay.py RUN/throws.jsonl [--lead-in 5.0] [--json OUT]

For each thrown record: the scene sim_node laid out for its seed (throw_sim.env.sample_episode
with np.random.default_rng(seed), the object named, the straight basket), the record's
randomisation draws (object physics, open latency, basket speed), and the basket where it truly
was at the kernel's start: the on_trigger basket passes its sampled start ``lead_in`` s after the
trigger (the commander's first "aiming" feedback), so at the kernel's start it is at
start + v (aiming_to_kernel - lead_in). (The trigger's service call reaches sim_node a few ms
after the feedback: ~1-5 mm of basket travel, not corrected.) Then, in a ThrowWorld (the env's
physics and grasp, the episode's grasp jitter), three throws:

  env   the policy's answer to the TRUE state at the kernel's start (what the env would throw)
  stack the stack's own parameters and pan (record["params"]) on the true scene
and the stack's outcome. env vs stack-params says what the decision (perception's world model,
the prediction over the lead) costs; stack-params in the env vs the stack's own outcome says
what the execution (grasp seat, arm, release) costs.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys

import numpy as np

from scipy.optimize import least_squares

from throw_core.config import load_config, randomized_object, select_objects
from throw_core.kernel import KernelParams
from throw_core.state import pre_throw_state
from throw_policy.agents import load_controller
from throw_sim.env import sample_episode
from throw_sim.world import EpisodeSpec, ThrowWorld


def true_scene(record, cfg, catalog, lead_in, draws=None, late_start=True):
    """(EpisodeSpec with world time 0 at the kernel's start, randomised objects, draws, the
    basket's (x, y, vx, vy) at the kernel's start) of a stack record: sim_node's on_trigger
    basket (sim_runner.start_episode) waits at start - v travel (travel = lead_in, shortened while
    that spot is within basket_wait_min_radius of the base) and sets off lead_in - travel after
    the trigger. ``draws``: these instead of the record's (``{}``: none)."""
    rng = np.random.default_rng(record["seed"])
    spec = sample_episode(rng, cfg["throw"], record["task"], [record["object"]], "straight")
    draws = record["randomization"] if draws is None else draws
    v = np.asarray(spec.basket_velocity) * draws.get("basket_speed_scale", 1.0)
    start = np.asarray(spec.basket_xy)
    travel = lead_in
    while (
        travel > 0.05
        and np.linalg.norm(start - v * travel) < cfg["throw"]["sim"]["basket_wait_min_radius"]
    ):
        travel *= 0.9
    wait_at = start - v * travel
    delay = (lead_in - travel) if late_start else 0.0  # sim_node basket_late_start
    sets_off = delay - record["aiming_to_kernel"]  # world time (kernel start 0)
    scene = EpisodeSpec(
        object_name=record["object"],
        basket_xy=(float(wait_at[0]), float(wait_at[1])),
        basket_velocity=(float(v[0]), float(v[1])),
        grasp_offset=spec.grasp_offset,
        basket_motion_start=float(sets_off),
    )
    moving = sets_off <= 0.0
    at_start = wait_at + v * max(0.0, -sets_off)
    x0 = np.r_[at_start, v if moving else np.zeros(2)]
    objects = {record["object"]: randomized_object(catalog[record["object"]], draws)}
    return scene, objects, draws, x0


def decide(kernel, controller, ready, height, x):
    """The policy's (j_i, j_f, tau, t_r, pan) for the basket at x = (x, y, vx, vy) at the kernel's
    start (the planner's state and aiming rule)."""
    goal, vel = np.array([x[0], x[1], height]), np.array([x[2], x[3], 0.0])
    p = kernel.params_from_action(controller.act(pre_throw_state(kernel, ready, goal, vel)))
    _, pan = kernel.aim_and_pan(goal, vel, p.t_r)
    return np.array([p.j_i, p.j_f, p.tau, p.t_r, pan])


def implied_basket(kernel, controller, ready, height, params, x0):
    """The basket (x, y, vx, vy at the kernel's start) for which the policy answers the
    recorded params: the world model the stack's decision used, recovered by least squares from
    the truth ``x0`` (5 equations, 4 unknowns: the residual says whether it is consistent)."""
    sol = least_squares(
        lambda x: (decide(kernel, controller, ready, height, x) - params) * [1, 1, 1, 1, 3],
        x0,
        diff_step=1e-3,
        x_scale=[0.05, 0.05, 0.05, 0.05],
    )
    return sol.x, float(np.abs(sol.fun).max())


def throw(world, scene, objects, params, pan, latency):
    world.setup(scene, objects)
    return world.throw(params, pan, latency)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("throws")
    ap.add_argument("--lead-in", type=float, default=5.0)
    ap.add_argument("--algo", default="sac")
    ap.add_argument("--json")
    ap.add_argument(
        "--sets-off-at-trigger",
        action="store_true",
        help="sim_node basket_late_start false (runs from de84517 on): a basket waiting nearer "
        "its start sets off at the trigger",
    )
    ap.add_argument(
        "--at-sampled-start",
        action="store_true",
        help="the env's own scene of each seed: the basket at its sampled start when the kernel "
        "starts (aiming_to_kernel taken as lead_in), as in training; stack columns as recorded",
    )
    ap.add_argument(
        "--no-randomization", action="store_true", help="the scenes without the record's draws"
    )
    args = ap.parse_args(argv)
    cfg = load_config()
    catalog = select_objects(cfg["objects"], "all")
    world = ThrowWorld(cfg)
    kernel = world.kernel
    controller = load_controller(args.algo, cfg, kernel, None, 2)
    ready = math.radians(cfg["throw"]["kernel"]["ready_shoulder_deg"])
    height = cfg["scene"]["basket"]["size"][2] / 2
    rows = []
    for line in open(args.throws):
        r = json.loads(line)
        if r.get("task") != 2 or not r.get("params") or "aiming_to_kernel" not in r:
            continue
        if args.at_sampled_start:
            r = dict(r, aiming_to_kernel=args.lead_in)
        scene, objects, draws, x0 = true_scene(
            r,
            cfg,
            catalog,
            args.lead_in,
            {} if args.no_randomization else None,
            late_start=not args.sets_off_at_trigger,
        )
        shift = -scene.basket_motion_start
        latency = draws.get("open_latency", cfg["throw"]["gripper"]["open_latency"])
        goal = np.array([x0[0], x0[1], height])
        vel = np.array([x0[2], x0[3], 0.0])
        state = pre_throw_state(kernel, ready, goal, vel)
        p_env = kernel.params_from_action(controller.act(state))
        _, pan_env = kernel.aim_and_pan(goal, vel, p_env.t_r)
        env = throw(world, scene, objects, p_env, pan_env, latency)
        j_i, j_f, tau, t_r, pan = r["params"]
        stack = throw(world, scene, objects, KernelParams(j_i, j_f, tau, t_r), pan, latency)
        try:
            implied, resid = implied_basket(
                kernel, controller, ready, height, np.array(r["params"]), x0
            )
        except ValueError:  # a candidate the kernel cannot aim at (too near the base)
            implied, resid = np.full(4, np.nan), math.inf
        rows.append(
            {
                "object": r["object"],
                "seed": r["seed"],
                "speed": float(np.hypot(*x0[2:])),
                "radius": float(np.hypot(*x0[:2])),
                "moving_s": shift,
                "stack": r["class"] if r["class"] != "parameters" else r.get("category"),
                "env": env.category,
                "stack_params_in_env": stack.category,
                "d_pan_mrad": 1000 * (pan - pan_env),
                "d_params": [
                    a - b
                    for a, b in zip(
                        (j_i, j_f, tau, t_r), (p_env.j_i, p_env.j_f, p_env.tau, p_env.t_r)
                    )
                ],
                "truth_at_kernel_start": x0.tolist(),
                "implied_at_kernel_start": implied.tolist(),
                "implied_residual": resid,
                # the reconstruction against the record's own ground truth (runs from 7eb617f)
                "reconstruction_error_mm": None
                if "basket_truth" not in r
                else 1000.0
                * float(np.hypot(*np.subtract(x0[:2], r["basket_truth"]["at_kernel_start"]))),
                "miss_env": env.miss_vector,
                "miss_stack_params": stack.miss_vector,
            }
        )
    ok = lambda c: c == "success"  # noqa: E731
    n = len(rows)
    print(f"{args.throws}: {n} thrown Task 2 records")
    print(
        f"landed: stack {sum(ok(x['stack']) for x in rows)}, env decision on the true scene "
        f"{sum(ok(x['env']) for x in rows)}, the stack's parameters in the env "
        f"{sum(ok(x['stack_params_in_env']) for x in rows)}"
    )
    tab = collections.Counter(
        (ok(x["env"]), ok(x["stack_params_in_env"]), ok(x["stack"])) for x in rows
    )
    print("env / stack-params-in-env / stack  count")
    for k, c in sorted(tab.items(), reverse=True):
        print("  ", " / ".join("hit" if v else "miss" for v in k), c)
    per = collections.defaultdict(lambda: [0, 0, 0, 0])
    for x in rows:
        p = per[x["object"]]
        p[0] += ok(x["env"])
        p[1] += ok(x["stack_params_in_env"])
        p[2] += ok(x["stack"])
        p[3] += 1
    for name, (a, b, c, m) in sorted(per.items()):
        print(f"  {name:<15} env {a:2d}  stack-params {b:2d}  stack {c:2d}  of {m}")
    dp = np.array([x["d_pan_mrad"] for x in rows])
    print(
        f"pan, stack - env decision: mean {dp.mean():+.2f} mrad, std {dp.std():.2f}, max |.| {abs(dp).max():.1f}"
    )
    for x in rows:
        if not (ok(x["env"]) and ok(x["stack_params_in_env"]) and ok(x["stack"])):
            print(
                f"  {x['object']:<15}{x['seed']} v {x['speed']:.3f} r {x['radius']:.2f} moving {x['moving_s']:+.2f}s"
                f" | env {x['env']:<11} stack-params {x['stack_params_in_env']:<11} stack {x['stack']:<11}"
                f" dpan {x['d_pan_mrad']:+6.1f} mrad d(j_i,j_f,tau,t_r) "
                + " ".join(f"{v:+.3f}" for v in x["d_params"])
                + " | implied-truth pos mm "
                + " ".join(
                    f"{1000 * (a - b):+.0f}"
                    for a, b in zip(
                        x["implied_at_kernel_start"][:2], x["truth_at_kernel_start"][:2]
                    )
                )
                + " vel mm/s "
                + " ".join(
                    f"{1000 * (a - b):+.0f}"
                    for a, b in zip(
                        x["implied_at_kernel_start"][2:], x["truth_at_kernel_start"][2:]
                    )
                )
                + f" (resid {x['implied_residual']:.0e})"
            )
    checked = [
        x["reconstruction_error_mm"] for x in rows if x["reconstruction_error_mm"] is not None
    ]
    if checked:
        print(
            f"the scene's basket at the kernel's start against the record's basket_truth: median "
            f"{np.median(checked):.1f} mm, max {max(checked):.1f} mm over {len(checked)}"
        )
    good = [x for x in rows if x["implied_residual"] < 1e-3]
    err = np.array(
        [np.subtract(x["implied_at_kernel_start"], x["truth_at_kernel_start"]) for x in good]
    )
    if len(err):
        pos, vel = np.hypot(err[:, 0], err[:, 1]), np.hypot(err[:, 2], err[:, 3])
        print(
            f"the decision's basket (implied) - truth at the kernel's start, {len(good)} consistent: "
            f"position median {1000 * np.median(pos):.0f} mm p90 {1000 * np.quantile(pos, 0.9):.0f}; "
            f"velocity median {1000 * np.median(vel):.0f} mm/s p90 {1000 * np.quantile(vel, 0.9):.0f}"
        )
        for label, group in (
            ("landed", [x for x in good if ok(x["stack"])]),
            ("missed", [x for x in good if not ok(x["stack"])]),
        ):
            if group:
                e = np.array(
                    [
                        np.subtract(x["implied_at_kernel_start"], x["truth_at_kernel_start"])
                        for x in group
                    ]
                )
                print(
                    f"  stack {label} ({len(group)}): position median {1000 * np.median(np.hypot(e[:, 0], e[:, 1])):.0f} mm, velocity median {1000 * np.median(np.hypot(e[:, 2], e[:, 3])):.0f} mm/s"
                )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
