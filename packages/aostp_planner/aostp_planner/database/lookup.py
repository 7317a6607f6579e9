"""Real-time answers from a database: lookup, first-order correction, verification (8.44-8.67).

For a query p_E the containing grid interval along the direction axis is located (nearest
nodes in the other axes). Outside singularity intervals the nearer node of the interval is
expanded per coefficient to zeroth or first order as the decision criterion says
(8.49)-(8.54); the full coefficient vector is assembled with the actual start state (8.60)-
(8.66). Going beyond the dissertation, every candidate is verified at the query's own
parameters before use (limits at both chance masses on the check grid, duration and
objective), and inside a singularity interval both neighbours' predictions are verified and
the one with the lower objective is taken. Only if no candidate verifies does the
scenario's fallback apply: a warm-started CasADi solve, or (scenario 5) keeping theta_0R,
or (scenario 4, with a previous trajectory) keeping that one.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from aostp_planner.config import AostpConfig, default_config
from aostp_planner.database.build import STATUS_OK, margins_dict
from aostp_planner.database.criteria import (
    active_set_change,
    first_order_flags,
    singular_intervals,
)
from aostp_planner.database.spec import GridSpec, default_grids
from aostp_planner.database.storage import (
    DatabaseContents,
    DatabaseError,
    default_path,
    load_database,
)
from aostp_planner.fast_verify import FastVerifier, QuickCheck
from aostp_planner.problem import PlanningInput, StartState, coefficients
from aostp_planner.solve import AostpSolver, Solution
from aostp_planner.trajectory import Trajectory, Verification, shared_basis

__all__ = ["DatabaseError", "LookupResult", "TrajectoryDatabase"]

#: A query may lie up to this many grid steps outside the grid on any axis: it is expanded
#: from the boundary node and, like every answer, verified at its own input before use.
EXTRAPOLATE_STEPS = 1.5

#: (scenario, axis) pairs that may be extrapolated further, in grid steps. Database 5's
#: mass_sigma (step 0.01 kg): sigma enters the stage-1 problem only through the
#: chance-constraint interval and the sigma^2 energy term, so the first-order expansion
#: from sigma = 0.06 kg is exact to 1e-12 relative in the objective up to 0.12 kg (against
#: warm re-solves at means 3, 7.5 and 12 kg; tests/aostp_planner/database/test_lookup.py).
#: The estimator's standard error at t_1 - 50 ms is 0.06-0.10 kg, beyond the
#: dissertation's grid (0.02-0.06 kg).
EXTRAPOLATE_STEPS_BY_AXIS = {(5, "mass_sigma"): 6.0}

#: ``LookupResult.reason`` of an answer expanded from an optimum stored inside the interval.
INNER_REASON = "expanded from a stored optimum inside the interval"

METHODS = ("order0", "order1", "neighbour", "solve", "keep_previous", "reference",
           "approximate_in_singularity", "out_of_range")


@dataclass
class LookupResult:
    """A database answer. ``verified`` is True only for a candidate that passed the check."""

    method: str
    input: PlanningInput | None
    x: np.ndarray | None
    check: QuickCheck | None
    verified: bool
    latency_s: float
    singular: bool = False
    reason: str = ""
    _solution: Solution | None = field(default=None, repr=False)
    _config: AostpConfig | None = field(default=None, repr=False)
    _node: tuple[DatabaseContents, int] | None = field(default=None, repr=False)

    @cached_property
    def trajectory(self) -> Trajectory | None:
        if self._solution is not None:
            return self._solution.trajectory
        if self.x is None or self.input is None:
            return None
        p = self.input.parameter_vector(self._config.problem.k_t, self._config.problem.k_e)
        gb, gt = coefficients(shared_basis(self._config.problem.intervals,
                                            self._config.problem.order), self.x, p)
        st = self.input.start
        return Trajectory(gb, gt, st.t, st.s, self._config)

    @cached_property
    def solution(self) -> Solution | None:
        """A Solution built on demand; its verification is the quick check that accepted it
        (the same limits on the path check grid), not repeated on a time grid."""
        if self._solution is not None or self.trajectory is None:
            return self._solution
        traj = self.trajectory
        assert self.check is not None
        ver = Verification(self.check.max_violation, {}, {}, self.check.peak_torque_ratio,
                           self.check.points, self.check.min_beta)
        margins: dict[tuple[str, int], float] = {}
        if self._node is not None:  # the node's active set: a warm start for later solves
            contents, node = self._node
            lam = np.where(contents.active[node], contents.active_lam[node], 0.0)
            margins = margins_dict(contents.margins[node])
        else:
            from aostp_planner.problem import AostpProblem

            lam = np.zeros(len(AostpProblem(self._config).row_layout))
        return Solution(
            input=self.input, status=self.method, success=True, iterations=0,
            solve_time_s=self.latency_s, x=self.x, lam_g=lam, lam_x=np.zeros(len(self.x)),
            objective=self.check.objective, duration=self.check.duration,
            energy=self.check.energy, trajectory=traj, verification=ver, margins=margins)


@dataclass(frozen=True)
class _HotPath:
    """Per database, for the lookup's hot path: the sensitivity axes' names, the nodes'
    inputs on them (N, S) and dx/dp columns (N, 21, S), the C-order strides of the grid and
    the extrapolation reach of each axis [grid steps]."""

    sens_names: tuple[str, ...]
    inputs: np.ndarray
    jacobian: np.ndarray
    strides: tuple[int, ...]
    reach: tuple[float, ...]


class TrajectoryDatabase:
    """One scenario's database in memory, with its criteria precomputed."""

    def __init__(self, spec: GridSpec, config: AostpConfig, contents: DatabaseContents,
                 solver: AostpSolver | None = None) -> None:
        self.spec = spec
        self.config = config
        self.contents = contents
        self._solver = solver
        self.verifier = FastVerifier(config)
        self._values = [a.values for a in spec.axes]
        self._d = spec.direction_index
        self._sens_index = {name: i for i, name in enumerate(spec.sensitivities)}
        self._axes = [(a.name, a.start, a.step, a.size) for a in spec.axes]
        sens_axes = [(k, self._sens_index[a.name]) for k, a in enumerate(spec.axes)
                     if a.name in self._sens_index]
        self._sens_pos = np.array([k for k, _ in sens_axes], dtype=int)
        self._sens_cols = np.array([col for _, col in sens_axes], dtype=int)
        self._compute_criteria()
        prob = config.problem
        self._k = (prob.k_t, prob.k_e)
        self._distribution = prob.distribution
        self._alpha = prob.alpha_tau

    @classmethod
    def load(cls, scenario: int, config: AostpConfig | None = None,
             path: Path | str | None = None, solver: AostpSolver | None = None
             ) -> TrajectoryDatabase:
        """Load and validate the database of a scenario (DatabaseError on any problem)."""
        config = config or default_config()
        grids = default_grids()
        if scenario not in grids:
            raise DatabaseError(f"scenario {scenario} has no database (grids.yaml: "
                                f"{sorted(grids)})")
        spec = grids[scenario]
        file = Path(path) if path is not None else default_path(scenario)
        return cls(spec, config, load_database(file, spec, config), solver)

    # -- precomputation ----------------------------------------------------------------------
    def _compute_criteria(self) -> None:
        spec, c = self.spec, self.contents
        shape = spec.shape
        d = self._d
        x = np.moveaxis(c.x.reshape(*shape, -1), d, -2)          # (..., n, K)
        p = self._values[d]
        col = self._sens_index.get(spec.direction)
        jac = np.moveaxis(c.jacobian.reshape(*shape, 21, -1), d, -3)  # (..., n, K, S)
        der = jac[..., col]
        act = np.moveaxis(c.active.reshape(*shape, -1), d, -2)
        flat_x = x.reshape(-1, x.shape[-2], x.shape[-1])
        flat_d = der.reshape(-1, der.shape[-2], der.shape[-1])
        flat_a = act.reshape(-1, act.shape[-2], act.shape[-1])
        sing, left, right, change = [], [], [], []
        for xl, dl, al in zip(flat_x, flat_d, flat_a, strict=True):
            sing.append(singular_intervals(xl, p))
            fl, fr = first_order_flags(xl, dl, p)
            left.append(fl)
            right.append(fr)
            change.append(active_set_change(al))
        lead = x.shape[:-2]
        self.singular = np.array(sing).reshape(*lead, -1)           # (..., n-1)
        self.first_left = np.array(left).reshape(*lead, -1, 21)
        self.first_right = np.array(right).reshape(*lead, -1, 21)
        self.active_change = np.array(change).reshape(*lead, -1)
        failed = c.status != STATUS_OK
        if failed.any():  # an interval touching an unsolved point cannot be trusted
            bad = np.moveaxis(failed.reshape(shape), d, -1)
            self.singular |= bad[..., :-1] | bad[..., 1:]

    # -- start state and reference -------------------------------------------------------------
    def start_state(self) -> StartState:
        if self.spec.stage == 1:
            if self.contents.reference is None:
                raise DatabaseError("stage-1 database without its reference trajectory")
            return self.contents.reference.start
        nominal = self.config.problem.nominal
        return StartState(theta=nominal.theta_0, beta=self.config.problem.beta_start)

    @property
    def solver(self) -> AostpSolver:
        if self._solver is None:
            self._solver = AostpSolver(self.config)
        return self._solver

    def reference_solution(self) -> Solution:
        """theta_0R of a stage-1 database exactly as stored (every point of the database
        starts from its state at t_1), verified on the time grid; no re-solve, which could
        land on another local optimum and so start stage 1 away from where the arm is."""
        ref = self.contents.reference
        if ref is None:
            raise DatabaseError(f"database of scenario {self.spec.scenario} has no reference")
        spec = self.spec.reference
        mass = self.config.mass_model(spec.mass_mean, spec.mass_sigma, self._distribution)
        inp = self.solver.stage0_input(mass)
        traj = self.solver.trajectory(inp, ref.x)
        verification = traj.verify(inp.mass.interval)
        f, duration, energy = self.solver.evaluate(inp, ref.x)
        if not verification.ok:
            raise DatabaseError(f"the stored theta_0R of scenario {self.spec.scenario} does not "
                                f"verify (max violation {verification.max_violation:.2e})")
        return Solution(input=inp, status="stored", success=True, iterations=0,
                        solve_time_s=0.0, x=ref.x.copy(),
                        lam_g=np.zeros(len(self.solver.problem.row_layout)),
                        lam_x=np.zeros(len(ref.x)), objective=f, duration=duration,
                        energy=energy, trajectory=traj, verification=verification)

    # -- lookup ---------------------------------------------------------------------------------
    def input_for(self, values: dict[str, float], start: StartState | None = None
                  ) -> PlanningInput:
        nominal = self.config.problem.nominal
        merged = {**dict(self.spec.fixed), **values}
        return self.spec.planning_input(merged, start or self.start_state(), nominal.theta_f,
                                        self._distribution, self._alpha)

    @cached_property
    def _hot(self) -> _HotPath:
        """What :meth:`lookup` and :meth:`predict` read per query, arranged once."""
        c, shape = self.contents, self.spec.shape
        strides = tuple(int(np.prod(shape[k + 1:], dtype=np.int64)) for k in range(len(shape)))
        return _HotPath(
            sens_names=tuple(self._axes[k][0] for k in self._sens_pos),
            inputs=np.ascontiguousarray(c.inputs[:, self._sens_pos]),
            jacobian=np.ascontiguousarray(c.jacobian[:, :, self._sens_cols]),
            strides=strides,
            reach=tuple(EXTRAPOLATE_STEPS_BY_AXIS.get((self.spec.scenario, name),
                                                      EXTRAPOLATE_STEPS)
                        for name, *_ in self._axes))

    def _locate(self, values: dict[str, float]) -> tuple[list[int], float] | str:
        """Grid indices of the interval's left node (nearest in cross axes) and the fraction."""
        idx: list[int] = []
        frac = 0.0
        for k, ((name, start, step, size), reach) in enumerate(
                zip(self._axes, self._hot.reach, strict=True)):
            v = values.get(name)
            if v is None or not math.isfinite(v):
                return f"{name} missing or not finite: {v}"
            pos = (v - start) / step
            if pos < -reach - 1e-9 or pos > size - 1 + reach + 1e-9:
                return (f"{name} = {v} lies outside the database range "
                        f"[{start}, {start + step * (size - 1):.6g}]")
            if k == self._d:
                eta = int(min(max(math.floor(pos), 0), size - 2))
                frac = pos - eta
                idx.append(eta)
            else:
                idx.append(int(min(max(round(pos), 0), size - 1)))
        return idx, frac

    def _flat(self, idx: list[int]) -> int:
        return int(np.ravel_multi_index(idx, self.spec.shape))

    def _interval_key(self, idx: list[int]) -> tuple[int, ...]:
        cross = [i for k, i in enumerate(idx) if k != self._d]
        return (*cross, idx[self._d])

    def predict(self, node: int, values: dict[str, float], flags: np.ndarray) -> np.ndarray:
        """x at the query by (8.49)-(8.54) from a node: first order where flags says so.

        The node's inputs and Jacobian columns of the sensitivity axes come from
        :attr:`_hot` (contiguous copies, the same numbers and the same product as indexing
        the database per call)."""
        hot = self._hot
        dp = np.array([values[name] for name in hot.sens_names]) - hot.inputs[node]
        correction = hot.jacobian[node] @ dp
        return self.contents.x[node] + np.where(flags, correction, 0.0)

    def _candidate(self, inp: PlanningInput, x: np.ndarray,
                   prepared: np.ndarray | None = None) -> QuickCheck:
        """The quick check of the free coefficients x at ``inp``; ``prepared`` =
        ``self.verifier.prepare(inp)`` if the caller has it (one per query)."""
        if prepared is None:
            prepared = self.verifier.prepare(inp)
        return self.verifier.check_free(x, prepared, inp)

    def lookup(self, values: dict[str, float], start: StartState | None = None,
               previous: Solution | None = None, allow_solve: bool = True) -> LookupResult:
        """Answer a query; see the module docstring for the order of attempts."""
        started = time.perf_counter()
        located = self._locate(values)
        if isinstance(located, str):
            return LookupResult("out_of_range", None, None, None, False,
                                time.perf_counter() - started, reason=located,
                                _config=self.config)
        idx, frac = located
        inp = self.input_for(values, start)
        prepared = self.verifier.prepare(inp)
        key = self._interval_key(idx)
        singular = bool(self.singular[key])
        strides = self._hot.strides
        left = sum(i * n for i, n in zip(idx, strides, strict=True))  # C order, as _flat
        right = left + strides[self._d]
        fl, fr = self.first_left[key], self.first_right[key]
        if len(self.contents.inner) and self._inner_nearer(left, frac):
            # an optimum stored inside the interval lies nearer the query than either node
            inner = self._inner_answer(left, values, inp, frac, singular, started)
            if inner is not None:
                return inner
        if not singular:
            order = [(left, fl), (right, fr)] if frac <= 0.5 else [(right, fr), (left, fl)]
            for n_try, (node, flags) in enumerate(order):
                x = self.predict(node, values, flags)
                check = self._candidate(inp, x, prepared)
                if check.ok:
                    method = ("order1" if flags.any() else "order0") if n_try == 0 else "neighbour"
                    return LookupResult(method, inp, x, check, True,
                                        time.perf_counter() - started, False,
                                        _config=self.config, _node=(self.contents, node))
        else:
            best: tuple[float, np.ndarray, QuickCheck, int] | None = None
            for node, flags in ((left, fl), (right, fr)):
                for use in (flags, np.zeros_like(flags)):
                    x = self.predict(node, values, use)
                    check = self._candidate(inp, x, prepared)
                    if check.ok and (best is None or check.objective < best[0]):
                        best = (check.objective, x, check, node)
            if best is not None:
                method = ("approximate_in_singularity" if self.spec.fallback == "approximate"
                          else "neighbour")
                return LookupResult(method, inp, best[1], best[2], True,
                                    time.perf_counter() - started, True, _config=self.config,
                                    _node=(self.contents, best[3]))
        if len(self.contents.inner):
            inner = self._inner_answer(left, values, inp, frac, singular, started)
            if inner is not None:
                return inner
        return self._fallback(inp, values, left if frac <= 0.5 else right, previous,
                              singular, started, allow_solve)

    def _inner_members(self, left: int) -> list[int]:
        """Indices of the optima stored inside the interval right of node ``left``.

        The index is rebuilt whenever the stored optima changed (another array object, e.g.
        after ``InnerPoints.append`` or ``truncate``), so callers never invalidate it."""
        lefts = self.contents.inner.left
        cached = getattr(self, "_inner_by_left", None)
        if cached is None or cached[0] is not lefts:
            by_left: dict[int, list[int]] = {}
            for m, node in enumerate(lefts.tolist()):
                by_left.setdefault(int(node), []).append(m)
            cached = (lefts, by_left)
            self._inner_by_left = cached
        return cached[1].get(left, [])

    def _inner_nearer(self, left: int, frac: float) -> bool:
        """Whether an optimum stored inside this interval lies nearer the query (fraction
        ``frac`` of the step) than the nearer node; such optima (merged solves, ``aostp db
        merge``) are tried before the nodes' predictions."""
        members = self._inner_members(left)
        if not members:
            return False
        gap = min(abs(float(self.contents.inner.frac[m]) - frac) for m in members)
        return gap < min(frac, 1.0 - frac)

    def _inner_answer(self, left: int, values: dict[str, float], inp: PlanningInput,
                      frac: float, singular: bool, started: float) -> LookupResult | None:
        """Consulted when neither node's prediction verifies, and first when a stored optimum
        lies nearer the query than the nearer node: the optima stored inside this interval
        (by the build or ``aostp db merge``; nearest first), each expanded to first order
        (8.49) and to zeroth order, verified like every candidate. None if none verifies or
        the interval has none."""
        inner = self.contents.inner
        members = self._inner_members(left)
        if not members:
            return None
        c = self.contents
        query = np.array([values[self._axes[k][0]] for k in self._sens_pos])
        base = c.inputs[left, self._sens_pos].astype(float)
        step = self._axes[self._d][2]
        d_pos = np.flatnonzero(self._sens_pos == self._d)
        for m in sorted(members, key=lambda m: abs(inner.frac[m] - frac)):
            at = base.copy()
            at[d_pos] += inner.frac[m] * step
            correction = inner.jacobian[m][:, self._sens_cols] @ (query - at)
            for x in (inner.x[m] + correction, inner.x[m]):
                check = self._candidate(inp, x)
                if check.ok:
                    node = left if inner.frac[m] <= 0.5 else left + int(np.prod(
                        self.spec.shape[self._d + 1:]))
                    return LookupResult("neighbour", inp, x, check, True,
                                        time.perf_counter() - started, singular,
                                        reason=INNER_REASON, _config=self.config,
                                        _node=(self.contents, node))
        return None

    def _fallback(self, inp: PlanningInput, values: dict[str, float], node: int,
                  previous: Solution | None, singular: bool, started: float,
                  allow_solve: bool) -> LookupResult:
        fb = self.spec.fallback
        if fb == "reference":
            return LookupResult("reference", inp, None, None, False,
                                time.perf_counter() - started, singular,
                                reason="no verified approximation: keep theta_0R (principle 2)",
                                _config=self.config)
        if fb == "keep_previous" and previous is not None:
            return LookupResult("keep_previous", previous.input, previous.x, None,
                                previous.verified, time.perf_counter() - started, singular,
                                reason="no verified approximation: keep the previous "
                                "trajectory (principle 3)", _solution=previous,
                                _config=self.config)
        if not allow_solve:
            return LookupResult("solve", inp, None, None, False, time.perf_counter() - started,
                                singular, reason="no verified approximation; solve not allowed",
                                _config=self.config)
        warm = self._stored_solution(node, inp)
        sol = self.solver.solve(inp, warm=warm) if warm is not None else self.solver.solve(inp)
        check = self._candidate(inp, sol.x) if sol.verified else None
        return LookupResult("solve", inp, sol.x, check, sol.verified,
                            time.perf_counter() - started, singular,
                            reason="" if sol.verified else f"solve failed: {sol.status}",
                            _solution=sol, _config=self.config)

    def _stored_solution(self, node: int, inp: PlanningInput, *, verify: bool = True,
                         status: str = "stored") -> Solution | None:
        """The stored optimum of a node as a warm start for the query's input (its own
        input, started where ``inp`` starts); None for a node whose solve failed.

        verify: verify it on the time grid again (about 3 ms); False: its verification is
        the one recorded when the database was built (``max_violation``), as for the warm
        seeds of online solves (:mod:`aostp_planner.warm_seeds`), which Newton verifies anyway.
        """
        c = self.contents
        if c.status[node] != STATUS_OK:
            return None
        node_values = dict(zip(self.spec.axis_names, (float(v) for v in c.inputs[node]),
                               strict=True))
        node_inp = self.input_for(node_values, inp.start)
        lam = np.zeros(c.active.shape[1])
        lam[c.active[node]] = c.active_lam[node, c.active[node]]
        traj = self.solver.trajectory(node_inp, c.x[node])
        verification = traj.verify(node_inp.mass.interval) if verify else Verification(
            float(c.max_violation[node]), {}, {}, math.nan, 0, 0.0)
        return Solution(
            input=node_inp, status=status, success=True, iterations=0, solve_time_s=0.0,
            x=c.x[node].copy(), lam_g=lam, lam_x=np.zeros(21), objective=float(c.objective[node]),
            duration=float(c.duration[node]), energy=float(c.energy[node]), trajectory=traj,
            verification=verification, margins=margins_dict(c.margins[node]))

    # -- reporting -------------------------------------------------------------------------------
    def singularity_counts(self) -> dict[str, object]:
        """Singularity intervals per line (Tables 8.1-8.4 form)."""
        per_line = self.singular.reshape(-1, self.singular.shape[-1]).sum(axis=1)
        total = int(per_line.sum())
        intervals = int(self.singular.size)
        return {"total": total, "intervals": intervals,
                "percent": 100.0 * total / max(intervals, 1),
                "per_line": per_line.tolist()}
