"""The simulated joint controller and the cell cycle (pure Python, planner solves included)."""

from __future__ import annotations

import dataclasses as dc
import re
from pathlib import Path

import numpy as np
import pytest

from aostp_common.config_schema import ConfigError
from aostp_planner.config import default_config
from aostp_planner.model.dynamics import inverse_dynamics
from baggage_cell_sim.controller import (
    ComputedTorqueLaw,
    Gains,
    ReferencePoint,
    ReferenceSchedule,
)
from baggage_cell_sim.cycle import (
    CONFIG_FILE,
    load_cell_config,
    parse_cell_config,
    run_cycle,
)

CFG = default_config()
P = CFG.robot
M_PLAN = 7.5


@pytest.fixture(scope="module")
def plans():
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    nominal = solver.config.problem.nominal
    robust = solver.solve(solver.stage0_input(CFG.mass_model(7.5, 2.5)))
    det = solver.solve(solver.stage0_input(CFG.mass_model(M_PLAN)))
    ret = solver.solve(solver.stage0_input(CFG.mass_model(0.0), theta_f=nominal.theta_0,
                                           theta_0=nominal.theta_f))
    assert robust.verified and det.verified and ret.verified
    return {"solver": solver, "robust": robust, "det": det, "return": ret}


@pytest.fixture(scope="module")
def motion_only():
    """Cell config without dwells (effort is a motion-phase figure)."""
    cell = load_cell_config()
    return dc.replace(cell, cycle=dc.replace(cell.cycle, pickup_dwell_s=0.0, drop_dwell_s=0.0))


# -- the law ------------------------------------------------------------------------------------
def test_gradient_terms_match_finite_differences() -> None:
    law = ComputedTorqueLaw(CFG)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform([-2, 0.2, 0.3], [2, 1.5, 2.0])
        qd = rng.uniform(-2, 2, 3)
        qdd = rng.uniform(-8, 8, 3)
        m = float(rng.uniform(0, 15))
        F, M, dq, dqd = law.terms(q, qd, qdd, m)
        # the law's CasADi function against the NumPy model: equal to the rounding of their
        # O(1000 N m) terms (observed 1e-13 N m), so a torque near zero needs an abs. tolerance
        np.testing.assert_allclose(F, inverse_dynamics(P, q, qd, qdd, m), rtol=1e-12,
                                   atol=1e-9)
        h = 1e-6
        for j in range(3):
            e = np.zeros(3)
            e[j] = h
            fd_q = (inverse_dynamics(P, q + e, qd, qdd, m)
                    - inverse_dynamics(P, q - e, qd, qdd, m)) / (2 * h)
            zero = np.zeros(3)
            fd_v = (inverse_dynamics(P, q, qd + e, zero, m)
                    - inverse_dynamics(P, q, qd - e, zero, m)) / (2 * h)
            fd_a = (inverse_dynamics(P, q, qd, qdd + e, m)
                    - inverse_dynamics(P, q, qd, qdd - e, m)) / (2 * h)
            np.testing.assert_allclose(dq[:, j], fd_q, rtol=1e-6, atol=1e-5)
            np.testing.assert_allclose(dqd[:, j], fd_v, rtol=1e-6, atol=1e-5)
            np.testing.assert_allclose(M[:, j], fd_a, rtol=1e-6, atol=1e-6)
        assert np.max(np.abs(dq)) > 1.0  # the gradient terms are not negligible


