"""Start the four nodes (and the sim's gripper controller) as processes (what `ros2 launch
throw_bringup throw_stack.launch.py` does on a full ROS 2 install), wait until their services
are up, and stop them again.

    ros2 run throw_bringup bringup [--no-executor] [--sim-arg NAME:=VALUE ...]
        (Ctrl-C stops them)

As a library: ``with Stack({"sim_node": ["start_task:=1"]}, log_dir=..., domain_id=...) as stack:``
— parameter overrides per node (NAME:=VALUE, over the node's config/<node>.yaml), whether to
start the executor, where the logs go and the ROS_DOMAIN_ID; every process it started is ended
on exit, by its own id.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from throw_core.config import config_dir

NODES = (  # package, executable, parameters file
    ("throw_sim", "sim_node", "sim_node.yaml"),
    # the sim's Robotiq gripper controller, a process of its own as a real cell's driver is
    ("throw_sim", "gripper_controller", "robotiq_gripper_controller.yaml"),
    ("throw_perception", "perception_node", "perception_node.yaml"),
    ("throw_policy", "policy_node", "policy_node.yaml"),
    ("throw_executor", "executor_node", "executor_node.yaml"),
)


def _default_signals():
    """A shell starting us in the background ignores SIGINT; the nodes must not inherit that."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _end(processes):
    """SIGINT each (by its own id), SIGKILL what has not ended 10 s later."""
    for proc in processes:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
    deadline = time.monotonic() + 10
    for proc in processes:
        try:
            proc.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _interrupt(signum, frame):
    raise KeyboardInterrupt


class Stack:
    """The node processes, each `ros2 run <package> <node> --ros-args --params-file
    <config>/<node>.yaml` plus its ``overrides`` (``-p NAME:=VALUE``), logs in ``log_dir``
    (default ./log/stack), on ``domain_id`` (default: this environment's ROS_DOMAIN_ID)."""

    def __init__(
        self,
        overrides: dict[str, list[str]] | None = None,
        with_executor: bool = True,
        log_dir: str | os.PathLike | None = None,
        domain_id: int | None = None,
    ):
        self.overrides = overrides or {}
        self.nodes = [n for n in NODES if with_executor or n[1] != "executor_node"]
        self.log_dir = Path(log_dir or Path.cwd() / "log" / "stack")
        self.env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
        if domain_id is not None:
            self.env["ROS_DOMAIN_ID"] = str(domain_id)
        self.processes: list[tuple[str, subprocess.Popen]] = []

    def start(self):
        """Spawn every node with its parameters file and overrides; returns the stack."""
        ros2 = shutil.which("ros2")
        if ros2 is None:
            raise RuntimeError("no ros2 command on PATH: source env.sh first")
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.ros2 = ros2
        for package, executable, params in self.nodes:
            self.processes.append((executable, self._spawn(package, executable, params)))
        return self

    def _spawn(self, package, executable, params):
        cmd = [
            self.ros2,
            "run",
            package,
            executable,
            "--ros-args",
            "--params-file",
            str(config_dir() / params),
        ]
        for assignment in self.overrides.get(executable, []):
            cmd += ["-p", assignment]
        # appended, never rewritten: a resumed evaluation keeps the logs of its earlier starts
        with open(self.log_dir / f"{executable}.log", "a") as log:
            log.write(
                f"=== {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())} started: "
                f"{' '.join(cmd)}\n"
            )
            log.flush()
            # the child has its own copy of the file; this process closes its own
            return subprocess.Popen(
                cmd,
                env=self.env,
                stdout=log,
                stderr=subprocess.STDOUT,
                preexec_fn=_default_signals,
            )

    def stop_node(self, name: str):
        """End one node (SIGINT, then SIGKILL after 10 s); fault injection."""
        for i, (executable, proc) in enumerate(self.processes):
            if executable == name:
                _end([proc])
                del self.processes[i]
                return
        raise KeyError(f"{name} is not running")

    def start_node(self, name: str):
        """Start one node again."""
        package, executable, params = next(n for n in self.nodes if n[1] == name)
        self.processes.append((executable, self._spawn(package, executable, params)))

    def check(self):
        """Raise if a node has died (its log says why)."""
        for name, proc in self.processes:
            if proc.poll() is not None:
                raise RuntimeError(
                    f"{name} exited with code {proc.returncode}; see "
                    f"{self.log_dir / (name + '.log')}"
                )

    def stop(self):
        """End every process the stack started."""
        _end([proc for _, proc in self.processes])
        self.processes.clear()

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()


def main(argv=None) -> int:
    """Command line: start the stack, wait for its services and hold it until Ctrl-C."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--no-executor", action="store_true", help="start sim, perception and policy only"
    )
    for _, executable, _ in NODES:
        parser.add_argument(
            f"--{executable.replace('_node', '').replace('_', '-')}-arg",
            action="append",
            default=[],
            metavar="NAME:=VALUE",
            help=f"parameter override for {executable}",
        )
    args = parser.parse_args(argv)
    overrides = {
        executable: getattr(args, f"{executable.replace('_node', '')}_arg")
        for _, executable, _ in NODES
    }
    stack = Stack(overrides, with_executor=not args.no_executor)
    signal.signal(signal.SIGINT, _interrupt)  # also when started in the background
    signal.signal(signal.SIGTERM, _interrupt)
    try:
        stack.start()
        print(
            f"started {', '.join(n for n, _ in stack.processes)}; logs in {stack.log_dir}; Ctrl-C "
            "stops them"
        )
        while True:
            stack.check()
            time.sleep(0.5)
    except KeyboardInterrupt:
        pass
    except RuntimeError as exc:
        print(f"bringup: {exc}", file=sys.stderr)
        return 1
    finally:
        stack.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
