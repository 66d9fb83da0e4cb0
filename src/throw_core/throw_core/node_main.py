"""The one ``main()`` of every node in the workspace, as ros2/demos writes it: init, build the
node, spin until Ctrl-C or an external shutdown, and always destroy the node and shut down. A bad
parameter or configuration file (ConfigError) ends it with its message and exit code 1. rclpy is
imported when a node runs, so the rest of throw_core stays ROS-free."""

from __future__ import annotations

import sys
from collections.abc import Callable


def run_node(
    make_node: Callable[[], object], name: str, args: list[str] | None = None
) -> int | None:
    """Run the node ``make_node()`` builds (``name`` for a configuration error's message)."""
    import rclpy
    from rclpy.executors import ExternalShutdownException

    from .config import ConfigError

    rclpy.init(args=args)
    node = None
    try:
        node = make_node()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except ConfigError as exc:  # a bad parameter or configuration file: say which, and why
        print(f"{name}: {exc}", file=sys.stderr)
        return 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return None
