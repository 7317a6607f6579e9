"""The build: Dask LocalCluster equals the serial build; an interrupted build resumes."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.distributed import Checkpoint, Progress, build_with_dask


@pytest.fixture(scope="module")
def client():
    from aostp_planner.database.distributed import local_client

    c, _ = local_client(2)
    yield c
    c.close()


def test_every_point_is_verified_and_best_of_ran(tiny) -> None:
    spec, records, stats = tiny
    assert all(r.status == 0 for r in records)
    assert max(r.max_violation for r in records) <= 1e-6
    assert stats["best_of_changed"][-1] == 0
    assert {r.method for r in records} <= {"anchor", "continuation", "best_of"}
    assert all(r.jacobian.shape == (21, 1) and np.all(np.isfinite(r.jacobian)) for r in records)


@pytest.fixture(scope="module")
def dask_build(tiny, client, tmp_path_factory):
    spec, _, _ = tiny
    folder = tmp_path_factory.mktemp("checkpoint")
    records, _ = build_with_dask(spec, default_config(), client, Checkpoint(folder),
                                 Progress(spec.size, quiet=True))
    return records, folder


def test_dask_build_equals_serial_build(tiny, dask_build) -> None:
    _, serial, _ = tiny
    records, _ = dask_build
    for a, b in zip(records, serial, strict=True):
        np.testing.assert_allclose(a.x, b.x, atol=1e-10)
        np.testing.assert_allclose(a.jacobian, b.jacobian, atol=1e-7)


def test_interrupted_build_resumes_from_its_checkpoint(tiny, dask_build, client,
                                                       tmp_path) -> None:
    spec, _, _ = tiny
    first, folder = dask_build
    for f in folder.glob("*.pkl"):
        shutil.copy(f, tmp_path / f.name)
    # a crash after the anchors and the first chunk: the later units are gone
    for f in tmp_path.glob("*.pkl"):
        if f.name.startswith("best") or f.name == "chunk-1.pkl":
            f.unlink()
    (tmp_path / "anchor-0.pkl").write_bytes(b"cut off mid-write")
    submitted = []
    original = client.submit

    def counting_submit(fn, *args, **kwargs):
        submitted.append(fn.__name__)
        return original(fn, *args, **kwargs)

    client.submit = counting_submit
    try:
        resumed, _ = build_with_dask(spec, default_config(), client, Checkpoint(tmp_path),
                                     Progress(spec.size, quiet=True))
    finally:
        client.submit = original
    assert submitted.count("unit_anchor") == 1          # only the corrupt one is redone
    assert submitted.count("unit_chunk") == 1            # chunk-0 came from the checkpoint
    for a, b in zip(first, resumed, strict=True):
        np.testing.assert_allclose(a.x, b.x, atol=1e-10)
