#!/usr/bin/env python3
"""Same seed, quiet machine and busy machine: the same per-bag outcomes (docs/lockstep.md).

For each scenario, runs ``aostp cell --scenario N --bags K --sim-time --seed S`` twice: once
as it is, once while ``--hogs`` processes keep the cores busy (``while True: pass``). Prints
per scenario whether the per-bag outcomes (tag, method, knowledge, manual handling and its
cause, stage-1 outcome, motion time, control effort) are identical, how many bags were moved,
corrected, late or sent to manual handling, the wall time of each run and the exit codes.
Exit code 0 if every scenario is identical and every run passed, else 1.

    .venv/bin/python scripts/determinism_check.py --scenarios 1 2 3 4 5 6 7 --bags 12 --seed 5
    .venv/bin/python scripts/determinism_check.py --scenarios 3 --faults kill:2:planner --respawn

Every run is isolated: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a random ROS_DOMAIN_ID.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

OUTCOME_KEYS = ("tag", "method", "knowledge", "manual_handling", "manual_cause",
                "stage1_outcome", "motion_time_s", "control_effort_total", "control_effort",
                "known_mass_mean_kg", "known_mass_stddev_kg")


def outcomes(summary: dict[str, Any]) -> list[tuple]:
    """The per-bag outcomes that must not depend on the machine."""
    return [tuple(json.dumps(b.get(k)) for k in OUTCOME_KEYS) for b in summary["bags"]]


def run_cell(args: argparse.Namespace, scenario: int, out: Path, hogs: int) -> tuple[dict, float]:
    """One cell run (with ``hogs`` busy processes around it); (summary, wall s)."""
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               ROS_DOMAIN_ID=str(random.randint(1, 200)))
    cmd = [str(Path(sys.executable).parent / "aostp"), "cell", "--scenario", str(scenario),
           "--bags", str(args.bags), "--sim-time", "--seed", str(args.seed), "--json", str(out)]
    if args.faults:
        cmd += ["--faults", args.faults]
    if args.respawn:
        cmd.append("--respawn")
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(hogs)]
    start = time.monotonic()
    try:
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False,
                              timeout=args.timeout)
        if not out.exists():
            raise SystemExit(f"aostp cell wrote no summary (exit {proc.returncode}): "
                             f"{(proc.stdout + proc.stderr)[-2000:]}")
    finally:
        for p in busy:
            p.kill()
            p.wait()
    return json.loads(out.read_text()), time.monotonic() - start


def counts(s: dict[str, Any]) -> str:
    moved = sum(1 for b in s["bags"] if b.get("report") and not b.get("manual_handling"))
    return (f"moved {moved}/{s['bags_requested']}, stage-1 applied {s['stage1_applied']}, "
            f"late {s['late_corrections']}, late (system) {len(s.get('late_bags', []))}, "
            f"manual {s['manual_handling']}, deadline misses "
            f"{s.get('deadline_misses', {}).get('total', '-')}, exit {s['exit_code']}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", type=int, nargs="+", default=[5])
    parser.add_argument("--bags", type=int, default=12)
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--hogs", type=int, default=2, help="busy processes in the 2nd run")
    parser.add_argument("--faults", default="")
    parser.add_argument("--respawn", action="store_true")
    parser.add_argument("--timeout", type=float, default=1800.0)
    parser.add_argument("--json", type=Path, help="write both runs' summaries here")
    args = parser.parse_args()
    # a SIGTERM unwinds like Ctrl-C, so the busy processes of a running check are killed too
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    ok = True
    results: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in args.scenarios:
            quiet, wall_q = run_cell(args, scenario, Path(tmp) / f"q{scenario}.json", 0)
            loaded, wall_l = run_cell(args, scenario, Path(tmp) / f"l{scenario}.json", args.hogs)
            same = outcomes(quiet) == outcomes(loaded)
            passed = quiet["exit_code"] == 0 and loaded["exit_code"] == 0
            ok = ok and same and passed
            print(f"scenario {scenario}: {'IDENTICAL' if same else 'DIFFERENT'}; "
                  f"quiet {wall_q:.0f} s: {counts(quiet)}; {args.hogs} hogs {wall_l:.0f} s: "
                  f"{counts(loaded)}", flush=True)
            if not same:
                for a, b in zip(outcomes(quiet), outcomes(loaded), strict=False):
                    if a != b:
                        print(f"    quiet {a}\n    busy  {b}")
            results[str(scenario)] = {"identical": same, "quiet": quiet, "loaded": loaded,
                                      "wall_s": [wall_q, wall_l]}
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    print(f"determinism: {'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
