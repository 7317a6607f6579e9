#!/usr/bin/env python3
"""Tabulate the JSON summaries of `aostp cell` runs (one row per file) as Markdown.

    .venv/bin/python scripts/summarize_runs.py runs/scenario*-20bags.json
"""

from __future__ import annotations

import json
import sys


def main(paths: list[str]) -> int:
    print("| scenario | bags | lost | bags/h | cycle s | motion s | effort V^2 s | methods | "
          "planner p50/p99 ms | stage 1 applied | late | manual | stops |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in paths:
        with open(path, encoding="utf-8") as handle:
            d = json.load(handle)
        p = d.get("planner") or {}
        methods = ", ".join(f"{k} {v}" for k, v in sorted((d.get("planner_methods") or {}).items()))
        print(f"| {d['scenario']} | {d['bags_finished']}/{d['bags_requested']} | "
              f"{len(d.get('lost_bags') or [])} | {d['bags_per_hour']:.0f} | "
              f"{d['mean_cycle_time_s']:.3f} | {d['mean_motion_time_s']:.3f} | "
              f"{d['mean_control_effort_V2s']:.4f} | {methods} | "
              f"{1e3 * p.get('latency_p50_s', 0):.2f}/{1e3 * p.get('latency_p99_s', 0):.1f} | "
              f"{d.get('stage1_applied', 0)} | {d.get('late_corrections', 0)} | "
              f"{d.get('manual_handling', 0)} | {d.get('protective_stops', 0)} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
