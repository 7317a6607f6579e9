"""``aostp report --reproduction``: every table and figure of chapters 8-11 against ours.

The catalogue (``docs/results/reproduction/catalogue.yaml``, version-controlled data) holds one
entry per table and figure of the dissertation's chapters 8-11: its caption (German, shortened)
and an English title, what it shows, the published values or facts, the evidence files of this
repository, the command that produced them, a status (:class:`Status`) and its reason. Where an
entry names a value (``values: [{published, ours: {path, key}}]``) our number is read from the
evidence JSON at render time, so the page follows a re-run study or database; the difference is
computed here, never written into the catalogue.

Keys into the evidence JSON: fields and list indices separated by dots (``outside.A_abs_m``,
``singular_per_line.3``), ``[name=value,...]`` keeps the list items whose fields equal the values
(numbers compared as floats, ``true``/``false`` as booleans), ``[*]`` takes every item. A key
that yields several numbers needs ``reduce`` (max, min, sum, mean); ``scale`` multiplies (a
fraction to percent: 100).

:func:`validate` lists every problem of a catalogue (schema, status enum, unique ids that match
the caption numbering extracted once into ``caption_ids``, contiguous numbering per chapter,
existing evidence paths, keys that resolve, REPRODUCED values within their tolerance);
:func:`reproduction_report` renders the page with :class:`aostp_bench.report_page.Page`: the
status counts per chapter, the NOT_YET work list, the PNGs drawn from the evidence and one row
per entry. No ROS import (layer 2).
"""

from __future__ import annotations

import html
import json
import math
import os
import re
from collections import Counter
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench.report_page import Page, pyplot

__all__ = ["CATALOGUE", "REPO_ROOT", "CatalogueError", "Status", "evaluate", "grid_lines",
           "load_catalogue", "reproduction_report", "resolve", "status_counts", "validate",
           "work_list"]

REPO_ROOT = Path(__file__).resolve().parents[3]
CATALOGUE = REPO_ROOT / "docs" / "results" / "reproduction" / "catalogue.yaml"
CHAPTERS = (8, 9, 10, 11)
_ID = re.compile(r"^(fig|table)-(\d+)\.(\d+)$")
_REQUIRED = ("id", "kind", "chapter", "section", "caption_de", "title", "shows", "published",
             "status")
_REDUCE = {"max": max, "min": min, "sum": sum, "mean": lambda v: sum(v) / len(v)}
#: The PNGs this module can draw (an entry's ``figure`` names one of them).
FIGURES = ("table_11_1", "singularities", "jumps", "control_effort", "scenario5_cases")


class Status(StrEnum):
    """How far a table or figure is reproduced."""

    REPRODUCED = "REPRODUCED"
    DIFFERS = "DIFFERS"
    NOT_YET = "NOT_YET"
    NOT_APPLICABLE = "NOT_APPLICABLE"


class CatalogueError(ValueError):
    """A catalogue that cannot be read or does not validate (one line per problem)."""


