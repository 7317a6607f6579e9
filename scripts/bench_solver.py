#!/usr/bin/env python3
"""Benchmark of the AOSTP solver: cold, warm and stage-1 solves (median of repeated runs).

    .venv/bin/python scripts/bench_solver.py [--repeat 7] [--json OUT]

Prints a table and, with --json, writes the figures. Timings are wall-clock medians with the
interquartile range; the machine's load changes them, so quiet machines give cleaner figures.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any


def measure(fn: Callable[[], Any], repeat: int) -> tuple[dict[str, float], Any]:
    times, result = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    q = statistics.quantiles(times, n=4) if len(times) > 1 else [times[0]] * 3
    return {"median_s": statistics.median(times), "q1_s": q[0], "q3_s": q[2],
            "runs": len(times)}, result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()

    from aostp_planner.problem import MassModel
    from aostp_planner.solve import AostpSolver

    t = time.perf_counter()
    solver = AostpSolver()
    figures: dict[str, Any] = {"solver_load_s": time.perf_counter() - t,
                               "compiled": solver.compiled}
    cases = {
        "stage0_deterministic": MassModel(7.5),
        "stage0_robust": MassModel(7.5, 2.5),
    }
    solutions = {}
    for name, mass in cases.items():
        inp = solver.stage0_input(mass)
        stats, sol = measure(lambda inp=inp: solver.solve(inp), args.repeat)
        figures[f"{name}_cold"] = {**stats, "iterations": sol.iterations,
                                   "objective": sol.objective, "t_f": sol.t_f}
        solutions[name] = sol
        moved = solver.stage0_input(MassModel(mass.mean + 0.01, mass.sigma))
        stats, warm = measure(lambda m=moved, s=sol: solver.solve(m, warm=s), args.repeat)
        figures[f"{name}_warm_plus_10g"] = {**stats, "iterations": warm.iterations,
                                            "status": warm.status}
        stats, ipopt = measure(lambda m=moved, s=sol: solver.solve(m, warm=s, newton=False),
                               args.repeat)
        figures[f"{name}_warm_ipopt_plus_10g"] = {**stats, "iterations": ipopt.iterations}
    robust = solutions["stage0_robust"]
    inp1 = solver.stage1_input(robust.trajectory, 0.2, MassModel(7.0, 0.04))
    stats, s1 = measure(lambda: solver.solve(inp1, x0=robust.x), args.repeat)
    figures["stage1_cold_from_theta0R"] = {**stats, "iterations": s1.iterations}
    inp1b = solver.stage1_input(robust.trajectory, 0.2, MassModel(7.01, 0.04))
    stats, _ = measure(lambda: solver.solve(inp1b, warm=s1), args.repeat)
    figures["stage1_warm_plus_10g"] = stats

    t = time.perf_counter()
    proc = subprocess.run([os.path.join(os.path.dirname(sys.executable), "aostp"), "plan",
                           "--mass", "7.5"], capture_output=True, text=True, check=False)
    figures["aostp_plan_process_s"] = time.perf_counter() - t
    figures["aostp_plan_rc"] = proc.returncode
    figures["machine"] = {"cpus": os.cpu_count(), "platform": platform.platform(),
                          "python": platform.python_version()}

    print(f"{'case':<34} {'median':>9} {'IQR':>17} {'iter':>5}")
    for key, value in figures.items():
        if isinstance(value, dict) and "median_s" in value:
            print(f"{key:<34} {value['median_s']:8.4f}s [{value['q1_s']:.4f}, "
                  f"{value['q3_s']:.4f}] {value.get('iterations', ''):>5}")
    print(f"{'aostp plan (whole process)':<34} {figures['aostp_plan_process_s']:8.3f}s")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump(figures, handle, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
