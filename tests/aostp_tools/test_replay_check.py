"""``aostp bag replay-check``: the comparison of decisions and the replay's order (pure,
synthetic records), and the parameters a replay starts the planner with."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from aostp_common.verdicts import Cause, Method, Verdict
from aostp_tools.replay_check import (
    Decision,
    RecordKind,
    Reference,
    ReplayRecord,
    StepAction,
    Tolerance,
    compare_decisions,
    first_per_key,
    format_table,
    recording_gaps,
    replay_schedule,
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


# -- the replay's order (replay_schedule) ----------------------------------------------------
MS = 1_000_000   # ns


def _input(stamp_ms: float | None, pub: int = 0) -> ReplayRecord:
    return ReplayRecord(RecordKind.INPUT, None if stamp_ms is None else int(stamp_ms * MS), pub)


def _clock(ms: float, pub: int = 0) -> ReplayRecord:
    return ReplayRecord(RecordKind.CLOCK, int(ms * MS), pub)


def _verdict(ms: float, pub: int = 0, tag: str = "0220000001", stage: int = 1
             ) -> ReplayRecord:
    return ReplayRecord(RecordKind.DECISION, int(ms * MS), pub, (tag, stage))


def _trace(records: list[ReplayRecord]) -> list[str]:
    """The schedule as "P<index>" (publish; "E<index>" early) and "A<index>" (await)."""
    return [("A" if s.action == StepAction.AWAIT else "E" if s.early else "P") + str(s.index)
            for s in replay_schedule(records)]


def test_an_input_logged_after_its_decision_but_stamped_before_is_published_first() -> None:
    # the stage-1 hold at t_1 - 16 ms = 184 ms: the clock stands there, the planner decides
    # once the sample stamped 180 ms is in; the recorder logged that sample after the verdict
    records = [_clock(176, pub=1), _input(150, pub=2),          # 0, 1: clock, the estimate
               _clock(184, pub=4),                             # 2: the hold
               _verdict(184, pub=5),                           # 3: the stage-1 decision
               _input(180, pub=3),                             # 4: sample t_1 - 20 ms
               _input(184, pub=6),                             # 5: the next sample (after it)
               _clock(186, pub=7), _input(188, pub=8)]         # 6, 7: time goes on
    trace = _trace(records)
    assert trace == ["P0", "P1", "P2", "E4", "A3", "P5", "P6", "P7"]
    # the old order (wait only where the clock advances) published the sample after the wait
    # would have been reached; now it is before the wait, and nothing stamped later is
    assert trace.index("E4") < trace.index("A3") < trace.index("P5")


def test_clock_never_passes_a_decision_before_it_is_made() -> None:
    # the verdict is logged after the clock had moved on (the recorder took /clock first)
    records = [_clock(100, pub=1), _input(99, pub=2), _clock(104, pub=4),
               _verdict(100, pub=3, stage=0), _input(104, pub=5)]
    trace = _trace(records)
    assert trace == ["P0", "P1", "A3", "P2", "P4"]


def test_what_was_sent_in_reaction_to_a_decision_stays_after_it() -> None:
    # stamped at the held time but published after the verdict (the controller's PICKED):
    # logged before the verdict, it still waits for the decision
    records = [_clock(200, pub=1), _input(200, pub=5), _verdict(200, pub=4, stage=0),
               _input(190, pub=2)]
    assert _trace(records) == ["P0", "E3", "A2", "P1"]


def test_unstamped_inputs_keep_their_log_place_and_unknown_publish_times_use_stamps() -> None:
    records = [_clock(10), _verdict(10, stage=0), _input(None), _input(10), _input(11),
               _clock(12)]
    # no publish times: the input stamped at the decision's time goes first, the unstamped
    # one and the later one after the wait
    assert _trace(records) == ["P0", "E3", "A1", "P2", "P4", "P5"]


def test_every_record_is_scheduled_once_and_decisions_in_time_order() -> None:
    records = [_clock(1, pub=1), _verdict(5, pub=9, tag="b"), _verdict(3, pub=8, tag="a"),
               _input(2, pub=3), _clock(6, pub=10)]
    steps = replay_schedule(records)
    assert sorted(s.index for s in steps) == list(range(len(records)))
    awaits = [records[s.index].key for s in steps if s.action == StepAction.AWAIT]
    assert awaits == [("a", 1), ("b", 1)]
    assert replay_schedule([]) == []


def test_a_gap_in_the_recorded_joint_states_before_a_stage1_decision_is_named() -> None:
    samples = [_input(t, pub=int(t)) for t in range(100, 181, 4)]          # 100..180 ms
    lost = [_input(t, pub=int(t)) for t in range(100, 161, 4)]             # 164..180 lost
    for recorded, expect in ((samples, []), (lost, [("0220000001", 1)])):
        records = [*recorded, _verdict(184, pub=185), _verdict(184, pub=186, stage=0)]
        gaps = recording_gaps(records, list(range(len(recorded))), "/r3/joint_states")
        assert [(g.tag, g.stage) for g in gaps] == expect
        for g in gaps:
            assert abs(g.period_s - 0.004) < 1e-12 and "lost by the recorder" in g.text()
    # too few samples: no period, no check
    assert recording_gaps([_input(1), _verdict(184)], [0], "/r3/joint_states") == []
