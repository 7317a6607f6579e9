"""``aostp cell``: run the baggage cell, every node in its own process (see :mod:`launcher`)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from aostp_common.scenarios import SCENARIO_RANGE, SCENARIOS

SCENARIO_ALIASES = {"mixed": 8}
"""Names ``--scenario`` accepts for a scenario number (8: the mixed flight)."""


def scenario_number(text: str) -> int:
    """A scenario number of the table, or an alias name (argparse type; ArgumentTypeError)."""
    key = text.strip().lower()
    if key in SCENARIO_ALIASES:
        return SCENARIO_ALIASES[key]
    try:
        number = int(key)
    except ValueError:
        number = -1
    if number not in SCENARIOS:
        raise argparse.ArgumentTypeError(
            f"must be {SCENARIO_RANGE[0]}..{SCENARIO_RANGE[1]} or one of "
            f"{', '.join(SCENARIO_ALIASES)}, got {text!r}")
    return number


def register(subparsers: Any) -> None:
    """Add the ``cell`` subcommand to the ``aostp`` command."""
    p = subparsers.add_parser(
        "cell",
        help="run the baggage cell: check-in, vision, estimator, planner, controller "
        "(and recorder) as separate processes; live line per bag and a summary",
        description="Run K bags through the simulated cell in an isolated DDS scope. Exit "
        "code 0 when every bag ended with a CycleReport or a manual-handling record, no node "
        "died and no bag was late because of the system (no stage-0 reference or stage-1 "
        "decision in time; reported, but not failed, when a kill fault or a dead node explains "
        "it); 1 otherwise; 2 on bad options; 130 on Ctrl-C.",
    )
    p.add_argument("--scenario", type=scenario_number, required=True, metavar="N",
                   help=f"scenario {SCENARIO_RANGE[0]}..{SCENARIO_RANGE[1]}, or a name: "
                   + ", ".join(f"{k} ({v})" for k, v in SCENARIO_ALIASES.items()))
    p.add_argument("--bags", type=int, required=True, metavar="K", help="number of bags")
    p.add_argument("--record", type=Path, metavar="DIR",
                   help="record every topic to this (new or empty) bag directory; the JSON "
                   "summary goes to DIR/summary.json and the node logs to DIR/logs/")
    p.add_argument("--sim-time", action="store_true",
                   help="the controller drives /clock faster than real time, in lockstep "
                   "(default: real time)")
    p.add_argument("--seed", type=int, help="random seed of the flight and the simulation")
    p.add_argument("--lockstep", action=argparse.BooleanOptionalAction, default=None,
                   help="lockstep sim time (docs/lockstep.md): sim time never passes a moment "
                   "at which a node must act until it has acted, so the outcome depends on the "
                   "inputs and the seed, not on the machine's load; the default with "
                   "--sim-time (--lockstep is accepted for compatibility). --no-lockstep: "
                   "free-running sim time, for experiments. Real time is never lockstep")
    p.add_argument("--enforce-wall-deadlines", action="store_true",
                   help="a decision that missed its real-time deadline takes its real "
                   "consequence: stage 0 -> manual handling, stage 1 -> keep stage 0 (default: "
                   "counted as a deadline miss only, the outcome stays deterministic)")
    p.add_argument("--json", dest="json_out", type=Path, metavar="OUT",
                   help="write the JSON summary here (default DIR/summary.json with --record)")
    p.add_argument("--timeout", type=float, metavar="S",
                   help="give up after this wall time, s (default 60 + 30 per bag)")
    p.add_argument("--allow-missing-databases", action="store_true",
                   help="let the planner run in solve-only mode if its database file is "
                   "missing (a corrupt or mismatching database is always refused)")
    p.add_argument("--faults", default="", metavar="SPEC",
                   help="test/soak fault injection, comma-separated ROLE:BAG:KIND items: "
                   "checkin:BAG:{malformed,truncated,non_ascii,duplicate,heavy,absurd_mass,"
                   "pounds,absent_weight}, estimator:BAG:{nan,inf,negative_se,huge_se,"
                   "wrong_tag,withhold,late}, vision:BAG:{nan,unreachable,outside_limits,"
                   "outside_range}, kill:BAG:{planner,estimator,vision}[@pickup] (SIGKILL "
                   "when bag BAG is picked, or at its pick-up; the node is restarted, and in "
                   "lockstep sim time waits there for its new instance to be READY)")
    p.add_argument("--cell-config", type=Path, metavar="FILE",
                   help="the simulated cell's configuration (a complete cell.yaml, e.g. the "
                   "dissertation's printed controller gains) instead of the packaged one")
    p.add_argument("--stage1-start", choices=("measured", "reference"),
                   help="where the planner starts stage 1 at t_1: the measured arm state "
                   "(/r3/joint_states, (8.64)-(8.66)) or theta_0R(t_1) (default: the planner's "
                   "config/measured_state.yaml)")
    p.add_argument("--pure-time", action="store_true",
                   help="the planner in pure-time mode (its parameter time_mode:=pure_time): "
                   "every reference it publishes is its usual verified answer retimed "
                   "time-optimally along its path (aostp_planner/time_optimal.py), verified")
    p.add_argument("--mixed-shares", default="", metavar="W/V",
                   help="scenario 8 (mixed): shares of the bags per weight case "
                   "EARLY,LATE,NEVER and per vision case NONE,BEFORE_T0,MID_MOTION, e.g. "
                   "0.15,0.35,0.5/0.6,0.2,0.2 (default: checkin.yaml's mixed_flight)")
    p.add_argument("--namespace", default="/", metavar="NAME",
                   help="run every node of the cell, the launcher's monitor and the recorder "
                   "in the ROS namespace /NAME (topics /NAME/cell/bsm ..., clock /NAME/clock; "
                   "/diagnostics stays global, its statuses named NAME/<node>), so several "
                   "cells share one ROS_DOMAIN_ID (default: the root namespace)")
    p.add_argument("--respawn", action="store_true",
                   help="restart a planner, estimator, vision or recorder process that died "
                   "(the run still fails if one died unexpectedly)")
    p.add_argument("--bsm-weight-uniform", action="store_true",
                   help="scenarios 1 and 2: plan a weighed bag robustly for its true mass "
                   "uniform on [w - resolution/2 - tolerance, w + resolution/2 + tolerance] "
                   "(the check-in scale's; planner config/planner.yaml bsm_weight) instead of "
                   "deterministically at the BSM weight w")
    p.add_argument("--bsm-weight-resolution", type=float, metavar="KG",
                   help="with --bsm-weight-uniform: the scale's resolution, kg")
    p.add_argument("--bsm-weight-tolerance", type=float, metavar="KG",
                   help="with --bsm-weight-uniform: the scale's error bound beyond its "
                   "resolution, kg")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from aostp_planner.cli.main import UsageError
    from aostp_tools.errors import LaunchError
    from aostp_tools.launcher import CellLauncher, Options

    if args.bags < 1:
        raise UsageError(f"--bags must be >= 1, got {args.bags}")
    if args.timeout is not None and not args.timeout > 0:
        raise UsageError(f"--timeout must be > 0 s, got {args.timeout}")
    if args.record is not None and args.record.exists() and (
            not args.record.is_dir() or any(args.record.iterdir())):
        raise UsageError(f"--record {args.record} exists and is not an empty directory")
    scale = (args.bsm_weight_resolution, args.bsm_weight_tolerance)
    if any(v is not None for v in scale) and not args.bsm_weight_uniform:
        raise UsageError("--bsm-weight-resolution/--bsm-weight-tolerance need "
                         "--bsm-weight-uniform")
    if args.bsm_weight_resolution is not None and not 0.0 < args.bsm_weight_resolution <= 15.0:
        raise UsageError(f"--bsm-weight-resolution must lie in (0, 15] kg, got "
                         f"{args.bsm_weight_resolution}")
    if args.bsm_weight_tolerance is not None and not 0.0 <= args.bsm_weight_tolerance <= 15.0:
        raise UsageError(f"--bsm-weight-tolerance must lie in [0, 15] kg, got "
                         f"{args.bsm_weight_tolerance}")
    options = Options(scenario=args.scenario, bags=args.bags, record=args.record,
                      sim_time=args.sim_time, seed=args.seed, lockstep=args.lockstep,
                      enforce_wall_deadlines=args.enforce_wall_deadlines,
                      cell_config=args.cell_config, stage1_start=args.stage1_start,
                      json_out=args.json_out, timeout_s=args.timeout,
                      require_databases=not args.allow_missing_databases,
                      faults=args.faults, respawn=args.respawn,
                      mixed_shares=args.mixed_shares,
                      bsm_weight_uniform=args.bsm_weight_uniform,
                      bsm_weight_resolution_kg=args.bsm_weight_resolution,
                      bsm_weight_tolerance_kg=args.bsm_weight_tolerance,
                      namespace=args.namespace,
                      time_mode="pure_time" if args.pure_time else None)
    try:
        return CellLauncher(options).run()
    except LaunchError as exc:
        raise UsageError(str(exc)) from exc
