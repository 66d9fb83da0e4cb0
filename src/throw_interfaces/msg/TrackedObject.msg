# One object of the world model, as estimated by perception + tracking.
# Frames follow REP 103 (x forward, y left, z up); everything is expressed in the
# robot base frame "base_link" (origin: robot base on the table top). SI units.

# stamp: time of the last measurement that updated this track (not of the
# prediction); frame_id: "base_link".
std_msgs/Header header

# Track id, unique for the life of the tracker; 0 is never used (0 = "none").
uint32 id

# Catalog object name (e.g. "milk_box"), "basket", "obstacle" or "unknown".
string label
# Classifier confidence of label, 0 .. 1.
float32 label_confidence

# Centre of the estimated bounding box, in base_link (m); orientation of the box.
geometry_msgs/Pose pose
# Centre of the last detection that updated this track (at header.stamp), in base_link (m),
# before any filtering: for a consumer that fits its own motion model to the measurements (the
# policy's basket wait fits lines between manoeuvres; a filtered, lagging state would round them).
geometry_msgs/Point measured_position

# Linear velocity of the box centre in base_link (m/s).
geometry_msgs/Vector3 velocity
# Box extents along the box's own x, y, z axes (m, full lengths, not half).
geometry_msgs/Vector3 size

# Top-down grasp for this object in base_link: position of the tool centre point
# (m), orientation with the tool z axis pointing down (-z of base_link).
geometry_msgs/Pose grasp_pose

# 6x6 covariance of the state (x, y, z, vx, vy, vz), row-major; units m^2,
# m^2/s and m^2/s^2.
float64[36] covariance

# True when the object was seen within the track timeout; false = the state is
# a prediction only.
bool tracked
