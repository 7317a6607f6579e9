"""Vision end-position corrections (pure Python, no ROS): perturbation, FK, IK, reachability.

The free place on the cart is modelled as the nominal target theta_f (section 8.1) perturbed
per joint by a draw from a box (default +-0.005 rad, the databases' range) or by the next row
of a perturbation file (3 numbers per line, rad; '#' comments). The camera sees a point: the
TCP (3.5)-(3.7) of the perturbed angles; the joint target is recovered from that point by the
analytic inverse kinematics (branch nearest to theta_f, within the joint limits). Faults for
tests: ``nan`` (the camera reports a NaN point) and ``unreachable`` (a point 10 m away).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from aostp_planner.config import AostpConfig
from aostp_planner.errors import InputError
from aostp_planner.model.kinematics import inverse_kinematics_nearest, tcp_position

FAULTS = ("none", "nan", "unreachable")


@dataclass(frozen=True)
class Correction:
    """A corrected end position: point [m], joint target [rad], reachable, reason."""

    point: np.ndarray
    joint_target: np.ndarray
    reachable: bool
    reason: str
    perturbation: np.ndarray


def load_perturbations(path: str | Path) -> np.ndarray:
    """Rows of 3 joint perturbations [rad] from a text file; ValueError names the line."""
    rows = []
    for number, line in enumerate(Path(path).read_text().splitlines(), start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        parts = text.replace(",", " ").split()
        try:
            row = [float(v) for v in parts]
        except ValueError as exc:
            raise ValueError(f"{path}:{number}: not numbers: {text!r}") from exc
        if len(row) != 3:
            raise ValueError(f"{path}:{number}: expected 3 numbers, got {len(row)}")
        rows.append(row)
    if not rows:
        raise ValueError(f"{path}: no perturbations")
    return np.asarray(rows, dtype=float)


class VisionModel:
    """Draws corrections for successive bags."""

    def __init__(self, config: AostpConfig, box_rad: tuple[float, float, float] = (0.005,) * 3,
                 seed: int = 0, perturbations: np.ndarray | None = None,
                 fault: str = "none") -> None:
        if fault not in FAULTS:
            raise ValueError(f"fault must be one of {FAULTS}, got {fault!r}")
        self.config = config
        self.box = np.asarray(box_rad, dtype=float)
        self.rng = np.random.default_rng(seed)
        self.perturbations = perturbations
        self.fault = fault
        self.count = 0
        self.theta_f = np.asarray(config.problem.nominal.theta_f, dtype=float)

    def next(self) -> Correction:
        """The correction for the next bag."""
        if self.perturbations is not None:
            delta = self.perturbations[self.count % len(self.perturbations)]
        else:
            delta = self.rng.uniform(-self.box, self.box)
        self.count += 1
        q = self.theta_f + delta
        point = np.asarray(tcp_position(self.config.robot, q), dtype=float).ravel()
        if self.fault == "nan":
            point = np.full(3, math.nan)
        elif self.fault == "unreachable":
            point = np.array([10.0, 0.0, 0.0])
        return self.correct(point, delta)

    def nominal(self) -> Correction:
        """The confirmation that the free place is the nominal one: theta_f and its TCP point,
        reachable, zero perturbation; draws nothing (the next correction is unchanged)."""
        point = np.asarray(tcp_position(self.config.robot, self.theta_f), dtype=float).ravel()
        return Correction(point, self.theta_f.copy(), True, "", np.zeros(3))

    def correct(self, point: np.ndarray, delta: np.ndarray | None = None) -> Correction:
        """IK of a measured point [m]; unreachable / outside the limits / NaN -> reachable false."""
        nan3 = np.full(3, math.nan)
        delta = nan3 if delta is None else delta
        try:
            sol = inverse_kinematics_nearest(self.config.robot, point, self.theta_f,
                                             self.config.limits)
        except InputError as exc:   # also UnreachableError, JointLimitError
            return Correction(np.asarray(point, dtype=float), nan3, False, str(exc), delta)
        return Correction(np.asarray(point, dtype=float), sol.q, True, "", delta)
