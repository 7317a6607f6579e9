"""Database variants of section 8.3: another weighting k_t / k_e, another correction time
t_1, a reduced grid.

The dissertation built, besides its k_t = 0.9 / k_e = 0.1 / t_1 = 0.2 s databases, grids with
k_t = 0.99, k_e = 0.01 (Figs. 8.15, 8.17-8.21) and with t_1 = 0.05 s (Figs. 8.13, 8.18). A
variant is a copy of the configuration and of the grid spec with these values replaced; both
enter :func:`~aostp_planner.database.storage.database_hash`, so a variant's database and its
checkpoints never mix with the shipped ones. Pure functions (no ROS); the ``aostp db``
commands and every other builder take their spec and config from here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

from aostp_common.config_schema import ConfigError, Invalid
from aostp_planner.config import AostpConfig
from aostp_planner.database.spec import Axis, GridSpec
from aostp_planner.errors import InputError

#: Upper bound on t_1 [s]: the correction must come before the motion ends, and the fastest
#: optimum of the cell (pure time, k_t = 1) takes 0.95 s (problem.yaml, time_optimal).
T_1_MAX_S = 0.9


def variant_config(config: AostpConfig, k_t: float | None = None,
                   t_1: float | None = None) -> AostpConfig:
    """``config`` with the time weight k_t [1] (and k_e = 1 - k_t [1/V^2], the weights of
    (7.18) sum to one: problem.yaml, section 8.3 "k_t = 0.99 und k_e = 0.01") and the stage-1
    correction time t_1 [s] (``nominal.t_1``) replaced; None keeps a value.

    k_t must lie in (0, 1] (k_t = 1: no energy term), t_1 in (0, T_1_MAX_S]; anything else,
    NaN included, is an :class:`InputError`.
    """
    changes: dict[str, object] = {}
    if k_t is not None:
        if not (math.isfinite(k_t) and 0.0 < k_t <= 1.0):
            raise InputError(f"k_t must lie in (0, 1], got {k_t}")
        # rounded: 1 - 0.9 is 0.09999999999999998, and the shipped k_e = 0.1 must hash alike
        changes.update(k_t=float(k_t), k_e=round(1.0 - float(k_t), 12))
    if t_1 is not None:
        _check_t_1(t_1)
        changes["nominal"] = replace(config.problem.nominal, t_1=float(t_1))
    if not changes:
        return config
    try:
        return config.with_problem(**changes)
    except ConfigError as exc:
        raise InputError(str(exc)) from exc


def variant_spec(spec: GridSpec, t_1: float | None = None,
                 axes: Mapping[str, tuple[float, float, float]] | None = None) -> GridSpec:
    """``spec`` with the reference's correction time t_1 [s] (where stage-1 points start on
    theta_0R) and some axes replaced: ``axes`` maps an axis name of ``spec`` to
    (start, stop, step) [kg or rad]. None keeps a value. The build settings stay (a reduced
    grid is built the same way). Edge cases: t_1 also changes the fingerprint of a stage-0
    spec (which never uses it); an unknown axis name, step <= 0, stop < start or a bad t_1
    is an :class:`InputError`.
    """
    if t_1 is not None:
        _check_t_1(t_1)
        spec = replace(spec, reference=replace(spec.reference, t_1=float(t_1)))
    if axes:
        unknown = sorted(set(axes) - set(spec.axis_names))
        if unknown:
            raise InputError(f"scenario {spec.scenario} has no axis {', '.join(unknown)} "
                             f"(its axes: {', '.join(spec.axis_names)})")
        new = []
        for axis in spec.axes:
            if axis.name in axes:
                start, stop, step = (float(v) for v in axes[axis.name])
                axis = Axis(axis.name, start, stop, step)
                try:
                    if not all(math.isfinite(v) for v in (start, stop, step)):
                        raise Invalid("", "needs finite start, stop and step")
                    axis.check_config()
                except Invalid as exc:
                    raise InputError(f"axis {axis.name}: {exc.message}") from exc
            new.append(axis)
        spec = replace(spec, axes=tuple(new))
    return spec


def _check_t_1(t_1: float) -> None:
    if not (math.isfinite(t_1) and 0.0 < t_1 <= T_1_MAX_S):
        raise InputError(f"t_1 must lie in (0, {T_1_MAX_S:g}] s, got {t_1}")


def parse_axis(text: str) -> tuple[str, tuple[float, float, float]]:
    """``NAME=START:STOP:STEP`` (the ``--axis`` option) -> (name, (start, stop, step))."""
    name, sep, rest = text.partition("=")
    parts = rest.split(":")
    try:
        if not sep or len(parts) != 3:
            raise ValueError
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise InputError(f"--axis wants NAME=START:STOP:STEP, got {text!r}") from None
    return name.strip(), (values[0], values[1], values[2])


def variant_label(config: AostpConfig, spec: GridSpec) -> str:
    """Short description, e.g. ``k_t 0.99, k_e 0.01, t_1 0.05 s``."""
    p = config.problem
    return f"k_t {p.k_t:g}, k_e {p.k_e:.4g}, t_1 {spec.reference.t_1:g} s"


def make_variant(config: AostpConfig, spec: GridSpec, k_t: float | None = None,
                 t_1: float | None = None,
                 axes: Mapping[str, tuple[float, float, float]] | None = None
                 ) -> tuple[AostpConfig, GridSpec]:
    """Both at once: (variant_config(config, k_t, t_1), variant_spec(spec, t_1, axes)), so
    the problem's t_1 and the reference's t_1 always agree."""
    return variant_config(config, k_t=k_t, t_1=t_1), variant_spec(spec, t_1=t_1, axes=axes)


def add_variant_arguments(parser) -> None:
    """The ``--k-t``, ``--t1`` and ``--axis`` options of ``aostp db build`` / ``jumps``."""
    parser.add_argument("--k-t", dest="k_t", type=float, default=None, metavar="K_T",
                        help="variant: time weight k_t (k_e = 1 - k_t), section 8.3")
    parser.add_argument("--t1", dest="t_1", type=float, default=None, metavar="SECONDS",
                        help="variant: stage-1 correction time t_1 [s]")
    parser.add_argument("--axis", dest="axes", action="append", default=None,
                        metavar="NAME=START:STOP:STEP", help="variant: replace a grid axis "
                        "(repeatable), e.g. mass_sigma=1.5:2.4:0.1")


def from_arguments(args, config: AostpConfig, spec: GridSpec) -> tuple[AostpConfig, GridSpec]:
    """The variant the options of :func:`add_variant_arguments` ask for (unchanged when
    none is given)."""
    axes = dict(parse_axis(a) for a in (getattr(args, "axes", None) or []))
    return make_variant(config, spec, k_t=getattr(args, "k_t", None),
                        t_1=getattr(args, "t_1", None), axes=axes or None)