def test_feedback_sign_and_linearisation() -> None:
    """Delta tau equals the change of the computed-torque law to first order."""
    law = ComputedTorqueLaw(CFG, Gains())
    ref = ReferencePoint(0.0, np.array([0.5, 0.9, 1.4]), np.array([1.0, -0.3, 0.8]),
                         np.array([2.0, 1.0, -3.0]), 7.5, 0, False)
    e = np.array([1e-4, -2e-4, 1.5e-4])
    edot = np.array([-3e-4, 1e-4, 2e-4])
    out = law.command(ref, ref.theta + e, ref.thetadot + edot)
    F, M, *_ = law.terms(ref.theta, ref.thetadot, ref.thetaddot, 7.5)
    kp, kd = np.diag(Gains().kp), np.diag(Gains().kd)
    a = ref.thetaddot - kd @ edot - kp @ e
    ct = inverse_dynamics(P, ref.theta + e, ref.thetadot + edot, a, 7.5)
    np.testing.assert_allclose(out.dtau, ct - F, rtol=1e-3, atol=1e-6)
    # positive error (ahead of the reference) gives a restoring (negative) joint-2 correction
    # on top of the gradient terms: larger K_p, more negative
    stiff = ComputedTorqueLaw(CFG, Gains((400.0,) * 3, (40.0,) * 3), gradient_terms=False)
    push = stiff.command(ref, ref.theta + np.array([0, 1e-3, 0]), ref.thetadot)
    assert push.dtau[1] < 0.0
    np.testing.assert_allclose(out.u_ff, F / np.asarray(P.tau_per_volt))


def test_printed_gains_are_stable_but_lightly_damped() -> None:
    zeta = Gains().damping_ratio()
    assert np.all(zeta > 0.0)
    np.testing.assert_allclose(zeta, [0.0762, 0.0959, 0.1148], atol=1e-3)
    cell = load_cell_config().controller.gains
    np.testing.assert_allclose(cell.damping_ratio(), 1.0)


def test_saturation_at_u_max() -> None:
    law = ComputedTorqueLaw(CFG, load_cell_config().controller.gains)
    ref = ReferencePoint(0.0, np.array([0.0, 0.785, 1.57]), np.zeros(3), np.zeros(3),
                         7.5, 0, True)
    out = law.command(ref, ref.theta + np.array([0.5, -0.5, 0.5]), np.zeros(3))
    assert np.all(np.abs(out.u) <= 7.5 + 1e-12)
    assert out.saturated.any()
    np.testing.assert_allclose(out.tau_cmd, out.u * np.asarray(P.tau_per_volt))


# -- schedule -----------------------------------------------------------------------------------
def test_schedule_switches_at_exact_time_and_holds_at_end(plans) -> None:
    solver = plans["solver"]
    robust = plans["robust"]
    stage1 = solver.solve(solver.stage1_input(robust.trajectory, 0.2,
                                              CFG.mass_model(10.0, 0.05)), x0=robust.x)
    sched = ReferenceSchedule(robust.trajectory, 7.5)
    sched.accept(stage1.trajectory, 10.0, 0.2)
    assert sched.switch_times == [0.2]
    before, at = sched.sample([np.nextafter(0.2, 0.0), 0.2])
    assert before.segment == 0 and before.planned_mass == 7.5
    assert at.segment == 1 and at.planned_mass == 10.0
    np.testing.assert_allclose(at.theta, before.theta, atol=1e-9)  # continuous position
    end = sched.at(sched.t_end + 0.3)
    assert end.holding
    np.testing.assert_allclose(end.thetadot, 0.0)
    np.testing.assert_allclose(end.thetaddot, 0.0)
    np.testing.assert_allclose(end.theta, CFG.problem.nominal.theta_f, atol=1e-9)
    with pytest.raises(ValueError, match="precedes"):
        sched.accept(stage1.trajectory, 10.0, 0.1)


# -- closed loop --------------------------------------------------------------------------------
def test_matched_mass_near_zero_effort(plans, motion_only) -> None:
    traj = plans["det"].trajectory
    r = run_cycle(traj, M_PLAN, M_PLAN, None, cell=motion_only)
    off = run_cycle(traj, M_PLAN, M_PLAN + 2.5, None, cell=motion_only)
    assert r.control_effort_total < 5e-3 * off.control_effort_total
    assert np.max(r.max_tracking_error) < 5e-4
    assert np.max(np.abs(r.final_position_error)) < 5e-4
    assert r.motion_time == pytest.approx(traj.duration)
    assert not r.anomalies and not r.protective_stop


