"""Publisher in a separate OS process, subscriber here, over DDS (waits for matching)."""

from __future__ import annotations

from pathlib import Path

import pytest
from msg_samples import differences, filled, message_class
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from ros_fixtures import finish_helper, spin_until, start_helper

HELPER = Path(__file__).parent / "helpers" / "publish_sample.py"


@pytest.mark.parametrize("type_name", ["CycleReport", "SplineTrajectory"])
def test_message_from_another_process(type_name: str, make_node, ros_executor) -> None:
    cls = message_class(type_name)
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    received: list[object] = []
    topic = f"/test/multi/{type_name.lower()}"
    make_node("multi_listener").create_subscription(cls, topic, received.append, qos)

    proc = start_helper(HELPER, type_name, topic)
    try:
        # The helper exits by itself once our subscription acknowledged the message.
        spin_until(ros_executor, lambda: proc.poll() is not None, 25.0)
    finally:
        rc, out, err = finish_helper(proc)
    assert received, f"nothing arrived; helper rc {rc}, stderr: {err[-2000:]}"
    assert differences(filled(cls), received[0]) == []
    assert rc == 0, err[-2000:]
    assert out.strip() == f"published {type_name}"
