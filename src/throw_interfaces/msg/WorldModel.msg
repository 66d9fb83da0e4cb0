# The tracked world (perception + tracking) after each camera frame, in base_link (REP 103);
# the same fields as GetWorldModel's answer, published on /world_model/latest.

# stamp: the frame's time; every pose and velocity below is predicted to it. frame_id: "base_link".
std_msgs/Header header
# Every current track (tracked or predicted-only, see TrackedObject.tracked).
TrackedObject[] objects
# True when a basket track exists and is tracked (seen within the track timeout).
bool basket_tracked
# TrackedObject.id of the basket; 0 when there is no basket track.
uint32 basket_id
