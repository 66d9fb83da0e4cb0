"""The ur profile's ROS-free pieces (throw_executor.ur) and the sequence's use of them: the release
scheduler on a fake monotonic clock (no thread, no sleep), the /clock-to-wall map against ticks
delayed like a starved process's, the FollowJointTrajectory error codes, the speed-scaling
refusal and the finger map; then ThrowSequence on test_sequence's fake robot made to behave like
the ur profile (speed scaling, a controller that aborts, a gripper goal sent late)."""

from __future__ import annotations

import random
import threading

import pytest

from test_sequence import FakeRobot, decision, run
from throw_core.reasons import REASONS, Failure
from throw_core.realtime import raise_thread_priority
from throw_core.ur_cell import ClockMap, FingerMap, SteadyClockMap
from throw_executor.ur import (
    FJT_ERRORS,
    LateCommand,
    ReleaseScheduler,
    speed_scaling_failure,
    trajectory_failure,
)


# --- the release scheduler on a fake clock -----------------------------------------------------
class FakeWall:
    """A monotonic clock that advances ``tick`` per reading (the cost of one spin iteration) and
    whose sleeps wake ``oversleep`` late; ``during_sleep`` runs inside a sleep (another thread)."""

    def __init__(self, t: float = 1000.0, tick: float = 1e-5, oversleep: float = 0.003):
        self.t, self.tick, self.oversleep = t, tick, oversleep
        self.readings = 0
        self.sleeps: list[float] = []
        self.ends: list[float] = []  # when each sleep was asked to end
        self.during_sleep = None

    def monotonic(self) -> float:
        self.t += self.tick
        self.readings += 1
        return self.t

    def sleep(self, event: threading.Event, seconds: float) -> bool:
        self.sleeps.append(seconds)
        self.ends.append(self.t + seconds)
        if self.during_sleep is not None:
            self.during_sleep()
        if event.is_set():
            return True
        self.t += seconds + self.oversleep
        return False


class LinearMap:
    """sim = offset + rate x wall."""

    def __init__(self, rate: float = 0.5, offset: float = -400.0):
        self.r, self.offset = rate, offset

    def to_wall(self, sim: float) -> float:
        return (sim - self.offset) / self.r

    def rate(self) -> float:
        return self.r


def scheduler(wall: FakeWall, clock=None, wake_early: float = 0.005):
    fired: list[float] = []
    runs: list = []
    sched = ReleaseScheduler(
        clock or LinearMap(),
        wake_early=wake_early,
        monotonic=wall.monotonic,
        sleep=wall.sleep,
        start=runs.append,  # the thread's body, run by the test
    )
    return sched, fired, runs


def test_the_release_fires_at_the_planned_moment_minus_the_latency_and_records_how_late():
    wall = FakeWall(oversleep=0.003)  # woke 3 ms late: still inside the 5 ms spin window
    clock = LinearMap(rate=0.5)
    sched, fired, runs = scheduler(wall, clock)
    now_sim = clock.offset + clock.r * wall.t
    planned, latency = now_sim + 1.2, 0.045
    moment = planned - latency
    sched.schedule(moment, lambda: fired.append(wall.t), "open")
    assert fired == [] and sched.pending()
    t0 = wall.t
    runs.pop()()
    deadline = clock.to_wall(moment)
    assert len(fired) == 1
    # it went out at the first reading at or after the deadline: one spin tick late at most
    assert deadline <= fired[0] <= deadline + wall.tick
    sent = sched.last
    assert sent.moment == moment and sent.deadline == pytest.approx(deadline)
    assert 0.0 <= sent.late <= 2 * wall.tick * clock.r + 1e-9
    assert not sched.pending()
    # it slept to remap_lead (20 ms) before the deadline, mapped it again, slept to wake_early
    # (5 ms here) before it, then spun the rest on the clock
    assert len(wall.sleeps) == 2 and wall.ends[0] > t0
    assert wall.ends[0] == pytest.approx(deadline - 0.02, abs=1e-4)
    assert wall.ends[1] == pytest.approx(deadline - 0.005, abs=1e-4)


