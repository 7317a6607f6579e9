"""Chapter-9 course export (database/jump_curves.py) and the approximation-error statistics
(database/approx_error.py), on the tiny scenario-2 database and on synthetic numbers."""

from __future__ import annotations

import json
import math
from types import MappingProxyType

import numpy as np
import pytest

from aostp_common.config_schema import ConfigError
from aostp_planner.config import default_config
from aostp_planner.database.approx_error import (
    MEASURES,
    approximation_error,
    candidate_points,
    distribution,
    stratified,
)
from aostp_planner.database.jump_curves import (
    CONFIG_FILE,
    PublishedPoint,
    ScenarioCurves,
    free_coefficient_names,
    jump_curves,
    load_jump_curve_config,
    nearest_index,
)
from aostp_planner.database.jumps import FIELDS, jump_report
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.database.storage import load_database


@pytest.fixture(scope="module")
def database(tiny, tiny_file) -> TrajectoryDatabase:
    spec, _, _ = tiny
    config = default_config()
    return TrajectoryDatabase(spec, config, load_database(tiny_file, spec, config))


def _entry(at: float = 7.02, cut: float = 0.97) -> ScenarioCurves:
    point = PublishedPoint(zone="outside", joint=3, at=MappingProxyType({"mass": at}),
                           cut_times_s=(cut,), figures=("fig-9.10",))
    published = MappingProxyType({k: 0.01 for k in FIELDS})
    return ScenarioCurves(coefficient="beta3", coefficient_line=MappingProxyType({}),
                          coefficient_max_at=(), points=(point,), published=published)


def test_free_coefficient_names_follow_the_coefficient_layout() -> None:
    names = free_coefficient_names(8)
    assert len(names) == 21 and names[:2] == ["beta2", "beta3"] and names[6] == "theta1_3"
    assert names[-1] == "theta3_7"


def test_curves_agree_with_the_table_maxima_and_are_small_json(database) -> None:
    curves = jump_curves(database, _entry(), time_samples=20, window=2, node_count=2)
    line = curves["lines"][curves["coefficient_line"]]
    intervals = database.spec.shape[0] - 1
    assert len(line["p"]) == intervals and not any(line["singular"])
    report = jump_report(database, offgrid_points=0)
    # the per-interval maxima of the courses are the table's maxima (9.12)-(9.23), (9.6)
    for field, cols in (("theta_abs_rad", ["theta_1", "theta_2", "theta_3"]),
                        ("A_abs_m", ["A"]), ("coeff_rel_max", ["coeff_rel_max"])):
        ours = max(max(line[c]) for c in cols)
        assert ours == pytest.approx(report["outside"][field], rel=1e-3)
        assert curves["summary"][field] == pytest.approx(ours, rel=1e-3)
    # e_1 = e_0 - the first-order term: both at the right node, e_1 the smaller here (8.12)
    assert np.all(np.abs(line["e1"]) <= np.abs(line["e0"]))
    course = curves["points"][0]["course"]
    assert len(course["t"]) == 20 and np.array(course["theta"]).shape == (3, 20)
    assert course["maxima"]["theta_abs_rad"] <= report["outside"]["theta_abs_rad"] * 1.05
    assert len(line["cuts"]["0.97"]["theta"]) == intervals
    point = curves["points"][0]
    assert point["cut_maxima"][0]["theta"] <= point["line_maxima"]["theta_abs_rad"]
    assert course["t"][0] <= point["line_peak_time_s"]["theta"] <= course["t"][-1] + 0.05
    assert not curves["points"][0]["snapped"]
    assert len(curves["nodes"]) == 2 and len(curves["nodes"][0]["t"]) == 20
    assert len(json.dumps(curves)) < 1_000_000


def test_a_point_off_the_grid_is_snapped_to_the_nearest_node(database) -> None:
    idx, snapped = nearest_index(database, {"mass": 20.0})
    assert snapped and idx == [database.spec.shape[0] - 1]
    assert nearest_index(database, {"mass": 7.01}) == ([1], False)


def test_the_published_points_load_and_a_bad_coefficient_is_one_config_error(tmp_path) -> None:
    cfg = load_jump_curve_config()
    assert set(cfg.scenarios) == {2, 4, 5, 6, 7}
    assert cfg.scenarios[2].points[0].at["mass"] == 7.09
    bad = tmp_path / "jump_curves.yaml"
    bad.write_text(CONFIG_FILE.read_text().replace("coefficient: beta3", "coefficient: beta9",
                                                   1))
    with pytest.raises(ConfigError, match="coefficient"):
        load_jump_curve_config(bad)


# -- error statistics -----------------------------------------------------------------------
def test_distribution_quantiles_and_edge_cases() -> None:
    d = distribution([float(v) for v in range(1, 101)] + [math.nan, None])
    assert d["n"] == 100 and d["min"] == 1.0 and d["max"] == 100.0
    assert d["median"] == pytest.approx(50.5) and d["p90"] == pytest.approx(90.1)
    assert d["p99"] == pytest.approx(99.01)
    empty = distribution([math.nan])
    assert empty["n"] == 0 and empty["median"] is None and empty["max"] is None


def test_stratified_takes_one_index_per_stratum() -> None:
    rng = np.random.default_rng(1)
    idx = stratified(100, 10, rng)
    assert len(idx) == 10 and np.all(np.diff(idx) > 0)
    assert np.array_equal(idx // 10, np.arange(10))
    assert np.array_equal(stratified(5, 9, rng), np.arange(5))
    assert stratified(5, 0, rng).size == 0


def test_approximation_error_counts_every_sampled_lookup(database) -> None:
    cands = candidate_points(database)
    assert len(cands) == database.spec.shape[0] - 1
    assert all(kind == "midpoint" for kind, *_ in cands)
    rep = approximation_error(database, sample=2, multistart=0)
    assert rep["sample"] == 2 and rep["multistart_points"] == 0
    assert sum(m["count"] for m in rep["by_method"].values()) == 2
    assert set(rep["distributions"]) == set(MEASURES)
    d = rep["distributions"]["coeff_rel"]
    assert d["n"] == 2 - rep["unsolved"] and d["max"] < 1e-3
    # the lookup is never better than the best optimum by more than the solver tolerance
    assert rep["distributions"]["objective_gap_pct"]["min"] > -1e-3
