"""The launch file (run by a full ROS 2 install's `ros2 launch`, absent here) at least compiles and
names the four nodes and the sim's gripper controller with their parameter files."""

from pathlib import Path

LAUNCH = Path(__file__).resolve().parents[1] / "launch" / "throw_stack.launch.py"


def test_launch_file_is_valid_python_and_names_the_nodes():
    source = LAUNCH.read_text()
    compile(source, str(LAUNCH), "exec")
    for node in (
        "sim_node",
        "robotiq_gripper_controller",
        "perception_node",
        "policy_node",
        "executor_node",
    ):
        assert f'"{node}"' in source
