"""``aostp study --figures / --redraw``: a study's drawer gets its result and an output folder."""

import json
from pathlib import Path
from types import SimpleNamespace

import pytest

from aostp_bench import studies
from aostp_planner.cli.main import UsageError


def _args(**kw) -> SimpleNamespace:
    base = {"name": "table-11-1", "quick": True, "json_out": None, "figures": None,
            "redraw": None}
    return SimpleNamespace(**{**base, **kw})


def test_redraw_passes_the_json_to_the_drawer(tmp_path: Path, monkeypatch) -> None:
    seen = {}

    def draw(result, out_dir: Path) -> list[Path]:
        seen["result"], seen["out"] = result, out_dir
        png = out_dir / "fig_x.png"
        png.write_bytes(b"png")
        return [png]

    monkeypatch.setitem(studies.DRAWERS, "table-11-1", draw)
    src = tmp_path / "r.json"
    src.write_text(json.dumps({"rows": [1, 2]}))
    out = tmp_path / "figs"
    assert studies.main(_args(redraw=src, figures=out)) == 0
    assert seen == {"result": {"rows": [1, 2]}, "out": out}
    assert (out / "fig_x.png").is_file()


def test_redraw_needs_a_drawer_a_folder_and_a_readable_json(tmp_path: Path,
                                                            monkeypatch) -> None:
    monkeypatch.delitem(studies.DRAWERS, "table-11-1", raising=False)
    with pytest.raises(UsageError, match="needs --figures"):
        studies.main(_args(redraw=tmp_path / "r.json", figures=tmp_path))
    monkeypatch.setitem(studies.DRAWERS, "table-11-1", lambda r, d: [])
    with pytest.raises(UsageError, match="cannot read"):
        studies.main(_args(redraw=tmp_path / "missing.json", figures=tmp_path))
