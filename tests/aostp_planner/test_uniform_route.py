"""Uniform mass distributions through the planner: ``aostp plan --mass-uniform``, weighed bags
(config/planner.yaml ``bsm_weight``) in scenarios 1 and 2, the lookup route of a uniform at
its equal-interval normal (database 4), the PlanTrajectory service and the flight statistics.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from statistics import NormalDist

import pytest

from aostp_common.config_schema import ConfigError
from aostp_planner.cli.main import main
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.inputs import BsmInput
from aostp_planner.mass_model import equal_interval_normal, uniform_bounds, uniform_mass
from aostp_planner.planner_service import PlannerService
from aostp_planner.uniform_route import (
    BsmWeightSettings,
    load_planner_settings,
    route_lookup,
    weighed_mass,
)

UNIFORM = BsmWeightSettings("uniform", 0.1, 0.0)
EXACT = BsmWeightSettings("exact", 0.1, 0.0)


# -- aostp plan --mass-uniform ------------------------------------------------------------------
def test_plan_mass_uniform_prints_the_uniform_and_its_protected_interval(capsys) -> None:
    code = main(["plan", "--mass-uniform", "6.5", "7.5"])
    out, _ = capsys.readouterr()
    assert code == 0
    result = json.loads(out)
    inp = result["input"]
    assert inp["distribution"] == "uniform" and result["verified"]
    assert inp["mass_mean"] == pytest.approx(7.0)
    assert inp["mass_sigma"] == pytest.approx(1.0 / math.sqrt(12.0))
    assert inp["uniform_bounds"] == pytest.approx([6.5, 7.5])
    half = 0.5 * inp["alpha"]
    assert inp["mass_interval"] == pytest.approx([7.0 - half, 7.0 + half])


@pytest.mark.parametrize(("args", "needle"), [
    (["--mass-uniform", "7.5", "6.5"], "LO <= HI"),
    (["--mass-uniform", "-0.5", "6.5"], "LO must be >= 0"),
    (["--mass-uniform", "6.5", "15.5"], "cell limit 15"),
    (["--mass-uniform", "6.5", "7.5", "--mass", "7"], "not both"),
    (["--mass-uniform", "6.5", "7.5", "--sigma", "1"], "not both"),
    (["--mass-uniform", "6.5", "7.5", "--distribution", "normal"], "uniform distribution"),
    (["--mass-uniform", "6.5", "7.5", "--alpha", "1.5"], "--alpha"),
])
def test_plan_mass_uniform_bad_input_exits_2_with_one_line(capsys, args, needle) -> None:
    code = main(["plan", *args])
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and needle in err


@pytest.mark.parametrize("lo", ["nan", "inf", "seven"])
def test_plan_mass_uniform_not_a_number_exits_2_with_one_line(capsys, lo) -> None:
    assert main(["plan", "--mass-uniform", lo, "7"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "--mass-uniform needs" in err


# -- the bsm_weight settings ---------------------------------------------------------------------
def test_the_default_is_todays_exact_weight() -> None:
    assert load_planner_settings().bsm_weight.model == "exact"


def test_weighed_interval_and_its_edges() -> None:
    s = BsmWeightSettings("uniform", 1.0, 0.25)
    assert s.interval(7.0) == (6.25, 7.75)
    assert s.interval(0.5) == (0.0, 1.25)           # clipped at 0 kg: the mean moves up
    m = weighed_mass(s, 7.0, 0.9973)
    assert m.distribution == "uniform" and uniform_bounds(m) == pytest.approx((6.25, 7.75))


def test_planner_yaml_refuses_an_unknown_model(tmp_path: Path) -> None:
    bad = tmp_path / "planner.yaml"
    bad.write_text("bsm_weight: {model: gaussian, resolution_kg: 0.1, tolerance_kg: 0.0}\n")
    with pytest.raises(ConfigError, match="model"):
        load_planner_settings(bad)


# -- weighed bags in scenarios 1 and 2 ------------------------------------------------------------
@pytest.fixture(scope="module")
def db2(solver) -> TrajectoryDatabase:
    return TrajectoryDatabase.load(2, solver.config, solver=solver)


@pytest.fixture(scope="module")
def db4(solver) -> TrajectoryDatabase:
    return TrajectoryDatabase.load(4, solver.config, solver=solver)


def _bag(service: PlannerService, tag: str, weight: float):
    service.record_bsm(BsmInput(tag, True, True, weight))
    return service.plan_stage0(tag)


def _check_uniform_answer(out, weight: float) -> None:
    sol = out.solution
    assert out.publishes and sol.verified
    mass = sol.input.mass
    assert mass.distribution == "uniform"
    assert uniform_bounds(mass) == pytest.approx((weight - 0.05, weight + 0.05))
    assert (out.mass_mean, out.mass_sigma) == pytest.approx((mass.mean, mass.sigma))
    assert sol.trajectory.verify(mass.interval).ok


def test_scenario2_uniform_weight_is_solved_robustly(solver, db2) -> None:
    service = PlannerService(solver.config, 2, {2: db2}, solver=solver, bsm_weight=UNIFORM)
    out = _bag(service, "0000000001", 7.3)
    _check_uniform_answer(out, 7.3)
    assert out.method == "SOLVE" and out.solved and out.source == "bsm"
    again = _bag(service, "0000000002", 7.3)          # same interval: from the cache
    assert again.method == "CACHED_SOLVE" and again.solution is out.solution
    exact = PlannerService(solver.config, 2, {2: db2}, solver=solver, bsm_weight=EXACT)
    det = _bag(exact, "0000000003", 7.3)
    assert det.lookup and det.solution.input.mass.sigma == 0.0    # today's: database 2


def test_scenario1_uniform_weight_is_solved_at_the_bsm(solver, db2) -> None:
    service = PlannerService(solver.config, 1, {2: db2}, solver=solver, bsm_weight=UNIFORM)
    service.record_bsm(BsmInput("0000000011", True, True, 11.2))
    bag = service.bags["0000000011"]
    assert bag.cached is not None and bag.cached.method == "SOLVE"   # at the BSM
    out = service.plan_stage0("0000000011")
    _check_uniform_answer(out, 11.2)
    assert out.method == "CACHED_SOLVE"


# -- the lookup route: a uniform at its equal-interval normal in database 4 -----------------------
def _uniform_in_db4(alpha: float):
    """A uniform whose equal-interval normal is (7.5, 2.0) kg, inside database 4's grid:
    half its support is 2.0 z / alpha (alpha of it is the normal's z sigma)."""
    half = 2.0 * NormalDist().inv_cdf(0.5 * (1.0 + alpha)) / alpha
    return uniform_mass(7.5 - half, 7.5 + half, alpha)


def test_route_lookup_answers_a_uniform_from_database4(solver, db4) -> None:
    service = PlannerService(solver.config, 4, {4: db4}, solver=solver)
    mass = _uniform_in_db4(solver.config.problem.alpha_tau)
    normal = equal_interval_normal(mass)
    assert normal.sigma == pytest.approx(2.0) and normal.interval == pytest.approx(mass.interval)
    ans = route_lookup(service, mass)
    assert ans.usable, ans.error
    sol = ans.solution
    assert sol.input.mass == mass                       # carried as the uniform
    assert sol.trajectory.verify(mass.interval).ok
    objective, _, energy = solver.evaluate(sol.input, sol.x)
    assert (sol.objective, sol.energy) == pytest.approx((objective, energy), rel=1e-12)
    # the expected energy of the uniform (larger variance) is the larger one at the same x
    normal_energy = solver.evaluate(sol.input.__class__(sol.input.start, sol.input.theta_f,
                                                        normal), sol.x)[2]
    assert sol.energy > normal_energy


def test_route_lookup_without_a_describing_database_says_why(solver, db2) -> None:
    service = PlannerService(solver.config, 2, {2: db2}, solver=solver)
    ans = route_lookup(service, uniform_mass(7.25, 7.35, solver.config.problem.alpha_tau))
    assert not ans.usable and ans.error


def _request(service: PlannerService, mass, distribution: int):
    return service.plan_request(
        scenario=4, stage=0, mass_mean_kg=mass.mean, mass_stddev_kg=mass.sigma,
        distribution=distribution, target_joint_angles=[], start_time_s=0.0,
        start_state_theta=[], start_state_thetadot=[], start_path_parameter=0.0, start_beta=0.0)


def test_plan_request_uniform_is_looked_up_via_the_equal_interval(solver, db4) -> None:
    service = PlannerService(solver.config, 4, {4: db4}, solver=solver)
    mass = _uniform_in_db4(solver.config.problem.alpha_tau)
    query = service._request_query(mass, None, None)
    assert (query.mass_mean, query.mass_sigma) == pytest.approx((mass.mean, 2.0))
    out = _request(service, mass, 1)
    assert out.publishes and out.lookup and out.method != "SOLVE", out.reason
    assert out.solution.input.mass == mass
    assert out.solution.trajectory.verify(mass.interval).ok


def test_uniform_flight_statistics_are_refused_not_planned_as_normal(solver) -> None:
    service = PlannerService(solver.config, 3, {}, solver=solver)
    before = service.flight
    note = service.on_flight_stats(7.0, 2.0, 40, distribution="uniform")
    assert "uniform" in note and service.flight == before
    assert service.on_flight_stats(7.0, 2.0, 40) == ""


# -- the planner node's parameters ---------------------------------------------------------------
class _FakeNode:
    def __init__(self, overrides: dict) -> None:
        self.overrides, self.values = overrides, {}

    def declare_parameter(self, name, default, descriptor) -> None:
        self.values[name] = self.overrides.get(name, default)

    def get_parameter(self, name):
        return type("P", (), {"value": self.values[name]})()


def test_node_parameters_give_the_bsm_weight_settings() -> None:
    from aostp_planner.node_startup import StartupError, read_parameters

    p = read_parameters(_FakeNode({"bsm_weight_model": "uniform",
                                   "bsm_weight_tolerance_kg": 0.2}))
    assert p.bsm_weight == BsmWeightSettings("uniform", 0.1, 0.2)
    assert read_parameters(_FakeNode({})).bsm_weight == load_planner_settings().bsm_weight
    with pytest.raises(StartupError, match="bsm_weight_model"):
        read_parameters(_FakeNode({"bsm_weight_model": "gaussian"}))
    with pytest.raises(StartupError, match="bsm_weight_resolution_kg"):
        read_parameters(_FakeNode({"bsm_weight_resolution_kg": 0.0}))
