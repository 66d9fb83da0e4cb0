"""The one-process harness's pace (PerceptionPacedSim, the sim's ``hold_clock``) on fakes and a
scripted wall clock: the clock is held while perception trails the sim's last frame by more than
the limit, and never longer than the hold limit. (The hold itself, no step and the pacing
re-based, is sim_node's: test_sim_node.)"""

from types import SimpleNamespace

import pytest

from throw_system_tests import one_process_stack as harness
from throw_system_tests.one_process_stack import (
    PERCEPTION_HOLD_MAX,
    PERCEPTION_LAG_MAX,
    PerceptionPacedSim,
)


@pytest.fixture
def paced(monkeypatch):
    wall = [100.0]
    monkeypatch.setattr(harness.time, "monotonic", lambda: wall[0])
    sim = SimpleNamespace(last_frame_stamp=None, hold_clock=None)
    perception = SimpleNamespace(last_update=None)
    return PerceptionPacedSim(sim, perception), sim, perception, wall


def test_it_is_the_sims_hold_and_holds_nothing_while_perception_keeps_up(paced):
    pace, sim, perception, _ = paced
    assert sim.hold_clock is pace
    sim.last_frame_stamp = 10.0
    perception.last_update = 10.0 - PERCEPTION_LAG_MAX  # at the limit: not behind it
    assert not pace() and pace.holds == 0


def test_no_hold_before_perception_has_processed_a_frame_or_after_time_went_back(paced):
    pace, sim, perception, _ = paced
    sim.last_frame_stamp = 10.0
    assert not pace()  # nothing processed yet (a starting perception)
    perception.last_update = 50.0  # an earlier episode's frame: the sim restarted
    assert not pace() and pace.behind() == 0.0


def test_a_lagging_perception_holds_the_clock_once_however_many_ticks(paced):
    pace, sim, perception, wall = paced
    sim.last_frame_stamp = 10.0
    perception.last_update = 10.0 - 2 * PERCEPTION_LAG_MAX
    for _ in range(3):
        wall[0] += 0.05
        assert pace()
    assert pace.holds == 1  # one hold, however many ticks it spans
    perception.last_update = 10.0  # caught up
    assert not pace()
    perception.last_update = 10.0 - 2 * PERCEPTION_LAG_MAX  # behind again: a second hold
    assert pace() and pace.holds == 2


def test_a_hold_ends_after_its_wall_limit_so_a_lost_frame_cannot_stop_the_clock(paced):
    pace, sim, perception, wall = paced
    sim.last_frame_stamp = 10.0  # never processed: lost on the way
    perception.last_update = 9.0
    assert pace()
    wall[0] += PERCEPTION_HOLD_MAX - 0.01
    assert pace()
    wall[0] += 0.02
    assert not pace() and not pace() and pace.holds == 1
    perception.last_update = 9.5  # a new frame processed, still behind: a new hold may start
    assert pace() and pace.holds == 2
