"""run_node, every node's main(): a bad configuration is one line and exit code 1, and rclpy is
shut down however the node ends (no node is spun here: no DDS traffic)."""

import os

import pytest

from throw_core.config import ConfigError
from throw_core.node_main import run_node

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"


def test_a_bad_configuration_is_its_message_and_exit_code_1_and_rclpy_is_shut_down(capsys):
    import rclpy

    def bad():
        raise ConfigError("demo_node parameter rate must be > 0, got -1")

    assert run_node(bad, "demo_node", args=[]) == 1
    assert capsys.readouterr().err.strip() == (
        "demo_node: demo_node parameter rate must be > 0, got -1"
    )
    assert not rclpy.ok()


def test_any_other_error_propagates_after_the_shutdown():
    import rclpy

    def broken():
        raise RuntimeError("not a configuration problem")

    with pytest.raises(RuntimeError, match="not a configuration problem"):
        run_node(broken, "demo_node", args=[])
    assert not rclpy.ok()
