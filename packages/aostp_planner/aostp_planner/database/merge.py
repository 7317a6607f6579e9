"""Merge verified online solves into a database as optima inside its intervals.

A solve (:mod:`aostp_planner.solved_cache`) is merged when its input lies inside the
database's grid (not beyond its boundary nodes, on a grid line in the cross axes, between
two nodes along the direction axis) and equals the database's input there in every fixed
component (start state, target, mass model). It is re-verified on the time grid and with
the lookup's quick check (tightening every limit a little if only the latter fails, as the
build does), its sensitivities (8.36) are computed as at a grid node, and it is stored as an
inner point when it improves the database there: the lookup does not answer there from the
database, or answers with a higher objective. Every other solve is reported with the reason
it was skipped.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aostp_planner.database.jumps import FALLBACK_METHODS, quick_checked
from aostp_planner.database.lookup import INNER_REASON, TrajectoryDatabase
from aostp_planner.database.spec import component_value
from aostp_planner.problem import PlanningInput
from aostp_planner.solve import Solution
from aostp_planner.solved_cache import CachedSolve

#: Input components equal to the database's when within this [kg, rad, s, 1/s^2].
_SAME = 1e-9


@dataclass
class MergeEntry:
    """What happened to one cached solve: ``added`` or not, and why not."""

    index: int
    kind: str
    values: dict[str, float] = field(default_factory=dict)
    added: bool = False
    reason: str = ""
    objective: float = float("nan")
    database_objective: float | None = None
    database_method: str = ""

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _mismatch(db: TrajectoryDatabase, inp: PlanningInput, expected: PlanningInput) -> str:
    """Why ``inp`` is not the database's input ``expected`` ('' if it is)."""
    a, b = inp.start, expected.start
    if a.stage != b.stage:
        return f"a stage-{a.stage} solve; database {db.spec.scenario} is of stage {b.stage}"
    same_start = (np.allclose(a.theta, b.theta, rtol=0, atol=_SAME)
                  and np.allclose(a.thetadot, b.thetadot, rtol=0, atol=_SAME)
                  and all(abs(u - v) <= _SAME for u, v in ((a.s, b.s), (a.beta, b.beta),
                                                           (a.t, b.t))))
    if not same_start:
        return f"its start state differs from database {db.spec.scenario}'s"
    if not np.allclose(inp.theta_f, expected.theta_f, rtol=0, atol=_SAME):
        return (f"target theta_f {tuple(round(v, 6) for v in inp.theta_f)} rad differs from "
                f"database {db.spec.scenario}'s {tuple(round(v, 6) for v in expected.theta_f)}")
    m, e = inp.mass, expected.mass
    if abs(m.sigma - e.sigma) > _SAME:
        return (f"mass sigma {m.sigma:g} kg differs from database {db.spec.scenario}'s "
                f"{e.sigma:g} kg")
    if abs(m.mean - e.mean) > _SAME:
        return (f"mass mean {m.mean:g} kg differs from database {db.spec.scenario}'s "
                f"{e.mean:g} kg")
    if m.sigma > 0 and m.distribution != e.distribution:
        return f"{m.distribution} mass distribution, database: {e.distribution}"
    if not np.allclose(m.interval, e.interval, rtol=0, atol=_SAME):
        return "its chance-constraint mass interval (alpha) differs from the database's"
    return ""


def _place(db: TrajectoryDatabase, values: dict[str, float]) -> tuple[int, float] | str:
    """(flat index of the interval's left node, fraction) of a query inside the grid, or why
    it is not inside an interval."""
    d = db.spec.direction_index
    for k, axis in enumerate(db.spec.axes):
        v = values[axis.name]
        tol = 1e-9 * axis.step
        if not axis.start - tol <= v <= axis.stop + tol:
            return (f"{axis.name} = {v:g} lies outside database {db.spec.scenario}'s grid "
                    f"[{axis.start:g}, {axis.stop:g}]")
        pos = (v - axis.start) / axis.step
        if k != d and abs(pos - round(pos)) > 1e-6:
            return (f"{axis.name} = {v:g} lies between grid lines (inner optima lie on grid "
                    "lines of the cross axes)")
    located = db._locate(values)
    if isinstance(located, str):
        return located
    idx, frac = located
    if frac < 1e-6 or frac > 1.0 - 1e-6:
        return f"{db.spec.direction} = {values[db.spec.direction]:g} is a grid node"
    return db._flat(idx), float(frac)


