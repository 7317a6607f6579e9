"""Warm starts for online solves from the nearest verified point of a trajectory database.

Principle 1 (dissertation section 8.3.6): where no database answer is verified, the planner
solves online, warm. The best warm start is the nearest grid point of a database whose grid
describes the same problem except in its axes: its stored optimum x*, its strictly active
rows with their multipliers and its tightening margins (section 8.1: every point was solved
and verified when the database was built) are exactly what the active-set Newton step
(13.92)-(13.95) needs. Newton then lands in two or three steps on the input's optimum, about
100 times faster than IPOPT from the neighbour's primal-dual point.

Which database describes an input is decided on the parameter vector p_E: every component
that is not an axis of the grid (start state, target, mass components, alpha) must equal the
grid's own (``_FIXED_TOL``), and the input must lie within ``reach_steps`` grid steps of the
grid on every axis. A deterministic input (sigma = 0) is thus seeded by database 2 only, a
normal distribution to the nominal target by database 4 (stage 0) or 5 (stage 1 from
theta_0R at t_1), the prior to another target by database 7 or 6. A grid point whose solve
failed (``status``) is never a seed.

Edge cases: no databases, or none describing the input -> no seed (the caller keeps its own
seeds, e.g. cached solutions, theta_0R); an input more than ``REACH_STEPS`` grid steps
outside the grid -> no seed. Pure
computation, no ROS.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from aostp_planner.database.spec import component_value
from aostp_planner.problem import PlanningInput
from aostp_planner.solve import AostpSolver, Solution

_FIXED_TOL = 1e-9
"""Largest difference [rad, rad/s, kg, 1/s^2] of a non-axis component of p_E that still
counts as equal (the grid's values are written and read as float64)."""
REACH_STEPS = 15.0
"""How many grid steps outside its grid an input is still seeded from the grid's edge: 15
steps of database 2 (0.01 kg) reach every mass below its first point (0.15 kg), where Newton
from that point converges (measured down to 0.01 kg); further out the step is tried and,
if it fails, IPOPT runs warm from the edge point."""
_STATUS_OK = 0
"""The ``status`` value of a grid point that was solved and verified (database.build)."""
_AXIS_INDEX = {"mass": 11, "mass_mean": 11, "mass_sigma": 12,
               "theta_f1": 8, "theta_f2": 9, "theta_f3": 10}
"""Position of each grid axis in :meth:`PlanningInput.parameter_vector`."""
_DERIVED = (13, 14)
"""p_E positions derived from the mass mean and sigma (the chance interval [m_lo, m_hi])."""


class WarmSeeds:
    """Nearest verified database points as warm :class:`Solution` objects.

    databases: DB id -> loaded ``TrajectoryDatabase`` (any of them; the ones that describe
    an input are found by :meth:`for_input`). reach_steps: how many grid steps outside the
    grid an input may lie and still be seeded from its edge.
    """

    def __init__(self, databases: Mapping[int, Any], solver: AostpSolver,
                 reach_steps: float = REACH_STEPS) -> None:
        self.databases = {k: v for k, v in databases.items() if v is not None}
        self.solver = solver
        self.reach_steps = float(reach_steps)
        prob = solver.config.problem
        self._k = (prob.k_t, prob.k_e)

    def __bool__(self) -> bool:
        return bool(self.databases)

    def for_input(self, inp: PlanningInput) -> list[Solution]:
        """Seeds for ``inp``, nearest first: of every describing database its nearest
        verified point, then the next grid point on the input's other side along each axis
        (where the nearest point's active set no longer holds, a neighbour's may)."""
        found: list[tuple[float, Solution]] = []
        for db in self.databases.values():
            found.extend(self._near(db, inp))
        return [sol for _, sol in sorted(found, key=lambda h: h[0])]

    def _query(self, db: Any, inp: PlanningInput) -> dict[str, float] | None:
        """The grid's axis values of ``inp`` (None: the grid's axes cannot describe it)."""
        names = db.spec.axis_names
        if ("mass" in names and inp.mass.sigma != 0.0) or not set(names) <= set(_AXIS_INDEX):
            return None
        return {name: component_value(name, inp) for name in names}

    def _near(self, db: Any, inp: PlanningInput) -> list[tuple[float, Solution]]:
        """(distance in grid steps, seed) of the nearest verified points (empty: none)."""
        if db.spec.stage != inp.start.stage:
            return []
        values = self._query(db, inp)
        if values is None:
            return []
        pos = []
        for axis in db.spec.axes:
            q = (values[axis.name] - axis.start) / axis.step
            if not (math.isfinite(q) and -self.reach_steps <= q
                    <= axis.size - 1 + self.reach_steps):
                return []
            pos.append(q)
        shape = db.spec.shape
        nearest = [int(min(max(round(q), 0), n - 1)) for q, n in zip(pos, shape, strict=True)]
        # the nearest point, then per axis the neighbour on the input's other side
        candidates = [nearest]
        for k, (q, n) in enumerate(zip(pos, shape, strict=True)):
            other = nearest[k] + (1 if q > nearest[k] else -1)
            if 0 <= other < n:
                candidates.append([*nearest[:k], other, *nearest[k + 1:]])
        out: list[tuple[float, Solution]] = []
        for idx in candidates:
            node = int(np.ravel_multi_index(idx, shape))
            seed = self._seed(db, node, inp, values)
            if seed is not None:
                distance = math.sqrt(sum((q - i) ** 2 for q, i in zip(pos, idx, strict=True)))
                out.append((distance, seed))
        return out

    def _seed(self, db: Any, node: int, inp: PlanningInput,
              values: dict[str, float]) -> Solution | None:
        """The stored optimum of ``node`` as a Solution of its own input, if it describes
        ``inp`` except in the grid's axes."""
        c = db.contents
        if int(c.status[node]) != _STATUS_OK:
            return None
        node_values = dict(zip(db.spec.axis_names, (float(v) for v in c.inputs[node]),
                               strict=True))
        node_inp = db.input_for(node_values, db.start_state())
        p_node = node_inp.parameter_vector(*self._k)
        p_inp = inp.parameter_vector(*self._k)
        free = {_AXIS_INDEX[name] for name in values} | set(_DERIVED)
        fixed = [i for i in range(len(p_inp)) if i not in free]
        if (node_inp.mass.distribution != inp.mass.distribution
                or node_inp.mass.alpha != inp.mass.alpha
                or np.max(np.abs(p_node[fixed] - p_inp[fixed])) > _FIXED_TOL):
            return None
        # the same start state (p_E has no start time): the seed starts when the input does
        return db._stored_solution(node, inp, verify=False,
                                   status=f"database {db.spec.scenario} point {node}")
