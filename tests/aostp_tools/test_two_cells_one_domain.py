"""Two cells at once on ONE DDS domain, in the namespaces cellA and cellB (``aostp cell
--namespace``): both complete, and their recordings show that no message crossed.

Each cell runs 2 bags in lockstep sim time with its own seed, so its outcome does not depend on
the other's load (docs/lockstep.md); the only wall-time limits are generous failure timeouts.
From each recording: every topic is below its own namespace except the global /diagnostics
(aostp_common.topics.ABSOLUTE_NAMES), its own clock is there, the BSM and CycleReport tags are
those of its own check-in and summary (and differ from the other cell's), and every status on
/diagnostics names its node's namespace, its own nodes' among them.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

from rclpy.serialization import deserialize_message

from aostp_common import topics
from aostp_planner.database.storage import default_path
from aostp_tools.recording.reader import iter_bag_messages, iter_cell_messages, recording_namespace

BAGS = 2
CELLS = {"cellA": 1, "cellB": 2}   # namespace -> seed


def _start(namespace: str, seed: int, record: Path) -> subprocess.Popen[str]:
    cmd = [str(Path(sys.executable).parent / "aostp"), "cell", "--namespace", namespace,
           "--scenario", "5", "--bags", str(BAGS), "--sim-time", "--seed", str(seed),
           "--record", str(record), "--timeout", "300"]
    if not default_path(5).exists():
        cmd.append("--allow-missing-databases")
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _recording(record: Path) -> tuple[Counter[str], list[str], list[str], list[str]]:
    """Messages per topic, BSM tags, CycleReport tags, /diagnostics status names."""
    from diagnostic_msgs.msg import DiagnosticArray

    from aostp_msgs.msg import BaggageSourceMessage, CycleReport

    counts: Counter[str] = Counter()
    bsms, reports, statuses = [], [], []
    ns = recording_namespace(record)
    for m in iter_bag_messages(record):
        counts[m.topic] += 1
        if m.topic == topics.qualified(topics.BSM, ns):
            bsms.append(deserialize_message(m.data, BaggageSourceMessage).tag_number)
        elif m.topic == topics.qualified(topics.CYCLE_REPORT, ns):
            reports.append(deserialize_message(m.data, CycleReport).tag_number)
        elif m.topic == topics.DIAGNOSTICS:
            statuses += [s.name for s in deserialize_message(m.data, DiagnosticArray).status]
    return counts, bsms, reports, statuses


def test_two_namespaced_cells_share_a_domain_without_cross_talk(tmp_path: Path, procs) -> None:
    records = {ns: tmp_path / ns for ns in CELLS}
    for ns, seed in CELLS.items():
        procs.append(_start(ns, seed, records[ns]))
    outputs = [p.communicate(timeout=420)[0] for p in procs]
    for p, out in zip(procs, outputs, strict=True):
        assert p.returncode == 0 and "cell: OK" in out, out[-3000:]

    seen: dict[str, tuple[list[str], list[str]]] = {}
    for ns, record in records.items():
        summary = json.loads((record / "summary.json").read_text())
        assert summary["namespace"] == f"/{ns}" and recording_namespace(record) == f"/{ns}"
        assert summary["bags_finished"] == BAGS and summary["exit_code"] == 0
        counts, bsms, reports, statuses = _recording(record)
        foreign = [t for t in counts
                   if not t.startswith(f"/{ns}/") and t not in topics.ABSOLUTE_NAMES]
        assert foreign == [], f"{ns} recorded topics of no namespace or another: {foreign}"
        assert counts[f"/{ns}/clock"] > 0 and counts[f"/{ns}/r3/joint_states"] > 0, counts
        # its own check-in and controller: as many bags as it asked for, the summary's tags
        assert len(bsms) == BAGS and sorted(reports) == sorted(set(bsms)), (bsms, reports)
        assert sorted(reports) == sorted(b["tag"] for b in summary["bags"])
        # /diagnostics is global: every status names its node's namespace, its own included
        assert statuses and all(s.startswith(("cellA/", "cellB/")) for s in statuses), \
            sorted(set(statuses))
        mine = {s.split("/", 1)[1] for s in statuses if s.startswith(f"{ns}/")}
        assert {"aostp_planner", "aostp_controller", "aostp_recorder"} <= mine, mine
        # the readers of the tools see the namespaced recording under the table's names
        read = list(iter_cell_messages(record, [topics.CYCLE_REPORT],
                                       recording_namespace(record)))
        assert len(read) == BAGS and {m.topic for m in read} == {topics.CYCLE_REPORT}
        seen[ns] = (bsms, reports)
    assert set(seen["cellA"][0]).isdisjoint(seen["cellB"][0]), seen
