"""Branch maps (aostp_bench.study_branches): grouping of local optima, stored/best marking."""

from __future__ import annotations

from pathlib import Path

import pytest

from aostp_bench import study_branches as B
from aostp_common.config_schema import ConfigError

TOL = (5e-6, 2e-3)  # objective, t_f [s]


def _c(objective: float, t_f: float, source: str = "cold", verified: bool = True) -> dict:
    return {"objective": objective, "t_f": t_f, "energy": 8.0, "source": source,
            "verified": verified}


def test_starts_at_one_optimum_are_one_two_close_objectives_at_other_t_f_are_two() -> None:
    cands = [_c(1.977151, 1.3113), _c(1.977151 + 1e-7, 1.3113 + 1e-4, "left"),
             _c(1.977138, 1.3019), _c(1.978486, 1.3052), _c(1.0, 1.0, verified=False)]
    optima = B.distinct_optima(cands, *TOL)
    # 1.977138 and 1.977151 differ by 1.3e-5 (> tol) and 9 ms in t_f: two optima
    assert [round(o["objective"], 6) for o in optima] == [1.977138, 1.977151, 1.978486]
    assert optima[1]["count"] == 2 and optima[1]["sources"] == {"cold", "left"}
    # equal objective within tol but t_f 10 ms apart: still two optima
    two = B.distinct_optima([_c(2.0, 1.35), _c(2.0 + 1e-6, 1.36)], *TOL)
    assert len(two) == 2


def test_the_stored_optimum_is_marked_and_its_gap_to_the_best_given() -> None:
    rec = B.point_record(4.9, [_c(1.97752, 1.3020), _c(1.977524, 1.3114),
                               _c(1.9775234, 1.3114, "stored"), _c(9.0, 9.0, verified=False)],
                         *TOL)
    assert rec["best"] == 0 and rec["stored"] == 1
    assert rec["optima"][1]["sources"] == ["cold", "stored"]
    assert rec["stored_gap"] == pytest.approx(1.977524 - 1.97752 + 0.0, abs=1e-6)
    assert rec["stored_gap"] > 0 and rec["unverified"] == 1
    # a stored optimum no start met is its own entry; no stored, no mark
    alone = B.point_record(1.0, [_c(2.0, 1.3), _c(2.1, 1.8, "stored")], *TOL)
    assert alone["stored"] == 1 and alone["optima"][1]["sources"] == ["stored"]
    none = B.point_record(1.0, [_c(2.0, 1.3)], *TOL)
    assert none["stored"] is None and none["stored_gap"] is None
    empty = B.point_record(1.0, [_c(2.0, 1.3, verified=False)], *TOL)
    assert empty["optima"] == [] and empty["best"] is None


def test_branch_switches_name_the_interval_where_t_f_jumps() -> None:
    pts = [B.point_record(m, [_c(2.0, t, "stored")], *TOL)
           for m, t in ((4.88, 1.302), (4.89, 1.302), (4.90, 1.311), (4.91, 1.311))]
    sw = B.branch_switches(pts, "stored", 2e-3)
    assert [(s["from"], s["to"]) for s in sw] == [(4.89, 4.90)]


def test_the_config_loads_and_a_bad_value_is_named(tmp_path: Path) -> None:
    cfg = B.load_branches_config()
    assert cfg.lines.db2.scenario == 2 and 20.0 in cfg.sigma_sweep.chain_sigmas
    bad = tmp_path / "branches.yaml"
    bad.write_text(B.CONFIG_FILE.read_text().replace("max_branches: 6", "max_branches: 0"))
    with pytest.raises(ConfigError, match="max_branches"):
        B.load_branches_config(bad)
