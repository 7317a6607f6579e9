"""The simulated plant: Pinocchio forward dynamics with the true payload, RK4, saturation."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.model.dynamics import (
    bias_torque,
    forward_dynamics,
    inverse_dynamics,
    motor_torque_limits,
)
from baggage_cell_sim.plant import Plant, resolve_torque_limit

CFG = default_config()
P = CFG.robot
Q0 = np.array([0.0, 0.785, 1.57])
AMP = np.array([0.4, 0.15, 0.3])
OMEGA = np.array([3.0, 4.0, 5.0])


def reference(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Smooth test motion theta = Q0 + A (1 - cos w t): starts at rest."""
    th = Q0 + AMP * (1.0 - np.cos(OMEGA * t))
    return th, AMP * OMEGA * np.sin(OMEGA * t), AMP * OMEGA**2 * np.cos(OMEGA * t)


def open_loop_error(mass: float, dt: float, horizon: float = 0.3) -> float:
    """Max |q - theta_ref| when the plant is driven open loop by the closed-form torque."""
    plant = Plant(mass, Q0, rate_hz=1.0 / dt, torque_limit=(1e5, 1e5, 1e5))
    worst, t = 0.0, 0.0
    for _ in range(int(round(horizon / dt))):
        th, qd, qdd = reference(t + 0.5 * dt)  # torque at the interval midpoint, held
        plant.step(np.asarray(inverse_dynamics(P, th, qd, qdd, mass)), dt)
        t += dt
        worst = max(worst, float(np.max(np.abs(plant.state.q - reference(t)[0]))))
    return worst


@pytest.mark.parametrize("mass", [0.0, 7.5, 15.0])
def test_open_loop_inverse_dynamics_tracks_reference(mass: float) -> None:
    # Pinocchio plant and closed-form inverse dynamics are independent implementations.
    err = open_loop_error(mass, 1e-3)
    assert err < 1e-6
    # second-order convergence of the midpoint-held torque: 10x smaller step, ~100x smaller error
    fine = open_loop_error(mass, 1e-4)
    assert fine < err / 30.0


def test_mass_mismatch_drifts_open_loop() -> None:
    # the same torque with a heavier true bag does not track: the test can fail
    plant = Plant(12.0, Q0, torque_limit=(1e5, 1e5, 1e5))
    tau = np.asarray(inverse_dynamics(P, Q0, np.zeros(3), np.zeros(3), 7.5))
    for _ in range(200):
        plant.step(tau, 1e-3)
    assert np.max(np.abs(plant.state.q - Q0)) > 1e-3


def test_static_hold_and_acceleration_match_closed_form() -> None:
    q = np.array([0.3, 1.0, 0.9])
    qd = np.array([0.5, -0.2, 0.7])
    plant = Plant(5.0, q, qd)
    tau = np.array([100.0, -300.0, 50.0])
    np.testing.assert_allclose(plant.acceleration(q, qd, tau),
                               forward_dynamics(P, q, qd, tau, 5.0), rtol=1e-9, atol=1e-9)
    hold = Plant(5.0, q)
    g = bias_torque(P, q, np.zeros(3), 5.0)
    for _ in range(100):
        hold.step(g, 2e-3)
    assert np.max(np.abs(hold.state.q - q)) < 1e-9
    assert np.max(np.abs(hold.state.qd)) < 1e-9


def test_saturation_clips_at_motor_limit() -> None:
    np.testing.assert_allclose(motor_torque_limits(P), [945.0, 1890.0, 540.0])
    plant = Plant(0.0, Q0)
    res = plant.step([2000.0, -2000.0, 100.0], 1e-3)
    np.testing.assert_allclose(res.tau_applied, [945.0, -1890.0, 100.0])
    assert res.saturated.tolist() == [True, True, False]
    planning = Plant(0.0, Q0, torque_limit="planning")
    np.testing.assert_allclose(planning.saturate([2000.0, 0, 0]).tau_applied, [1134.0, 0, 0])
    custom = Plant(0.0, Q0, torque_limit=(10.0, 20.0, 30.0))
    np.testing.assert_allclose(custom.saturate([-50, 50, 25]).tau_applied, [-10, 20, 25])
    # clipping changes the motion: a saturated command accelerates less than the raw one
    raw = Plant(0.0, Q0, torque_limit=(1e5, 1e5, 1e5))
    raw.step([2000.0, 0.0, 0.0], 1e-3)
    clipped = Plant(0.0, Q0)
    clipped.step([2000.0, 0.0, 0.0], 1e-3)
    assert abs(clipped.state.qd[0]) < abs(raw.state.qd[0])


def test_bad_limits_and_steps_are_refused() -> None:
    with pytest.raises(ValueError, match="torque limit"):
        resolve_torque_limit("huge")
    with pytest.raises(ValueError, match="torque limit"):
        resolve_torque_limit((1.0, -1.0, 1.0))
    with pytest.raises(ValueError, match="duration"):
        Plant(0.0, Q0).step([0, 0, 0], 0.0)


def test_brakes_freeze_the_arm() -> None:
    plant = Plant(7.5, Q0, [0.5, 0.1, -0.2])
    plant.step([0.0, 0.0, 0.0], 1e-2)
    plant.engage_brakes()
    q = plant.state.q
    plant.step([500.0, 500.0, 500.0], 0.1)
    np.testing.assert_array_equal(plant.state.q, q)
    np.testing.assert_array_equal(plant.state.qd, np.zeros(3))
    assert plant.t == pytest.approx(0.11)


def test_payload_change_is_seen_by_the_dynamics() -> None:
    plant = Plant(0.0, Q0)
    g0 = bias_torque(P, Q0, np.zeros(3), 0.0)
    assert np.max(np.abs(plant.acceleration(Q0, np.zeros(3), g0))) < 1e-9
    plant.set_payload(10.0)
    assert plant.payload_mass == 10.0
    np.testing.assert_allclose(plant.acceleration(Q0, np.zeros(3), g0),
                               forward_dynamics(P, Q0, np.zeros(3), g0, 10.0), atol=1e-9)
