"""Real-time scheduling for the threads whose timing matters (the executor's release thread, the
sim's gripper controller, as a real cell's drivers run), ROS-free."""

from __future__ import annotations

import os
import threading


def _raise(tid: int, priority: int, nice: int) -> str | None:
    """SCHED_FIFO at ``priority`` (0: skip) for thread ``tid`` (0: the caller), else the ``nice``
    value (0: skip). None when done or nothing asked, else what could not be done."""
    failed = []
    if priority > 0:
        try:
            os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(int(priority)))
            return None
        except (OSError, AttributeError, ValueError) as exc:
            failed.append(f"SCHED_FIFO priority {priority}: {exc}")
    if nice != 0:
        try:
            os.setpriority(os.PRIO_PROCESS, tid or threading.get_native_id(), int(nice))
            return None if not failed else f"{failed[0]}; nice {nice} instead"
        except (OSError, AttributeError, ValueError) as exc:
            failed.append(f"nice {nice}: {exc}")
    return "; ".join(failed) or None


def raise_thread_priority(priority: int, nice: int) -> str | None:
    """Give the calling thread the real-time policy SCHED_FIFO at ``priority`` (1-99; 0: skip),
    else (not permitted: no root, no CAP_SYS_NICE, no rtprio limit) a ``nice`` value (-20..19;
    0: skip). None when done (or nothing asked), else what could not be done (a warning)."""
    return _raise(0, priority, nice)


def raise_process_priority(priority: int, nice: int) -> str | None:
    """``raise_thread_priority`` for every thread of this process now (its middleware's receive
    threads too: a goal reaches the process through them). None when done, else the first
    thread's problem (a warning)."""
    tasks = sorted(os.listdir("/proc/self/task")) if os.path.isdir("/proc/self/task") else []
    problems = [p for p in (_raise(int(t), priority, nice) for t in tasks) if p]
    return problems[0] if problems else None
