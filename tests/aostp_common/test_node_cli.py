"""Command-line habits of the node executables (aostp_common.node_cli): --help and --version
answered without starting ROS, one-line exit-2 errors, --ros-args passed through."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import version
from pathlib import Path

import pytest
from ros_fixtures import child_env

from aostp_common.node_cli import (
    OneLineArgumentParser,
    handle_node_cli,
    parameter_rows,
    split_ros_args,
)

BIN = Path(sys.executable).parent
NODES = {
    # console script: (module, distribution, a parameter its help must list)
    "aostp_planner_node": ("aostp_planner.planner_node", "aostp_planner", "stage1_start"),
    "aostp_estimator": ("aostp_estimator.estimator_node", "aostp_estimator", "window_samples"),
    "aostp_checkin": ("baggage_cell_sim.checkin_node", "baggage_cell_sim", "mixed_shares"),
    "aostp_vision": ("baggage_cell_sim.vision_node", "baggage_cell_sim", "box_rad"),
    "aostp_controller": ("baggage_cell_sim.controller_node", "baggage_cell_sim",
                         "lockstep_timeout_s"),
    "aostp_recorder": ("aostp_tools.recorder_node", "aostp_tools", "compression"),
}

NO_INIT = """
import sys, importlib, rclpy
def _refuse(*_a, **_k):
    raise SystemExit("rclpy.init was called")
rclpy.init = _refuse
module = importlib.import_module(sys.argv[1])
try:
    code = module.main(sys.argv[2:])
except SystemExit as exc:
    code = exc.code
sys.exit(code)
"""
"""Runs ``module.main([prog, *args])`` with rclpy.init replaced by a refusal (exit text)."""


def _run(argv: list[str], timeout: float = 60.0) -> subprocess.CompletedProcess[str]:
    return subprocess.run(argv, env=child_env(), capture_output=True, text=True,
                          timeout=timeout)


def test_split_ros_args_keeps_the_ros_part_unchanged() -> None:
    own, ros = split_ros_args(["--help", "--ros-args", "-p", "a:=1", "--", "-x",
                               "--ros-args", "-r", "__node:=n"])
    assert own == ["--help", "-x"]
    assert ros == ["--ros-args", "-p", "a:=1", "--", "--ros-args", "-r", "__node:=n"]


def test_one_line_parser_error(capsys: pytest.CaptureFixture[str]) -> None:
    parser = OneLineArgumentParser(prog="probe")
    parser.add_argument("--n", type=int)
    with pytest.raises(SystemExit) as exc:
        parser.parse_args(["--n", "x"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("probe: error: argument --n")


def test_ros_args_alone_continue_to_rclpy() -> None:
    import aostp_estimator.estimator_node as module

    for argv in (["prog", "--ros-args", "-p", "scenario:=5"], ["--ros-args", "-p", "x:=1"]):
        code, opts = handle_node_cli("aostp_estimator", module, argv)
        assert code is None and opts is not None, argv


def test_parameter_rows_read_the_declarations() -> None:
    import baggage_cell_sim.checkin_node as module

    rows = {r.name: r for r in parameter_rows(module)}
    assert rows["bags"].default == "20" and rows["bags"].allowed == "int (0, 999999)"
    assert rows["seed"].description == "seed of the mass draws"
    assert "faults" in rows


@pytest.mark.parametrize("script", sorted(NODES))
def test_help_does_not_start_ros(script: str) -> None:
    module, _dist, parameter = NODES[script]
    result = _run([sys.executable, "-c", NO_INIT, module, script, "--help",
                   "--ros-args", "-p", "scenario:=5"])
    assert result.returncode == 0, result.stderr
    assert "rclpy.init was called" not in result.stderr
    assert result.stdout.startswith(f"usage: {script}")
    assert "ROS parameters" in result.stdout and parameter in result.stdout


@pytest.mark.parametrize("script", sorted(NODES))
def test_console_script_version_and_bad_option(script: str) -> None:
    _module, dist, _parameter = NODES[script]
    result = _run([str(BIN / script), "--version"])
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"{script} {version(dist)}"
    bad = _run([str(BIN / script), "--no-such-option"])
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1, bad.stderr
    assert bad.stderr.startswith(f"{script}: error: unrecognized arguments: --no-such-option")
