"""Grid specifications of the trajectory databases (section 8.1, (8.37)-(8.41)).

A :class:`GridSpec` says which input components vary on which grid, which are fixed, the
direction of the singularity criterion and of the build's continuation, the sensitivities
stored and the scenario's fallback. It turns grid indices into :class:`PlanningInput`.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from types import MappingProxyType

import numpy as np

from aostp_common.config_schema import (
    CellConstants,
    Invalid,
    at_least,
    build,
    cell_constants,
    load,
    setting,
)
from aostp_planner.config import CONFIG_DIR
from aostp_planner.mass_model import MassModel
from aostp_planner.problem import PlanningInput, StartState

COMPONENT_NAMES = ("mass", "mass_mean", "mass_sigma", "theta_f1", "theta_f2", "theta_f3")
FALLBACKS = ("solve", "keep_previous", "reference", "approximate", "none")


def component_value(name: str, inp: PlanningInput) -> float:
    """The value of the input component ``name`` (one of COMPONENT_NAMES) of ``inp``
    [kg or rad]: a grid axis's coordinate of the input."""
    if name in ("mass", "mass_mean"):
        return float(inp.mass.mean)
    if name == "mass_sigma":
        return float(inp.mass.sigma)
    if name in ("theta_f1", "theta_f2", "theta_f3"):
        return float(inp.theta_f[int(name[-1]) - 1])
    raise ValueError(f"unknown input component {name!r} (one of {COMPONENT_NAMES})")


@dataclass(frozen=True)
class Axis:
    """One varying input component: start..stop (inclusive) in steps of step (kg or rad)."""

    name: str = setting(choices=COMPONENT_NAMES)
    start: float = setting()
    stop: float = setting()
    step: float = setting()

    def check_config(self) -> None:
        if self.step <= 0 or self.stop < self.start:
            raise Invalid("", f"needs step > 0 and stop >= start, got start {self.start}, "
                          f"stop {self.stop}, step {self.step}")

    @property
    def size(self) -> int:
        return int(round((self.stop - self.start) / self.step)) + 1

    @property
    def values(self) -> np.ndarray:
        return self.start + self.step * np.arange(self.size)


@dataclass(frozen=True)
class ReferenceSpec:
    """theta_0R: the robust stage-0 trajectory that stage-1 databases start from at t_1
    (the category prior and t_1 of cell_constants.yaml)."""

    mass_mean: float = setting("kg", shared="prior_mean_kg")
    mass_sigma: float = setting("kg", shared="prior_sigma_kg")
    t_1: float = setting("s", shared="t_1_s")


@dataclass(frozen=True)
class BuildSettings:
    """How a grid is built (``build.py``); not part of what a database is valid for."""

    chunk: int = setting("", at_least(1))
    anchor_spacing: int = setting("", at_least(1))
    anchor_lines: int = setting("", at_least(1))
    best_of_rounds: int = setting("", at_least(0))
    switch_multistart: int = setting("", at_least(0))
    backward_pass: int = setting("", at_least(0))
    interval_checks: int = setting("", at_least(0))
    inner_per_interval: int = setting("", at_least(0))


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
        """Hash of what the database holds: the grid, its inputs and the reference; the build
        settings are left out (they change how the optimum is found, not what it is)."""
        what = asdict(self)
        what.pop("build")
        text = json.dumps(what, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()


_BUILD_KEYS = ("chunk", "anchor_spacing", "anchor_lines", "best_of_rounds",
               "switch_multistart", "backward_pass", "interval_checks", "inner_per_interval")
_MASS_PRIOR = {"mass_mean": "prior_mean_kg", "mass_sigma": "prior_sigma_kg"}


@dataclass(frozen=True)
class ScenarioGrid:
    """One entry of ``grids.yaml``'s ``scenarios`` (schema; :func:`load_grids` makes the
    :class:`GridSpec`). Mass components that are neither axes nor fixed (and no ``mass``
    axis) take the category prior of cell_constants.yaml."""

    stage: int = setting(choices=(0, 1))
    axes: tuple[Axis, ...] = setting()
    fixed: Mapping[str, float] = setting("kg or rad", keys=COMPONENT_NAMES, all_keys=False)
    direction: str = setting(choices=COMPONENT_NAMES)
    sensitivities: tuple[str, ...] = setting(choices=COMPONENT_NAMES)
    fallback: str = setting(choices=FALLBACKS)
    build: Mapping[str, int] = setting(keys=_BUILD_KEYS, all_keys=False, optional=True,
                                       default_factory=lambda: MappingProxyType({}))

    def check_config(self) -> None:
        names = [a.name for a in self.axes]
        if not names:
            raise Invalid("axes", "must list at least one axis")
        if self.direction not in names:
            raise Invalid("direction", f"must name an axis ({', '.join(names)}), "
                          f"got {self.direction!r}")
        for s in self.sensitivities:
            if s not in names:
                raise Invalid("sensitivities", f"lists {s!r}, not an axis")


@dataclass(frozen=True)
class GridsFile:
    """``grids.yaml``: the default build settings and one grid per scenario (theta_0R's
    mass model and t_1 are the shared constants)."""

    reference: ReferenceSpec = setting()
    build: BuildSettings = setting()
    scenarios: Mapping[int, ScenarioGrid] = setting()


def _spec(scenario: int, entry: ScenarioGrid, grids: GridsFile, file: Path,
          constants: CellConstants) -> GridSpec:
    where = f"grids.scenarios.{scenario}"
    settings = build(BuildSettings, {**asdict(grids.build), **entry.build},
                     root=f"{where}.build", source=file)
    fixed = dict(entry.fixed)
    names = [a.name for a in entry.axes] + list(fixed)
    if "mass" not in names:
        for name, constant in _MASS_PRIOR.items():
            if name not in names:
                fixed[name] = float(getattr(constants, constant))
    return GridSpec(scenario, entry.stage, entry.axes, tuple(sorted(fixed.items())),
                    entry.direction, entry.sensitivities, entry.fallback, grids.reference,
                    settings)


def load_grids(path: Path | str | None = None,
               constants: CellConstants | None = None) -> dict[int, GridSpec]:
    """All grid specs from ``grids.yaml`` (errors name the file and the parameter)."""
    file = Path(path) if path is not None else CONFIG_DIR / "grids.yaml"
    constants = constants or cell_constants()
    grids = load(GridsFile, file, root="grids", constants=constants)
    return {k: _spec(k, v, grids, file, constants) for k, v in grids.scenarios.items()}


@lru_cache(maxsize=1)
def default_grids() -> dict[int, GridSpec]:
    return load_grids()
