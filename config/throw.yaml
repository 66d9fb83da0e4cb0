# The throwing kernel, the tasks and their randomisation (see README "The simulated world").
kernel:
  # Shoulder-lift joint (DH theta_2; 0 = upper arm horizontal pointing back, -90 deg = straight up).
  # The swing goes from behind the shoulder over the top toward the basket (j_f > j_i).
  # j_i: -175 deg keeps the hand 2 cm above the table behind the robot; -110 deg still leaves
  # 20 deg of wind-up before the arm is vertical.
  j_i_range_deg: [-175.0, -110.0]
  # j_f: the arm stops between straight up and 40 deg above the forward horizontal: the hand
  # ends 0.85 m above the table, well clear of the obstacle and the basket.
  j_f_range_deg: [-90.0, -40.0]
  tau_range: [0.5, 1.8]            # s
  # t_r is given as a fraction of tau, so t_r < tau always.
  release_fraction_range: [0.2, 0.9]
  # Peak joint speed of the quintic profile is 1.875 |j_f - j_i| / tau; tau is lengthened
  # so that it stays below this share of the 180 deg/s limit.
  velocity_margin: 0.98
  # Rigid throwing posture of the other joints: elbow straight, wrist in line with the arm,
  # approach axis outward along the arm, fingers closing across the throwing plane.
  posture_deg: {elbow: 0.0, wrist_1: 0.0, wrist_2: 90.0, wrist_3: 90.0}
  # The pan joint turns the throwing plane onto the aim point: the basket centre led by its
  # velocity over t_r plus a nominal flight time (ballistic, 45 deg release at the nominal speed).
  nominal_release_speed: 3.0       # m/s
  hold_after: 0.3                  # s the arm holds j_f after the kernel ends
  # Before the decision the arm waits with the object in the ready pose: the throwing posture,
  # arm straight up, aimed at the basket. The pre-throw state describes this pose.
  ready_shoulder_deg: -90.0
# A moving basket looked at again during the swing: the pan turns onto the aim rule for what is
# seen before_release s before the release, ending at rest at it (throw_core.kernel
# SwingCorrection; the executor's swing_correction switch, the env's and evaluate's option).
# 0.25 s: what the env lands most with (results/refine/swing.py: 0.35 s landed 2 fewer of 100);
# 17 deg at most: a quintic turn of 0.3 rad in 0.25 s peaks at 2.3 rad/s, under the pan's 3.14
# (a release moved sooner is not taken where it would turn the pan faster than its limit).
# The release moves too, by up to max_release_shift, to keep the decision's range to the basket
# seen (the ballistic landing, throw_core.ballistic): 0.08 s, what results/refine/swing.py
# --range measured with; 0 turns the pan alone.
swing_correction:
  before_release: 0.25             # s
  max_turn_deg: 17.0
  max_release_shift: 0.08          # s
gripper:
  open_latency: 0.02               # s from the open command to the fingers letting go
  grasp_jitter: 0.01               # m (std) of the grasp point around the intended one, per throw
# The basket is sampled so that it stays in this region (about its centre) while the object flies.
goal_region:
  # m from the robot base: the basket edge stays beyond the 0.85 m reach; 1.45 m is about what a
  # shoulder-only swing at 180 deg/s can reach (hand at pi rad/s x 1.09 m = 3.4 m/s, released
  # 1.25 m above the table).
  radius: [1.0, 1.45]
  azimuth_deg: [-40.0, 40.0]
  reference_time: 1.2              # s after the decision: when the region must hold the basket
tasks:
  1: {moving_basket: false, obstacle: false}
  2: {moving_basket: true, obstacle: false, speed_range: [0.05, 0.25]}    # m/s, random direction
  # Obstacle on the robot-basket line, its centre this far before the basket centre, then moved
  # +-5 cm in x (the paper's randomisation).
  3: {moving_basket: false, obstacle: true, obstacle_before_goal: 0.30, obstacle_jitter_x: 0.05}
reward:
  success: 1.0
  obstacle_contact: -10.0
