"""aostp report: render the HTML page of a tiny synthesized recording and check it in chromium.

The MCAP is written with mcap_format.BagWriter (the recorder's writer) from CDR-serialized
messages of the five topics the report reads; the page must render in headless Debian
chromium (screenshot of non-trivial size) and every <img> must carry a PNG data URI.
"""

from __future__ import annotations

import base64
import re
import shutil
import subprocess

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.trajectory import Trajectory

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
TAGS = ("0220000001", "0220000002")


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
    from aostp_planner.planner_node import trajectory_to_msg
    from baggage_cell_sim.mcap_format import BagWriter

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

    def put(topic, msg, t):
        ns = int((base + t) * 1e9)
        writer.write(ch[topic], serialize_message(msg), ns, ns)

    for bag, tag in enumerate(TAGS):
        t0 = 3.0 * bag
        ref = trajectory_to_msg(traj, t0)
        ref.tag_number, ref.method, ref.stage = tag, 1, 0
        put("/planner/reference", ref, t0)
        times = np.linspace(0.0, traj.duration, 60)
        s = traj.sample(times, 7.5)
        for k, t in enumerate(times):
            js = JointState(name=["j1", "j2", "j3"], position=s["theta"][:, k].tolist(),
                            velocity=s["thetadot"][:, k].tolist(), effort=s["tau"][:, k].tolist())
            js.header.stamp = _stamp(base + t0 + t)
            put("/r3/joint_states", js, t0 + t)
        est = MassEstimate(tag_number=tag, mean_kg=7.0 + bag, standard_error_kg=0.05,
                           elapsed_since_t0_s=0.2, sample_count=50, valid=True)
        put("/estimator/mass", est, t0 + 0.2)
        put("/planner/status", PlannerStatus(scenario=5, mode="database", lookups=bag + 1,
                                             latency_p50_s=0.004, latency_p99_s=0.02), t0 + 0.3)
        rep = CycleReport(tag_number=tag, scenario=5, true_mass_kg=7.1 + bag,
                          known_mass_mean_kg=7.0 + bag, method=1, motion_time_s=traj.duration,
                          cycle_time_s=traj.duration + 2.0,
                          control_effort=[0.01, 0.02, 0.005], control_effort_total=0.035,
                          peak_torque_ratio=0.4)
        put("/cell/cycle_report", rep, t0 + traj.duration)
    writer.close()


def test_report_renders_in_headless_chromium(tmp_path):
    if CHROMIUM is None:
        pytest.skip("chromium not installed (scripts/bootstrap.sh installs it when run as "
                    "root: apt-get install chromium)")
    from baggage_cell_sim.bench.report import run_report

    run = tmp_path / "run"
    write_tiny_run(run)
    page = run_report(run, tmp_path / "report")
    text = page.read_text()
    assert "<img" in text and "http" not in text.replace("http-equiv", "")  # self-contained
    pngs = sorted((tmp_path / "report").glob("*.png"))
    assert {p.stem for p in pngs} >= {"joints", "torques", "tool_path", "beta", "planner",
                                      "cycles", "mass"}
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
    assert len(images) >= 7
    for img in images:
        m = re.search(r'src="data:image/png;base64,([^"]+)"', img)
        assert m, img[:120]
        assert base64.b64decode(m.group(1))[:8] == b"\x89PNG\r\n\x1a\n"
