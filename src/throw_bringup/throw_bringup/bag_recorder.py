"""The demo's recorder: `ros2 bag record` as a process beside the nodes, stopped with SIGINT so
that the bag is complete (rosbag2 folder, MCAP storage; see throw_cli/bag.py)."""

from __future__ import annotations

import shutil
import signal
import subprocess
import time
from pathlib import Path

# The camera streams at 30 Hz are 640x480 colour (0.9 MB) + depth (1.2 MB) a frame: ~60 MB/s.
# Kept at 2 Hz each (--throttle, a stand-in option: ros2 bag has no rate limit); all else whole.
IMAGE_TOPICS = ('/camera/color/image_raw', '/camera/depth/image_raw')
IMAGE_HZ = 2.0


def start_recorder(bag: Path, log_dir: Path, env: dict | None = None) -> subprocess.Popen:
    """Record every (non-hidden) topic to `bag`, replacing an earlier demo bag there."""
    ros2 = shutil.which("ros2")
    if ros2 is None:
        raise RuntimeError("no ros2 command on PATH: source env.sh first")
    if (bag / "metadata.yaml").is_file() or any(bag.glob("*.mcap")):
        shutil.rmtree(bag)  # a bag of an earlier demo run; ros2 bag record never overwrites
    bag.parent.mkdir(parents=True, exist_ok=True)
    log_dir.mkdir(parents=True, exist_ok=True)
    cmd = [ros2, "bag", "record", "-o", str(bag), "-s", "mcap", "-a"]
    for topic in IMAGE_TOPICS:
        cmd += ["--throttle", f"{topic}:={IMAGE_HZ:g}"]
    with open(log_dir / "bag_record.log", "a") as log:
        log.write(
            f"=== {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())} started: {' '.join(cmd)}\n"
        )
        log.flush()
        # same process group: a Ctrl-C reaches it too, and it closes the bag itself
        return subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)


def wait_subscribed(
    log: Path,
    topics=IMAGE_TOPICS,
    timeout: float = 30.0,
    settle: float = 1.0,
    poll: float = 0.2,
    clock=time.monotonic,
    sleep=time.sleep,
) -> bool:
    """Wait until the recorder's log (its newest start in ``log``) says it subscribed to every
    one of ``topics``, then ``settle`` s more; False after ``timeout`` s (of ``clock``; ``sleep``
    waits on it). The recorder's start (discovery, a subscription per topic) takes the CPU for a
    few seconds: a throw sent meanwhile met a world model 0.3 s old, over the policy's limit, in
    the demo's first throw."""
    end = clock() + timeout
    while clock() < end:
        text = log.read_text() if log.is_file() else ""
        newest = text.rsplit("=== ", 1)[-1]
        if all(f"Subscribed to topic '{t}'" in newest for t in topics):
            sleep(settle)
            return True
        sleep(poll)
    return False


def stop_recorder(proc: subprocess.Popen, timeout: float = 20.0) -> int:
    """SIGINT (the bag gets its summary and metadata.yaml), SIGKILL if it hangs; its code."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()
