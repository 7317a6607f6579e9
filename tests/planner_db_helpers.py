"""Helpers shared by the database tests: small grids derived from the real grid specs."""

from __future__ import annotations

import dataclasses

from aostp_planner.database.spec import GridSpec, default_grids


def tiny_spec(scenario: int = 2, start: float = 7.0, stop: float = 7.04) -> GridSpec:
    """The scenario's grid cut down to a few points along its first axis."""
    spec = default_grids()[scenario]
    axis = dataclasses.replace(spec.axes[0], start=start, stop=stop)
    build = dataclasses.replace(spec.build, chunk=3, anchor_spacing=5, anchor_lines=1,
                                best_of_rounds=2)
    return dataclasses.replace(spec, axes=(axis, *spec.axes[1:]), build=build)
