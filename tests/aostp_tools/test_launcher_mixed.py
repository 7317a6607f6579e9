"""The launcher in the mixed flight (scenario 8): BSMs awaited before the first bag, nodes the
controller waits for, ``--scenario mixed``, the summary's table per information case (typed
CycleReport fields, no processes or DDS)."""

from __future__ import annotations

import argparse
import shutil

import pytest

from aostp_common.verdicts import MassInformation, Method, Stage1Outcome, TargetInformation
from aostp_msgs.msg import BagEvent, BaggageSourceMessage, CycleReport
from aostp_tools import cli_cell
from aostp_tools.cell_monitor import information_cases, summary_lines
from aostp_tools.launcher import (
    CellLauncher,
    Options,
    awaited_bsms,
    controller_waits_for,
)
from baggage_cell_sim.flights import default_checkin_config
from baggage_cell_sim.mixed_flight import WeightCase, mixed_flight


def _time(t: float):
    from builtin_interfaces.msg import Time

    return Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


@pytest.mark.parametrize("seed", [None, 1, 6])
def test_awaited_bsms_are_the_ones_published_at_the_start(seed) -> None:
    cases = mixed_flight(0 if seed is None else seed, 12, default_checkin_config().mixed_flight)
    at_start = sum(c.weight is not WeightCase.LATE for c in cases)
    assert awaited_bsms(8, 12, seed) == at_start
    assert awaited_bsms(1, 12, seed) == awaited_bsms(4, 12, seed) == 12
    if seed == 1:
        assert at_start < 12                      # seed 1 has LATE bags: not the flight size


def test_controller_waits_for_checkin_in_the_mixed_flight_only() -> None:
    roles = ["planner", "estimator", "vision", "checkin", "controller"]
    assert controller_waits_for(8, roles) == ["aostp_planner", "aostp_estimator",
                                              "aostp_vision", "aostp_checkin"]
    assert "aostp_checkin" not in controller_waits_for(5, roles)


def test_cli_scenario_names() -> None:
    parser = argparse.ArgumentParser()
    cli_cell.register(parser.add_subparsers())
    for text in ("mixed", "MIXED", "8"):
        assert parser.parse_args(["cell", "--scenario", text, "--bags", "2"]).scenario == 8
    assert parser.parse_args(["cell", "--scenario", "3", "--bags", "2"]).scenario == 3
    for bad in ("9", "0", "mix"):
        with pytest.raises(SystemExit):
            parser.parse_args(["cell", "--scenario", bad, "--bags", "2"])


def _report(tag: str, end_s: float, s0: MassInformation, final: MassInformation,
            target: TargetInformation, latency_s: float, method: int,
            stage1: Stage1Outcome, motion_s: float, effort: float) -> CycleReport:
    r = CycleReport(tag_number=tag, scenario=8, true_mass_kg=8.0, known_mass_mean_kg=8.0,
                    known_mass_stddev_kg=0.05, method=method, knowledge="per bag",
                    mass_information=final, target_information=target,
                    stage0_mass_information=s0, stage0_latency_s=latency_s,
                    motion_time_s=motion_s, cycle_time_s=4.0, control_effort_total=effort,
                    stage1_outcome=stage1)
    r.header.stamp = _time(end_s)
    return r