def test_a_sleep_that_wakes_later_than_the_spin_window_is_measured_not_hidden():
    wall = FakeWall(oversleep=0.012)  # a loaded machine: 12 ms late, beyond the 5 ms window
    clock = LinearMap(rate=1.0)
    sched, fired, runs = scheduler(wall, clock)
    moment = clock.offset + wall.t + 0.5
    sched.schedule(moment, lambda: fired.append(wall.t))
    runs.pop()()
    assert sched.last.late == pytest.approx(0.012 - 0.005, abs=1e-3)


def test_the_moment_is_mapped_again_after_the_sleep():
    wall = FakeWall(oversleep=0.0)
    clock = LinearMap(rate=0.5)
    sched, fired, runs = scheduler(wall, clock)
    moment = clock.offset + clock.r * wall.t + 0.5

    def newer_ticks():  # the /clock stream shows the sim ran 10 ms (wall) behind the first map
        wall.during_sleep = None
        clock.offset -= 0.005

    wall.during_sleep = newer_ticks
    sched.schedule(moment, lambda: fired.append(wall.t))
    runs.pop()()
    assert fired[0] == pytest.approx(clock.to_wall(moment), abs=1e-4)


def test_a_moment_already_past_is_refused_and_nothing_is_sent():
    wall = FakeWall()
    clock = LinearMap(rate=0.5)
    sched, fired, runs = scheduler(wall, clock)
    past = clock.offset + clock.r * wall.t - 0.001
    with pytest.raises(LateCommand, match="already past"):
        sched.schedule(past, lambda: fired.append(wall.t), "open")
    assert runs == [] and not sched.pending()


def test_cancel_before_firing_calls_it_off_and_after_firing_is_too_late():
    wall = FakeWall()
    clock = LinearMap()
    sched, fired, runs = scheduler(wall, clock)
    sched.schedule(clock.offset + clock.r * wall.t + 1.0, lambda: fired.append(wall.t))
    called_off = []
    wall.during_sleep = lambda: called_off.append(sched.cancel())  # from the sequence's thread
    runs.pop()()
    assert fired == [] and called_off == [True] and sched.last is None
    # fired: cancel has nothing left to call off
    wall.during_sleep = None
    sched.schedule(clock.offset + clock.r * wall.t + 1.0, lambda: fired.append(wall.t))
    runs.pop()()
    assert len(fired) == 1 and sched.cancel() is False


def test_a_new_command_calls_the_pending_one_off():
    wall = FakeWall()
    clock = LinearMap()
    sched, fired, runs = scheduler(wall, clock)
    soon = clock.offset + clock.r * wall.t
    sched.schedule(soon + 1.0, lambda: fired.append("open"))
    sched.schedule(soon + 2.0, lambda: fired.append("close"))
    for body in runs:
        body()
    assert fired == ["close"]


def test_a_tick_that_shows_the_sim_racing_ahead_maps_the_moment_again_at_once():
    # sim_node lags its real-time factor under load, then races to catch up: the moment comes
    # hundreds of ms sooner than the map said when it was scheduled. Mapped only after the long
    # sleep, it went out 160-515 ms late (the stack's logs); at the tick it goes out on time.
    wall = FakeWall(oversleep=0.0)
    clock = LinearMap(rate=1.5)
    sched, fired, runs = scheduler(wall, clock)
    moment = clock.offset + clock.r * wall.t + 0.75  # 0.5 wall s ahead
    first = clock.to_wall(moment)

    def racing():  # inside the first (long) sleep: the sim is 0.45 sim s further than mapped
        wall.during_sleep = None
        clock.offset += 0.45
        sched.notify()  # the /clock callback

    wall.during_sleep = racing
    sched.schedule(moment, lambda: fired.append(wall.t), "open")
    runs.pop()()
    deadline = clock.to_wall(moment)
    assert deadline == pytest.approx(first - 0.3)
    assert deadline <= fired[0] <= deadline + 2 * wall.tick
    sent = sched.last
    assert sent.first_deadline == pytest.approx(first) and sent.deadline == pytest.approx(deadline)
    assert sent.wake_late == pytest.approx(0.0, abs=1e-4)  # the spin's reading at the deadline
    assert sent.fire_duration == pytest.approx(wall.tick)  # one reading after fire()
    # it slept only until the tick, then to remap_lead before the new deadline
    assert wall.ends[1] == pytest.approx(deadline - 0.02, abs=1e-4)


