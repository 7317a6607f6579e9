"""`aostp plan`: JSON output and refusal of invalid input (exit code 2, one line)."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from aostp_planner.cli.main import main


def run_plan(capsys, *args: str) -> tuple[int, str, str]:
    code = main(["plan", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_deterministic_plan_prints_the_documented_fields(capsys) -> None:
    code, out, _ = run_plan(capsys, "--mass", "7.5", "--sample", "0.0", "0.2")
    assert code == 0
    result = json.loads(out)
    for key in ("t_f", "energy", "objective", "max_violation", "solve_time_s", "iterations",
                "status", "gamma", "active_constraints", "samples"):
        assert key in result
    assert len(result["gamma"]) == 32
    assert result["max_violation"] <= 1e-6
    assert result["objective"] == pytest.approx(0.9 * result["t_f"] + 0.1 * result["energy"])
    assert result["samples"][0]["theta"] == pytest.approx([0.0, 0.785, 1.57])
    assert np.linalg.norm(result["samples"][1]["thetadot"]) > 1.0


def test_target_point_uses_inverse_kinematics(capsys) -> None:
    code, out, _ = run_plan(capsys, "--mass", "5", "--target-point", "-0.969548", "0.981635",
                            "0.597007")
    assert code == 0
    theta_f = json.loads(out)["input"]["theta_f"]
    assert theta_f == pytest.approx([2.35, 1.047, 0.785], abs=2e-5)


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--mass", "-1"], "--mass"),
        (["--mean", "7", "--sigma", "-2"], "--sigma"),
        (["--mass", "7", "--target", "3.2", "1.0", "0.7"], "target joint 1"),
        (["--mass", "7", "--target-point", "3", "0", "0"], "unreachable"),
        (["--mass", "7", "--mean", "7"], "either --mass"),
        (["--mass", "7", "--kt", "1.5"], "k_t"),
    ],
)
def test_invalid_input_exits_2_with_one_line(capsys, args: list[str], needle: str) -> None:
    code, out, err = run_plan(capsys, *args)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1
    assert needle in err


def test_non_finite_numbers_are_refused_by_the_parser() -> None:
    proc = subprocess.run([sys.executable, "-m", "aostp_planner.cli.main", "plan", "--mass", "nan"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "not a finite number" in proc.stderr
    assert "Traceback" not in proc.stderr
