# RGB-D perception and tracking (throw_perception). Metres, seconds, radians; base frame (REP 103).
# The camera pose, the table, the basket and obstacle boxes and their colours come from scene.yaml,
# the arm from robot.yaml and the object catalog from objects.yaml (or any file of that schema).
segmentation:
  min_height: 0.012         # m above the table top: a point lower than this is table. The renderer's
                            # table pixels back-project to z = 0 +- 0.1 mm; a real sensor needs ~3
                            # sigma of its depth noise here. Under the 3 cm of the flattest object (soap).
  max_height: 1.5           # m: nothing to pick or hit above this (the raised arm is masked anyway)
  max_range: 4.5            # m along the optical axis: the table's far corner is 4.1 m away;
                            # beyond is background (the renderer's far plane is 6 m)
  table_margin: 0.02        # m a point may lie outside the table's footprint (edge pixels)
  min_pixels: 25            # smaller blobs are noise: the soap, the smallest object, covers ~280 px
                            # at the pick spot (0.45, -0.35), 2.6 m from the camera. At the
                            # camera's full resolution (scene.yaml camera, 640 x 480), scaled by
                            # the pixel count of a smaller image (320 x 240, the evaluation's: 6):
                            # a 4 cm box covers ~100 px at 640 x 480 and ~25 at 320 x 240, where a
                            # fixed 25 hid it in every frame (results/stack_objects_procedural_*)
  depth_split: 0.05         # m depth jump between neighbouring pixels that splits a blob in two
                            # (an object seen in front of another); under the 6.6 cm of a can
colour:
  # A pixel is basket- (or obstacle-) coloured when its hue is within hue_tolerance of the
  # configured colour's hue (OpenCV hue units, 0..180 = 0..360 deg) and its saturation is at least
  # min_saturation_ratio of that colour's. Diffuse shading changes value, not hue or saturation.
  # The nearest catalog hues: bottle 10 units from the basket, pringles 10 and peach 8 from the
  # obstacle (the coke can's red does fall in the obstacle's class: size tells them apart).
  hue_tolerance: 6
  min_saturation_ratio: 0.6
  min_value: 25             # 0..255: darker pixels have no reliable hue
robot:
  # Points within a link's radius + margin of the arm (forward kinematics of the measured joint
  # positions, DH from robot.yaml) are the robot's. The margin covers the joint housings' corners
  # and a joint reading a frame late (180 deg/s x 1/30 s at 0.5 m is 5 cm during a swing: give the
  # arm's pose at the frame's stamp).
  margin: 0.02
  # Without joint positions: grey blobs (saturation below this) that reach the base, or float above
  # the basket's and obstacle's tops, are taken for the arm and dropped.
  fallback_max_saturation: 60
  fallback_base_radius: 0.15
known_boxes:
  # Basket and obstacle: a blob of their colour whose footprint is at least min_fraction of the box's
  # long side is that box (a partly hidden basket still counts); its pose is fitted with the box's
  # known size, from the edges that are really seen (not cut by the image border or an occluder).
  min_fraction: 0.4
  # A box cut by the image border or an occluder counts with measurement std / (share of its
  # footprint seen)^2; below this share it is not reported at all: a sliver's yaw follows the cut.
  min_visible: 0.25
  size_tolerance: 0.05      # m: a blob up to this much larger than the box still fits it (its top
                            # within this of the box's height): 5 mm of depth noise stretches the
                            # basket's footprint to 0.34 m; a coke can beside the obstacle still does
                            # not fit (0.22 m), nor does its top (0.12 m against 0.22 m)
  full_extent_tolerance: 0.02   # m: a side seen this close to its known length is seen whole
                                # (pixels at 3 m are 5 mm, and 8 mm foreshortened on the table)
labelling:
  # Features: chromaticity (r, g) / (r + g + b) of the blob's median colour (shading-invariant for the
  # diffuse renderer: measured within 0.01 of the catalog's colour), top height and the footprint's
  # long and short sides. Gaussian likelihoods; an "unknown" hypothesis with a fixed distance.
  chroma_sigma: 0.02
  shading: 0.72             # brightness seen / catalog colour's: 0.67-0.81 over the ten objects
  brightness_sigma: 0.3     # in log units: loose, tells the white milk box from grey and black
  size_sigma_abs: 0.01      # m, plus ...
  size_sigma_rel: 0.12      # ... this share of the catalog's size: a sphere's far side is hidden
                            # and its footprint looks up to 25 % short along the view
  unknown_distance2: 16.0   # squared Mahalanobis distance of "unknown" (chi2, 5 dof: 99 % at 15.1)
  certain: 0.8              # posterior above which the label's catalog geometry corrects the pose