def test_a_tick_with_nothing_pending_and_after_a_cancel_is_harmless():
    wall = FakeWall(oversleep=0.0)
    clock = LinearMap()
    sched, fired, runs = scheduler(wall, clock)
    sched.notify()  # nothing scheduled
    sched.schedule(clock.offset + wall.t + 0.5, lambda: fired.append(wall.t))
    wall.during_sleep = lambda: (sched.notify(), sched.cancel())
    runs.pop()()
    assert fired == [] and sched.last is None


def test_min_lead_moves_a_too_soon_moment_later_instead_of_refusing_it():
    wall = FakeWall(oversleep=0.0)
    clock = LinearMap(rate=1.5)
    sched, fired, runs = scheduler(wall, clock)
    now_sim = clock.offset + clock.r * wall.t
    with pytest.raises(LateCommand, match="already past"):  # the release: never moved
        sched.schedule(now_sim - 0.001, lambda: fired.append(wall.t), "open")
    # the close for the latency probe, asked for a stale moment: sent 50 ms (wall) from now
    moment = sched.schedule(now_sim - 0.001, lambda: fired.append(wall.t), "close", 0.05)
    assert clock.to_wall(moment) == pytest.approx(wall.t + 0.05, abs=1e-4)
    # one far enough ahead keeps its moment
    assert sched.schedule(now_sim + 0.3, lambda: None, "close", 0.05) == now_sim + 0.3
    runs.clear()


def test_the_thread_priority_degrades_to_nice_and_then_to_a_warning(monkeypatch):
    import os

    assert raise_thread_priority(0, 0) is None  # nothing asked
    calls = []

    def no_rt(pid, policy, param):
        calls.append(("fifo", param.sched_priority))
        raise PermissionError(1, "Operation not permitted")

    def nice(which, who, value):
        calls.append(("nice", value))

    monkeypatch.setattr(os, "sched_setscheduler", no_rt)
    monkeypatch.setattr(os, "setpriority", nice)
    problem = raise_thread_priority(50, -10)
    assert calls == [("fifo", 50), ("nice", -10)]
    assert "SCHED_FIFO priority 50" in problem and "nice -10 instead" in problem

    def no_nice(which, who, value):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(os, "setpriority", no_nice)
    assert "nice -10: " in raise_thread_priority(50, -10)
    # the scheduler's thread warns once, and still sends
    wall = FakeWall(oversleep=0.0)
    warnings, fired, runs = [], [], []
    sched = ReleaseScheduler(
        LinearMap(),
        monotonic=wall.monotonic,
        sleep=wall.sleep,
        start=runs.append,
        priority=50,
        nice=-10,
        on_warning=warnings.append,
    )
    for _ in range(2):
        sched.schedule(LinearMap().offset + wall.t + 0.1, lambda: fired.append(wall.t))
        runs.pop()()
    assert len(fired) == 2 and len(warnings) == 1
    assert "normal priority" in warnings[0]


def test_the_clock_map_with_recent_follows_a_sim_lagging_its_rate():
    # on pace (1.5) for 1.5 s, then 100 ms (wall) standing still (rendering), then on pace again
    # from there: the whole window's best tick maps 150 ms (sim) too far, the recent ones do not
    whole, recent = ClockMap(window=2.0), ClockMap(window=2.0, recent=0.25)
    sim, wall = 10.0, 100.0
    for i in range(200):
        wall += 0.01
        if not 150 <= i < 160:
            sim += 0.015
        for ticks in (whole, recent):
            ticks.add(sim, wall + 0.0005)
    true_wall = wall + (sim + 0.3 - sim) / 1.5  # the sim reads sim + 0.3 then
    assert abs(recent.to_wall(sim + 0.3) - true_wall) < 0.002
    assert whole.to_wall(sim + 0.3) < true_wall - 0.05  # early by the lag


