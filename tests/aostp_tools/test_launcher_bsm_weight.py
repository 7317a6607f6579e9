"""``aostp cell --bsm-weight-uniform``: the planner gets the bsm_weight_* parameters."""

from __future__ import annotations

import shutil

import pytest

from aostp_planner.cli.main import main
from aostp_tools.launcher import CellLauncher, Options


def _planner_params(**kw) -> dict[str, str]:
    launcher = CellLauncher(Options(scenario=2, bags=3, sim_time=True, quiet=True, **kw))
    try:
        args = launcher._ros_args("planner")
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    it = iter(args[1:])
    return dict(value.split(":=", 1) for _, value in zip(it, it, strict=True))


def test_planner_parameters_of_the_bsm_weight_options() -> None:
    assert not any(k.startswith("bsm_weight") for k in _planner_params())   # planner.yaml's
    params = _planner_params(bsm_weight_uniform=True, bsm_weight_tolerance_kg=0.25)
    assert params["bsm_weight_model"] == "uniform"
    assert float(params["bsm_weight_tolerance_kg"]) == 0.25
    assert "bsm_weight_resolution_kg" not in params


@pytest.mark.parametrize(("args", "needle"), [
    (["--bsm-weight-tolerance", "0.2"], "need --bsm-weight-uniform"),
    (["--bsm-weight-uniform", "--bsm-weight-resolution", "0"], "--bsm-weight-resolution"),
    (["--bsm-weight-uniform", "--bsm-weight-tolerance", "-1"], "--bsm-weight-tolerance"),
])
def test_bad_bsm_weight_options_exit_2(capsys, args, needle) -> None:
    assert main(["cell", "--scenario", "2", "--bags", "1", *args]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and needle in err
