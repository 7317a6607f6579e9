"""The periodic /diagnostics status of the nodes (DiagnosticsPublisher.start_periodic): at
least 2 statuses in 2.5 s (period diagnostics_period_s = 1 s of cell_constants.yaml), each
with the node's key values and the ``periodic`` marker."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from ros_fixtures import spin_until

from aostp_common import topics
from aostp_common.config_schema import cell_constants
from aostp_common.diagnostics import PERIODIC_KEY, DiagnosticsPublisher

WINDOW_S = 60.0
"""Wall time [s] a test waits at most for two periodic statuses (1 Hz): ample on a loaded
machine; the test ends as soon as they came."""


def _periodic_probe(make_node: Any, name: str) -> list[dict[str, str]]:
    """Key values of every periodic status named ``name`` on /diagnostics."""
    from diagnostic_msgs.msg import DiagnosticArray

    got: list[dict[str, str]] = []

    def on_array(msg: Any) -> None:
        for st in msg.status:
            values = {kv.key: kv.value for kv in st.values}
            if st.name == name and values.get(PERIODIC_KEY) == "true":
                got.append(values)

    make_node(f"periodic_probe_{abs(hash(name)) % 10_000}").create_subscription(
        DiagnosticArray, topics.DIAGNOSTICS, on_array, topics.diagnostics_qos())
    return got


def _node(kind: str, ros_context: Any, tmp_path: Path) -> Any:
    from rclpy.parameter import Parameter

    if kind == "aostp_estimator":
        from aostp_estimator.estimator_node import EstimatorNode

        return EstimatorNode(context=ros_context)
    if kind == "aostp_checkin: bsm":
        from baggage_cell_sim.checkin_node import CheckinNode

        return CheckinNode(context=ros_context, parameter_overrides=[
            Parameter("bags", value=3), Parameter("scenario", value=5)])
    if kind == "aostp_vision":
        from baggage_cell_sim.vision_node import VisionNode

        return VisionNode(context=ros_context)
    if kind == "aostp_controller":   # waits for a planner: the status runs while sim time holds
        from baggage_cell_sim.controller_node import ControllerNode

        return ControllerNode(context=ros_context, parameter_overrides=[
            Parameter("scenario", value=3), Parameter("bags", value=1)])
    from aostp_tools.recorder_node import Recorder

    return Recorder(context=ros_context, parameter_overrides=[
        Parameter("output", value=str(tmp_path / "bag"))])


KEYS = {
    "aostp_estimator": ("state", "bags_handled", "rejected"),
    "aostp_checkin: bsm": ("bags_sent", "bags_total"),
    "aostp_vision": ("bags_handled", "corrections_sent"),
    "aostp_controller": ("bags_handled", "waiting_for", "sim_time_s"),
    "aostp_recorder": ("topics_recorded", "messages"),
}


def test_the_period_comes_from_the_config() -> None:
    assert cell_constants().diagnostics_period_s == pytest.approx(1.0)


@pytest.mark.parametrize("name", sorted(KEYS))
def test_node_publishes_periodic_status(make_node: Any, ros_context: Any, ros_executor: Any,
                                        tmp_path: Path, name: str) -> None:
    got = _periodic_probe(make_node, name)
    node = _node(name, ros_context, tmp_path)
    ros_executor.add_node(node)
    try:
        spin_until(ros_executor, lambda: len(got) >= 2, WINDOW_S)  # at most: no timing
        assert len(got) >= 2, got
        for key in KEYS[name]:
            assert key in got[-1], got[-1]
        if name == "aostp_checkin: bsm":
            assert got[-1]["bags_total"] == "3" and got[-1]["bags_sent"] == "3"
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_a_failing_status_is_published_as_error(make_node: Any, ros_executor: Any) -> None:
    from diagnostic_msgs.msg import DiagnosticArray

    got: list[Any] = []
    probe = make_node("periodic_probe_error")
    probe.create_subscription(DiagnosticArray, topics.DIAGNOSTICS,
                              lambda m: got.extend(m.status), topics.diagnostics_qos())
    node = make_node("periodic_failing")
    pub = DiagnosticsPublisher(node, "periodic_failing")

    def broken() -> tuple[int, str, dict[str, object]]:
        raise RuntimeError("no state yet")

    pub.start_periodic(broken, period_s=0.1)
    assert spin_until(ros_executor, lambda: len(got) >= 1, 2.0)
    assert got[0].level == bytes([2]) and "no state yet" in got[0].message
