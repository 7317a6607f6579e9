"""The empty return motion theta_f -> theta_0 after the drop-off, planned by the planner.

The return is a plan like every other (spec section 1.4): the deterministic optimum for 0 kg
from the nominal end point back to the nominal start (config/problem.yaml ``nominal``),
solved once per problem definition and verified before use. The planner node publishes it
on /planner/return_reference (SplineTrajectory, stage STAGE_RETURN); the controller checks
it like any reference (baggage_cell_sim/reference_check.py) and runs it after each drop.

Cached on disk next to the compiled solver (``<cache>/<problem key>/return_trajectory.json``:
coefficients, objective, energy); a cached plan is used only if it passes verification
again, else it is solved anew. Pure Python (no ROS). Units: s, rad, V^2 s.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass

import numpy as np

from aostp_planner.codegen.cache import cache_dir
from aostp_planner.codegen.solver import cache_key
from aostp_planner.config import AostpConfig
from aostp_planner.problem import AostpProblem
from aostp_planner.trajectory import Trajectory, Verification

CACHE_FILE = "return_trajectory.json"
EMPTY = (0.0, 0.0)
"""The mass interval of the empty arm, kg."""


class ReturnPlanError(RuntimeError):
    """The return motion could not be planned (the solve failed verification)."""


@dataclass(frozen=True)
class ReturnPlan:
    """The verified return motion (t_start = 0, s_start = 0) with its figures."""

    trajectory: Trajectory
    verification: Verification
    objective: float
    energy: float      # V^2 s
    cached: bool       # True: read from the disk cache, False: solved now


_PLANS: dict[int, ReturnPlan] = {}


def plan_return(config: AostpConfig) -> ReturnPlan:
    """The return motion of ``config`` (memoised per config object, cached on disk).

    Raises :class:`ReturnPlanError` if neither the cache nor a fresh solve verifies.
    """
    memo = _PLANS.get(id(config))
    if memo is not None:
        return memo
    path = cache_dir() / cache_key(AostpProblem(config)) / CACHE_FILE
    plan = _read(path, config)
    if plan is None:
        plan = _solve(config)
        _write(path, plan)
    _PLANS[id(config)] = plan
    return plan


def _read(path, config: AostpConfig) -> ReturnPlan | None:
    """The cached plan if it is complete and passes verification again, else None."""
    try:
        data = json.loads(path.read_text())
        traj = Trajectory(np.asarray(data["gamma_beta"], dtype=float),
                          np.asarray(data["gamma_theta"], dtype=float), 0.0, 0.0, config)
        objective, energy = float(data["objective"]), float(data["energy"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    check = traj.verify(EMPTY)
    return ReturnPlan(traj, check, objective, energy, cached=True) if check.ok else None


def _solve(config: AostpConfig) -> ReturnPlan:
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver(config)
    nominal = config.problem.nominal
    sol = solver.solve(solver.stage0_input(config.mass_model(0.0), theta_f=nominal.theta_0,
                                           theta_0=nominal.theta_f))
    if not sol.verified:
        raise ReturnPlanError(f"return trajectory solve failed: {sol.status}")
    return ReturnPlan(sol.trajectory, sol.verification, float(sol.objective),
                      float(sol.energy), cached=False)


def _write(path, plan: ReturnPlan) -> None:
    """Atomic replace; a read-only cache only costs the next start a solve."""
    traj = plan.trajectory
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"gamma_beta": traj.gamma_beta.tolist(),
                                   "gamma_theta": traj.gamma_theta.tolist(),
                                   "objective": plan.objective, "energy": plan.energy}))
        tmp.replace(path)
    except OSError:
        pass