def _reverified(db: TrajectoryDatabase, inp: PlanningInput, cached: CachedSolve
                ) -> Solution | str:
    """The cached solve rebuilt at the database's input and verified (time grid and quick
    check, limits tightened a little more if only the quick check fails), or why not."""
    solver = db.solver
    if len(cached.lam_g) != len(solver.problem.row_layout) or len(cached.x) != 21:
        return "its arrays do not fit this problem's constraint rows"
    traj = solver.trajectory(inp, cached.x)
    verification = traj.verify(inp.mass.interval)
    if not verification.ok:
        return f"does not verify (max violation {verification.max_violation:.2e})"
    f, duration, energy = solver.evaluate(inp, cached.x)
    sol = Solution(input=inp, status="cached", success=True, iterations=0, solve_time_s=0.0,
                   x=cached.x.copy(), lam_g=cached.lam_g.copy(), lam_x=cached.lam_x.copy(),
                   objective=f, duration=duration, energy=energy, trajectory=traj,
                   verification=verification, margins=dict(cached.margins))
    checked = quick_checked(db, inp, sol)
    if checked is None:
        return "verifies on the time grid but fails the lookup's quick check"
    return checked


def merge_solved(db: TrajectoryDatabase, solves: list[CachedSolve]) -> list[MergeEntry]:
    """Add the solves that improve ``db`` to ``db.contents.inner`` (in memory; write the file
    with :func:`aostp_planner.database.storage.write_inner_points`). One entry per solve,
    in order; a later solve at the same input is added only if it improves on the earlier."""
    from aostp_planner.sensitivity import sensitivities

    spec = db.spec
    entries = []
    for i, cached in enumerate(solves):
        entry = MergeEntry(i, cached.kind, objective=cached.objective)
        entries.append(entry)
        inp = cached.input
        if "mass" in spec.axis_names and inp.mass.sigma != 0.0:
            entry.reason = (f"robust solve (sigma {inp.mass.sigma:g} kg); database "
                            f"{spec.scenario} holds deterministic solves")
            continue
        values = {name: component_value(name, inp) for name in spec.axis_names}
        entry.values = values
        placed = _place(db, values)
        if isinstance(placed, str):
            entry.reason = placed
            continue
        left, frac = placed
        expected = db.input_for(values)
        why = _mismatch(db, inp, expected)
        if why:
            entry.reason = why
            continue
        sol = _reverified(db, expected, cached)
        if isinstance(sol, str):
            entry.reason = sol
            continue
        entry.objective = sol.objective
        answer = db.lookup(values, allow_solve=False)
        answered = answer.verified and answer.method not in FALLBACK_METHODS
        if answered:
            entry.database_objective = float(answer.check.objective)
            entry.database_method = answer.method
            if sol.objective >= answer.check.objective - 1e-12 * max(1.0, abs(sol.objective)):
                entry.reason = (f"the database answers there as well (objective "
                                f"{answer.check.objective:.9g} <= {sol.objective:.9g}, "
                                f"{answer.method})")
                continue
        jac = sensitivities(db.solver, sol, spec.sensitivities).matrix(spec.sensitivities)
        inner = db.contents.inner
        inner.append(left, frac, sol.x, jac, sol.objective)
        again = db.lookup(values, allow_solve=False)
        if not (again.verified and again.reason == INNER_REASON):
            inner.truncate(len(inner) - 1)
            entry.reason = "stored, but the lookup did not answer from it: not merged"
            continue
        entry.added = True
    return entries
