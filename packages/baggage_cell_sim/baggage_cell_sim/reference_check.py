"""The controller's invariant checker for planned references (pure Python, no ROS).

A reference reaches the controller as a SplineTrajectory message (aostp_msgs); this module
reads it by attribute (duck typing, so tests can pass any object with the same fields) and
either returns a :class:`CheckedReference` or a :class:`ReferenceRejected` with a one-line
reason. The controller executes nothing that did not pass every check (docs/reliability.md):

1. the planner's own figures: ``verified`` is true, ``check_points`` > 0 (the figures are
   present: a default-constructed message carries none), ``max_violation`` is finite and
   <= :data:`MAX_VIOLATION` (relative, as :meth:`Verification.ok`) and ``peak_torque_ratio``
   finite in [0, 1 + MAX_VIOLATION];
2. identity: tag number and stage are the ones the controller waits for;
3. shape: spline order and knots equal the configured basis (config/problem.yaml: the NLP's
   spline.intervals, or ProblemSettings.refined_intervals of a pure-time retimed reference), every
   coefficient array has K = intervals + order - 1 entries, all finite; the stage's path
   parameter s_j in [0, 1);
4. the controller's own re-check: :meth:`Trajectory.verify` on the message's coefficients
   with the configured limits, over the chance interval of the mass the reference was
   planned for (mean, stddev, distribution) - figures on the message are not trusted;
5. continuity: the reference starts where the arm (stage 0: at rest) or the active
   reference (stage 1) is, within :data:`START_TOLERANCE_RAD` / ``_RAD_S``; a stage 1 may
   instead start where the arm will be at the switch (``arm_theta`` / ``arm_thetadot``: its
   state at t_1, the planner's measured start (8.64)-(8.66));
6. time: the start time is not in the past (``not_before_s``, the controller's clock now)
   and, where required (stage 1: t_0 + t_1), equals the expected one.

Units: rad, rad/s, s, kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from aostp_common.stamps import stamp_to_s
from aostp_planner.config import AostpConfig
from aostp_planner.mass_model import DISTRIBUTION_NAMES, chance_interval
from aostp_planner.trajectory import Trajectory, shared_basis

MAX_VIOLATION = 1e-6
"""Largest relative limit violation a reference may carry (and the re-check may find)."""

START_TOLERANCE_RAD = 0.01
"""|theta_ref(t_j) - theta_actual| allowed at the start of a reference, rad."""

START_TOLERANCE_RAD_S = 0.05
"""|thetadot_ref(t_j) - thetadot_active(t_j)| allowed at a stage switch, rad/s."""


class ReferenceRejected(ValueError):
    """A reference failed a check; ``str(err)`` is the one-line reason."""


@dataclass(frozen=True)
class CheckedReference:
    """A reference that passed every check, ready for the controller."""

    tag_number: str
    stage: int
    trajectory: Trajectory
    start_time_s: float      # t_j, s (same clock as the controller's)
    planned_mass_kg: float   # mean the feed-forward assumes, kg
    planned_stddev_kg: float
    method: int
    max_violation: float     # of the controller's re-check, relative


def _array(msg: Any, name: str, size: int) -> np.ndarray:
    values = np.asarray(list(getattr(msg, name)), dtype=float)
    if values.shape != (size,):
        raise ReferenceRejected(f"{name} has {values.size} entries, expected {size}")
    if not np.all(np.isfinite(values)):
        raise ReferenceRejected(f"{name} is not finite")
    return values


def arm_state_at(reference: Trajectory, t: float, theta: np.ndarray, thetadot: np.ndarray,
                 t_j: float) -> tuple[np.ndarray, np.ndarray]:
    """The arm's (theta [rad], thetadot [rad/s]) at ``t_j`` [s] predicted from its state at
    ``t`` [s] <= t_j while it tracks ``reference``: the tracking error carried forward to first
    order, as the planner extrapolates its measured start
    (:meth:`aostp_planner.measured_state.JointStateBuffer.state_at`)."""
    th, qd, _ = reference.kinematic_state(np.array([t, t_j]))
    err = np.asarray(theta, dtype=float) - th[:, 0]
    err_rate = np.asarray(thetadot, dtype=float) - qd[:, 0]
    dt = max(t_j - t, 0.0)
    return th[:, 1] + err + err_rate * dt, qd[:, 1] + err_rate


def _continuity(theta: np.ndarray, thetadot: np.ndarray, theta_start: np.ndarray,
                thetadot_start: np.ndarray | None, what: str) -> None:
    """ReferenceRejected unless (theta [rad], thetadot [rad/s]) lie within the start
    tolerances of (theta_start, thetadot_start); ``what`` names the latter."""
    gap = float(np.max(np.abs(theta - np.asarray(theta_start, dtype=float))))
    if gap > START_TOLERANCE_RAD:
        raise ReferenceRejected(f"starts {gap:.4f} rad away from {what} "
                                f"(> {START_TOLERANCE_RAD})")
    if thetadot_start is not None:
        gap_v = float(np.max(np.abs(thetadot - np.asarray(thetadot_start, dtype=float))))
        if gap_v > START_TOLERANCE_RAD_S:
            raise ReferenceRejected(f"starts with a velocity {gap_v:.4f} rad/s off {what} "
                                    f"(> {START_TOLERANCE_RAD_S})")


def check_reference(msg: Any, *, config: AostpConfig, tag_number: str, stage: int,
                    theta_start: np.ndarray, thetadot_start: np.ndarray | None = None,
                    start_time_s: float | None = None, time_tolerance_s: float = 1e-6,
                    alpha: float | None = None, not_before_s: float | None = None,
                    arm_theta: np.ndarray | None = None,
                    arm_thetadot: np.ndarray | None = None) -> CheckedReference:
    """Check a SplineTrajectory-like ``msg``; raise :class:`ReferenceRejected` with the reason.

    theta_start [rad] / thetadot_start [rad/s]: where the arm or the active reference is at
    the reference's start; start_time_s [s]: the required t_j (stage 1: t_0 + t_1), None = any;
    alpha: the chance-constraint probability of the mass interval (None: ``config``'s
    alpha_tau, the alpha of cell_constants.yaml); arm_theta [rad] / arm_thetadot [rad/s]: the
    arm's state at the reference's start (stage 1: at t_1), None: not known - a reference that
    starts there within the same tolerances passes too (the measured start of stage 1).
    """
    if msg.tag_number != tag_number:
        raise ReferenceRejected(f"tag {msg.tag_number!r} is not the bag in hand {tag_number!r}")
    if int(msg.stage) != stage:
        raise ReferenceRejected(f"stage {msg.stage} where stage {stage} was expected")
    if not msg.verified:
        raise ReferenceRejected("the planner did not verify it (verified = false)")
    if int(msg.check_points) < 1:
        raise ReferenceRejected("verification figures missing (check_points = 0)")
    violation = float(msg.max_violation)
    if not math.isfinite(violation) or violation > MAX_VIOLATION:
        raise ReferenceRejected(f"max_violation {violation:.3g} > {MAX_VIOLATION:g}")
    peak = float(msg.peak_torque_ratio)
    if not (math.isfinite(peak) and 0.0 <= peak <= 1.0 + MAX_VIOLATION):
        raise ReferenceRejected(f"peak_torque_ratio {peak:.3g} not in [0, 1]")
    t_j = stamp_to_s(msg.start_time)
    if not math.isfinite(t_j):
        raise ReferenceRejected("start_time is not finite")
    if not_before_s is not None and t_j < not_before_s - time_tolerance_s:
        raise ReferenceRejected(f"start_time {t_j:.6f} s is in the past (now "
                                f"{not_before_s:.6f} s)")
    if start_time_s is not None and abs(t_j - start_time_s) > time_tolerance_s:
        raise ReferenceRejected(f"start_time {t_j:.6f} s is not the expected {start_time_s:.6f} s")
    problem = config.problem
    if int(msg.spline_order) != problem.order:
        raise ReferenceRejected(f"spline_order {msg.spline_order} != configured {problem.order}")
    knots = np.asarray(list(msg.knots), dtype=float)
    # clamped, equal intervals: order zeros, L - 1 inner knots, order ones
    intervals = knots.size - 2 * problem.order + 1
    if intervals not in (problem.intervals, problem.refined_intervals):
        raise ReferenceRejected(f"{knots.size} knots: neither the NLP's {problem.intervals} nor "
                                f"the retimed {problem.refined_intervals} intervals")
    basis_knots = shared_basis(intervals, problem.order).knots
    if not np.allclose(knots, basis_knots, atol=1e-12):
        raise ReferenceRejected("knots differ from the configured B-spline basis")
    k = intervals + problem.order - 1
    beta = _array(msg, "beta_coefficients", k)
    theta = np.stack([_array(msg, f"theta{i}_coefficients", k) for i in (1, 2, 3)])
    s_j = float(msg.start_path_parameter)
    if not (math.isfinite(s_j) and 0.0 <= s_j < 1.0) or (stage != 1 and s_j != 0.0):
        raise ReferenceRejected(f"start_path_parameter {s_j!r} is not valid for stage {stage}")
    mean, std = float(msg.mass_mean_kg), float(msg.mass_stddev_kg)
    if not (math.isfinite(mean) and mean >= 0.0 and math.isfinite(std) and std >= 0.0):
        raise ReferenceRejected(f"planned mass N({mean!r}, {std!r}) kg is not valid")
    dist = DISTRIBUTION_NAMES.get(int(msg.distribution))
    if dist is None:
        raise ReferenceRejected(f"unknown mass distribution {msg.distribution}")
    traj = Trajectory(beta, theta, t_j, s_j, config)
    duration = traj.duration
    if not (math.isfinite(duration) and duration > 0.0):
        raise ReferenceRejected(f"duration {duration!r} s is not a positive number")
    lo, hi = chance_interval(mean, std, dist,
                             config.problem.alpha_tau if alpha is None else alpha)
    check = traj.verify((max(lo, 0.0), hi))
    if not check.ok:
        worst = max(check.by_kind, key=lambda kind: check.by_kind[kind])
        raise ReferenceRejected(f"re-check failed: {worst} limit exceeded by "
                                f"{100 * check.max_violation:.3g} % "
                                f"(min beta {check.min_beta:.3g})")
    th0, qd0, _ = traj.kinematic_state(t_j)
    try:
        _continuity(th0[:, 0], qd0[:, 0], theta_start, thetadot_start, "the active reference"
                    if stage == 1 else "the arm")
    except ReferenceRejected as exc:
        if arm_theta is None:
            raise
        try:
            _continuity(th0[:, 0], qd0[:, 0], arm_theta, arm_thetadot, "the arm at the switch")
        except ReferenceRejected as exc_arm:
            raise ReferenceRejected(f"{exc}; {exc_arm}") from None
    return CheckedReference(tag_number, stage, traj, t_j, mean, std, int(msg.method),
                            check.max_violation)
