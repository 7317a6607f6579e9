"""Kinematics of the MANUTEC r3, first three joints (dissertation ch. 3, spec section 2).

Forward kinematics (3.5)-(3.7), its analytic Jacobian and the analytic inverse with all
branches. Units: rad, rad/s, m, m/s. The base frame O0 has z0 pointing up; joint 2 sits
at height a1 on the joint-1 axis (a2 = 0); theta_2 = theta_3 = 0 is the arm pointing
straight up.

``tcp_position`` and ``tcp_velocity`` also accept CasADi SX/MX joint vectors (for the NLP);
everything else is NumPy only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from aostp_planner.config import Limits, RobotParameters
from aostp_planner.errors import InputError, JointLimitError, UnreachableError

#: Relative slack on the reach annulus: targets produced by FK round-off stay reachable.
_REACH_RTOL = 1e-12
#: Absolute slack [rad] on the joint limits |q_i| <= theta_max_i.
_LIMIT_ATOL = 1e-12
#: Horizontal distance [m] below which a target counts as lying on the joint-1 axis.
_AXIS_TOL = 1e-12


def _symbolic(x: Any) -> bool:
    return isinstance(x, (ca.SX, ca.MX, ca.DM))


def tcp_position(p: RobotParameters, q: Any) -> Any:
    """TCP position (x0, y0, z0) in the base frame by (3.5)-(3.7) [m].

    q of shape (3,) gives (3,), q of shape (3, N) gives (3, N); a CasADi vector gives a
    3x1 CasADi expression.
    """
    if _symbolic(q):
        reach = p.a4 * ca.sin(q[1] + q[2]) + p.a3 * ca.sin(q[1])
        return ca.vertcat(
            reach * ca.cos(q[0]),
            reach * ca.sin(q[0]),
            p.a4 * ca.cos(q[1] + q[2]) + p.a3 * ca.cos(q[1]) + p.a1,
        )
    q = _as_joint_array(q)
    reach = p.a4 * np.sin(q[1] + q[2]) + p.a3 * np.sin(q[1])
    return np.stack(
        (
            reach * np.cos(q[0]),
            reach * np.sin(q[0]),
            p.a4 * np.cos(q[1] + q[2]) + p.a3 * np.cos(q[1]) + p.a1,
        )
    )


def tcp_jacobian(p: RobotParameters, q: Any) -> Any:
    """Analytic Jacobian d(x0, y0, z0)/d(theta) of (3.5)-(3.7) [m/rad].

    q of shape (3,) gives (3, 3); q of shape (3, N) gives (3, 3, N). CasADi input gives a
    3x3 CasADi expression.
    """
    sym = _symbolic(q)
    sin, cos = (ca.sin, ca.cos) if sym else (np.sin, np.cos)
    if not sym:
        q = _as_joint_array(q)
    s1, c1 = sin(q[0]), cos(q[0])
    s23, c23 = sin(q[1] + q[2]), cos(q[1] + q[2])
    reach = p.a4 * s23 + p.a3 * sin(q[1])  # A: horizontal distance (signed)
    height = p.a4 * c23 + p.a3 * cos(q[1])  # B = dA/dtheta_2 = z0 - a1
    rows = (
        (-reach * s1, height * c1, p.a4 * c23 * c1),
        (reach * c1, height * s1, p.a4 * c23 * s1),
        (0.0 * s1, -reach, -p.a4 * s23),
    )
    if sym:
        return ca.vertcat(*(ca.horzcat(*row) for row in rows))
    return np.stack([np.stack(np.broadcast_arrays(*row)) for row in rows])


def tcp_velocity(p: RobotParameters, q: Any, qd: Any) -> Any:
    """TCP velocity J(theta) thetadot [m/s]; shapes as in :func:`tcp_position`."""
    jac = tcp_jacobian(p, q)
    if _symbolic(jac) or _symbolic(qd):
        return ca.mtimes(jac, qd)
    qd = _as_joint_array(qd)
    if jac.ndim == 2:
        return jac @ qd
    return np.einsum("ijn,jn->in", jac, np.broadcast_to(qd, (3, jac.shape[2])))


@dataclass(frozen=True)
class IKSolution:
    """One inverse-kinematics branch.

    ``shoulder`` is ``"front"`` (theta_1 = azimuth of the target) or ``"back"``
    (theta_1 = azimuth + pi, reaching over the joint-1 axis); ``elbow`` is ``"up"`` if
    joint 3 lies above the straight line from joint 2 to the TCP, else ``"down"``.
    """

    q: np.ndarray
    shoulder: str
    elbow: str

    @property
    def branch(self) -> str:
        """Label such as ``"front/elbow_up"``."""
        return f"{self.shoulder}/elbow_{self.elbow}"


def _as_joint_array(q: Any) -> np.ndarray:
    arr = np.asarray(q, dtype=float)
    if arr.shape[:1] != (3,) or arr.ndim > 2:
        raise InputError(f"joint vector must have shape (3,) or (3, N), got {arr.shape}")
    return arr


def _as_point(point: Any) -> np.ndarray:
    try:
        arr = np.asarray(point, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"target point must be 3 numbers, got {point!r}") from exc
    if arr.shape != (3,):
        raise InputError(f"target point must have shape (3,), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"target point must be finite, got {arr.tolist()}")
    return arr


def wrap_angle(a: Any) -> Any:
    """Wrap angles to (-pi, pi] [rad]."""
    return math.pi - np.mod(math.pi - np.asarray(a, dtype=float), 2.0 * math.pi)


def within_limits(q: np.ndarray, limits: Limits) -> bool:
    """True if |theta_i| <= theta_max_i for all joints (6.2)-(6.4)."""
    return bool(np.all(np.abs(q) <= np.asarray(limits.theta_max) + _LIMIT_ATOL))


def inverse_kinematics(
    p: RobotParameters,
    point: Any,
    limits: Limits | None = None,
    *,
    q1_on_axis: float = 0.0,
) -> list[IKSolution]:
    """All joint configurations whose TCP (3.5)-(3.7) is ``point`` [m].

    Up to four branches (front/back shoulder x elbow up/down), angles wrapped to
    (-pi, pi]; coinciding branches (stretched or fully folded arm) are returned once.
    With ``limits`` the branches outside |theta_i| <= theta_max_i are dropped. For targets
    on the joint-1 axis theta_1 is arbitrary; ``q1_on_axis`` [rad] is used there.

    Raises :class:`InputError` for a malformed or non-finite point,
    :class:`UnreachableError` outside the annulus |a4 - a3| <= r <= a3 + a4 around
    joint 2, and :class:`JointLimitError` if no branch satisfies the limits.
    """
    x, y, z = _as_point(point)
    if not math.isfinite(q1_on_axis):
        raise InputError(f"q1_on_axis must be finite, got {q1_on_axis!r}")
    a3, a4 = p.a3, p.a4
    rh = math.hypot(x, y)
    v = z - p.a1
    r = math.hypot(rh, v)
    r_min, r_max = abs(a4 - a3), a3 + a4
    slack = _REACH_RTOL * r_max
    if r > r_max + slack or r < r_min - slack:
        raise UnreachableError(
            f"target ({x:.6g}, {y:.6g}, {z:.6g}) m is unreachable: its distance from "
            f"joint 2 (at height a1 = {p.a1:g} m) is r = {r:.6g} m, but the arm reaches "
            f"only {r_min:.6g} m <= r <= {r_max:.6g} m"
        )
    # half-angle form, well conditioned at both ends of the annulus:
    # r_max^2 - r^2 = 4 a3 a4 sin^2(q3/2), r^2 - r_min^2 = 4 a3 a4 cos^2(q3/2);
    # targets within the slack of a boundary are snapped onto it (stretched/folded arm)
    outer = 0.0 if r >= r_max - slack else (r_max - r) * (r_max + r)
    inner = 0.0 if r <= r_min + slack else (r - r_min) * (r + r_min)
    q3_abs = 2.0 * math.atan2(math.sqrt(outer), math.sqrt(inner))
    azimuth = math.atan2(y, x) if rh > _AXIS_TOL else q1_on_axis

    solutions: list[IKSolution] = []
    for shoulder, q1, u in (("front", azimuth, rh), ("back", azimuth + math.pi, -rh)):
        for q3 in (q3_abs, -q3_abs):
            # u = k1 s2 + k2 c2, v = k1 c2 - k2 s2 with k1 = a3 + a4 c3, k2 = a4 s3
            q2 = math.atan2(u, v) - math.atan2(a4 * math.sin(q3), a3 + a4 * math.cos(q3))
            q = wrap_angle(np.array([q1, q2, q3]))
            if any(np.allclose(q, s.q, rtol=0.0, atol=1e-12) for s in solutions):
                continue
            # elbow above the line joint 2 -> TCP in the vertical plane of the target
            e_h = math.sin(q[1]) * a3 * (1.0 if shoulder == "front" else -1.0)
            e_v = math.cos(q[1]) * a3
            side = rh * e_v - v * e_h
            solutions.append(
                IKSolution(q=q, shoulder=shoulder, elbow="up" if side >= 0 else "down")
            )

    if limits is None:
        return solutions
    feasible = [s for s in solutions if within_limits(s.q, limits)]
    if not feasible:
        found = "; ".join(f"{s.branch}: {np.round(s.q, 4).tolist()}" for s in solutions)
        raise JointLimitError(
            f"target ({x:.6g}, {y:.6g}, {z:.6g}) m is reachable, but no branch satisfies "
            f"|theta_i| <= {list(limits.theta_max)} rad (branches: {found})"
        )
    return feasible


def inverse_kinematics_nearest(
    p: RobotParameters,
    point: Any,
    reference_q: Any,
    limits: Limits | None = None,
) -> IKSolution:
    """The IK branch nearest (Euclidean joint distance, no wrapping) to ``reference_q``.

    On the joint-1 axis theta_1 is taken from ``reference_q``. Raises as
    :func:`inverse_kinematics`.
    """
    ref = np.asarray(reference_q, dtype=float)
    if ref.shape != (3,) or not np.all(np.isfinite(ref)):
        raise InputError(f"reference_q must be 3 finite numbers, got {reference_q!r}")
    solutions = inverse_kinematics(p, point, limits, q1_on_axis=float(wrap_angle(ref[0])))
    return min(solutions, key=lambda s: float(np.linalg.norm(s.q - ref)))
