#!/usr/bin/env python3
"""Stage 1 from the measured arm state or from theta_0R(t_1), with the cell's and the printed
controller gains: scenario 5 runs of ``aostp cell`` and a table of what the controller saw.

Usage (from the repository root; ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE as for every
cell run)::

    .venv/bin/python scripts/stage1_start_comparison.py --bags 20 --seed 11 --out runs/s1cmp
    .venv/bin/python scripts/stage1_start_comparison.py --analyze runs/s1cmp   # table only

Four runs, same seed, sim time (lockstep): {cell gains (cell.yaml: kp 400, kd 40), printed
gains (dissertation (5.26)/(5.27): kp 34.08, kd 0.89/1.12/1.34, a copy of cell.yaml with only
the gains changed)} x {``--stage1-start measured``, ``reference``}. Per run, from the MCAP
recording (/r3/joint_states, /planner/reference, /cell/cycle_report):

* e(t_1): tracking error at the switch, max over joints |theta_arm(t_1) - theta_0R(t_1)|;
* jump: what the controller sees at the switch, |theta_ref1(t_1) - theta_arm(t_1)| [mrad] and
  |thetadot_ref1(t_1) - thetadot_arm(t_1)| [mrad/s] (bags whose stage 1 was applied);
* e after t_1: max over joints and [t_1, t_f] of |theta_arm - theta_active_ref|;
* control effort, motion time and final position error (CycleReport), stage-1 outcomes.

theta_arm is the controller's measured joint state (encoder angle, tachometer velocity),
linearly interpolated to t_1 between the samples around it (250 Hz). Figures: mean / max over
the bags.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CELL_YAML = ROOT / "packages/baggage_cell_sim/baggage_cell_sim/config/cell.yaml"
PRINTED_KP = "[34.08, 34.08, 34.08]"
PRINTED_KD = "[0.89, 1.12, 1.34]"
CONFIGS = (("cell", "measured"), ("cell", "reference"), ("printed", "measured"),
           ("printed", "reference"))
OUTCOMES = {0: "NONE", 1: "APPLIED", 2: "NO_CORRECTION", 3: "LATE", 4: "REJECTED",
            5: "DEADLINE_MISSED", 6: "NODE_RESTARTED"}


def printed_gains_yaml(out: Path) -> Path:
    """A copy of cell.yaml with the dissertation's printed gains (nothing else changed)."""
    text = CELL_YAML.read_text()
    text, n_kp = re.subn(r"^(\s*kp:\s*)\[[^\]]*\]", rf"\g<1>{PRINTED_KP}", text, flags=re.M)
    text, n_kd = re.subn(r"^(\s*kd:\s*)\[[^\]]*\]", rf"\g<1>{PRINTED_KD}", text, flags=re.M)
    if (n_kp, n_kd) != (1, 1):
        raise SystemExit(f"cell.yaml: expected one kp and one kd line, found {n_kp}, {n_kd}")
    path = out / "cell_printed_gains.yaml"
    path.write_text(text)
    return path


def run_cell(out: Path, gains: str, start: str, bags: int, seed: int) -> Path:
    """One ``aostp cell`` run recorded to out/<gains>_<start>; returns the directory."""
    record = out / f"{gains}_{start}"
    cmd = [str(ROOT / ".venv/bin/aostp"), "cell", "--scenario", "5", "--bags", str(bags),
           "--sim-time", "--seed", str(seed), "--record", str(record), "--stage1-start", start]
    if gains == "printed":
        cmd += ["--cell-config", str(printed_gains_yaml(out))]
    print("$ " + " ".join(cmd), flush=True)
    rc = subprocess.run(cmd, cwd=ROOT, env=os.environ.copy()).returncode
    if rc != 0:
        print(f"(exit code {rc})", flush=True)
    return record


@dataclass
class BagFigures:
    tag: str
    e_t1: float = float("nan")
    jump: float = float("nan")
    jump_v: float = float("nan")
    e_after: float = float("nan")
    effort: float = float("nan")
    motion: float = float("nan")
    final: float = float("nan")
    outcome: str = ""


@dataclass
class RunFigures:
    bags: list[BagFigures] = field(default_factory=list)


MAX_SAMPLE_GAP_S = 0.0045
"""Samples around t_1 at most this far apart (one 250 Hz period and a margin); else the bag's
figures at t_1 are not computed (a recording that lost samples)."""


def _interp(ts: np.ndarray, values: np.ndarray, t: float) -> np.ndarray | None:
    """Linear interpolation of (N, 3) samples to time t; None without samples around t that
    are at most MAX_SAMPLE_GAP_S apart."""
    k = int(np.searchsorted(ts, t, side="right"))
    if k == 0 or k >= ts.size + (1 if ts.size and abs(ts[-1] - t) < 1e-9 else 0):
        return None
    lo, hi = ts[k - 1], ts[min(k, ts.size - 1)]
    if abs(lo - t) > 1e-9 and hi - lo > MAX_SAMPLE_GAP_S:
        return None
    return np.array([np.interp(t, ts, values[:, i]) for i in range(3)])


