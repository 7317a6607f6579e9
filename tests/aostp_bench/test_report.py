"""aostp report: render the HTML page of a tiny synthesized recording and check it in chromium.

The MCAP is written with recording.writer.BagWriter (the recorder's writer) from CDR-serialized
messages of the topics the report reads; the page must render in headless Debian chromium
(screenshot of non-trivial size) and every <img> must carry a PNG data URI.

The tiny run is made to look like a real one where it matters: the joint states reach the
recorder in bunches (log time != header stamp), one stretch of them is missing, the third bag
went to manual handling, and summary.json lies next to the recording.
"""

from __future__ import annotations

import base64
import html
import json
import math
import re
import shutil
import subprocess

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.trajectory import Trajectory

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
TAGS = ("0220000001", "0220000002")
MANUAL_TAG = "0220000003"
BUNCH_S = 0.25        # joint states reach the recorder in bunches of this length
GAP = range(25, 36)   # joint-state samples of the second bag that were not recorded


def _stamp(t: float):
    from builtin_interfaces.msg import Time

    return Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


def _reference(config) -> Trajectory:
    k = config.problem.n_coefficients
    nominal = config.problem.nominal
    gt = np.linspace(nominal.theta_0, nominal.theta_f, k).T
    gt[:, 1] = gt[:, 0]  # start at rest
    gb = np.linspace(0.1, 0.0, k) + np.sin(np.linspace(0, np.pi, k))
    gb[-1] = 0.0
    return Trajectory(gb, gt, 0.0, 0.0, config)


def write_tiny_run(folder) -> None:
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState

    from aostp_msgs.msg import CycleReport, MassEstimate, PlannerStatus
    from aostp_planner.conversions import trajectory_to_msg
    from aostp_tools.recording.writer import BagWriter

    config = default_config()
    traj = _reference(config)
    folder.mkdir()
    writer = BagWriter(folder / "tiny_0.mcap")
    ch = {name: writer.add_topic(name, typ) for name, typ in (
        ("/r3/joint_states", "sensor_msgs/msg/JointState"),
        ("/planner/reference", "aostp_msgs/msg/SplineTrajectory"),
        ("/cell/cycle_report", "aostp_msgs/msg/CycleReport"),
        ("/estimator/mass", "aostp_msgs/msg/MassEstimate"),
        ("/planner/status", "aostp_msgs/msg/PlannerStatus"))}
    base = 1_700_000_000.0

    def put(topic, msg, t, log_t=None):
        ns = int((base + t) * 1e9)
        log_ns = ns if log_t is None else int((base + log_t) * 1e9)
        writer.write(ch[topic], serialize_message(msg), log_ns, ns)

    for bag, tag in enumerate(TAGS):
        t0 = 3.0 * bag
        ref = trajectory_to_msg(traj, t0)
        ref.tag_number, ref.method, ref.stage = tag, 1, 0
        put("/planner/reference", ref, t0)
        times = np.linspace(0.0, traj.duration, 60)
        s = traj.sample(times, 7.5)
        for k, t in enumerate(times):
            if bag == 1 and k in GAP:
                continue
            js = JointState(name=["j1", "j2", "j3"], position=s["theta"][:, k].tolist(),
                            velocity=s["thetadot"][:, k].tolist(), effort=s["tau"][:, k].tolist())
            js.header.stamp = _stamp(base + t0 + t)
            put("/r3/joint_states", js, t0 + t, t0 + BUNCH_S * math.ceil(t / BUNCH_S))
        est = MassEstimate(tag_number=tag, mean_kg=7.0 + bag, standard_error_kg=0.05,
                           elapsed_since_t0_s=0.2, sample_count=50, valid=True)
        put("/estimator/mass", est, t0 + 0.2)
        put("/planner/status", PlannerStatus(scenario=5, mode="database", lookups=bag + 1,
                                             latency_p50_s=0.004, latency_p99_s=0.02), t0 + 0.3)
        rep = CycleReport(tag_number=tag, scenario=5, true_mass_kg=7.1 + bag,
                          known_mass_mean_kg=7.0 + bag, method=1, motion_time_s=traj.duration,
                          cycle_time_s=traj.duration + 2.0,
                          control_effort=[0.01, 0.02, 0.005], control_effort_total=0.035,
                          peak_torque_ratio=0.4, stage0_mass_information=1 + bag,
                          stage0_latency_s=0.003 + 0.001 * bag, mass_information=1 + bag,
                          target_information=bag, knowledge="per bag")
        put("/cell/cycle_report", rep, t0 + traj.duration)
    manual = CycleReport(tag_number=MANUAL_TAG, scenario=5, true_mass_kg=5.0,
                         knowledge="none (manual handling)", cycle_time_s=1.5,
                         manual_handling=True, anomalies=["manual handling: test"])
    put("/cell/cycle_report", manual, 6.0 + 1.5)
    writer.close()
    moved = (traj.duration + 2.0, traj.duration + 2.0)
    summary = {"scenario": 5, "bags_requested": 3, "bags_finished": 3, "sim_time": False,
               "seed": 0, "lost_bags": [], "nodes_died": [], "manual_handling": 1,
               "protective_stops": 0, "stage1_applied": 0, "late_corrections": 0,
               "mean_cycle_time_s": sum(moved) / 2, "mean_motion_time_s": traj.duration,
               "mean_control_effort_V2s": 0.035, "planner_methods": {"ORDER1": 2},
               "bags": [{"tag": t} for t in (*TAGS, MANUAL_TAG)]}
    (folder / "summary.json").write_text(json.dumps(summary))


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tiny") / "run"
    write_tiny_run(folder)
    return folder


