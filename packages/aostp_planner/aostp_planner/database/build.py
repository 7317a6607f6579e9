"""Building a database grid: anchors by multistart, continuation, and a targeted best-of.

The NLP has several local optima per input, so a one-directional sweep stores whichever
branch it happens to follow. The build therefore runs in three phases, each a set of
independent work units (so a distributed engine can run them, see ``distributed.py``):

A. anchors: a multistart solve at every ``anchor_spacing``-th point of every
   ``anchor_lines``-th grid line;
B. continuation: every segment of ``chunk`` consecutive points along a line is swept warm
   (``AostpSolver.solve(inp, warm=neighbour)``: the active-set Newton step first, IPOPT
   warm if it fails), starting from its nearest anchor. Where the sweep detects a branch
   switch (the Newton step fails, or the interval violates the singularity criterion (8.7)),
   and for a jump (8.7) the point is re-solved by a multistart too (``switch_multistart``)
   and the better optimum kept; a point whose warm solve does not verify is always retried
   from a multistart and recorded as failed if that fails too (it is never trusted). Inside
   the segment the better branch is then propagated from every switch towards the points
   already swept (see :meth:`GridBuilder.propagate`), and with ``backward_pass`` every point is also
   re-solved once from its right neighbour;
C. best of across segments: from every segment boundary each side is re-solved warm from
   the other, and an improvement is propagated along the line until it stops improving.

Only points where a neighbour's warm solution beats the stored one are re-solved more than
once, so the cost is about one warm solve per point plus the multistarts. Every jump left in
the grid is then a property of the problem, not of the sweep direction.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from aostp_planner.config import AostpConfig, default_config
from aostp_planner.database.criteria import singular_intervals
from aostp_planner.database.spec import GridSpec
from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.sensitivity import sensitivities
from aostp_planner.solve import AostpSolver, Solution

#: Kinds x joints of the per-point tightening margins, in storage order.
MARGIN_KEYS = tuple((k, j) for k in ("tau_lo", "tau_hi", "theta", "thetadot_sq", "beta")
                    for j in range(3))
STATUS_OK, STATUS_FAILED = 0, 1
#: Relative objective improvement that counts as a better optimum. The same optimum reached
#: along different paths differs by up to ~1e-6 (IPOPT's relaxed bounds, different fine-grid
#: tightening margins); distinct local optima differ by 1e-4 to 1e-2.
_BETTER = 1e-5


#: Margin relaxation (:meth:`GridBuilder.relax`): the slack kept below a limit after the cut,
#: and the least cut worth a re-solve (relative to the limit).
_RELAX_KEEP, _RELAX_MIN = 2e-7, 1e-6
#: Tightening margin kind -> the verification's figure for it.
_VERIFY_KIND = {"tau_lo": "tau", "tau_hi": "tau", "theta": "theta", "thetadot_sq": "thetadot"}

#: Relative improvement for which a candidate already solved replaces the stored optimum
#: (without further solves): nearby local optima differ by 1e-7 to 1e-5 too.
_KEEP = 1e-9


def _beats(cand: Solution, current: Solution, by: float = _BETTER) -> bool:
    """cand is verified and either current is not or cand's objective is lower by more than
    the relative ``by``."""
    if not cand.verified:
        return False
    if not current.verified:
        return True
    return cand.objective < current.objective - by * abs(current.objective)


@dataclass
class PointRecord:
    """What the database stores of one grid point."""

    flat: int
    x: np.ndarray                 # (21,) optimal free coefficients
    jacobian: np.ndarray          # (21, n_sens) d x*/d component
    objective: float
    duration: float               # s
    energy: float                 # V^2 s
    status: int                   # STATUS_OK or STATUS_FAILED
    max_violation: float
    active_rows: np.ndarray       # indices of strictly active constraint rows
    active_lam: np.ndarray        # their multipliers
    margins: np.ndarray           # (15,) relative tightening per MARGIN_KEYS
    method: str = ""              # how the stored optimum was found
    iterations: int = 0
    cpu_s: float = 0.0            # CPU time of the work unit spent on this point [s]


@dataclass
class ReferenceTrajectory:
    """theta_0R of the stage-1 databases, and the stage-1 start state taken from it."""

    x: np.ndarray
    start: StartState
    objective: float


def margins_vector(margins: dict[tuple[str, int], float]) -> np.ndarray:
    return np.array([margins.get(k, 0.0) for k in MARGIN_KEYS])


def margins_dict(vector: np.ndarray) -> dict[tuple[str, int], float]:
    return {k: float(v) for k, v in zip(MARGIN_KEYS, vector, strict=True) if v != 0.0}


@dataclass
class GridBuilder:
    """Solves the points of one grid (no distribution logic here)."""

    spec: GridSpec
    config: AostpConfig = field(default_factory=default_config)
    reference: ReferenceTrajectory | None = None
    multistart_guesses: int = 4

    def __post_init__(self) -> None:
        self.solver = AostpSolver(self.config)
        if self.spec.stage == 1 and self.reference is None:
            self.reference = self.solve_reference()

    # -- inputs -------------------------------------------------------------------------------
    def solve_reference(self) -> ReferenceTrajectory:
        """theta_0R by multistart, and its state at t_1 (the start of every stage-1 point)."""
        ref = self.spec.reference
        mass = self.config.mass_model(ref.mass_mean, ref.mass_sigma)
        sol = self.solver.solve(self.solver.stage0_input(mass), multistart=True)
        if not sol.verified:
            raise RuntimeError(f"theta_0R could not be solved: {sol.status}")
        start = self.solver.stage1_input(sol.trajectory, ref.t_1, mass).start
        return ReferenceTrajectory(sol.x, start, sol.objective)

    def start_state(self) -> StartState:
        if self.spec.stage == 1:
            assert self.reference is not None
            return self.reference.start
        nominal = self.config.problem.nominal
        return StartState(theta=nominal.theta_0, beta=self.config.problem.beta_start)

    def input_at(self, flat: int) -> PlanningInput:
        prob = self.config.problem
        return self.spec.planning_input(self.spec.values(flat), self.start_state(),
                                        prob.nominal.theta_f, prob.distribution, prob.alpha_tau)

    # -- solving ------------------------------------------------------------------------------
    def _multistart(self, inp: PlanningInput, seed: np.ndarray | None = None) -> Solution:
        best: Solution | None = None
        guesses = self.solver.problem.multistart_guesses(inp)[: self.multistart_guesses]
        if seed is not None:
            guesses.insert(0, seed)
        elif self.spec.stage == 1 and self.reference is not None:
            guesses.insert(0, self.reference.x)
        for guess in guesses:
            sol = self.solver.solve(inp, x0=guess)
            if sol.verified and (best is None or sol.objective < best.objective):
                best = sol
        return best if best is not None else sol

    def anchor(self, flat: int) -> Solution:
        """Phase A: the best verified optimum of a multistart at one point."""
        return self._multistart(self.input_at(flat))

    def _axis_value(self, flat: int) -> float:
        return float(self.spec.points[flat, self.spec.direction_index])

    def _jump(self, prev: Solution, sol: Solution, p_prev: float, p_new: float) -> bool:
        """The interval between two consecutive sweep points violates (8.7)."""
        x = np.stack([prev.x, sol.x])
        return bool(singular_intervals(x, np.array([p_prev, p_new]))[0])

    def relax(self, sol: Solution) -> Solution:
        """The optimum with every inherited tightening margin (section 8.1's fine-grid
        verification, ``AostpSolver``'s tightening) cut to what this point needs.

        A warm start carries its neighbour's margins, and along a sweep they only grow, which
        costs up to ~1e-5 of the objective. Where the verification shows a tightened limit
        kept with slack v < 0 (relative), its margin m becomes max(0, m + v + _RELAX_KEEP)
        and the point is re-solved by the Newton step on its own active set; the result is
        kept only if it verifies and is better. Edge case: the beta margin has no verification
        figure and is left as it is."""
        margins = dict(sol.margins)
        by_joint = sol.verification.by_joint
        changed = False
        for (kind, joint), m in sol.margins.items():
            v = by_joint.get((_VERIFY_KIND.get(kind, ""), joint))
            if m <= 0.0 or v is None or m + v + _RELAX_KEEP > m - _RELAX_MIN:
                continue
            margins[(kind, joint)] = max(0.0, m + v + _RELAX_KEEP)
            changed = True
        if not changed:
            return sol
        # the Newton step alone: an IPOPT solve would cost more than the margin is worth
        cand = self.solver._newton_from(sol.input, dataclasses.replace(sol, margins=margins))
        return cand if cand is not None and _beats(cand, sol, _KEEP) else sol

    def sweep(self, indices: list[int], seed: Solution) -> list[Solution]:
        """Phase B: continuation through consecutive points, warm from the previous one, a
        multistart where the sweep switches branch, then the better branch propagated back
        from every switch (and, with ``backward_pass``, one sweep from the right)."""
        out: list[Solution] = []
        switches: list[int] = []
        previous = seed
        p_prev: float | None = None      # axis value of ``previous`` when swept here
        for i, flat in enumerate(indices):
            inp = self.input_at(flat)
            p_new = self._axis_value(flat)
            sol = self.solver.solve(inp, warm=previous)
            if not sol.verified:
                sol = self._multistart(inp, seed=previous.x)
                switches.append(i)
            elif p_prev is not None and (sol.status != "Newton_Converged"
                                         or self._jump(previous, sol, p_prev, p_new)):
                # a branch switch: the Newton step on the previous active set did not carry
                # over, or the coefficients jump (8.7); a multistart only for a jump
                switches.append(i)
                if (self.spec.build.switch_multistart
                        and self._jump(previous, sol, p_prev, p_new)):
                    alt = self._multistart(inp, seed=previous.x)
                    if _beats(alt, sol, _KEEP):
                        sol = alt
            if sol.verified:
                sol = self.relax(sol)
            out.append(sol)
            if sol.verified:
                previous = sol
                p_prev = p_new
        seeds = [(i - 1, i) for i in switches] + [(i + 1, i) for i in switches]
        if self.spec.build.backward_pass:
            for j in range(len(indices) - 2, -1, -1):
                if not out[j + 1].verified:
                    continue
                cand = self.solver.solve(self.input_at(indices[j]), warm=out[j + 1])
                if _beats(cand, out[j], _KEEP):
                    out[j] = cand
        self.propagate(indices, out, seeds)
        return out

    def propagate(self, indices: list[int], sols: list[Solution],
                  seeds: Iterable[tuple[int, int]], edges: dict[int, Solution] | None = None
                  ) -> int:
        """Re-solve point ``j`` warm from point ``k`` for every seed (j, k) (k may be -1 or
        n, a neighbour outside ``indices`` given in ``edges``); where that beats the stored
        optimum, keep it and go on in the same direction until it stops improving. Returns
        how many points changed (better by the relative ``_KEEP``); only a change better by
        ``_BETTER`` (another branch) is carried on, so it terminates."""
        n = len(indices)
        edges = edges or {}
        stack = [(j, k) for j, k in seeds]
        changed = 0
        while stack:
            j, k = stack.pop()
            if not 0 <= j < n:
                continue
            src = sols[k] if 0 <= k < n else edges.get(k)
            if src is None or not src.verified:
                continue
            cand = self.solver.solve(self.input_at(indices[j]), warm=src)
            if _beats(cand, sols[j], _KEEP):
                branch = _beats(cand, sols[j])
                sols[j] = cand
                changed += 1
                if branch:  # a better branch: carry it on
                    stack.append((2 * j - k, j))
        return changed

    def best_of(self, indices: list[int], current: list[Solution],
                left: Solution | None = None, right: Solution | None = None
                ) -> tuple[list[Solution], int]:
        """A full best-of pass: re-solve each point warm from its neighbours (forward, then
        backward) and keep the best. Returns the new solutions and how many points changed."""
        sols = current
        changed = 0
        n = len(indices)
        for order, step, edge in ((range(n), -1, left), (range(n - 1, -1, -1), 1, right)):
            for i in order:
                j = i + step
                nb = sols[j] if 0 <= j < n else edge
                if nb is None or not nb.verified:
                    continue
                cand = self.solver.solve(self.input_at(indices[i]), warm=nb)
                if _beats(cand, sols[i]):
                    sols[i] = cand
                    changed += 1
        return sols, changed

    def record(self, flat: int, sol: Solution, method: str) -> PointRecord:
        """What the database keeps of a solution, incl. its sensitivities (8.36)."""
        n_sens = len(self.spec.sensitivities)
        status = STATUS_OK if sol.verified else STATUS_FAILED
        if status == STATUS_OK:
            sens = sensitivities(self.solver, sol, self.spec.sensitivities)
            jac = sens.matrix(self.spec.sensitivities)
        else:
            jac = np.full((len(sol.x), n_sens), np.nan)
        p = sol.input.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        strict, _ = self.solver.classify_rows(sol.x, p, sol.lam_g, sol.margins)
        rows = np.where(strict)[0]
        return PointRecord(
            flat=flat, x=sol.x.copy(), jacobian=jac, objective=sol.objective,
            duration=sol.duration, energy=sol.energy, status=status,
            max_violation=sol.verification.max_violation, active_rows=rows.astype(np.int32),
            active_lam=sol.lam_g[rows].copy(), margins=margins_vector(sol.margins),
            method=method, iterations=sol.iterations,
        )

    def solution_from_record(self, rec: PointRecord) -> Solution:
        """A warm-startable Solution rebuilt from a stored record (no solve)."""
        inp = self.input_at(rec.flat)
        n_rows = len(self.solver.problem.row_layout)
        lam = np.zeros(n_rows)
        lam[rec.active_rows] = rec.active_lam
        traj = self.solver.trajectory(inp, rec.x)
        verification = traj.verify(inp.mass.interval)
        return Solution(
            input=inp, status="stored", success=rec.status == STATUS_OK, iterations=0,
            solve_time_s=0.0, x=rec.x.copy(), lam_g=lam, lam_x=np.zeros(len(rec.x)),
            objective=rec.objective, duration=rec.duration, energy=rec.energy,
            trajectory=traj, verification=verification, margins=margins_dict(rec.margins),
        )
