"""Principle-1 warm starts from database points, and the faster active-set Newton step.

The fast paths must give the answers of the slow ones: the vectorised bounds bit for bit,
Newton from a database point the optimum IPOPT finds (objective, verification, active set),
and the planner's online solves the same trajectories as before, only sooner.
"""

from __future__ import annotations

import numpy as np
import pytest

from aostp_common.verdicts import Cause
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.node_startup import SEED_DATABASES, load_seed_databases
from aostp_planner.planner_service import STAGE0_SOLVE_SHARE, PlannerService, stage0_solve_budget
from aostp_planner.warm_seeds import WarmSeeds


@pytest.fixture(scope="module")
def db2(solver) -> TrajectoryDatabase:
    return TrajectoryDatabase.load(2, solver.config, solver=solver)


@pytest.fixture(scope="module")
def db4(solver) -> TrajectoryDatabase:
    return TrajectoryDatabase.load(4, solver.config, solver=solver)


@pytest.fixture(scope="module")
def seeds(solver, db2, db4) -> WarmSeeds:
    return WarmSeeds({2: db2, 4: db4}, solver)


@pytest.mark.parametrize("margins", [{}, {("tau_lo", 1): 3e-3, ("tau_hi", 0): 2e-3,
                                          ("theta", 2): 1e-4, ("thetadot_sq", 0): 1e-2}])
def test_row_bounds_equal_the_problems_bit_for_bit(solver, margins) -> None:
    lbg, ubg = _row_by_row_bounds(solver.problem, margins)
    fast_lbg, fast_ubg = solver.problem.constraint_bounds(margins)
    assert np.array_equal(lbg, fast_lbg) and np.array_equal(ubg, fast_ubg)


def _row_by_row_bounds(problem, margins):
    """The bounds row by row, as the problem computed them before they were vectorised."""
    lim = problem.config.limits
    lbg, ubg = [], []
    for kind, i, _ in problem.row_layout:
        shrink = 1.0 - margins.get((kind, i), 0.0)
        if kind in ("tau_lo", "tau_hi"):
            bound = lim.tau_max[i] * (1.0 - problem.config.problem.torque_margin) * shrink
            lbg.append(-bound)
            ubg.append(bound)
        elif kind == "theta":
            lbg.append(-lim.theta_max[i] * shrink)
            ubg.append(lim.theta_max[i] * shrink)
        elif kind == "thetadot_sq":
            lbg.append(-np.inf)
            ubg.append((lim.thetadot_max[i] * shrink) ** 2)
        else:
            lbg.append(0.0)
            ubg.append(np.inf)
    return np.array(lbg), np.array(ubg)


def test_a_known_mass_is_seeded_by_its_nearest_db2_points(solver, seeds) -> None:
    inp = solver.stage0_input(solver.config.mass_model(7.123))
    found = seeds.for_input(inp)
    assert [round(s.input.mass.mean, 2) for s in found] == [7.12, 7.13]
    assert all(s.input.mass.sigma == 0.0 and s.input.start == inp.start for s in found)
    assert found[0].lam_g.shape == (len(solver.problem.row_layout),)
    assert np.count_nonzero(found[0].lam_g) > 0          # the stored active multipliers


def test_a_distribution_is_seeded_by_db4_only(solver, seeds) -> None:
    inp = solver.stage0_input(solver.config.mass_model(7.31, 2.24))
    found = seeds.for_input(inp)
    assert found and all(s.status.startswith("database 4") for s in found)
    first = found[0].input.mass
    assert (round(first.mean, 2), round(first.sigma, 1)) == (7.32, 2.2)


@pytest.mark.parametrize("case", ["outside", "target", "start", "stage1"])
def test_inputs_no_database_describes_get_no_seed(solver, seeds, case) -> None:
    cfg = solver.config
    nominal = cfg.problem.nominal
    if case == "outside":
        inp = solver.stage0_input(cfg.mass_model(4.0, 2.5))      # DB 4 starts at 6 kg
    elif case == "target":
        theta_f = (nominal.theta_f[0] + 0.01, *nominal.theta_f[1:])
        inp = solver.stage0_input(cfg.mass_model(7.5), theta_f=theta_f)
    elif case == "start":
        theta_0 = (nominal.theta_0[0] + 0.01, *nominal.theta_0[1:])
        inp = solver.stage0_input(cfg.mass_model(7.5), theta_0=theta_0)
    else:
        ref = solver.solve(solver.stage0_input(cfg.mass_model(7.5, 2.5)))
        inp = solver.stage1_input(ref.trajectory, nominal.t_1, cfg.mass_model(7.5, 0.04))
    assert seeds.for_input(inp) == []


@pytest.mark.parametrize("mass", [(0.05, 0.0), (0.73, 0.0), (7.123, 0.0), (13.456, 0.0),
                                  (7.31, 2.24), (8.64, 3.87)])   # 0.05 kg: below DB 2's grid
