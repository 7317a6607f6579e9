"""Seed-faithful database builds: what a plain solver meets on the grids of section 8.1.

The normal build (``build.py``) keeps every grid point on the best branch it can find
(multistart anchors, continuation, best-of passes), so hardly any interval of its grids
violates the singularity criterion (8.7). The dissertation computed its grids otherwise:
every point is one SQP solve (section 13.4.3, step A) started from "die von Qu in [48]
benutzten Startwerte der festgelegten Bahn", i.e. one fixed start vector for every input,
with no continuation from neighbours and no search over local optima (chapter 8.1 names
no other start). Two modes here:

* ``independent``: every grid point one cold solve from one fixed start vector, the
  straight joint-space path at the default beta level (``AostpProblem.initial_guess``) for
  stage 0, theta_0R's coefficients for stage 1 (the first start of the normal build's
  stage-1 multistart); closest to the dissertation;
* ``continuation``: along each grid line (the direction axis of grids.yaml) every point
  warm from the previous verified one (``AostpSolver.solve(inp, warm=prev)``: the
  active-set Newton step, IPOPT warm if it fails), the first point of a line (and any point
  after which no verified one precedes on the line) from the fixed start; a plain
  continuation, without multistarts, propagation, best-of or backward passes.

No margin relaxation either. A point whose solve does not verify on the fine time grid is
recorded STATUS_FAILED (never trusted), as in the normal build. The records are those of
``GridBuilder.record``, so ``save_database``, the lookup, ``aostp db jumps`` and the criteria
work on the result unchanged.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aostp_planner.config import AostpConfig
from aostp_planner.database.build import GridBuilder, PointRecord, ReferenceTrajectory
from aostp_planner.database.spec import GridSpec
from aostp_planner.errors import InputError
from aostp_planner.solve import Solution

MODES = ("independent", "continuation")


@dataclass
class AsPublishedBuild:
    """The records of an as-published build (grid order), theta_0R (stage 1) and figures."""

    records: list[PointRecord]
    reference: ReferenceTrajectory | None
    stats: dict[str, Any] = field(default_factory=dict)


def solver_tolerance(config: AostpConfig, tol: float) -> AostpConfig:
    """The config with IPOPT's tolerance set to ``tol`` (> 0), and its acceptable and
    complementarity tolerances raised to it (else those still hold it to 1e-11): a solver
    stopped early, as the published SQP may have been. The config hash changes, so such a
    database loads only with this config."""
    if not (np.isfinite(tol) and tol > 0.0):
        raise InputError(f"solver tolerance must be finite and > 0, got {tol!r}")
    old = config.problem.solver
    solver = dataclasses.replace(old, tol=float(tol),
                                 acceptable_tol=max(float(tol), old.acceptable_tol),
                                 compl_inf_tol=max(float(tol), old.compl_inf_tol))
    return dataclasses.replace(config, problem=dataclasses.replace(config.problem,
                                                                   solver=solver))


def fixed_start(builder: GridBuilder, flat: int) -> np.ndarray:
    """The one start vector of every cold solve: theta_0R's coefficients on a stage-1 grid,
    else the straight path at the default beta level (the fixed path's start values)."""
    if builder.spec.stage == 1 and builder.reference is not None:
        return builder.reference.x.copy()
    return builder.solver.problem.initial_guess(builder.input_at(flat))


def build_as_published(spec: GridSpec, config: AostpConfig, mode: str, *,
                       reference: ReferenceTrajectory | None = None,
                       progress: Callable[[int], None] | None = None) -> AsPublishedBuild:
    """Solve every point of ``spec`` with ``config`` the plain way of ``mode`` (MODES).

    reference: theta_0R of a stage-1 grid (default: solved by multistart, as the normal
    build does). progress: called with the number of points done after each point.
    Returns the records in grid order (one per point, STATUS_FAILED where the solve did not
    verify), with cpu_s = process CPU time of the point's solve and record [s].
    """
    if mode not in MODES:
        raise InputError(f"as-published mode must be one of {', '.join(MODES)}, got {mode!r}")
    started_wall, started_cpu = time.perf_counter(), time.process_time()
    builder = GridBuilder(spec, config, reference=reference)
    records: dict[int, PointRecord] = {}
    done = 0
    for line in spec.lines():
        previous: Solution | None = None
        for flat in (int(f) for f in line):
            t0 = time.process_time()
            inp = builder.input_at(flat)
            if mode == "continuation" and previous is not None:
                sol = builder.solver.solve(inp, warm=previous)
                method = "continuation"
            else:
                sol = builder.solver.solve(inp, x0=fixed_start(builder, flat))
                method = "fixed_start"
            rec = builder.record(flat, sol, method)
            rec.cpu_s = time.process_time() - t0
            records[flat] = rec
            if sol.verified:
                previous = sol
            done += 1
            if progress is not None:
                progress(done)
    ordered = [records[i] for i in range(spec.size)]
    stats = {"as_published": mode,
             "wall_seconds": time.perf_counter() - started_wall,
             "cpu_seconds": time.process_time() - started_cpu,
             "solver_tol": config.problem.solver.tol}
    return AsPublishedBuild(ordered, builder.reference, stats)
