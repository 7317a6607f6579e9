"""The build: Dask LocalCluster equals the serial build; an interrupted build resumes."""

from __future__ import annotations

import dataclasses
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


def test_a_full_best_of_pass_finds_nothing_better_than_the_build(tiny) -> None:
    """The targeted propagation leaves no point that a neighbour's warm solve beats."""
    from aostp_planner.database.pipeline import builder_for

    spec, records, _ = tiny
    b = builder_for(spec, default_config(), None)
    line = spec.lines()[0].tolist()
    sols, changed = b.best_of(line, [b.solution_from_record(r) for r in records])
    assert changed == 0, [s.objective for s in sols]


def test_propagation_carries_a_verified_optimum_across_unverified_points(tiny) -> None:
    import dataclasses

    from aostp_planner.database.pipeline import builder_for

    spec, records, _ = tiny
    b = builder_for(spec, default_config(), None)
    line = spec.lines()[0].tolist()
    sols = [b.solution_from_record(r) for r in records]
    good = [s.objective for s in sols]
    sols[3] = dataclasses.replace(sols[3], success=False)
    sols[4] = dataclasses.replace(sols[4], success=False)
    changed = b.propagate(line, sols, [(3, 2)])
    assert changed == 2
    assert all(s.verified for s in sols)
    np.testing.assert_allclose([s.objective for s in sols], good, rtol=1e-6)


def test_build_settings_do_not_change_what_a_database_is_valid_for(tiny) -> None:
    from aostp_planner.database.storage import database_hash

    spec, _, _ = tiny
    other = dataclasses.replace(spec, build=dataclasses.replace(spec.build, chunk=99,
                                                                 backward_pass=1))
    assert database_hash(default_config(), other) == database_hash(default_config(), spec)


def test_relax_cuts_an_inherited_margin_back_to_what_the_point_needs(tiny) -> None:
    """A warm start's larger tightening margin costs objective; relax recovers it."""
    from aostp_planner.database.pipeline import builder_for

    spec, records, _ = tiny
    b = builder_for(spec, default_config(), None)
    sol = b.solution_from_record(records[2])
    inflated = {**sol.margins}
    key = ("thetadot_sq", 0)
    inflated[key] = inflated.get(key, 0.0) + 3e-5
    worse = b.solver.solve(sol.input, warm=dataclasses.replace(sol, margins=inflated))
    assert worse.verified
    if worse.objective <= sol.objective * (1 + 1e-7):
        pytest.skip("this limit is not active at the point: the margin costs nothing")
    relaxed = b.relax(worse)
    assert relaxed.verified
    assert relaxed.objective < worse.objective
    assert relaxed.objective == pytest.approx(sol.objective, rel=1e-6)
    assert relaxed.margins[key] < inflated[key]
