"""Real-time priority for a whole process (throw_core.realtime), in a child process: the test's
own process keeps the normal scheduler."""

import json
import os
import subprocess
import sys

from throw_core.realtime import raise_process_priority

CHILD = """
import json, os, threading, time
from throw_core.realtime import raise_process_priority
stop = threading.Event()
worker = threading.Thread(target=stop.wait)  # a thread started before, as DDS's are
worker.start()
problem = raise_process_priority(10, 5)
policies = {t: os.sched_getscheduler(int(t)) for t in os.listdir("/proc/self/task")}
nices = {t: os.getpriority(os.PRIO_PROCESS, int(t)) for t in os.listdir("/proc/self/task")}
stop.set()
worker.join()
print(json.dumps({"problem": problem, "policies": policies, "nices": nices}))
"""


def test_every_thread_of_the_process_gets_the_policy_or_a_warning_says_why_not():
    out = subprocess.run(
        [sys.executable, "-c", CHILD], capture_output=True, text=True, check=True, timeout=60
    )
    got = json.loads(out.stdout)
    assert len(got["policies"]) >= 2  # the main thread and the worker
    if got["problem"] is None:  # permitted (root or CAP_SYS_NICE): every thread real-time
        assert set(got["policies"].values()) == {os.SCHED_FIFO}
    else:  # not permitted: the nice value instead, and the warning names SCHED_FIFO
        assert "SCHED_FIFO" in got["problem"]
        assert set(got["nices"].values()) == {5}


def test_nothing_asked_changes_nothing():
    assert raise_process_priority(0, 0) is None
    assert os.sched_getscheduler(0) == os.SCHED_OTHER
