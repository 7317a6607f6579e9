"""Payload-mass estimator against a closed-loop simulation of the MANUTEC r3.

The true motion follows the robust scenario-5 reference (7.5 kg / 2.5 kg) from the AOSTP
solver; the plant is the closed-form forward dynamics with the true mass, integrated by RK4 at
1 kHz under computed-torque PD + feed-forward (planned for 7.5 kg, gains of (5.24)-(5.27)).
The estimator only sees encoder angles, tachometer velocities and the commanded torques; the
plant receives the commanded torques plus actuator noise.
"""

from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import numpy as np
import pytest

from aostp_common.config_schema import ConfigError
from aostp_estimator.config import (
    SensorConfig,
    default_estimator_config,
    load_estimator_config,
    parse_config,
)
from aostp_estimator.mass_estimator import PayloadMassEstimator
from aostp_planner.config import default_config
from aostp_planner.model.dynamics import forward_dynamics, inverse_dynamics, mass_matrix
from baggage_cell_sim.measurement import MeasurementSimulator, SensorReading, quantise

ROBOT = default_config().robot
KP = np.full(3, 34.08)
KD = np.array([0.89, 1.12, 1.34])
M_PLAN = 7.5
T_1 = 0.2
DT = 1e-3


class _SyntheticMotion:
    """Fallback smooth motion (only if the solver is unavailable): q = q0 + A (1 - cos w t)."""

    q0 = np.array([0.0, 0.785, 1.57])
    amp = np.array([0.4, -0.1, 0.5])
    w = 4.0

    def kinematic_state(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        c, s = np.cos(self.w * t), np.sin(self.w * t)
        a = self.amp[:, None]
        return (self.q0[:, None] + a * (1 - c), a * self.w * s, a * self.w**2 * c)


@lru_cache(maxsize=1)
def _reference():
    """The robust stage-0 trajectory theta_0R (7.5 kg, sigma 2.5 kg) from the real solver."""
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    solution = solver.solve(solver.stage0_input(solver.config.mass_model(7.5, 2.5)))
    assert solution.success
    return solution.trajectory


@pytest.fixture(scope="module")
def reference():
    return _reference()


ZERO_NOISE = SensorConfig((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def simulate(reference, m_true: float, seed: int, sensors: SensorConfig | None = None,
             t_end: float = T_1, dt: float = DT) -> list[SensorReading]:
    """Closed loop at 1/dt Hz; returns what the estimator receives at each sample."""
    sim = MeasurementSimulator(sensors, seed=seed)
    n = int(round(t_end / dt))
    ts = np.arange(n + 1) * dt
    q_ref, qd_ref, qdd_ref = reference.kinematic_state(ts)
    x = np.concatenate([q_ref[:, 0], qd_ref[:, 0]])
    readings = []
    for k in range(n + 1):
        q_meas, qd_meas = sim.measure(x[:3], x[3:])
        e = q_meas - q_ref[:, k]
        e_dot = qd_meas - qd_ref[:, k]
        tau_ff = inverse_dynamics(ROBOT, q_ref[:, k], qd_ref[:, k], qdd_ref[:, k], M_PLAN)
        tau = tau_ff + mass_matrix(ROBOT, q_ref[:, k], M_PLAN) @ (-KP * e - KD * e_dot)
        readings.append(SensorReading(float(ts[k]), q_meas, qd_meas, tau))
        if k == n:
            break
        tau_true = sim.actuate(tau)

        def f(state, tau_true=tau_true):
            acc = forward_dynamics(ROBOT, state[:3], state[3:], tau_true, m_true)
            return np.concatenate([state[3:], acc])

        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return readings


@lru_cache(maxsize=64)
def _cached_run(m_true: float, seed: int) -> tuple[SensorReading, ...]:
    return tuple(simulate(_reference(), m_true, seed))


def feed(readings, estimator: PayloadMassEstimator | None = None) -> PayloadMassEstimator:
    est = estimator if estimator is not None else PayloadMassEstimator()
    for r in readings:
        est.update(r.t, r.q, r.qd, r.tau_applied)
    return est


# -- estimate at t_1 -----------------------------------------------------------------------
@pytest.mark.parametrize(("m_true", "seed"), [(3.0, 11), (7.5, 12), (12.0, 13)])
def test_estimate_at_t1_within_three_standard_errors(reference, m_true, seed):
    readings = _cached_run(m_true, seed)
    assert readings[-1].t == pytest.approx(T_1)
    est = feed(readings).estimate()
    print(f"m={m_true} seed={seed}: mean={est.mean:.4f} se={est.standard_error:.4f} "
          f"se_rls={est.standard_error_rls:.4f} s2={est.residual_variance:.3f} "
          f"equations={est.equations}")
    assert est.valid, est.reason
    assert est.samples == 201 and est.rejected == 0
    assert est.equations == 201 - 40            # window 41: N-1 samples before the first
    assert abs(est.mean - m_true) < 3.0 * est.standard_error
    # plausibly small, of the order of the dissertation's sigma_1 grid (0.02-0.06 kg)
    assert 0.005 < est.standard_error < 0.06
    assert 0.3 < est.residual_variance < 3.0    # the noise model is about right


def test_standard_error_matches_monte_carlo_spread(reference):
    estimates = [feed(_cached_run(7.5, seed)).estimate() for seed in range(24)]
    means = np.array([e.mean for e in estimates])
    ses = np.array([e.standard_error for e in estimates])
    spread = means.std(ddof=1)
    print(f"7.5 kg, 24 seeds: spread={spread:.4f} mean se={ses.mean():.4f} "
          f"bias={means.mean() - 7.5:+.4f}")
    assert 0.55 < spread / ses.mean() < 1.5
    assert abs(means.mean() - 7.5) < 4.0 * ses.mean() / math.sqrt(len(ses)) + 0.005


def test_standard_error_shrinks_with_more_samples(reference):
    readings = _cached_run(7.5, 12)
    est = PayloadMassEstimator()
    ses = []
    for r in readings:
        est.update(r.t, r.q, r.qd, r.tau_applied)
        if round(r.t / DT) in (50, 100, 200):
            ses.append(est.estimate().standard_error)
    assert ses[0] > ses[1] > ses[2]
    assert ses[0] > 1.5 * ses[2]


# -- exactness -----------------------------------------------------------------------------
def test_noise_free_known_acceleration_is_exact(reference):
    ts = np.arange(201) * DT
    q, qd, qdd = reference.kinematic_state(ts)
    tau = inverse_dynamics(ROBOT, q, qd, qdd, 12.0)
    est = PayloadMassEstimator()
    for k in range(ts.size):
        assert est.update_with_acceleration(ts[k], q[:, k], qd[:, k], qdd[:, k], tau[:, k])
    result = est.estimate()
    assert result.valid
    assert abs(result.mean - 12.0) < 1e-6
    assert result.standard_error < 1e-6


def test_noise_free_sensors_through_filter_nearly_exact(reference):
    est = feed(simulate(reference, 12.0, seed=0, sensors=ZERO_NOISE)).estimate()
    # left: the Savitzky-Golay bias and the zero-order hold of the torque inside a window
    assert abs(est.mean - 12.0) < 2e-3, est


# -- robustness ----------------------------------------------------------------------------
def test_nan_and_corrupt_samples_are_ignored_and_counted(reference):
    readings = list(_cached_run(7.5, 12))
    clean = feed(readings).estimate()
    est = PayloadMassEstimator()
    bad = 0
    for k, r in enumerate(readings):
        est.update(r.t, r.q, r.qd, r.tau_applied)
        if k % 25 == 7:                       # interleave corrupt samples
            q_nan = r.q.copy()
            q_nan[1] = np.nan
            assert not est.update(r.t + 1e-4, q_nan, r.qd, r.tau_applied)
            assert not est.update(r.t + 2e-4, r.q, r.qd, np.full(3, np.inf))
            assert not est.update(r.t + 3e-4, r.q, r.qd * 1e9, r.tau_applied)
            assert not est.update(r.t, r.q, r.qd, r.tau_applied)      # time not increasing
            assert not est.update(float("nan"), r.q, r.qd, r.tau_applied)
            bad += 5
    result = est.estimate()
    assert result.rejected == bad
    assert result.samples == clean.samples
    assert result.valid
    assert result.mean == pytest.approx(clean.mean, abs=1e-12)
    assert abs(result.mean - 7.5) < 3.0 * result.standard_error


def test_warm_up_and_too_few_samples_report_the_prior(reference):
    readings = _cached_run(7.5, 12)
    est = PayloadMassEstimator()
    assert est.estimate().reason == "no samples"
    for r in readings[:30]:
        est.update(r.t, r.q, r.qd, r.tau_applied)
    first = est.estimate()
    assert not first.valid and first.reason == "filter warming up"
    assert (first.mean, first.standard_error) == (7.5, 2.5)
    for r in readings[30:50]:
        est.update(r.t, r.q, r.qd, r.tau_applied)
    second = est.estimate()
    assert not second.valid and "regression samples" in second.reason
    assert math.isfinite(second.data_mean)


def test_arm_upright_at_rest_is_not_excited():
    # q2 = q3 = 0: the arm points up, gravity does not load the payload, nothing moves
    est = PayloadMassEstimator()
    sim = MeasurementSimulator(seed=3)
    q = np.zeros(3)
    for k in range(200):
        tau = inverse_dynamics(ROBOT, q, np.zeros(3), np.zeros(3), 5.0)
        q_meas, qd_meas = sim.measure(q, np.zeros(3))
        est.update(k * DT, q_meas, qd_meas, sim.actuate(tau))
    result = est.estimate()
    assert not result.valid
    assert "excitation" in result.reason or "no information" in result.reason
    assert result.mean == 7.5


def test_at_rest_in_a_loaded_pose_gravity_identifies_the_mass():
    # the start pose of the cell: gravity alone (static) identifies m
    est = PayloadMassEstimator()
    sim = MeasurementSimulator(seed=4)
    q = np.array([0.0, 0.785, 1.57])
    tau = inverse_dynamics(ROBOT, q, np.zeros(3), np.zeros(3), 9.0)
    for k in range(200):
        q_meas, qd_meas = sim.measure(q, np.zeros(3))
        est.update(k * DT, q_meas, qd_meas, sim.actuate(tau))
    result = est.estimate()
    assert result.valid
    assert abs(result.mean - 9.0) < 3.0 * result.standard_error


def test_sample_rate_250_hz_with_jitter(reference):
    readings = _cached_run(12.0, 13)[::4]          # 250 Hz JointState
    rng = np.random.default_rng(5)
    cfg = dataclasses.replace(default_estimator_config().mass_estimator, window_samples=11,
                              min_equations=10)
    est = PayloadMassEstimator(cfg)
    for r in readings:
        est.update(r.t + rng.uniform(-1e-5, 1e-5), r.q, r.qd, r.tau_applied)
    result = est.estimate()
    assert est.delay_s == pytest.approx(5 * 4e-3, rel=0.05)
    assert result.valid
    assert abs(result.mean - 12.0) < 3.0 * result.standard_error + 0.02


def test_weighting_prefers_the_quiet_joint(reference):
    # joint 3 torque much noisier than the model says -> WLS with the right noise level wins
    sensors = dataclasses.replace(default_estimator_config().sensors,
                                  torque_noise_std=(0.63, 1.26, 20.0))
    right = dataclasses.replace(default_estimator_config().mass_estimator,
                                torque_std=(0.63, 1.26, 20.0))
    wrong = dataclasses.replace(right, torque_std=(1.0, 1.0, 1.0))
    err_right, err_wrong = [], []
    for seed in range(6):
        readings = simulate(reference, 7.5, seed=200 + seed, sensors=sensors, t_end=0.1)
        err_right.append(feed(readings, PayloadMassEstimator(right)).estimate().mean - 7.5)
        err_wrong.append(feed(readings, PayloadMassEstimator(wrong)).estimate().mean - 7.5)
    assert np.sqrt(np.mean(np.square(err_right))) < np.sqrt(np.mean(np.square(err_wrong)))


def test_instrumental_variables_remove_the_errors_in_variables_bias(reference):
    # short window -> noisy derived acceleration in the regressor -> plain LS biased low
    iv = dataclasses.replace(default_estimator_config().mass_estimator, window_samples=21)
    plain = dataclasses.replace(iv, instrument="none")
    bias_iv, bias_plain = [], []
    for seed in range(12):
        readings = _cached_run(7.5, seed)
        bias_iv.append(feed(readings, PayloadMassEstimator(iv)).estimate().mean - 7.5)
        bias_plain.append(feed(readings, PayloadMassEstimator(plain)).estimate().mean - 7.5)
    print(f"N=21 bias: IV {np.mean(bias_iv):+.4f} kg, plain {np.mean(bias_plain):+.4f} kg")
    assert np.mean(bias_plain) < -0.015
    assert abs(np.mean(bias_iv)) < 0.01


@pytest.mark.parametrize("method", ["hac", "ma"])
def test_correlation_robust_standard_errors_agree_with_rls(reference, method):
    cfg = dataclasses.replace(default_estimator_config().mass_estimator,
                              standard_error_method=method)
    est = feed(_cached_run(7.5, 12), PayloadMassEstimator(cfg)).estimate()
    assert est.valid
    assert est.standard_error != est.standard_error_rls
    assert 0.5 < est.standard_error / est.standard_error_rls < 2.0


# -- measurement simulator -----------------------------------------------------------------
def test_measurement_simulator_noise_and_quantisation():
    sensors = default_estimator_config().sensors
    sim = MeasurementSimulator(seed=1)
    q = np.tile(np.array([[0.1], [0.7], [1.3]]), (1, 20000))
    qd = np.zeros_like(q)
    q_meas, qd_meas = sim.measure(q, qd)
    step = np.asarray(sensors.encoder_resolution)[:, None]
    assert np.all(np.abs(q_meas - q) <= 0.5 * step + 1e-15)
    assert np.allclose(np.round(q_meas / step) * step, q_meas)
    assert np.allclose(qd_meas.std(axis=1), sensors.velocity_noise_std, rtol=0.03)
    tau = sim.actuate(np.zeros((3, 20000)))
    assert np.allclose(tau.std(axis=1), sensors.torque_noise_std, rtol=0.03)
    a = MeasurementSimulator(seed=9).velocities(np.zeros(3))
    b = MeasurementSimulator(seed=9).velocities(np.zeros(3))
    assert np.array_equal(a, b)
    assert np.array_equal(quantise(np.array([0.3, 0.2, 0.1]), (0.0, 0.0, 0.0)),
                          np.array([0.3, 0.2, 0.1]))


# -- config --------------------------------------------------------------------------------
def test_config_loads_and_errors_name_the_parameter(tmp_path):
    cfg = load_estimator_config()
    assert cfg.mass_estimator.t_1 == 0.2
    assert cfg.mass_estimator.window_samples % 2 == 1
    import yaml

    from aostp_estimator import config as config_module

    raw = yaml.safe_load(config_module.CONFIG_FILE.read_text(encoding="utf-8"))
    raw["mass_estimator"]["filter"]["window_samples"] = 20
    with pytest.raises(ConfigError, match=r"mass_estimator\.filter\.window_samples"):
        parse_config(raw)
    raw["mass_estimator"]["filter"]["window_samples"] = 21
    raw["sensors"]["velocity_noise_std"] = [1.0, "x", 1.0]
    with pytest.raises(ConfigError, match=r"sensors\.velocity_noise_std\[1\]"):
        parse_config(raw)
    raw["sensors"]["velocity_noise_std"] = [1.0, 1.0, 1.0]
    del raw["flight_statistics"]["min_samples"]
    with pytest.raises(ConfigError, match=r"flight_statistics\.min_samples"):
        parse_config(raw)
    raw["flight_statistics"]["min_samples"] = 5
    raw["node"]["window_samples"] = 12
    with pytest.raises(ConfigError, match=r"estimator\.node\.window_samples' must be odd"):
        parse_config(raw)
    bad = tmp_path / "e.yaml"
    bad.write_text("sensors: [", encoding="utf-8")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_estimator_config(bad)