def test_effort_is_convex_and_quadratic_in_mass_mismatch(plans, motion_only) -> None:
    traj = plans["det"].trajectory
    R = {m: run_cycle(traj, M_PLAN, m, None, cell=motion_only).control_effort_total
         for m in (2.5, 5.0, 7.5, 10.0, 12.5)}
    assert R[5.0] > R[7.5] and R[10.0] > R[7.5]
    assert R[5.0] + R[10.0] > 2.0 * R[7.5]
    assert R[2.5] + R[7.5] > 2.0 * R[5.0] and R[7.5] + R[12.5] > 2.0 * R[10.0]
    # quadratic: twice the mismatch, about four times the effort; nearly symmetric
    assert 3.5 < R[2.5] / R[5.0] < 4.5
    assert 3.5 < R[12.5] / R[10.0] < 4.5
    assert abs(R[5.0] - R[10.0]) < 0.1 * R[5.0]


def test_switch_at_t1_in_the_cycle(plans) -> None:
    solver = plans["solver"]
    robust = plans["robust"]
    seen: list[float] = []

    def on_t1(state, t):
        seen.append(t)
        assert state.history["t"][-1] < t and state.history["q"].shape[0] == 3
        inp = solver.stage1_input(robust.trajectory, t, CFG.mass_model(10.0, 0.05))
        return solver.solve(inp, x0=robust.x).trajectory, 10.0

    r = run_cycle(robust.trajectory, 7.5, 10.0, plans["return"].trajectory, on_t1=on_t1,
                  record=True)
    assert seen == [0.2]
    assert r.switched and r.switch_time == 0.2
    ts = r.time_series
    assert ts is not None
    motion_t = ts["t"][ts["phase"] == "motion"] - 1.25
    assert np.min(np.abs(motion_t - 0.2)) < 1e-12  # a tick exactly at t_1
    assert r.cycle_time == pytest.approx(1.25 + r.motion_time + 0.45 + r.return_time)
    assert not r.protective_stop
    assert set(r.phases) == {"pickup", "motion", "drop", "return"}

    def wrong(state, t):
        return plans["det"].trajectory  # starts at t = 0, not at t_1

    bad = run_cycle(robust.trajectory, 7.5, 7.5, None, on_t1=wrong)
    assert not bad.switched
    assert any("rejected" in a for a in bad.anomalies)


def test_protective_stop_for_absurd_mass(plans) -> None:
    cell = load_cell_config()
    stop = cell.controller.stop
    r = run_cycle(plans["det"].trajectory, M_PLAN, 60.0, plans["return"].trajectory,
                  record=True)
    assert r.protective_stop and r.stop is not None
    assert r.cycle_time is None and r.return_time is None
    assert r.stop.t_brakes is not None
    # the trigger is the torque saturation: a joint clipped for longer than saturation_time_s,
    # detected at the first control tick beyond it
    match = re.fullmatch(r"joint ([123]) torque saturated for (\d+) ms \(> (\d+)\)",
                         r.stop.reason)
    assert match, r.stop.reason
    saturated_ms, limit_ms = int(match[2]), int(match[3])
    assert match[1] == "3"  # the joint that cannot hold 60 kg (below)
    assert limit_ms == round(1e3 * stop.saturation_time_s)
    assert limit_ms < saturated_ms <= limit_ms + 1e3 / cell.controller.rate_hz + 0.5
    # joint 3 cannot hold 60 kg (673 N m needed at theta_f, 540 N m available): the drives
    # saturate while braking, so the holding brakes engage after a short fight (< 0.15 s)
    assert r.stop.t_trigger < r.stop.t_brakes <= r.stop.t_trigger + 0.15
    assert np.max(np.abs(r.stop.q_rest - r.stop.q_trigger)) < 0.15
    assert f"protective stop: {r.stop.reason}" in r.anomalies
    assert any(a.startswith("holding brakes engaged at") for a in r.anomalies)
    ts = r.time_series
    assert ts is not None
    assert ts["t"][-1] <= r.stop.t_brakes + 1e-9  # nothing moves after the brakes


