"""Check-in node: generated flights (weights per scenario), BSM files with malformed messages,
bag truth, readiness, and refused parameters - real DDS, in-process executor with a probe
node."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
from ros_fixtures import child_env, spin_until

pytest.importorskip("rclpy")

from aostp_common import topics  # noqa: E402

DATA = Path(__file__).resolve().parents[1] / "data" / "malformed_bsm"
SAMPLE = (Path(__file__).resolve().parents[2] / "packages" / "aostp_common"
          / "aostp_common" / "data" / "sample_flight.bsm")
NODE_NAME = "aostp_checkin"


def _probe(make_node):
    from diagnostic_msgs.msg import DiagnosticArray

    from aostp_msgs.msg import BaggageSourceMessage, BagTruth

    probe = make_node("checkin_probe")
    got = {"bsm": [], "truth": [], "diag": []}
    probe.create_subscription(BaggageSourceMessage, topics.BSM, got["bsm"].append,
                              topics.bsm_qos())
    probe.create_subscription(BagTruth, topics.BAG_TRUTH, got["truth"].append,
                              topics.bag_truth_qos())
    probe.create_subscription(DiagnosticArray, topics.DIAGNOSTICS, got["diag"].append,
                              topics.diagnostics_qos())
    return got


def _start(ros_context, ros_executor, **params):
    from rclpy.parameter import Parameter

    from baggage_cell_sim.checkin_node import CheckinNode

    node = CheckinNode(context=ros_context,
                       parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
    ros_executor.add_node(node)
    return node


@pytest.mark.parametrize("scenario, weighed", [(1, True), (5, False)])
def test_generated_flight(make_node, ros_context, ros_executor, scenario, weighed):
    got = _probe(make_node)
    node = _start(ros_context, ros_executor, scenario=scenario, bags=6, seed=3)
    try:
        assert spin_until(ros_executor, lambda: len(got["bsm"]) == 6 and len(got["truth"]) == 6,
                          10.0)
        tags = [m.tag_number for m in got["bsm"]]
        assert len(set(tags)) == 6 and [t.tag_number for t in got["truth"]] == tags
        for bsm, truth in zip(got["bsm"], got["truth"], strict=True):
            assert bsm.valid and bsm.raw_text.startswith("BSM")
            assert 0.0 <= truth.true_mass_kg <= 15.0
            assert bsm.weight_known is weighed
            if weighed:
                assert abs(bsm.weight_kg - truth.true_mass_kg) <= 0.05 + 1e-9
                assert ".W/K/1/" in bsm.raw_text
            else:
                assert math.isnan(bsm.weight_kg) and ".W/" not in bsm.raw_text
    finally:
        node.destroy_node()


def test_bsm_file_with_malformed_messages(make_node, ros_context, ros_executor, tmp_path):
    text = (SAMPLE.read_text() + (DATA / "bad_tag.bsm").read_text()
            + (DATA / "missing_flight.bsm").read_text())
    path = tmp_path / "flight.bsm"
    path.write_text(text)
    got = _probe(make_node)
    node = _start(ros_context, ros_executor, bsm_file=str(path), interval_s=0.01)
    try:
        assert spin_until(ros_executor, lambda: len(got["bsm"]) == 7 and len(got["diag"]) >= 2,
                          10.0)
        valid = [m for m in got["bsm"] if m.valid]
        bad = [m for m in got["bsm"] if not m.valid]
        assert len(valid) == 5 and len(bad) == 2
        assert valid[0].weight_known and valid[0].weight_kg == 23.0
        for m in bad:
            assert m.reject_reason and not m.weight_known and math.isnan(m.weight_kg)
            assert m.category == m.CATEGORY_UNKNOWN
        assert "element .N/" in bad[0].reject_reason and bad[0].tag_number == ""
        assert "element .F/" in bad[1].reject_reason and bad[1].tag_number == "0220123456"
        reasons = [s.message for a in got["diag"] for s in a.status]
        assert any("element .N/" in r for r in reasons) and any(".F/" in r for r in reasons)
        # a bag whose tag can be read gets a truth (handled as weight unknown), one without not
        assert spin_until(ros_executor, lambda: len(got["truth"]) == 6, 5.0)
    finally:
        node.destroy_node()


def _ready_probe(make_node) -> list:
    """NodeReady messages heard by a probe (reader QoS of the cell)."""
    from aostp_msgs.msg import NodeReady

    heard: list = []
    make_node("checkin_ready_probe").create_subscription(
        NodeReady, topics.NODE_READY, heard.append, topics.node_ready_reader_qos())
    return heard


@pytest.mark.parametrize("interval_s", [0.0, 30.0])
def test_ready_once_published_or_paced(make_node, ros_context, ros_executor, interval_s):
    from aostp_msgs.msg import NodeReady

    heard = _ready_probe(make_node)
    node = _start(ros_context, ros_executor, scenario=5, bags=4, seed=1, interval_s=interval_s)

    def mine() -> list:
        return [m for m in heard if m.node_name == NODE_NAME]

    try:
        # the latest announcement (transient local) and one heartbeat after it: READY both
        assert spin_until(ros_executor, lambda: len(mine()) >= 2, 10.0)
        assert all(m.state == NodeReady.READY and m.reason == "" for m in mine())
        assert {m.instance_id for m in mine()} == {node.announcer.instance_id}
        assert node.done is (interval_s == 0.0)     # paced: READY before its BSMs are out
        if interval_s == 0.0:
            # all BSMs go out in __init__, before the first announcement; the check itself
            node.sent = 0
            assert "0 of 4" in node._readiness()
            node.sent = 4
    finally:
        node.destroy_node()


def test_parameter_defaults_come_from_the_configuration(ros_context):
    """flight and category default to checkin.yaml's default flight (YAML and node agree)."""
    from baggage_cell_sim.checkin_node import CheckinNode
    from baggage_cell_sim.flights import default_checkin_config

    home = default_checkin_config().default_flight
    node = CheckinNode(context=ros_context)
    try:
        assert node.get_parameter("flight").value == home.flight
        assert node.get_parameter("category").value == home.category
    finally:
        node.destroy_node()


