"""The interface definitions: installed copies match the sources; every field is documented."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

SOURCE = Path(__file__).resolve().parents[2] / "packages" / "aostp_msgs_py"
INSTALLED = Path(sys.prefix) / "share" / "aostp_msgs"
DEFINITIONS = sorted(SOURCE.glob("msg/*.msg")) + sorted(SOURCE.glob("srv/*.srv"))


def test_sources_exist() -> None:
    assert len(DEFINITIONS) >= 9


@pytest.mark.parametrize("source", DEFINITIONS, ids=lambda p: p.name)
def test_installed_definition_matches_source(source: Path) -> None:
    installed = INSTALLED / source.parent.name / source.name
    assert installed.is_file(), f"{installed} missing: run `make bootstrap`"
    assert installed.read_text() == source.read_text(), f"{installed} is stale: `make bootstrap`"


@pytest.mark.parametrize("source", DEFINITIONS, ids=lambda p: p.name)
def test_listed_in_cmakelists(source: Path) -> None:
    cmake = (SOURCE / "CMakeLists.txt").read_text()
    assert f'"{source.parent.name}/{source.name}"' in cmake


@pytest.mark.parametrize("source", DEFINITIONS, ids=lambda p: p.name)
def test_every_field_and_constant_has_a_comment(source: Path) -> None:
    undocumented = [
        line for line in source.read_text().splitlines()
        if line.strip() and not line.lstrip().startswith("#") and line.strip() != "---"
        and not re.search(r"\s#\s*\S", line)
    ]
    assert undocumented == []
