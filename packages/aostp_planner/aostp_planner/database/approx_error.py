"""The approximation error of a database across its grid: the comparison chapter 9 could not
make ("Daher wird hier nicht der Approximationsfehler angegeben", section 9 introduction).

At sampled interval midpoints (the middle of a grid step along the direction axis, on a grid
line) and, for databases with cross axes, cell centres (the middle of a step in every axis),
the answer the planner gets (:meth:`TrajectoryDatabase.lookup` with its fallback) is compared
with a true optimum there: the best verified of warm solves from both neighbouring nodes'
stored optima and, at a stratified subset, a multistart (``AostpSolver.solve(...,
multistart=True)``). Per point: the relative coefficient error (9.5) (largest over k), the
objective and motion-time gaps [%], the absolute jumps Delta theta, Delta thetadot, Delta A,
Delta Adot (9.12)-(9.23) and the real order-0 / order-1 errors e_0, e_1 (8.10)-(8.11) from
the nearer node. Edge cases: a point no solve verifies counts as ``unsolved``; an answer
without coefficients (scenario 5's fallback keeps theta_0R) counts by method, without errors.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from aostp_planner.database.build import STATUS_OK
from aostp_planner.database.jumps import (
    FALLBACK_METHODS,
    best_from_neighbours,
    coefficient_rel,
    state_differences,
)
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.solve import Solution

#: the error measures of one point, in the order of the distributions
MEASURES = ("coeff_rel", "objective_gap_pct", "runtime_gap_pct", "theta_abs_rad",
            "thetadot_abs_radps", "A_abs_m", "Adot_abs_mps", "e0_rel", "e1_rel")


def distribution(values: Sequence[float]) -> dict[str, float | int | None]:
    """n, min, median, p90, p99 and max of the finite values (None for each if there are
    none; NaN and None values are left out)."""
    a = np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)
    if a.size == 0:
        return {"n": 0, "min": None, "median": None, "p90": None, "p99": None, "max": None}
    q = np.percentile(a, [50, 90, 99])
    return {"n": int(a.size), "min": float(a.min()), "median": float(q[0]), "p90": float(q[1]),
            "p99": float(q[2]), "max": float(a.max())}


def stratified(n: int, k: int, rng: np.random.Generator) -> np.ndarray:
    """k of the indices 0..n-1, one drawn uniformly from each of k equal strata (all n
    if k >= n), sorted."""
    if k >= n:
        return np.arange(n)
    if k <= 0:
        return np.zeros(0, dtype=int)
    edges = np.linspace(0, n, k + 1)
    lo, hi = np.floor(edges[:-1]).astype(int), np.floor(edges[1:]).astype(int)
    return np.array([rng.integers(a, max(b, a + 1)) for a, b in zip(lo, hi, strict=True)])


def candidate_points(db: TrajectoryDatabase) -> list[tuple[str, dict[str, float], int, int]]:
    """Every interval midpoint between two solved nodes along the direction axis, then (with
    cross axes) every cell centre: (kind, values, left node, right node)."""
    c, spec = db.contents, db.spec
    d = spec.direction_index
    names = spec.axis_names
    out = []
    for line in spec.lines():
        for k in range(len(line) - 1):
            left, right = int(line[k]), int(line[k + 1])
            if c.status[left] != STATUS_OK or c.status[right] != STATUS_OK:
                continue
            mid = {n: float(0.5 * (a + b)) for n, a, b in zip(names, c.inputs[left],
                                                              c.inputs[right], strict=True)}
            out.append(("midpoint", mid, left, right))
            idx = np.unravel_index(left, spec.shape)
            cross = [j for j in range(len(names)) if j != d]
            if cross and all(idx[j] < spec.shape[j] - 1 for j in cross):
                centre = dict(mid)
                for j in cross:
                    centre[names[j]] += 0.5 * spec.axes[j].step
                out.append(("cell_centre", centre, left, right))
    return out


def _truth(db: TrajectoryDatabase, values: dict[str, float], nodes: Sequence[int],
           multistart: bool) -> tuple[Solution | None, bool]:
    """Best verified optimum (warm from the nodes, plus a multistart if asked) and whether
    the multistart found a lower objective than the warm solves (by > 1e-9 relative)."""
    warm_best = best_from_neighbours(db, values, list(nodes))
    if not multistart:
        return warm_best, False
    ms = db.solver.solve(db.input_for(values), multistart=True)
    if not ms.verified:
        return warm_best, False
    if warm_best is None:
        return ms, True
    better = ms.objective < warm_best.objective * (1.0 - 1e-9)
    return (ms if better else warm_best), bool(better)


def point_errors(db: TrajectoryDatabase, values: dict[str, float], x: np.ndarray,
                 objective: float, duration: float, truth: Solution, near: int
                 ) -> dict[str, float]:
    """The error measures (:data:`MEASURES`) of an answer ``x`` against ``truth``."""
    diff = state_differences(db, truth.x, x, values)
    ones = np.ones(len(x), dtype=bool)
    e0 = coefficient_rel(truth.x, db.contents.x[near])
    e1 = coefficient_rel(truth.x, db.predict(near, values, ones))
    return {"coeff_rel": float(coefficient_rel(truth.x, x).max()),
            "objective_gap_pct": 100.0 * (objective - truth.objective) / abs(truth.objective),
            "runtime_gap_pct": 100.0 * (duration - truth.duration) / truth.duration,
            **diff.maxima(), "e0_rel": float(e0.max()), "e1_rel": float(e1.max())}


def approximation_error(db: TrajectoryDatabase, sample: int | None = None,
                        multistart: int = 8, seed: int = 0) -> dict[str, Any]:
    """The module's comparison at ``sample`` stratified candidate points (None: all), with
    a multistart at ``multistart`` of them (stratified again). JSON-ready."""
    rng = np.random.default_rng(seed)
    cands = candidate_points(db)
    chosen = stratified(len(cands), len(cands) if sample is None else sample, rng)
    ms_set = set(chosen[stratified(len(chosen), multistart, rng)].tolist())
    d = db.spec.direction_index
    step = db.spec.axes[d].step
    started, cpu0 = time.perf_counter(), time.process_time()
    errors: dict[str, list[float]] = {m: [] for m in MEASURES}
    by_method: dict[str, dict[str, int]] = {}
    by_kind: dict[str, dict[str, list[float]]] = {}
    unsolved = ms_better = ms_done = 0
    worst: dict[str, Any] = {}
    for i in chosen.tolist():
        kind, values, left, right = cands[i]
        result = db.lookup(values)
        m = by_method.setdefault(result.method, {"count": 0, "verified": 0})
        m["count"] += 1
        m["verified"] += int(bool(result.verified))
        truth, better = _truth(db, values, [left, right], i in ms_set)
        ms_done += int(i in ms_set)
        ms_better += int(better)
        if truth is None:
            unsolved += 1
            continue
        if result.x is None:
            continue
        if result.check is not None:
            f, dur = result.check.objective, result.check.duration
        else:  # a fallback solve without a quick check (it did not verify)
            f, dur = result._solution.objective, result._solution.duration
        frac = (values[db.spec.direction] - db.contents.inputs[left, d]) / step
        err = point_errors(db, values, result.x, f, dur, truth, left if frac <= 0.5 else right)
        for key, v in err.items():
            errors[key].append(v)
            by_kind.setdefault(kind, {k: [] for k in MEASURES})[key].append(v)
        if err["coeff_rel"] > worst.get("coeff_rel", -1.0):
            worst = {"values": values, "method": result.method, **err}
    verified = sum(m["verified"] for k, m in by_method.items() if k not in FALLBACK_METHODS)
    return {
        "scenario": db.spec.scenario, "candidates": len(cands), "sample": int(len(chosen)),
        "kinds": {k: int(sum(1 for i in chosen if cands[i][0] == k))
                  for k in ("midpoint", "cell_centre")},
        "multistart_points": ms_done, "multistart_better": ms_better, "unsolved": unsolved,
        "answered_from_database_share": verified / max(len(chosen), 1),
        "by_method": by_method,
        "distributions": {k: distribution(v) for k, v in errors.items()},
        "by_kind": {kind: {k: distribution(v) for k, v in errs.items()}
                    for kind, errs in by_kind.items()},
        "worst": worst, "seed": seed,
        "cpu_s": round(time.process_time() - cpu0, 1),
        "wall_s": round(time.perf_counter() - started, 1),
    }
