"""``aostp cell --stage1-start`` and ``--cell-config``: the planner gets ``stage1_start``, the
controller the cell.yaml path (and the launcher reads the same file); a bad file is refused."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from aostp_tools.errors import LaunchError
from aostp_tools.launcher import CellLauncher, Options

CELL_YAML = (Path(__file__).resolve().parents[2]
             / "packages/baggage_cell_sim/baggage_cell_sim/config/cell.yaml")


def _params(role: str, **kw) -> dict[str, str]:
    launcher = CellLauncher(Options(scenario=5, bags=3, sim_time=True, quiet=True, **kw))
    try:
        args = launcher._ros_args(role)
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    it = iter(args[1:])
    return dict(value.split(":=", 1) for _, value in zip(it, it, strict=True))


def test_stage1_start_and_cell_config_reach_their_nodes(tmp_path: Path) -> None:
    assert "stage1_start" not in _params("planner")           # measured_state.yaml's
    assert "cell_config" not in _params("controller")
    assert _params("planner", stage1_start="reference")["stage1_start"] == "reference"
    printed = tmp_path / "cell.yaml"
    printed.write_text(CELL_YAML.read_text().replace("kp: [400.0, 400.0, 400.0]",
                                                     "kp: [34.08, 34.08, 34.08]"))
    assert _params("controller", cell_config=printed)["cell_config"] == str(printed.resolve())


def test_a_bad_cell_config_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "cell.yaml"
    bad.write_text(CELL_YAML.read_text().replace("kp: [400.0, 400.0, 400.0]", "kp: fast"))
    with pytest.raises(LaunchError, match="--cell-config.*kp"):
        CellLauncher(Options(scenario=5, bags=3, sim_time=True, quiet=True, cell_config=bad))
