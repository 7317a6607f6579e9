"""The build as work units: plain functions of picklable arguments, run serially or on Dask.

Each unit takes the grid spec, the config and the reference trajectory and returns
:class:`PointRecord` objects; a worker keeps one :class:`GridBuilder` per (spec, config) so
that its compiled solver is loaded once.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from aostp_planner.config import AostpConfig
from aostp_planner.database.build import GridBuilder, PointRecord, ReferenceTrajectory
from aostp_planner.database.spec import GridSpec

_BUILDERS: dict[tuple[str, str], GridBuilder] = {}


def builder_for(spec: GridSpec, config: AostpConfig,
                reference: ReferenceTrajectory | None) -> GridBuilder:
    """This process's builder for (spec, config), created once."""
    key = (spec.fingerprint(), config.problem_hash())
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
def unit_anchor(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
                flat: int) -> PointRecord:
    b = builder_for(spec, config, reference)
    return b.record(flat, b.anchor(flat), "anchor")


def unit_chunk(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
               chunk: list[int], seed: PointRecord) -> list[PointRecord]:
    b = builder_for(spec, config, reference)
    sols = b.sweep(chunk, b.solution_from_record(seed))
    return [b.record(f, s, "continuation") for f, s in zip(chunk, sols, strict=True)]


def unit_best_of(spec: GridSpec, config: AostpConfig, reference: ReferenceTrajectory | None,
                 chunk: list[int], records: list[PointRecord], left: PointRecord | None,
                 right: PointRecord | None) -> tuple[list[PointRecord], int]:
    b = builder_for(spec, config, reference)
    current = [b.solution_from_record(r) for r in records]
    lft = b.solution_from_record(left) if left is not None else None
    rgt = b.solution_from_record(right) if right is not None else None
    sols, changed = b.best_of(chunk, current, lft, rgt)
    out = []
    for rec, old, new in zip(records, current, sols, strict=True):
        out.append(rec if new is old else b.record(rec.flat, new, "best_of"))
    return out, changed


def reference_for(spec: GridSpec, config: AostpConfig) -> ReferenceTrajectory | None:
    """theta_0R for stage-1 grids (solved in the calling process), else None."""
    if spec.stage != 1:
        return None
    return builder_for(spec, config, None).reference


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
        lambda chunk, recs, lft, rgt: unit_best_of(spec, config, reference, chunk, recs, lft,
                                                   rgt),
        progress,
    )
    return [records[i] for i in range(spec.size)], {"best_of_changed": changed_total,
                                                    "anchors": len(plan.anchors),
                                                    "chunks": len(plan.chunks)}


def best_of_rounds(spec: GridSpec, plan: BuildPlan, records: dict[int, PointRecord],
                   run: Callable, progress: Progress | None = None) -> list[int]:
    """Phase C rounds over whole grid lines until no point changes (at most
    ``best_of_rounds``)."""
    changed_per_round = []
    for _ in range(spec.build.best_of_rounds):
        changed = 0
        for i, line in enumerate(plan.lines):
            new, n = run(line, [records[f] for f in line], None, None)
            for rec in new:
                records[rec.flat] = rec
            changed += n
            if progress:
                progress("best_of", i + 1, len(plan.lines))
        changed_per_round.append(changed)
        if changed == 0:
            break
    return changed_per_round
