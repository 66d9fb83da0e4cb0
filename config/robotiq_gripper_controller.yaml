# Parameters of `ros2 run throw_sim gripper_controller --ros-args --params-file
# config/robotiq_gripper_controller.yaml`: the sim's Robotiq 2F-140 controller, its own process
# (throw_sim/gripper_controller.py). The stroke is the gripper's (config/robot.yaml).
robotiq_gripper_controller:
  ros__parameters:
    use_sim_time: true            # goals are stamped with their arrival on the sim's clock
    # The sim's fingers: two prismatic joints, half the opening each (a GripperCommand position
    # is the opening between the pads in m).
    finger_joints: [left_finger_joint, right_finger_joint]
    finger_opening_offset: 0.0    # m
    finger_opening_scale: 1.0     # m per unit of the joints' positions
    # ros2_controllers' GripperActionController: stall_velocity_threshold 0.001, stall_timeout
    # 1.0 s (its goal_tolerance, 0.01 in joint units, is 1 cm here: 2 mm taken instead); feedback
    # at the rate of ur_controllers' action_monitor_rate.
    action_monitor_rate: 20.0     # Hz of sim time
    goal_tolerance: 0.002         # m of pad opening
    stall_velocity: 0.001         # m/s
    stall_timeout: 1.0            # s
    # The sim-to-wall map's offset from the least delayed of the newest /clock ticks (wall s), as
    # the executor's (config/executor_node.yaml clock_map_recent): sim_node lags its real-time
    # factor under load and then catches up.
    clock_map_recent: 0.25
    # The process's threads at real-time priority (SCHED_FIFO, as ur_robot_driver's control loop
    # and the executor's release thread run): a goal is taken in when it arrives, not when the
    # two shared cores have a turn free. Without the permission: the nice value instead.
    process_priority: 50
    process_nice: -10
