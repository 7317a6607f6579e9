#!/usr/bin/env python
"""Sim-time soak of the baggage cell with random faults (docs/reliability.md).

Runs N bags (default 1000) across the scenarios (round robin, one ``aostp cell`` run of
``--per-run`` bags per step, every node its own process) with a seeded random fault schedule:
malformed / truncated / non-ASCII / duplicate BSMs, heavy bags (> 15 kg: manual handling),
absurd true masses (protective stop), NaN / huge-standard-error / withheld / late mass
estimates (scenario 5), unreachable / NaN / out-of-limits / out-of-range vision targets
(scenarios 6, 7), and SIGKILLed planner or estimator processes that the launcher restarts.
The runs are lockstep sim time (the default of ``aostp cell --sim-time``, docs/lockstep.md).
Every figure comes from the typed fields of the launcher's JSON summary (never from prose).

Asserts (exit 1 if any fails, the JSON report says which):

* every bag ends with exactly one CycleReport or an explicit manual-handling record, none lost;
* every run passes (``aostp cell`` exit 0), which includes: no bag late because of the system
  (``late_bags``: no stage-0 reference or stage-1 decision in time) unless a kill fault of that
  run explains it; late bags are counted either way;
* no node died unexpectedly (killed ones are restarted and not counted);
* memory: the RSS of every node process grows by at most ``--rss-growth-mb`` (default
  10 MB) over the second half of its life (one sample per finished bag; the first half is
  warm-up: lazy imports, first lookups, a restarted node loading its database);
* planner wall latency p99 per method (wall time of the decision, ``PlannerVerdict
  .wall_latency_s`` in the summary's ``planner_wall_latency_by_method_ms``) within its budget:
  lookups and fallbacks (ORDER0, ORDER1, NEIGHBOUR, APPROXIMATE_IN_SINGULARITY, FALLBACK_*,
  CACHED_SOLVE) <= ``--lookup-budget-ms`` (default 50 ms), SOLVE <= ``--solve-budget-ms``
  (default 1000 ms: a stage-0 solve must fit in the 1.25 s pick-up dwell).

Reported, not asserted: the planner decisions that would have missed their real-time deadline
(``deadline_misses``, total and per method).

Usage: ``nice -n 10 .venv/bin/python scripts/soak.py --bags 1000 --out runs/soak.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

from aostp_common.scenarios import SCENARIOS

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent

CHECKIN = ("malformed", "heavy", "absurd_mass", "duplicate", "truncated", "non_ascii")
ESTIMATOR = ("nan", "huge_se", "withhold", "late")
VISION = ("unreachable", "nan", "outside_limits", "outside_range")
LOOKUP_METHODS = ("ORDER0", "ORDER1", "NEIGHBOUR", "APPROXIMATE_IN_SINGULARITY",
                  "FALLBACK_REFERENCE", "FALLBACK_KEEP_PREVIOUS", "CACHED_SOLVE")


def fault_schedule(rng: random.Random, scenario: int, bags: int, rate: float,
                   kill_rate: float) -> str:
    """A seeded ``--faults`` spec for one run: about ``rate`` of the bags get a fault."""
    items: list[str] = []
    for bag in range(1, bags + 1):
        if rng.random() >= rate:
            continue
        spec = SCENARIOS[scenario]
        pool = [("checkin", k) for k in CHECKIN]
        if spec.needs_mass_estimate:
            pool += [("estimator", k) for k in ESTIMATOR]
        if spec.needs_vision:
            pool += [("vision", k) for k in VISION]
        role, kind = rng.choice(pool)
        if kind == "duplicate" and bag == 1:
            kind = "malformed"
        items.append(f"{role}:{bag}:{kind}")
    # kills: not on the last bags (the restarted node must be seen working again)
    roles = ("planner", "estimator") if SCENARIOS[scenario].needs_mass_estimate else ("planner",)
    for role in roles:
        if bags >= 6 and rng.random() < kill_rate:
            items.append(f"kill:{rng.randint(2, bags - 3)}:{role}")
    return ",".join(items)


def run_one(scenario: int, bags: int, faults: str, seed: int, out: Path,
            timeout_s: float) -> dict[str, Any]:
    cmd = [str(BIN / "aostp"), "cell", "--scenario", str(scenario), "--bags", str(bags),
           "--sim-time", "--seed", str(seed), "--json", str(out), "--timeout", str(timeout_s)]
    from aostp_planner.database.storage import default_path

    if not default_path(scenario).exists():
        cmd.append("--allow-missing-databases")
    if faults:
        cmd += ["--faults", faults]
    started = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s + 180)
    if not out.exists():
        return {"scenario": scenario, "bags_requested": bags, "exit_code": proc.returncode,
                "failure": "no summary: " + (proc.stderr or proc.stdout)[-800:],
                "wall_s": time.monotonic() - started}
    summary = json.loads(out.read_text())
    summary["wall_s"] = time.monotonic() - started
    summary["stdout_tail"] = proc.stdout[-1500:]
    return summary


def steady_growth_mb(p: dict[str, Any]) -> float:
    """RSS growth [MB] from the middle of a process's samples (one per bag) to its last.

    The first half holds the warm-up (lazy imports, first lookups, a restarted node loading
    its database), which is not a leak; a leak keeps growing through the second half. Old
    summaries without a series: last - first.
    """
    series = p.get("series") or []
    if len(series) >= 4:
        return series[-1] - series[len(series) // 2]
    return p["last"] - p["first"]


def percentile(values: list[float], q: float) -> float | None:
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q / 100.0
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bags", type=int, default=1000)
    ap.add_argument("--per-run", type=int, default=25, help="bags per launcher run")
    ap.add_argument("--scenarios", default="1,2,3,4,5,6,7")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--fault-rate", type=float, default=0.2, help="share of bags with a fault")
    ap.add_argument("--kill-rate", type=float, default=0.5,
                    help="probability per run (>= 6 bags) of killing the planner (and, in "
                    "scenario 5, the estimator)")
    ap.add_argument("--rss-growth-mb", type=float, default=10.0)
    ap.add_argument("--lookup-budget-ms", type=float, default=50.0)
    ap.add_argument("--solve-budget-ms", type=float, default=1000.0)
    ap.add_argument("--timeout-per-bag", type=float, default=40.0, help="wall s")
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "soak.json")
    ap.add_argument("--max-wall", type=float, default=0.0,
                    help="stop starting new runs after this wall time, s (0 = no limit)")
    a = ap.parse_args(argv)
    if a.bags < 1 or a.per_run < 1:
        ap.error("--bags and --per-run must be >= 1")
    scenarios = [int(s) for s in a.scenarios.split(",")]
    rng = random.Random(a.seed)
    work = a.out.parent / (a.out.stem + "_runs")
    work.mkdir(parents=True, exist_ok=True)

    runs: list[dict[str, Any]] = []
    left, i, started = a.bags, 0, time.monotonic()
    while left > 0:
        if a.max_wall and time.monotonic() - started > a.max_wall:
            break
        scenario = scenarios[i % len(scenarios)]
        bags = min(a.per_run, left)
        faults = fault_schedule(rng, scenario, bags, a.fault_rate, a.kill_rate)
        summary = run_one(scenario, bags, faults, a.seed + i, work / f"run{i:03d}_s{scenario}.json",
                          60.0 + a.timeout_per_bag * bags)
        summary["faults_spec"] = faults
        runs.append(summary)
        print(f"soak: run {i} scenario {scenario}: {summary.get('bags_finished', 0)}/{bags} "
              f"bags, exit {summary.get('exit_code')}, lost {summary.get('lost_bags')}, "
              f"late {len(summary.get('late_bags') or [])}, deadline misses "
              f"{(summary.get('deadline_misses') or {}).get('total', 0)}, "
              f"faults {summary.get('faults', {}).get('total', 0)}, restarts "
              f"{summary.get('restarts', {})}, {summary['wall_s']:.0f} s", flush=True)
        left -= bags
        i += 1

    # -- aggregate ------------------------------------------------------------------------------
    failures: list[str] = []
    faults: Counter[str] = Counter()
    latencies: dict[str, list[float]] = {}
    memory: list[dict[str, Any]] = []
    late: list[dict[str, Any]] = []
    misses: Counter[str] = Counter()
    totals = Counter()
    for n, r in enumerate(runs):
        tag = f"run {n} (scenario {r['scenario']})"
        totals["bags_requested"] += r.get("bags_requested", 0)
        totals["bags_finished"] += r.get("bags_finished", 0)
        totals["bags_lost"] += len(r.get("lost_bags", [])) + max(
            0, r.get("bags_requested", 0) - r.get("bags_finished", 0) - len(r.get("lost_bags",
                                                                                  [])))
        totals["duplicate_records"] += len(r.get("duplicate_records", []))
        totals["manual_handling"] += r.get("manual_handling", 0)
        totals["protective_stops"] += r.get("protective_stops", 0)
        totals["late_corrections"] += r.get("late_corrections", 0)
        totals["no_correction"] += r.get("no_correction", 0)
        totals["stage1_applied"] += r.get("stage1_applied", 0)
        for b in r.get("late_bags") or []:
            late.append(dict(b, run=n, scenario=r["scenario"],
                             excused_by=r.get("late_excused_by")))
        totals["late_bags"] += len(r.get("late_bags") or [])
        dm = r.get("deadline_misses") or {}
        totals["deadline_misses"] += dm.get("total", 0)
        misses.update(dm.get("by_method", {}))
        for k, v in r.get("restarts", {}).items():
            totals[f"restarts {k}"] += v
        faults.update(r.get("faults", {}).get("injected", {}))
        if r.get("exit_code") != 0:
            failures.append(f"{tag}: exit {r.get('exit_code')}: {r.get('failure')}")
        if r.get("lost_bags"):
            failures.append(f"{tag}: lost bags {r['lost_bags']}")
        if r.get("duplicate_records"):
            failures.append(f"{tag}: more than one record for {r['duplicate_records']}")
        if r.get("nodes_died"):
            failures.append(f"{tag}: nodes died {r['nodes_died']}")
        for p in r.get("rss_mb", []):
            entry = dict(p, run=n, scenario=r["scenario"])
            memory.append(entry)
            if p["killed"] or p["samples"] < 2 or p["first"] is None:
                continue
            growth = steady_growth_mb(p)
            entry["steady_growth_mb"] = growth
            if growth > a.rss_growth_mb:
                failures.append(f"{tag}: {p['role']} RSS grew {growth:.1f} MB over the second "
                                f"half of its life ({p['first']:.1f} -> {p['last']:.1f} MB)")
        by_method = (r.get("planner_wall_latency_by_method_ms")
                     or r.get("planner_latency_by_method_ms") or {})   # older summaries
        for method, st in by_method.items():
            latencies.setdefault(method, []).extend(st.get("samples", []))
    latency = {}
    for method, values in sorted(latencies.items()):
        budget = a.solve_budget_ms if method == "SOLVE" else a.lookup_budget_ms
        p99 = percentile(values, 99)
        latency[method] = {"n": len(values), "p50_ms": percentile(values, 50), "p99_ms": p99,
                           "max_ms": max(values), "budget_p99_ms": budget,
                           "within_budget": p99 is not None and p99 <= budget}
        if p99 is not None and p99 > budget:
            failures.append(f"planner wall latency {method}: p99 {p99:.1f} ms > "
                            f"{budget:g} ms")
    by_role: dict[str, dict[str, Any]] = {}
    for p in memory:
        if p["first"] is None:
            continue
        d = by_role.setdefault(p["role"], {"processes": 0, "first_mb": [], "last_mb": [],
                                           "max_growth_mb": 0.0,
                                           "max_steady_growth_mb": 0.0})
        d["processes"] += 1
        d["first_mb"].append(round(p["first"], 1))
        d["last_mb"].append(round(p["last"], 1))
        if not p["killed"]:
            d["max_growth_mb"] = max(d["max_growth_mb"], round(p["last"] - p["first"], 1))
            d["max_steady_growth_mb"] = max(d["max_steady_growth_mb"],
                                            round(steady_growth_mb(p), 1))
    if totals["bags_lost"]:
        failures.append(f"{totals['bags_lost']} bag(s) lost")
    report = {
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
        "settings": {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(a).items()},
        "runs": len(runs), "wall_time_s": time.monotonic() - started,
        "bags": dict(totals),
        "faults_injected": dict(faults), "faults_total": sum(faults.values()),
        "memory_by_role": by_role,
        "memory": memory,
        "planner_wall_latency_ms": latency,
        "planner_latency_ms": latency,   # old name of the same figure
        "late_bags": late,
        "deadline_misses": {"total": totals["deadline_misses"], "by_method": dict(misses)},
        "failures": failures, "ok": not failures,
        "per_run": [{k: r.get(k) for k in ("scenario", "bags_requested", "bags_finished",
                                           "exit_code", "failure", "lost_bags", "faults_spec",
                                           "restarts", "manual_handling", "protective_stops",
                                           "late_corrections", "no_correction",
                                           "stage1_applied", "late_bags", "late_excused_by",
                                           "deadline_misses", "wall_s", "logs")}
                    for r in runs],
    }
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(report, indent=2) + "\n")
    walls = ", ".join(f"{k} p50 {v['p50_ms']:.1f}/p99 {v['p99_ms']:.1f} ms"
                      for k, v in latency.items())
    print(f"soak: planner wall latency per method: {walls or 'none'}; deadline misses "
          f"{totals['deadline_misses']} {dict(misses) or ''}", flush=True)
    print(f"soak: {totals['bags_finished']}/{totals['bags_requested']} bags in {len(runs)} runs, "
          f"{sum(faults.values())} faults, lost {totals['bags_lost']}, late (system) "
          f"{totals['late_bags']}, "
          f"{'OK' if not failures else 'FAILED: ' + '; '.join(failures[:5])}; report {a.out}")
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