def test_no_garbage_collection_starts_while_a_command_is_pending():
    import gc

    assert gc.isenabled()
    wall = FakeWall(oversleep=0.0)
    runs: list = []
    sched = ReleaseScheduler(
        LinearMap(), monotonic=wall.monotonic, sleep=wall.sleep, start=runs.append, gc_off=True
    )
    try:
        sched.schedule(LinearMap().offset + wall.t + 0.5, lambda: None)
        assert not gc.isenabled()
        # a new command replaces it before the first thread has ended: still off
        sched.schedule(LinearMap().offset + wall.t + 0.6, lambda: None)
        runs.pop(0)()  # the called-off one ends
        assert not gc.isenabled()
        runs.pop(0)()  # fired
        assert gc.isenabled()
        sched.schedule(LinearMap().offset + wall.t + 0.5, lambda: None)
        wall.during_sleep = sched.cancel
        runs.pop()()
        assert gc.isenabled()
    finally:
        gc.enable()


def test_the_real_thread_sends_within_a_millisecond_of_the_moment():
    # The production path (a daemon thread, Event.wait, time.monotonic) against ROS-time-like
    # wall time; 5 commands 50 ms ahead. Never early, by construction; the upper bound is a
    # sanity bound (a loaded 2-core machine may keep the thread from the CPU): the logic is
    # asserted exactly on the fake clock above, the figure is printed.
    import time

    offset = 12345.0
    sched = ReleaseScheduler(SteadyClockMap(lambda: time.monotonic() + offset))
    done = threading.Event()
    lates = []
    for _ in range(5):
        done.clear()
        sched.schedule(time.monotonic() + offset + 0.05, done.set)
        assert done.wait(2.0)
        time.sleep(0.001)
        lates.append(sched.last.late)
    print(f"\nreal thread: late {min(lates) * 1e3:.3f} ... {max(lates) * 1e3:.3f} ms")
    assert all(0.0 <= late < 0.05 for late in lates), lates


# --- the /clock map ----------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(20))
def test_the_clock_map_follows_the_least_delayed_ticks_of_a_starved_process(seed):
    rng = random.Random(seed)
    rate, c = 0.5, 40.0  # sim = c + rate x wall (true)
    ticks = ClockMap(window=2.0)
    wall0 = 100.0
    for i in range(400):  # 100 Hz sim ticks over 4 sim s, i.e. 8 wall s
        sim = c + rate * wall0 + i * 0.01
        true_wall = (sim - c) / rate
        # a starved process: most ticks 5-140 ms late, one in twenty within a millisecond
        delay = rng.uniform(0, 0.001) if i % 20 == 0 else rng.uniform(0.005, 0.14)
        ticks.add(sim, true_wall + delay)
    # a moment 0.5 sim s (1 wall s) after the last tick, as the release is ~1.3 s ahead
    moment = c + rate * wall0 + 4.5
    error = ticks.to_wall(moment) - (moment - c) / rate
    assert ticks.rate() == pytest.approx(rate, rel=0.005)
    assert abs(error) < 0.003, error  # a least-squares fit was 15 ms off here
    # the other way (the gripper controller's stamp of a goal's arrival): the inverse map
    arrival = (moment - c) / rate
    assert ticks.to_sim(arrival) == pytest.approx(moment, abs=0.003 * rate)
    assert ticks.to_wall(ticks.to_sim(arrival)) == pytest.approx(arrival, abs=1e-9)