def test_protective_stop_on_tracking_error(plans) -> None:
    """A stop the drives can handle (15 kg, tracking-error threshold 0.003 rad) is a
    controlled deceleration to rest; the reason names the joint and its tracking error."""
    cell = load_cell_config()
    threshold = 0.003
    strict = dc.replace(cell, controller=dc.replace(
        cell.controller, stop=dc.replace(cell.controller.stop, tracking_error_rad=threshold)))
    soft = run_cycle(plans["det"].trajectory, M_PLAN, 15.0, None, cell=strict, record=True)
    assert soft.protective_stop and soft.stop is not None
    match = re.fullmatch(r"joint ([123]) tracking error ([+-]\d+\.\d{3}) rad \(> ([\d.]+) rad\)",
                         soft.stop.reason)
    assert match, soft.stop.reason
    # the error is printed to 1 mrad; the stop fires at the first tick beyond the threshold
    assert float(match[3]) == threshold and abs(float(match[2])) >= threshold - 5e-4
    assert "torque saturated" not in soft.stop.reason
    assert f"protective stop: {soft.stop.reason}" in soft.anomalies
    assert soft.stop.controlled and soft.stop.speed_at_brakes < 0.02
    qd_trigger = np.max(np.abs(soft.stop.qd_trigger))
    assert qd_trigger > 0.5  # stopped in mid-motion
    speed = np.max(np.abs(soft.time_series["qd"]), axis=0)
    after = soft.time_series["t"] >= soft.stop.t_trigger
    assert np.all(np.diff(speed[after][5:]) < 1e-3)  # decelerating
    # with the cell's thresholds, legit masses never stop the arm
    assert cell.controller.stop.tracking_error_rad > threshold
    for m in (0.0, 15.0):
        ok = run_cycle(plans["det"].trajectory, M_PLAN, m, plans["return"].trajectory)
        assert not ok.protective_stop, ok.anomalies


def test_cell_config_loader_names_the_parameter(tmp_path: Path) -> None:
    import yaml

    cell = load_cell_config()
    assert cell.cycle.pickup_dwell_s == 1.25 and cell.cycle.drop_dwell_s == 0.45
    assert cell.plant.torque_limit == "motor"
    data = yaml.safe_load(CONFIG_FILE.read_text())
    broken = dict(data, controller=dict(data["controller"]))
    del broken["controller"]["kd"]
    with pytest.raises(ConfigError, match="controller.kd"):
        parse_cell_config(broken)
    broken = dict(data, cycle=dict(data["cycle"], drop_dwell_s="long"))
    with pytest.raises(ConfigError, match="cycle.drop_dwell_s"):
        parse_cell_config(broken)
    broken = dict(data, plant=dict(data["plant"], rate_hz=750.0))
    with pytest.raises(ConfigError, match="plant.rate_hz"):
        parse_cell_config(broken)
    broken = dict(data, plant=dict(data["plant"], torque_limit="max"))
    with pytest.raises(ConfigError, match="plant.torque_limit"):
        parse_cell_config(broken)
    broken = dict(data, cycle=dict(data["cycle"], t_1_s=0.3))   # a shared constant
    with pytest.raises(ConfigError, match="cell.cycle.t_1_s' is a shared constant"):
        parse_cell_config(broken)
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(dict(data, plant=dict(data["plant"],
                                                          torque_limit=[900, 1800, 500]))))
    assert load_cell_config(path).plant.torque_limit == (900.0, 1800.0, 500.0)
