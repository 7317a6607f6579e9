"""One compressed file per scenario database, with a manifest that guards its validity.

The file is a NumPy ``.npz`` (zip, deflate): float64 arrays for everything numerical, the
active sets bit-packed (one bit per constraint row), and a JSON manifest with the
problem-definition hash (model, limits, weights, discretisation and grid spec), software
versions, build time, workers and solver settings. Loading a file whose hash does not match
the current problem definition, or a truncated or corrupt file, raises
:class:`DatabaseError` and never yields a trajectory.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
import zipfile
import zlib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from aostp_planner import __version__
from aostp_planner.config import AostpConfig
from aostp_planner.database.build import STATUS_OK, PointRecord, ReferenceTrajectory
from aostp_planner.database.spec import GridSpec
from aostp_planner.errors import InputError
from aostp_planner.problem import StartState

DATA_DIR = Path(__file__).resolve().parent.parent / "data"
FORMAT = "aostp-db/1"
#: What a truncated or corrupted zip can raise while it is read.
CORRUPT_NPZ_ERRORS = (zipfile.BadZipFile, KeyError, ValueError, OSError, EOFError,
                      NotImplementedError, zlib.error)


class DatabaseError(InputError):
    """A database file is missing, corrupt or built for another problem definition."""


class DatabaseMissing(DatabaseError):
    """The database file does not exist (it has not been built)."""


def database_hash(config: AostpConfig, spec: GridSpec) -> str:
    """The problem-definition hash a database is valid for."""
    text = "|".join([config.problem_hash(), spec.fingerprint(), FORMAT])
    return hashlib.sha256(text.encode()).hexdigest()


def default_path(scenario: int, directory: Path | str | None = None) -> Path:
    folder = Path(directory) if directory is not None else Path(
        os.environ.get("AOSTP_DATABASE_DIR", DATA_DIR))
    return folder / f"scenario{scenario}.npz"


@dataclass
class InnerPoints:
    """Optima stored inside grid intervals where neither node's prediction verifies: point
    m lies on the interval right of grid node ``left[m]`` along the direction axis, at the
    fraction ``frac[m]`` of the step; ``x`` (M, 21), ``jacobian`` (M, 21, n_sens) as at the
    nodes. Files without them load with M = 0."""

    left: np.ndarray
    frac: np.ndarray
    x: np.ndarray
    jacobian: np.ndarray
    objective: np.ndarray

    @classmethod
    def empty(cls, n_x: int, n_sens: int) -> InnerPoints:
        return cls(np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros((0, n_x)),
                   np.zeros((0, n_x, n_sens)), np.zeros(0))

    def __len__(self) -> int:
        return len(self.left)

    def append(self, left: int, frac: float, x: np.ndarray, jacobian: np.ndarray,
               objective: float) -> None:
        self.left = np.append(self.left, left)
        self.frac = np.append(self.frac, frac)
        self.x = np.vstack([self.x, x[None]])
        self.jacobian = np.concatenate([self.jacobian, jacobian[None]])
        self.objective = np.append(self.objective, objective)

    def truncate(self, n: int) -> None:
        """Keep the first ``n`` optima (undo later :meth:`append` calls)."""
        self.left, self.frac, self.x = self.left[:n], self.frac[:n], self.x[:n]
        self.jacobian, self.objective = self.jacobian[:n], self.objective[:n]


@dataclass
class DatabaseContents:
    """The arrays of one database, in grid order (flat index = row)."""

    manifest: dict[str, Any]
    inputs: np.ndarray          # (N, n_axes)
    x: np.ndarray               # (N, 21)
    jacobian: np.ndarray        # (N, 21, n_sens)
    objective: np.ndarray
    duration: np.ndarray
    energy: np.ndarray
    max_violation: np.ndarray
    status: np.ndarray          # int8, STATUS_OK / STATUS_FAILED
    active: np.ndarray          # (N, n_rows) bool
    active_lam: np.ndarray      # (N, n_rows) multipliers of the active rows (0 elsewhere)
    margins: np.ndarray         # (N, 15)
    reference: ReferenceTrajectory | None
    inner: InnerPoints = field(default_factory=lambda: InnerPoints.empty(21, 1))

    def record(self, flat: int) -> PointRecord:
        rows = np.where(self.active[flat])[0].astype(np.int32)
        return PointRecord(flat, self.x[flat].copy(), self.jacobian[flat].copy(),
                           float(self.objective[flat]), float(self.duration[flat]),
                           float(self.energy[flat]), int(self.status[flat]),
                           float(self.max_violation[flat]), rows,
                           self.active_lam[flat, rows].copy(), self.margins[flat].copy())


def save_database(path: Path | str, spec: GridSpec, config: AostpConfig,
                  records: list[PointRecord], reference: ReferenceTrajectory | None,
                  n_rows: int, build_info: dict[str, Any],
                  inner: InnerPoints | None = None) -> dict[str, Any]:
    """Write the database file atomically; returns the manifest. ``inner``: optima inside
    intervals (optional arrays ``inner_*``)."""
    path = Path(path)
    n = len(records)
    active = np.zeros((n, n_rows), dtype=bool)
    lam = np.zeros((n, n_rows))
    for i, rec in enumerate(records):
        active[i, rec.active_rows] = True
        lam[i, rec.active_rows] = rec.active_lam
    active_rows_used = np.where(active.any(axis=0))[0]
    manifest = {
        "format": FORMAT,
        "scenario": spec.scenario,
        "stage": spec.stage,
        "hash": database_hash(config, spec),
        "problem_hash": config.problem_hash(),
        "grid": _grid_description(spec),
        "software": {"aostp_planner": __version__, "casadi": ca.__version__,
                     "numpy": np.__version__},
        "solver": {"tol": config.problem.solver.tol,
                   "compl_inf_tol": config.problem.solver.compl_inf_tol,
                   "linear_solver": config.problem.solver.linear_solver},
        "built_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "points": n,
        "inner_points": 0 if inner is None else len(inner),
        "failed": int(sum(r.status != STATUS_OK for r in records)),
        "n_rows": n_rows,
        "build_settings": dict(asdict(spec.build)),
        **build_info,
    }
    arrays: dict[str, np.ndarray] = {
        "inputs": spec.points,
        "x": np.stack([r.x for r in records]),
        "jacobian": np.stack([r.jacobian for r in records]),
        "objective": np.array([r.objective for r in records]),
        "duration": np.array([r.duration for r in records]),
        "energy": np.array([r.energy for r in records]),
        "max_violation": np.array([r.max_violation for r in records]),
        "status": np.array([r.status for r in records], dtype=np.int8),
        "active_bits": np.packbits(active, axis=1),
        "active_rows_used": active_rows_used.astype(np.int32),
        "active_lam": lam[:, active_rows_used],
        "margins": np.stack([r.margins for r in records]),
    }
    if inner is not None:
        arrays.update(_inner_arrays(inner))
    if reference is not None:
        st = reference.start
        arrays["reference_x"] = reference.x
        arrays["reference_start"] = np.array([*st.theta, *st.thetadot, st.s, st.beta, st.t,
                                              reference.objective])
    write_npz_atomic(path, arrays, manifest)
    return manifest


def _grid_description(spec: GridSpec) -> dict[str, Any]:
    return {"axes": [a.__dict__ for a in spec.axes], "fixed": dict(spec.fixed),
            "direction": spec.direction, "sensitivities": list(spec.sensitivities),
            "fallback": spec.fallback, "shape": list(spec.shape)}


def _legacy_match(manifest: dict[str, Any], config: AostpConfig, spec: GridSpec) -> bool:
    """A file written before the build settings left the hash (no ``build_settings`` in its
    manifest) is valid when its problem hash and its grid equal the current ones. Edge case:
    such a file does not record the theta_0R spec it was built with; its stored reference is
    what a stage-1 lookup uses."""
    if "build_settings" in manifest:
        return False
    grid = json.loads(json.dumps(_grid_description(spec)))
    return manifest.get("problem_hash") == config.problem_hash() and manifest.get("grid") == grid


def read_manifest(path: Path | str) -> dict[str, Any]:
    """The manifest alone (fast), or DatabaseError."""
    try:
        with np.load(path, allow_pickle=False) as data:
            return json.loads(bytes(data["manifest"]).decode())
    except FileNotFoundError as exc:
        raise DatabaseMissing(f"database {path} is missing (build it: aostp db build)") from exc
    except CORRUPT_NPZ_ERRORS as exc:
        raise DatabaseError(f"database {path} is corrupt or truncated: {exc}") from exc


def load_database(path: Path | str, spec: GridSpec, config: AostpConfig) -> DatabaseContents:
    """Load and validate a database against the current problem definition."""
    manifest = read_manifest(path)
    if manifest.get("format") != FORMAT:
        raise DatabaseError(f"database {path} has format {manifest.get('format')!r}, "
                            f"expected {FORMAT!r}")
    expected = database_hash(config, spec)
    if manifest.get("hash") != expected and not _legacy_match(manifest, config, spec):
        raise DatabaseError(
            f"database {path} was built for another problem definition (hash "
            f"{str(manifest.get('hash'))[:12]} != {expected[:12]}); rebuild it: "
            f"aostp db build --scenario {spec.scenario}")
    try:
        with np.load(path, allow_pickle=False) as data:
            n = int(manifest["points"])
            n_rows = int(manifest["n_rows"])
            active = np.unpackbits(data["active_bits"], axis=1, count=n_rows).astype(bool)
            lam = np.zeros((n, n_rows))
            lam[:, data["active_rows_used"]] = data["active_lam"]
            reference = None
            if "reference_x" in data:
                r = data["reference_start"]
                start = StartState(theta=tuple(r[0:3]), thetadot=tuple(r[3:6]), s=float(r[6]),
                                   beta=float(r[7]), t=float(r[8]), stage=1)
                reference = ReferenceTrajectory(data["reference_x"].copy(), start, float(r[9]))
            jac = data["jacobian"]
            inner = InnerPoints.empty(21, jac.shape[2] if jac.ndim == 3 else 1)
            if "inner_left" in data:
                inner = InnerPoints(data["inner_left"], data["inner_frac"], data["inner_x"],
                                    data["inner_jacobian"], data["inner_objective"])
            contents = DatabaseContents(
                manifest=manifest, inputs=data["inputs"], x=data["x"],
                jacobian=data["jacobian"], objective=data["objective"],
                duration=data["duration"], energy=data["energy"],
                max_violation=data["max_violation"], status=data["status"], active=active,
                active_lam=lam, margins=data["margins"], reference=reference, inner=inner)
    except CORRUPT_NPZ_ERRORS as exc:
        raise DatabaseError(f"database {path} is corrupt or truncated: {exc}") from exc
    if contents.x.shape != (n, 21) or contents.inputs.shape[0] != n:
        raise DatabaseError(f"database {path} is inconsistent: {contents.x.shape} rows for "
                            f"{n} points")
    if not np.allclose(contents.inputs, spec.points, rtol=0, atol=1e-12):
        raise DatabaseError(f"database {path} does not match the grid of scenario "
                            f"{spec.scenario} in grids.yaml")
    if not np.all(np.isfinite(contents.x[contents.status == STATUS_OK])):
        raise DatabaseError(f"database {path} has non-finite coefficients")
    return contents


def write_inner_points(source: Path | str, target: Path | str, inner: InnerPoints,
                       extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Copy a database file with ``inner`` as its optima inside intervals (replacing any it
    had), every other array unchanged; ``extra`` goes into the manifest. Returns it."""
    target = Path(target)
    try:
        with np.load(source, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files if not k.startswith("inner_")}
    except CORRUPT_NPZ_ERRORS as exc:
        raise DatabaseError(f"database {source} is corrupt or truncated: {exc}") from exc
    manifest = json.loads(bytes(arrays["manifest"]).decode())
    manifest["inner_points"] = len(inner)
    manifest.update(extra or {})
    arrays.update(_inner_arrays(inner))
    write_npz_atomic(target, arrays, manifest)
    return manifest


def _inner_arrays(inner: InnerPoints) -> dict[str, np.ndarray]:
    """The optional ``inner_*`` arrays of a database file (none for no inner optima)."""
    if not len(inner):
        return {}
    return {"inner_left": inner.left.astype(np.int64), "inner_frac": inner.frac,
            "inner_x": inner.x, "inner_jacobian": inner.jacobian,
            "inner_objective": inner.objective}


def write_npz_atomic(path: Path, arrays: dict[str, np.ndarray], manifest: dict[str, Any]) -> None:
    """Write ``arrays`` and the JSON ``manifest`` to ``path`` (compressed npz) atomically."""
    arrays = {**arrays, "manifest": np.frombuffer(json.dumps(manifest).encode(),
                                                  dtype=np.uint8)}
    tmp = path.with_suffix(".tmp.npz")
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)