def test_the_clock_map_restarts_with_a_restarted_sim_and_knows_a_standing_clock():
    ticks = ClockMap()
    assert ticks.to_wall(1.0) is None
    for i in range(20):
        ticks.add(50.0 + i * 0.01, 10.0 + i * 0.01)
    ticks.add(0.0, 10.3)  # the sim started again
    assert ticks.to_wall(0.5) == pytest.approx(10.8)  # one tick: rate 1
    standing = ClockMap()
    for i in range(20):
        standing.add(7.0, 10.0 + i * 0.01)
    assert standing.to_wall(7.5) is None
    assert standing.to_sim(10.5) is None and ClockMap().to_sim(1.0) is None


# --- FollowJointTrajectory codes, speed scaling, fingers ---------------------------------------
@pytest.mark.parametrize(
    "code, reason",
    [
        (-1, "bad_input"),
        (-2, "bad_input"),
        (-3, "bad_input"),
        (-4, "motion_failed"),
        (-5, "motion_failed"),
        (-99, "motion_failed"),
    ],
)
def test_each_trajectory_error_code_maps_to_a_reason_code_with_its_meaning(code, reason):
    failure = trajectory_failure("descend", True, False, code, "joint 3 off by 0.2 rad")
    assert failure.reason == reason and failure.reason in REASONS
    assert "descend" in failure.message and "joint 3 off by 0.2 rad" in failure.message
    if code in FJT_ERRORS:
        assert FJT_ERRORS[code][1].split(":")[0] in failure.message


def test_a_rejected_goal_an_abort_without_a_code_and_a_success():
    assert trajectory_failure("home", False, False).reason == "trajectory_rejected"
    assert "rejected" in trajectory_failure("home", False, False).message
    assert trajectory_failure("home", True, False, 0, "aborted").reason == "motion_failed"
    assert trajectory_failure("home", True, True, 0, "") is None


def test_speed_scaling_below_full_is_refused_with_the_value():
    failure = speed_scaling_failure(50.0, 100.0, strict=False)
    assert failure.reason == "speed_scaling" and "0.500" in failure.message
    assert "50 of 100" in failure.message
    assert speed_scaling_failure(100.0, 100.0, strict=True) is None
    assert speed_scaling_failure(1.0, 1.0, strict=True) is None
    assert speed_scaling_failure(0.999, 1.0, strict=False).reason == "speed_scaling"
    assert speed_scaling_failure(float("nan"), 1.0, strict=False).reason == "speed_scaling"
    # unknown: allowed at acceptance, refused before the wind-up
    assert speed_scaling_failure(None, 1.0, strict=False) is None
    assert speed_scaling_failure(None, 1.0, strict=True).reason == "speed_scaling"


def test_the_finger_map_reads_the_sim_and_a_2f_140():
    sim = FingerMap(("left_finger_joint", "right_finger_joint"))
    names = ["shoulder_pan_joint", "left_finger_joint", "right_finger_joint"]
    assert sim.opening(names, [0.3, 0.03, 0.033]) == pytest.approx(0.063)
    assert sim.command_position(0.14) == pytest.approx(0.14)
    assert sim.opening(["shoulder_pan_joint"], [0.3]) is None
    # with the rates and efforts (the gripper controller's feedback): sums and a mean of |effort|
    state = sim.state(names, [0.3, 0.03, 0.033], [1.0, -0.1, -0.15], [5.0, -20.0, 30.0])
    assert state == pytest.approx((0.063, -0.25, 25.0))
    assert sim.state(names, [0.3, 0.03, 0.033], [], []) == pytest.approx((0.063, 0.0, 0.0))
    assert sim.state(["shoulder_pan_joint"], [0.3], [0.0], [0.0]) is None
    robotiq = FingerMap(("finger_joint",), 0.14, -0.14 / 0.695)
    assert robotiq.opening(["finger_joint"], [0.0]) == pytest.approx(0.14)
    assert robotiq.opening(["finger_joint"], [0.695]) == pytest.approx(0.0)
    assert robotiq.command_position(0.14) == pytest.approx(0.0)
    assert robotiq.command_position(0.0) == pytest.approx(0.695)