tracking:
  # One filter per track, state (x, y, z, vx, vy, vz); which one for each kind:
  #   cv   a constant-velocity Kalman filter, white-noise acceleration process_accel_std
  #   imm  an interacting multiple model estimator (filterpy IMMEstimator) of three: constant
  #        velocity, manoeuvring and stationary (the imm_ keys below)
  # The IMM tracks a basket that moves, stops, turns and changes speed (sim_node basket_motion hand,
  # config/basket_motion.yaml) better than the cv filter, and a straight one too; on a steady turn
  # the two are level (`python -m throw_perception.bench_tracking`: the figures, and why). Through
  # the full stack the IMM landed fewer hand-basket throws (53 against 61 of 100,
  # results/stack_ur_task2_hand_range_imm), so the cv filter stays the default (perception_node
  # basket_filter:=imm selects the IMM for the basket). The obstacle and the objects stand until
  # the arm takes them: the cv filter.
  filter: {basket: cv, obstacle: cv, object: cv}
  process_accel_std: 0.5    # m/s^2 white-noise acceleration of the cv filter (assumed: a basket carried
                            # by hand turns and speeds up at this order); smaller lags a manoeuvre,
                            # larger is noisier.
  measurement_std:          # m, per axis, of one detection's centre. Conservative: on the renderer's
                            # exact depth the errors are 0.1-1 mm (boxes) and 1.5 mm median, 7 mm worst
                            # (objects); with 2-5 mm of depth noise the basket's are 3-4 mm
    basket: 0.004           # box fit with the known size
    obstacle: 0.004
    object: 0.006           # footprint and top height
  initial_speed_std: 0.5    # m/s: prior of a new track's speed (the basket moves at <= 0.3 m/s)
  gate_chi2: 16.3           # squared Mahalanobis gate on the innovation (3 dof, 99.9 %)
  gate_distance: 0.25       # m: and never farther than this from the prediction (1/30 s at 0.3 m/s
                            # is 1 cm; this still holds a track over a 0.5 s gap at 0.5 m/s)
  stale_after: 0.2          # s: a track not updated for this long is reported tracked = false even
                            # without a new frame (6 frames at 30 Hz)
  timeout: 1.0              # s unseen until a track is dropped: bridges a short occlusion, forgets
                            # a basket carried out of view before the next throw decision
  label_smoothing: 0.2      # weight of a new frame's label posterior in the track's running label:
                            # a confident label holds against one odd frame, turns in ~5 frames
  # The IMM's models. Constant velocity: a basket pushed steadily wavers little.
  imm_cv_accel_std: 0.05         # m/s^2 white-noise acceleration
  # Manoeuvring: the same model, noise of the order of a push's acceleration (basket_motion.yaml
  # hand: 1 m/s^2 speeding up and turning, 2.5 m/s^2 stopping). 0.7 lost the basket at a
  # back-and-forth reversal in some runs; 1.5-3 lag a turn more (bench_tracking).
  imm_manoeuvre_accel_std: 1.0   # m/s^2
  # Stationary: the velocity is zero (reset each step); the position drifts this much (m/sqrt(s))
  # and the velocity's spread is this (m/s) -- a basket at rest, as the depth noise shows it.
  imm_stationary_drift_std: 0.002
  imm_stationary_speed_std: 0.005
  # s, mean time in each model before it switches (to either other one alike): cruises of 0.6-3 s,
  # manoeuvres of 0.25-2 s, dwells of 0.3-2 s (basket_motion.yaml hand).
  imm_sojourn: {cv: 2.0, manoeuvre: 1.0, stationary: 1.0}
  # Model probabilities of a new track (normalised): its speed is not known yet.
  imm_initial: {cv: 0.3, manoeuvre: 0.4, stationary: 0.3}
