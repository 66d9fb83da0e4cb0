# Learning settings (throw_policy). The paper's Table of SAC hyper-parameters, used for SAC and DDPG.
paper:
  net_arch: [256, 256]          # actor and critics, ReLU
  learning_rate: 0.0003         # Adam
  batch_size: 256
  buffer_size: 1000000
  tau: 0.005
  gamma: 0.99
  train_freq: 1                 # one gradient step per env step (per env, with parallel envs)
# Throws with uniformly random actions before the first gradient step (they count as training throws).
learning_starts: 1000
ddpg_action_noise_std: 0.1      # Gaussian exploration noise on the [-1, 1] actions
# Residual physics: env action = clip(analytic action + scale * policy output, -1, 1).
residual_scale: 0.25
# Learning curve: the deterministic policy on fixed seeds, seen objects, every so many throws.
eval_every: 1000
eval_episodes: 50
eval_seed: 10000000
checkpoint_every: 5000
# Behaviour cloning: supervised on the (state, action) pairs of successful throws.
bc:
  successes: 25000              # the paper's count; fewer if the sources hold fewer
  epochs: 60
  batch_size: 256
  learning_rate: 0.001
  validation_share: 0.1
