"""aostp report: the /diagnostics table (periodic statuses and events per status name)."""

from __future__ import annotations

from pathlib import Path

from aostp_bench.report_data import RunData, diagnostics_rows
from aostp_common.diagnostics import PERIODIC_KEY, diagnostic_array


def _arrays() -> list:
    return [
        diagnostic_array(0, "aostp_planner", "0 bags planned",
                         values={PERIODIC_KEY: "true", "bags_handled": 0}),
        diagnostic_array(1, "aostp_planner", "stage 1 late", values={"tag_number": "0220000001"}),
        diagnostic_array(0, "aostp_planner", "1 bags planned",
                         values={PERIODIC_KEY: "true", "bags_handled": 1}),
        diagnostic_array(0, "aostp_estimator", "estimator idle",
                         values={PERIODIC_KEY: "true", "state": "idle"}),
    ]


def test_rows_count_periodic_and_events() -> None:
    run = RunData({"/diagnostics": [(float(i), a) for i, a in enumerate(_arrays())]}, None)
    rows = diagnostics_rows(run)
    assert rows == [["aostp_planner", 2, 1, "WARN", "1 bags planned", "bags_handled=1"],
                    ["aostp_estimator", 1, 0, "OK", "estimator idle", "state=idle"]]


def test_no_diagnostics_no_rows() -> None:
    assert diagnostics_rows(RunData({}, None)) == []


def test_the_report_page_shows_the_table(tmp_path: Path) -> None:
    from rclpy.serialization import serialize_message

    from aostp_bench.report import run_report
    from aostp_tools.recording.writer import BagWriter

    folder = tmp_path / "run"
    folder.mkdir()
    writer = BagWriter(folder / "run_0.mcap")
    ch = writer.add_topic("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray")
    for i, array in enumerate(_arrays()):
        ns = (1_700_000_000 + i) * 10**9
        writer.write(ch, serialize_message(array), ns, ns)
    writer.close()
    page = run_report(folder, tmp_path / "out").read_text()
    assert "id='diagnostics'" in page and "bags_handled=1" in page
