# Parameters of `ros2 run throw_policy policy_node --ros-args --params-file config/policy_node.yaml`.
policy_node:
  ros__parameters:
    use_sim_time: true
    algo: sac                  # sac, sac_dr, ddpg, bc, residual, multitask or analytic
    task: 3                    # which trained model: models/<algo>_task<task>/
    model_dir: ""              # overrides the folder above
    max_world_model_age: 0.25  # s: older world models are refused (the camera runs at 30 Hz)
    world_model_timeout: 0.5   # s of wall time for the /world_model call (perception gone: refuse, the caller retries)
    envelope_margin: 0.05      # m beyond the training region a basket may be and still be thrown at
