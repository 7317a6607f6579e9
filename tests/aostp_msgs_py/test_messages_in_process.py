"""Two nodes in one process: every custom message type, every field, through the executor."""

from __future__ import annotations

import pytest
from msg_samples import CUSTOM_MESSAGES, differences, filled, message_class
from rclpy.qos import QoSProfile, ReliabilityPolicy
from ros_fixtures import spin_until


@pytest.mark.parametrize("type_name", CUSTOM_MESSAGES)
def test_every_field_arrives(type_name: str, make_node, ros_executor) -> None:
    cls = message_class(type_name)
    sent = filled(cls)
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    talker = make_node("talker")
    listener = make_node("listener")
    received: list[object] = []
    topic = f"/test/{type_name.lower()}"
    listener.create_subscription(cls, topic, received.append, qos)
    publisher = talker.create_publisher(cls, topic, qos)

    assert spin_until(ros_executor, lambda: publisher.get_subscription_count() > 0, 5.0)
    publisher.publish(sent)
    assert spin_until(ros_executor, lambda: bool(received), 5.0), "no message arrived"
    assert differences(sent, received[0]) == []
    assert received[0] == sent


def test_sample_messages_are_fully_distinct() -> None:
    """The filler really sets every field: no field keeps its default value."""
    for type_name in CUSTOM_MESSAGES:
        cls = message_class(type_name)
        changed = differences(cls(), filled(cls))
        assert len(changed) >= len(cls.get_fields_and_field_types()), type_name
