"""Closed-form inverse dynamics of the MANUTEC r3 (dissertation ch. 4).

Every function works on plain floats, on NumPy arrays (evaluated element-wise, e.g. one
entry per sample point) and on CasADi SX/MX expressions, so the same equations feed the
NLP, the verification and the simulator.

Joint vectors are indexable by 0, 1, 2 (``q[0]`` is theta_1). Units: rad, rad/s, rad/s^2,
kg, N m at the gear output shaft.

Two forms are implemented independently:

* the full model (4.14)-(4.29) as a function of the payload mass m;
* the decomposition tau = tau0 + m tau1 (4.30)-(4.64) with the two misprints of the
  source corrected (spec section 3.6): Gamma_01 (4.42) carries no payload term, and
  tau_11 (4.49) uses Gamma_14 = 0 instead of Gamma_4.

The tests check that both agree for every state and mass.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from aostp_planner.config import RobotParameters


def _is_symbolic(x: Any) -> bool:
    return isinstance(x, (ca.SX, ca.MX, ca.DM))


def _sin(x: Any) -> Any:
    return ca.sin(x) if _is_symbolic(x) else np.sin(x)


def _cos(x: Any) -> Any:
    return ca.cos(x) if _is_symbolic(x) else np.cos(x)


@dataclass(frozen=True)
class DynamicsTerms:
    """The configuration-dependent coefficients J_kl, Gamma_k, chi_k of (4.14)-(4.16)."""

    J11: Any
    J12: Any
    J13: Any
    J22: Any
    J23: Any
    J33: Any
    G1: Any
    G2: Any
    G3: Any
    G4: Any
    G5: Any
    chi2: Any
    chi3: Any

    def inertial(self, qdd: Any) -> tuple[Any, Any, Any]:
        """M(theta) thetaddot, the acceleration part of (4.14)-(4.16)."""
        a1, a2, a3 = qdd[0], qdd[1], qdd[2]
        return (
            self.J11 * a1 + self.J12 * a2 + self.J13 * a3,
            self.J12 * a1 + self.J22 * a2 + self.J23 * a3,
            self.J13 * a1 + self.J23 * a2 + self.J33 * a3,
        )

    def velocity(self, qd: Any) -> tuple[Any, Any, Any]:
        """Coriolis and centrifugal torques, quadratic in thetadot, of (4.14)-(4.16)."""
        d1, d2, d3 = qd[0], qd[1], qd[2]
        return (
            -2.0 * self.G1 * d1 * d2 - 2.0 * self.G2 * d1 * d3
            - self.G3 * d2 * d2 - self.G4 * (2.0 * d2 * d3 + d3 * d3),
            self.G1 * d1 * d1 - self.G5 * (2.0 * d2 * d3 + d3 * d3),
            self.G2 * d1 * d1 + self.G5 * d2 * d2,
        )

    def torque(self, qd: Any, qdd: Any, velocity_scale: Any = 1.0) -> tuple[Any, Any, Any]:
        """(4.14)-(4.16): torques from velocities qd and accelerations qdd.

        ``velocity_scale`` multiplies the quadratic velocity part: with qd = theta'_e(s) and
        velocity_scale = beta(s) this is the torque along a path without sqrt(beta).
        """
        inertial = self.inertial(qdd)
        velocity = self.velocity(qd)
        gravity = (0.0, -self.chi2, -self.chi3)
        return tuple(  # type: ignore[return-value]
            inertial[i] + velocity_scale * velocity[i] + gravity[i] for i in range(3)
        )

    def mass_matrix(self) -> tuple[tuple[Any, Any, Any], ...]:
        """M(theta) of (4.66) as nested tuples (rows)."""
        return (
            (self.J11, self.J12, self.J13),
            (self.J12, self.J22, self.J23),
            (self.J13, self.J23, self.J33),
        )


def _link_constants(p: RobotParameters) -> dict[str, float]:
    """Mass-independent products that appear repeatedly in (4.17)-(4.29)."""
    s2x, _, s2z = p.s2
    s3x, _, s3z = p.s3
    return {
        "c12_2": p.I_A2.xz - s3x * p.a3 * p.m_G3 - s2x * s2z * p.m_G2,
        "c12_3": p.I_A3.xz - s3x * s3z * p.m_G3,
        "c3": s3z * p.a3 * p.m_G3,
        "d2": p.I_A2.zz - p.I_A2.yy - s2z**2 * p.m_G2 - p.a3**2 * p.m_G3,
        "d3": p.I_A3.zz - p.I_A3.yy - s3z**2 * p.m_G3,
    }


def _trig(q: Any) -> tuple[Any, Any, Any, Any, Any, Any]:
    """(sin q2, cos q2, sin q3, cos q3, sin(q2+q3), cos(q2+q3))."""
    return (_sin(q[1]), _cos(q[1]), _sin(q[2]), _cos(q[2]), _sin(q[1] + q[2]),
            _cos(q[1] + q[2]))


def full_terms(p: RobotParameters, q: Any, m: Any) -> DynamicsTerms:
    """(4.17)-(4.29): the coefficients of the full model for payload mass m [kg]."""
    s2, c2, s3, c3, s23, c23 = _trig(q)
    s2x, _, s2z = p.s2
    s3x, _, s3z = p.s3
    a3, a4, g = p.a3, p.a4, p.g
    k = _link_constants(p)
    arm = a3 * s2 + a4 * s23
    J11 = (
        p.I_A1 + p.rho[0] ** 2 * p.I_R[0] + s3x**2 * p.m_G3 + s2x**2 * p.m_G2
        + p.I_A2.zz * c2 * c2 + p.I_A2.yy * s2 * s2
        + p.I_A3.zz * c23 * c23 + p.I_A3.yy * s23 * s23
        + s2z**2 * p.m_G2 * s2 * s2
        + p.m_G3 * (a3 * s2 + s3z * s23) ** 2
        + m * arm * arm
    )
    J12 = k["c12_2"] * c2 + k["c12_3"] * c23
    J13 = k["c12_3"] * c23
    J22 = (
        p.I_A3.xx + p.I_A2.xx + p.rho[1] ** 2 * p.I_R[1] + s2z**2 * p.m_G2
        + (s3z**2 + a3**2) * p.m_G3 + (a4**2 + a3**2) * m
        + 2.0 * (k["c3"] + a4 * a3 * m) * c3
    )
    J23 = (
        p.I_A3.xx + p.rho[2] * p.I_R[2] + s3z**2 * p.m_G3 + a4**2 * m
        + (k["c3"] + a4 * a3 * m) * c3
    )
    J33 = p.I_A3.xx + p.rho[2] ** 2 * p.I_R[2] + s3z**2 * p.m_G3 + a4**2 * m
    G1 = (
        (k["d2"] - a3**2 * m) * c2 * s2
        - (k["c3"] + a4 * a3 * m) * (c23 * s2 + c2 * s23)
        + (k["d3"] - a4**2 * m) * c23 * s23
    )
    G2 = -(k["c3"] + a4 * a3 * m) * c23 * s2 + (k["d3"] - a4**2 * m) * c23 * s23
    G3 = k["c12_2"] * s2 + k["c12_3"] * s23
    G4 = k["c12_3"] * s23
    G5 = (k["c3"] + a4 * a3 * m) * s3
    chi2 = s2z * s2 * p.m_G2 * g + (s3z * s23 + a3 * s2) * p.m_G3 * g + (a4 * s23 + a3 * s2) * m * g
    chi3 = s3z * s23 * p.m_G3 * g + a4 * s23 * m * g
    return DynamicsTerms(J11, J12, J13, J22, J23, J33, G1, G2, G3, G4, G5, chi2, chi3)


def mass_free_terms(p: RobotParameters, q: Any, trig: tuple | None = None) -> DynamicsTerms:
    """(4.36)-(4.48): the coefficients of tau0, Gamma_01 corrected (spec 3.6 item 1)."""
    s2, c2, s3, c3, s23, c23 = trig if trig is not None else _trig(q)
    s2x, _, s2z = p.s2
    s3x, _, s3z = p.s3
    a3, g = p.a3, p.g
    k = _link_constants(p)
    J11 = (
        p.I_A1 + p.rho[0] ** 2 * p.I_R[0] + s3x**2 * p.m_G3 + s2x**2 * p.m_G2
        + p.I_A2.zz * c2 * c2 + p.I_A2.yy * s2 * s2
        + p.I_A3.zz * c23 * c23 + p.I_A3.yy * s23 * s23
        + s2z**2 * p.m_G2 * s2 * s2
        + p.m_G3 * (a3 * s2 + s3z * s23) ** 2
    )
    J12 = k["c12_2"] * c2 + k["c12_3"] * c23
    J13 = k["c12_3"] * c23
    J22 = (
        p.I_A3.xx + p.I_A2.xx + p.rho[1] ** 2 * p.I_R[1] + s2z**2 * p.m_G2
        + (s3z**2 + a3**2) * p.m_G3 + 2.0 * k["c3"] * c3
    )
    J23 = p.I_A3.xx + p.rho[2] * p.I_R[2] + s3z**2 * p.m_G3 + k["c3"] * c3
    J33 = p.I_A3.xx + p.rho[2] ** 2 * p.I_R[2] + s3z**2 * p.m_G3
    # (4.42) as printed ends in "- a_3^2 m": a payload term cannot belong to tau0. Dropped.
    G1 = k["d2"] * c2 * s2 - k["c3"] * (c23 * s2 + c2 * s23) + k["d3"] * c23 * s23
    G2 = -k["c3"] * c23 * s2 + k["d3"] * c23 * s23
    G3 = k["c12_2"] * s2 + k["c12_3"] * s23
    G4 = k["c12_3"] * s23
    G5 = k["c3"] * s3
    chi2 = s2z * s2 * p.m_G2 * g + (s3z * s23 + a3 * s2) * p.m_G3 * g
    chi3 = s3z * s23 * p.m_G3 * g
    return DynamicsTerms(J11, J12, J13, J22, J23, J33, G1, G2, G3, G4, G5, chi2, chi3)


def mass_coefficient_terms(p: RobotParameters, q: Any,
                           trig: tuple | None = None) -> DynamicsTerms:
    """(4.52)-(4.64): the coefficients of tau1 (Gamma_13 = Gamma_14 = 0, J_112 = J_113 = 0).

    (4.49) as printed uses Gamma_4 where Gamma_14 = 0 belongs (spec 3.6 item 2).
    """
    s2, c2, s3, c3, s23, c23 = trig if trig is not None else _trig(q)
    a3, a4, g = p.a3, p.a4, p.g
    zero = 0.0 * s2
    arm = a3 * s2 + a4 * s23
    return DynamicsTerms(
        J11=arm * arm,
        J12=zero,
        J13=zero,
        J22=a4**2 + a3**2 + 2.0 * a4 * a3 * c3,
        J23=a4**2 + a4 * a3 * c3,
        J33=a4**2 + zero,
        G1=-(a3**2) * c2 * s2 - a4 * a3 * (c23 * s2 + c2 * s23) - a4**2 * c23 * s23,
        G2=-a4 * a3 * c23 * s2 - a4**2 * c23 * s23,
        G3=zero,
        G4=zero,
        G5=a4 * a3 * s3,
        chi2=(a4 * s23 + a3 * s2) * g,
        chi3=a4 * s23 * g,
    )


def _stack(values: tuple[Any, Any, Any]) -> Any:
    if any(_is_symbolic(v) for v in values):
        return ca.vertcat(*values)
    return np.stack(np.broadcast_arrays(*values))


def inverse_dynamics(p: RobotParameters, q: Any, qd: Any, qdd: Any, m: Any) -> Any:
    """tau = F(theta, thetadot, thetaddot; m) by the full model (4.14)-(4.29) [N m].

    NumPy inputs of shape (3,) or (3, N) give an array of the same shape.
    """
    return _stack(full_terms(p, q, m).torque(qd, qdd))


def torque_split(p: RobotParameters, q: Any, qd: Any, qdd: Any,
                 trig: tuple | None = None) -> tuple[Any, Any]:
    """(tau0, tau1) of tau = tau0 + m tau1, (4.30)-(4.64) [N m, N m/kg].

    ``trig``: (sin q2, cos q2, sin q3, cos q3, sin(q2+q3), cos(q2+q3)) if already known.
    """
    trig = trig if trig is not None else _trig(q)
    tau0 = _stack(mass_free_terms(p, q, trig).torque(qd, qdd))
    tau1 = _stack(mass_coefficient_terms(p, q, trig).torque(qd, qdd))
    return tau0, tau1


def mass_matrix(p: RobotParameters, q: Any, m: Any) -> np.ndarray:
    """M(theta) of (4.66) for payload m [kg m^2] (NumPy, q of shape (3,))."""
    return np.array(full_terms(p, q, m).mass_matrix(), dtype=float)


def bias_torque(p: RobotParameters, q: Any, qd: Any, m: Any) -> np.ndarray:
    """h(theta, thetadot) of (4.67): Coriolis, centrifugal and gravity torques [N m]."""
    zero = np.zeros(3)
    return np.asarray(inverse_dynamics(p, q, qd, zero, m), dtype=float)


def forward_dynamics(p: RobotParameters, q: Any, qd: Any, tau: Any, m: float) -> np.ndarray:
    """thetaddot = M^-1 (tau - h) for payload m [rad/s^2] (NumPy)."""
    rhs = np.asarray(tau, dtype=float) - bias_torque(p, q, qd, m)
    return np.linalg.solve(mass_matrix(p, q, m), rhs)


def motor_torque_limits(p: RobotParameters, u_max: float | None = None) -> np.ndarray:
    """|rho_i V_i| u_max per joint (5.6) [N m]: the torque each motor can apply at the voltage
    limit ``u_max`` [V] (default the robot's). With the printed parameters 945/1890/540 N m;
    joint 1's planning limit tau_max (1134 N m) lies above its motor's, so whatever is to be
    executed by the simulated controller is planned or checked against
    min(tau_max, motor_torque_limits) (the empty return, pure-time references, the plant)."""
    volts = p.u_max if u_max is None else u_max
    return np.abs(np.asarray(p.tau_per_volt, dtype=float)) * float(volts)


def motor_voltage(p: RobotParameters, tau: Any) -> Any:
    """u_i = tau_i / (rho_i V_i) (5.6) [V]; tau of shape (3,) or (3, N)."""
    k = p.tau_per_volt
    if _is_symbolic(tau):
        return ca.vertcat(tau[0] / k[0], tau[1] / k[1], tau[2] / k[2])
    return np.asarray(tau) / np.reshape(np.asarray(k), (3,) + (1,) * (np.ndim(tau) - 1))