def _table(page_text: str, html_id: str) -> list[list[str]]:
    table = re.search(rf"<table id='{html_id}'>(.*?)</table>", page_text, re.S)
    assert table, html_id
    return [[html.unescape(c) for c in re.findall(r"<t[dh]>(.*?)</t[dh]>", row)]
            for row in re.findall(r"<tr>(.*?)</tr>", table.group(1))]


def test_joint_series_uses_header_stamps_and_breaks_at_gaps(tiny_run):
    from aostp_bench.report import joint_series, load_run

    config = default_config()
    run = load_run(tiny_run)
    js = joint_series(run, config.robot.tau_per_volt)
    traj = _reference(config)
    stamps = np.concatenate([3.0 * b + np.delete(np.linspace(0.0, traj.duration, 60),
                                                 list(GAP) if b else []) for b in range(2)])
    finite = np.isfinite(js.t)
    assert np.allclose(js.t[finite], stamps, atol=1e-6)  # stamps, not the bunched log times
    assert js.samples == stamps.size and js.expected > js.samples
    assert (~finite).sum() == 2  # the gap inside bag 2 and the pause between the bags
    planned = np.abs(traj.sample(np.linspace(0.0, traj.duration, 400), 7.5)["thetaddot"]).max()
    assert np.nanmax(np.abs(js.qdd)) < 1.5 * planned
    tpv = np.asarray(config.robot.tau_per_volt)[:, None]
    assert np.allclose((js.u * tpv)[:, finite], js.tau[:, finite])  # signed motor constants


def test_summary_table_agrees_with_summary_json(tiny_run, tmp_path):
    from aostp_bench.report import bag_rows, load_run, run_report, summary_rows

    text = run_report(tiny_run, tmp_path / "report").read_text()
    rows = {r[0]: r[1:] for r in _table(text, "summary")[1:]}
    for name in ("bags finished (cycle report)", "bags lost", "manual handling",
                 "stage-1 corrections applied", "late corrections (no stage-1 reference by t_1)",
                 "mean cycle time of the moved bags [s]"):
        assert rows[name][2] == "yes", (name, rows[name])
    assert rows["manual handling"][:2] == ["1", "1"]
    assert "NO" not in [r[2] for r in rows.values()]
    cycles = _table(text, "cycles")
    assert cycles[-1][1] == MANUAL_TAG and cycles[-1][6] == "manual handling"
    run = load_run(tiny_run)
    run.summary["mean_cycle_time_s"] += 1.0
    bad = {r[0]: r[3] for r in summary_rows(run, bag_rows(run))}
    assert bad["mean cycle time of the moved bags [s]"] == "NO"


def test_decisions_table_shows_the_typed_knowledge_per_bag(tiny_run, tmp_path):
    from aostp_bench.report import run_report

    rows = _table(run_report(tiny_run, tmp_path / "report").read_text(), "decisions")
    assert rows[0][:4] == ["bag", "tag", "stage-0 mass information", "stage-0 latency [ms]"]
    assert rows[1][1:6] == [TAGS[0], "BSM_EARLY", "3.00", "BSM_EARLY", "NOMINAL"]
    assert rows[2][1:6] == [TAGS[1], "BSM_AT_PICKUP", "4.00", "BSM_AT_PICKUP",
                            "VISION_BEFORE_T0"]
    assert rows[3][1] == MANUAL_TAG and rows[3][6] == "manual handling"


def test_report_renders_in_headless_chromium(tiny_run, tmp_path):
    if CHROMIUM is None:
        pytest.skip("chromium not installed (scripts/bootstrap.sh installs it when run as "
                    "root: apt-get install chromium)")
    from aostp_bench.report import run_report

    page = run_report(tiny_run, tmp_path / "report")
    text = page.read_text()
    assert "<img" in text and "http" not in text.replace("http-equiv", "")  # self-contained
    pngs = sorted((tmp_path / "report").glob("*.png"))
    assert {p.stem for p in pngs} >= {"joints", "torques", "tool_path", "beta", "planner",
                                      "cycles", "effort", "mass"}
    shot = tmp_path / "shot.png"
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'profile'}"]
    url = page.resolve().as_uri()
    subprocess.run([CHROMIUM, *flags, f"--screenshot={shot}", "--window-size=1200,3000", url],
                   capture_output=True, timeout=60, check=False)
    assert shot.exists() and shot.stat().st_size > 20_000
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    dom = subprocess.run([CHROMIUM, *flags, "--dump-dom", url], capture_output=True, text=True,
                         timeout=60, check=False).stdout
    images = re.findall(r"<img[^>]*>", dom)
    assert len(images) >= 8
    for img in images:
        m = re.search(r'src="data:image/png;base64,([^"]+)"', img)
        assert m, img[:120]
        assert base64.b64decode(m.group(1))[:8] == b"\x89PNG\r\n\x1a\n"
