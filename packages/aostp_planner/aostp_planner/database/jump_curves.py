"""The courses behind the chapter-9 jump figures (dissertation section 9.1), for export.

:func:`~aostp_planner.database.jumps.jump_report` keeps only the maxima (Tables 9.1-9.5);
:func:`jump_curves` exports what the figures show, along the grid lines through the
published points of ``config/jump_curves.yaml``:

* per interval of a line (the jump at its right node, approximated from the left node by the
  decision criterion, (9.1)-(9.2)): the relative jump Delta_r gamma_k (9.5) of the figure's
  coefficient and its maximum over k, the maxima over time of Delta theta_i, Delta
  thetadot_i (9.8)-(9.9), Delta A, Delta Adot (9.16)-(9.17), the cuts Delta theta_i(m, t*)
  at the published times, and the order-0 / order-1 errors e_0, e_1 (8.10)-(8.11) of the
  coefficient at the right node (Fig. 8.44). Inside a singularity interval the jump of (9.3)
  is zero by construction; ours is the error of the lookup at the interval's midpoint
  against a true optimum there (what the planner does), as in ``jump_report``;
* the time courses at each published point and at the line's largest jump;
* the coefficient gamma_k^g (steps and ramps) around its largest relative jump (Fig. 9.6);
* the optima of neighbouring grid points over time (Figs. 9.7, 9.8, 9.14, 9.16).

Edge cases: a published value outside the grid is snapped to the nearest node (reported as
``snapped``); intervals touching an unsolved node are skipped.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_common.config_schema import Invalid, Range, at_least, load, setting
from aostp_planner.config import CONFIG_DIR
from aostp_planner.database.build import STATUS_OK
from aostp_planner.database.jumps import (
    FIELDS,
    _values,
    best_from_neighbours,
    coefficient_rel,
    state_differences,
)
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.database.spec import COMPONENT_NAMES
from aostp_planner.model.kinematics import tcp_position, tcp_velocity

CONFIG_FILE = CONFIG_DIR / "jump_curves.yaml"


@dataclass(frozen=True)
class PublishedPoint:
    """A published point of a time-course figure."""

    zone: str = setting(choices=("outside", "inside"), doc="the caption's zone")
    joint: int = setting("1", Range(1, 3), doc="joint i of Delta theta_i, Delta thetadot_i")
    at: Mapping[str, float] = setting("kg or rad", keys=COMPONENT_NAMES, all_keys=False)
    cut_times_s: tuple[float, ...] = setting("s", Range(0.0, 10.0),
                                             doc="times of the cuts over the line")
    figures: tuple[str, ...] = setting(doc="catalogue ids this point serves")


@dataclass(frozen=True)
class ScenarioCurves:
    """The published line and points of one scenario's figures."""

    coefficient: str = setting(pattern=r"beta[2-7]|theta[1-3]_[3-7]",
                               what="beta<k> (k = 2..7) or theta<i>_<k> (k = 3..7)")
    coefficient_line: Mapping[str, float] = setting("kg or rad", keys=COMPONENT_NAMES,
                                                    all_keys=False)
    coefficient_max_at: tuple[float, ...] = setting("kg or rad")
    points: tuple[PublishedPoint, ...] = setting()
    published: Mapping[str, float] = setting("1, rad, rad/s, m, m/s", Range(0.0, None),
                                             keys=FIELDS)


@dataclass(frozen=True)
class JumpCurveConfig:
    """``config/jump_curves.yaml``."""

    time_samples: int = setting("1", Range(10, 2000))
    coefficient_window: int = setting("1", at_least(1))
    node_count: int = setting("1", Range(1, 9))
    scenarios: Mapping[int, ScenarioCurves] = setting()

    def check_config(self) -> None:
        for sc, entry in self.scenarios.items():
            if not entry.points:
                raise Invalid(f"scenarios.{sc}.points", "must list at least one point")


