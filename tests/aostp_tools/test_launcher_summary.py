"""The launcher's judging of a run from typed messages, without processes or DDS.

The monitor's ``take_*`` methods (the pure halves of its subscriptions) are fed real
``aostp_msgs`` messages; :meth:`CellLauncher.finish` judges the run and fills the summary, and
:func:`summary_lines` is the printed table (its last line is the verdict). See the launcher's
module docstring and docs/lockstep.md for what counts as *late (system)*.
"""

from __future__ import annotations

import argparse
import json
import shutil

import pytest

from aostp_common.verdicts import Cause, ManualCause, Method, Stage1Outcome, Verdict
from aostp_msgs.msg import BagEvent, BaggageSourceMessage, CycleReport, PlannerVerdict
from aostp_tools import cli_cell
from aostp_tools.cell_monitor import (
    Monitor,
    _clean,
    judge_run,
    live_line,
    summary_lines,
)
from aostp_tools.faults import (
    NODE_NAMES,
    fault_barriers,
    parse_faults,
)
from aostp_tools.launcher import (
    CellLauncher,
    Options,
)

TAGS = ("0550000001", "0550000002", "0550000003")
CYCLE_S = 10.0       # sim s between the bags' pick-ups
MOTION_S = 1.5       # s
PLANNER = NODE_NAMES["planner"]


def _time(t: float):
    from builtin_interfaces.msg import Time

    return Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


@pytest.fixture
def make_launcher():
    made: list[CellLauncher] = []

    def make(**kw) -> CellLauncher:
        kw.setdefault("scenario", 5)
        kw.setdefault("bags", len(TAGS))
        kw.setdefault("sim_time", True)
        kw.setdefault("quiet", True)
        launcher = CellLauncher(Options(**kw))
        made.append(launcher)
        return launcher

    yield make
    for launcher in made:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)


def _report(tag: str, end_s: float, manual_cause: int = ManualCause.NONE,
            stage1: int = Stage1Outcome.APPLIED, method: int = Method.ORDER1) -> CycleReport:
    manual = manual_cause != ManualCause.NONE
    r = CycleReport(tag_number=tag, scenario=5, true_mass_kg=8.0, known_mass_mean_kg=8.0,
                    known_mass_stddev_kg=0.05, method=method,
                    knowledge="none (manual handling)" if manual else "estimate at t_1",
                    motion_time_s=0.0 if manual else MOTION_S, cycle_time_s=4.0,
                    control_effort_total=0.0 if manual else 0.03, manual_handling=manual,
                    manual_cause=manual_cause,
                    stage1_outcome=Stage1Outcome.NONE if manual else stage1)
    r.header.stamp = _time(end_s)
    return r


def _feed(m: Monitor, outcomes: dict[str, CycleReport | str | None]) -> None:
    """Every tag: BSM, AT_PICKUP; then its report, a MANUAL_HANDLING event without report
    (str: its reason) or nothing (lost)."""
    for k, tag in enumerate(outcomes):
        m.take_bsm(BaggageSourceMessage(tag_number=tag))
        t0 = CYCLE_S * k
        m.take_event(BagEvent(tag_number=tag, event=BagEvent.AT_PICKUP, stamp=_time(t0)))
        out = outcomes[tag]
        if isinstance(out, CycleReport):
            if not out.manual_handling:
                m.take_event(BagEvent(tag_number=tag, event=BagEvent.PICKED,
                                      stamp=_time(t0 + 1.25)))
            m.take_report(out)
        elif isinstance(out, str):
            m.take_event(BagEvent(tag_number=tag, event=BagEvent.MANUAL_HANDLING,
                                  stamp=_time(t0 + 1.25), reason=out))


def _moved(k: int, **kw) -> CycleReport:
    return _report(TAGS[k], CYCLE_S * k + 4.0, **kw)


def _verdict(tag: str, stage: int, method: int, latency_s: float, budget_s: float,
             verdict: int = Verdict.REFERENCE, cause: int = Cause.NONE,
             trajectory_id: int = 1) -> PlannerVerdict:
    return PlannerVerdict(tag_number=tag, stage=stage, verdict=verdict, cause=cause,
                          method=method, trajectory_id=trajectory_id, wall_latency_s=latency_s,
                          wall_budget_s=budget_s, deadline_missed=latency_s > budget_s)


