"""Medians with their spread over repeated runs (every benchmark figure is one of these)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np


def summarize(values: Sequence[float], unit: str = "s") -> dict[str, Any]:
    """median, quartiles, p99, min, max and the number of runs of ``values``.

    The spread of one run is reported as 0 (q1 = q3 = median).
    """
    v = np.asarray([float(x) for x in values], dtype=float)
    if v.size == 0:
        return {"median": None, "q1": None, "q3": None, "p99": None, "min": None,
                "max": None, "runs": 0, "unit": unit}
    return {
        "median": float(np.median(v)),
        "q1": float(np.percentile(v, 25)),
        "q3": float(np.percentile(v, 75)),
        "p99": float(np.percentile(v, 99)),
        "min": float(v.min()),
        "max": float(v.max()),
        "runs": int(v.size),
        "unit": unit,
    }


def timed(fn: Callable[[], Any], repeat: int) -> tuple[dict[str, Any], Any]:
    """Run ``fn`` ``repeat`` times; (summary of the wall times [s], last result)."""
    times, result = [], None
    for _ in range(max(1, int(repeat))):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return summarize(times), result


def fmt(summary: dict[str, Any] | None, scale: float = 1.0, digits: int = 3,
        p99: bool = False) -> str:
    """``median [q1, q3]`` (or ``median / p99``) of a summary, scaled (e.g. 1e3 for ms)."""
    if not summary or summary.get("median") is None:
        return "n/a"
    m = summary["median"] * scale
    if p99:
        return f"{m:.{digits}f} / {summary['p99'] * scale:.{digits}f}"
    return (f"{m:.{digits}f} [{summary['q1'] * scale:.{digits}f}, "
            f"{summary['q3'] * scale:.{digits}f}]")
