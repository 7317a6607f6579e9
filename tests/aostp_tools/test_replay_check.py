"""``aostp bag replay-check``: the comparison of decisions (pure, synthetic records) and the
parameters a replay starts the planner with."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from aostp_common.verdicts import Cause, Method, Verdict
from aostp_tools.replay_check import (
    Decision,
    Reference,
    Tolerance,
    compare_decisions,
    first_per_key,
    format_table,
    summary_line,
)
from aostp_tools.replay_node import ReplayError, parse_param, planner_parameters, ros_args_params

KNOTS = (0.0, 0.0, 0.0, 0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0, 1.0, 1.0, 1.0)
BETA = (2.0, 2.5, 3.0, 3.2, 3.0, 2.5, 2.0, 1.5)


def _decision(tag: str = "0220000001", stage: int = 0, **kw) -> Decision:
    ref = Reference(duration_s=1.3, knots=KNOTS, beta_coefficients=BETA,
                    theta1_coefficients=(0.1,) * 8, theta2_coefficients=(0.7,) * 8,
                    theta3_coefficients=(1.7,) * 8)
    fields = {"verdict": Verdict.REFERENCE, "method": Method.ORDER1, "mass_mean_kg": 12.0,
              "mass_stddev_kg": 0.1, "start_time_ns": 5_000_000_000, "reference": ref}
    fields.update(kw)
    return Decision(tag, stage, **fields)


def _records(*decisions: Decision) -> dict[tuple[str, int], Decision]:
    return first_per_key(decisions)


def test_identical_decisions_have_no_difference() -> None:
    rec = _records(_decision(), _decision(stage=1, method=Method.SOLVE))
    result = compare_decisions(rec, dict(rec))
    assert result.identical and result.differences == []
    assert format_table(result) == []
    assert summary_line(result).startswith("replay-check: identical: 2 of 2")


def test_a_changed_method_is_one_named_difference() -> None:
    rec = _records(_decision(), _decision("0220000002"))
    rep = _records(_decision(), _decision("0220000002", method=Method.SOLVE))
    result = compare_decisions(rec, rep)
    assert [(d.tag, d.stage, d.field, d.recorded, d.replayed) for d in result.differences] \
        == [("0220000002", 0, "method", "ORDER1", "SOLVE")]
    assert result.differing_keys == [("0220000002", 0)]
    table = format_table(result)
    assert "ORDER1" in table[1] and "-> SOLVE" in table[1]
    assert "1 of 2 recorded decision(s) differ" in summary_line(result)


def test_enum_fields_are_compared_by_name() -> None:
    rec = _records(_decision(stage=1))
    rep = _records(_decision(stage=1, verdict=Verdict.NO_CORRECTION, cause=Cause.INPUT_MISSING,
                             reference=None))
    got = {d.field: (d.recorded, d.replayed) for d in compare_decisions(rec, rep).differences}
    assert got["verdict"] == ("REFERENCE", "NO_CORRECTION")
    assert got["cause"] == ("NONE", "INPUT_MISSING")
    assert got["reference"] == ("published", "none")


def test_coefficients_within_the_tolerance_are_equal_beyond_it_differ() -> None:
    tol = Tolerance(abs_tol=1e-9, rel_tol=1e-6)
    rec = _records(_decision())
    base = rec[("0220000001", 0)].reference
    assert base is not None
    near = replace(base, beta_coefficients=tuple(b * (1 + 1e-7) for b in BETA))
    far = replace(base, beta_coefficients=BETA[:3] + (BETA[3] + 1e-3,) + BETA[4:])
    assert compare_decisions(rec, _records(_decision(reference=near)), tol).identical
    result = compare_decisions(rec, _records(_decision(reference=far)), tol)
    assert [d.field for d in result.differences] == ["beta_coefficients"]
    assert result.differences[0].recorded.startswith("beta_coefficients[3]=")
    # a changed number of coefficients is a difference, not an exception
    short = replace(base, knots=KNOTS[:-1])
    assert [d.field for d in compare_decisions(rec, _records(_decision(reference=short)),
                                               tol).differences] == ["knots"]


def test_tolerance_edge_cases() -> None:
    tol = Tolerance()
    assert tol.close(math.nan, math.nan) and not tol.close(math.nan, 1.0)
    assert tol.close(math.inf, math.inf) and not tol.close(math.inf, 1e300)
    assert tol.close(0.0, 5e-10) and not tol.close(0.0, 5e-9)
    with pytest.raises(ValueError):
        Tolerance(abs_tol=-1.0)


def test_missing_and_extra_decisions() -> None:
    rec = _records(_decision(), _decision(stage=1))
    rep = _records(_decision(), _decision("0220000009"))
    result = compare_decisions(rec, rep)
    got = [(d.tag, d.stage, d.field, d.replayed) for d in result.differences]
    assert got == [("0220000001", 1, "decision", "missing"),
                   ("0220000009", 0, "decision", "extra: REFERENCE ORDER1")]
    assert result.to_dict()["differing_decisions"] == [
        {"tag": "0220000001", "stage": 1}, {"tag": "0220000009", "stage": 0}]


def test_a_repeated_verdict_counts_once_the_first() -> None:
    first = _decision()
    again = _decision(method=Method.SOLVE)
    assert first_per_key([first, again]) == {first.key: first}


def test_planner_parameters_recorded_then_overridden() -> None:
    summary = {"scenario": 5, "sim_time": True, "planner_ros_args": [
        "--ros-args", "-p", "scenario:=5", "-p", "use_sim_time:=true", "-p",
        "require_databases:=true", "-p", "lockstep:=true"]}
    params, note = planner_parameters(summary, [parse_param("stage1_start:=reference")])
    assert note == ""
    assert params == {"scenario": "5", "use_sim_time": "true", "require_databases": "true",
                      "lockstep": "true", "stage1_start": "reference"}
    assert ros_args_params(["-p", "a:=1", "-p", "b:=x:=y"]) == {"a": "1", "b": "x:=y"}


def test_planner_parameters_rebuilt_for_an_old_summary() -> None:
    params, note = planner_parameters({"scenario": 2, "sim_time": True, "lockstep": True,
                                       "seed": 1, "bags_requested": 3})
    assert "rebuilt" in note
    assert params["scenario"] == "2" and params["lockstep"] == "true"
    assert params["use_sim_time"] == "true"


def test_bad_inputs_are_refused() -> None:
    with pytest.raises(ReplayError, match="sim time"):
        planner_parameters({"scenario": 2, "sim_time": False})
    for bad in ("stage1_start", "=x", "a:=", ":=b"):
        with pytest.raises(ValueError):
            parse_param(bad)
