"""The topic table's names: relative except the documented absolute ones, resolving to the names
a cell had before namespaces; namespaces checked; status names carry the namespace; the node
table's namespace remapping (aostp_common.topics, .cell_nodes, .diagnostics). No ROS needed."""

from __future__ import annotations

import re

import pytest

from aostp_common import cell_nodes, topics
from aostp_common.diagnostics import status_name

NAMES = {k: v for k, v in vars(topics).items()
         if k.isupper() and isinstance(v, str) and k not in ("JOINT_NAMES",)}
"""Every topic or service name of the table (upper-case str constants)."""

ROOT = {"BSM": "/cell/bsm", "BAG_TRUTH": "/sim/bag_truth", "BAG_EVENT": "/cell/bag_event",
        "FLIGHT_STATS": "/cell/flight_stats", "END_POSITION": "/vision/end_position",
        "JOINT_STATES": "/r3/joint_states", "MASS_ESTIMATE": "/estimator/mass",
        "REFERENCE": "/planner/reference", "RETURN_REFERENCE": "/planner/return_reference",
        "JOINT_TRAJECTORY": "/planner/joint_trajectory", "PLANNER_STATUS": "/planner/status",
        "PLANNER_VERDICT": "/planner/verdict", "NODE_READY": "/cell/node_ready",
        "CYCLE_REPORT": "/cell/cycle_report", "CLOCK": "/clock",
        "RECORDER_PROGRESS": "/recorder/progress",
        "DIAGNOSTICS": "/diagnostics", "PLAN_SERVICE": "/planner/plan"}
"""The absolute names of the cell before namespaces: recordings and tools use them."""


def test_every_name_is_relative_except_the_documented_absolute_ones() -> None:
    assert set(NAMES) == set(ROOT)
    absolute = {v for v in NAMES.values() if v.startswith("/")}
    assert absolute == set(topics.ABSOLUTE_NAMES) == {"/diagnostics"}
    assert not any(v.startswith("~") for v in NAMES.values())   # nothing private
    for name in topics.ABSOLUTE_NAMES:                 # and the docstring says why
        assert re.search(rf"^- ``{re.escape(name)}``", topics.__doc__, re.M), name


def test_the_root_namespace_resolves_to_the_names_of_before() -> None:
    for key, root in ROOT.items():
        assert topics.qualified(NAMES[key]) == root, key
        assert topics.qualified(NAMES[key], "/cellA") == (
            root if root in topics.ABSOLUTE_NAMES else "/cellA" + root)
        assert topics.root_name(topics.qualified(NAMES[key], "/cellA"), "/cellA") == root
    assert topics.root_name("/cellB/cell/bsm", "/cellA") == "/cellB/cell/bsm"
    assert topics.CLOCK_REMAP == ("/clock", "clock")
    # the docstring's table lists every topic under its root name
    for key, root in ROOT.items():
        assert root in topics.__doc__, key


@pytest.mark.parametrize(("text", "ns"), [("", "/"), ("/", "/"), ("cellA", "/cellA"),
                                          ("/cellA/", "/cellA"), ("site/cell_2", "/site/cell_2")])
def test_namespace_normalises(text: str, ns: str) -> None:
    assert topics.namespace(text) == ns


@pytest.mark.parametrize("text", ["2cell", "cell-A", "a__b", "a//b", "cell A"])
def test_namespace_refuses_what_rcl_refuses(text: str) -> None:
    with pytest.raises(ValueError, match="namespace"):
        topics.namespace(text)


def test_private_names_need_a_node() -> None:
    with pytest.raises(ValueError, match="private"):
        topics.qualified("~/state")


def test_status_names_carry_the_namespace() -> None:
    assert status_name("aostp_planner") == "aostp_planner"          # as before
    assert status_name("aostp_planner", "/cellA") == "cellA/aostp_planner"
    assert status_name("aostp_planner", "/site/cellA") == "site/cellA/aostp_planner"


def _run(**kw) -> cell_nodes.CellRun:
    return cell_nodes.CellRun(scenario=5, bags=3, pickup_dwell_s=1.25, t_1_s=0.2,
                              sim_time=True, lockstep=True, seed=4, **kw)


def test_the_root_namespace_adds_no_remapping() -> None:
    for node in cell_nodes.cell_node_specs(_run()):
        assert node.namespace == "/" and node.remappings == ()
        assert "-r" not in node.ros_args()


def test_a_namespace_moves_every_node_and_its_clock() -> None:
    nodes = cell_nodes.cell_node_specs(_run(namespace="cellA", record="/tmp/x"))
    assert [n.spec.role for n in nodes] == ["recorder", "planner", "estimator", "checkin",
                                            "controller"]
    for node in nodes:
        args = node.ros_args()
        assert args[:5] == ["--ros-args", "-r", "__ns:=/cellA", "-r", "/clock:=clock"], args
    assert nodes[0].arguments == ("-o", "/tmp/x")
    with pytest.raises(ValueError, match="namespace"):
        cell_nodes.cell_node_specs(_run(namespace="1x"))