def load_jump_curve_config(path: Path | str | None = None) -> JumpCurveConfig:
    """Load ``config/jump_curves.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(JumpCurveConfig, path if path is not None else CONFIG_FILE,
                root="jump_curves")


def free_coefficient_names(K: int) -> list[str]:
    """Names of the 21 free coefficients x (problem.py ``coefficients``, (7.3)-(7.13)):
    gamma_2..K-1,beta then gamma_3..K-1,theta_i for i = 1, 2, 3 (1-based k)."""
    return ([f"beta{k}" for k in range(2, K)]
            + [f"theta{i}_{k}" for i in range(1, 4) for k in range(3, K)])


def _round(a: Any, digits: int = 4) -> Any:
    """Significant digits for the JSON export (lists keep their shape; NaN -> None)."""
    arr = np.asarray(a, dtype=float)
    out = np.vectorize(lambda v: float(f"{v:.{digits}g}"), otypes=[float])(arr) if arr.size \
        else arr
    return np.where(np.isfinite(out), out, np.nan).tolist() if out.ndim else float(out)


def _clean(obj: Any) -> Any:
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    if isinstance(obj, list):
        return [_clean(v) for v in obj]
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    return obj


def nearest_index(db: TrajectoryDatabase, values: Mapping[str, float]) -> tuple[list[int], bool]:
    """Grid indices of the node nearest ``values`` (axes absent: index 0) and whether any
    value lay off the grid's range (snapped)."""
    idx, snapped = [], False
    for axis in db.spec.axes:
        v = values.get(axis.name, axis.start)
        pos = (v - axis.start) / axis.step
        k = int(round(pos))
        if k < 0 or k > axis.size - 1:
            snapped = True
        idx.append(min(max(k, 0), axis.size - 1))
    return idx, snapped


def line_nodes(db: TrajectoryDatabase, idx: list[int]) -> np.ndarray:
    """Flat indices of the grid line through ``idx`` along the direction axis."""
    d = db.spec.direction_index
    out = []
    for k in range(db.spec.shape[d]):
        j = list(idx)
        j[d] = k
        out.append(db._flat(j))
    return np.array(out, dtype=int)


def _interval(db: TrajectoryDatabase, left: int, right: int
              ) -> tuple[np.ndarray, np.ndarray, dict[str, float], bool, float] | None:
    """(x_true, x_approx, values, singular, position) of one interval's jump: outside a
    singularity interval the right node against its prediction from the left node (9.1)-
    (9.2); inside, a true optimum at the midpoint against the lookup there."""
    c = db.contents
    if c.status[left] != STATUS_OK or c.status[right] != STATUS_OK:
        return None
    idx = list(np.unravel_index(left, db.spec.shape))
    key = db._interval_key(idx)
    d = db.spec.direction_index
    if not db.singular[key]:
        values = _values(db, right)
        x_approx = db.predict(left, values, db.first_left[key])
        return c.x[right], x_approx, values, False, float(c.inputs[right, d])
    mid = {n: 0.5 * (a + b) for n, a, b in zip(db.spec.axis_names, c.inputs[left],
                                               c.inputs[right], strict=True)}
    truth = best_from_neighbours(db, mid, [left, right])
    answer = db.lookup(mid)
    if truth is None or answer.x is None:
        return None
    return truth.x, answer.x, mid, True, float(mid[db.spec.direction])


