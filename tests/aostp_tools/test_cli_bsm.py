"""``aostp bsm parse|encode`` (aostp_tools.cli_bsm)."""

from __future__ import annotations

import configparser
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import aostp_common
import aostp_planner
import aostp_tools
from aostp_common.bsm import parse_bsm
from aostp_tools.cli_bsm import main

MALFORMED = Path(__file__).parents[1] / "data" / "malformed_bsm"
SAMPLE = Path(aostp_common.__file__).parent / "data" / "sample_flight.bsm"
TOOLS_SETUP_CFG = Path(aostp_tools.__file__).parents[1] / "setup.cfg"
COMMON_SETUP_CFG = Path(aostp_common.__file__).parents[1] / "setup.cfg"


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, list[str]]:
    code = main(["bsm", *argv])
    out, err = capsys.readouterr()
    return code, out, err.splitlines()


def test_valid_file_prints_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "parse", str(SAMPLE))
    assert code == 0 and err == []
    entries = json.loads(out)
    assert [e["valid"] for e in entries] == [True] * 5
    assert [e["tag_numbers"] for e in entries][0] == ["0220123456"]
    assert [e["weight_kg"] for e in entries][:3] == [23.0, 6.8, 11.4]
    assert entries[3]["weight_unit"] == "L" and entries[4]["weight_kg"] is None
    assert all(e["reject_reason"] == "" and e["category"] == 3 for e in entries)
    assert entries[0]["flight"] == "LH400" and entries[0]["line"] == 1


def test_category_option(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "parse", "--category", "LH=2", str(SAMPLE))
    assert code == 0 and {e["category"] for e in json.loads(out)} == {2}
    code, out, err = _run(capsys, "parse", "--category", "LH=7", str(SAMPLE))
    assert code == 2 and len(err) == 1 and "--category" in err[0] and out == ""


@pytest.mark.parametrize("name", ["bad_tag.bsm", "truncated.bsm", "non_ascii.bsm",
                                  "binary_garbage.bsm", "duplicated_tag.bsm"])
def test_malformed_file_exits_2_with_one_line(capsys: pytest.CaptureFixture[str],
                                              name: str) -> None:
    code, out, err = _run(capsys, "parse", str(MALFORMED / name))
    assert code == 2
    assert len(err) == 1 and "message 1 (line 1):" in err[0], err
    assert "Traceback" not in err[0]
    [entry] = json.loads(out)
    assert entry["valid"] is False and entry["reject_reason"] in err[0]


def test_mixed_stream_prints_all_and_one_line_per_bad_message(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad1 = (MALFORMED / "zero_weight.bsm").read_text()
    bad2 = (MALFORMED / "bad_tag.bsm").read_text()
    path = tmp_path / "mixed.bsm"
    path.write_bytes(SAMPLE.read_bytes() + (bad1 + bad2).encode())
    code, out, err = _run(capsys, "parse", str(path))
    assert code == 2
    entries = json.loads(out)
    assert [e["valid"] for e in entries] == [True] * 5 + [False, False]
    assert len(err) == 2
    assert "message 6" in err[0] and "element .W/" in err[0]
    assert "message 7" in err[1] and "element .N/" in err[1]


def test_stdin(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(SAMPLE.read_bytes())))
    code, out, err = _run(capsys, "parse", "-")
    assert code == 0 and len(json.loads(out)) == 5 and err == []


def test_missing_and_empty_files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "parse", str(tmp_path / "nope.bsm"))
    assert code == 2 and len(err) == 1 and "No such file" in err[0] and out == ""
    empty = tmp_path / "empty.bsm"
    empty.write_text("")
    code, out, err = _run(capsys, "parse", str(empty))
    assert code == 2 and err == [f"aostp bsm parse: {empty}: no BSM found"]
    assert json.loads(out) == []


def test_encode(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "encode", "--tag", "0220123456", "--flight", "LH400",
                          "--date", "15MAR", "--destination", "JFK", "--weight-kg", "7.26")
    assert code == 0 and err == []
    assert out.endswith("ENDBSM\r\n") and ".W/K/1/7.3\r\n" in out
    msg = parse_bsm(out)
    assert (msg.tag_number, msg.flight, msg.weight_kg) == ("0220123456", "LH400", 7.3)
    code, out, _ = _run(capsys, "encode", "--tag", "0220123456", "--flight", "LH400",
                        "--date", "15MAR", "--destination", "JFK", "--pieces", "2", "--lf")
    assert code == 0 and ".W/P/2\n" in out and "\r" not in out
    code, out, err = _run(capsys, "encode", "--tag", "12345", "--flight", "LH400",
                          "--date", "15MAR", "--destination", "JFK")
    assert code == 2 and out == ""
    assert err == ["aostp bsm encode: error: element .N/: tag number must be 10 digits, "
                   "got '12345'"]


def test_separate_process_no_traceback() -> None:
    roots = [Path(m.__file__).parents[1] for m in (aostp_common, aostp_tools, aostp_planner)]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [*map(str, roots), os.environ.get("PYTHONPATH", "")]))
    result = subprocess.run(
        [sys.executable, "-m", "aostp_tools.cli_bsm", "bsm", "parse",
         str(MALFORMED / "negative_weight.bsm")],
        capture_output=True, text=True, env=env, timeout=60)
    assert result.returncode == 2
    assert result.stderr.splitlines() == [
        f"aostp bsm parse: {MALFORMED / 'negative_weight.bsm'}: message 1 (line 1): "
        "element .W/: weight must be > 0, got negative '-5'"]
    assert json.loads(result.stdout)[0]["valid"] is False


def test_entry_point_is_declared() -> None:
    tools, common = configparser.ConfigParser(), configparser.ConfigParser()
    tools.read(TOOLS_SETUP_CFG)
    common.read(COMMON_SETUP_CFG)
    commands = tools["options.entry_points"]["aostp.commands"].split("\n")
    assert "bsm = aostp_tools.cli_bsm:register" in [c.strip() for c in commands]
    assert "data/*.bsm" in common["options.package_data"]["aostp_common"]
