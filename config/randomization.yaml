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
  # What the full-stack evaluation adds on top (issue 5): the gripper's latency too.
  full_stack:
    mass_scale: [0.8, 1.2]
    friction_scale: [0.7, 1.3]
    restitution_add: [0.0, 0.2]
    open_latency: [0.0, 0.06]
