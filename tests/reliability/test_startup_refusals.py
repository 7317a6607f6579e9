"""Start-up refusals of the node processes (docs/reliability.md): exit code 2, one line on stderr.

* the planner with a doctored database folder (``database_dir``): a missing, truncated,
  corrupted file, or one built for another problem definition - the line names the file;
* every node with a parameter of the wrong type or out of range - the line names the
  parameter; the fault schedules (``faults``) of check-in, estimator and vision likewise.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from ros_fixtures import child_env

BIN = Path(sys.executable).parent


def _run(exe: str, *params: str, args: tuple[str, ...] = ()) -> subprocess.CompletedProcess:
    cmd = [str(BIN / exe), *args]
    if params:
        cmd += ["--ros-args", *[x for p in params for x in ("-p", p)]]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=child_env())


def _one_line_refusal(proc: subprocess.CompletedProcess, *needles: str) -> str:
    assert proc.returncode == 2, (proc.returncode, proc.stdout[-2000:], proc.stderr[-2000:])
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def _doctor(kind: str, path: Path) -> None:
    if kind == "truncated":
        buf = Path(path.with_suffix(".full.npz"))
        np.savez_compressed(buf, x=np.zeros((200, 21)),
                            manifest=np.frombuffer(b'{"format": "aostp-db/1"}', dtype=np.uint8))
        data = buf.read_bytes()
        path.write_bytes(data[: len(data) // 2])
    elif kind == "corrupted":
        path.write_bytes(b"PK\x03\x04" + bytes(range(256)) * 8)
    elif kind == "other_problem":
        manifest = {"format": "aostp-db/1", "scenario": 2, "hash": "0" * 64, "points": 0}
        np.savez_compressed(path, manifest=np.frombuffer(json.dumps(manifest).encode(),
                                                         dtype=np.uint8))


@pytest.mark.parametrize("kind,text", [
    ("missing", "missing"),
    ("truncated", "corrupt or truncated"),
    ("corrupted", "corrupt or truncated"),
    ("other_problem", "another problem definition"),
])
def test_planner_refuses_a_doctored_database(tmp_path: Path, kind: str, text: str) -> None:
    db = tmp_path / "scenario2.npz"
    _doctor(kind, db)
    proc = _run("aostp_planner_node", "scenario:=2", "require_databases:=true",
                f"database_dir:={tmp_path}")
    _one_line_refusal(proc, "database 2", str(db), text)


NODE_PARAMS = [
    ("aostp_planner_node", "t_1:=seven", "'t_1'"),
    ("aostp_planner_node", "scenario:=9", "'scenario'"),
    ("aostp_estimator", "t_1:=seven", "t_1"),
    ("aostp_estimator", "window_samples:=12", "'window_samples'"),
    ("aostp_estimator", "faults:=2:banana", "'faults'"),
    ("aostp_vision", "box_rad:=[0.9,0.0,0.0]", "'box_rad'"),
    ("aostp_vision", "faults:=x:nan", "'faults'"),
    ("aostp_checkin", "faults:=1:heavy,1:malformed", "'faults'"),
    ("aostp_checkin", "interval_s:=-1.0", "interval_s"),
    ("aostp_controller", "real_time_factor:=fast", "real_time_factor"),
    ("aostp_controller", "planner_timeout_s:=-3.0", "planner_timeout_s"),
]


@pytest.mark.parametrize("exe,param,name", NODE_PARAMS,
                         ids=[f"{e}-{p}" for e, p, _ in NODE_PARAMS])
def test_bad_parameter_is_refused_naming_it(exe: str, param: str, name: str) -> None:
    _one_line_refusal(_run(exe, param), name)


def test_recorder_refuses_a_bad_option(tmp_path: Path) -> None:
    proc = _run("aostp_recorder", args=("-o", str(tmp_path / "bag"), "--chunk-size", "-5"))
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and "chunk" in proc.stderr
