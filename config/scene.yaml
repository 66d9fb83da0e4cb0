# The throwing world. Frames follow REP 103: x forward, y left, z up; metres, seconds, radians.
# World origin = robot base, on the table top (z = 0).
physics:
  timestep: 0.004166666666666667  # 240 Hz: a 5 m/s object moves 2.1 cm per step, under the 3 cm
                                  # half-size of the smallest object and the 2.5 cm basket wall.
  gravity: -9.81
  solver_iterations: 50
table:
  size: [3.6, 3.6, 0.05]          # x, y, thickness; top at z = 0
  centre_xy: [0.6, 0.0]
  friction: 0.6
  restitution: 0.1
  colour: [0.55, 0.42, 0.30, 1.0]
basket:
  size: [0.30, 0.30, 0.15]        # W x L x H outside (the paper's basket)
  wall_thickness: 0.025
  mass: 1.0
  friction: 0.7
  restitution: 0.05
  colour: [0.15, 0.35, 0.85, 1.0]
  max_hold_force: 2000.0          # N, the constraint that carries the basket along its path
obstacle:
  size: [0.10, 0.15, 0.22]        # along the throw line, across it, height (the paper's 0.15 x 0.10 x 0.22)
  friction: 0.5
  restitution: 0.2
  colour: [0.85, 0.20, 0.15, 1.0]
camera:                           # parameterised like an Asus Xtion
  width: 640
  height: 480
  horizontal_fov_deg: 58.0
  near: 0.3
  far: 6.0
  position: [0.3, -2.3, 1.7]
  target: [0.75, 0.0, 0.45]
  up: [0.0, 0.0, 1.0]
settle:
  speed: 0.05                     # m/s: the object counts as at rest below this (inside a moving basket: relative to it) ...
  angular_speed: 1.0              # rad/s ... and this ...
  duration: 0.1                   # s ... for this long
  timeout_after_release: 3.0      # s: judged as it lies then
  fell_off_z: -0.2                # below the table top: off the table, a miss at once
# Where the sim node puts the object to pick at the start of an episode (in view of the camera,
# inside the arm's reach, away from the throwing path).
pick_area:
  centre: [0.45, -0.35]
  jitter: 0.03                    # m, uniform in x and y
