"""CellRuntime: the CycleReport's time budget per phase adds up to cycle_time_s, and after a
corrected target the return starts where the arm is (the planner's tagged return from that
target; lockstep waits for it, real time falls back to the nominal return after the grace).
Pure stepping, no ROS graph."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from cell_probes import reference_msg, solved_stage0

from aostp_common.verdicts import Verdict

pytest.importorskip("aostp_msgs")

TAG = "0220000078"
PHASES = ("pickup_dwell_s", "reference_wait_s", "motion_time_s", "drop_dwell_s",
          "return_wait_s", "return_time_s")
DELTA = np.array([0.004, -0.003, 0.005])   # rad, a vision correction of the end point


def _runtime(lockstep: bool):
    from aostp_planner.config import default_config
    from aostp_planner.return_motion import plan_return
    from baggage_cell_sim.cell_runtime import CellRuntime
    from baggage_cell_sim.cycle import load_cell_config

    config = default_config()
    rt = CellRuntime(cell=load_cell_config(), config=config,
                     return_trajectory=plan_return(config).trajectory, scenario=3,
                     t_start=10.0, seed=2, noise=False, lockstep=lockstep)
    rt.enqueue(TAG, 7.0)
    return rt


@functools.lru_cache(maxsize=1)
def _corrected_stage0():
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    target = tuple(np.asarray(solver.config.problem.nominal.theta_f) + DELTA)
    sol = solver.solve(solver.stage0_input(solver.config.mass_model(7.5, 2.5), theta_f=target))
    assert sol.verified
    return sol


def _budget_sums(r) -> None:
    parts = [getattr(r, k) for k in PHASES]
    assert all(p >= -1e-12 for p in parts), parts
    assert math.fsum(parts) == pytest.approx(r.cycle_time_s, abs=1e-9)


def _step_until(rt, on_event, stop, limit: int = 200_000):
    for _ in range(limit):
        events, _, reports = rt.step()
        for e in events:
            on_event(e)
        if reports or stop():
            return reports
    raise AssertionError("the runtime did not get there")


def test_budget_of_a_nominal_cycle_adds_up() -> None:
    from baggage_cell_sim.cell_runtime import AT_PICKUP

    rt = _runtime(lockstep=False)
    sol = solved_stage0()

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.offer_reference(reference_msg(sol, TAG, e.t + rt.cell.cycle.pickup_dwell_s))

    (r,) = _step_until(rt, answer, lambda: False)
    assert not r.manual_handling and not r.anomalies
    _budget_sums(r)
    assert r.pickup_dwell_s == pytest.approx(rt.cell.cycle.pickup_dwell_s, abs=1e-9)
    assert r.drop_dwell_s == pytest.approx(rt.cell.cycle.drop_dwell_s, abs=1e-9)
    assert r.reference_wait_s == pytest.approx(0.0, abs=1e-9)
    assert r.return_wait_s == pytest.approx(0.0, abs=1e-9)
    assert r.motion_time_s == pytest.approx(sol.duration, abs=5e-3)
    assert r.return_time_s == pytest.approx(rt.return_trajectory.duration, abs=5e-3)


def test_manual_handling_budget_is_the_time_at_the_pickup() -> None:
    from baggage_cell_sim.cell_runtime import AT_PICKUP

    rt = _runtime(lockstep=False)

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.on_verdict(TAG, 0, Verdict.MANUAL_HANDLING, reason="test: manual")

    (r,) = _step_until(rt, answer, lambda: False)
    assert r.manual_handling
    _budget_sums(r)
    assert r.motion_time_s == 0.0 and r.return_time_s == 0.0


def test_corrected_target_waits_for_its_own_return_and_starts_there() -> None:
    from aostp_planner import conversions as conv
    from aostp_planner.return_motion import plan_return
    from baggage_cell_sim.cell_runtime import AT_PICKUP

    rt = _runtime(lockstep=True)
    sol = _corrected_stage0()
    target = np.asarray(sol.input.theta_f)

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.offer_reference(reference_msg(sol, TAG, e.t + rt.cell.cycle.pickup_dwell_s))

    reason = "return reference for the bag's target"
    assert not _step_until(rt, answer, lambda: rt.pause_reason == reason)
    assert rt.bag.phase == "drop"
    held = rt.now
    for _ in range(50):                           # lockstep: sim time stands still
        rt.step()
    assert rt.now == held
    # the untagged nominal return or another bag's return does not end the wait
    nominal_msg = conv.return_reference_msg(plan_return(rt.config), 3, 1, tag="0220000001")
    assert rt.offer_return(nominal_msg).startswith("ignored")
    plan = plan_return(rt.config, theta_start=target)
    assert rt.offer_return(conv.return_reference_msg(plan, 3, 2, tag=TAG)).endswith("kept")
    _step_until(rt, answer, lambda: rt.bag is not None and rt.bag.phase == "return")
    ref = rt.ctrl.schedule.segments[0].trajectory
    np.testing.assert_allclose(ref.kinematic_state(ref.t_start)[0][:, 0], target, atol=1e-6)
    (r,) = _step_until(rt, answer, lambda: False)
    assert not r.anomalies, r.anomalies
    _budget_sums(r)
    assert r.return_wait_s == 0.0                  # lockstep: the wait costs no sim time
    assert r.return_time_s == pytest.approx(plan.duration, abs=5e-3)


def test_real_time_without_its_return_falls_back_after_the_grace() -> None:
    from baggage_cell_sim.cell_runtime import AT_PICKUP

    rt = _runtime(lockstep=False)
    sol = _corrected_stage0()

    def answer(e) -> None:
        if e.code == AT_PICKUP:
            rt.offer_reference(reference_msg(sol, TAG, e.t + rt.cell.cycle.pickup_dwell_s))

    (r,) = _step_until(rt, answer, lambda: False)
    assert any("no return from the bag's target" in a for a in r.anomalies), r.anomalies
    _budget_sums(r)
    assert r.return_wait_s == pytest.approx(rt.grace_s, abs=2 * rt.dt)
