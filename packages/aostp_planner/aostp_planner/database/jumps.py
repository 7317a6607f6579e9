"""Approximation quality of a database (chapter 9, Tables 9.1-9.5), and its real error.

Outside singularity intervals, as the dissertation does: every grid point is approximated
from its left neighbour along the direction axis (order per the decision criterion) and
compared with its stored optimum: the largest relative coefficient jump (9.1)-(9.7) and the
largest differences over time of the joint angles, velocities, TCP position and TCP
velocity (9.8)-(9.23). Inside singularity intervals the figure is the error of what the
planner actually does there: the lookup at the interval's midpoint (its verified neighbour
choice, or the fallback) against a true optimum at the midpoint. ``offgrid`` compares the
lookup with true solves at random points between the nodes, the approximation error the
dissertation could not measure.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.model.kinematics import tcp_position, tcp_velocity
from aostp_planner.problem import PlanningInput, coefficients
from aostp_planner.solve import Solution
from aostp_planner.trajectory import Trajectory

FIELDS = ("coeff_rel_max", "theta_abs_rad", "thetadot_abs_radps", "A_abs_m", "Adot_abs_mps")
_SAMPLES = 400


@dataclass
class JumpBlock:
    """Maxima of the five jump heights over a set of comparisons."""

    coeff_rel_max: float = 0.0
    theta_abs_rad: float = 0.0
    thetadot_abs_radps: float = 0.0
    A_abs_m: float = 0.0
    Adot_abs_mps: float = 0.0
    count: int = 0

    def add(self, jumps: dict[str, float]) -> None:
        for key in FIELDS:
            setattr(self, key, max(getattr(self, key), jumps[key]))
        self.count += 1

    def as_dict(self) -> dict[str, float]:
        out = {k: float(getattr(self, k)) for k in FIELDS}
        out["count"] = self.count
        return out


@dataclass
class StateDifferences:
    """(9.8), (9.9), (9.16), (9.17) over time: Delta theta_i(t) [rad], Delta thetadot_i(t)
    [rad/s] (3, N) and Delta A(t) [m], Delta Adot(t) [m/s] (N,) at the times t [s] (N,),
    from the input's start to the later of the two trajectories' ends."""

    t: np.ndarray
    theta: np.ndarray
    thetadot: np.ndarray
    A: np.ndarray
    Adot: np.ndarray

    def maxima(self) -> dict[str, float]:
        """The maxima over time and joints, the keys of :data:`FIELDS` but the first."""
        return {"theta_abs_rad": float(np.max(self.theta)),
                "thetadot_abs_radps": float(np.max(self.thetadot)),
                "A_abs_m": float(np.max(self.A)), "Adot_abs_mps": float(np.max(self.Adot))}


def _trajectory(db: TrajectoryDatabase, inp: PlanningInput, x: np.ndarray) -> Trajectory:
    p = inp.parameter_vector(db.config.problem.k_t, db.config.problem.k_e)
    gb, gt = coefficients(db.verifier.basis, x, p)
    return Trajectory(gb, gt, inp.start.t, inp.start.s, db.config)


def state_differences(db: TrajectoryDatabase, x_true: np.ndarray, x_approx: np.ndarray,
                      values: dict[str, float], samples: int = _SAMPLES) -> StateDifferences:
    """The time courses of the jump heights between two coefficient vectors for the same
    input (the one function behind :func:`compare` and the exported curves)."""
    inp = db.input_for(values)
    trajs = [_trajectory(db, inp, x) for x in (x_true, x_approx)]
    t_end = max(t.t_end for t in trajs)
    times = np.linspace(inp.start.t, t_end, samples)
    states = []
    robot = db.config.robot
    for traj in trajs:
        th, qd, _ = traj.kinematic_state(times)
        states.append((th, qd, tcp_position(robot, th), tcp_velocity(robot, th, qd)))
    (th1, qd1, a1, v1), (th2, qd2, a2, v2) = states
    return StateDifferences(times, np.abs(th1 - th2), np.abs(qd1 - qd2),
                            np.linalg.norm(a1 - a2, axis=0), np.linalg.norm(v1 - v2, axis=0))


def coefficient_rel(x_true: np.ndarray, x_approx: np.ndarray) -> np.ndarray:
    """Relative jump heights (9.5) per free coefficient; denominators below 1e-12 are
    clipped to 1e-12 (a coefficient that is zero at the optimum)."""
    return np.abs(x_true - x_approx) / np.maximum(np.abs(x_true), 1e-12)


def compare(db: TrajectoryDatabase, x_true: np.ndarray, x_approx: np.ndarray,
            values: dict[str, float]) -> dict[str, float]:
    """Jump heights between two coefficient vectors for the same input: the maxima of
    (9.5), (9.8), (9.9), (9.16), (9.17)."""
    diff = state_differences(db, x_true, x_approx, values)
    return {"coeff_rel_max": float(np.max(coefficient_rel(x_true, x_approx))),
            **diff.maxima()}


def _line_nodes(db: TrajectoryDatabase) -> list[np.ndarray]:
    return db.spec.lines()


def _values(db: TrajectoryDatabase, flat: int) -> dict[str, float]:
    return dict(zip(db.spec.axis_names, (float(v) for v in db.contents.inputs[flat]),
                    strict=True))


def best_from_neighbours(db: TrajectoryDatabase, values: dict[str, float],
                         seeds: list[int]) -> Solution | None:
    """Best verified optimum at a query, warm from the stored neighbours."""
    inp = db.input_for(values)
    best = None
    for node in seeds:
        warm = db._stored_solution(node, inp)
        if warm is None:
            continue
        sol = db.solver.solve(inp, warm=warm)
        if sol.verified and (best is None or sol.objective < best.objective):
            best = sol
    return best


def jump_report(db: TrajectoryDatabase, offgrid_points: int = 20, seed: int = 0,
                inside_limit: int | None = None) -> dict[str, object]:
    """Tables 9.1-9.5 (outside/inside) plus the off-grid error and the verified fraction."""
    c = db.contents
    d = db.spec.direction_index
    outside, inside, offgrid = JumpBlock(), JumpBlock(), JumpBlock()
    verified = total = 0
    inside_done = 0
    for line in _line_nodes(db):
        for k in range(len(line) - 1):
            left, right = int(line[k]), int(line[k + 1])
            if c.status[left] != 0 or c.status[right] != 0:
                continue
            idx = list(np.unravel_index(left, db.spec.shape))
            key = db._interval_key(idx)
            mid = {n: 0.5 * (a + b) for n, a, b in zip(db.spec.axis_names, c.inputs[left],
                                                       c.inputs[right], strict=True)}
            result = db.lookup(mid, allow_solve=False)
            total += 1
            verified += result.verified and result.method not in ("solve", "reference",
                                                                  "keep_previous")
            if not db.singular[key]:
                x_approx = db.predict(left, _values(db, right), db.first_left[key])
                outside.add(compare(db, c.x[right], x_approx, _values(db, right)))
            elif inside_limit is None or inside_done < inside_limit:
                truth = best_from_neighbours(db, mid, [left, right])
                answer = result if result.verified else db.lookup(mid)
                if truth is not None and answer.x is not None:
                    inside.add(compare(db, truth.x, answer.x, mid))
                    inside_done += 1
    rng = np.random.default_rng(seed)
    for _ in range(offgrid_points):
        values = {}
        for axis in db.spec.axes:
            values[axis.name] = float(rng.uniform(axis.start, axis.stop))
        result = db.lookup(values)
        idx = db._locate(values)
        if isinstance(idx, str) or result.x is None:
            continue
        nodes = [db._flat(idx[0])]
        right_idx = list(idx[0])
        right_idx[d] += 1
        nodes.append(db._flat(right_idx))
        truth = best_from_neighbours(db, values, nodes)
        if truth is not None:
            offgrid.add(compare(db, truth.x, result.x, values))
    counts = db.singularity_counts()
    return {
        "scenario": db.spec.scenario,
        "singular_intervals": counts["total"],
        "intervals": counts["intervals"],
        "singular_per_line": counts["per_line"],
        "verified_fraction": verified / max(total, 1),
        "outside": outside.as_dict(),
        "inside": inside.as_dict(),
        "offgrid": offgrid.as_dict(),
    }


#: Lookup methods that are a fallback, not an answer from the database's own optima.
FALLBACK_METHODS = ("solve", "reference", "keep_previous")


def _answered(db: TrajectoryDatabase, values: dict[str, float]) -> bool:
    result = db.lookup(values, allow_solve=False)
    return bool(result.verified and result.method not in FALLBACK_METHODS)


#: Extra relative tightening of every limit, tried in turn, for an interval optimum whose
#: time-grid verification passes but whose quick check on the path grid (the lookup's test,
#: tolerance 1e-6) does not: the two grids differ by up to ~1e-6 at an active limit.
_INNER_TIGHTENING = (0.0, 2e-6, 1e-5)


def quick_checked(db: TrajectoryDatabase, inp: PlanningInput, sol: Solution
                  ) -> Solution | None:
    """``sol`` (an optimum at ``inp``) if it also passes the lookup's quick check, else the
    re-solve with every limit tightened by the next step of ``_INNER_TIGHTENING`` that does;
    None if none does. Used for every optimum stored inside an interval (build, merge)."""
    import dataclasses

    from aostp_planner.database.build import MARGIN_KEYS

    for extra in _INNER_TIGHTENING:
        cand = sol
        if extra:
            margins = {k: sol.margins.get(k, 0.0) + extra for k in MARGIN_KEYS}
            cand = db.solver.solve(inp, warm=dataclasses.replace(sol, margins=margins))
        if cand.verified and db._candidate(inp, cand.x).ok:
            return cand
    return None


def _checked_solution(db: TrajectoryDatabase, values: dict[str, float],
                      seeds: list[int]) -> Solution | None:
    """The best verified optimum at a query that also passes the lookup's quick check
    (:func:`quick_checked`); None if none does."""
    truth = best_from_neighbours(db, values, seeds)
    return None if truth is None else quick_checked(db, db.input_for(values), truth)


def complete_intervals(db: TrajectoryDatabase, checks: int = 3, per_interval: int = 3,
                       only: set[int] | None = None) -> dict[str, int]:
    """Store optima inside the intervals where the lookup needs its fallback.

    Every interval between two solved nodes along the direction axis is queried at
    ``checks`` equally spaced interior fractions (1/2 for 1, 1/4, 1/2, 3/4 for 3); where a
    query is not answered from the database, the best verified optimum there (warm from
    both nodes) is stored with its sensitivities (8.36) in ``db.contents.inner``, which the
    lookup consults when neither node verifies; then the interval is checked again, up to
    ``per_interval`` stored optima. ``only``: left nodes of the intervals to check (None:
    all). Edge cases: a query no warm solve verifies stays
    unanswered (counted in ``unsolved``); queries off the grid in the cross axes are not
    checked here (they use the nearest cross node's interval). Returns counts."""
    from aostp_planner.sensitivity import sensitivities

    c = db.contents
    names = db.spec.axis_names
    fractions = [(k + 1) / (checks + 1) for k in range(checks)]
    # the midpoint first: it is the figure jump_report counts
    fractions.sort(key=lambda f: abs(f - 0.5))
    added = unsolved = intervals = 0
    for line in _line_nodes(db):
        for k in range(len(line) - 1):
            left, right = int(line[k]), int(line[k + 1])
            if c.status[left] != 0 or c.status[right] != 0 or (only is not None
                                                                and left not in only):
                continue
            intervals += 1
            stored = 0
            for frac in fractions:
                values = {n: float(a + frac * (b - a)) for n, a, b in
                          zip(names, c.inputs[left], c.inputs[right], strict=True)}
                if _answered(db, values):
                    continue
                if stored >= per_interval:
                    break
                truth = _checked_solution(db, values, [left, right])
                if truth is None:
                    unsolved += 1
                    continue
                jac = sensitivities(db.solver, truth, db.spec.sensitivities).matrix(
                    db.spec.sensitivities)
                c.inner.append(left, frac, truth.x, jac, truth.objective)
                stored += 1
                added += 1
                if not _answered(db, values):
                    unsolved += 1
    return {"intervals": intervals, "inner_points": added, "unsolved": unsolved}