def test_summary_table_per_information_case() -> None:
    M, T = MassInformation, TargetInformation
    reports = [
        _report("0220000001", 4.0, M.BSM_EARLY, M.BSM_EARLY, T.NOMINAL, 0.002, Method.ORDER0,
                Stage1Outcome.NO_CORRECTION, 1.0, 0.01),
        _report("0220000002", 14.0, M.PRIOR, M.ESTIMATE, T.VISION_MID_MOTION, 0.010,
                Method.ORDER1, Stage1Outcome.APPLIED, 1.2, 0.02),
        _report("0220000003", 24.0, M.BSM_EARLY, M.BSM_EARLY, T.NOMINAL, 0.004, Method.ORDER0,
                Stage1Outcome.NO_CORRECTION, 2.0, 0.03),
    ]
    launcher = CellLauncher(Options(scenario=8, bags=3, sim_time=True, quiet=True))
    try:
        m = launcher.monitor
        for k, r in enumerate(reports):
            m.take_bsm(BaggageSourceMessage(tag_number=r.tag_number))
            m.take_event(BagEvent(tag_number=r.tag_number, event=BagEvent.AT_PICKUP,
                                  stamp=_time(10.0 * k)))
            m.take_report(r)
        assert launcher.finish(0, "", 5.0) == 0
        s = launcher.summary
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    bag = s["bags"][1]
    assert (bag["stage0_mass_information"], bag["mass_information"],
            bag["target_information"]) == ("PRIOR", "ESTIMATE", "VISION_MID_MOTION")
    assert bag["stage0_latency_ms"] == pytest.approx(10.0)
    cases = s["information_cases"]
    assert [(c["stage0_mass_information"], c["target_information"], c["bags"])
            for c in cases] == [("BSM_EARLY", "NOMINAL", 2), ("PRIOR", "VISION_MID_MOTION", 1)]
    early = cases[0]
    assert early["methods"] == {"ORDER0": 2}
    assert early["mean_motion_time_s"] == pytest.approx(1.5)
    assert early["mean_control_effort_V2s"] == pytest.approx(0.02)
    assert early["stage0_latency_p50_ms"] == pytest.approx(3.0)
    assert early["stage0_latency_max_ms"] == pytest.approx(4.0)
    assert early["stage1_outcomes"] == {"NO_CORRECTION": 2}
    lines = summary_lines(s)
    assert lines[-1] == "cell: OK"
    start = lines.index("per information case:")
    assert "stage-0 mass x target" in lines[start + 1]
    row = lines[start + 2].split()
    assert row[:6] == ["BSM_EARLY", "x", "NOMINAL", "2", "2", "ORDER0"]
    assert "3.00 / 4.00" in lines[start + 2]
    # no table in a scenario with one information case
    five = dict(s, scenario=5)
    assert "per information case:" not in summary_lines(five)
    assert information_cases([]) == []


def _params(args: list[str]) -> dict[str, str]:
    it = iter(args[1:])
    return dict(value.split(":=", 1) for flag, value in zip(it, it, strict=True))


def test_mixed_shares_option() -> None:
    from aostp_tools.errors import LaunchError

    only_late = "0,1,0/1,0,0"
    assert awaited_bsms(8, 12, 1, only_late) == 0
    assert awaited_bsms(8, 12, 1, "1,0,0/1,0,0") == 12
    launcher = CellLauncher(Options(scenario=8, bags=2, sim_time=True, quiet=True,
                                    mixed_shares=only_late))
    try:
        assert _params(launcher._ros_args("checkin"))["mixed_shares"] == only_late
        assert _params(launcher._ros_args("vision"))["mixed_shares"] == only_late
        assert "mixed_shares" not in _params(launcher._ros_args("planner"))
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    with pytest.raises(LaunchError, match="no mixed flight"):
        CellLauncher(Options(scenario=5, bags=2, mixed_shares=only_late))
    with pytest.raises(LaunchError, match="--mixed-shares.*sum to 1"):
        CellLauncher(Options(scenario=8, bags=2, mixed_shares="1,1,0/1,0,0"))
    parser = argparse.ArgumentParser()
    cli_cell.register(parser.add_subparsers())
    args = parser.parse_args(["cell", "--scenario", "mixed", "--bags", "2",
                              "--mixed-shares", only_late])
    assert args.mixed_shares == only_late


def test_a_kill_fault_fires_once_although_the_pickup_is_re_sent() -> None:
    """The controller re-sends a waiting bag's AT_PICKUP (and again to the killed node's new
    instance once it is READY): kill:2:vision@pickup must SIGKILL once, not at every re-send."""
    launcher = CellLauncher(Options(scenario=8, bags=3, sim_time=True, quiet=True,
                                    faults="kill:2:vision@pickup,kill:3:planner"))
    killed: list[tuple[str, str, str]] = []
    launcher._kill = lambda role, tag, event: killed.append((role, tag, event))
    try:
        m = launcher.monitor
        tags = ("0220000001", "0220000002", "0220000003")

        def event(tag: str, code: int) -> None:
            msg = BagEvent(tag_number=tag, event=code, stamp=_time(1.0))
            m.take_event(msg)
            launcher._fire_kills(msg)

        event(tags[0], BagEvent.AT_PICKUP)
        event(tags[0], BagEvent.PICKED)
        for _ in range(3):                                 # the first and two re-sends
            event(tags[1], BagEvent.AT_PICKUP)
        event(tags[1], BagEvent.PICKED)
        event(tags[2], BagEvent.AT_PICKUP)
        event(tags[2], BagEvent.PICKED)
        event(tags[2], BagEvent.PICKED)
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    assert killed == [("vision", tags[1], "AT_PICKUP"), ("planner", tags[2], "PICKED")]
