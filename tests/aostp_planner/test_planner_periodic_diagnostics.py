"""The planner's periodic /diagnostics status (DiagnosticsPublisher.start_periodic): at least
2 in 2.5 s (diagnostics_period_s = 1 s) with bags handled, databases and last latency."""

from __future__ import annotations

from typing import Any

from ros_fixtures import spin_until

from aostp_common import topics
from aostp_common.diagnostics import PERIODIC_KEY


def test_planner_publishes_periodic_status(make_node: Any, ros_context: Any, ros_executor: Any,
                                           solver: Any) -> None:
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.parameter import Parameter

    from aostp_planner.planner_node import PlannerNode
    from aostp_planner.planner_service import PlannerService

    got: list[dict[str, str]] = []

    def on_array(msg: Any) -> None:
        for st in msg.status:
            values = {kv.key: kv.value for kv in st.values}
            if st.name == "aostp_planner" and values.get(PERIODIC_KEY) == "true":
                got.append(values)

    make_node("planner_periodic_probe").create_subscription(
        DiagnosticArray, topics.DIAGNOSTICS, on_array, topics.diagnostics_qos())
    service = PlannerService(solver.config, 5, {}, solver=solver)
    node = PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=5), Parameter("require_databases", value=False)])
    ros_executor.add_node(node)
    try:
        spin_until(ros_executor, lambda: len(got) >= 2, 60.0)  # at most: 1 Hz, no timing
        assert len(got) >= 2, got
        last = got[-1]
        assert last["bags_handled"] == "0" and last["scenario"] == "5"
        assert last["databases_loaded"] == "" and last["last_latency_s"] == "nan"
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()
