# Command to the parallel gripper (Robotiq 2F-140 model).

# The sim's fingers (sim_node). header.stamp: the time (sim clock) at which the gripper takes
# this command in, and its own latency counts from then, like JointTrajectory's start stamp;
# zero = on arrival. A future stamp schedules the command (the sim profile's release: its
# timing to one physics step however late the commanding process gets the CPU); a stamp a
# moment past is when the gripper controller received it (throw_sim/gripper_controller.py), so
# the fingers still act at stamp + latency if that has not passed. A new command replaces any
# earlier one that has not been acted on yet (send a close to call off a scheduled open).
std_msgs/Header header
# Opening between the pads (m): 0.0 = closed .. 0.14 = fully open.
float64 position
# Maximum grasp force (N).
float64 max_effort
