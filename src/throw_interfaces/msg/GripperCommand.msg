# Command to the parallel gripper (Robotiq 2F-140 model).

# header.stamp: the time (sim clock) at which the gripper is to act on this command, and its
# own latency counts from then, like JointTrajectory's start stamp; zero (or a time already past)
# = on arrival. Scheduling the release on the controller's side keeps its timing to one physics
# step however late the commanding process gets the CPU. A new command replaces any earlier one
# that has not been acted on yet (send a close to call off a scheduled open).
std_msgs/Header header
# Opening between the pads (m): 0.0 = closed .. 0.14 = fully open.
float64 position
# Maximum grasp force (N).
float64 max_effort