def test_a_bag_without_reference_in_time_fails_the_run(make_launcher) -> None:
    launcher = make_launcher()
    late = _report(TAGS[1], CYCLE_S + 2.0, manual_cause=ManualCause.NO_REFERENCE)
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: late, TAGS[2]: _moved(2)})
    assert launcher.finish(0, "", 5.0) == 1
    s = launcher.summary
    assert s["exit_code"] == 1 and s["late_bags"] == [{"tag": TAGS[1], "cause": "NO_REFERENCE"}]
    lines = summary_lines(s)
    assert lines[-1] == f"cell: FAILED (1 bag(s) late: {TAGS[1]} NO_REFERENCE)"
    assert any(line.startswith("late (system)") and f"1: {TAGS[1]} NO_REFERENCE" in line
               for line in lines)
    by_tag = {b["tag"]: b for b in s["bags"]}
    assert by_tag[TAGS[1]]["manual_cause"] == "NO_REFERENCE"
    assert by_tag[TAGS[1]]["late_cause"] == "NO_REFERENCE"
    assert by_tag[TAGS[0]]["manual_cause"] == "NONE" and by_tag[TAGS[0]]["late_cause"] is None


def test_late_bags_of_a_run_with_a_kill_fault_are_reported_not_failed(make_launcher) -> None:
    launcher = make_launcher(faults="kill:2:planner")
    launcher.faults_injected["kill planner"] += 1    # what _kill counts when it fired
    late = _report(TAGS[1], CYCLE_S + 4.0, stage1=Stage1Outcome.LATE)
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: late, TAGS[2]: _moved(2)})
    assert launcher.finish(0, "", 5.0) == 0
    s = launcher.summary
    assert s["late_bags"] == [{"tag": TAGS[1], "cause": "STAGE1_LATE"}]
    assert "kill" in s["late_excused_by"]
    assert summary_lines(s)[-1] == "cell: OK"


def test_a_kill_fault_that_never_fired_excuses_nothing(make_launcher) -> None:
    launcher = make_launcher(faults="kill:3:planner")
    late = _report(TAGS[1], CYCLE_S + 4.0, stage1=Stage1Outcome.LATE)
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: late, TAGS[2]: _moved(2)})
    assert launcher.finish(0, "", 5.0) == 1
    assert summary_lines(launcher.summary)[-1] == (
        f"cell: FAILED (1 bag(s) late: {TAGS[1]} STAGE1_LATE)")


def test_manual_handling_event_without_report_is_late_with_unknown_cause(make_launcher
                                                                          ) -> None:
    launcher = make_launcher()
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: "no reference", TAGS[2]: _moved(2)})
    assert launcher.finish(0, "", 5.0) == 1
    assert launcher.summary["late_bags"] == [{"tag": TAGS[1], "cause": "UNKNOWN"}]
    assert launcher.summary["lost_bags"] == []


@pytest.mark.parametrize("report", [
    _report(TAGS[1], CYCLE_S + 2.0, manual_cause=ManualCause.OVER_LIMIT),
    _report(TAGS[1], CYCLE_S + 2.0, manual_cause=ManualCause.PROTECTIVE_STOP),
    _report(TAGS[1], CYCLE_S + 4.0, stage1=Stage1Outcome.NO_CORRECTION),
    _report(TAGS[1], CYCLE_S + 4.0, stage1=Stage1Outcome.NODE_RESTARTED),
], ids=["over_limit", "protective_stop", "no_correction", "node_restarted"])
def test_outcomes_the_inputs_call_for_do_not_fail(make_launcher, report) -> None:
    launcher = make_launcher()
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: report, TAGS[2]: _moved(2)})
    assert launcher.finish(0, "", 5.0) == 0
    assert launcher.summary["late_bags"] == []
    assert summary_lines(launcher.summary)[-1] == "cell: OK"