# -- loading and keys ---------------------------------------------------------------------------
def load_catalogue(path: Path | str | None = None) -> dict[str, Any]:
    """The catalogue as a dict (YAML); CatalogueError if the file is missing or not a mapping."""
    import yaml

    p = Path(path) if path else CATALOGUE
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CatalogueError(f"cannot read the catalogue {p}: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise CatalogueError(f"catalogue {p} is not valid YAML: {str(exc).splitlines()[0]}") \
            from None
    if not isinstance(doc, dict) or not isinstance(doc.get("entries"), list):
        raise CatalogueError(f"catalogue {p}: expected a mapping with a list 'entries'")
    return doc


_TOKEN = re.compile(r"\.?([A-Za-z_]\w*)|\.?(\d+)|\[([^\]]*)\]")


def _literal(text: str) -> Any:
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return float(t)
    except ValueError:
        return t


def _matches(item: Any, conds: list[tuple[str, Any]]) -> bool:
    if not isinstance(item, dict):
        return False
    for k, v in conds:
        have = item.get(k)
        if isinstance(v, bool) or isinstance(have, bool):
            if have is not v:
                return False
        elif isinstance(v, float):
            if not isinstance(have, (int, float)) or not math.isclose(float(have), v,
                                                                       abs_tol=1e-12):
                return False
        elif str(have) != v:
            return False
    return True


def resolve(data: Any, key: str) -> list[Any]:
    """Every value the key selects in ``data`` (see the module docstring); KeyError if none."""
    pos, cur = 0, [data]
    while pos < len(key):
        m = _TOKEN.match(key, pos)
        if not m or m.end() == pos:
            raise KeyError(f"bad key {key!r} at {key[pos:]!r}")
        pos = m.end()
        name, index, bracket = m.groups()
        nxt: list[Any] = []
        for item in cur:
            if name is not None:
                if not isinstance(item, dict) or name not in item:
                    raise KeyError(f"{key!r}: no field {name!r}")
                nxt.append(item[name])
            elif index is not None or (bracket is not None and bracket.strip().isdigit()):
                i = int(index if index is not None else bracket)
                if not isinstance(item, list) or i >= len(item):
                    raise KeyError(f"{key!r}: no item {i}")
                nxt.append(item[i])
            elif bracket is not None and bracket.strip() == "*":
                if not isinstance(item, list):
                    raise KeyError(f"{key!r}: [*] on a non-list")
                nxt.extend(item)
            else:
                conds = []
                for part in (bracket or "").split(","):
                    k, sep, v = part.partition("=")
                    if not sep:
                        raise KeyError(f"bad selector [{bracket}] in {key!r}")
                    conds.append((k.strip(), _literal(v)))
                if not isinstance(item, list):
                    raise KeyError(f"{key!r}: selector on a non-list")
                nxt.extend(x for x in item if _matches(x, conds))
        cur = nxt
        if not cur:
            raise KeyError(f"{key!r} selects nothing")
    return cur


def _flatten(values: list[Any]) -> list[Any]:
    out: list[Any] = []
    for v in values:
        out.extend(_flatten(v) if isinstance(v, list) else [v])
    return out


def _json(root: Path, path: str, cache: dict[str, Any]) -> Any:
    if path not in cache:
        cache[path] = json.loads((root / path).read_text(encoding="utf-8"))
    return cache[path]


def ours_value(ours: dict[str, Any], root: Path, cache: dict[str, Any] | None = None) -> float:
    """Our number for one catalogue value: the key in the evidence JSON, reduced and scaled."""
    data = _json(root, str(ours["path"]), {} if cache is None else cache)
    values = _flatten(resolve(data, str(ours["key"])))
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        raise KeyError(f"{ours['key']!r} selects a non-number")
    reduce = ours.get("reduce")
    if reduce is None:
        if len(values) != 1:
            raise KeyError(f"{ours['key']!r} selects {len(values)} numbers; give 'reduce'")
        value = float(values[0])
    else:
        value = float(_REDUCE[reduce]([float(v) for v in values]))
    return value * float(ours.get("scale", 1.0))


# -- evaluation -----------------------------------------------------------------------------------
@dataclass
class ValueRow:
    """One published number next to ours."""

    label: str
    unit: str
    published: float | None
    ours: float | None
    error: str = ""
    tolerance_rel: float | None = None
    note: str = ""
    compare: bool = True

    @property
    def diff(self) -> float | None:
        """ours - published; None when either is missing or the value is not comparable."""
        if self.published is None or self.ours is None or not self.compare:
            return None
        return self.ours - self.published

    @property
    def rel(self) -> float | None:
        """(ours - published) / |published|; None when published is 0 or missing."""
        d = self.diff
        return None if d is None or self.published == 0 else d / abs(self.published)

    @property
    def within(self) -> bool | None:
        if self.tolerance_rel is None or self.rel is None:
            return None
        return abs(self.rel) <= self.tolerance_rel


@dataclass
class EntryResult:
    """A catalogue entry with its values read from the evidence."""

    entry: dict[str, Any]
    values: list[ValueRow] = field(default_factory=list)
    lines: list[GridLine] = field(default_factory=list)
    line_error: str = ""

    @property
    def id(self) -> str:
        return str(self.entry["id"])

    @property
    def status(self) -> str:
        return str(self.entry["status"])


def evaluate(doc: dict[str, Any], root: Path = REPO_ROOT) -> list[EntryResult]:
    """Every entry with its published values next to ours (errors kept per value, no raise)."""
    cache: dict[str, Any] = {}
    results = []
    for e in doc["entries"]:
        res = EntryResult(e)
        for v in e.get("values") or []:
            row = ValueRow(str(v.get("label", "")), str(v.get("unit", "")),
                           None if v.get("published") is None else float(v["published"]), None,
                           tolerance_rel=v.get("tolerance_rel"), note=str(v.get("note", "")),
                           compare=bool(v.get("compare", True)))
            try:
                row.ours = ours_value(v["ours"], root, cache)
            except (KeyError, OSError, ValueError, TypeError) as exc:
                row.error = f"{type(exc).__name__}: {exc}"
            res.values.append(row)
        if e.get("db_line"):
            try:
                res.lines = grid_lines(e["db_line"], root)
            except (KeyError, OSError, ValueError, TypeError) as exc:
                res.line_error = f"{type(exc).__name__}: {exc}"
        results.append(res)
    return results


def _sort_key(cid: str) -> tuple[int, int, int]:
    """(chapter, tables before figures, number) of a valid id."""
    m = _ID.match(cid)
    assert m is not None
    return (int(m.group(2)), 0 if m.group(1) == "table" else 1, int(m.group(3)))


def validate(doc: dict[str, Any], root: Path = REPO_ROOT) -> list[str]:
    """Every problem of a catalogue, one line each (empty: valid)."""
    problems: list[str] = []
    captions = list(doc.get("caption_ids") or [])
    missing = list(doc.get("missing_captions") or [])
    if not captions:
        problems.append("no caption_ids")
    known = set(captions) | set(missing)
    work_items = doc.get("work_items") or {}
    seen: Counter[str] = Counter()
    for i, e in enumerate(doc["entries"]):
        if not isinstance(e, dict):
            problems.append(f"entry {i}: not a mapping")
            continue
        cid = str(e.get("id", f"#{i}"))
        seen[cid] += 1
        for k in _REQUIRED:
            if k not in e or e[k] is None:
                problems.append(f"{cid}: missing field {k!r}")
        m = _ID.match(cid)
        if not m:
            problems.append(f"{cid}: id is not fig-N.M or table-N.M")
            continue
        if e.get("kind") != ("figure" if m.group(1) == "fig" else "table"):
            problems.append(f"{cid}: kind {e.get('kind')!r} does not match the id")
        if e.get("chapter") != int(m.group(2)) or int(m.group(2)) not in CHAPTERS:
            problems.append(f"{cid}: chapter {e.get('chapter')!r} does not match the id")
        if not str(e.get("section", "")).startswith(m.group(2)):
            problems.append(f"{cid}: section {e.get('section')!r} is not in chapter {m.group(2)}")
        if cid not in known:
            problems.append(f"{cid}: not a caption of the dissertation (caption_ids)")
        if not e.get("caption_de") and cid not in missing:
            problems.append(f"{cid}: empty caption_de")
        status = e.get("status")
        if status not in Status.__members__:
            problems.append(f"{cid}: status {status!r} is not one of "
                            f"{', '.join(Status.__members__)}")
        elif status != Status.REPRODUCED.value and not e.get("reason"):
            problems.append(f"{cid}: status {status} needs a reason")
        if status == Status.NOT_YET.value and e.get("work") not in work_items:
            problems.append(f"{cid}: NOT_YET needs a work item (one of "
                            f"{', '.join(work_items) or 'work_items'}), not {e.get('work')!r}")
        elif status != Status.NOT_YET.value and e.get("work") is not None:
            problems.append(f"{cid}: a work item belongs to NOT_YET entries only")
        for p in e.get("evidence") or []:
            if not (root / str(p)).is_file():
                problems.append(f"{cid}: evidence {p} does not exist")
        if e.get("db_line") is not None:
            problems.extend(f"{cid}: {p}" for p in _check_db_line(e["db_line"], e, root))
        if e.get("figure") is not None and e["figure"] not in FIGURES:
            problems.append(f"{cid}: figure {e['figure']!r} is not one of {', '.join(FIGURES)}")
        problems.extend(f"{cid}: {p}" for p in _check_images(e.get("images"), root))
        for v in e.get("values") or []:
            ours = v.get("ours") if isinstance(v, dict) else None
            if not isinstance(ours, dict) or "path" not in ours or "key" not in ours:
                problems.append(f"{cid}: value {v!r} needs ours: {{path, key}}")
                continue
            if ours.get("reduce") is not None and ours["reduce"] not in _REDUCE:
                problems.append(f"{cid}: reduce {ours['reduce']!r} is not one of "
                                f"{', '.join(_REDUCE)}")
                continue
            pub = v.get("published")
            if pub is not None and not isinstance(pub, (int, float)):
                problems.append(f"{cid}: published {pub!r} is not a number (or null)")
            if str(ours["path"]) not in map(str, e.get("evidence") or []):
                problems.append(f"{cid}: value path {ours['path']} is not in its evidence list")
    for cid, n in seen.items():
        if n > 1:
            problems.append(f"{cid}: {n} entries")
    order = [str(e.get("id")) for e in doc["entries"]
             if isinstance(e, dict) and _ID.match(str(e.get("id")))]
    if order != sorted(order, key=_sort_key):
        problems.append("entries are not in the dissertation's order (per chapter: tables, "
                        "then figures, by number)")
    for cid in known - set(seen):
        problems.append(f"{cid}: caption without an entry")
    for kind in ("fig", "table"):
        for ch in CHAPTERS:
            nums = sorted(int(_ID.match(c).group(3)) for c in known
                          if _ID.match(c) and _ID.match(c).group(1) == kind
                          and int(_ID.match(c).group(2)) == ch)
            if nums and nums != list(range(1, len(nums) + 1)):
                problems.append(f"{kind} numbering of chapter {ch} is not contiguous: {nums}")
    if not problems:
        for res in evaluate(doc, root):
            for row in res.values:
                if row.error:
                    problems.append(f"{res.id}: {row.label}: {row.error}")
                elif res.status == Status.REPRODUCED.value and row.within is False:
                    problems.append(f"{res.id}: {row.label}: ours {row.ours:.4g} vs published "
                                    f"{row.published:.4g} ({100 * row.rel:+.2f} %) is outside "
                                    f"the tolerance {100 * row.tolerance_rel:.1f} % of a "
                                    "REPRODUCED entry")
    return problems


def _check_images(images: Any, root: Path) -> list[str]:
    """Problems of an entry's ``images``: repository-relative PNGs under docs/results/
    reproduction/ that a study's ``--figures`` wrote (none: no images)."""
    if images is None:
        return []
    if not isinstance(images, list) or not all(isinstance(i, str) for i in images):
        return [f"images {images!r} is not a list of paths"]
    problems = []
    for img in images:
        path = Path(img)
        if path.suffix != ".png" or path.parts[:3] != ("docs", "results", "reproduction"):
            problems.append(f"image {img} is not a PNG under docs/results/reproduction/")
        elif not (root / path).is_file():
            problems.append(f"image {img} does not exist")
    return problems


def status_counts(doc: dict[str, Any]) -> dict[int, Counter[str]]:
    """{chapter: Counter(status)} over the entries."""
    out: dict[int, Counter[str]] = {ch: Counter() for ch in CHAPTERS}
    for e in doc["entries"]:
        out.setdefault(int(e["chapter"]), Counter())[str(e["status"])] += 1
    return out


# -- coefficient curves along a grid line of our databases (chapter 8) --------------------------
_COEF = re.compile(r"^(?:beta_([2-7])|theta_([1-3])_([3-7]))$")
_PANELS = ("status_change", "relative_change", "criterion", "order0")
_DB_PATH = "packages/aostp_planner/aostp_planner/data/scenario{}.npz"
_AXIS_LABEL = {2: "mass m [kg]", 4: "mass mean m_0 [kg]", 5: "estimate mean m_1 [kg]",
               6: "theta_3f [rad]", 7: "theta_3f [rad]"}


def coefficient_column(name: str) -> int:
    """Column of the free-variable vector x holding coefficient ``name``, (7.3)-(7.13).

    ``beta_k`` is gamma_k,beta (k = 2..7; gamma_1beta and gamma_8beta are fixed), ``theta_i_k``
    gamma_i,k,theta of joint i (k = 3..7; k = 1, 2, 8 follow from the start and end states):
    x = (gamma_2..7,beta, gamma_1,3..7,theta, gamma_2,3..7,theta, gamma_3,3..7,theta), as
    aostp_planner.problem.coefficients assembles them. ValueError for any other name.
    """
    m = _COEF.match(name)
    if not m:
        raise ValueError(f"coefficient {name!r} is not beta_2..7 or theta_1..3_3..7")
    if m.group(1):
        return int(m.group(1)) - 2
    return 6 + 5 * (int(m.group(2)) - 1) + int(m.group(3)) - 3


@dataclass
class GridLine:
    """One grid line of a database: direction values, a coefficient, criteria per interval."""

    label: str
    p: np.ndarray             # (n,) direction-axis values
    coefficient: np.ndarray   # (n,)
    singular: np.ndarray      # (n-1,) bool, criterion (8.7) on all coefficients
    status_change: np.ndarray  # (n-1,) fraction of constraint rows changing status
    relative_change: np.ndarray  # (n-1,) |delta coefficient| / |left coefficient|
    order0: np.ndarray        # (n-1,) bool: no coefficient expanded to first order, (8.27)/(8.28)


def _db_grid(path: Path) -> dict[str, Any]:
    key = (str(path), path.stat().st_mtime_ns)
    if key not in _GRIDS:
        if len(_GRIDS) >= 5:
            _GRIDS.pop(next(iter(_GRIDS)))
        _GRIDS[key] = _read_grid(path)
    return _GRIDS[key]


_GRIDS: dict[tuple[str, int], dict[str, Any]] = {}


def _read_grid(path: Path) -> dict[str, Any]:
    data = np.load(path, allow_pickle=False)
    manifest = json.loads(bytes(data["manifest"]).decode())
    n_rows = int(manifest["n_rows"])
    grid = manifest["grid"]
    return {"inputs": data["inputs"], "x": data["x"], "status": data["status"],
            "active": np.unpackbits(data["active_bits"], axis=1, count=n_rows).astype(bool),
            "derivative": data["jacobian"][..., grid["sensitivities"].index(grid["direction"])],
            "axes": [a["name"] for a in grid["axes"]], "direction": grid["direction"]}


def grid_lines(spec: dict[str, Any], root: Path = REPO_ROOT) -> list[GridLine]:
    """The grid lines a catalogue ``db_line`` names, read from the database file.

    ``fixed`` gives, for every axis but the direction, the values of the lines to take (one
    line per combination); points whose build failed are left out. ValueError if a fixed
    value is not on the grid.
    """
    from aostp_planner.database.criteria import (
        active_set_change,
        first_order_flags,
        singular_intervals,
    )

    g = _db_grid(root / _DB_PATH.format(spec["scenario"]))
    col = coefficient_column(str(spec["coefficient"]))
    d = g["axes"].index(g["direction"])
    fixed = {k: [float(v) for v in (vs if isinstance(vs, list) else [vs])]
             for k, vs in (spec.get("fixed") or {}).items()}
    others = [a for a in g["axes"] if a != g["direction"]]
    if set(fixed) != set(others):
        raise ValueError(f"fixed axes {sorted(fixed)} must be {others}")
    combos: list[dict[str, float]] = [{}]
    for a in others:
        combos = [{**c, a: v} for c in combos for v in fixed[a]]
    lines = []
    for combo in combos:
        keep = g["status"] == 0
        for a, v in combo.items():
            on = np.isclose(g["inputs"][:, g["axes"].index(a)], v, atol=1e-9)
            if not on.any():
                raise ValueError(f"{a} = {v:g} is not a grid value of database "
                                 f"{spec['scenario']}")
            keep &= on
        idx = np.flatnonzero(keep)
        idx = idx[np.argsort(g["inputs"][idx, d])]
        p, x = g["inputs"][idx, d], g["x"][idx]
        coef = x[:, col]
        from_left, from_right = first_order_flags(x, g["derivative"][idx], p)
        lines.append(GridLine(
            ", ".join(f"{a} {v:g}" for a, v in combo.items()) or g["direction"], p, coef,
            singular_intervals(x, p), active_set_change(g["active"][idx]),
            np.abs(np.diff(coef)) / np.maximum(np.abs(coef[:-1]), 1e-12),
            ~(from_left | from_right).any(axis=1)))
    return lines


def _check_db_line(spec: Any, entry: dict[str, Any], root: Path) -> list[str]:
    if not isinstance(spec, dict) or "scenario" not in spec or "coefficient" not in spec:
        return ["db_line needs scenario and coefficient"]
    out = []
    if spec.get("panel") is not None and spec["panel"] not in _PANELS:
        out.append(f"db_line panel {spec['panel']!r} is not one of {', '.join(_PANELS)}")
    path = _DB_PATH.format(spec["scenario"])
    if path not in map(str, entry.get("evidence") or []):
        out.append(f"db_line database {path} is not in its evidence list")
    elif (root / path).is_file():
        try:
            grid_lines(spec, root)
        except (ValueError, KeyError, OSError) as exc:
            out.append(f"db_line: {exc}")
    return out


def _order0_runs(ln: GridLine) -> str:
    runs, k, n = [], 0, len(ln.order0)
    while k < n:
        if ln.order0[k]:
            j = k
            while j + 1 < n and ln.order0[j + 1]:
                j += 1
            runs.append(f"{ln.p[k]:g}-{ln.p[j + 1]:g}" + (f" ({j - k + 1})" if j > k else ""))
            k = j + 1
        else:
            k += 1
    return ", ".join(runs[:8]) + (f" and {len(runs) - 8} more" if len(runs) > 8 else "")


def _db_line_text(lines: list[GridLine], panel: str | None = None) -> list[str]:
    if panel == "order0":
        return [f"{ln.label}: {int(ln.order0.sum())} of {len(ln.order0)} intervals use order 0 "
                f"for every coefficient" + (f": {_order0_runs(ln)}" if ln.order0.any() else "")
                for ln in lines]
    out = []
    for ln in lines:
        out.append(f"{ln.label}: {int(ln.singular.sum())} of {len(ln.singular)} intervals "
                   f"violate (8.7); coefficient {ln.coefficient.min():.4g}..."
                   f"{ln.coefficient.max():.4g}; largest change to the left neighbour "
                   f"{100 * ln.relative_change.max():.2f} %; largest share of constraints "
                   f"changing status {100 * ln.status_change.max():.2f} %")
    if len(out) > 3:
        n = sum(int(ln.singular.sum()) for ln in lines)
        out = [f"{len(lines)} lines: {n} intervals violate (8.7); largest status change "
               f"{100 * max(ln.status_change.max() for ln in lines):.2f} %, largest relative "
               f"change {100 * max(ln.relative_change.max() for ln in lines):.2f} %"]
    return out


def figure_name(cid: str) -> str:
    """The PNG name of an entry's own figure: fig-8.3 -> fig_8_3."""
    return cid.replace("-", "_").replace(".", "_")


def _fig_db_line(page: Page, res: EntryResult, lines: list[GridLine]) -> None:
    spec = res.entry["db_line"]
    panel = spec.get("panel")
    plt = pyplot()
    rows = 2 if panel else 1
    fig, axes = plt.subplots(rows, 1, figsize=(10, 3.2 * rows), sharex=True, squeeze=False)
    ax = axes[0][0]
    for ln in lines:
        ax.plot(ln.p, ln.coefficient, lw=1, label=ln.label if len(lines) > 1 else None)
        for k in np.flatnonzero(ln.singular):
            ax.axvspan(ln.p[k], ln.p[k + 1], color="r", alpha=0.3, lw=0)
    ax.set_ylabel(f"gamma {spec['coefficient']} (ours)")
    ax.set_title(f"{res.id.replace('fig-', 'Fig. ')} (ours, database {spec['scenario']}): "
                 f"{spec['coefficient']}; red bands: intervals violating (8.7)")
    if len(lines) > 1:
        ax.legend(fontsize=7, ncol=3)
    if panel:
        ax2 = axes[1][0]
        for ln in lines:
            mid = 0.5 * (ln.p[1:] + ln.p[:-1])
            if panel == "status_change":
                ax2.plot(mid, 100 * ln.status_change, lw=1)
            elif panel == "relative_change":
                ax2.plot(mid, 100 * ln.relative_change, lw=1)
            elif panel == "order0":
                ax2.step(mid, ln.order0.astype(int), where="mid", lw=1)
            else:
                ax2.step(mid, ln.singular.astype(int), where="mid", lw=1)
        if panel == "status_change":
            ax2.axhline(0.8, ls="--", color="k", lw=0.8, label="0.8 % (the dissertation's limit)")
            ax2.set_ylabel("constraints changing\nstatus [%]")
            ax2.legend(fontsize=7)
        elif panel == "relative_change":
            ax2.axhline(5.0, ls="--", color="k", lw=0.8, label="5 % (criterion (8.7))")
            ax2.set_ylabel("change to the left\nneighbour [%]")
            ax2.legend(fontsize=7)
        else:
            ax2.set_ylabel("order 0 only" if panel == "order0" else "(8.7) violated")
            ax2.set_ylim(-0.1, 1.1)
    axes[-1][0].set_xlabel(_AXIS_LABEL.get(int(spec["scenario"]), "direction axis"))
    fig.tight_layout()
    page.figure(fig, figure_name(res.id), f"{res.id}, our side: {res.entry['title']}",
                f"From {_DB_PATH.format(spec['scenario'])} (the stored optima at the grid "
                "points).")


# -- the page -------------------------------------------------------------------------------------
_COLOURS = {"REPRODUCED": "#c8efc8", "DIFFERS": "#ffe0a8", "NOT_YET": "#e4e4f4",
            "NOT_APPLICABLE": "#eeeeee"}


def _fmt(x: float | None, unit: str = "") -> str:
    if x is None:
        return "-"
    s = f"{x:.4g}"
    return f"{s} {unit}".strip()


def _value_table(res: EntryResult) -> str:
    """The entry's values as a small table: label, published, ours, difference."""
    if not res.values:
        return "-"
    rows = ["<tr><th>value</th><th>published</th><th>ours</th><th>difference</th></tr>"]
    for r in res.values:
        ours = f"ERROR {r.error}" if r.error else _fmt(r.ours, r.unit)
        if r.note:
            ours += f" ({r.note})"
        if r.diff is None:
            diff = "-"
        else:
            diff = f"{r.diff:+.3g}" + ("" if r.rel is None else f" ({100 * r.rel:+.1f} %)")
            if r.within is not None:
                diff += (" within " if r.within else " OUTSIDE ") + \
                    f"{100 * r.tolerance_rel:.1f} %"
        rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in (
            r.label, _fmt(r.published, r.unit), ours, diff)) + "</tr>")
    return "<table class='values'>" + "".join(rows) + "</table>"


