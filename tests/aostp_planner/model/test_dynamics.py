"""Closed-form dynamics (4.14)-(4.67): decomposition, Lagrange structure, gravity, CasADi."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.model import dynamics as dyn

P = default_config().robot
THETA_0 = np.array(default_config().problem.nominal.theta_0)


def _random_states(n: int, seed: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (3, n))
    qd = rng.uniform(-5.0, 5.0, (3, n))
    qdd = rng.uniform(-20.0, 20.0, (3, n))
    m = rng.uniform(0.0, 15.0, n)
    m[:2] = (0.0, 15.0)
    return q, qd, qdd, m


def _potential(q: np.ndarray, m: float) -> float:
    """U = g sum(mass * height) from the COM positions (frames of ch. 3), independent of chi."""
    s2x, _, s2z = P.s2
    s3x, _, s3z = P.s3
    h2 = s2z * np.cos(q[1])
    h3 = P.a3 * np.cos(q[1]) + s3z * np.cos(q[1] + q[2])
    h_tcp = P.a3 * np.cos(q[1]) + P.a4 * np.cos(q[1] + q[2])
    return P.g * (P.m_G2 * h2 + P.m_G3 * h3 + m * h_tcp)


def test_decomposition_matches_full_model() -> None:
    q, qd, qdd, m = _random_states(200, seed=1)
    full = dyn.inverse_dynamics(P, q, qd, qdd, m)
    tau0, tau1 = dyn.torque_split(P, q, qd, qdd)
    assert full.shape == tau0.shape == tau1.shape == (3, 200)
    scale = np.max(np.abs(full), axis=0)
    err = np.max(np.abs(tau0 + m * tau1 - full), axis=0) / scale
    assert np.max(err) < 1e-12


def test_full_model_is_affine_in_mass() -> None:
    q, qd, qdd, m = _random_states(50, seed=2)
    t0 = dyn.inverse_dynamics(P, q, qd, qdd, 0.0)
    t1 = dyn.inverse_dynamics(P, q, qd, qdd, 1.0) - t0
    tau0, tau1 = dyn.torque_split(P, q, qd, qdd)
    np.testing.assert_allclose(tau0, t0, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(tau1, t1, rtol=1e-10, atol=1e-9)


@pytest.mark.parametrize("m", [0.0, 7.5, 15.0])
def test_christoffel_relations(m: float) -> None:
    """Gamma_1 = -1/2 dJ11/dq2, Gamma_2 = -1/2 dJ11/dq3, Gamma_3 = -dJ12/dq2,
    Gamma_4 = -dJ13/dq3, Gamma_5 = -1/2 dJ22/dq3 (central differences)."""
    rng = np.random.default_rng(3)
    h = 1e-6
    e2, e3 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    for q in rng.uniform(-np.pi, np.pi, (30, 3)):
        t = dyn.full_terms(P, q, m)

        def d(name: str, e: np.ndarray, q: np.ndarray = q) -> float:
            plus = getattr(dyn.full_terms(P, q + h * e, m), name)
            minus = getattr(dyn.full_terms(P, q - h * e, m), name)
            return (plus - minus) / (2.0 * h)

        assert t.G1 == pytest.approx(-0.5 * d("J11", e2), abs=1e-6)
        assert t.G2 == pytest.approx(-0.5 * d("J11", e3), abs=1e-6)
        assert t.G3 == pytest.approx(-d("J12", e2), abs=1e-6)
        assert t.G4 == pytest.approx(-d("J13", e3), abs=1e-6)
        assert t.G5 == pytest.approx(-0.5 * d("J22", e3), abs=1e-6)


def test_inverse_dynamics_equals_lagrange_equations() -> None:
    """tau = M qdd + dM/dt qd - 1/2 d(qd^T M qd)/dq + dU/dq with M, U differentiated numerically."""
    rng = np.random.default_rng(4)
    h = 1e-6
    for _ in range(30):
        q = rng.uniform(-np.pi, np.pi, 3)
        qd = rng.uniform(-3.0, 3.0, 3)
        qdd = rng.uniform(-10.0, 10.0, 3)
        m = rng.uniform(0.0, 15.0)
        dM = [
            (dyn.mass_matrix(P, q + h * e, m) - dyn.mass_matrix(P, q - h * e, m)) / (2 * h)
            for e in np.eye(3)
        ]
        dU = np.array(
            [(_potential(q + h * e, m) - _potential(q - h * e, m)) / (2 * h) for e in np.eye(3)]
        )
        mdot = sum(dM[k] * qd[k] for k in range(3))
        dT = np.array([0.5 * qd @ dM[k] @ qd for k in range(3)])
        tau = dyn.mass_matrix(P, q, m) @ qdd + mdot @ qd - dT + dU
        np.testing.assert_allclose(dyn.inverse_dynamics(P, q, qd, qdd, m), tau, atol=1e-5)


def test_mass_matrix_symmetric_positive_definite() -> None:
    q, _, _, m = _random_states(200, seed=5)
    for k in range(q.shape[1]):
        M = dyn.mass_matrix(P, q[:, k], m[k])
        np.testing.assert_array_equal(M, M.T)
        assert np.min(np.linalg.eigvalsh(M)) > 0.0


def test_static_gravity_torque_at_pickup() -> None:
    m = 7.5
    zero = np.zeros(3)
    tau = dyn.inverse_dynamics(P, THETA_0, zero, zero, m)
    h = 1e-6
    e2 = np.array([0.0, 1.0, 0.0])
    chi2 = -(_potential(THETA_0 + h * e2, m) - _potential(THETA_0 - h * e2, m)) / (2 * h)
    assert chi2 == pytest.approx(451.0, abs=1.0)
    assert tau[1] == pytest.approx(-chi2, rel=1e-8)
    assert tau[0] == 0.0
    np.testing.assert_allclose(dyn.bias_torque(P, THETA_0, zero, m), tau)


def test_forward_dynamics_inverts_inverse_dynamics() -> None:
    q, qd, qdd, m = _random_states(50, seed=6)
    for k in range(50):
        tau = dyn.inverse_dynamics(P, q[:, k], qd[:, k], qdd[:, k], m[k])
        acc = dyn.forward_dynamics(P, q[:, k], qd[:, k], tau, m[k])
        np.testing.assert_allclose(acc, qdd[:, k], rtol=1e-10, atol=1e-10)


def test_casadi_matches_numpy() -> None:
    q, qd, qdd, m = (ca.SX.sym(n, 3) for n in ("q", "qd", "qdd", "m"))
    mass = m[0]
    tau0, tau1 = dyn.torque_split(P, q, qd, qdd)
    f = ca.Function("f", [q, qd, qdd, m], [dyn.inverse_dynamics(P, q, qd, qdd, mass), tau0, tau1])
    qn, qdn, qddn, mn = _random_states(20, seed=7)
    for k in range(20):
        out = f(qn[:, k], qdn[:, k], qddn[:, k], [mn[k], 0.0, 0.0])
        ref = (
            dyn.inverse_dynamics(P, qn[:, k], qdn[:, k], qddn[:, k], mn[k]),
            *dyn.torque_split(P, qn[:, k], qdn[:, k], qddn[:, k]),
        )
        for a, b in zip(out, ref, strict=True):
            np.testing.assert_allclose(np.asarray(a).ravel(), b, rtol=1e-13, atol=1e-10)


def test_motor_voltage_units() -> None:
    k = np.array(P.tau_per_volt)  # rho V [N m / V]
    np.testing.assert_allclose(k, [126.0, -252.0, -72.0])
    u = dyn.motor_voltage(P, np.array([126.0, -252.0, -72.0]))
    np.testing.assert_allclose(u, [1.0, 1.0, 1.0])
    tau = np.outer(k, [P.u_max, -P.u_max, 0.0])  # (3, N)
    np.testing.assert_allclose(dyn.motor_voltage(P, tau), np.outer([1, 1, 1], [7.5, -7.5, 0.0]))
    s = ca.SX.sym("tau", 3)
    g = ca.Function("u", [s], [dyn.motor_voltage(P, s)])
    np.testing.assert_allclose(np.asarray(g([252.0, 252.0, 36.0])).ravel(), [2.0, -1.0, -0.5])
