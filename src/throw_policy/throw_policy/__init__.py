"""throw_policy: learning to throw on the throw_sim env (ROS-free core)."""
