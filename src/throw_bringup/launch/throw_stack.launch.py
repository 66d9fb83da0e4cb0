"""The four nodes of the throwing suite and the sim's gripper controller, for a full ROS 2
install (ros2 launch throw_bringup throw_stack.launch.py). Where ros2 launch is absent,
`ros2 run throw_bringup bringup` does the same."""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch_ros.actions import Node


def generate_launch_description():
    config = os.environ.get(
        "THROW_CONFIG_DIR", os.path.join(get_package_share_directory("throw_core"), "config")
    )
    nodes = [  # package, executable, node name (= its config/<name>.yaml)
        ("throw_sim", "sim_node", "sim_node"),
        # the sim's Robotiq gripper controller, a process of its own as on a real cell
        ("throw_sim", "gripper_controller", "robotiq_gripper_controller"),
        ("throw_perception", "perception_node", "perception_node"),
        ("throw_policy", "policy_node", "policy_node"),
        ("throw_executor", "executor_node", "executor_node"),
    ]
    return LaunchDescription(
        [
            Node(
                package=package,
                executable=executable,
                name=name,
                output="screen",
                parameters=[os.path.join(config, f"{name}.yaml")],
            )
            for package, executable, name in nodes
        ]
    )
