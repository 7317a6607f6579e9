"""The soak script on a short schedule (slow; the 1000-bag soak is scripts/soak.py itself)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from ros_fixtures import child_env

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
@pytest.mark.timeout(5400)
def test_soak_60_bags(tmp_path: Path) -> None:
    out = tmp_path / "soak.json"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "soak.py"), "--bags", "60",
                           "--per-run", "9", "--seed", "11", "--out", str(out)],
                          capture_output=True, text=True, timeout=5300, env=child_env())
    report = json.loads(out.read_text())
    assert proc.returncode == 0, (report["failures"], proc.stdout[-3000:])
    assert report["bags"]["bags_finished"] == 60 and report["bags"]["bags_lost"] == 0
    assert report["faults_total"] > 0 and report["ok"]
