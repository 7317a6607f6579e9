"""The trajectory-family study (aostp_bench.study_families) and the control-effort gain sets."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from aostp_bench import study_families as F
from aostp_bench.control_effort_gains import GAIN_SETS, gain_cell, load_control_effort_config
from aostp_common.config_schema import ConfigError


@pytest.fixture(scope="module")
def quick() -> dict:
    return F.run(quick=True)


def test_quick_family_holds_the_claimed_properties(quick) -> None:
    s1 = quick["groups"]["s1"]
    cfg = F.load_families_config()
    assert len(s1["curves"]) == len(cfg.quick.masses_kg)
    ch = s1["checks"]
    assert ch["joins_start_and_end"] == 1.0 and ch["beta_ends_held"] == 1.0
    assert ch["beta_positive"] == 1.0 and ch["min_beta_inside"] > 0.0
    assert ch["t_f_min"] < ch["t_f_max"]
    curve = s1["curves"][0]["curve"]
    assert len(curve["t"]) == cfg.samples and np.asarray(curve["theta"]).shape == (3, cfg.samples)
    assert curve["beta"][0] == pytest.approx(0.1) and curve["beta"][-1] == pytest.approx(0.0)
    assert len(json.dumps(quick)) < 1_000_000


def test_a_trajectory_that_misses_its_end_fails_the_check(quick) -> None:
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    config = solver.config
    sol = solver.solve(solver.stage0_input(config.mass_model(7.5)))
    nominal = config.problem.nominal
    gt = sol.trajectory.gamma_theta.copy()
    gt[:, -1] += 0.05                       # ends 0.05 rad away from theta_f
    short = dataclasses.replace(sol.trajectory, gamma_theta=gt)
    ok = F.curve_checks(sol.trajectory, nominal.theta_0, nominal.theta_f, 0.1, 201)
    bad = F.curve_checks(short, nominal.theta_0, nominal.theta_f, 0.1, 201)
    assert ok["end_joint_error_rad"] < 1e-9 and bad["end_joint_error_rad"] == pytest.approx(0.05)
    cfg = F.load_families_config()
    rows = [{"checks": ok, "verified": True}, {"checks": bad, "verified": True}]
    assert F.family_checks(rows[:1], cfg.checks)["joins_start_and_end"] == 1.0
    assert F.family_checks(rows, cfg.checks)["joins_start_and_end"] == 0.0


def test_orderings_and_envelope() -> None:
    s = np.linspace(0.0, 1.0, 101)
    bump = np.sin(np.pi * s)
    assert F.ordered_share([3 * bump, 2 * bump, bump], s, (0.05, 0.95)) == 1.0
    assert F.ordered_share([bump, 2 * bump], s, (0.05, 0.95)) == 0.0
    crossing = [bump, bump + 0.1 * np.cos(np.pi * s)]   # crosses at s = 0.5
    assert 0.4 < F.ordered_share(crossing, s, (0.05, 0.95)) < 0.6
    family = np.stack([bump, 2 * bump])
    assert F.envelope_share(1.5 * bump, family, 0.0) == 1.0
    assert F.envelope_share(3 * bump + 1.0, family, 0.0) == 0.0


def test_a_bad_config_is_one_error_naming_the_key(tmp_path: Path) -> None:
    text = F.CONFIG_FILE.read_text().replace("order_share: 0.9", "order_share: 1.5")
    bad = tmp_path / "families.yaml"
    bad.write_text(text)
    with pytest.raises(ConfigError, match="order_share"):
        F.load_families_config(bad)


def test_draw_writes_one_png_per_family(quick, tmp_path: Path) -> None:
    paths = F.draw(quick, tmp_path)
    assert {p.name for p in paths} >= {"fig_families_s1.png"}
    assert all(p.stat().st_size < 300_000 for p in paths)


# -- control-effort gain sets ---------------------------------------------------------------------
def test_gain_sets_published_and_cell() -> None:
    from aostp_bench.peers import motion_only_cell

    base = motion_only_cell()
    pub = load_control_effort_config().published
    assert pub.kp == (34.08, 34.08, 34.08) and pub.kd == (0.89, 1.12, 1.34)   # (5.25)/(5.26)
    cell, rec = gain_cell("published", base)
    assert tuple(cell.controller.gains.kp) == pub.kp and rec["set"] == "published"
    assert "5.1.2" in rec["source"] and rec["protective_stop"] is pub.protective_stop
    same, rec_cell = gain_cell("cell", base)
    assert same is base and rec_cell["kp"] == list(base.controller.gains.kp)
    assert set(GAIN_SETS) == {"cell", "published"}
    with pytest.raises(ValueError, match="gain set"):
        gain_cell("printed", base)


def test_the_published_gains_reach_the_controller() -> None:
    """A 7.5 kg plan run with 0 kg: the lightly damped published gains leave a larger end
    error than the cell's (the gain option changes the simulation, not only the record)."""
    from aostp_bench import peers as P
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    config = solver.config
    traj = solver.solve(solver.stage0_input(config.mass_model(7.5))).trajectory
    base = P.motion_only_cell()
    err = {name: abs(P.execute(traj, 0.0, config, 7.5, gain_cell(name, base)[0])
                     ["final_error_theta3_rad"]) for name in GAIN_SETS}
    assert err["published"] > 2.0 * err["cell"]


def test_both_studies_are_registered() -> None:
    from aostp_bench import studies

    assert {"families", "control-effort-published-gains"} <= set(studies.STUDIES)
    assert studies.RUNNERS["families"] is F.run and studies.DRAWERS["families"] is F.draw
    assert "control-effort-published-gains" in studies.RUNNERS
