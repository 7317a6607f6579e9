"""Verified online solves in a file, for merging into a database later (principle 1).

The planner's verified solves (deterministic, robust, stage-1 seeds) are written as one
NumPy ``.npz``: per solve its planning input (start state, target theta_f [rad], mass mean
and sigma [kg], distribution, alpha), the free coefficients x, the multipliers lam_g and
lam_x, the tightening margins, objective, duration [s] and energy [V^2 s], with a JSON
manifest holding the problem-definition hash of the configuration. Reading a file written
for another problem definition, or a corrupt one, raises :class:`SolvedCacheError`. Pure
computation, no ROS.
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_planner import __version__
from aostp_planner.config import AostpConfig
from aostp_planner.database.build import margins_dict, margins_vector
from aostp_planner.database.storage import CORRUPT_NPZ_ERRORS, write_npz_atomic
from aostp_planner.errors import InputError
from aostp_planner.mass_model import MassModel
from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.solve import Solution

FORMAT = "aostp-solved/1"
class SolvedCacheError(InputError):
    """A solved-cache file is missing, corrupt or written for another problem definition."""


def solved_hash(config: AostpConfig) -> str:
    """The problem-definition hash a solved-cache file is valid for."""
    return hashlib.sha256(f"{config.problem_hash()}|{FORMAT}".encode()).hexdigest()


@dataclass
class CachedSolve:
    """One verified solve as stored: ``kind`` (deterministic | robust | stage1_seed), its
    input, x (21,), lam_g (n_rows,), lam_x (21,), margins (relative tightening per
    constraint key), objective, duration [s], energy [V^2 s]."""

    kind: str
    input: PlanningInput
    x: np.ndarray
    lam_g: np.ndarray
    lam_x: np.ndarray
    margins: dict[tuple[str, int], float]
    objective: float
    duration: float
    energy: float


def _start_row(st: StartState) -> list[float]:
    return [*st.theta, *st.thetadot, st.s, st.beta, st.t, float(st.stage)]


def write_solved(path: Path | str, config: AostpConfig,
                 solutions: Iterable[tuple[str, Solution]]) -> int:
    """Write the (kind, solution) pairs atomically; unverified ones are left out. Returns how
    many were written (an empty file is written for none)."""
    path = Path(path)
    kept = [(kind, s) for kind, s in solutions if s.verified]
    n_x, n_rows = (len(kept[0][1].x), len(kept[0][1].lam_g)) if kept else (21, 0)
    manifest: dict[str, Any] = {
        "format": FORMAT,
        "hash": solved_hash(config),
        "problem_hash": config.problem_hash(),
        "software": {"aostp_planner": __version__},
        "written_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "solutions": len(kept),
        "kinds": [k for k, _ in kept],
        "distributions": [s.input.mass.distribution for _, s in kept],
    }
    arrays: dict[str, np.ndarray] = {
        "start": np.array([_start_row(s.input.start) for _, s in kept]).reshape(-1, 10),
        "theta_f": np.array([s.input.theta_f for _, s in kept], dtype=float).reshape(-1, 3),
        "mass": np.array([[s.input.mass.mean, s.input.mass.sigma, s.input.mass.alpha]
                          for _, s in kept]).reshape(-1, 3),
        "x": np.array([s.x for _, s in kept]).reshape(-1, n_x),
        "lam_g": np.array([s.lam_g for _, s in kept]).reshape(len(kept), n_rows),
        "lam_x": np.array([s.lam_x for _, s in kept]).reshape(-1, n_x),
        "margins": np.array([margins_vector(s.margins) for _, s in kept]).reshape(-1, 15),
        "figures": np.array([[s.objective, s.duration, s.energy] for _, s in kept]
                            ).reshape(-1, 3),
    }
    write_npz_atomic(path, arrays, manifest)
    return len(kept)


def read_solved(path: Path | str, config: AostpConfig) -> list[CachedSolve]:
    """The solves of a file written for this problem definition, in file order."""
    try:
        with np.load(path, allow_pickle=False) as data:
            manifest = json.loads(bytes(data["manifest"]).decode())
            if manifest.get("format") != FORMAT:
                raise SolvedCacheError(f"{path} has format {manifest.get('format')!r}, "
                                       f"expected {FORMAT!r}")
            expected = solved_hash(config)
            if manifest.get("hash") != expected:
                raise SolvedCacheError(
                    f"{path} was written for another problem definition (hash "
                    f"{str(manifest.get('hash'))[:12]} != {expected[:12]}); its solves "
                    "cannot be merged")
            arrays = {k: data[k] for k in data.files if k != "manifest"}
    except FileNotFoundError as exc:
        raise SolvedCacheError(f"solved-cache file {path} is missing") from exc
    except CORRUPT_NPZ_ERRORS as exc:
        raise SolvedCacheError(f"solved-cache file {path} is corrupt or truncated: {exc}"
                               ) from exc
    out = []
    for i, (kind, dist) in enumerate(zip(manifest["kinds"], manifest["distributions"],
                                         strict=True)):
        r = arrays["start"][i]
        start = StartState(theta=tuple(float(v) for v in r[0:3]),
                           thetadot=tuple(float(v) for v in r[3:6]), s=float(r[6]),
                           beta=float(r[7]), t=float(r[8]), stage=int(r[9]))
        mean, sigma, alpha = (float(v) for v in arrays["mass"][i])
        inp = PlanningInput(start, tuple(float(v) for v in arrays["theta_f"][i]),
                            MassModel(mean, sigma, str(dist), alpha))
        f, duration, energy = (float(v) for v in arrays["figures"][i])
        out.append(CachedSolve(str(kind), inp, arrays["x"][i].copy(),
                               arrays["lam_g"][i].copy(), arrays["lam_x"][i].copy(),
                               margins_dict(arrays["margins"][i]), f, duration, energy))
    return out
