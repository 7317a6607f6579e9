"""A build through a Dask scheduler and worker started as separate processes on this machine
(what ``aostp db build --scheduler tcp://HOST:PORT`` uses) equals the serial build."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.distributed import Checkpoint, Progress, build_with_dask

pytestmark = pytest.mark.slow


def _dask(*args: str) -> list[str]:
    return [str(Path(sys.executable).parent / "dask"), *args]


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)


@pytest.fixture()
def remote_scheduler(tmp_path: Path):
    pytest.importorskip("dask.distributed")
    if not (Path(sys.executable).parent / "dask").exists():
        pytest.skip("no dask command in this environment")
    from dask.distributed import Client

    info = tmp_path / "scheduler.json"
    logs = [(tmp_path / "scheduler.log").open("w"), (tmp_path / "worker.log").open("w")]
    procs = [subprocess.Popen(_dask("scheduler", "--host", "127.0.0.1", "--port", "0",
                                    "--no-dashboard", "--scheduler-file", str(info)),
                              stdout=logs[0], stderr=subprocess.STDOUT, start_new_session=True)]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert info.exists(), (tmp_path / "scheduler.log").read_text()
        procs.append(subprocess.Popen(
            _dask("worker", "--scheduler-file", str(info), "--nthreads", "1", "--nworkers", "1",
                  "--host", "127.0.0.1", "--no-dashboard"),
            stdout=logs[1], stderr=subprocess.STDOUT, start_new_session=True))
        client = Client(scheduler_file=str(info), timeout=60)
        try:
            client.wait_for_workers(1, timeout=120)
            address = client.scheduler.address
            assert address.startswith("tcp://127.0.0.1:")
            yield client
        finally:
            client.close()
    finally:
        for proc in reversed(procs):
            _stop(proc)
        for log in logs:
            log.close()


def test_build_on_a_remote_scheduler_equals_the_serial_build(tiny, remote_scheduler,
                                                             tmp_path: Path) -> None:
    spec, serial, _ = tiny
    records, stats = build_with_dask(spec, default_config(), remote_scheduler,
                                     Checkpoint(tmp_path / "ck"), Progress(spec.size, quiet=True))
    assert len(remote_scheduler.scheduler_info()["workers"]) == 1
    for a, b in zip(records, serial, strict=True):
        assert a.status == b.status == 0
        np.testing.assert_allclose(a.x, b.x, atol=1e-10)
        np.testing.assert_allclose(a.jacobian, b.jacobian, atol=1e-7)
        assert a.objective == pytest.approx(b.objective, rel=1e-12)
    assert stats["anchors"] == 1
