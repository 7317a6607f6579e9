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