def line_curves(db: TrajectoryDatabase, nodes: np.ndarray, coefficient: int,
                cut_times: list[float], joint: int) -> dict[str, Any]:
    """Per interval of a line: the columns listed in the module docstring."""
    names = ["p", "singular", "coeff_rel", "coeff_rel_max", "coeff_rel_argmax", "A", "Adot",
             "e0", "e1", "order1"] + [f"theta_{i}" for i in (1, 2, 3)] + \
        [f"thetadot_{i}" for i in (1, 2, 3)]
    cols: dict[str, list] = {n: [] for n in names}
    cuts = {f"{t:g}": {"theta": [], "thetadot": []} for t in cut_times}
    per_k = np.zeros(db.contents.x.shape[1])
    rows: list[tuple[int, int]] = []
    for k in range(len(nodes) - 1):
        left, right = int(nodes[k]), int(nodes[k + 1])
        got = _interval(db, left, right)
        if got is None:
            continue
        x_true, x_approx, values, singular, pos = got
        rel = coefficient_rel(x_true, x_approx)
        diff = state_differences(db, x_true, x_approx, values)
        if not singular:
            per_k = np.maximum(per_k, rel)
        ones = np.ones(len(x_true), dtype=bool)
        idx = list(np.unravel_index(left, db.spec.shape))
        flags = db.first_left[db._interval_key(idx)]
        e0 = float(x_true[coefficient] - db.contents.x[left][coefficient])
        e1 = float(x_true[coefficient] - db.predict(left, values, ones)[coefficient])
        cols["p"].append(pos)
        cols["singular"].append(bool(singular))
        cols["coeff_rel"].append(float(rel[coefficient]))
        cols["coeff_rel_max"].append(float(rel.max()))
        cols["coeff_rel_argmax"].append(int(rel.argmax()))
        cols["A"].append(float(diff.A.max()))
        cols["Adot"].append(float(diff.Adot.max()))
        cols["e0"].append(e0)
        cols["e1"].append(e1)
        cols["order1"].append(bool(flags[coefficient]))
        for i in range(3):
            cols[f"theta_{i + 1}"].append(float(diff.theta[i].max()))
            cols[f"thetadot_{i + 1}"].append(float(diff.thetadot[i].max()))
        for t in cut_times:
            cut = cuts[f"{t:g}"]
            cut["theta"].append(float(np.interp(t, diff.t, diff.theta[joint - 1])))
            cut["thetadot"].append(float(np.interp(t, diff.t, diff.thetadot[joint - 1])))
        rows.append((left, right))
    out: dict[str, Any] = {}
    for n, v in cols.items():
        out[n] = v if n in ("singular", "coeff_rel_argmax", "order1") else _round(v)
    out["cuts"] = {t: {q: _round(v) for q, v in cut.items()} for t, cut in cuts.items()}
    out["per_coefficient_max"] = _round(per_k)
    out["_rows"] = rows
    return out


def _time_course(db: TrajectoryDatabase, left: int, right: int, samples: int
                 ) -> dict[str, Any] | None:
    got = _interval(db, left, right)
    if got is None:
        return None
    x_true, x_approx, values, singular, pos = got
    diff = state_differences(db, x_true, x_approx, values, samples)
    return {"p": _round(pos, 6), "values": {k: _round(v, 6) for k, v in values.items()},
            "singular": bool(singular), "t": _round(diff.t, 5), "theta": _round(diff.theta),
            "thetadot": _round(diff.thetadot), "A": _round(diff.A), "Adot": _round(diff.Adot),
            "maxima": {k: _round(v) for k, v in diff.maxima().items()}}


def _node_trajectories(db: TrajectoryDatabase, nodes: list[int], samples: int
                       ) -> list[dict[str, Any]]:
    """The stored optima of grid nodes over time: thetadot_i, TCP position and velocity."""
    robot = db.config.robot
    out = []
    for node in nodes:
        if db.contents.status[node] != STATUS_OK:
            continue
        values = _values(db, node)
        inp = db.input_for(values)
        traj = db.solver.trajectory(inp, db.contents.x[node])
        t = np.linspace(inp.start.t, traj.t_end, samples)
        th, qd, _ = traj.kinematic_state(t)
        a, v = tcp_position(robot, th), tcp_velocity(robot, th, qd)
        out.append({"values": {k: _round(x, 6) for k, x in values.items()}, "t": _round(t, 5),
                    "thetadot": _round(qd), "tcp": _round(a),
                    "tcp_norm": _round(np.linalg.norm(a, axis=0)), "tcp_velocity": _round(v),
                    "tcp_speed": _round(np.linalg.norm(v, axis=0)),
                    "thetadot_sign_changes": [int(np.sum(np.diff(np.sign(q[np.abs(q) > 1e-9]))
                                                         != 0)) for q in qd]})
    return out


