"""aostp bench, service section: the node's work step by step and the round-trip split.

No timing is asserted: the steps run the node's own functions on real requests (scenario 2
with database 2, scenario 5 with database 5), answer them as the node does, and the split
of a median round trip into node work and the rest is plain arithmetic on the JSON.
"""

from __future__ import annotations

import dataclasses
import json

import pytest

from aostp_bench import suite
from aostp_bench.stats import summarize


@pytest.fixture(scope="module")
def steps() -> dict:
    from aostp_planner.solve import AostpSolver

    settings = dataclasses.replace(suite.Settings.make(True), service_calls=6)
    return suite._callback_steps({"solver": AostpSolver()}, settings)


def test_callback_steps_answer_like_the_node(steps) -> None:
    lookup, refused = steps["lookup"], steps["refused"]
    assert sum(lookup["methods"].values()) == 6
    assert "refused" not in lookup["methods"]          # DB 2 answers every known mass
    assert refused["methods"] == {"refused": 6}        # scenario 0: refused after validation
    for part in ("request", "answer", "fill", "serialise", "callback"):
        assert refused[part]["runs"] == 6
        assert lookup[part]["runs"] == 6 - lookup["methods"].get("SOLVE", 0)
    # the callback is the sum of its steps, run by run (medians need not add up)
    assert lookup["callback"]["max"] >= lookup["answer"]["max"]
    s1 = steps["stage1"]
    assert s1["plan_stage1"]["runs"] >= 1 and "none" not in s1["methods"]
    assert s1["joint_trajectory"]["runs"] == s1["plan_stage1"]["runs"]


def test_breakdown_and_table_rows(steps) -> None:
    def figure(seconds: float) -> dict:
        return {"calls": 4, "successes": 4, "verified": 4, "methods": {"ORDER1": 4},
                "refusals": {}, "round_trip": summarize([seconds] * 4)}

    fake_steps = json.loads(json.dumps(steps))
    fake_steps["lookup"]["callback"] = summarize([0.0007] * 4)
    fake_steps["lookup"]["serialise"] = summarize([0.0001] * 4)
    service = {"lookup": figure(0.0020), "transport": figure(0.0009),
               "callback_steps": fake_steps}
    service["breakdown"] = suite._breakdown(service)
    b = service["breakdown"]["lookup"]
    assert b["executor_and_dds_median_s"] == pytest.approx(0.0013)
    assert b["callback_median_s"] == pytest.approx(0.0007)
    assert "transport" in service["breakdown"]
    table = suite.format_tables({"machine": suite.machine_info(suite.Settings.make(True)),
                                 "service": json.loads(json.dumps(service))})
    assert "service node work, DB 2 lookup, p50/p99 [ms]" in table
    assert "0.700 / 0.700" in table
    assert "median round trip 2.00 ms = node work 0.70 ms (serialisation 0.10)" in table
    assert "executors, DDS and client 1.30 ms" in table
    assert "service node work, stage 1 (sc. 5)" in table
    # a section without the steps still formats (the former JSON)
    assert suite._breakdown({"lookup": figure(0.002)}) == {}
