"""aostp bench equal-guarantee rows: guarantee carried, both interval ends kept, verification.

A cheap configuration: AOSTP's plan is the robust database-4 answer at the category prior
(no NLP solve), coarse TOPP-RA grids and a loose Ruckig bisection, planning limits only, two
sweep masses.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

pytest.importorskip("toppra", reason="optional bench dependency (aostp_bench[peers])")
pytest.importorskip("ruckig", reason="optional bench dependency (aostp_bench[peers])")

from aostp_bench import equal_guarantee as E  # noqa: E402
from aostp_bench import peers as P  # noqa: E402
from aostp_common.config_schema import ConfigError  # noqa: E402
from aostp_planner.config import default_config  # noqa: E402
from aostp_planner.mass_model import chance_interval  # noqa: E402
from aostp_planner.model.dynamics import inverse_dynamics  # noqa: E402


@pytest.fixture(scope="module")
def config():
    return default_config()


@pytest.fixture(scope="module")
def interval(config):
    nominal = config.problem.nominal
    return chance_interval(nominal.prior_mean, nominal.prior_sigma,
                           config.problem.distribution, config.problem.alpha_tau)


@pytest.fixture(scope="module")
def aostp_trajectory(config):
    from aostp_planner.database.lookup import TrajectoryDatabase

    nominal = config.problem.nominal
    db = TrajectoryDatabase.load(4, config)
    answer = db.lookup({"mass_mean": nominal.prior_mean, "mass_sigma": nominal.prior_sigma},
                       allow_solve=False)
    assert answer.verified
    return answer.trajectory


@pytest.fixture(scope="module")
def cheap_settings():
    s = E.load_equal_guarantee_config()
    return dataclasses.replace(
        s, aostp=dataclasses.replace(s.aostp, multistart=False),
        toppra=dataclasses.replace(s.toppra, gridpoints=100, max_gridpoints=1600,
                                   grid_tolerance=0.01),
        ruckig=dataclasses.replace(s.ruckig, scale_tolerance=0.01, per_joint_rounds=1))


@pytest.fixture(scope="module")
def rows(config, aostp_trajectory, cheap_settings):
    def plan(cfg, limits, model, x0, multistart):
        return aostp_trajectory, {"x": None, "nlp_trajectory": aostp_trajectory,
                                  "retimed": False,
                                  "nlp_t_motion_s": aostp_trajectory.duration}

    return E.equal_guarantee_rows(config, masses=(0.0, 15.0), settings=cheap_settings,
                                  which=("planning",), aostp_plan=plan)


def _max_ratio(reference, config, mass: float, tau_max) -> float:
    """max |tau(m)|/tau_max by the full model (4.14)-(4.29), not the split the rows use."""
    t = np.linspace(reference.t_start, reference.t_end, config.problem.check_points)
    q, qd, qdd = reference.kinematic_state(t)
    tau = np.asarray(inverse_dynamics(config.robot, q, qd, qdd, mass), dtype=float)
    return float(np.max(np.abs(tau) / np.asarray(tau_max, dtype=float)[:, None]))


def test_interval_comes_from_the_chance_interval(config, interval) -> None:
    lo, hi = interval
    assert 0.0 <= lo < config.problem.nominal.prior_mean < hi
    assert hi == pytest.approx(config.problem.nominal.prior_mean + (config.problem.nominal
                                                                    .prior_mean - lo))


def test_limit_sets(config) -> None:
    planning, motor = E.limit_sets(config)
    assert planning.tau_max == tuple(config.limits.tau_max)
    from aostp_planner.model.dynamics import motor_torque_limits

    np.testing.assert_allclose(motor.tau_max, motor_torque_limits(config.robot))
    assert motor.tau_max[0] < planning.tau_max[0]


def test_config_refuses_a_bad_key(tmp_path) -> None:
    text = E.CONFIG_FILE.read_text().replace("grid_tolerance:", "grid_tolerence:")
    bad = tmp_path / "equal_guarantee.yaml"
    bad.write_text(text)
    with pytest.raises(ConfigError, match="grid_tolerence|grid_tolerance"):
        E.load_equal_guarantee_config(bad)


def test_verify_reference_is_trajectory_verify(config, aostp_trajectory, interval) -> None:
    ours = E.verify_reference(aostp_trajectory, config, interval)
    theirs = aostp_trajectory.verify(interval)
    assert ours.ok == theirs.ok
    assert ours.peak_torque_ratio == pytest.approx(theirs.peak_torque_ratio, abs=1e-12)
    for key, value in theirs.by_joint.items():
        assert ours.by_joint[key] == pytest.approx(value, abs=1e-12)
    tighter = E.verify_reference(aostp_trajectory, config, interval,
                                 tau_max=0.9 * theirs.peak_torque_ratio
                                 * np.asarray(config.limits.tau_max))
    assert not tighter.ok


def test_largest_verified_brackets_the_threshold() -> None:
    for start in (0.01, 1.0, 100.0):
        lo, hi, n = E.largest_verified(lambda x: x <= 0.37, start, 1e-4, 1e3)
        assert lo <= 0.37 < hi and (hi - lo) / lo <= 1e-4 and n > 3
    assert E.largest_verified(lambda x: True, 1.0, 1e-4, 10.0)[:2] == (10.0, float("inf"))
    with pytest.raises(RuntimeError):
        E.largest_verified(lambda x: False, 1.0, 1e-3, 10.0)


def test_rows_carry_the_guarantee_and_verify(rows, config, interval) -> None:
    kinds = [r["kind"] for r in rows]
    assert kinds == ["aostp", "toppra_straight", "toppra_aostp_path", "ruckig"]
    for r in rows:
        g = r["guarantee"]
        assert g["limits"] == r["limits"] == "planning"
        assert g["mass_interval_kg"] == pytest.approx(list(interval))
        assert g["tau_max_nm"] == list(config.limits.tau_max)
        assert g["alpha"] == config.problem.alpha_tau
        assert r["verified"] is True and r["max_violation"] <= E.VERIFY_TOLERANCE
        assert max(r["peak_torque_ratio_lo"], r["peak_torque_ratio_hi"]) <= 1.0 + 1e-6
        assert r["sweep"]["masses"] == [0.0, 15.0] and r["control_effort"] > 0.0
        assert r["aostp_over_row"] > 0.0
    assert rows[0]["aostp_over_row"] == 1.0
    text = E.format_equal_guarantee_table(rows)
    assert "guarantee of the planning rows: planning limits (1134/1890/540 N m)" in text
    assert "TOPP-RA straight joint line" in text and "Ruckig" in text
    header, body = E.page_table(rows)
    assert len(body) == 4 and all(len(b) == len(header) for b in body)


def test_toppra_two_mass_constraint_holds_at_both_ends(rows, config, interval) -> None:
    tau_max = config.limits.tau_max
    for r in rows[1:3]:
        d = r["details"]
        assert d["gridpoints"] >= 100 and d["grid_change_on_doubling"] < 0.01
    # rebuild the straight-line plan on its converged grid and check both ends by the full
    # model: within the limits at m_lo and m_hi, and on the limit at m_hi (the m_hi
    # constraint is what binds, so the two-mass constraint is doing the work)
    n = rows[1]["details"]["gridpoints"]
    both = P.toppra_reference("both", P.straight_path(config), config, mass=interval,
                              gridpoints=n)
    for m in interval:
        assert _max_ratio(both, config, m, tau_max) <= 1.0 + 1e-6
    assert _max_ratio(both, config, interval[1], tau_max) > 0.999
    assert both.duration == pytest.approx(rows[1]["t_motion_s"], rel=1e-9)
    # the nominal mass alone gives a faster plan that breaks the limit at m_hi
    nominal = P.toppra_reference("nominal", P.straight_path(config), config,
                                 mass=config.problem.nominal.prior_mean, gridpoints=n)
    assert nominal.duration < both.duration
    assert _max_ratio(nominal, config, interval[1], tau_max) > 1.01
    assert not E.verify_reference(nominal, config, interval).ok


def test_ruckig_row_is_at_its_largest_verified_acceleration(rows, config, interval) -> None:
    d = rows[3]["details"]
    a_max, j_max = np.asarray(d["a_max"]), np.asarray(d["j_max"])
    assert np.all(a_max > 0.0) and np.all(j_max > 0.0)
    # 5 % more acceleration on every joint either breaks a limit or changes nothing (the jerk
    # limits alone shape the motion: this shape's jerk peaks are those of a slow plan)
    faster = P.ruckig_reference("faster", config, 1.05 * a_max, j_max)
    assert (not E.verify_reference(faster, config, interval).ok
            or faster.duration == pytest.approx(rows[3]["t_motion_s"], rel=1e-9))
    slower = P.ruckig_reference("slower", config, 0.5 * a_max, j_max)
    assert slower.duration >= rows[3]["t_motion_s"]


def test_a_failing_planner_gives_an_error_row(config, cheap_settings) -> None:
    def plan(cfg, limits, model, x0, multistart):
        raise RuntimeError("no verified plan")

    rows = E.equal_guarantee_rows(config, masses=(7.5,), settings=cheap_settings,
                                  which=("planning", "motor"), execute=False, aostp_plan=plan)
    assert [(r["limits"], r["kind"]) for r in rows] == [("planning", "aostp"),
                                                        ("motor", "aostp")]
    assert all("no verified plan" in r["error"] for r in rows)
    assert "no verified plan" in E.format_equal_guarantee_table(rows)
    assert E.page_table(rows)[1] == []
