"""Grid specifications of section 8.1 from grids.yaml."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aostp_common.config_schema import ConfigError
from aostp_planner.database.spec import default_grids, load_grids


@pytest.mark.parametrize(("scenario", "shape"), [(2, (1496,)), (4, (101, 30)), (5, (496, 5)),
                                                  (6, (11, 11, 11)), (7, (11, 11, 11))])
def test_dissertation_grid_sizes(scenario: int, shape: tuple[int, ...]) -> None:
    spec = default_grids()[scenario]
    assert spec.shape == shape
    lines = spec.lines()
    covered = np.sort(np.concatenate(lines))
    np.testing.assert_array_equal(covered, np.arange(spec.size))
    # along each line only the direction component changes, in increasing order
    d = spec.direction_index
    for line in lines[:3]:
        pts = spec.points[line]
        assert np.all(np.diff(pts[:, d]) > 0)
        others = np.delete(pts, d, axis=1)
        assert np.all(others == others[0])


def test_grid_values_match_8_37_to_8_41() -> None:
    g = default_grids()
    assert g[2].axes[0].values[[0, -1]] == pytest.approx([0.15, 15.10])
    assert g[4].axes[1].values[[0, -1]] == pytest.approx([1.6, 4.5])
    assert g[5].axes[0].values[[0, -1]] == pytest.approx([0.15, 15.0])
    assert g[6].axes[2].values[[0, -1]] == pytest.approx([0.780, 0.790])
    assert dict(g[7].fixed) == {"mass_mean": 7.5, "mass_sigma": 2.5}
    assert g[5].stage == 1 and g[7].stage == 0


def test_bad_grid_config_names_the_parameter(tmp_path: Path) -> None:
    text = (Path(load_grids.__code__.co_filename).parent.parent / "config" / "grids.yaml"
            ).read_text()
    bad = text.replace("direction: mass\n", "direction: weight\n", 1)
    file = tmp_path / "grids.yaml"
    file.write_text(bad)
    with pytest.raises(ConfigError, match=r"grids.scenarios.2.direction"):
        load_grids(file)
    file.write_text(text.replace("step: 0.01}", "step: -0.01}", 1))
    with pytest.raises(ConfigError, match=r"grids.scenarios.2.axes\[0\]"):
        load_grids(file)
