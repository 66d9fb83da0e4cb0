"""The demo waits for its recorder's subscriptions before the first throw (bag_recorder)."""

import threading
import time

from throw_bringup.bag_recorder import IMAGE_TOPICS, wait_subscribed


def _line(topic):
    return f"[INFO] [0.0] [rosbag2_recorder]: Subscribed to topic '{topic}'\n"


def test_it_returns_once_the_newest_start_subscribed_to_every_image_topic(tmp_path):
    log = tmp_path / "bag_record.log"
    # an earlier start had them all; the newest one only the first
    log.write_text("=== old started\n" + "".join(_line(t) for t in IMAGE_TOPICS))
    log.write_text(log.read_text() + "=== new started\n" + _line(IMAGE_TOPICS[0]))

    def later():
        time.sleep(0.3)
        with open(log, "a") as f:
            f.write(_line(IMAGE_TOPICS[1]))

    writer = threading.Thread(target=later)
    start = time.monotonic()
    writer.start()
    assert wait_subscribed(log, timeout=10.0, settle=0.0, poll=0.05)
    writer.join()
    assert time.monotonic() - start >= 0.3  # not satisfied by the old start's lines


def test_it_gives_up_after_the_timeout_without_the_subscriptions(tmp_path):
    log = tmp_path / "bag_record.log"
    log.write_text("=== started\n" + _line("/clock"))
    assert not wait_subscribed(log, timeout=0.3, settle=0.0, poll=0.05)
    assert not wait_subscribed(tmp_path / "missing.log", timeout=0.2, settle=0.0, poll=0.05)
