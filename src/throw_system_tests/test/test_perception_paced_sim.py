"""The one-process harness's pace (PerceptionPacedSim) on fakes and a scripted wall clock: the
sim's clock is held while perception trails its frames by more than the limit, never longer
than the hold limit, and its pacing restarts from where the hold ended."""

from types import SimpleNamespace

import pytest

from throw_system_tests import one_process_stack as harness
from throw_system_tests.one_process_stack import (
    PERCEPTION_HOLD_MAX,
    PERCEPTION_LAG_MAX,
    PerceptionPacedSim,
)


class FakeSim:
    def __init__(self):
        self.runner = SimpleNamespace(time=10.0)
        self.timer = SimpleNamespace(callback=self._tick)
        self.wall_origin, self.sim_origin = 0.0, 0.0
        self.ticks, self.frames = 0, []

    def _tick(self):
        self.ticks += 1
        self.runner.time += 0.01

    def _publish_frame(self, captured, colour, depth):
        self.frames.append(captured)


@pytest.fixture
def paced(monkeypatch):
    wall = [100.0]
    monkeypatch.setattr(harness.time, "monotonic", lambda: wall[0])
    sim, perception = FakeSim(), SimpleNamespace(last_update=None)
    return PerceptionPacedSim(sim, perception), sim, perception, wall


def test_the_sim_steps_while_perception_keeps_up_and_every_frame_is_still_published(paced):
    pace, sim, perception, _ = paced
    assert sim.timer.callback == pace.tick
    sim._publish_frame(10.0, b"c", b"d")  # the sim's own call goes through the wrapper
    assert sim.frames == [10.0] and pace.last_frame == 10.0
    perception.last_update = 10.0 - PERCEPTION_LAG_MAX  # at the limit: not behind it
    sim.timer.callback()
    assert sim.ticks == 1 and pace.holds == 0


def test_no_hold_before_perception_has_processed_a_frame_or_after_time_went_back(paced):
    pace, sim, perception, _ = paced
    pace.publish_frame(10.0, b"", b"")
    pace.tick()
    assert sim.ticks == 1  # nothing processed yet (a starting perception)
    perception.last_update = 50.0  # an earlier episode's frame: the sim restarted
    pace.tick()
    assert sim.ticks == 2 and pace.behind() == 0.0


def test_a_lagging_perception_holds_the_clock_and_the_pace_restarts_from_the_hold(paced):
    pace, sim, perception, wall = paced
    pace.publish_frame(10.0, b"", b"")
    perception.last_update = 10.0 - 2 * PERCEPTION_LAG_MAX
    for _ in range(3):
        wall[0] += 0.05
        pace.tick()
    assert sim.ticks == 0 and pace.holds == 1  # one hold, however many ticks it spans
    assert (sim.wall_origin, sim.sim_origin) == (wall[0], sim.runner.time)
    perception.last_update = 10.0  # caught up
    pace.tick()
    assert sim.ticks == 1
    perception.last_update = 10.0 - 2 * PERCEPTION_LAG_MAX  # behind again: a second hold
    pace.tick()
    assert sim.ticks == 1 and pace.holds == 2


def test_a_hold_ends_after_its_wall_limit_so_a_lost_frame_cannot_stop_the_clock(paced):
    pace, sim, perception, wall = paced
    pace.publish_frame(10.0, b"", b"")  # never processed: lost on the way
    perception.last_update = 9.0
    pace.tick()
    wall[0] += PERCEPTION_HOLD_MAX - 0.01
    pace.tick()
    assert sim.ticks == 0
    wall[0] += 0.02
    pace.tick()
    pace.tick()
    assert sim.ticks == 2 and pace.holds == 1
