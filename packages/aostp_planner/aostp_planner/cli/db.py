"""``aostp db``: build, inspect, check, query and evaluate the trajectory databases."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from aostp_common.scenarios import database_scenarios
from aostp_planner.errors import InputError


def register(subparsers: Any) -> None:
    """Add the ``db`` subcommand with its own subcommands."""
    db = subparsers.add_parser("db", help="trajectory databases (build, info, check, merge, "
                               "lookup, jumps)")
    sub = db.add_subparsers(title="db commands", metavar="DBCOMMAND")

    build = sub.add_parser("build", help="build a scenario database on Dask")
    build.add_argument("--scenario", type=int, required=True, choices=database_scenarios())
    build.add_argument("--workers", type=int, default=None,
                       help="LocalCluster worker processes (default: one per core)")
    build.add_argument("--scheduler", default=None,
                       help="address of an existing Dask scheduler, e.g. tcp://HOST:8786")
    build.add_argument("--output", type=Path, default=None, help="database file to write")
    build.add_argument("--checkpoint", type=Path, default=None,
                       help="checkpoint folder (default: build/db-checkpoints/<hash>)")
    build.add_argument("--fresh", action="store_true", help="ignore an existing checkpoint")
    build.add_argument("--quiet", action="store_true", help="no progress bar")
    build.add_argument("--no-inner", action="store_true",
                       help="store no optima inside intervals after the build")
    build.add_argument("--json", action="store_true", help="JSON result line (the default)")
    _add_variant_arguments(build)
    build.add_argument("--as-published", dest="as_published", default=None,
                       choices=("independent", "continuation"),
                       help="seed-faithful build in one process (database/as_published.py): "
                       "every point from one fixed start, or a plain continuation along "
                       "the lines; needs --output")
    build.add_argument("--solver-tol", dest="solver_tol", type=float, default=None,
                       metavar="TOL", help="with --as-published: IPOPT tolerance (an early "
                       "stop, as the published solver may have made)")
    build.set_defaults(func=run_build)

    for name, helptext in (("info", "show a database's manifest and counts"),
                           ("check", "validate a database against the current problem")):
        p = sub.add_parser(name, help=helptext)
        p.add_argument("--scenario", type=int, required=True, choices=database_scenarios())
        p.add_argument("--path", type=Path, default=None)
        p.add_argument("--json", action="store_true")
        p.set_defaults(func=run_info if name == "info" else run_check)
    merge = sub.add_parser("merge", help="merge the planner's verified online solves "
                           "(solved_cache_file) into a database as optima inside intervals")
    merge.add_argument("--scenario", type=int, required=True, choices=database_scenarios())
    merge.add_argument("--from", dest="source", type=Path, required=True, metavar="FILE",
                       help="solved-cache file the planner wrote at shutdown")
    merge.add_argument("--path", type=Path, default=None,
                       help="database to merge into (default: the scenario's)")
    merge.add_argument("--output", type=Path, default=None, metavar="OUT",
                       help="merged database to write (default: --path, in place)")
    merge.add_argument("--json", action="store_true")
    merge.set_defaults(func=run_merge)
    db.set_defaults(func=lambda args: db.print_help())
    _register_query(sub)


def _register_query(sub: Any) -> None:
    try:
        from aostp_planner.cli.db_query import register_query
    except ImportError:  # the query commands arrive with the lookup module
        return
    register_query(sub)


def _spec(scenario: int):
    from aostp_planner.database.spec import default_grids

    grids = default_grids()
    if scenario not in grids:
        raise InputError(f"no grid for scenario {scenario} in grids.yaml")
    return grids[scenario]


def _add_variant_arguments(parser: Any) -> None:
    from aostp_planner.database.variants import add_variant_arguments

    add_variant_arguments(parser)


def _variant(args: argparse.Namespace, config, spec):
    """The configuration and grid of the ``--k-t`` / ``--t1`` / ``--axis`` variant options
    (database/variants.py); unchanged without them."""
    from aostp_planner.database.variants import from_arguments

    return from_arguments(args, config, spec)


def run_build(args: argparse.Namespace) -> int:
    from aostp_planner.config import default_config
    from aostp_planner.database.distributed import Checkpoint, Progress, build_with_dask
    from aostp_planner.database.storage import database_hash, default_path, save_database
    from aostp_planner.problem import AostpProblem

    config, spec = _variant(args, default_config(), _spec(args.scenario))
    if args.output is None and (config, spec) != (default_config(), _spec(args.scenario)):
        raise InputError("a variant (--k-t, --t1, --axis) needs --output: it must not "
                         "replace the scenario's database")
    if args.as_published or args.solver_tol is not None:
        return _run_as_published(args, config, spec)
    digest = database_hash(config, spec)
    folder = args.checkpoint or Path("build") / "db-checkpoints" / f"s{spec.scenario}-{digest[:12]}"
    if args.fresh and folder.exists():
        for f in folder.glob("*.pkl"):
            f.unlink()
    checkpoint = Checkpoint(folder)
    progress = Progress(spec.size, quiet=args.quiet)
    try:
        from dask.distributed import Client
    except ImportError as exc:
        raise InputError("aostp db build needs dask.distributed, which is not installed: "
                         "pip install 'aostp_planner[distributed]'") from exc

    from aostp_planner.database.distributed import local_client

    if args.scheduler:
        client = Client(args.scheduler)
        workers = len(client.scheduler_info().get("workers", {}))
    else:
        client, workers = local_client(args.workers)
    started = time.perf_counter()
    try:
        records, stats = build_with_dask(spec, config, client, checkpoint, progress)
    except KeyboardInterrupt:
        print(f"\naostp db build: interrupted; resume with the same command (checkpoint "
              f"{folder})", file=sys.stderr)
        return 130
    finally:
        client.close()
    stats["workers"] = workers
    stats["wall_seconds"] = time.perf_counter() - started
    reference = checkpoint.get("reference")
    n_rows = len(AostpProblem(config).row_layout)
    out = args.output or default_path(spec.scenario)
    manifest = save_database(out, spec, config, records, reference, n_rows, stats)
    if spec.build.interval_checks and spec.build.inner_per_interval and not args.no_inner:
        manifest = _complete_intervals(out, spec, config, started)
    print(json.dumps({"path": str(out), "points": manifest["points"],
                      "failed": manifest["failed"], "workers": workers,
                      "wall_seconds": round(manifest["wall_seconds"], 1),
                      "best_of_changed": stats["best_of_changed"],
                      "inner_points": manifest.get("inner_points", 0)}))
    return 0 if manifest["failed"] == 0 else 1


def _run_as_published(args: argparse.Namespace, config, spec) -> int:
    """``--as-published MODE``: the seed-faithful build of as_published.py, sequentially in
    this process (one solve per point), written to ``--output`` (required)."""
    from aostp_planner.database.as_published import build_as_published, solver_tolerance
    from aostp_planner.database.storage import save_database
    from aostp_planner.problem import AostpProblem

    if not args.as_published:
        raise InputError("--solver-tol needs --as-published MODE")
    if args.output is None:
        raise InputError("--as-published needs --output: it must not replace the scenario's "
                         "database")
    if args.solver_tol is not None:
        config = solver_tolerance(config, args.solver_tol)

    def progress(done: int) -> None:
        if not args.quiet and (done % 50 == 0 or done == spec.size):
            print(f"\r{done}/{spec.size} points", end="", file=sys.stderr, flush=True)

    result = build_as_published(spec, config, args.as_published, progress=progress)
    if not args.quiet:
        print(file=sys.stderr)
    n_rows = len(AostpProblem(config).row_layout)
    manifest = save_database(args.output, spec, config, result.records, result.reference,
                             n_rows, result.stats)
    print(json.dumps({"path": str(args.output), "mode": args.as_published,
                      "points": manifest["points"], "failed": manifest["failed"],
                      "wall_seconds": round(result.stats["wall_seconds"], 1),
                      "cpu_seconds": round(result.stats["cpu_seconds"], 1)}))
    return 0


def _complete_intervals(path: Path, spec, config, started: float) -> dict[str, Any]:
    """Store optima inside the intervals the lookup cannot answer (``jumps.py``), in this
    process, and rewrite the file with them; the wall time includes this step."""
    from aostp_planner.database.jumps import complete_intervals
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import load_database, write_inner_points

    db = TrajectoryDatabase(spec, config, load_database(path, spec, config))
    t0 = time.perf_counter()
    counts = complete_intervals(db, spec.build.interval_checks, spec.build.inner_per_interval)
    counts["seconds"] = round(time.perf_counter() - t0, 2)
    return write_inner_points(path, path, db.contents.inner,
                              {"interval_check": counts,
                               "wall_seconds": time.perf_counter() - started})


def run_merge(args: argparse.Namespace) -> int:
    """Re-verify the cached solves inside the database's grid, store those that improve it
    (with sensitivities) as inner points and write the merged file; the others are listed
    with the reason they were skipped. InputError (exit 2) for a file of another problem."""
    from aostp_planner.config import default_config
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.merge import merge_solved
    from aostp_planner.database.storage import default_path, load_database, write_inner_points
    from aostp_planner.solved_cache import read_solved

    config = default_config()
    spec = _spec(args.scenario)
    path = args.path or default_path(args.scenario)
    out = args.output or path
    solves = read_solved(args.source, config)
    db = TrajectoryDatabase(spec, config, load_database(path, spec, config))
    before = len(db.contents.inner)
    entries = merge_solved(db, solves)
    added = sum(e.added for e in entries)
    if added or out != path:
        write_inner_points(path, out, db.contents.inner,
                           {"merged_solves": int(db.contents.manifest.get("merged_solves", 0))
                            + added})
    result = {"path": str(out), "scenario": args.scenario, "solves": len(entries),
              "added": added, "inner_points": before + added,
              "entries": [e.as_dict() for e in entries]}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{out}: {added} of {len(entries)} cached solves merged "
              f"({before + added} inner points)")
        for e in entries:
            where = ", ".join(f"{k} {v:g}" for k, v in e.values.items())
            print(f"  #{e.index} {e.kind} {where or '-'}: "
                  f"{'added' if e.added else 'skipped: ' + e.reason}")
    return 0


def run_info(args: argparse.Namespace) -> int:
    from aostp_planner.database.storage import default_path, read_manifest

    path = args.path or default_path(args.scenario)
    manifest = read_manifest(path)
    manifest["file_bytes"] = path.stat().st_size
    if args.json:
        print(json.dumps(manifest, indent=2))
    else:
        for key in ("scenario", "stage", "points", "inner_points", "failed", "workers",
                    "wall_seconds", "best_of_changed", "built_at", "hash", "file_bytes"):
            print(f"{key:>16}: {manifest.get(key)}")
    return 0


def run_check(args: argparse.Namespace) -> int:
    from aostp_planner.config import default_config
    from aostp_planner.database.storage import default_path, load_database

    path = args.path or default_path(args.scenario)
    contents = load_database(path, _spec(args.scenario), default_config())
    failed = int((contents.status != 0).sum())
    worst = float(contents.max_violation[contents.status == 0].max(initial=0.0))
    result = {"path": str(path), "ok": failed == 0 and worst <= 1e-6, "points": len(contents.x),
              "failed": failed, "max_violation": worst}
    print(json.dumps(result) if args.json else
          f"{path}: {'ok' if result['ok'] else 'NOT OK'}, {result['points']} points, "
          f"{failed} failed, max violation {worst:.2e}")
    return 0 if result["ok"] else 1
