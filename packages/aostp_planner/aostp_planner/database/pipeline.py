"""The build as work units: plain functions of picklable arguments, run serially or on Dask.

Each unit takes the grid spec, the config and the reference trajectory and returns
:class:`PointRecord` objects; a worker keeps one :class:`GridBuilder` per (spec, config) so
that its compiled solver is loaded once.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from aostp_planner.config import AostpConfig
from aostp_planner.database.build import GridBuilder, PointRecord, ReferenceTrajectory
from aostp_planner.database.spec import GridSpec
from aostp_planner.database.worker_memory import keep_freed_memory
from aostp_planner.problem import PlanningInput
from aostp_planner.solve import AostpSolver, Solution

_BUILDERS: dict[tuple[str, str], GridBuilder] = {}


def builder_for(spec: GridSpec, config: AostpConfig,
                reference: ReferenceTrajectory | None) -> GridBuilder:
    """This process's builder for (spec, config), created once."""
    keep_freed_memory()     # a Dask worker's malloc settings (database/worker_memory.py)
    key = (spec.fingerprint(), repr(spec.build), config.problem_hash())
    builder = _BUILDERS.get(key)
    if builder is None:
        builder = GridBuilder(spec, config, reference)
        _BUILDERS[key] = builder
    return builder


@dataclass(frozen=True)
class BuildPlan:
    """Anchors, chunks and which anchor seeds which chunk."""

    anchors: list[int]
    chunks: list[list[int]]
    chunk_anchor: list[int]
    lines: list[list[int]]


def plan_units(spec: GridSpec) -> BuildPlan:
    """Anchors every ``anchor_spacing`` points on every ``anchor_lines``-th grid line (in each
    cross direction); chunks of ``chunk`` points, each seeded from its nearest anchor."""
    d = spec.direction_index
    shape = spec.shape
    spacing = max(1, spec.build.anchor_spacing)
    cross = max(1, spec.build.anchor_lines)
    size = max(1, spec.build.chunk)
    lines = spec.lines()
    anchors: list[int] = []
    for line in lines:
        idx = np.unravel_index(int(line[0]), shape)
        if all(idx[k] % cross == 0 or idx[k] == shape[k] - 1 for k in range(len(shape))
               if k != d):
            positions = list(range(0, len(line), spacing))
            anchors.extend(int(line[i]) for i in positions)
    anchor_idx = np.array([np.unravel_index(a, shape) for a in anchors])
    chunks: list[list[int]] = []
    chunk_anchor: list[int] = []
    for line in lines:
        for start in range(0, len(line), size):
            chunk = [int(v) for v in line[start:start + size]]
            here = np.array(np.unravel_index(chunk[0], shape))
            nearest = int(np.argmin(np.abs(anchor_idx - here).sum(axis=1)))
            chunks.append(chunk)
            chunk_anchor.append(anchors[nearest])
    return BuildPlan(anchors, chunks, chunk_anchor, [[int(v) for v in ln] for ln in lines])


# -- work units (top level, picklable) -------------------------------------------------------
def _charge(records: list[PointRecord], started: float) -> list[PointRecord]:
    """Share the unit's CPU time since ``started`` (process time) among its records."""
    share = (time.process_time() - started) / max(len(records), 1)
    for rec in records:
        rec.cpu_s += share
    return records


def unit_anchor(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
                flat: int) -> PointRecord:
    started = time.process_time()
    b = builder_for(spec, config, reference)
    return _charge([b.record(flat, b.anchor(flat), "anchor")], started)[0]


def unit_chunk(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
               chunk: list[int], seed: PointRecord) -> list[PointRecord]:
    started = time.process_time()
    b = builder_for(spec, config, reference)
    sols = b.sweep(chunk, b.solution_from_record(seed))
    return _charge([b.record(f, s, "continuation") for f, s in zip(chunk, sols, strict=True)],
                   started)


class _StoredLine:
    """Solutions of one line rebuilt from their records only when first used."""

    def __init__(self, builder: GridBuilder, records: list[PointRecord]) -> None:
        self.builder = builder
        self.records = records
        self.sols: dict[int, Solution] = {}
        self.changed: set[int] = set()

    def __len__(self) -> int:
        return len(self.records)

    def __getitem__(self, i: int) -> Solution:
        if i not in self.sols:
            self.sols[i] = self.builder.solution_from_record(self.records[i])
        return self.sols[i]

    def __setitem__(self, i: int, sol: Solution) -> None:
        self.sols[i] = sol
        self.changed.add(i)


def boundary_seeds(spec: GridSpec, line: list[int]) -> list[tuple[int, int]]:
    """(target, source) positions across every segment boundary of a line: each side of a
    boundary is re-solved from the other (phase C)."""
    size = max(1, spec.build.chunk)
    seeds = []
    for b in range(size, len(line), size):
        seeds += [(b - 1, b), (b, b - 1)]
    return seeds