def analyze(record: Path) -> RunFigures:
    """The figures of one recorded run (module docstring)."""
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from aostp_common import topics
    from aostp_common.stamps import stamp_to_s
    from aostp_msgs.msg import CycleReport, SplineTrajectory
    from aostp_planner.config import default_config
    from aostp_planner.conversions import msg_to_trajectory
    from aostp_tools.recording.reader import iter_cell_messages, recording_namespace

    config = default_config()
    js_t, js_q, js_qd = [], [], []
    refs: dict[tuple[str, int], object] = {}
    reports = []
    wanted = (topics.JOINT_STATES, topics.REFERENCE, topics.CYCLE_REPORT)
    for m in iter_cell_messages(record, wanted, recording_namespace(record)):
        if m.topic == topics.JOINT_STATES:
            js = deserialize_message(m.data, JointState)
            js_t.append(stamp_to_s(js.header.stamp))
            js_q.append(list(js.position)[:3])
            js_qd.append(list(js.velocity)[:3])
        elif m.topic == topics.REFERENCE:
            ref = deserialize_message(m.data, SplineTrajectory)
            refs[(ref.tag_number, int(ref.stage))] = ref     # the last one of a tag and stage
        else:
            reports.append(deserialize_message(m.data, CycleReport))
    order = np.argsort(js_t)
    ts, q, qd = np.asarray(js_t)[order], np.asarray(js_q)[order], np.asarray(js_qd)[order]
    out = RunFigures()
    t_1_s = config.problem.nominal.t_1
    for rep in reports:
        fig = BagFigures(rep.tag_number, effort=rep.control_effort_total,
                         motion=rep.motion_time_s,
                         final=float(np.max(np.abs(rep.final_position_error_rad))),
                         outcome=OUTCOMES.get(int(rep.stage1_outcome), str(rep.stage1_outcome)))
        out.bags.append(fig)
        s0 = refs.get((rep.tag_number, 0))
        if s0 is None:
            continue
        ref0 = msg_to_trajectory(s0, config)
        t0 = stamp_to_s(s0.start_time)
        t1 = t0 + t_1_s
        th0, _, _ = ref0.kinematic_state(t1)
        arm_q, arm_qd = _interp(ts, q, t1), _interp(ts, qd, t1)
        if arm_q is None or arm_qd is None:
            fig.outcome += " (no samples at t_1 recorded)"
            continue
        fig.e_t1 = float(np.max(np.abs(arm_q - th0[:, 0])))
        s1 = refs.get((rep.tag_number, 1))
        active = ref0
        if s1 is not None and fig.outcome == "APPLIED":
            ref1 = msg_to_trajectory(s1, config)
            th1, qd1, _ = ref1.kinematic_state(t1)
            fig.jump = float(np.max(np.abs(th1[:, 0] - arm_q)))
            fig.jump_v = float(np.max(np.abs(qd1[:, 0] - arm_qd)))
            active = ref1
        t_end = active.t_end
        sel = (ts >= t1 - 1e-9) & (ts <= t_end)
        if np.any(sel) and np.max(np.diff(ts[sel]), initial=0.0) <= MAX_SAMPLE_GAP_S:
            th_a, _, _ = active.kinematic_state(ts[sel])
            fig.e_after = float(np.max(np.abs(q[sel].T - th_a)))
    return out


def _stat(values: list[float], scale: float = 1.0, digits: int = 1) -> str:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float) * scale
    if v.size == 0:
        return "-"
    return f"{v.mean():.{digits}f} / {v.max():.{digits}f}"


def table(runs: dict[tuple[str, str], RunFigures]) -> str:
    """The comparison table (Markdown)."""
    head = ("| gains | stage-1 start | bags | e(t_1) mrad | jump mrad | jump mrad/s | "
            "e after t_1 mrad | effort V^2 s | motion s | final error mrad | stage-1 outcomes |")
    lines = [head, "|" + "---|" * 11]
    for (gains, start), r in runs.items():
        b = r.bags
        outcomes = Counter(x.outcome for x in b)
        lines.append(
            f"| {gains} | {start} | {len(b)} | {_stat([x.e_t1 for x in b], 1e3)} | "
            f"{_stat([x.jump for x in b], 1e3)} | {_stat([x.jump_v for x in b], 1e3)} | "
            f"{_stat([x.e_after for x in b], 1e3)} | "
            f"{_stat([x.effort for x in b], 1.0, 5)} | {_stat([x.motion for x in b], 1.0, 3)} | "
            f"{_stat([x.final for x in b], 1e3, 2)} | "
            + ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bags", type=int, default=20)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--out", type=Path, help="new folder for the four recorded runs")
    ap.add_argument("--analyze", type=Path, help="only print the table of an earlier --out")
    a = ap.parse_args(argv)
    if a.analyze is None and a.out is None:
        ap.error("give --out (run and analyse) or --analyze")
    folder = a.analyze or a.out
    if a.analyze is None:
        folder.mkdir(parents=True, exist_ok=False)
        for gains, start in CONFIGS:
            run_cell(folder, gains, start, a.bags, a.seed)
    runs = {}
    for gains, start in CONFIGS:
        record = folder / f"{gains}_{start}"
        if record.exists():
            runs[(gains, start)] = analyze(record)
    print(table(runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
