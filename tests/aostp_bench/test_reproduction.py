"""The reproduction catalogue and page (``aostp report --reproduction``).

The catalogue must name every table and figure caption of the dissertation's chapters 8-11
(the ids were extracted once from the German text into ``caption_ids``; the counts below are
the text's), validate (schema, statuses, evidence files, keys, REPRODUCED values within their
tolerance), and the page must render one row per entry with the status counts of the
catalogue, in a headless browser as well.
"""

from __future__ import annotations

import copy
import json
import re
import shutil
import subprocess
import sys
from collections import Counter
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from aostp_bench.reproduction import (
    CATALOGUE,
    REPO_ROOT,
    CatalogueError,
    Status,
    coefficient_column,
    evaluate,
    figure_name,
    grid_lines,
    load_catalogue,
    reproduction_report,
    resolve,
    status_counts,
    validate,
    work_list,
)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
AOSTP = Path(sys.executable).with_name("aostp")
#: Tables and figures per chapter in the dissertation's text (figure 11.3 has no caption there).
TABLES = {8: 4, 9: 5, 11: 1}
FIGURES = {8: 47, 9: 56, 10: 48, 11: 6}
_ID = re.compile(r"^(fig|table)-(\d+)\.(\d+)$")


@pytest.fixture(scope="module")
def doc():
    return load_catalogue()


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """The page rendered by the CLI into a fresh folder: (index.html, stdout)."""
    out = tmp_path_factory.mktemp("reproduction")
    proc = subprocess.run([str(AOSTP), "report", "--reproduction", "--out", str(out)],
                          capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out / "index.html", proc.stdout


def test_catalogue_validates(doc):
    assert validate(doc) == []


def test_every_caption_of_chapters_8_to_11_has_exactly_one_entry(doc):
    ids = [e["id"] for e in doc["entries"]]
    assert len(ids) == len(set(ids))
    assert set(ids) == set(doc["caption_ids"]) | set(doc["missing_captions"])
    per = Counter((_ID.match(i).group(1), int(_ID.match(i).group(2))) for i in ids)
    assert {ch: per[("table", ch)] for ch in TABLES} == TABLES
    assert {ch: per[("fig", ch)] for ch in FIGURES} == FIGURES
    assert doc["missing_captions"] == ["fig-11.3"]


def test_caption_numbering_is_contiguous_per_chapter(doc):
    nums: dict[tuple[str, int], list[int]] = {}
    for cid in doc["caption_ids"] + doc["missing_captions"]:
        m = _ID.match(cid)
        nums.setdefault((m.group(1), int(m.group(2))), []).append(int(m.group(3)))
    for key, n in nums.items():
        assert sorted(n) == list(range(1, len(n) + 1)), key


def test_readme_states_the_current_status_counts(doc):
    text = " ".join((REPO_ROOT / "README.md").read_text(encoding="utf-8").split())
    total = Counter(e["status"] for e in doc["entries"])
    stated = ", ".join(f"{s.value} {total[s.value]}" for s in Status)
    assert f"a status ({stated})" in text


def test_known_facts(doc):
    by = {r.id: r for r in evaluate(doc)}
    t111 = by["table-11.1"]
    assert t111.status == Status.REPRODUCED and len(t111.values) == 21
    assert all(abs(v.rel) <= 0.012 for v in t111.values)
    assert [by[c].values[0].published for c in ("table-8.1", "table-8.2", "table-8.3",
                                                "table-8.4")] == [29, 96, 223, 64]
    assert all(by[c].status == Status.DIFFERS for c in ("table-8.1", "table-8.2", "table-8.3",
                                                        "table-8.4"))
    # k_t = 0.99 or t_1 = 0.05 s: the variant databases (aostp study variants) are the evidence,
    # read without error; 8.12/8.14/8.16 (k_t = 0.9) are drawn from the shipped databases
    for n in (13, 15, 17, 18):
        res = by[f"fig-8.{n}"]
        assert "docs/results/reproduction/variants.json" in res.entry["evidence"], n
        assert res.values and not any(v.error for v in res.values), n
    assert by["fig-8.17"].status == Status.REPRODUCED          # k_t 0.99: many more (8.7)
    assert all(by[f"fig-8.{n}"].lines for n in (12, 14, 16))
    assert by["fig-10.38"].status == Status.REPRODUCED


def test_coefficient_columns_follow_the_free_variable_layout():
    """x = (gamma_2..7 beta, then gamma_3..7 theta of joints 1, 2, 3): 21 free coefficients."""
    assert coefficient_column("beta_2") == 0 and coefficient_column("beta_7") == 5
    assert coefficient_column("theta_1_3") == 6 and coefficient_column("theta_3_7") == 20
    for bad in ("beta_1", "beta_8", "theta_3_2", "theta_4_5", "gamma"):
        with pytest.raises(ValueError):
            coefficient_column(bad)


def test_grid_line_criterion_agrees_with_the_database_counts():
    """(8.7) along our database-2 line counts what `aostp db jumps` counted (jumps2.json)."""
    (line,) = grid_lines({"scenario": 2, "coefficient": "theta_3_7"})
    jumps = json.loads((REPO_ROOT / "docs/results/jumps2.json").read_text())
    assert len(line.p) == jumps["intervals"] + 1 and np.all(np.diff(line.p) > 0)
    assert int(line.singular.sum()) == jumps["singular_intervals"]
    lines = grid_lines({"scenario": 5, "coefficient": "beta_4",
                        "fixed": {"mass_sigma": [0.02, 0.04]}})
    assert [len(ln.p) for ln in lines] == [496, 496]
    with pytest.raises(ValueError, match="not a grid value"):
        grid_lines({"scenario": 5, "coefficient": "beta_4", "fixed": {"mass_sigma": [0.045]}})


def _problems_after(doc, change) -> list[str]:
    d = copy.deepcopy(doc)
    change(d)
    return validate(d)


def _entry(d, cid):
    return next(e for e in d["entries"] if e["id"] == cid)


def test_validate_finds_each_kind_of_problem(doc):
    def dup(d):
        d["entries"].append(copy.deepcopy(d["entries"][0]))

    def status(d):
        _entry(d, "fig-8.1")["status"] = "DONE"

    def reason(d):
        _entry(d, "fig-8.1").pop("reason")

    def evidence(d):
        _entry(d, "table-8.1")["evidence"].append("docs/results/no-such-file.json")

    def missing(d):
        d["entries"] = [e for e in d["entries"] if e["id"] != "fig-9.7"]

    def not_a_caption(d):
        _entry(d, "fig-11.6")["id"] = "fig-11.7"

    def gap(d):
        d["caption_ids"].remove("fig-10.20")

    def tolerance(d):
        _entry(d, "table-11.1")["values"][0]["published"] = 1.5

    def key(d):
        _entry(d, "table-8.1")["values"][0]["ours"]["key"] = "no_such_field"

    def work(d):
        _entry(d, "fig-9.2").update(status="NOT_YET", work="someday")

    def image_missing(d):
        _entry(d, "fig-8.1")["images"] = ["docs/results/reproduction/figures/no_such.png"]

    def image_outside(d):
        _entry(d, "fig-8.1")["images"] = ["README.md"]

    def order(d):
        d["entries"][0], d["entries"][1] = d["entries"][1], d["entries"][0]

    expected = {dup: "2 entries", status: "is not one of", reason: "needs a reason",
                evidence: "does not exist", missing: "caption without an entry",
                not_a_caption: "not a caption", gap: "not contiguous",
                tolerance: "outside the tolerance", key: "no field", work: "needs a work item",
                order: "not in the dissertation's order", image_missing: "does not exist",
                image_outside: "is not a PNG under docs/results/reproduction/"}
    for change, text in expected.items():
        problems = _problems_after(doc, change)
        assert any(text in p for p in problems), (change.__name__, problems)


def test_work_list_covers_every_not_yet_entry(doc):
    groups = work_list(doc)
    ids = [i for _, _, group in groups for i in group]
    assert sorted(ids) == sorted(e["id"] for e in doc["entries"] if e["status"] == "NOT_YET")
    assert all(what for _, what, _ in groups)


def test_resolve_fields_indices_selectors_and_wildcards():
    data = {"rows": [{"sc": 1, "x": 1.0, "ok": True, "v": [1, 5]},
                     {"sc": 2, "x": 2.0, "ok": False, "v": [3]}], "a": {"b": [7, 8]}}
    assert resolve(data, "a.b.1") == [8]
    assert resolve(data, "rows[sc=2].x") == [2.0]
    assert resolve(data, "rows[ok=true].x") == [1.0]
    assert resolve(data, "rows[sc=1,ok=true].v") == [[1, 5]]
    assert resolve(data, "rows[*].x") == [1.0, 2.0]
    for bad in ("rows[sc=3].x", "a.c", "a.b.5", "rows[sc].x"):
        with pytest.raises(KeyError):
            resolve(data, bad)


def test_ours_follows_the_evidence_file(tmp_path):
    """A re-run study changes the page: our value is read from the file, not the catalogue."""
    study = json.loads((REPO_ROOT / "docs/results/studies/table-11-1.json").read_text())
    path = tmp_path / "docs/results/studies/table-11-1.json"
    path.parent.mkdir(parents=True)
    study["rows"][4]["run_time_s"] = 1.5
    path.write_text(json.dumps(study))
    doc = {"entries": [{"id": "table-11.1", "status": "REPRODUCED", "values": [
        {"label": "scenario 5, run time", "published": 1.334, "unit": "s",
         "tolerance_rel": 0.012, "ours": {"path": "docs/results/studies/table-11-1.json",
                                          "key": "rows[scenario=5].run_time_s"}}]}]}
    (row,) = evaluate(doc, tmp_path)[0].values
    assert row.ours == 1.5 and row.within is False
    assert row.diff == pytest.approx(0.166)


def test_unreadable_catalogue_is_one_clear_error(tmp_path):
    bad = tmp_path / "c.yaml"
    bad.write_text("entries: [unclosed")
    with pytest.raises(CatalogueError, match="not valid YAML"):
        load_catalogue(bad)
    with pytest.raises(CatalogueError, match="cannot read"):
        reproduction_report(tmp_path / "out", tmp_path / "missing.yaml")


class _Rows(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.entries: list[tuple[str, str]] = []
        self.summary: list[list[str]] = []
        self.imgs = 0
        self._table = ""
        self._row: list[str] | None = None
        self._cell = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self._table = a.get("id", "")
        elif tag == "tr" and a.get("class") == "entry":
            self.entries.append((a["id"], a["data-status"]))
        elif tag == "tr" and self._table == "summary":
            self._row = []
        elif tag == "td" and self._row is not None:
            self._cell = True
            self._row.append("")
        elif tag == "img":
            self.imgs += 1

    def handle_endtag(self, tag):
        if tag == "tr" and self._row is not None:
            if self._row:
                self.summary.append(self._row)
            self._row = None
        elif tag == "td":
            self._cell = False

    def handle_data(self, data):
        if self._cell and self._row is not None:
            self._row[-1] += data


def test_page_has_one_row_per_entry_and_the_status_counts(doc, rendered):
    page, stdout = rendered
    parser = _Rows()
    parser.feed(page.read_text(encoding="utf-8"))
    assert [i for i, _ in parser.entries] == [e["id"] for e in doc["entries"]]
    assert [s for _, s in parser.entries] == [e["status"] for e in doc["entries"]]
    counts = status_counts(doc)
    for row in parser.summary[:-1]:
        ch = int(row[0])
        assert [int(x) for x in row[3:7]] == [counts[ch][s.value] for s in Status]
    assert int(parser.summary[-1][-1]) == len(doc["entries"])
    own = {figure_name(e["id"]) for e in doc["entries"] if e.get("db_line")}
    assert parser.imgs == 5 + len(own)
    assert {p.stem for p in page.parent.glob("*.png")} == {
        "table_11_1", "singularities", "jumps", "control_effort", "scenario5_cases"} | own
    assert "problem:" not in stdout and "chapter 11: REPRODUCED 1" in stdout


def test_checked_in_page_is_current(doc):
    parser = _Rows()
    parser.feed((CATALOGUE.parent / "index.html").read_text(encoding="utf-8"))
    assert [(i, s) for i, s in parser.entries] == [(e["id"], e["status"])
                                                   for e in doc["entries"]]


def test_page_renders_in_headless_chromium(doc, rendered, tmp_path):
    if CHROMIUM is None:
        pytest.skip("chromium not installed (scripts/bootstrap.sh installs it when run as "
                    "root: apt-get install chromium)")
    page, _ = rendered
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'profile'}"]
    url = page.resolve().as_uri()
    shot = tmp_path / "shot.png"
    subprocess.run([CHROMIUM, *flags, f"--screenshot={shot}", "--window-size=1400,2000", url],
                   capture_output=True, timeout=90, check=False)
    assert shot.exists() and shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    dom = subprocess.run([CHROMIUM, *flags, "--dump-dom", url], capture_output=True, text=True,
                         timeout=90, check=False).stdout
    parser = _Rows()
    parser.feed(dom)
    assert len(parser.entries) == len(doc["entries"])
    assert parser.imgs == 5 + sum(1 for e in doc["entries"] if e.get("db_line"))