# The analytic (ballistic) baseline, throw_sim.analytic.
analytic:
  # Aim the centre of mass at the middle of the basket floor (floor top 0.025 m + a typical
  # half size): an arc aimed at the rim plane carries on into the far wall.
  target_height: 0.07
  obstacle_clearance: 0.08         # m above the obstacle top, for the object's own size
  speed_margin: 0.95               # share of the kernel's top shoulder speed it may use
  release_angles_deg: [-150.0, -60.0, 1.0]   # candidate shoulder angles at release: start, stop, step
# The sim node's moving basket goes back and forth (a basket pushed to and fro) at the sampled
# speed, this far either side of the middle of its path (shortened to stay in the goal region).
sim:
  basket_path_half_length: 0.3
  # A basket waiting for its trigger (sim_node basket_motion on_trigger) stands at least this far
  # from the base axis, beyond the arm's 0.85 m reach and the pick area.
  basket_wait_min_radius: 0.95
# The joint trajectory check (throw_core.limits) that the sim's controller applies to every
# trajectory it is sent and the executor to every plan before sending it: the same numbers for
# both, so the executor never sends what the controller refuses. Not part of the env.
trajectory_limits:
  velocity_tolerance: 1.0e-6   # share over a joint's speed limit a point may be (rounding only)
  curve_tolerance: 0.01        # share over it the Hermite curve between points may peak
  start_tolerance: 0.001       # rad: a first point at time 0 must be this close to the arm
# The node suite's timing, shared by the policy node and the executor (not part of the env).
stack:
  # s from the decision (asked as the arm reaches the ready pose) to the kernel's start: the
  # executor winds the arm up from the ready pose to (pan, j_i) in this time, and the policy
  # predicts the basket this far ahead (a basket at rest lets the kernel start sooner: the answer's
  # start_slack, policy_node start_shift_tolerance). 1.15 s: the widest wind-up (85 deg of shoulder) takes 0.92 s at 95% of
  # the speed limit and the shoulder's 7 rad/s^2 (config/executor_node.yaml acceleration_limit),
  # plus the 0.1 s start_margin, leaves 0.13 s for the decision (measured: 10-20 ms of sim time).
  # (Was 1.3 s, with the wind-up at half the speed limit.)
  wind_up_time: 1.15
  # The executor picks a flat object by the top of its sides (its fingertips kept off the table:
  # throw_core.objects grasp_height), its centre farther out along the arm than the training
  # world holds it (the soap: 25 mm); its release then moves, by up to this, to land the centre
  # where the training seat's would (throw_core.ballistic seat_release, the executor's
  # seat_compensation; a median 7-15 ms: results/seat). The env holds objects as in training.
  seat_max_release_shift: 0.05     # s
  # The home pose (the sim's start pose and where the executor returns to) is the ready pose aimed
  # at this point (m, base frame): the sim and the executor both read it here. (In stack:, not
  # kernel:, so that it stays out of the env hash the trained models' cards carry.)
  home_aim: [1.0, 0.0]
  # s: the oldest world model a node acts on; older is refused as stale_world_model (the policy
  # at the decision, the executor on the world model it fetches for the pick). The camera runs at
  # 30 Hz and perception takes 4-17 ms a frame, so the world model of a perception that keeps up
  # is under 0.05 s old; 0.25 s is 7 frames missing in a row (2 at the 10 Hz of the camera fault
  # test): perception is gone or stalled. The decision is where age costs most (a moving basket
  # extrapolated from an old stamp); the pick's objects stand still, so this bound serves it too:
  # a world model fetched from a live perception meets it. (Before: policy 0.25 s, executor 0.5 s.)
  world_model_max_age: 0.25
# The held object's features for the object-aware state (throw_core.state.object_features), as
# the training env models their measurement. The nodes measure them: perception's box before the
# pick, the finger joint after the close, the wrist F/T over the lift to the ready pose.
object_features:
  size_noise_std: 0.005        # m per side: perception's box (depth noise up to 5 mm, 4 mm voxels)
  grasp_width_noise_std: 0.001 # m: the 2F-140's position reading (its 0-255 register over 140 mm)
  force_noise_std: 3.5         # N per sample and axis: the UR5e F/T's precision (datasheet);
                               # sim_node's force_noise_std is the same figure (a test compares)
  force_samples: 240           # wrench samples over the lift to the ready pose (2 s at 120 Hz)
