"""The demo waits for its recorder's subscriptions before the first throw (bag_recorder), on a
fake clock: each poll's sleep moves it on, and the recorder's log grows at set times."""

from throw_bringup.bag_recorder import IMAGE_TOPICS, wait_subscribed


def _line(topic):
    return f"[INFO] [0.0] [rosbag2_recorder]: Subscribed to topic '{topic}'\n"


class FakeClock:
    """Monotonic seconds that only ``sleep`` advances; ``writes`` (time, path, text) happen when
    the clock passes their time."""

    def __init__(self, writes=()):
        self.t, self.writes, self.slept = 0.0, sorted(writes, key=lambda w: w[0]), []

    def __call__(self):
        return self.t

    def sleep(self, seconds):
        self.slept.append(seconds)
        self.t += seconds
        while self.writes and self.writes[0][0] <= self.t:
            _, path, text = self.writes.pop(0)
            path.write_text(path.read_text() + text)


def test_it_returns_once_the_newest_start_subscribed_to_every_image_topic_then_settles(tmp_path):
    log = tmp_path / "bag_record.log"
    # an earlier start had them all; the newest one only the first, the second comes at 0.3 s
    log.write_text(
        "=== old started\n"
        + "".join(_line(t) for t in IMAGE_TOPICS)
        + "=== new started\n"
        + _line(IMAGE_TOPICS[0])
    )
    clock = FakeClock([(0.3, log, _line(IMAGE_TOPICS[1]))])
    assert wait_subscribed(log, timeout=10.0, settle=1.0, poll=0.1, clock=clock, sleep=clock.sleep)
    # not satisfied by the old start's lines: it polled until the line came, then settled
    assert clock.slept[-1] == 1.0 and sum(clock.slept[:-1]) >= 0.3 - 1e-9
    assert clock.t < 0.3 + 0.1 + 1.0 + 1e-9


def test_it_gives_up_after_the_timeout_without_the_subscriptions(tmp_path):
    log = tmp_path / "bag_record.log"
    log.write_text("=== started\n" + _line("/clock"))
    clock = FakeClock()
    assert not wait_subscribed(log, timeout=3.0, poll=0.2, clock=clock, sleep=clock.sleep)
    assert 3.0 - 1e-9 <= clock.t < 3.0 + 0.2 + 1e-9
    clock = FakeClock()
    missing = tmp_path / "missing.log"
    assert not wait_subscribed(missing, timeout=1.0, poll=0.2, clock=clock, sleep=clock.sleep)
