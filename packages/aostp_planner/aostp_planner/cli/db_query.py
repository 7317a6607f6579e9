"""``aostp db lookup`` and ``aostp db jumps``: query a database and measure its quality."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from aostp_common.scenarios import database_scenarios
from aostp_planner.cli.args import finite_float as _finite
from aostp_planner.errors import InputError


def register_query(sub: Any) -> None:
    look = sub.add_parser("lookup", help="answer one query from a database (JSON)")
    look.add_argument("--scenario", type=int, required=True, choices=database_scenarios())
    look.add_argument("--mass", type=_finite)
    look.add_argument("--mean", type=_finite)
    look.add_argument("--sigma", type=_finite)
    look.add_argument("--target", type=_finite, nargs=3, metavar=("Q1", "Q2", "Q3"))
    look.add_argument("--start-state", type=_finite, nargs=6,
                      metavar=("Q1", "Q2", "Q3", "QD1", "QD2", "QD3"),
                      help="stage 1: measured angles [rad] and velocities [rad/s] at t_1 "
                      "(default: theta_0R at t_1)")
    look.add_argument("--repeat", type=int, default=1, help="measure latency over N calls")
    look.add_argument("--no-solve", action="store_true", help="never fall back to a solve")
    look.add_argument("--path", type=Path, default=None)
    look.add_argument("--json", action="store_true", help="JSON output (the default)")
    look.set_defaults(func=run_lookup)

    jumps = sub.add_parser("jumps", help="jump heights (Tables 9.1-9.5) and off-grid error")
    jumps.add_argument("--scenario", type=int, required=True, choices=database_scenarios())
    jumps.add_argument("--offgrid", type=int, default=20, help="random off-grid points")
    jumps.add_argument("--seed", type=int, default=0)
    jumps.add_argument("--inside-limit", type=int, default=None,
                       help="at most this many singular intervals are re-solved")
    jumps.add_argument("--path", type=Path, default=None)
    jumps.add_argument("--json", action="store_true")
    jumps.add_argument("--curves", type=Path, default=None, metavar="FILE",
                       help="also write the courses of the chapter-9 figures "
                       "(config/jump_curves.yaml) to FILE (JSON)")
    from aostp_planner.database.variants import add_variant_arguments

    add_variant_arguments(jumps)  # a variant database (--k-t, --t1, --axis as it was built)
    jumps.set_defaults(func=run_jumps)
    _register_approx_error(sub)


def _query_values(args: argparse.Namespace, db) -> dict[str, float]:
    names = db.spec.axis_names
    values: dict[str, float] = {}
    if "mass" in names:
        if args.mass is None:
            raise InputError("scenario 2 needs --mass")
        values["mass"] = args.mass
    if "mass_mean" in names:
        if args.mean is None or args.sigma is None:
            raise InputError(f"scenario {db.spec.scenario} needs --mean and --sigma")
        values["mass_mean"], values["mass_sigma"] = args.mean, args.sigma
    if "theta_f1" in names:
        if args.target is None:
            raise InputError(f"scenario {db.spec.scenario} needs --target Q1 Q2 Q3")
        values.update({f"theta_f{i + 1}": v for i, v in enumerate(args.target)})
    return values


def _start(args: argparse.Namespace, db):
    if args.start_state is None:
        return None
    if db.spec.stage != 1:
        raise InputError("--start-state applies to the stage-1 databases (5, 6)")
    from dataclasses import replace

    ref = db.start_state()
    return replace(ref, theta=tuple(args.start_state[:3]), thetadot=tuple(args.start_state[3:]))


def run_lookup(args: argparse.Namespace) -> int:
    from aostp_planner.database.lookup import TrajectoryDatabase

    if args.repeat < 1:
        raise InputError(f"--repeat must be >= 1, got {args.repeat}")
    db = TrajectoryDatabase.load(args.scenario, path=args.path)
    values = _query_values(args, db)
    start = _start(args, db)
    latencies = []
    result = None
    for _ in range(args.repeat):
        t = time.perf_counter()
        result = db.lookup(values, start=start, allow_solve=not args.no_solve)
        latencies.append(time.perf_counter() - t)
    assert result is not None
    if result.method == "out_of_range":
        raise InputError(result.reason)
    gamma = result.trajectory.gamma.tolist() if result.trajectory is not None else None
    check = result.check
    out = {
        "scenario": args.scenario,
        "method": result.method,
        "verified": result.verified,
        "singular": result.singular,
        "reason": result.reason,
        "gamma": gamma,
        "verification": {
            "max_violation": check.max_violation if check else None,
            "objective": check.objective if check else None,
            "t_f": (result.input.start.t + check.duration) if check else None,
        },
        "latency_us": {"median": float(np.median(latencies) * 1e6),
                       "p99": float(np.percentile(latencies, 99) * 1e6),
                       "calls": len(latencies)},
    }
    print(json.dumps(out, indent=None if args.json else 2))
    return 0 if result.verified or result.method in ("reference", "keep_previous") else 1


def _load_variant(args: argparse.Namespace):
    """The variant database of ``--path`` under the configuration and grid its options name."""
    from aostp_planner.config import default_config
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.spec import default_grids
    from aostp_planner.database.storage import load_database
    from aostp_planner.database.variants import from_arguments

    if args.path is None:
        raise InputError("a variant database needs --path")
    config, spec = from_arguments(args, default_config(), default_grids()[args.scenario])
    return TrajectoryDatabase(spec, config, load_database(args.path, spec, config))


def run_jumps(args: argparse.Namespace) -> int:
    from aostp_planner.database.jumps import jump_report
    from aostp_planner.database.lookup import TrajectoryDatabase

    db = _load_variant(args) if args.k_t or args.t_1 or args.axes else \
        TrajectoryDatabase.load(args.scenario, path=args.path)
    report = jump_report(db, offgrid_points=args.offgrid, seed=args.seed,
                         inside_limit=args.inside_limit)
    if args.curves is not None:
        _write_curves(db, args.curves)
    if args.json:
        print(json.dumps(report))
        return 0
    print(f"scenario {report['scenario']}: {report['singular_intervals']} of "
          f"{report['intervals']} intervals singular; verified fraction "
          f"{100 * report['verified_fraction']:.2f} %")
    print(f"{'':>10} {'coeff rel':>10} {'theta rad':>10} {'thd rad/s':>10} {'A m':>10} "
          f"{'Adot m/s':>10} {'n':>6}")
    for block in ("outside", "inside", "offgrid"):
        b = report[block]
        print(f"{block:>10} {b['coeff_rel_max']:10.2e} {b['theta_abs_rad']:10.2e} "
              f"{b['thetadot_abs_radps']:10.2e} {b['A_abs_m']:10.2e} {b['Adot_abs_mps']:10.2e} "
              f"{b['count']:6d}")
    return 0


def _write_curves(db, path: Path) -> None:
    """The chapter-9 courses of ``db`` (database/jump_curves.py) as JSON at ``path``."""
    from aostp_planner.database.jump_curves import jump_curves, load_jump_curve_config

    cfg = load_jump_curve_config()
    if db.spec.scenario not in cfg.scenarios:
        raise InputError(f"config/jump_curves.yaml has no entry for scenario {db.spec.scenario}")
    curves = jump_curves(db, cfg.scenarios[db.spec.scenario], cfg.time_samples,
                         cfg.coefficient_window, cfg.node_count)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(curves, separators=(",", ":")) + "\n")


def _register_approx_error(sub: Any) -> None:
    p = sub.add_parser("approx-error", help="the lookup against fresh optima at interval "
                       "midpoints and cell centres: error distributions (database/approx_error.py)")
    p.add_argument("--scenario", type=int, nargs="+", required=True, choices=database_scenarios())
    p.add_argument("--sample", type=int, default=None,
                   help="stratified sample of the candidate points per database (default: all)")
    p.add_argument("--multistart", type=int, default=8,
                   help="points per database where a multistart joins the warm solves")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None,
                   help="JSON file (scenarios already in it are kept)")
    p.add_argument("--json", action="store_true", help="print the JSON")
    p.set_defaults(func=run_approx_error)


def run_approx_error(args: argparse.Namespace) -> int:
    from aostp_planner.database.approx_error import approximation_error
    from aostp_planner.database.lookup import TrajectoryDatabase

    if (args.sample is not None and args.sample < 1) or args.multistart < 0:
        raise InputError("--sample must be >= 1 and --multistart >= 0")
    reports: dict[int, dict[str, Any]] = {}
    for scenario in args.scenario:
        db = TrajectoryDatabase.load(scenario)
        rep = approximation_error(db, args.sample, args.multistart, args.seed)
        reports[scenario] = rep
        if not args.json:
            dist = rep["distributions"]
            print(f"scenario {scenario}: {rep['sample']} of {rep['candidates']} points "
                  f"({rep['multistart_points']} with multistart), {rep['cpu_s']} CPU s; "
                  f"methods {rep['by_method']}")
            for key in ("coeff_rel", "objective_gap_pct", "runtime_gap_pct", "theta_abs_rad",
                        "thetadot_abs_radps", "A_abs_m", "Adot_abs_mps"):
                d = dist[key]
                if d["n"]:
                    print(f"  {key:>20}: median {d['median']:.2e} p90 {d['p90']:.2e} "
                          f"p99 {d['p99']:.2e} max {d['max']:.2e}")
    if args.out is not None and args.out.exists():  # other scenarios in the file are kept
        kept = json.loads(args.out.read_text()).get("databases", [])
        reports = {**{int(r["scenario"]): r for r in kept}, **reports}
    result = {"seed": args.seed, "databases": [reports[k] for k in sorted(reports)]}
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(result, indent=1) + "\n")
    if args.json:
        print(json.dumps(result))
    return 0