def _coefficient_course(db: TrajectoryDatabase, rows: list[tuple[int, int]], line: dict,
                        coefficient: int, window: int) -> dict[str, Any]:
    """gamma_k^g around the largest relative jump outside singularity intervals: per
    interval the ramp from the left node (its order by the criterion) to the prediction at
    the right node, then the step to the right node's optimum (Fig. 9.6)."""
    rel = np.array([np.nan if s else r for r, s in zip(line["coeff_rel"], line["singular"],
                                                       strict=True)], dtype=float)
    if not np.isfinite(rel).any():
        return {}
    k_max = int(np.nanargmax(rel))
    d = db.spec.direction_index
    c = db.contents
    ramps = []
    for k in range(max(0, k_max - window), min(len(rows), k_max + window + 1)):
        left, right = rows[k]
        if line["singular"][k]:
            continue
        idx = list(np.unravel_index(left, db.spec.shape))
        flags = db.first_left[db._interval_key(idx)]
        x_pred = db.predict(left, _values(db, right), flags)[coefficient]
        ramps.append([float(c.inputs[left, d]), float(c.x[left, coefficient]),
                      float(c.inputs[right, d]), float(x_pred), float(c.x[right, coefficient])])
    return {"max_at": _round(line["p"][k_max], 6), "max_rel": _round(rel[k_max]),
            "ramps": [_round(r, 7) for r in ramps]}


