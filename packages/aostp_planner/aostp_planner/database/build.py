"""Building a database grid: anchors by multistart, continuation, and a best-of pass.

The NLP has several local optima per input, so a one-directional sweep stores whichever
branch it happens to follow. The build therefore runs in three phases, each a set of
independent work units (so a distributed engine can run them, see ``distributed.py``):

A. anchors: a multistart solve at every ``anchor_spacing``-th point of every grid line;
B. continuation: every chunk of ``chunk`` consecutive points along a line is swept warm,
   starting from its nearest anchor; a point whose warm solve fails is retried from a
   multistart, and recorded as failed if that fails too (it is never trusted);
C. best of: every grid line is swept forward and backward, each point re-solved warm from
   the neighbour just swept and keeping the best verified optimum, so a better branch
   propagates along the whole line in one round; rounds repeat until nothing changes.

Every jump left in the grid is then a property of the problem, not of the sweep direction.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from aostp_planner.config import AostpConfig, default_config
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

    def sweep(self, indices: list[int], seed: Solution) -> list[Solution]:
        """Phase B: continuation through consecutive points, warm from the previous one."""
        out: list[Solution] = []
        previous = seed
        for flat in indices:
            inp = self.input_at(flat)
            sol = self.solver.solve(inp, warm=previous)
            if not sol.verified:
                sol = self._multistart(inp, seed=previous.x)
            out.append(sol)
            if sol.verified:
                previous = sol
        return out

    def best_of(self, indices: list[int], current: list[Solution],
                left: Solution | None = None, right: Solution | None = None
                ) -> tuple[list[Solution], int]:
        """Phase C: re-solve each point warm from its neighbours; keep the best. Returns the
        new solutions and how many points changed."""
        sols = list(current)
        changed = 0
        n = len(indices)
        # forward: each point from its left neighbour; backward: from its right neighbour
        for order, step, edge in ((range(n), -1, left), (range(n - 1, -1, -1), 1, right)):
            for i in order:
                j = i + step
                nb = sols[j] if 0 <= j < n else edge
                if nb is None or not nb.verified:
                    continue
                cand = self.solver.solve(self.input_at(indices[i]), warm=nb)
                better = cand.objective < sols[i].objective - _BETTER * abs(sols[i].objective)
                if cand.verified and (not sols[i].verified or better):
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
