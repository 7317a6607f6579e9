"""Command-line habits of every ``aostp`` subcommand: --help, --version, one-line exit-2
errors, --json where the output is the result."""

from __future__ import annotations

import json
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import pytest
from ros_fixtures import child_env

AOSTP = str(Path(sys.executable).parent / "aostp")
COMMANDS = sorted(ep.name for ep in entry_points(group="aostp.commands"))


def _aostp(*args: str, timeout: float = 60.0) -> subprocess.CompletedProcess[str]:
    return subprocess.run([AOSTP, *args], env=child_env(), capture_output=True, text=True,
                          timeout=timeout)


def test_every_command_is_registered() -> None:
    assert {"plan", "db", "bag", "bsm", "topic", "cell", "bench", "study", "report"} <= set(
        COMMANDS)


@pytest.mark.parametrize("command", COMMANDS)
def test_help_version_and_bad_option(command: str) -> None:
    help_ = _aostp(command, "--help")
    assert help_.returncode == 0, help_.stderr
    assert help_.stdout.startswith(f"usage: aostp {command}")
    ver = _aostp(command, "--version")
    assert ver.returncode == 0 and ver.stdout.startswith(f"aostp {command} "), ver.stderr
    bad = _aostp(command, "--no-such-option")
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1, bad.stderr
    assert bad.stderr.startswith(f"aostp {command}: error: ") or bad.stderr.startswith(
        "aostp: error: unrecognized arguments: --no-such-option"), bad.stderr


def test_bad_value_of_a_subcommand_is_one_line() -> None:
    bad = _aostp("plan", "--mass", "heavy")
    assert bad.returncode == 2 and bad.stdout == ""
    assert len(bad.stderr.strip().splitlines()) == 1, bad.stderr
    assert bad.stderr.startswith("aostp plan: error: argument --mass")


def test_plan_accepts_json() -> None:
    result = _aostp("plan", "--json", "--mass", "7")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["success"] is True and out["t_f"] > 0.0


def test_bag_info_json(tmp_path: Path) -> None:
    sys.path.insert(0, str(Path(__file__).parent))
    from test_bag_tools import write_bag

    bag = write_bag(tmp_path / "bag")
    result = _aostp("bag", "info", "--json", str(bag))
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["message_count"] == 7 and info["duration_ns"] > 0
    assert set(info["topics"]) == {"/probe/bag_string", "/probe/bag_cycle"}


def test_bsm_parse_accepts_json(tmp_path: Path) -> None:
    bsm = _aostp("bsm", "encode", "--tag", "0220123456", "--flight", "LH400", "--date", "15MAR",
                 "--destination", "JFK", "--weight-kg", "17.5")
    assert bsm.returncode == 0, bsm.stderr
    (tmp_path / "one.bsm").write_text(bsm.stdout)
    result = _aostp("bsm", "parse", "--json", str(tmp_path / "one.bsm"))
    assert result.returncode == 0, result.stderr
    assert len(json.loads(result.stdout)) == 1


def test_db_build_accepts_json() -> None:
    result = _aostp("db", "build", "--help")
    assert result.returncode == 0 and "--json" in result.stdout
