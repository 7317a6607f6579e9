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


def _soak_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("soak", ROOT / "scripts" / "soak.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_memory_growth_is_judged_after_the_warm_up() -> None:
    """A restarted node that loads its database (warm-up) passes; a steady leak does not."""
    soak = _soak_module()
    warm_up = {"first": 66.0, "last": 163.0, "series": [66.0, 150.0, 162.0, 162.5, 163.0]}
    leak = {"first": 150.0, "last": 170.0, "series": [150.0 + 0.5 * k for k in range(41)]}
    assert soak.steady_growth_mb(warm_up) == pytest.approx(1.0)
    assert soak.steady_growth_mb(leak) == pytest.approx(10.0)
    assert soak.steady_growth_mb({"first": 1.0, "last": 4.0, "series": []}) == 3.0
