"""Multi-process end to end of the mixed flight: ``aostp cell --scenario mixed --bags 3
--sim-time --seed 41 --record DIR``.

Seed 41 gives bag 1 weight EARLY / vision MID_MOTION, bag 2 NEVER / BEFORE_T0, bag 3 LATE /
NONE (baggage_cell_sim.mixed_flight, checkin.yaml's shares; asserted below). The run must exit
0; each CycleReport's typed fields must say what the simulated airport told the planner (the
stage-0 mass information of the weight case, the target information of the vision case);
the recording must hold two vision measurements per bag and the LATE bag's BSM stamped at
its pick-up.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from aostp_common.stamps import stamp_to_s
from aostp_common.verdicts import VisionApplies
from baggage_cell_sim.flights import default_checkin_config
from baggage_cell_sim.mixed_flight import VisionCase, WeightCase, mixed_flight

BAGS = 3
SEED = 41


def test_cell_mixed_flight_three_bags(tmp_path: Path) -> None:
    cases = mixed_flight(SEED, BAGS, default_checkin_config().mixed_flight)
    assert [(c.weight, c.vision) for c in cases] == [
        (WeightCase.EARLY, VisionCase.MID_MOTION), (WeightCase.NEVER, VisionCase.BEFORE_T0),
        (WeightCase.LATE, VisionCase.NONE)]
    record = tmp_path / "run"
    summary_json = tmp_path / "summary.json"
    cmd = [str(Path(sys.executable).parent / "aostp"), "cell", "--scenario", "mixed",
           "--bags", str(BAGS), "--sim-time", "--seed", str(SEED), "--record", str(record),
           "--json", str(summary_json), "--timeout", "240"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "per information case:" in proc.stdout and "cell: OK" in proc.stdout

    s = json.loads(summary_json.read_text())
    assert s["scenario"] == 8 and s["bags_finished"] == BAGS and s["lost_bags"] == []
    bags = s["bags"]
    assert [b["stage0_mass_information"] for b in bags] == [
        "BSM_EARLY", "PRIOR", "BSM_AT_PICKUP"]   # bag 2: one weight known, no statistics yet
    assert bags[0]["target_information"] == (
        "VISION_MID_MOTION" if bags[0]["stage1_outcome"] == "APPLIED" else "NOMINAL")
    assert bags[1]["target_information"] == "VISION_BEFORE_T0"
    assert bags[2]["target_information"] == "NOMINAL"
    assert all(b["stage0_latency_ms"] is not None for b in bags)
    assert all(b["stage1_outcome"] in ("APPLIED", "NO_CORRECTION") for b in bags)
    assert sum(c["bags"] for c in s["information_cases"]) == BAGS

    vision: dict[str, set[int]] = {}
    bsm_stamp: dict[str, float] = {}
    pickup: dict[str, float] = {}
    with sorted(record.glob("*.mcap"))[0].open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _schema, channel, _message, m in reader.iter_decoded_messages(
                topics=["/vision/end_position", "/cell/bsm", "/cell/bag_event"]):
            if channel.topic == "/vision/end_position":
                vision.setdefault(m.tag_number, set()).add(int(m.applies))
            elif channel.topic == "/cell/bsm":
                bsm_stamp.setdefault(m.tag_number, stamp_to_s(m.header.stamp))
            elif m.event == 0:
                pickup.setdefault(m.tag_number, stamp_to_s(m.stamp))
    tags = [b["tag"] for b in bags]
    A = VisionApplies
    assert [vision[t] for t in tags] == [
        {A.CONFIRMED_BEFORE_START, A.MID_MOTION}, {A.BEFORE_START, A.CONFIRMED_MID_MOTION},
        {A.CONFIRMED_BEFORE_START, A.CONFIRMED_MID_MOTION}]
    assert set(bsm_stamp) == set(tags)
    assert bsm_stamp[tags[0]] < pickup[tags[0]] and bsm_stamp[tags[1]] < pickup[tags[0]]
    assert bsm_stamp[tags[2]] == pickup[tags[2]]           # the LATE bag's, at its pick-up