def _link(path: str, out_dir: Path, root: Path) -> str:
    rel = os.path.relpath(root / path, out_dir.resolve())
    return f"<a href='{html.escape(Path(rel).as_posix())}'>{html.escape(path)}</a>"


def _catalogue_table(results: list[EntryResult], out_dir: Path, root: Path) -> str:
    head = ("id", "section", "title / caption", "what it shows", "published", "ours",
            "values: published, ours, difference", "status", "reason", "evidence")
    rows = ["<tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for res in results:
        e = res.entry
        ours: list[str] = []
        if res.lines:
            ours = _db_line_text(res.lines, e["db_line"].get("panel")) + [
                f"figure: {figure_name(res.id)}.png"]
        elif res.line_error:
            ours = [f"ERROR {res.line_error}"]
        if e.get("figure"):
            ours.append(f"figure: {e['figure']}.png")
        images = [_link(str(i), out_dir, root) for i in e.get("images") or []]
        if not ours and not images:
            ours = ["see values" if res.values else "-"]
        evidence = [_link(str(p), out_dir, root) for p in e.get("evidence") or []]
        if e.get("command"):
            evidence.append(f"<code>{html.escape(str(e['command']))}</code>")
        title = (f"<b>{html.escape(str(e['title']))}</b><br><i>{html.escape(str(e['caption_de']))}"
                 "</i>")
        reason = html.escape(str(e.get("reason") or ""))
        if e.get("work"):
            reason += f"<br><b>work item:</b> {html.escape(str(e['work']))}"
        colour = _COLOURS.get(res.status, "#fff")
        rows.append(
            f"<tr id='{html.escape(res.id)}' class='entry' data-status='{html.escape(res.status)}'>"
            f"<td>{html.escape(res.id)}</td><td>{html.escape(str(e['section']))}</td>"
            f"<td>{title}</td><td>{html.escape(str(e['shows']))}</td>"
            f"<td>{html.escape(str(e.get('published') or ''))}</td>"
            f"<td>{'<br>'.join([html.escape(x) for x in ours] + images)}</td>"
            f"<td>{_value_table(res)}</td>"
            f"<td style='background:{colour}'>{html.escape(res.status)}</td>"
            f"<td>{reason}</td><td>{'<br>'.join(evidence)}</td></tr>")
    return "<table id='catalogue'>" + "".join(rows) + "</table>"


def _summary_rows(doc: dict[str, Any]) -> list[list[Any]]:
    counts = status_counts(doc)
    rows = []
    total: Counter[str] = Counter()
    for ch in CHAPTERS:
        es = [e for e in doc["entries"] if int(e["chapter"]) == ch]
        c = counts[ch]
        total.update(c)
        rows.append([ch, sum(e["kind"] == "table" for e in es),
                     sum(e["kind"] == "figure" for e in es),
                     *[c[s.value] for s in Status], len(es)])
    rows.append(["all", sum(r[1] for r in rows), sum(r[2] for r in rows),
                 *[total[s.value] for s in Status], len(doc["entries"])])
    return rows


def work_list(doc: dict[str, Any]) -> list[tuple[str, str, list[str]]]:
    """The NOT_YET entries grouped by work item: (item, what is missing, ids), largest first."""
    items = doc.get("work_items") or {}
    groups: dict[str, list[str]] = {}
    for e in doc["entries"]:
        if e["status"] == Status.NOT_YET.value:
            groups.setdefault(str(e.get("work")), []).append(str(e["id"]))
    return [(item, str(items.get(item, "")), ids)
            for item, ids in sorted(groups.items(), key=lambda kv: -len(kv[1]))]


def _by_id(results: list[EntryResult]) -> dict[str, EntryResult]:
    return {r.id: r for r in results}


def _fig_table_11_1(page: Page, res: EntryResult) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, what, unit in zip(axes, ("run time", "energy", "objective"), ("s", "V^2 s", "-"),
                              strict=True):
        rows = [r for r in res.values if r.label.endswith(what)]
        sc = np.arange(1, len(rows) + 1)
        ax.plot(sc, [r.published for r in rows], "s", ms=8, mfc="none", label="dissertation")
        ax.plot(sc, [r.ours for r in rows], "o", label="ours")
        for x, r in zip(sc, rows, strict=True):
            if r.rel is not None:
                ax.annotate(f"{100 * r.rel:+.1f}%", (x, r.ours), fontsize=7,
                            textcoords="offset points", xytext=(0, -12), ha="center")
        ax.set_xticks(sc)
        ax.set_xlabel("scenario")
        ax.set_ylabel(f"{what} [{unit}]")
        ax.set_title(f"Table 11.1: {what}")
        ax.margins(y=0.25)
        ax.legend(fontsize=7)
    fig.tight_layout()
    page.figure(fig, "table_11_1", "Table 11.1: the dissertation's values and ours",
                "Squares: printed in Table 11.1; dots: docs/results/studies/table-11-1.json; "
                "labels: relative difference.")


def _fig_singularities(page: Page, by_id: dict[str, EntryResult]) -> None:
    plt = pyplot()
    labels, pub, ours = [], [], []
    for cid, db in (("table-8.1", "DB 2"), ("table-8.2", "DB 4"), ("table-8.3", "DB 5"),
                    ("table-8.4", "DB 6")):
        r = by_id[cid].values[0]
        labels.append(db)
        pub.append(r.published)
        ours.append(r.ours)
    r7 = by_id["table-8.4"].values[-1]
    labels.append("DB 7")
    pub.append(r7.published)
    ours.append(r7.ours)
    fig, ax = plt.subplots(figsize=(8, 4))
    x = np.arange(len(labels))
    w = 0.38
    b1 = ax.bar(x - w / 2, pub, w, label="dissertation (Tables 8.1-8.4)")
    b2 = ax.bar(x + w / 2, [o or 0.0 for o in ours], w, label="ours (aostp db jumps)")
    ax.bar_label(b1, fmt="%g", fontsize=8)
    ax.bar_label(b2, fmt="%g", fontsize=8)
    ax.set_xticks(x, labels)
    ax.set_ylabel("singularity intervals (8.7)")
    ax.set_title("Singularity intervals per database")
    ax.legend()
    page.figure(fig, "singularities", "Singularity intervals: the dissertation's and ours",
                "Ours from docs/results/jumpsN.json (singular_intervals). Database 5: the printed "
                "sum is 223, its rows add up to 143.")


def _fig_jumps(page: Page, by_id: dict[str, EntryResult]) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.8))
    for ax, cid in zip(axes, ("table-9.2", "table-9.3", "table-9.4", "table-9.5"), strict=True):
        rows = [r for r in by_id[cid].values if r.label.endswith("outside")]
        sc = [r.label.split(",")[0].replace("scenario ", "") for r in rows]
        x = np.arange(len(rows))
        ax.semilogy(x, [r.published for r in rows], "s", ms=8, mfc="none", label="dissertation")
        ax.semilogy(x, [max(r.ours or 0.0, 1e-12) for r in rows], "o", label="ours")
        ax.set_xticks(x, sc)
        ax.set_xlabel("scenario")
        ax.set_ylabel(rows[0].unit)
        ax.set_title(f"Table {cid.split('-')[1]} (outside)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    page.figure(fig, "jumps", "Tables 9.2-9.5: largest jump heights outside singularity zones",
                "Squares: printed; dots: docs/results/jumpsN.json 'outside' (log scale).")


