"""The one main() of every node in the suite (ros2/examples' shape): init, spin, and always destroy
the node and shut down, on Ctrl-C and on an external shutdown alike."""
from __future__ import annotations

import rclpy
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor


def spin_node(node_class, args=None, threads: int = 0):
    """Run ``node_class()`` until shutdown; ``threads`` > 0 spins a MultiThreadedExecutor."""
    rclpy.init(args=args)
    node = None
    try:
        node = node_class()
        if threads:
            executor = MultiThreadedExecutor(num_threads=threads)
            executor.add_node(node)
            executor.spin()
        else:
            rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
