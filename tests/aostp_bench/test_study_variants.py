"""``aostp study variants``: its config, the pure pieces, the unbuilt-variant report and the
figures, on tiny synthetic inputs (no database build, no solve)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from aostp_bench.study_variants import (
    _text,
    active_shares,
    downsample,
    draw,
    interval_list,
    load_variants_config,
    study_databases,
    summary,
)
from aostp_common.config_schema import ConfigError


def test_config_loads_and_names_the_published_values() -> None:
    cfg = load_variants_config()
    assert cfg.published.scenario5_t_f_kt099_s == 1.25
    assert cfg.published.inequality_constraints == 3800
    assert {"s2-kt099", "s5-kt099-line", "s5-t005-line"} <= set(cfg.variants)
    assert cfg.variants["s5-t005-line"].t_1 == 0.05 and cfg.variants["s2-kt099"].k_t == 0.99
    assert cfg.sigma_sweep.values[0] == cfg.sigma_sweep.start_kg


def test_a_bad_key_names_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "variants.yaml"
    text = (Path(__file__).parents[2] / "packages/aostp_bench/aostp_bench/config/"
            "variants.yaml").read_text()
    bad.write_text(text.replace("curve_points: 250", "curve_points: 3"))
    with pytest.raises(ConfigError, match="curve_points"):
        load_variants_config(bad)


def test_downsample_keeps_both_ends() -> None:
    assert list(downsample(5, 10)) == [0, 1, 2, 3, 4]
    idx = downsample(1496, 250)
    assert idx[0] == 0 and idx[-1] == 1495 and len(idx) <= 250
    assert np.all(np.diff(idx) > 0)


def test_interval_list_and_shares() -> None:
    p = np.array([1.0, 1.1, 1.2, 1.3])
    assert interval_list(np.array([False, True, False]), p) == [[1.1, 1.2]]
    active = np.zeros((3, 10), dtype=bool)
    active[0, :2] = active[1, :1] = active[2, :9] = True
    s = active_shares(active, np.array([0, 0, 1]))       # the failed point is left out
    assert s["points"] == 2 and s["active_mean"] == pytest.approx(15.0)
    assert s["active_min"] == pytest.approx(10.0) and s["inactive_mean"] == pytest.approx(85.0)
    assert active_shares(active, np.ones(3))["points"] == 0


def test_an_unbuilt_variant_is_reported_with_its_command(tmp_path: Path) -> None:
    cfg = replace(load_variants_config(), directory="nothing-here")
    out = study_databases(cfg, root=tmp_path)
    row = out["s5-t005-line"]
    assert row["built"] is False
    assert "--t1 0.05" in row["command"] and "--scenario 5" in row["command"]
    assert "--axis mass_sigma=0.04:0.04:0.01" in out["s5-kt099-t005-line"]["command"]


def _tiny_result() -> dict:
    line = {"fixed": {}, "singular_intervals": 1, "intervals": [[1.0, 1.1]],
            "p": [1.0, 1.1, 1.2], "coefficient": [0.2, 2.4, 2.41],
            "t_f_s": [0.98, 0.99, 0.99], "criterion_ratio_max": 2.0, "energy": [17.0, 17.5, 18.0]}
    s4_lines = [{**line, "fixed": {"mass_sigma": s}, "p": [6.0, 6.3, 6.6]}
                for s in (1.5, 1.6)]
    base = {"config": {"k_t": 0.9, "t_1": 0.2}, "lines": [line], "singular_on_lines": 0,
            "t_f_s": [1.3, 1.35], "criterion_ratio_max": 0.1}
    row = {"built": True, "config": {"k_t": 0.99, "t_1": 0.2}, "singular_intervals": 1,
           "intervals": 2, "lines": [line], "failed": 0, "t_f_s": [0.98, 0.99],
           "criterion_ratio_max": 2.0, "energy": [17.0, 18.0], "coefficient": "beta_5",
           "baseline_result": base}
    return {
        "variants": {"s2-kt099": row, "s4-kt099": {**row, "lines": s4_lines},
                     "s5-t005-line": {"built": False, "command": "aostp db build; jumps"}},
        "sigma_sweep": {"mean_kg": 10.0, "sigma_kg": [1.0, 2.0], "beta_4": [1.0, 1.1],
                        "beta_3": [2.0, 2.5], "beta_4_singular": [],
                        "beta_3_singular": [[1.0, 2.0]], "multistart_replaced": 0,
                        "published_singular_sigma_kg": [16.5, 16.7]},
        "active_shares": {"2": {"points": 2, "rows": 10, "active_mean": 15.0,
                                "active_min": 10.0, "active_max": 20.0,
                                "inactive_mean": 85.0}},
        "published": {"active_percent": [15.2, 16.8], "inactive_percent": [83.2, 84.8],
                      "inequality_constraints": 3800},
    }


def test_summary_text_and_figures(tmp_path: Path) -> None:
    result = _tiny_result()
    s = summary(result)
    assert s["s2_kt099"]["singular_intervals"] == 1
    assert s["s2_kt099"]["baseline_singular_on_lines"] == 0
    assert s["sigma_sweep"] == {"beta_4_singular": 0, "beta_3_singular": 1, "points": 2}
    assert s["shares"]["active_min"] == 15.0 and s["db2"]["inactive_mean"] == 85.0
    text = _text(result)
    assert "s5-t005-line" in text and "not built" in text
    names = {p.name for p in draw(result, tmp_path)}
    assert {"fig_8_15.png", "fig_8_17.png", "fig_8_19.png", "fig_8_20.png", "fig_8_21.png",
            "fig_8_34.png", "fig_8_35.png", "fig_8_28.png", "fig_8_29.png"} <= names
    assert "fig_8_13.png" not in names            # its variant is not built
    assert all((tmp_path / n).stat().st_size > 1000 for n in names)


def test_energy_claims_of_figs_8_20_and_8_21() -> None:
    from aostp_bench.study_variants import energy_claims

    p = [6.0, 6.3, 6.6]
    lines = [{"fixed": {"mass_sigma": 2.1}, "p": p, "energy": [17.0, 17.5, 18.1]},
             {"fixed": {"mass_sigma": 1.5}, "p": p, "energy": [18.0, 18.4, 19.0]}]
    det = {"p": [5.0, 7.0], "energy": [18.5, 19.5]}
    got = energy_claims(lines, det)
    assert got["decreasing_with_sigma"] == 1.0 and got["growing_with_mean"] == 1.0
    assert got["robust_below_deterministic"] == 1.0
    lines[0]["energy"][1] = 18.5                       # one mean where sigma 2.1 is not below
    det["energy"] = [18.0, 18.2]
    got = energy_claims(lines, det)
    assert got["decreasing_with_sigma"] == 2 / 3
    # deterministic 18.1 / 18.13 / 18.16 at 6.0 / 6.3 / 6.6 kg: 18.0, 17.0 and 18.1 lie below
    assert got["robust_below_deterministic"] == 0.5
    assert energy_claims(lines[:1], None)["robust_below_deterministic"] != 0.0   # NaN
