"""throw_executor: grasp a tracked object and throw it (ROS-free planning core + executor_node)."""
