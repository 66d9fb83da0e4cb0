# Parameters of `ros2 run throw_sim sim_node --ros-args --params-file config/sim_node.yaml`.
# The only home of their defaults: the node reads this file (installed as
# share/throw_core/config) also when started without --params-file; what each one is and its
# range: SPECS in throw_sim/sim_node.py.
sim_node:
  ros__parameters:
    real_time_factor: 1.0      # sim seconds per wall second; 0 = as fast as the machine goes
    camera_rate: 30.0          # Hz of sim time, colour + depth + camera info
    image_width: 640           # the Asus Xtion's resolution
    image_height: 480
    # /clock: every node on sim time runs a Python callback per tick; at the physics rate (240 Hz)
    # that cost the executor ~70% of a core. Timing-critical acts are stamped (trajectory start,
    # gripper open) and executed here to the physics step, so the nodes need no finer clock.
    clock_rate: 100.0          # Hz of sim time
    joint_state_rate: 120.0    # Hz of sim time (every second 240 Hz physics step)
    gripper_latency: 0.02      # s from a gripper command to the fingers acting on it
    camera_drop: 0.0           # share of camera frames lost at random (fault injection)
    # The camera renders in a worker process of its own, a mirror of the scene posed from a
    # snapshot at each camera moment; the frame is published when it is back (~15-35 ms later
    # under load), stamped with its capture time. A frame whose moment comes while the worker
    # still renders the last one is dropped and counted (/diagnostics "sim_node: camera").
    # false: render in the node's thread, as before: pybullet holds the GIL through a render
    # (~20 ms for 320 x 240), so the physics and every callback wait, a gripper goal up to ~35 ms.
    camera_worker: true
    # wall s of stepping per timer tick before the other callbacks (goals, services) are served:
    # a goal waits up to about this long behind the physics. Keeping pace a tick is one or two
    # steps (~1-3 ms); the budget only bites when the sim catches up after a stall (it was
    # 0.02 s, when a camera render also ran inside the tick).
    max_wall_per_tick: 0.005
    randomization: none        # profile of config/randomization.yaml drawn per episode; none = off
    # objects an episode draws from: seen, unseen, all, procedural, procedural_test, names, or the
    # path of any objects file (e.g. config/objects_ur.yaml); its names are the episodes' object
    # names. Settable while running (from the next episode on); a bad file is refused.
    object_set: all
    # A moving basket (Task 2): back_and_forth keeps it going to and fro from the episode's start
    # (0.3 m either side); hand has a person push it from the episode's start -- cruises, stops,
    # turns and speed changes (config/basket_motion.yaml says at what rates, and why); on_trigger
    # (the demo and the evaluation) keeps it standing until /sim/move_basket, then moves it
    # straight on at its speed, as the training env does, and straight does the same from the
    # episode's start. A basket that turns back between the decision and the landing is a
    # manoeuvre no constant-velocity prediction foresees (it was 6 of the 7 Task 2 misses of a
    # 10-throw full-stack trial).
    basket_motion: back_and_forth
    # s, straight and on_trigger: from setting off to the basket at its sampled start, where the
    # env's kernel starts with it. Measured in the full-stack evaluation of the fast cycle
    # (results/stack_fast_cycle_column): the first "aiming" feedback comes 2.35 s before the
    # kernel starts (median of the 53 Task 2 throws without a wait; p10 2.18, p90 2.43 s). It was
    # 5.0 s, measured with the 13.5 s cycle (median 5.07 s over 139 throws): with the fast cycle
    # that left the basket 2.6 s short of its start when the kernel started, outside the
    # envelope for half the throws (waited for, thrown at its edge) and refused for 3 of 100
    # (results/task2_gap). The first guess, 3.3 s, had 6 of 45 refused (results/stack/
    # task2_lead_in_3.3.jsonl).
    basket_lead_in: 2.35
    # A basket heading away from the robot waits nearer its start (beyond the arm's reach):
    # false, it sets off at the trigger all the same and passes its start sooner; true, it sets
    # off later so as to pass its start basket_lead_in after the trigger -- about when the stack
    # decides, so that the decision saw it standing: 9 of the 17 Task 2 misses of results/stack
    # (results/task2_gap).
    basket_late_start: false
    # --- the UR driver's interfaces (ur_driver.py; the gripper controller is its own process,
    # config/robotiq_gripper_controller.yaml) ---
    # The speed slider (0..1). A throw needs 1.0; a test lowers it. Published x 100 (percent) on
    # /speed_scaling_state_broadcaster/speed_scaling, as ur_controllers' broadcaster does.
    speed_scaling: 1.0
    # Rates and tolerances of Universal_Robots_ROS2_Driver ur_robot_driver/config/
    # ur_controllers.yaml (scaled_joint_trajectory_controller): state_publish_rate 100,
    # action_monitor_rate 20, constraints {trajectory: 0.2, goal: 0.1} per joint,
    # stopped_velocity_tolerance 0.2, goal_time 0.0 (= the controller waits as long as it takes).
    controller_state_rate: 100.0    # Hz of sim time
    action_monitor_rate: 20.0       # Hz of sim time
    goal_position_tolerance: 0.1    # rad
    path_position_tolerance: 0.2    # rad
    stopped_velocity_tolerance: 0.2 # rad/s
    goal_time_tolerance: 0.0        # s
    # A goal stamped in the past replaces the playing trajectory, joined from the last commanded
    # state: the rest of the same trajectory goes on without a step (the swing correction). From
    # the measured state instead (JTC's default, false) its tracking error of a few hundredths of
    # a rad becomes a jump 10 ms long. A real cell's scaled_joint_trajectory_controller needs
    # interpolate_from_desired_state: true for the executor's swing_correction (docs/real-robot.md).
    interpolate_from_desired_state: true
    # UR5e datasheet (e-Series), force/torque sensor: force precision 3.5 N (accuracy 4.0 N),
    # torque precision 0.2 N m (accuracy 0.3 N m); a precision as the noise's standard deviation.
    force_noise_std: 3.5            # N
    torque_noise_std: 0.2           # N m
    # Evaluation only: a file each release appends a JSON line to (the held object's pose in the
    # TCP frame, the arm's joint states before the release, the release velocities); "" = off
    held_object_log: ""
    start_task: 0              # 1-3: start an episode of this task at launch; 0: wait for /sim/start_episode
    start_seed: 0
