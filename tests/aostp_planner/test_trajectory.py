"""Time law, sampling and verification of planned trajectories (ch. 6.2, 7)."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.model.dynamics import inverse_dynamics
from aostp_planner.solve import Solution


def test_time_table_matches_an_independent_integration(deterministic: Solution) -> None:
    """t_f from the trajectory's table equals a dense trapezoid in v, s = v (2 - v)."""
    traj = deterministic.trajectory
    v = np.linspace(0.0, 1.0, 400_001)
    s = v * (2 - v)
    beta = traj.basis.evaluate(s) @ traj.gamma_beta
    with np.errstate(divide="ignore", invalid="ignore"):
        integrand = 2.0 * (1.0 - v) / np.sqrt(beta)
    integrand[-1] = 2.0 / np.sqrt(-(traj.basis.evaluate(1.0, 1) @ traj.gamma_beta)[0])
    reference = np.trapezoid(integrand, v)
    assert traj.duration == pytest.approx(reference, rel=1e-8)
    assert traj.duration == pytest.approx(deterministic.duration, rel=1e-8)


def test_path_parameter_inverts_the_time_law(deterministic: Solution) -> None:
    traj = deterministic.trajectory
    s = np.linspace(0.0, 1.0, 101)
    # time at s by integrating on the table's own rule: compare round trip through kinematics
    t = np.linspace(0.0, traj.t_end, 2001)
    s_t = traj.path_parameter(t)
    assert s_t[0] == 0.0 and s_t[-1] == pytest.approx(1.0, abs=1e-12)
    assert np.all(np.diff(s_t) > 0.0)
    # ds/dt = sqrt(beta(s)) by central differences
    h = 1e-6
    inner = t[1:-1]
    dsdt = (traj.path_parameter(inner + h) - traj.path_parameter(inner - h)) / (2 * h)
    beta = traj.basis.evaluate(traj.path_parameter(inner)) @ traj.gamma_beta
    np.testing.assert_allclose(dsdt, np.sqrt(beta), rtol=1e-6, atol=1e-6)
    assert len(s) == 101


def test_velocity_and_acceleration_are_time_derivatives(deterministic: Solution) -> None:
    traj = deterministic.trajectory
    t = np.linspace(0.01, traj.t_end - 0.01, 57)
    h = 1e-5
    th_p, qd_p, _ = traj.kinematic_state(t + h)
    th_m, qd_m, _ = traj.kinematic_state(t - h)
    _, qd, qdd = traj.kinematic_state(t)
    np.testing.assert_allclose(qd, (th_p - th_m) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(qdd, (qd_p - qd_m) / (2 * h), atol=2e-4)


def test_end_conditions(deterministic: Solution, solver) -> None:
    traj = deterministic.trajectory
    nominal = solver.config.problem.nominal
    th, qd, _ = traj.kinematic_state(np.array([0.0, traj.t_end]))
    np.testing.assert_allclose(th[:, 0], nominal.theta_0, atol=1e-14)
    np.testing.assert_allclose(th[:, 1], nominal.theta_f, atol=1e-12)
    np.testing.assert_allclose(qd, 0.0, atol=1e-12)


def test_sampled_torque_is_the_inverse_dynamics(deterministic: Solution, solver) -> None:
    traj = deterministic.trajectory
    t = np.linspace(0.0, traj.t_end, 11)
    sample = traj.sample(t, 7.5)
    tau = inverse_dynamics(solver.config.robot, sample["theta"], sample["thetadot"],
                           sample["thetaddot"], 7.5)
    np.testing.assert_allclose(sample["tau"], tau, rtol=1e-12, atol=1e-9)
    rho_v = np.array(solver.config.robot.tau_per_volt)[:, None]
    # sample() takes tau0 + m tau1, inverse_dynamics the full model: equal to the rounding of
    # O(100 N m) terms, so a voltage near zero needs an absolute tolerance (observed 3e-16 V;
    # 1e-11 V is below the 1e-9 N m above over the smallest |rho V|, 72 N m/V)
    np.testing.assert_allclose(sample["u"], tau / rho_v, rtol=1e-12, atol=1e-11)


def test_verification_detects_doctored_limits(deterministic: Solution, solver) -> None:
    traj = deterministic.trajectory
    assert traj.verify((7.5, 7.5)).ok
    tight = solver.config.with_limits(thetadot_max=(2.0, 1.5, 5.2))
    doctored = type(traj)(traj.gamma_beta, traj.gamma_theta, config=tight)
    report = doctored.verify((7.5, 7.5))
    assert not report.ok
    assert report.by_kind["thetadot"] == pytest.approx(0.5, rel=1e-3)  # 3.0 against 2.0