def unit_best_of(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
                 chunk: list[int], records: list[PointRecord], left: PointRecord | None,
                 right: PointRecord | None, seeds: list[tuple[int, int]] | None = None
                 ) -> tuple[list[PointRecord], int]:
    """Phase C on one line: propagate from ``seeds`` ((target, source) positions; None: a
    full forward and backward pass). Only the points that changed get a new record."""
    b = builder_for(spec, config, reference)
    if seeds is None:
        current = [b.solution_from_record(r) for r in records]
        lft = b.solution_from_record(left) if left is not None else None
        rgt = b.solution_from_record(right) if right is not None else None
        sols, changed = b.best_of(chunk, list(current), lft, rgt)
        return [rec if new is old else b.record(rec.flat, new, "best_of")
                for rec, old, new in zip(records, current, sols, strict=True)], changed
    started = time.process_time()
    line = _StoredLine(b, records)
    changed = b.propagate(chunk, line, seeds)  # type: ignore[arg-type]
    out = []
    for i, rec in enumerate(records):
        if i in line.changed:
            new = b.record(rec.flat, line.sols[i], "best_of")
            new.cpu_s = rec.cpu_s
            rec = new
        out.append(rec)
    return _charge(out, started), changed


def reference_for(spec: GridSpec, config: AostpConfig) -> ReferenceTrajectory | None:
    """theta_0R for stage-1 grids (solved in the calling process), else None."""
    if spec.stage != 1:
        return None
    return builder_for(spec, config, None).reference


_SOLVERS: dict[str, AostpSolver] = {}


def _reference_input(spec: GridSpec, config: AostpConfig) -> tuple[AostpSolver, PlanningInput]:
    key = config.problem_hash()
    if key not in _SOLVERS:
        keep_freed_memory()
        _SOLVERS[key] = AostpSolver(config)
    solver = _SOLVERS[key]
    ref = spec.reference
    return solver, solver.stage0_input(config.mass_model(ref.mass_mean, ref.mass_sigma))


def reference_guesses(spec: GridSpec, config: AostpConfig) -> int:
    """How many multistart guesses theta_0R is solved from."""
    solver, inp = _reference_input(spec, config)
    return len(solver.problem.multistart_guesses(inp))


def unit_reference_guess(spec: GridSpec, config: AostpConfig, k: int
                         ) -> tuple[bool, float, np.ndarray]:
    """theta_0R from the k-th multistart guess: (verified, objective, x)."""
    solver, inp = _reference_input(spec, config)
    sol = solver.solve(inp, x0=solver.problem.multistart_guesses(inp)[k])
    return sol.verified, sol.objective, sol.x


def reference_from_guesses(spec: GridSpec, config: AostpConfig,
                           results: list[tuple[bool, float, np.ndarray]]
                           ) -> ReferenceTrajectory:
    """theta_0R as ``AostpSolver.solve(multistart=True)`` picks it (the first verified
    optimum lower by more than 1e-12, in guess order) from the guesses' results, and its
    state at t_1."""
    best: tuple[bool, float, np.ndarray] | None = None
    for res in results:
        if res[0] and (best is None or res[1] < best[1] - 1e-12):
            best = res
    if best is None:
        raise RuntimeError("theta_0R could not be solved from any multistart guess")
    solver, inp = _reference_input(spec, config)
    start = solver.stage1_input(solver.trajectory(inp, best[2]), spec.reference.t_1,
                                inp.mass).start
    return ReferenceTrajectory(best[2], start, best[1])


Progress = Callable[[str, int, int], None]


def build_serial(spec: GridSpec, config: AostpConfig,
                 progress: Progress | None = None) -> tuple[list[PointRecord], dict]:
    """The whole build in this process. Returns the records (grid order) and build stats."""
    reference = reference_for(spec, config)
    plan = plan_units(spec)
    anchors: dict[int, PointRecord] = {}
    for i, flat in enumerate(plan.anchors):
        anchors[flat] = unit_anchor(spec, config, reference, flat)
        if progress:
            progress("anchors", i + 1, len(plan.anchors))
    records: dict[int, PointRecord] = {}
    for i, (chunk, a) in enumerate(zip(plan.chunks, plan.chunk_anchor, strict=True)):
        for rec in unit_chunk(spec, config, reference, chunk, anchors[a]):
            records[rec.flat] = rec
        if progress:
            progress("continuation", i + 1, len(plan.chunks))
    changed_total = best_of_rounds(
        spec, plan, records,
        lambda chunk, recs, lft, rgt, seeds: unit_best_of(spec, config, reference, chunk, recs,
                                                          lft, rgt, seeds),
        progress,
    )
    return [records[i] for i in range(spec.size)], {"best_of_changed": changed_total,
                                                    "anchors": len(plan.anchors),
                                                    "chunks": len(plan.chunks)}


def best_of_rounds(spec: GridSpec, plan: BuildPlan, records: dict[int, PointRecord],
                   run: Callable, progress: Progress | None = None) -> list[int]:
    """Phase C rounds over the lines with segment boundaries until no point changes (at
    most ``best_of_rounds``)."""
    changed_per_round = []
    lines = [(line, boundary_seeds(spec, line)) for line in plan.lines]
    lines = [(line, seeds) for line, seeds in lines if seeds]
    for _ in range(spec.build.best_of_rounds if lines else 0):
        changed = 0
        for i, (line, seeds) in enumerate(lines):
            new, n = run(line, [records[f] for f in line], None, None, seeds)
            for rec in new:
                records[rec.flat] = rec
            changed += n
            if progress:
                progress("best_of", i + 1, len(lines))
        changed_per_round.append(changed)
        if changed == 0:
            break
    return changed_per_round
