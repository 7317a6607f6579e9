"""aostp_common.diagnostics: the /diagnostics messages of every node, built in one place."""

from __future__ import annotations

from typing import Any

from aostp_common import topics
from aostp_common.diagnostics import DiagnosticsPublisher, diagnostic_array
from aostp_common.stamps import s_to_stamp


def test_diagnostic_array_has_one_status_with_string_values() -> None:
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    array = diagnostic_array(DiagnosticStatus.WARN, "aostp_checkin: bsm", "malformed BSM #3",
                             hardware_id="checkin",
                             values={"index": 3, "tag_number": "0220123456", "reason": "x"},
                             stamp=s_to_stamp(100.25))
    assert isinstance(array, DiagnosticArray)
    (status,) = array.status
    assert status.level == DiagnosticStatus.WARN
    assert (status.name, status.message, status.hardware_id) == (
        "aostp_checkin: bsm", "malformed BSM #3", "checkin")
    assert [(kv.key, kv.value) for kv in status.values] == [
        ("index", "3"), ("tag_number", "0220123456"), ("reason", "x")]
    assert (array.header.stamp.sec, array.header.stamp.nanosec) == (100, 250_000_000)


def test_level_as_int_and_no_values() -> None:
    from diagnostic_msgs.msg import DiagnosticStatus

    array = diagnostic_array(2, "n", "m")
    assert array.status[0].level == DiagnosticStatus.ERROR
    assert list(array.status[0].values) == []
    assert (array.header.stamp.sec, array.header.stamp.nanosec) == (0, 0)


class _FakeNode:
    """Just what DiagnosticsPublisher uses of a node: a publisher factory and a clock."""

    def __init__(self) -> None:
        self.sent: list[Any] = []
        self.created: list[tuple[Any, str, Any]] = []

    def create_publisher(self, msg_type: Any, topic: str, qos: Any) -> Any:
        self.created.append((msg_type, topic, qos))
        node = self

        class _Pub:
            def publish(self, msg: Any) -> None:
                node.sent.append(msg)

        return _Pub()

    def get_clock(self) -> Any:
        class _Now:
            def to_msg(self) -> Any:
                return s_to_stamp(7.5)

        class _Clock:
            def now(self) -> Any:
                return _Now()

        return _Clock()


def test_publisher_stamps_with_the_node_clock_or_a_given_stamp() -> None:
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    node = _FakeNode()
    diag = DiagnosticsPublisher(node, "aostp_estimator", "estimator")
    ((msg_type, topic, qos),) = node.created
    assert msg_type is DiagnosticArray and topic == topics.DIAGNOSTICS
    assert qos == topics.diagnostics_qos()
    diag.publish(DiagnosticStatus.OK, "fine", {"tag_number": "t1"})
    diag.publish(DiagnosticStatus.WARN, "late", stamp=s_to_stamp(9.0))
    first, second = node.sent
    assert first.header.stamp.sec == 7 and first.header.stamp.nanosec == 500_000_000
    assert first.status[0].name == "aostp_estimator"
    assert first.status[0].hardware_id == "estimator"
    assert second.header.stamp.sec == 9 and second.status[0].message == "late"


def test_publisher_with_its_own_default_stamp() -> None:
    from diagnostic_msgs.msg import DiagnosticStatus

    node = _FakeNode()
    sim_now = [100.002]
    diag = DiagnosticsPublisher(node, "aostp_controller", "manutec_r3",
                                stamp=lambda: s_to_stamp(sim_now[0]))
    sent = diag.publish(DiagnosticStatus.ERROR, "stop", {"tag_number": ""})
    assert node.sent == [sent]
    assert (sent.header.stamp.sec, sent.header.stamp.nanosec) == (100, 2_000_000)
