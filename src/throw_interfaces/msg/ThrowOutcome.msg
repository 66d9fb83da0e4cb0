# Ground truth of one throw as measured by the simulator. For evaluation only:
# nothing that decides a throw may subscribe to it.
# Positions in the world frame of the simulation, which coincides with base_link
# (REP 103: x forward, y left, z up; origin at the robot base on the table top). SI units.

# stamp: simulation time at which the outcome was decided; frame_id: "base_link".
std_msgs/Header header
# Episode counter of the simulator (StartEpisode.episode).
uint32 episode
# Catalog name of the thrown object.
string object_name

# The object came to rest inside the basket.
bool success
# The object touched the obstacle at any time after release.
bool obstacle_contact
# One of: success | obstacle | short | long | lateral | bounced_out
# (bounced_out: first touch inside the basket's footprint, rest outside it).
string category

# Where the object came to rest (m).
geometry_msgs/Point final_position
# Where the object first touched anything after release (m).
geometry_msgs/Point landing_point
# Basket centre at the time of the outcome (m).
geometry_msgs/Point goal_position

# Seconds from release to the first touch.
float64 flight_time
# Release time t_r, seconds from the start of the throwing kernel.
float64 release_time
# Linear velocity of the object at release (m/s).
geometry_msgs/Vector3 release_velocity