def test_newton_from_a_database_point_finds_ipopts_optimum(solver, seeds, mass) -> None:
    inp = solver.stage0_input(solver.config.mass_model(*mass))
    seed = seeds.for_input(inp)[0]
    fast = solver._newton_from(inp, seed)
    assert fast is not None and fast.verified and fast.status == "Newton_Converged"
    slow = solver.solve(inp, warm=seed, newton=False)
    assert slow.verified
    # IPOPT's answer may carry a margin tightened by a few 1e-7 (its own result exceeded a
    # limit by more than 1e-7 between collocation points); Newton keeps the point's margin
    # where its answer verifies (<= 1e-6): the optima differ by that tightening only
    assert fast.objective == pytest.approx(slow.objective, rel=1e-6)
    assert np.max(np.abs(fast.x - slow.x)) < 1e-4
    full = fast.trajectory.verify(inp.mass.interval)     # the time-grid check, again
    assert full.ok and fast.verification.max_violation == full.max_violation
    assert {a[:3] for a in fast.active} == {a[:3] for a in slow.active}


def test_newton_with_the_kept_hessian_converges_to_the_same_point(solver, deterministic
                                                                   ) -> None:
    moved = solver.stage0_input(solver.config.mass_model(7.6))
    fast = solver._newton_from(moved, deterministic)
    assert fast is not None
    ipopt = solver.solve(moved, warm=deterministic, newton=False)
    assert fast.objective == pytest.approx(ipopt.objective, rel=1e-8)
    assert fast.iterations <= 12


def test_scenario1_solves_at_bsm_warm_from_db2(solver, db2) -> None:
    with_db = PlannerService(solver.config, 1, {2: db2}, solver=solver)
    assert with_db.mode == "solve" and not with_db.has_database   # DB 2 only seeds
    out = with_db.deterministic("0001", 9.876, "bsm weight (early)")
    assert out.method == "SOLVE" and out.cause == Cause.NONE
    assert out.solution.status == "Newton_Converged" and out.solution.verified
    reference = solver.solve(solver.stage0_input(solver.config.mass_model(9.876)))
    assert out.solution.objective == pytest.approx(reference.objective, rel=1e-6)


def test_scenario3_solves_flight_statistics_warm_from_db4(solver, db4) -> None:
    svc = PlannerService(solver.config, 3, {4: db4}, solver=solver)
    assert svc.on_flight_stats(8.21, 3.33, 40) == ""
    sol, method = svc.robust(8.21, 3.33)
    assert method == "CACHED_SOLVE" and sol.status == "Newton_Converged" and sol.verified


def test_a_failed_online_solve_falls_back_to_theta_0r_not_manual_handling(solver) -> None:
    class Failing:
        config = solver.config

        def solve(self, inp, **kwargs):
            raise RuntimeError("IPOPT stopped at its wall-time limit")

        def stage0_input(self, mass, theta_f=None, theta_0=None):
            return solver.stage0_input(mass, theta_f=theta_f, theta_0=theta_0)

    svc = PlannerService(solver.config, 1, {}, solver=solver)
    svc.solver = Failing()
    out = svc.deterministic("0002", 6.5, "bsm weight (early)")
    assert out.method == "FALLBACK_REFERENCE" and out.cause == Cause.NO_VERIFIED_ANSWER
    assert out.solution is svc.theta_0r and out.publishes


def test_seed_databases_of_the_node(solver, tmp_path) -> None:
    dbs, notes = load_seed_databases(1, solver.config, "")
    assert sorted(dbs) == list(SEED_DATABASES[1]) and notes == []
    assert load_seed_databases(2, solver.config, "") == ({}, [])   # its own DB 2 seeds it
    dbs, notes = load_seed_databases(3, solver.config, str(tmp_path))  # none there
    assert dbs == {} and len(notes) == 1 and "database 4" in notes[0]


def _bsm(tag: str, weight: float) -> dict:
    return {"tag_number": tag, "valid": True, "weight_known": True, "weight_kg": weight,
            "category": 1, "reject_reason": ""}


@pytest.mark.parametrize("budget_s, method, cause", [
    (1e-6, "FALLBACK_REFERENCE", Cause.NOT_FINISHED),   # no time: the fallback, in time
    (None, "SOLVE", Cause.NONE)])                        # no budget (lockstep): solved
def test_a_pickup_solve_past_its_budget_takes_the_fallback(solver, budget_s, method, cause
                                                           ) -> None:
    svc = PlannerService(solver.config, 2, {}, solver=solver, stage0_solve_budget_s=budget_s)
    assert svc.on_bsm(_bsm("0003", 8.765)) == ""
    out = svc.plan_stage0("0003")
    assert out.method == method and out.cause == cause and out.publishes
    assert not out.manual_handling
    if cause == Cause.NOT_FINISHED:
        assert out.solution is svc.theta_0r and "budget" in out.reason
    # the deadline is the pick-up's only: a later service request is not limited by it
    assert svc._deadline is None


def test_the_pickup_budget_applies_on_the_wall_clock_only() -> None:
    assert stage0_solve_budget(1.25, lockstep=True) is None
    assert stage0_solve_budget(1.25, lockstep=False) == pytest.approx(STAGE0_SOLVE_SHARE * 1.25)

