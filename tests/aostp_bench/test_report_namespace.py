"""aostp report of a cell recorded in a namespace: its own nodes' statuses only (/diagnostics is
global, another cell's statuses are in the recording too; aostp_common.diagnostics.status_name)."""

from __future__ import annotations

from aostp_bench.report_data import RunData, diagnostics_rows
from aostp_common.diagnostics import PERIODIC_KEY, diagnostic_array, status_name


def _run(namespace: str | None) -> RunData:
    arrays = [diagnostic_array(0, status_name("aostp_planner", ns), f"{ns} planner",
                               values={PERIODIC_KEY: "true"})
              for ns in ("/cellA", "/cellB", "/cellA")]
    summary = None if namespace is None else {"namespace": namespace}
    return RunData({"/diagnostics": [(float(i), a) for i, a in enumerate(arrays)]}, summary)


def test_a_namespaced_run_shows_its_own_statuses() -> None:
    assert [r[:2] for r in diagnostics_rows(_run("/cellA"))] == [["cellA/aostp_planner", 2]]
    assert [r[:2] for r in diagnostics_rows(_run("/cellB"))] == [["cellB/aostp_planner", 1]]


def test_a_run_without_namespace_shows_every_status() -> None:
    for namespace in (None, "/"):
        assert [r[0] for r in diagnostics_rows(_run(namespace))] == [
            "cellA/aostp_planner", "cellB/aostp_planner"]
