# Parameters of `ros2 run throw_policy policy_node --ros-args --params-file config/policy_node.yaml`.
# The only home of their defaults: the node reads this file also when started without
# --params-file; what each one is and its range: SPECS in throw_policy/policy_node.py.
# The age limit of world models is not here: config/throw.yaml stack.world_model_max_age, one
# value for the policy and the executor.
policy_node:
  ros__parameters:
    use_sim_time: true
    algo: sac                  # sac, sac_dr, sac_objects, sac_objects_select (Task 1), sac_motion, ddpg, bc, residual, multitask or analytic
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
