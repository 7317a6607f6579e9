"""``aostp plan``: solve one AOSTP problem and print the result as JSON."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

from aostp_planner.cli.args import finite_float as _finite
from aostp_planner.errors import InputError

SCENARIO_DEFAULTS = {
    # scenario -> (stage, uses the prior mean/sigma when no mass is given)
    1: (0, False), 2: (0, False), 3: (0, True), 4: (0, True),
    5: (1, True), 6: (1, True), 7: (0, True),
}


def register(subparsers: Any) -> None:
    """Add the ``plan`` subcommand."""
    p = subparsers.add_parser(
        "plan",
        help="solve one AOSTP trajectory problem (CasADi + IPOPT) and print JSON",
        description="Plan a time/energy-optimal MANUTEC r3 trajectory that keeps the torque "
        "limits with probability alpha under the payload-mass distribution.",
    )
    p.add_argument("--json", action="store_true", help="JSON output (the default)")
    mass = p.add_argument_group("payload mass")
    mass.add_argument("--mass", type=_finite, help="known payload mass [kg] (deterministic)")
    mass.add_argument("--mean", type=_finite, help="mean payload mass [kg] (robust)")
    mass.add_argument("--sigma", type=_finite, help="standard deviation of the mass [kg]")
    mass.add_argument("--distribution", choices=("normal", "uniform"), default=None)
    mass.add_argument("--mass-uniform", nargs=2, metavar=("LO", "HI"),
                      help="mass uniform on [LO, HI] kg (robust; mean (LO+HI)/2, sigma "
                      "(HI-LO)/sqrt(12)); the chance constraints (6.34)-(6.39) protect the "
                      "central share alpha of [LO, HI] (mean -+ alpha (HI-LO)/2; alpha -> 1: "
                      "all of it), printed as input.mass_interval")
    mass.add_argument("--alpha", type=_finite, default=None,
                      help="probability of keeping the torque limits (default: alpha of "
                      "cell_constants.yaml)")
    p.add_argument("--scenario", type=int, choices=sorted(SCENARIO_DEFAULTS),
                   help="use the scenario's stage and prior (section 8.1)")
    p.add_argument("--start", type=_finite, nargs=3, metavar=("Q1", "Q2", "Q3"),
                   help="start joint angles [rad] (stage 0, default section 8.1)")
    p.add_argument("--target", type=_finite, nargs=3, metavar=("Q1", "Q2", "Q3"),
                   help="end joint angles [rad] (default section 8.1)")
    p.add_argument("--target-point", type=_finite, nargs=3, metavar=("X", "Y", "Z"),
                   help="end point of the TCP in the base frame [m]; joint target by the "
                   "analytic inverse kinematics (branch nearest the nominal target)")
    p.add_argument("--stage", type=int, choices=(0, 1), default=None)
    p.add_argument("--t1", type=_finite, default=None,
                   help="stage 1: correction time [s] on the robust stage-0 trajectory")
    p.add_argument("--kt", type=_finite, default=None,
                   help="time weight k_t (k_e = 1 - k_t); --kt 1 (k_e = 0, pure time) returns "
                   "the NLP's optimal path retimed time-optimally along it (config/problem.yaml "
                   "time_optimal; JSON: time_optimal_retimed true, nlp_t_f the NLP's t_f)")
    p.add_argument("--ke", type=_finite, default=None, help="energy weight k_e")
    p.add_argument("--np", dest="n_points", type=int, default=None,
                   help="number of collocation points n_p")
    p.add_argument("--multistart", action="store_true",
                   help="try several cold starts and keep the best verified optimum")
    p.add_argument("--sample", type=_finite, nargs="+", metavar="T",
                   help="add the state at these times [s]")
    p.set_defaults(func=run)


def _mass_model(args: argparse.Namespace, config: Any):
    from aostp_planner.mass_model import MassModel

    chance = config.problem
    distribution = args.distribution or chance.distribution
    alpha = args.alpha if args.alpha is not None else chance.alpha_tau
    if args.mass is not None and (args.mean is not None or args.sigma is not None):
        raise InputError("give either --mass or --mean/--sigma, not both")
    if args.mass_uniform is not None:
        return _uniform_mass(args, alpha)
    if args.mass is not None:
        if args.mass < 0.0:
            raise InputError(f"--mass must be >= 0 kg, got {args.mass}")
        return MassModel(args.mass, 0.0, distribution, alpha)
    nominal = config.problem.nominal
    mean = args.mean if args.mean is not None else nominal.prior_mean
    sigma = args.sigma if args.sigma is not None else nominal.prior_sigma
    if mean < 0.0:
        raise InputError(f"--mean must be >= 0 kg, got {mean}")
    if sigma < 0.0:
        raise InputError(f"--sigma must be >= 0 kg, got {sigma}")
    if not (0.0 < alpha < 1.0):
        raise InputError(f"--alpha must lie in (0, 1), got {alpha}")
    return MassModel(mean, sigma, distribution, alpha)


def _uniform_mass(args: argparse.Namespace, alpha: float):
    """--mass-uniform LO HI [kg]: the uniform MassModel; InputError (exit 2, one line) for
    another mass option beside it, LO or HI not a finite number (NaN, inf, text), LO > HI,
    LO < 0, HI above the cell's payload limit (cell_constants.yaml max_mass_kg) or alpha
    outside (0, 1). LO = HI: the deterministic mass."""
    from aostp_common.config_schema import cell_constants
    from aostp_planner.mass_model import uniform_mass

    if args.mass is not None or args.mean is not None or args.sigma is not None:
        raise InputError("give either --mass-uniform or --mass / --mean/--sigma, not both")
    if args.distribution not in (None, "uniform"):
        raise InputError(f"--mass-uniform is a uniform distribution, got --distribution "
                         f"{args.distribution}")
    try:
        lo, hi = (float(v) for v in args.mass_uniform)
    except ValueError as exc:
        raise InputError(f"--mass-uniform needs two numbers LO HI [kg], got "
                         f"{' '.join(args.mass_uniform)}") from exc
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InputError(f"--mass-uniform needs finite LO HI [kg], got [{lo}, {hi}]")
    limit = cell_constants().max_mass_kg
    if lo < 0.0:
        raise InputError(f"--mass-uniform LO must be >= 0 kg, got {lo}")
    if lo > hi:
        raise InputError(f"--mass-uniform needs LO <= HI, got [{lo}, {hi}] kg")
    if hi > limit:
        raise InputError(f"--mass-uniform HI must be <= the cell limit {limit:g} kg, got {hi}")
    if not (0.0 < alpha < 1.0):
        raise InputError(f"--alpha must lie in (0, 1), got {alpha}")
    return uniform_mass(lo, hi, alpha)


def _config(args: argparse.Namespace):
    from aostp_common.config_schema import ConfigError
    from aostp_planner.config import default_config

    config = default_config()
    changes: dict[str, Any] = {}
    if args.kt is not None or args.ke is not None:
        k_t = args.kt if args.kt is not None else 1.0 - args.ke
        k_e = args.ke if args.ke is not None else 1.0 - k_t
        changes.update(k_t=k_t, k_e=k_e)
    if args.n_points is not None:
        changes["collocation_points"] = args.n_points
    if args.n_points is not None and args.n_points < 10:
        raise InputError(f"--np must be >= 10, got {args.n_points}")
    if changes:
        try:
            config = config.with_problem(**changes)
        except ConfigError as exc:
            raise InputError(str(exc)) from exc
    return config


def run(args: argparse.Namespace) -> int:
    """Solve and print the JSON result."""
    config = _config(args)
    mass = _mass_model(args, config)
    stage = args.stage
    if stage is None:
        stage = SCENARIO_DEFAULTS[args.scenario][0] if args.scenario else 0
    target = tuple(args.target) if args.target else None
    if args.target_point is not None:
        if target is not None:
            raise InputError("give either --target or --target-point, not both")
        from aostp_planner.model.kinematics import inverse_kinematics_nearest

        solution_ik = inverse_kinematics_nearest(
            config.robot, args.target_point, config.problem.nominal.theta_f, config.limits
        )
        target = tuple(float(v) for v in solution_ik.q)
    if target is not None:
        from aostp_planner.solve import validate_target

        validate_target(target, config)

    from aostp_planner.mass_model import MassModel
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver(config)
    if stage == 0:
        inp = solver.stage0_input(mass, theta_f=target, theta_0=args.start)
        solution = solver.solve(inp, multistart=args.multistart)
    else:
        nominal = config.problem.nominal
        t_1 = args.t1 if args.t1 is not None else nominal.t_1
        # theta_0R: the category prior in the configured (or --distribution) distribution
        prior = MassModel(nominal.prior_mean, nominal.prior_sigma,
                          args.distribution or config.problem.distribution, mass.alpha)
        robust = solver.solve(solver.stage0_input(prior, theta_0=args.start), multistart=True)
        if not (0.0 < t_1 < robust.t_f):
            raise InputError(f"--t1 must lie in (0, {robust.t_f:.3f}) s, got {t_1}")
        inp = solver.stage1_input(robust.trajectory, t_1, mass, theta_f=target)
        solution = solver.solve(inp, x0=robust.x, multistart=args.multistart)
    out = solution.summary()
    trajectory, verified = solution.trajectory, solution.verified
    out["time_optimal_retimed"] = False
    if config.problem.k_e == 0.0 and verified:
        trajectory = _retimed(solution, mass, config, out)
        verified = bool(out["verified"])
    out["stage"] = stage
    out["input"] = {
        "mass_mean": mass.mean, "mass_sigma": mass.sigma, "distribution": mass.distribution,
        "alpha": mass.alpha, "mass_interval": list(mass.interval),
        "theta_start": list(inp.start.theta), "thetadot_start": list(inp.start.thetadot),
        "t_start": inp.start.t, "s_start": inp.start.s, "beta_start": inp.start.beta,
        "theta_f": list(inp.theta_f),
    }
    if mass.distribution == "uniform":
        from aostp_planner.mass_model import uniform_bounds

        out["input"]["uniform_bounds"] = list(uniform_bounds(mass))
    if args.sample:
        samples = trajectory.sample(args.sample, mass.mean)
        out["samples"] = [
            {key: (samples[key][:, i].tolist() if samples[key].ndim == 2 else
                   float(samples[key][i]))
             for key in ("t", "theta", "thetadot", "thetaddot", "tau", "u", "tcp")}
            for i in range(len(args.sample))
        ]
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0 if verified else 1


def _retimed(solution: Any, mass: Any, config: Any, out: dict[str, Any]) -> Any:
    """Pure time (k_e = 0): the time-optimal retiming along the NLP's path
    (:func:`aostp_planner.time_optimal.retime`), verified; ``out`` gets its figures (t_f,
    duration, energy, objective = duration, verification, gamma on the refined knots) and
    the NLP's own (nlp_t_f, nlp_duration, nlp_energy). InputError if no verified retiming."""
    import time

    from aostp_planner.time_optimal import RetimeError, expected_energy, retime

    lo, hi = mass.interval
    started = time.perf_counter()
    try:
        traj = retime(solution.trajectory, config, (max(lo, 0.0), hi))
    except RetimeError as exc:
        raise InputError(f"pure-time retiming failed: {exc}") from exc
    elapsed = time.perf_counter() - started
    check = traj.verify((max(lo, 0.0), hi))
    out.update({
        "time_optimal_retimed": True,
        "nlp_t_f": solution.t_f, "nlp_duration": solution.duration,
        "nlp_energy": solution.energy,
        "t_f": traj.t_end, "duration": traj.duration,
        "energy": expected_energy(traj, config, mass.mean, mass.sigma),
        "objective": traj.duration,
        "verified": check.ok, "max_violation": check.max_violation,
        "peak_torque_ratio": check.peak_torque_ratio,
        "retime_time_s": elapsed,
        "knots": traj.basis.knots.tolist(), "spline_order": traj.basis.order,
        "gamma": traj.gamma.tolist(),
    })
    return traj
