"""Pinocchio model of the MANUTEC r3 versus the closed form (4.14)-(4.29) and (3.5)-(3.7)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from aostp_planner.config import default_config
from aostp_planner.errors import InputError
from aostp_planner.model import dynamics as dyn
from aostp_planner.model import kinematics as kin
from aostp_planner.model import pinocchio_model as pm

P = default_config().robot
N = 200


def _states(seed: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (N, 3))
    qd = rng.uniform(-5.0, 5.0, (N, 3))
    qdd = rng.uniform(-20.0, 20.0, (N, 3))
    m = rng.uniform(0.0, 15.0, N)
    m[:2] = (0.0, 15.0)
    return q, qd, qdd, m


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1.0))


@pytest.fixture(scope="module")
def robot() -> pm.R3Model:
    return pm.build_model(P, 0.0)


def test_rnea_with_coupling_equals_closed_form(robot: pm.R3Model) -> None:
    q, qd, qdd, m = _states(10)
    worst = 0.0
    for k in range(N):
        pm.set_payload(robot, m[k])
        tau = pm.rnea_torque(robot, q[k], qd[k], qdd[k])
        worst = max(worst, _rel(tau, dyn.inverse_dynamics(P, q[k], qd[k], qdd[k], m[k])))
    assert worst < 1e-9


def test_explicit_rotor_coupling_is_needed(robot: pm.R3Model) -> None:
    """Plain RNEA (armature only) misses rho_3 I_R3 in J23 (4.21) by far more than 1e-9."""
    pm.set_payload(robot, 7.5)
    q, qd, qdd = np.array([0.1, 0.8, 1.5]), np.zeros(3), np.array([0.0, 0.0, 10.0])
    plain = np.array(pin.rnea(robot.model, robot.data, q, qd, qdd))
    closed = dyn.inverse_dynamics(P, q, qd, qdd, 7.5)
    assert plain[1] - closed[1] == pytest.approx(-P.rho[2] * P.I_R[2] * 10.0, rel=1e-9)
    assert _rel(plain, closed) > 1e-6
    np.testing.assert_allclose(robot.coupling[1, 2], P.rho[2] * P.I_R[2])


def test_crba_plus_coupling_equals_closed_form_mass_matrix(robot: pm.R3Model) -> None:
    q, _, _, m = _states(11)
    for k in range(N):
        pm.set_payload(robot, m[k])
        M = pm.mass_matrix(robot, q[k])
        assert _rel(M, dyn.mass_matrix(P, q[k], m[k])) < 1e-12
        np.testing.assert_array_equal(M, M.T)


def test_bias_torque_equals_closed_form(robot: pm.R3Model) -> None:
    q, qd, _, m = _states(12)
    for k in range(50):
        pm.set_payload(robot, m[k])
        h = pm.bias_torque(robot, q[k], qd[k])
        assert _rel(h, dyn.bias_torque(P, q[k], qd[k], m[k])) < 1e-9


def test_forward_dynamics_equals_closed_form_and_aba(robot: pm.R3Model) -> None:
    q, qd, qdd, m = _states(13)
    rng = np.random.default_rng(14)
    for k in range(N):
        pm.set_payload(robot, m[k])
        tau = rng.uniform(-500.0, 500.0, 3)
        ref = dyn.forward_dynamics(P, q[k], qd[k], tau, m[k])
        assert _rel(pm.forward_dynamics(robot, q[k], qd[k], tau), ref) < 1e-9
        # ABA (an independent Pinocchio algorithm) with the exact coupling correction
        minv = pin.computeMinverse(robot.model, robot.data, q[k])
        minv = np.triu(minv) + np.triu(minv, 1).T
        a0 = pm.aba_uncoupled(robot, q[k], qd[k], tau)
        assert _rel(np.linalg.solve(np.eye(3) + minv @ robot.coupling, a0), ref) < 1e-9
        # round trip through the inverse dynamics
        acc = pm.forward_dynamics(
            robot, q[k], qd[k], dyn.inverse_dynamics(P, q[k], qd[k], qdd[k], m[k])
        )
        assert _rel(acc, qdd[k]) < 1e-9
    # without the coupling ABA is measurably different
    tau = np.array([0.0, 300.0, 100.0])
    assert (
        _rel(
            pm.aba_uncoupled(robot, q[0], qd[0], tau), pm.forward_dynamics(robot, q[0], qd[0], tau)
        )
        > 1e-6
    )


def test_tcp_placement_equals_forward_kinematics(robot: pm.R3Model) -> None:
    q, _, _, _ = _states(15)
    for k in range(N):
        placement = pm.tcp_placement(robot, q[k])
        np.testing.assert_allclose(placement.translation, kin.tcp_position(P, q[k]), atol=1e-14)
        # z axis of the TCP frame points along arm 3: (sin(q2+q3) c1, sin(q2+q3) s1, cos(q2+q3))
        s23, c23 = np.sin(q[k, 1] + q[k, 2]), np.cos(q[k, 1] + q[k, 2])
        axis = np.array([s23 * np.cos(q[k, 0]), s23 * np.sin(q[k, 0]), c23])
        np.testing.assert_allclose(placement.rotation[:, 2], axis, atol=1e-14)


def test_kinetic_and_potential_energy(robot: pm.R3Model) -> None:
    """Pinocchio energies vs 1/2 qd^T M qd (4.3) and U with chi_k = -dU/dq_k (4.28), (4.29)."""
    q, qd, _, m = _states(16)
    zero = np.zeros(3)
    h = 1e-6
    for k in range(30):
        pm.set_payload(robot, m[k])
        ke = pin.computeKineticEnergy(robot.model, robot.data, q[k], qd[k])  # incl. armature
        ke += qd[k, 1] * qd[k, 2] * robot.coupling[1, 2]
        assert ke == pytest.approx(0.5 * qd[k] @ dyn.mass_matrix(P, q[k], m[k]) @ qd[k], rel=1e-12)
        dU = [
            (
                pin.computePotentialEnergy(robot.model, robot.data, q[k] + h * e)
                - pin.computePotentialEnergy(robot.model, robot.data, q[k] - h * e)
            )
            / (2 * h)
            for e in np.eye(3)
        ]
        # at rest tau = -chi = dU/dq
        np.testing.assert_allclose(dU, dyn.inverse_dynamics(P, q[k], zero, zero, m[k]), atol=1e-6)


def test_set_payload_matches_fresh_build() -> None:
    updated = pm.build_model(P, 0.0)
    pm.set_payload(updated, 12.0)
    pm.set_payload(updated, 3.25)
    fresh = pm.build_model(P, 3.25)
    q, qd, qdd = np.array([0.4, -1.1, 2.0]), np.array([1.0, -2.0, 0.5]), np.array([3.0, 1.0, -4.0])
    np.testing.assert_array_equal(
        pm.rnea_torque(updated, q, qd, qdd), pm.rnea_torque(fresh, q, qd, qdd)
    )
    assert updated.payload_mass == 3.25
    assert updated.model.inertias[3].mass == pytest.approx(P.m_G3 + 3.25)
    with pytest.raises(InputError):
        pm.set_payload(updated, -1.0)
    with pytest.raises(InputError):
        pm.build_model(P, float("nan"))
