# Command to the parallel gripper (Robotiq 2F-140 model).

# Opening between the pads (m): 0.0 = closed .. 0.14 = fully open.
float64 position
# Maximum grasp force (N).
float64 max_effort
