"""A tiny scenario-2 database, built once per session with the real solver."""

from __future__ import annotations

from pathlib import Path

import pytest
from planner_db_helpers import tiny_spec

from aostp_planner.config import default_config
from aostp_planner.database.build import PointRecord
from aostp_planner.database.pipeline import build_serial
from aostp_planner.database.spec import Axis, GridSpec
from aostp_planner.database.storage import save_database
from aostp_planner.problem import AostpProblem


@pytest.fixture(scope="session")
def tiny() -> tuple[GridSpec, list[PointRecord], dict]:
    spec = tiny_spec()
    records, stats = build_serial(spec, default_config())
    return spec, records, stats


@pytest.fixture(scope="session")
def tiny_file(tiny, tmp_path_factory) -> Path:
    spec, records, stats = tiny
    path = tmp_path_factory.mktemp("db") / "scenario2.npz"
    n_rows = len(AostpProblem(default_config()).row_layout)
    save_database(path, spec, default_config(), records, None, n_rows, stats)
    return path


@pytest.fixture(scope="session")
def axis() -> Axis:
    return tiny_spec().axes[0]