def test_enforced_deadline_consequences_are_counted_not_failed(make_launcher) -> None:
    launcher = make_launcher(enforce_wall_deadlines=True)
    m = launcher.monitor
    _feed(m, {TAGS[0]: _moved(0, stage1=Stage1Outcome.DEADLINE_MISSED),
              TAGS[1]: _report(TAGS[1], CYCLE_S + 2.0, manual_cause=ManualCause.DEADLINE_MISSED),
              TAGS[2]: _moved(2)})
    m.take_verdict(_verdict(TAGS[0], 1, Method.ORDER1, 0.08, 0.05))
    m.take_verdict(_verdict(TAGS[1], 0, Method.SOLVE, 1.4, 1.25, verdict=Verdict.MANUAL_HANDLING,
                            trajectory_id=0))
    assert launcher.finish(0, "", 5.0) == 0
    dm = launcher.summary["deadline_misses"]
    assert dm["enforced"] and dm["manual_handling"] == 1 and dm["kept_stage0"] == 1
    assert dm["total"] == 2
    assert any(line.startswith("deadline consequences (enforced)")
               for line in summary_lines(launcher.summary))


def test_an_earlier_failure_stands() -> None:
    late = [{"tag": TAGS[0], "cause": "NO_REFERENCE"}]
    assert judge_run(1, "timed out after 60 s", late, "") == (1, "timed out after 60 s")
    assert judge_run(0, "", late, "node(s) died: planner") == (0, "")
    code, reason = judge_run(0, "", [{"tag": f"{k:010d}", "cause": "NO_REFERENCE"}
                                     for k in range(8)], "")
    assert code == 1 and reason.startswith("8 bag(s) late: ") and reason.endswith("+3 more")


def test_throughput_counts_the_moved_bags_over_the_cell_time_span(make_launcher) -> None:
    launcher = make_launcher()
    heavy = _report(TAGS[1], CYCLE_S + 2.0, manual_cause=ManualCause.OVER_LIMIT)
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: heavy, TAGS[2]: _moved(2)})
    launcher.finish(0, "", 5.0)
    s = launcher.summary
    span = 2 * CYCLE_S + 4.0        # first AT_PICKUP (0 s) to the last report
    assert s["cell_time_s"] == pytest.approx(span)
    assert s["bags_moved"] == 2 and s["manual_handling"] == 1
    assert s["bags_per_hour"] == pytest.approx(3600.0 * 2 / span)
    assert any(line.startswith("bags/h (moved bags") for line in summary_lines(s))


def test_deadline_misses_and_wall_latencies_per_method_come_from_verdicts(make_launcher
                                                                           ) -> None:
    launcher = make_launcher()
    m = launcher.monitor
    _feed(m, {TAGS[0]: _moved(0), TAGS[1]: _moved(1), TAGS[2]: _moved(2)})
    given = [
        _verdict(TAGS[0], 0, Method.ORDER1, 0.004, 1.25),
        _verdict(TAGS[0], 1, Method.ORDER1, 0.060, 0.05),            # missed
        _verdict(TAGS[1], 0, Method.SOLVE, 1.50, 1.25),              # missed
        _verdict(TAGS[1], 1, Method.FALLBACK_KEEP_PREVIOUS, 0.001, 0.05,
                 verdict=Verdict.NO_CORRECTION, cause=Cause.INPUT_REJECTED, trajectory_id=0),
        _verdict(TAGS[2], 0, Method.ORDER1, 0.003, 1.25),
    ]
    for v in given:
        assert m.take_verdict(v)
    assert not m.take_verdict(given[1])                              # a re-sent answer
    assert not m.take_verdict(_verdict("", 0, Method.SOLVE, 9.0, 1.25, verdict=Verdict.REFUSED))
    launcher.finish(0, "", 5.0)
    s = launcher.summary
    dm = s["deadline_misses"]
    assert dm["total"] == 2 and dm["by_method"] == {"ORDER1": 1, "SOLVE": 1}
    assert dm["by_stage"] == {"stage 0": 1, "stage 1": 1}
    assert {(d["tag"], d["stage"]) for d in dm["missed"]} == {(TAGS[0], 1), (TAGS[1], 0)}
    wall = s["planner_wall_latency_by_method_ms"]
    assert {k: v["n"] for k, v in wall.items()} == {"ORDER1": 3, "SOLVE": 1,
                                                    "FALLBACK_KEEP_PREVIOUS": 1}
    assert wall["SOLVE"]["max"] == pytest.approx(1500.0)
    assert s["planner_latency_by_method_ms"] == wall                 # the old name
    assert s["no_correction"] == 1 and s["exit_code"] == 0           # misses do not fail
    lines = summary_lines(s)
    assert any(line.startswith("deadline misses") and "2 (ORDER1 1, SOLVE 1)" in line
               for line in lines)
    assert any(line.startswith("planner wall latency SOLVE") for line in lines)
    by_tag = {b["tag"]: b for b in s["bags"]}
    assert [v["deadline_missed"] for v in by_tag[TAGS[0]]["verdicts"]] == [False, True]
    assert m.order == list(TAGS)                                     # verdicts make no bags