def jump_curves(db: TrajectoryDatabase, entry: ScenarioCurves, time_samples: int = 100,
                window: int = 8, node_count: int = 3) -> dict[str, Any]:
    """Every course of one scenario's chapter-9 figures (module docstring); JSON-ready."""
    K = db.verifier.basis.size
    names = free_coefficient_names(K)
    coefficient = names.index(entry.coefficient)
    d = db.spec.direction_index
    lines: dict[str, Any] = {}
    line_rows: dict[str, list[tuple[int, int]]] = {}

    def label_of(values: Mapping[str, float]) -> tuple[str, list[int]]:
        idx, _ = nearest_index(db, values)
        cross = {a.name: a.values[i] for k, (a, i) in
                 enumerate(zip(db.spec.axes, idx, strict=True)) if k != d}
        return ", ".join(f"{n} {v:g}" for n, v in cross.items()) or db.spec.direction, idx

    wanted: dict[str, tuple[list[int], set[float], int]] = {}
    for values, cuts, joint in [(entry.coefficient_line, (), entry.points[0].joint)] + [
            (pt.at, pt.cut_times_s, pt.joint) for pt in entry.points]:
        label, idx = label_of(values)
        _, known, j = wanted.get(label, (idx, set(), joint))
        wanted[label] = (idx, known | set(cuts), j)
    for label, (idx, cuts, joint) in wanted.items():
        cross = {a.name: a.values[i] for k, (a, i) in
                 enumerate(zip(db.spec.axes, idx, strict=True)) if k != d}
        lines[label] = {"cross": _round(list(cross.values()), 6), "cross_axes": list(cross),
                        "joint": joint, **line_curves(db, line_nodes(db, idx), coefficient,
                                                      sorted(cuts), joint)}
        line_rows[label] = lines[label].pop("_rows")
    coeff_label = label_of(entry.coefficient_line)[0]
    worst: dict[str, Any] = {}
    for label, line in lines.items():
        j = line["joint"]
        vals = np.array([np.nan if s else v for v, s in zip(line[f"theta_{j}"],
                                                           line["singular"], strict=True)])
        if np.isfinite(vals).any():
            worst[label] = _time_course(db, *line_rows[label][int(np.nanargmax(vals))],
                                        time_samples)
    points = []
    for point in entry.points:
        label = label_of(point.at)[0]
        idx, snapped = nearest_index(db, point.at)
        rows = line_rows[label]
        target = idx[d]
        # the interval whose right node is the published point's node
        k_row = min(range(len(rows)), key=lambda k: abs(int(np.unravel_index(
            rows[k][1], db.spec.shape)[d]) - target)) if rows else None
        course = _time_course(db, *rows[k_row], time_samples) if k_row is not None else None
        line = lines[label]
        outside = [k for k, sing in enumerate(line["singular"]) if not sing]
        j = point.joint
        line_maxima = {q: max((line[col][k] for k in outside), default=None) for q, col in (
            ("theta_abs_rad", f"theta_{j}"), ("thetadot_abs_radps", f"thetadot_{j}"),
            ("A_abs_m", "A"), ("Adot_abs_mps", "Adot"))}
        cut_maxima = [{"t": t, **{q: max((line["cuts"][f"{t:g}"][q][k] for k in outside),
                                         default=None) for q in ("theta", "thetadot")}}
                      for t in point.cut_times_s]
        peak = None
        if worst.get(label) is not None:  # when the line's largest jump peaks (Figs. 9.11...)
            w = worst[label]
            peak = {q: float(w["t"][int(np.argmax(np.array(w[q])[j - 1]))])
                    for q in ("theta", "thetadot")}
        points.append({"zone": point.zone, "joint": point.joint, "figures": list(point.figures),
                       "line_maxima": line_maxima, "cut_maxima": cut_maxima,
                       "line_peak_time_s": peak,
                       "at": dict(point.at), "snapped": snapped, "line": label,
                       "interval_singular": bool(lines[label]["singular"][k_row])
                       if k_row is not None else None, "course": course})
    first = points[0]
    idx, _ = nearest_index(db, entry.points[0].at)
    around = line_nodes(db, idx)
    centre = idx[d]
    lo = max(0, min(centre - node_count // 2, len(around) - node_count))
    nodes = [int(n) for n in around[lo:lo + node_count]]
    summary = {}
    for field in FIELDS[1:]:
        key = {"theta_abs_rad": "theta", "thetadot_abs_radps": "thetadot", "A_abs_m": "A",
               "Adot_abs_mps": "Adot"}[field]
        best = 0.0
        for line in lines.values():
            cols = [line[f"{key}_{i}"] for i in (1, 2, 3)] if key.startswith("theta") \
                else [line[key]]
            for col, sing in ((c, line["singular"]) for c in cols):
                vals = [v for v, s in zip(col, sing, strict=True) if not s and v is not None]
                best = max(best, max(vals, default=0.0))
        summary[field] = best
    best_coeff = 0.0
    for line in lines.values():
        vals = [v for v, s in zip(line["coeff_rel_max"], line["singular"], strict=True)
                if not s and v is not None]
        best_coeff = max(best_coeff, max(vals, default=0.0))
    summary["coeff_rel_max"] = best_coeff
    e0 = np.abs(np.array(lines[coeff_label]["e0"], dtype=float))
    e1 = np.abs(np.array(lines[coeff_label]["e1"], dtype=float))
    order1 = np.array(lines[coeff_label]["order1"], dtype=bool)
    chosen_ok = np.where(order1, e1 <= e0, e0 <= e1) if e0.size else np.zeros(0, bool)
    return _clean({
        "scenario": db.spec.scenario, "direction": db.spec.direction,
        "coefficient": entry.coefficient, "coefficient_index": coefficient,
        "coefficient_names": names, "coefficient_line": coeff_label,
        "published": dict(entry.published),
        "published_max_at": list(entry.coefficient_max_at), "summary": summary,
        "singular_intervals": int(np.sum([np.sum(line["singular"])
                                          for line in lines.values()])),
        "criterion_choice_holds": float(np.mean(chosen_ok)) if chosen_ok.size else None,
        "order1_share": float(np.mean(order1)) if order1.size else None,
        "lines": lines, "points": points, "worst": worst,
        "coefficient_course": _coefficient_course(db, line_rows[coeff_label],
                                                  lines[coeff_label], coefficient, window),
        "nodes": _node_trajectories(db, nodes, time_samples),
        "nodes_at": first["at"],
    })
