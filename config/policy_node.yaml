# Parameters of `ros2 run throw_policy policy_node --ros-args --params-file config/policy_node.yaml`.
# The only home of their defaults: the node reads this file also when started without
# --params-file; what each one is and its range: SPECS in throw_policy/policy_node.py.
# The age limit of world models is not here: config/throw.yaml stack.world_model_max_age, one
# value for the policy and the executor.
policy_node:
  ros__parameters:
    use_sim_time: true
    algo: sac                  # sac, sac_dr, sac_objects, sac_objects_select, sac_motion, sac_robust (Task 2), ddpg, bc, residual, multitask or analytic
    task: 3                    # which trained model: models/<algo>_task<task>/
    model_dir: ""              # overrides the folder above
    world_model_timeout: 0.5   # s of wall time for the /world_model call (perception gone: refuse, the caller retries)
    envelope_margin: 0.05      # m beyond the training region a basket may be and still be thrown at
    # Wait for a predictable moment (issue 13): refuse (unpredictable_basket; the executor asks
    # again for predictable_wait s) when the basket's predicted position at the landing is
    # uncertain by more than this (m, 1 sigma: its track's covariance carried at constant velocity
    # to the landing, throw_policy.planner.landing_sigma). 0 = not checked (the default): the cv
    # filter's covariance is the same whatever the basket does (perception.yaml process_accel_std:
    # 7.8 cm at the stack's 2.5 s horizon), so this only means something with basket_filter imm.
    # With the IMM, 0.0625 is 2 sigma inside the basket's inner half-width (scene.yaml basket
    # 0.30 m outside, 2.5 cm walls: 0.125 m). Measured against the hand basket it does not tell the
    # throws that will land from those that will not at 2.5 s (results/basket_motion/README.md).
    predictable_sigma_max: 0.0
    # m: how far the basket may move from where the plan predicted it if the kernel starts sooner
    # than planned (PlanThrow start_slack = this / the basket's speed, at most the lead time). A
    # basket at rest is where it was at any start, so the executor need not wait out the whole lead
    # time (stack.wind_up_time, set by the widest wind-up) when this throw's wind-up is shorter; a
    # moving one gets ~0 (0.02 s at 0.25 m/s). 5 mm: a 25th of the basket's inner half-width
    # (0.125 m), well under the landing spread of a throw. 0: the kernel never starts sooner.
    start_shift_tolerance: 0.005
    # m/s: a basket tracked slower than this is taken as at rest: its velocity is zero in the
    # prediction, the state, the aim and start_slack (the message of every plan gives the tracked
    # speed). A standing basket's track reads median 2.8, p99 14 mm/s; the slowest moving basket
    # the evaluation draws is 40 mm/s (Task 2's 0.05 m/s times the randomisation's 0.8); the
    # training env's standing basket has no velocity at all (results/stack_ur_task13_select_rest:
    # Tasks 1 and 3 no longer decided twice at 35 % of standing baskets). Not with basket_wait on:
    # a basket people move stops only to set off again, and deciding again at the throw's start
    # sees it go (its stops taken as at rest landed 21 of 41, results/stack_ur_task2_hand_rest).
    # 0: never.
    rest_speed: 0.02
    # Wait, bounded, for a predictable moment to throw at a moving basket (throw_core.basket_wait,
    # config/basket_wait.yaml: early in a steady stretch; a basket seen going to and fro is aimed
    # along its path, its reversals included). The env models the same wait (evaluate --wait);
    # results/basket_wait/README.md.
    basket_wait: false
