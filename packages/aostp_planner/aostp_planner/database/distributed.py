"""Distributed database builds on Dask, with checkpoints and progress.

The three build phases (anchors, continuation chunks, best-of rounds) are submitted as
independent tasks to a ``dask.distributed`` client: by default an in-process LocalCluster
with one single-threaded worker process per core, or any cluster given by its scheduler
address. Every finished unit is written to the checkpoint folder at once, so a build
interrupted by a crash or Ctrl-C resumes where it stopped and loses at most the units that
were in flight.
"""

from __future__ import annotations

import os
import pickle
import sys
import time
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from aostp_planner.config import AostpConfig
from aostp_planner.database.build import PointRecord
from aostp_planner.database.pipeline import (
    BuildPlan,
    boundary_seeds,
    plan_units,
    reference_from_guesses,
    reference_guesses,
    unit_anchor,
    unit_best_of,
    unit_chunk,
    unit_reference_guess,
)
from aostp_planner.database.spec import GridSpec


class Checkpoint:
    """One pickle file per finished unit in a folder tied to the database hash."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)

    def get(self, key: str) -> Any | None:
        path = self.folder / f"{key}.pkl"
        if not path.exists():
            return None
        try:
            with path.open("rb") as handle:
                return pickle.load(handle)
        except (pickle.UnpicklingError, EOFError, OSError):
            return None  # a unit cut off mid-write is redone

    def put(self, key: str, value: Any) -> None:
        tmp = self.folder / f".{key}.tmp"
        with tmp.open("wb") as handle:
            pickle.dump(value, handle, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, self.folder / f"{key}.pkl")


class Progress:
    """A one-line progress display: units, points/s and ETA per phase (on stderr)."""

    def __init__(self, total_points: int, stream=sys.stderr, quiet: bool = False) -> None:
        self.total = total_points
        self.stream = stream
        self.quiet = quiet
        self.started = time.perf_counter()
        self._last = 0.0

    def __call__(self, phase: str, done: int, total: int, points: int = 0) -> None:
        now = time.perf_counter()
        if self.quiet or (now - self._last < 0.5 and done < total):
            return
        self._last = now
        elapsed = now - self.started
        rate = points / elapsed if elapsed > 0 else 0.0
        eta = (total - done) * elapsed / done if done else float("nan")
        width = 24
        filled = int(width * done / max(total, 1))
        bar = "#" * filled + "." * (width - filled)
        self.stream.write(f"\r{phase:>12} [{bar}] {done}/{total} units  {rate:6.1f} points/s  "
                          f"ETA {eta:6.0f} s ")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def _run_units(client: Any, fn: Callable, keyed_args: Iterable[tuple[str, tuple]],
               checkpoint: Checkpoint, progress: Progress, phase: str,
               points_of: Callable[[Any], int]) -> dict[str, Any]:
    """Submit every unit whose result is not checkpointed; gather as they complete."""
    from dask.distributed import as_completed

    items = list(keyed_args)
    results: dict[str, Any] = {}
    pending = {}
    for key, args in items:
        cached = checkpoint.get(key)
        if cached is not None:
            results[key] = cached
        else:
            task = f"{phase}-{key}-{time.time_ns()}"
            pending[client.submit(fn, *args, pure=False, key=task)] = key
    points = sum(points_of(v) for v in results.values())
    progress(phase, len(results), len(items), points)
    for future in as_completed(list(pending)):
        key = pending[future]
        value = future.result()
        checkpoint.put(key, value)
        results[key] = value
        points += points_of(value)
        progress(phase, len(results), len(items), points)
    return results


def build_with_dask(spec: GridSpec, config: AostpConfig, client: Any, checkpoint: Checkpoint,
                    progress: Progress) -> tuple[list[PointRecord], dict[str, Any]]:
    """Run the three phases on ``client``; returns the records in grid order and stats."""
    started = time.perf_counter()
    reference = checkpoint.get("reference")
    if reference is None and spec.stage == 1:
        # theta_0R's multistart, one task per guess
        guesses = _run_units(
            client, unit_reference_guess,
            ((f"refguess-{k}", (spec, config, k)) for k in range(reference_guesses(spec,
                                                                                   config))),
            checkpoint, progress, "reference", lambda _: 0)
        reference = reference_from_guesses(
            spec, config, [guesses[f"refguess-{k}"] for k in range(len(guesses))])
        checkpoint.put("reference", reference)
    plan: BuildPlan = plan_units(spec)
    anchors = _run_units(
        client, unit_anchor,
        ((f"anchor-{a}", (spec, config, reference, a)) for a in plan.anchors),
        checkpoint, progress, "anchors", lambda _: 1)
    chunks = _run_units(
        client, unit_chunk,
        ((f"chunk-{i}", (spec, config, reference, c, anchors[f"anchor-{a}"]))
         for i, (c, a) in enumerate(zip(plan.chunks, plan.chunk_anchor, strict=True))),
        checkpoint, progress, "continuation", len)
    records: dict[int, PointRecord] = {r.flat: r for recs in chunks.values() for r in recs}
    changed_per_round = []
    lines = [(i, line, boundary_seeds(spec, line)) for i, line in enumerate(plan.lines)]
    lines = [item for item in lines if item[2]]
    for rnd in range(spec.build.best_of_rounds if lines else 0):
        args = [(f"bestline{rnd}-{i}", (spec, config, reference, line,
                                         [records[f] for f in line], None, None, seeds))
                for i, line, seeds in lines]
        out = _run_units(client, unit_best_of, args, checkpoint, progress, f"best_of {rnd + 1}",
                         lambda v: len(v[0]))
        changed = 0
        for recs, n in out.values():
            changed += n
            for rec in recs:
                records[rec.flat] = rec
        changed_per_round.append(changed)
        if changed == 0:
            break
    stats = {"anchors": len(plan.anchors), "chunks": len(plan.chunks),
             "best_of_changed": changed_per_round,
             "build_seconds": time.perf_counter() - started,
             "cpu_seconds": {"anchors": sum(r.cpu_s for r in anchors.values()),
                             "points": sum(r.cpu_s for r in records.values())}}
    return [records[i] for i in range(spec.size)], stats


def local_client(workers: int | None = None):
    """An in-process LocalCluster: one single-threaded worker process per core."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as exc:
        raise ModuleNotFoundError("a local dask cluster needs dask.distributed, which is not "
                                  "installed: pip install 'aostp_planner[distributed]'",
                                  name="dask") from exc

    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address="127.0.0.1:0", host="127.0.0.1")
    return Client(cluster), n
