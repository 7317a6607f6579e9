"""Stage 1 from the measured arm state (8.64)-(8.66): the joint-state buffer's interpolation and
age rules, the stage-1 start built from it, and the planner service answering from a measured
state that differs from theta_0R(t_1) (database 5 lookup and a solve-only solve), verified and
starting at the measured state; an answer that does not start there is refused."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from aostp_common.config_schema import ConfigError
from aostp_common.verdicts import Cause
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.errors import InputError
from aostp_planner.inputs import MassEstimateInput
from aostp_planner.measured_state import (
    JointStateBuffer,
    MeasuredState,
    MissReason,
    StateMiss,
    StateSource,
    continuity_gap,
    load_settings,
    reference_start,
    settings,
    stage1_start,
)
from aostp_planner.planner_service import PlannerService

TAG = "0220000071"
AGE, GAP = 0.028, 0.01


def _buffer(*samples) -> JointStateBuffer:
    buf = JointStateBuffer(10)
    for t, q, qd in samples:
        assert buf.add(t, q, qd)
    return buf


# -- the buffer ----------------------------------------------------------------------------------
def test_bad_and_out_of_order_samples_are_rejected() -> None:
    buf = _buffer((1.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]))
    assert not buf.add(1.0, [1, 1, 1], [0, 0, 0])            # repeat of the newest stamp
    assert not buf.add(0.9, [1, 1, 1], [0, 0, 0])            # older
    assert not buf.add(1.1, [math.nan, 0, 0], [0, 0, 0])
    assert not buf.add(1.1, [0, 0], [0, 0, 0])                # short
    assert not buf.add(math.inf, [0, 0, 0], [0, 0, 0])
    assert not buf.add(1.1, "abc", [0, 0, 0])
    assert buf.rejected == 6 and len(buf) == 1
    assert buf.add(1.1, [0, 0, 0, 9.0], [0, 0, 0, 9.0])      # extra joints: the first three
    assert len(buf) == 2 and buf.newest_t == 1.1
    with pytest.raises(ValueError):
        JointStateBuffer(1)


def test_the_buffer_is_bounded() -> None:
    buf = JointStateBuffer(3)
    for k in range(5):
        buf.add(0.004 * k, [k, 0, 0], [0, 0, 0])
    assert len(buf) == 3
    miss = buf.state_at(0.0, AGE, GAP)
    assert isinstance(miss, StateMiss) and miss.reason == MissReason.NO_SAMPLE


def test_interpolated_between_the_samples_around_t1() -> None:
    buf = _buffer((0.196, [1.0, 2.0, 3.0], [0.1, 0.2, 0.3]),
                  (0.200, [1.0, 2.0, 3.0], [0.1, 0.2, 0.3]),
                  (0.204, [1.4, 2.0, 2.6], [0.5, 0.2, -0.1]))
    exact = buf.state_at(0.2, AGE, GAP)
    assert isinstance(exact, MeasuredState) and exact.source == StateSource.INTERPOLATED
    assert exact.theta == (1.0, 2.0, 3.0) and exact.sample_t == 0.2
    mid = buf.state_at(0.203, AGE, GAP)
    assert mid.source == StateSource.INTERPOLATED
    assert mid.theta == pytest.approx((1.3, 2.0, 2.7)) and mid.thetadot == pytest.approx(
        (0.4, 0.2, 0.0))
    assert mid.age_s < 0.0                                    # the sample after t_1 was used


def test_a_gap_around_t1_is_a_miss() -> None:
    buf = _buffer((0.19, [0, 0, 0], [0, 0, 0]), (0.21, [1, 1, 1], [0, 0, 0]))
    miss = buf.state_at(0.2, AGE, GAP)
    assert isinstance(miss, StateMiss) and miss.reason == MissReason.GAP and "20.0 ms" in miss.text


def test_extrapolated_from_the_newest_sample_within_the_age_bound() -> None:
    buf = _buffer((0.176, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
                  (0.180, [1.0, 2.0, 3.0], [0.5, -1.0, 0.0]))
    st = buf.state_at(0.2, AGE, GAP)
    assert isinstance(st, MeasuredState) and st.source == StateSource.EXTRAPOLATED
    assert st.age_s == pytest.approx(0.02) and st.sample_t == 0.18
    assert st.theta == pytest.approx((1.01, 1.98, 3.0)) and st.thetadot == (0.5, -1.0, 0.0)
    old = buf.state_at(0.2 + AGE, AGE, GAP)                   # 48 ms > 28 ms
    assert isinstance(old, StateMiss) and old.reason == MissReason.TOO_OLD
    assert "48.0 ms" in old.text


def test_extrapolation_carries_the_tracking_error_along_the_reference() -> None:
    """With a reference theta_R(t) = a t^2 (accelerating) the error, not the angle, goes on."""
    a = np.array([10.0, -5.0, 2.0])

    def ref(t):
        t = np.asarray(t, dtype=float)
        return np.outer(a, t ** 2), np.outer(2 * a, t)

    err, err_rate = np.array([0.05, -0.02, 0.0]), np.array([0.1, 0.0, -0.2])
    t_n = 0.18
    th_n, qd_n = ref([t_n])
    buf = _buffer((t_n, th_n[:, 0] + err, qd_n[:, 0] + err_rate))
    st = buf.state_at(0.2, AGE, GAP, reference=ref)
    th_1, qd_1 = ref([0.2])
    assert st.theta == pytest.approx(th_1[:, 0] + err + err_rate * 0.02)
    assert st.thetadot == pytest.approx(qd_1[:, 0] + err_rate)
    plain = buf.state_at(0.2, AGE, GAP)                       # no reference: worse here
    assert np.max(np.abs(np.array(plain.theta) - (th_1[:, 0] + err))) > 1e-3


def test_the_fit_window_adds_the_errors_acceleration() -> None:
    """An error accelerating at c [rad/s^2]: the samples of the fit window give c, the state at
    t_1 is exact to second order; without the window the first-order value."""
    c = np.array([2.0, -1.0, 0.5])

    def ref(t):
        t = np.asarray(t, dtype=float)
        return np.zeros((3, t.size)), np.zeros((3, t.size))

    buf = JointStateBuffer(20)
    for t in np.arange(0.160, 0.1801, 0.004):
        assert buf.add(t, 0.5 * c * t ** 2, c * t)
    st = buf.state_at(0.2, AGE, GAP, reference=ref, fit_window_s=0.016)
    assert st.theta == pytest.approx(0.5 * c * 0.2 ** 2) and st.thetadot == pytest.approx(c * 0.2)
    first = buf.state_at(0.2, AGE, GAP, reference=ref)
    assert first.thetadot == pytest.approx(c * 0.18)


def test_no_sample_before_t1() -> None:
    assert JointStateBuffer().state_at(0.2, AGE, GAP).reason == MissReason.NO_SAMPLE
    buf = _buffer((0.3, [0, 0, 0], [0, 0, 0]))
    miss = buf.state_at(0.2, AGE, GAP)
    assert isinstance(miss, StateMiss) and miss.reason == MissReason.NO_SAMPLE
    assert buf.has_sample_at_or_after(0.3) and not buf.has_sample_at_or_after(0.31)


def test_the_settings_load_and_refuse_a_bad_value(tmp_path) -> None:
    cfg = settings()
    assert cfg.stage1_start == "measured" and cfg.max_age_s >= cfg.lockstep_sample_lead_s
    bad = tmp_path / "measured_state.yaml"
    from aostp_planner.measured_state import SETTINGS_FILE

    bad.write_text(SETTINGS_FILE.read_text().replace("stage1_start: measured",
                                                     "stage1_start: guessed"))
    with pytest.raises(ConfigError, match="stage1_start"):
        load_settings(bad)


# -- the stage-1 start and the service -----------------------------------------------------------
@pytest.fixture(scope="module")
def db5_service(solver) -> PlannerService:
    db = TrajectoryDatabase.load(5, solver.config, solver=solver)
    return PlannerService(solver.config, 5, {5: db}, solver=solver)


def _measured(svc: PlannerService, d_theta=(0.0, 0.05, 0.0), d_thetadot=(0.1, 0.0, -0.05)):
    """theta_0R's state at t_1 moved by d_theta [rad], d_thetadot [rad/s] (the velocity change
    is not along the path tangent), as a measured state."""
    ref = reference_start(svc.theta_0r.trajectory, svc.t_1)
    return MeasuredState(svc.t_1, tuple(np.add(ref.theta, d_theta)),
                         tuple(np.add(ref.thetadot, d_thetadot)), svc.t_1 - 0.02,
                         StateSource.EXTRAPOLATED)


def _estimate(mean: float = 9.0) -> MassEstimateInput:
    return MassEstimateInput(mean_kg=mean, standard_error_kg=0.04, valid=True, tag_number=TAG)


def test_stage1_start_takes_s1_and_beta_of_the_reference(db5_service) -> None:
    svc = db5_service
    traj = svc.theta_0r.trajectory
    st = stage1_start(traj, svc.t_1, _measured(svc))
    ref = reference_start(traj, svc.t_1)
    assert (st.s, st.beta, st.t, st.stage) == (ref.s, ref.beta, svc.t_1, 1)
    assert st.theta[1] == pytest.approx(ref.theta[1] + 0.05)
    assert st.thetadot[0] == pytest.approx(ref.thetadot[0] + 0.1)
    with pytest.raises(InputError, match="t_1"):
        svc.solver.stage1_input(traj, svc.t_1, svc.prior, start=replace(st, t=0.3))


def test_db5_lookup_from_a_measured_state_starts_there(db5_service) -> None:
    svc = db5_service
    svc.forget(TAG)
    svc._finished.pop(TAG, None)
    assert svc.plan_stage0(TAG).verified
    start = stage1_start(svc.theta_0r.trajectory, svc.t_1, _measured(svc))
    out = svc.plan_stage1(TAG, _estimate(), start=start)
    assert out.verified and out.solution is not None and out.cause == Cause.NONE
    assert out.method in ("ORDER0", "ORDER1", "NEIGHBOUR"), out.reason
    gap, gap_v = continuity_gap(out.solution.trajectory, start)
    assert gap < 1e-9 and gap_v < 1e-9
    # not theta_0R's state: 0.05 rad off on joint 2
    off, _ = continuity_gap(out.solution.trajectory, reference_start(
        svc.theta_0r.trajectory, svc.t_1))
    assert off == pytest.approx(0.05, abs=1e-9)
    assert svc.bags[TAG].stage1_start == start and "measured arm state" in out.reason
    # without a measured state: theta_0R(t_1), the reason says why
    out_ref = svc.plan_stage1(TAG, _estimate(), start=None, start_note="no sample")
    assert out_ref.verified and continuity_gap(out_ref.solution.trajectory, reference_start(
        svc.theta_0r.trajectory, svc.t_1))[0] < 1e-9
    assert "theta_0R(t_1) (no sample)" in out_ref.reason


def test_an_answer_away_from_the_start_is_refused(db5_service) -> None:
    svc = db5_service
    svc.forget(TAG)
    svc._finished.pop(TAG, None)
    svc.plan_stage0(TAG)
    start = stage1_start(svc.theta_0r.trajectory, svc.t_1, _measured(svc))
    out = svc.plan_stage1(TAG, _estimate(), start=start)
    assert out.verified
    moved = replace(start, theta=tuple(np.add(start.theta, (0.0, 0.0, 0.02))))
    kept = svc._stage1_continuity(out, svc.theta_0r, moved, "")
    assert kept.solution is None and kept.cause == Cause.NO_VERIFIED_ANSWER
    assert "0.0200 rad" in kept.reason


def test_solve_only_stage1_from_a_measured_state(solver) -> None:
    svc = PlannerService(solver.config, 5, {}, solver=solver)
    svc.warm_up()
    svc.plan_stage0(TAG)
    start = stage1_start(svc.theta_0r.trajectory, svc.t_1, _measured(svc))
    out = svc.plan_stage1(TAG, _estimate(8.2), start=start)
    assert out.verified and out.method == "SOLVE", out.reason
    gap, gap_v = continuity_gap(out.solution.trajectory, start)
    assert gap < 1e-9 and gap_v < 1e-6


def test_no_answer_at_the_measured_start_newton_from_the_reference_start(db5_service,
                                                                         monkeypatch) -> None:
    """The database's point does not verify at the measured start (forced here; it happens for
    heavy bags whose stage 1 touches a torque limit at s_1): in real time the answer from
    theta_0R(t_1), the reason saying so; in lockstep (start_solve) that answer moved to the
    measured start by one Newton step, verified and starting there, and if Newton fails an
    online solve from it."""
    from aostp_planner.scenario_policies import LookupAnswer

    svc = db5_service
    real = svc.lookup

    def lookup(query, previous=None, start=None):
        if start is None and svc._stage1_start is not None:
            return LookupAnswer("ORDER1", None, False, "forced: not verified")
        return real(query, previous, start)

    monkeypatch.setattr(svc, "lookup", lookup)
    svc.forget(TAG)
    svc._finished.pop(TAG, None)
    svc.plan_stage0(TAG)
    start = stage1_start(svc.theta_0r.trajectory, svc.t_1, _measured(
        svc, (-0.8e-3, 0.4e-3, -1.1e-3), (3.2e-3, 2.5e-3, -0.6e-3)))
    out = svc.plan_stage1(TAG, _estimate(10.88), start=start)
    assert out.verified and out.method == "ORDER1" and svc.bags[TAG].stage1_start is None
    assert "measured start gave no verified answer" in out.reason
    assert continuity_gap(out.solution.trajectory, reference_start(
        svc.theta_0r.trajectory, svc.t_1))[0] < 1e-9
    out = svc.plan_stage1(TAG, _estimate(10.88), start=start, start_solve=True)
    assert out.verified and out.method == "SOLVE" and "Newton" in out.reason, out.reason
    assert out.lookup and out.cause == Cause.NONE
    assert continuity_gap(out.solution.trajectory, start)[0] < 1e-9
    assert svc.bags[TAG].stage1_start == start
    monkeypatch.setattr(svc.solver, "_newton_from", lambda inp, warm: None)
    # lockstep (start_solve): an online solve from there instead
    out = svc.plan_stage1(TAG, _estimate(10.88), start=start, start_solve=True)
    assert out.verified and out.method == "SOLVE" and "solved to the measured" in out.reason
    assert continuity_gap(out.solution.trajectory, start)[0] < 1e-9
