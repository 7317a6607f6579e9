"""Database files: round trip, and refusal of mismatching, truncated or corrupt files."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.database.storage import DatabaseError, load_database, read_manifest


def test_round_trip(tiny, tiny_file: Path) -> None:
    spec, records, _ = tiny
    contents = load_database(tiny_file, spec, default_config())
    np.testing.assert_array_equal(contents.x, np.stack([r.x for r in records]))
    np.testing.assert_array_equal(contents.jacobian, np.stack([r.jacobian for r in records]))
    for i, rec in enumerate(records):
        assert np.flatnonzero(contents.active[i]).tolist() == rec.active_rows.tolist()
        np.testing.assert_array_equal(contents.active_lam[i, rec.active_rows], rec.active_lam)
    manifest = read_manifest(tiny_file)
    assert manifest["points"] == len(records) and manifest["failed"] == 0
    assert manifest["software"]["casadi"]


def test_other_problem_definition_is_refused(tiny, tiny_file: Path) -> None:
    spec, _, _ = tiny
    other = default_config().with_problem(k_t=0.99, k_e=0.01)
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(tiny_file, spec, other)


def test_truncated_and_corrupt_files_are_refused(tiny, tiny_file: Path, tmp_path: Path) -> None:
    spec, _, _ = tiny
    data = tiny_file.read_bytes()
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(data[: len(data) // 2])
    with pytest.raises(DatabaseError, match="corrupt or truncated"):
        load_database(truncated, spec, default_config())
    corrupt = tmp_path / "corrupt.npz"
    flipped = bytearray(data)
    for i in range(200, len(flipped) - 200, 97):
        flipped[i] ^= 0xFF
    corrupt.write_bytes(bytes(flipped))
    with pytest.raises(DatabaseError):
        load_database(corrupt, spec, default_config())


def test_missing_file_says_how_to_build_it(tiny, tmp_path: Path) -> None:
    spec, _, _ = tiny
    with pytest.raises(DatabaseError, match="aostp db build"):
        load_database(tmp_path / "nothing.npz", spec, default_config())



def shifted(spec):
    import dataclasses

    return dataclasses.replace(spec, axes=(dataclasses.replace(spec.axes[0], start=7.01,
                                                               stop=7.08),))


def test_grid_change_invalidates(tiny, tiny_file: Path, tmp_path: Path) -> None:
    spec, _, _ = tiny
    copy = tmp_path / "copy.npz"
    shutil.copy(tiny_file, copy)
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(copy, shifted(spec), default_config())


def _rewrite_manifest(source: Path, target: Path, edit) -> None:
    import json

    with np.load(source) as data:
        arrays = {k: data[k] for k in data.files}
    manifest = json.loads(bytes(arrays["manifest"]).decode())
    edit(manifest)
    arrays["manifest"] = np.frombuffer(json.dumps(manifest).encode(), dtype=np.uint8)
    np.savez_compressed(target, **arrays)


def test_a_file_from_before_the_build_settings_left_the_hash_still_loads(
        tiny, tiny_file: Path, tmp_path: Path) -> None:
    """Files written when the hash covered the build settings (the committed databases):
    valid while their problem hash and grid are the current ones, refused otherwise."""
    spec, _, _ = tiny

    def legacy(manifest):
        manifest["hash"] = "0" * 64
        del manifest["build_settings"]

    old = tmp_path / "legacy.npz"
    _rewrite_manifest(tiny_file, old, legacy)
    assert load_database(old, spec, default_config()).x.shape == (spec.size, 21)
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(old, spec, default_config().with_problem(k_t=0.99, k_e=0.01))
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(old, shifted(spec), default_config())

    def other_hash(manifest):  # a current file with a wrong hash is refused as before
        manifest["hash"] = "0" * 64

    new = tmp_path / "wrong_hash.npz"
    _rewrite_manifest(tiny_file, new, other_hash)
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(new, spec, default_config())


def test_inner_points_round_trip_and_old_files_have_none(tiny, tiny_file: Path,
                                                         tmp_path: Path) -> None:
    from aostp_planner.database.storage import InnerPoints, write_inner_points

    spec, records, _ = tiny
    assert len(load_database(tiny_file, spec, default_config()).inner) == 0
    inner = InnerPoints.empty(21, 1)
    inner.append(1, 0.5, records[1].x + 1e-3, records[1].jacobian, records[1].objective)
    out = tmp_path / "inner.npz"
    write_inner_points(tiny_file, out, inner)
    got = load_database(out, spec, default_config())
    assert len(got.inner) == 1 and got.inner.left.tolist() == [1]
    np.testing.assert_array_equal(got.inner.x, inner.x)
    np.testing.assert_array_equal(got.inner.jacobian, inner.jacobian)
    np.testing.assert_array_equal(got.x, load_database(tiny_file, spec, default_config()).x)
    assert read_manifest(out)["inner_points"] == 1