def test_out_of_range_parameter_refused(ros_context):
    from rclpy.exceptions import InvalidParameterValueException
    from rclpy.parameter import Parameter

    from baggage_cell_sim.checkin_node import CheckinNode

    with pytest.raises(InvalidParameterValueException, match="scenario"):
        CheckinNode(context=ros_context, parameter_overrides=[Parameter("scenario", value=9)])


def test_wrong_type_exits_2_naming_the_parameter():
    proc = subprocess.run(
        [sys.executable, "-m", "baggage_cell_sim.checkin_node", "--ros-args", "-p", "bags:=many"],
        env=child_env(), capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "bags" in lines[0] and "Traceback" not in proc.stderr


def test_scenario_8_late_bsms_at_pickup_once_per_tag(make_node, ros_context, ros_executor):
    """The mixed flight: every truth and the EARLY/NEVER BSMs at the start (weight per case),
    a LATE bag's weighed BSM only at its AT_PICKUP; a re-sent AT_PICKUP re-publishes the same
    message; a PICKED or an AT_PICKUP of a bag published at the start publishes nothing."""
    from aostp_msgs.msg import BagEvent
    from baggage_cell_sim.flights import default_checkin_config
    from baggage_cell_sim.mixed_flight import WeightCase, mixed_flight

    cases = mixed_flight(1, 12, default_checkin_config().mixed_flight)
    late = [c.number for c in cases if c.weight is WeightCase.LATE]
    start = [c for c in cases if c.weight is not WeightCase.LATE]
    assert late and start
    got = _probe(make_node)
    probe = make_node("checkin_event_probe")
    events = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    node = _start(ros_context, ros_executor, scenario=8, bags=12, seed=1)
    try:
        assert spin_until(ros_executor, lambda: len(got["truth"]) == 12
                          and len(got["bsm"]) == len(start)
                          and events.get_subscription_count() > 0, 10.0)
        spin_until(ros_executor, lambda: False, 0.3)               # nothing else comes
        assert len(got["bsm"]) == len(start)
        truth_tags = [t.tag_number for t in got["truth"]]
        assert [m.tag_number for m in got["bsm"]] == [truth_tags[c.number - 1] for c in start]
        assert [m.weight_known for m in got["bsm"]] == [
            c.weight is WeightCase.EARLY for c in start]

        def send(code: int, number: int) -> None:
            events.publish(BagEvent(tag_number=truth_tags[number - 1], event=code))

        send(BagEvent.AT_PICKUP, start[0].number)                   # published at the start
        send(BagEvent.PICKED, late[0])
        spin_until(ros_executor, lambda: False, 0.3)
        assert len(got["bsm"]) == len(start)
        send(BagEvent.AT_PICKUP, late[0])
        assert spin_until(ros_executor, lambda: len(got["bsm"]) == len(start) + 1, 5.0)
        first = got["bsm"][-1]
        assert first.tag_number == truth_tags[late[0] - 1] and first.weight_known
        assert math.isclose(first.weight_kg, round(got["truth"][late[0] - 1].true_mass_kg, 1))
        send(BagEvent.AT_PICKUP, late[0])                           # re-sent
        assert spin_until(ros_executor, lambda: len(got["bsm"]) == len(start) + 2, 5.0)
        assert got["bsm"][-1] == first
    finally:
        node.destroy_node()


def test_scenario_8_mixed_shares_parameter(make_node, ros_context, ros_executor):
    """``mixed_shares`` overrides checkin.yaml's: every bag LATE -> truths only at the start;
    a bad text is refused naming the parameter."""
    from rclpy.parameter import Parameter

    from aostp_common.node_params import ParameterError
    from baggage_cell_sim.checkin_node import CheckinNode

    with pytest.raises(ParameterError, match="mixed_shares"):
        CheckinNode(context=ros_context, parameter_overrides=[
            Parameter("scenario", value=8), Parameter("mixed_shares", value="0.5,0.5")])
    got = _probe(make_node)
    node = _start(ros_context, ros_executor, scenario=8, bags=4, seed=1,
                  mixed_shares="0,1,0/1,0,0")
    try:
        assert spin_until(ros_executor, lambda: len(got["truth"]) == 4, 10.0)
        spin_until(ros_executor, lambda: False, 0.3)
        assert got["bsm"] == [] and len(node.held) == 4
    finally:
        node.destroy_node()