def test_summary_keeps_its_keys_and_is_json(make_launcher) -> None:
    launcher = make_launcher()
    _feed(launcher.monitor, {TAGS[0]: _moved(0), TAGS[1]: _moved(1), TAGS[2]: None})
    assert launcher.finish(0, "", 5.0) == 1
    s = launcher.summary
    old = {"scenario", "bags_requested", "bags_finished", "sim_time", "lockstep", "seed",
           "exit_code", "failure", "lost_bags", "nodes_died", "wall_time_s", "cell_time_s",
           "bags_per_hour", "mean_cycle_time_s", "mean_motion_time_s", "planner_methods",
           "late_corrections", "protective_stops", "manual_handling", "anomalies", "faults",
           "restarts", "no_correction", "stage1_applied", "duplicate_records", "rss_mb",
           "planner_latency_by_method_ms", "bags"}
    assert old | {"late_bags", "deadline_misses", "planner_wall_latency_by_method_ms"} <= set(s)
    assert s["lost_bags"] == [TAGS[2]] and s["failure"] == f"lost bag(s): {TAGS[2]}"
    json.dumps(_clean(s))


def test_live_line_names_the_cause_and_the_stage1_outcome() -> None:
    line = live_line(_report(TAGS[0], 2.0, manual_cause=ManualCause.NO_REFERENCE), 1, 3)
    assert "manual_cause NO_REFERENCE" in line and "stage1_outcome" not in line
    line = live_line(_report(TAGS[0], 4.0, stage1=Stage1Outcome.NO_CORRECTION), 1, 3)
    assert "stage1_outcome NO_CORRECTION" in line and "manual_cause" not in line
    assert "[" not in live_line(_report(TAGS[0], 4.0), 1, 3)        # moved, applied: no flags


def test_lockstep_is_the_default_of_sim_time_only() -> None:
    assert Options(scenario=5, bags=1, sim_time=True).lockstep is True
    assert Options(scenario=5, bags=1, sim_time=True, lockstep=False).lockstep is False
    assert Options(scenario=5, bags=1).lockstep is False
    assert Options(scenario=5, bags=1, lockstep=True).lockstep is False   # real time


def _params(args: list[str]) -> dict[str, str]:
    it = iter(args[1:])
    return dict(value.split(":=", 1) for flag, value in zip(it, it, strict=True))


def test_node_parameters_of_lockstep_deadlines_and_fault_barriers(make_launcher) -> None:
    launcher = make_launcher(faults="kill:2:planner,kill:3:estimator@pickup",
                             enforce_wall_deadlines=True)
    controller = _params(launcher._ros_args("controller"))
    assert controller["lockstep"] == "true" and controller["enforce_wall_deadlines"] == "true"
    assert controller["fault_barriers"] == "2:aostp_planner@picked,3:aostp_estimator@pickup"
    assert _params(launcher._ros_args("planner"))["lockstep"] == "true"
    free = make_launcher(lockstep=False)
    assert _params(free._ros_args("controller"))["lockstep"] == "false"
    assert "fault_barriers" not in _params(free._ros_args("controller"))
    real = make_launcher(sim_time=False)
    assert _params(real._ros_args("planner"))["lockstep"] == "false"
    assert fault_barriers(parse_faults("kill:4:vision@pickup")[1]) == "4:aostp_vision@pickup"