def _fig_control_effort(page: Page, root: Path) -> None:
    data = json.loads((root / "docs/results/studies/control-effort.json").read_text())
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 4), sharey=True)
    for ax, mean in zip(axes, (5.0, 7.5, 10.0), strict=True):
        for r in (r for r in data["rows"] if r["mean"] == mean):
            det = r["sigma"] == 0
            ax.plot(r["masses"], r["effort"], "r-o" if det else "g--", ms=3,
                    alpha=1.0 if det else 0.4 + r["sigma"] / 40,
                    label="deterministic" if det else f"robust sigma {r['sigma']:g} kg")
        ax.set_title(f"Fig. 10.19 (ours): m_0 = {mean:g} kg")
        ax.set_xlabel("realised mass [kg]")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("control effort [V^2 s]")
    page.figure(fig, "control_effort", "Fig. 10.19, our side: control effort over the "
                "realised mass", "From docs/results/studies/control-effort.json; the "
                "dissertation: parabolas touching zero at the nominal mass, robust up to 14 % "
                "lower at sigma 20 kg.")


def _fig_scenario5(page: Page, root: Path) -> None:
    data = json.loads((root / "docs/results/studies/scenario5-cases.json").read_text())
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    for case, style in ((1, "r-o"), (2, "g-o"), (3, "b--"), (4, "m:")):
        sel = [r for r in data["rows"] if r["case"] == case]
        ax.plot([r["true_mass"] for r in sel], [r["effort_total"] for r in sel], style, ms=3,
                label=f"case {case}")
    ax.set_xlabel("payload m [kg]")
    ax.set_ylabel("control effort at t_f [V^2 s]")
    ax.set_title("Fig. 10.38 (ours): scenario 5, theta_0R kept (1) vs switched at t_1 (2-4)")
    ax.legend()
    page.figure(fig, "scenario5_cases", "Fig. 10.37/10.38, our side: scenario-5 control effort",
                "From docs/results/studies/scenario5-cases.json.")


