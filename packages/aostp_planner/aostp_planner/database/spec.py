"""Grid specifications of the trajectory databases (section 8.1, (8.37)-(8.41)).

A :class:`GridSpec` says which input components vary on which grid, which are fixed, the
direction of the singularity criterion and of the build's continuation, the sensitivities
stored and the scenario's fallback. It turns grid indices into :class:`PlanningInput`.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from aostp_planner.config import CONFIG_DIR, ConfigError
from aostp_planner.problem import MassModel, PlanningInput, StartState

COMPONENT_NAMES = ("mass", "mass_mean", "mass_sigma", "theta_f1", "theta_f2", "theta_f3")
FALLBACKS = ("solve", "keep_previous", "reference", "approximate", "none")


@dataclass(frozen=True)
class Axis:
    """One varying input component: start..stop (inclusive) in steps of step."""

    name: str
    start: float
    stop: float
    step: float

    @property
    def size(self) -> int:
        return int(round((self.stop - self.start) / self.step)) + 1

    @property
    def values(self) -> np.ndarray:
        return self.start + self.step * np.arange(self.size)


@dataclass(frozen=True)
class ReferenceSpec:
    """theta_0R: the robust stage-0 trajectory that stage-1 databases start from at t_1."""

    mass_mean: float
    mass_sigma: float
    t_1: float


@dataclass(frozen=True)
class BuildSettings:
    chunk: int
    anchor_spacing: int
    anchor_lines: int
    best_of_rounds: int


@dataclass(frozen=True)
class GridSpec:
    """The database grid of one scenario."""

    scenario: int
    stage: int
    axes: tuple[Axis, ...]
    fixed: tuple[tuple[str, float], ...]
    direction: str
    sensitivities: tuple[str, ...]
    fallback: str
    reference: ReferenceSpec
    build: BuildSettings

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(a.size for a in self.axes)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    @property
    def axis_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.axes)

    @property
    def direction_index(self) -> int:
        return self.axis_names.index(self.direction)

    @cached_property
    def points(self) -> np.ndarray:
        """All grid points, (size, n_axes), in C order of :attr:`shape`."""
        grids = np.meshgrid(*(a.values for a in self.axes), indexing="ij")
        return np.stack([g.ravel() for g in grids], axis=1)

    def lines(self) -> list[np.ndarray]:
        """Flat indices of every grid line along the direction axis, in order."""
        d = self.direction_index
        index = np.arange(self.size).reshape(self.shape)
        moved = np.moveaxis(index, d, -1)
        return [row.copy() for row in moved.reshape(-1, self.shape[d])]

    def values(self, flat: int) -> dict[str, float]:
        """Input components of one grid point, fixed ones included."""
        out = dict(self.fixed)
        out.update(zip(self.axis_names, (float(v) for v in self.points[flat]), strict=True))
        return out

    def mass_model(self, values: dict[str, float], distribution: str, alpha: float) -> MassModel:
        if "mass" in values:
            return MassModel(values["mass"], 0.0, distribution, alpha)
        return MassModel(values["mass_mean"], values["mass_sigma"], distribution, alpha)

    def planning_input(self, values: dict[str, float], start: StartState,
                       nominal_theta_f: tuple[float, float, float], distribution: str,
                       alpha: float) -> PlanningInput:
        """The planning input of given component values from the stage's start state."""
        theta_f = tuple(values.get(f"theta_f{i + 1}", nominal_theta_f[i]) for i in range(3))
        return PlanningInput(start, theta_f, self.mass_model(values, distribution, alpha))

    def fingerprint(self) -> str:
        text = json.dumps(asdict(self), sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()


def _number(data: dict[str, Any], key: str, where: str) -> float:
    value = data.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"grid parameter '{where}.{key}' must be a finite number, got {value!r}")
    return float(value)


def _spec(scenario: int, data: dict[str, Any], reference: ReferenceSpec,
          build: BuildSettings) -> GridSpec:
    where = f"grids.scenarios.{scenario}"
    axes = []
    for i, raw in enumerate(data.get("axes") or []):
        a = Axis(str(raw.get("name")), _number(raw, "start", f"{where}.axes[{i}]"),
                 _number(raw, "stop", f"{where}.axes[{i}]"),
                 _number(raw, "step", f"{where}.axes[{i}]"))
        if a.name not in COMPONENT_NAMES:
            raise ConfigError(f"grid parameter '{where}.axes[{i}].name' must be one of "
                              f"{COMPONENT_NAMES}, got {a.name!r}")
        if a.step <= 0 or a.stop < a.start:
            raise ConfigError(f"grid parameter '{where}.axes[{i}]' needs step > 0, stop >= start")
        axes.append(a)
    if not axes:
        raise ConfigError(f"grid parameter '{where}.axes' must list at least one axis")
    fixed = data.get("fixed") or {}
    fixed_items = tuple(sorted((str(k), _number(fixed, k, f"{where}.fixed")) for k in fixed))
    names = [a.name for a in axes] + [k for k, _ in fixed_items]
    has_mass = "mass" in names or ("mass_mean" in names and "mass_sigma" in names)
    if not has_mass:
        raise ConfigError(f"grid parameters '{where}' must give mass, or mass_mean and "
                          "mass_sigma, as axes or fixed values")
    direction = str(data.get("direction"))
    if direction not in [a.name for a in axes]:
        raise ConfigError(f"grid parameter '{where}.direction' must name an axis, "
                          f"got {direction!r}")
    fallback = str(data.get("fallback"))
    if fallback not in FALLBACKS:
        raise ConfigError(f"grid parameter '{where}.fallback' must be one of {FALLBACKS}")
    stage = data.get("stage")
    if stage not in (0, 1):
        raise ConfigError(f"grid parameter '{where}.stage' must be 0 or 1, got {stage!r}")
    sens = tuple(str(s) for s in data.get("sensitivities") or ())
    for s in sens:
        if s not in [a.name for a in axes]:
            raise ConfigError(f"grid parameter '{where}.sensitivities' lists {s!r}, not an axis")
    return GridSpec(scenario, int(stage), tuple(axes), fixed_items, direction, sens, fallback,
                    reference, build)


def load_grids(path: Path | str | None = None) -> dict[int, GridSpec]:
    """All grid specs from ``grids.yaml`` (errors name the parameter)."""
    file = Path(path) if path is not None else CONFIG_DIR / "grids.yaml"
    try:
        data = yaml.safe_load(file.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"cannot read grid config {file}: {exc}") from exc
    ref = data.get("reference") or {}
    reference = ReferenceSpec(_number(ref, "mass_mean", "grids.reference"),
                              _number(ref, "mass_sigma", "grids.reference"),
                              _number(ref, "t_1", "grids.reference"))
    b = data.get("build") or {}
    build = BuildSettings(int(_number(b, "chunk", "grids.build")),
                          int(_number(b, "anchor_spacing", "grids.build")),
                          int(_number(b, "anchor_lines", "grids.build")),
                          int(_number(b, "best_of_rounds", "grids.build")))
    scenarios = data.get("scenarios") or {}
    out = {}
    for k, v in scenarios.items():
        own = {**asdict(build), **(v.get("build") or {})}
        settings = BuildSettings(**{key: int(_number(own, key, f"grids.scenarios.{k}.build"))
                                    for key in asdict(build)})
        out[int(k)] = _spec(int(k), v, reference, settings)
    return out


@lru_cache(maxsize=1)
def default_grids() -> dict[int, GridSpec]:
    return load_grids()