def test_cli_lockstep_flags() -> None:
    parser = argparse.ArgumentParser()
    cli_cell.register(parser.add_subparsers())
    base = ["cell", "--scenario", "5", "--bags", "2", "--sim-time"]
    assert parser.parse_args(base).lockstep is None                       # default: on
    assert parser.parse_args([*base, "--lockstep"]).lockstep is True      # compatible alias
    assert parser.parse_args([*base, "--no-lockstep"]).lockstep is False
    args = parser.parse_args([*base, "--enforce-wall-deadlines"])
    assert args.enforce_wall_deadlines is True
    assert parser.parse_args(base).enforce_wall_deadlines is False


def test_planner_ready_from_its_node_ready() -> None:
    from aostp_msgs.msg import NodeReady

    m = Monitor()
    m.take_ready(NodeReady(node_name=NODE_NAMES["estimator"], state=NodeReady.READY), PLANNER)
    m.take_ready(NodeReady(node_name=PLANNER, state=NodeReady.STARTING), PLANNER)
    assert not m.planner_ready
    m.take_ready(NodeReady(node_name=PLANNER, state=NodeReady.READY), PLANNER)
    assert m.planner_ready


def test_bsms_planned_is_the_typed_status_field() -> None:
    from aostp_msgs.msg import PlannerStatus

    m = Monitor()
    m.take_status(PlannerStatus(mode="database", bsms_planned=3,
                                message="bsms planned 99"))   # prose is never read
    m.take_status(PlannerStatus(mode="database", bsms_planned=2))
    assert m.bsms_planned == 3 and m.planner_ready


def test_the_launchers_message_constants_equal_the_messages() -> None:
    from aostp_msgs.msg import SplineTrajectory
    from aostp_tools import cell_monitor as launcher

    assert (launcher.AT_PICKUP, launcher.PICKED, launcher.MANUAL_HANDLING) == (
        BagEvent.AT_PICKUP, BagEvent.PICKED, BagEvent.MANUAL_HANDLING)
    assert (launcher.STAGE_0, launcher.STAGE_1) == (SplineTrajectory.STAGE_0,
                                                    SplineTrajectory.STAGE_1)
    assert hasattr(CycleReport, launcher.STAGE1_PREFIX + Stage1Outcome.LATE.name)


def test_a_wait_for_a_missing_input_is_not_planning_latency(make_launcher) -> None:
    """A NO_CORRECTION for an estimate that never came (lockstep input timeout, 10 s) is a
    fault's outcome: not in the latency table, not a deadline miss; still the bag's verdict."""
    launcher = make_launcher()
    m = launcher.monitor
    assert m.take_verdict(_verdict(TAGS[0], 1, Method.FALLBACK_REFERENCE, 10.0, 0.05,
                                   verdict=Verdict.NO_CORRECTION, cause=Cause.INPUT_MISSING,
                                   trajectory_id=0))
    assert m.take_verdict(_verdict(TAGS[1], 1, Method.ORDER1, 0.004, 0.05))
    assert m.latencies == {"ORDER1": [4.0]}
    assert not m.deadline_misses and TAGS[0] in m.no_correction


def test_cell_time_span_starts_at_the_first_cycle_even_if_its_pickup_was_not_heard() -> None:
    """The first AT_PICKUP (volatile) can reach a monitor that joined late: the span then
    starts where the first report's cycle began (its stamp minus its cycle time)."""
    from builtin_interfaces.msg import Time

    m = Monitor()
    first = CycleReport(tag_number="0000000001", cycle_time_s=4.0)
    first.header.stamp = Time(sec=104, nanosec=0)
    m.take_report(first)
    m.take_event(BagEvent(tag_number="0000000002", event=BagEvent.AT_PICKUP,
                          stamp=Time(sec=104, nanosec=0)))
    second = CycleReport(tag_number="0000000002", cycle_time_s=4.0)
    second.header.stamp = Time(sec=108, nanosec=0)
    m.take_report(second)
    assert m.first_pickup_s == 100.0 and m.last_end_s == 108.0
