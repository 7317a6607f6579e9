"""Multi-process end to end: ``aostp cell --scenario 5 --bags 3 --sim-time --record DIR``.

Every node runs in its own OS process (check-in, estimator, planner, controller, recorder);
the run must exit 0 with one CycleReport per bag, a summary.json, no node left running, and an
MCAP file that the ``mcap`` library reads back independently of the recorder, every message
decoded with its embedded schema, its joint states without a gap. Until database 5 is
committed the planner runs solve-only (``--allow-missing-databases``; a present database is
used as it is).
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from aostp_planner.database.storage import default_path

BAGS = 3


def test_cell_scenario5_three_bags(tmp_path: Path) -> None:
    record = tmp_path / "run"
    summary_json = tmp_path / "summary_copy.json"
    cmd = [str(Path(sys.executable).parent / "aostp"), "cell", "--scenario", "5", "--bags",
           str(BAGS), "--sim-time", "--seed", "3", "--record", str(record), "--json",
           str(summary_json), "--timeout", "240"]
    if not default_path(5).exists():
        cmd.append("--allow-missing-databases")
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert proc.stdout.count("\nbag ") + proc.stdout.startswith("bag ") == BAGS, proc.stdout
    assert "cell: OK" in proc.stdout

    summary = json.loads(summary_json.read_text())
    assert summary["bags_finished"] == BAGS and summary["lost_bags"] == []
    assert summary["nodes_died"] == [] and summary["exit_code"] == 0
    assert len(summary["bags"]) == BAGS and all(b["report"] for b in summary["bags"])
    assert summary["planner"] is not None and summary["planner"]["latency_p99_s"] > 0.0
    assert (record / "summary.json").exists() and (record / "metadata.yaml").exists()

    files = sorted(record.glob("*.mcap"))
    assert files, list(record.iterdir())
    counts: Counter[str] = Counter()
    reports = []
    stamps: list[float] = []
    with files[0].open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, _message, decoded in reader.iter_decoded_messages():
            assert schema is not None and schema.encoding == "ros2msg"
            counts[channel.topic] += 1
            if channel.topic == "/cell/cycle_report":
                reports.append(decoded)
            if channel.topic == "/r3/joint_states":
                stamps.append(decoded.header.stamp.sec + 1e-9 * decoded.header.stamp.nanosec)
    assert len(reports) == BAGS and len({r.tag_number for r in reports}) == BAGS
    for r in reports:     # the cycle's time budget, read back from the recording
        parts = (r.pickup_dwell_s, r.reference_wait_s, r.motion_time_s, r.drop_dwell_s,
                 r.return_wait_s, r.return_time_s)
        assert abs(sum(parts) - r.cycle_time_s) < 1e-9 and r.return_time_s > 0.5, r
    for topic in ("/cell/bsm", "/cell/bag_event", "/planner/reference", "/estimator/mass",
                  "/r3/joint_states", "/planner/status"):
        assert counts[topic] > 0, counts
    # no joint-state sample lost between the first and the last recorded one: the controller
    # paces sim time on the recorder's progress (baggage_cell_sim/recorder_pacing.py); 250 Hz
    steps = np.diff(np.sort(stamps))
    assert len(stamps) > 1000 and steps.max() < 1.5 * 0.004, (len(stamps), steps.max())
    # one stage-0 reference per bag at least
    assert counts["/planner/reference"] >= BAGS
