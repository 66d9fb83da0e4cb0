# Domain randomisation profiles: ThrowEnv(randomization=NAME), train/evaluate --randomization NAME.
# Each entry is drawn uniformly per throw. Kept apart from the env's own configuration so that
# adding a profile does not change the configuration hash of models trained without it.
profiles:
  none: {}
  # Object physics varies per throw (the seen objects' shapes stay): robustness to the unseen
  # objects' different masses, friction (soap 0.3) and bounce.
  objects:
    mass_scale: [0.8, 1.2]
    friction_scale: [0.7, 1.3]
    restitution_add: [-0.05, 0.15]
  # Training for the full stack (sac_dr Task 2: issue 5's "train with randomisation"): the object
  # physics, the gripper latency and the basket speed the full-stack evaluation varies (the env has
  # no camera: no image noise).
  stack:
    mass_scale: [0.8, 1.2]
    friction_scale: [0.7, 1.3]
    restitution_add: [-0.05, 0.2]
    open_latency: [0.0, 0.06]
    basket_speed_scale: [0.8, 1.2]
  # The full-stack evaluation (issue 5; `make results-stack`): what the sim node varies per episode
  # and the policies never saw in training -- object physics, the gripper's open latency (trained
  # with 20 ms), the basket's speed (Task 2-3) and per-pixel camera noise.
  full_stack:
    mass_scale: [0.8, 1.2]
    friction_scale: [0.7, 1.3]
    restitution_add: [0.0, 0.2]
    open_latency: [0.0, 0.06]
    basket_speed_scale: [0.8, 1.2]
    depth_noise_std: [0.0, 0.005]     # m: the Xtion's ~1.5 mm at 1 m grows with depth squared
    rgb_noise_std: [0.0, 6.0]         # 0..255 grey levels
  # The full-stack evaluation as the stack's executor meets it: it measures the gripper latency at
  # every grasp and stamps the release by it (release deviation p95 3-4 ms, docs/results.md), so
  # the drawn open latency does not reach the release; the other draws do. The env's model of
  # what the stack's policy faces (full_stack releases at t_r + the drawn latency, uncorrected).
  full_stack_calibrated:
    mass_scale: [0.8, 1.2]
    friction_scale: [0.7, 1.3]
    restitution_add: [0.0, 0.2]
    basket_speed_scale: [0.8, 1.2]
    depth_noise_std: [0.0, 0.005]
    rgb_noise_std: [0.0, 6.0]
