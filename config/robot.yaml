# UR5e + two-finger gripper (after the Robotiq 2F-140), built by throw_sim.robot_model.
# Sources: Universal Robots' published DH table and link masses for the UR5e; the
# centre-of-mass offsets are UR's published dynamics figures (in DH link frames).
ur5e:
  joint_names: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint,
                wrist_1_joint, wrist_2_joint, wrist_3_joint]
  dh:
    d: [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
    a: [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
    alpha: [1.5707963267948966, 0.0, 0.0, 1.5707963267948966, -1.5707963267948966, 0.0]
  link_masses: [3.761, 8.058, 2.846, 1.37, 1.3, 0.365]
  # Centre of mass of each link in its DH frame (m).
  link_com: [[0.0, -0.02561, 0.00193], [0.2125, 0.0, 0.11336], [0.15, 0.0, 0.0265],
             [0.0, -0.0018, 0.01634], [0.0, 0.0018, 0.01634], [0.0, 0.0, -0.001159]]
  link_radius: [0.06, 0.054, 0.04, 0.038, 0.038, 0.038]
  # +-360 deg on every joint except the elbow (+-180 deg, UR's own limit for the elbow).
  position_limit: [6.283185307179586, 6.283185307179586, 3.141592653589793,
                   6.283185307179586, 6.283185307179586, 6.283185307179586]
  velocity_limit: [3.141592653589793, 3.141592653589793, 3.141592653589793,
                   3.141592653589793, 3.141592653589793, 3.141592653589793]   # 180 deg/s
  effort_limit: [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]                      # N m
gripper:
  mass: 1.0                 # kg, the 2F-140 is about 1 kg
  palm_size: [0.07, 0.15, 0.11]   # x, y (closing axis), z (approach axis), m
  finger_size: [0.025, 0.012, 0.07]
  stroke: 0.140             # m, full opening between the pads
  tcp_offset: 0.165         # m from the tool flange along the approach axis (between the pads)
  finger_effort: 125.0      # N
  finger_speed: 0.15        # m/s per finger