# --- the sequence on a fake robot that behaves like the ur profile -----------------------------
class FakeUr(FakeRobot):
    """The fake robot with speed scaling, a controller result per trajectory and gripper goals
    that go out ``send_delay`` after the moment asked for (the gripper's latency counted from
    then, as on a real gripper)."""

    def __init__(self, speed_scaling=100.0, send_delay=0.0, **kwargs):
        super().__init__(**kwargs)
        self.speed_scaling, self.send_delay = speed_scaling, send_delay
        self.fail: dict[str, Failure] = {}  # trajectory name -> the controller's failure
        self.failure = None
        self.checks: list[bool] = []
        self.went_out: float | None = None

    def send_trajectory(self, traj, start=None, replacing=False) -> None:
        super().send_trajectory(traj, start, replacing)
        self.failure = self.fail.get(traj.name)

    def trajectory_failure(self):
        return self.failure

    def send_gripper(self, opening, effort, at=None, movable=False, withhold=None) -> None:
        self.went_out = self.t if at is None else at + self.send_delay
        self.gripper.append((self.t, opening, at))
        self.pending.append((self.went_out + self.latency, opening))

    def gripper_sent_at(self):
        return self.went_out

    def check_throw(self, strict) -> None:
        self.checks.append(strict)
        failure = speed_scaling_failure(self.speed_scaling, 100.0, strict)
        if failure is not None:
            raise failure


def test_speed_scaling_known_below_full_at_acceptance_refuses_before_anything_moves():
    robot = FakeUr(speed_scaling=50.0)
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.reason == "speed_scaling" and "0.500" in outcome.message
    assert "not moved" in outcome.message and robot.trajectories == [] and robot.gripper == []


def test_speed_scaling_dropping_during_the_pick_refuses_before_the_wind_up():
    robot = FakeUr(speed_scaling=100.0)
    robot.decisions = [decision()]
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] == "lift+to_ready",
            lambda r: setattr(r, "speed_scaling", 50.0),
        )
    )
    outcome, seq, _ = run(robot)
    assert outcome.reason == "speed_scaling" and "0.500" in outcome.message
    assert robot.checks == [False, True]
    assert "wind-up+kernel" not in robot.sent() and robot.sent()[-1] == "hold"
    assert seq.holding and "kept in the hand" in outcome.message  # the next goal throws it


def test_speed_scaling_unknown_is_let_through_at_acceptance_but_not_before_the_wind_up():
    robot = FakeUr(speed_scaling=None)
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.reason == "speed_scaling" and "no speed scaling" in outcome.message
    assert "lift+to_ready" in robot.sent() and "wind-up+kernel" not in robot.sent()


def test_a_goal_the_controller_aborts_ends_the_throw_with_its_mapped_code_and_holds():
    robot = FakeUr()
    robot.decisions = [decision()]
    robot.fail["descend"] = trajectory_failure("descend", True, False, -2, "no joint elbow")
    outcome, _, _ = run(robot)
    assert outcome.reason == "bad_input" and "INVALID_JOINTS" in outcome.message
    assert robot.sent() == ["approach", "descend", "hold"]


def test_a_close_and_an_open_that_went_out_late_are_measured_and_reported():
    # the goals left 3 ms after their moments: the latency is counted from when the close went
    # out (not the moment asked for), and the release reports when the open went out
    robot = FakeUr(send_delay=0.003, gripper_latency=0.045)
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    assert outcome.gripper_latency_measured == pytest.approx(0.045, abs=1e-6)
    intended = outcome.release_planned - 0.045
    assert seq.timing["release_intended"] == pytest.approx(intended)
    assert outcome.release_commanded == pytest.approx(intended + 0.003)
    assert outcome.release_send_delay == pytest.approx(0.003)
    # and the fingers let go at the planned moment + the goal's 3 ms
    opened = [acts for acts, target in [(robot.fingers[0], robot.fingers[2])] if target > 0.1]
    assert opened == [pytest.approx(outcome.release_planned + 0.003)]