def reproduction_report(out_dir: Path | str, catalogue: Path | str | None = None,
                        root: Path = REPO_ROOT) -> tuple[Path, list[str]]:
    """Render the reproduction page into OUT (index.html + PNGs); the page and the problems.

    A catalogue that does not validate is still rendered (its problems listed at the top, a
    figure whose entries are missing or whose values failed is left out) so that one stale
    key does not hide the rest; the caller decides what the problems mean (the CLI: exit 1).
    CatalogueError only for a file that cannot be read as a catalogue at all.
    """
    doc = load_catalogue(catalogue)
    problems = validate(doc, root)
    broken = [i for i, e in enumerate(doc["entries"])
              if not isinstance(e, dict) or any(k not in e for k in _REQUIRED)]
    if broken:
        raise CatalogueError(f"catalogue entries {broken[:5]} lack required fields: "
                             + "; ".join(problems[:3]))
    results = evaluate(doc, root)
    out = Path(out_dir)
    page = Page(str(doc.get("title", "Reproduction")), out, embed_images=False)
    page.paragraph("One row per table and figure of the dissertation's chapters 8-11 (the "
                   "catalogue docs/results/reproduction/catalogue.yaml); our values are read "
                   "from the evidence files when the page is rendered (aostp report "
                   "--reproduction). Statuses: " + "; ".join(
                       f"{k}: {v}" for k, v in (doc.get("statuses") or {}).items()))
    page.table("Status per chapter", ["chapter", "tables", "figures",
                                      *[s.value for s in Status], "entries"],
               _summary_rows(doc), "summary")
    page.table("Work list: the NOT_YET entries grouped by what is missing",
               ["work item", "entries", "what is missing", "ids"],
               [[item, len(ids), what, ", ".join(ids)] for item, what, ids in work_list(doc)],
               "worklist")
    by_id = _by_id(results)
    for name, needs, draw in (
            ("table_11_1", ("table-11.1",), lambda: _fig_table_11_1(page, by_id["table-11.1"])),
            ("singularities", ("table-8.1", "table-8.2", "table-8.3", "table-8.4"),
             lambda: _fig_singularities(page, by_id)),
            ("jumps", ("table-9.2", "table-9.3", "table-9.4", "table-9.5"),
             lambda: _fig_jumps(page, by_id)),
            ("control_effort", ("fig-10.19",), lambda: _fig_control_effort(page, root)),
            ("scenario5_cases", ("fig-10.38",), lambda: _fig_scenario5(page, root))):
        entries = [by_id.get(cid) for cid in needs]
        if all(r is not None and r.entry.get("figure") == name and r.values
               and not any(v.error for v in r.values) for r in entries):
            try:
                draw()
            except (OSError, KeyError, ValueError, TypeError) as exc:
                problems.append(f"figure {name}: {type(exc).__name__}: {exc}")
        else:
            problems.append(f"figure {name}: not drawn (its entries {', '.join(needs)} are "
                            "missing, name another figure or have no valid values)")
    for res in results:
        if res.lines:
            _fig_db_line(page, res, res.lines)
    if problems:
        page.items.insert(2, ("table", "Catalogue problems",
                              "<table id='problems'>" + "".join(
                                  f"<tr><td>{html.escape(p)}</td></tr>" for p in problems)
                              + "</table>"))
    page.items.append(("table", "Every table and figure", _catalogue_table(results, out, root)))
    return page.write(), problems


def main(out_dir: Path | str) -> int:
    """``aostp report --reproduction``: render, print the page and any problems; exit 0 / 1."""
    from aostp_planner.cli.main import UsageError

    try:
        path, problems = reproduction_report(out_dir)
    except CatalogueError as exc:
        raise UsageError(str(exc)) from None
    doc = load_catalogue()
    for ch, c in status_counts(doc).items():
        print(f"chapter {ch}: " + ", ".join(f"{s.value} {c[s.value]}" for s in Status))
    for p in problems:
        print(f"problem: {p}")
    print(f"report: {path}")
    return 1 if problems else 0
