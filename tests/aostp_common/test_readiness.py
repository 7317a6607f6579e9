"""ReadinessTracker: ready = READY and heard within the liveness timeout; restarts are new ids."""

from __future__ import annotations

from aostp_common.readiness import ReadinessTracker, new_instance_id
from aostp_common.verdicts import NodeState


def test_ready_needs_ready_state_and_a_recent_heartbeat() -> None:
    t = ReadinessTracker({"aostp_planner", "aostp_estimator"}, liveness_timeout_s=3.0)
    assert not t.all_ready(0.0)
    assert "aostp_planner (not heard)" in t.waiting_for(0.0)
    assert t.update("aostp_planner", 1, NodeState.STARTING, "loading", 0.0) is False
    assert not t.is_ready("aostp_planner", 0.1)
    assert "starting: loading" in t.waiting_for(0.1)
    assert t.update("aostp_planner", 1, NodeState.READY, "", 1.0) is True
    assert t.update("aostp_planner", 1, NodeState.READY, "", 1.5) is False   # same instance
    assert t.ready_since("aostp_planner") == 1.0
    t.update("aostp_estimator", 7, NodeState.READY, "", 1.5)
    assert t.all_ready(2.0)
    assert not t.all_ready(4.6)                  # planner silent for 3.1 s
    assert "aostp_planner (silent for 3.1 s)" in t.waiting_for(4.6)
    assert t.all_ready(4.6, names=["aostp_estimator"]) is False  # estimator also silent


def test_a_restart_is_a_new_instance_that_becomes_ready() -> None:
    t = ReadinessTracker({"aostp_planner"})
    t.update("aostp_planner", 1, NodeState.READY, "", 0.0)
    assert t.update("aostp_planner", 2, NodeState.STARTING, "loading", 5.0) is False
    assert not t.is_ready("aostp_planner", 5.0) and t.ready_since("aostp_planner") is None
    assert t.update("aostp_planner", 2, NodeState.READY, "", 6.0) is True
    assert t.instance("aostp_planner") == 2 and t.ready_since("aostp_planner") == 6.0


def test_stopping_is_not_ready_and_ids_differ() -> None:
    t = ReadinessTracker({"n"})
    t.update("n", 3, NodeState.READY, "", 0.0)
    t.update("n", 3, NodeState.STOPPING, "shutting down", 0.5)
    assert not t.is_ready("n", 0.5)
    assert len({new_instance_id() for _ in range(100)}) == 100
