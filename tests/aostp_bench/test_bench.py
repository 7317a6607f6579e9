"""aostp bench: the peer adapter, peer figures, and the JSON shape of a minimal run (< 60 s)."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from aostp_bench import peers as P
from aostp_bench import suite
from aostp_bench.stats import summarize
from aostp_planner.config import default_config

TOP_KEYS = {"machine", "solve", "principle1", "lookup", "service", "db_build", "cell", "peers",
            "equal_guarantee"}


@pytest.fixture(scope="module")
def config():
    return default_config()


@pytest.fixture(scope="module")
def ruckig_ref(config):
    return P.ruckig_reference("ruckig", config, (6.0, 4.0, 15.0), (60.0, 30.0, 120.0))


@pytest.fixture(scope="module")
def toppra_ref(config):
    return P.toppra_reference("toppra", P.straight_path(config), config, gridpoints=200)


@pytest.mark.parametrize("which", ["ruckig_ref", "toppra_ref"])
def test_adapter_sampling_matches_finite_differences(which, request, config):
    ref = request.getfixturevalue(which)
    t = np.linspace(ref.t_start, ref.t_end, 4001)
    q, qd, qdd = ref.kinematic_state(t)
    assert q.shape == qd.shape == qdd.shape == (3, t.size)
    nominal = config.problem.nominal
    np.testing.assert_allclose(q[:, 0], nominal.theta_0, atol=1e-6)
    np.testing.assert_allclose(q[:, -1], nominal.theta_f, atol=1e-6)
    np.testing.assert_allclose(qd[:, [0, -1]], 0.0, atol=1e-6)
    dq = np.gradient(q, t, axis=1)
    scale = np.max(np.abs(qd))
    assert np.max(np.abs(dq - qd)[:, 2:-2]) < 2e-3 * scale
    # accelerations jump (TOPP-RA: piecewise constant): compare integrals, not points
    vel_from_acc = qd[:, :1] + np.concatenate(
        [np.zeros((3, 1)), np.cumsum(0.5 * (qdd[:, 1:] + qdd[:, :-1]) * np.diff(t), axis=1)],
        axis=1)
    assert np.max(np.abs(vel_from_acc - qd)) < 5e-3 * scale
    # clamped outside [t_start, t_end]
    before, _, _ = ref.kinematic_state(ref.t_start - 1.0)
    np.testing.assert_allclose(before[:, 0], q[:, 0])


def test_peer_figures_respect_the_limits(config, ruckig_ref, toppra_ref):
    rk = P.plan_figures(ruckig_ref, config)
    tp = P.plan_figures(toppra_ref, config)
    assert rk["peak_velocity_ratio"] <= 1.0 + 1e-6
    assert tp["peak_velocity_ratio"] <= 1.0 + 1e-3
    assert tp["peak_torque_ratio"] <= 1.0 + 1e-2  # between TOPP-RA grid points
    assert tp["t_motion_s"] < rk["t_motion_s"]  # time-optimal with torque limits
    assert rk["energy"] > 0.0 and tp["energy"] > 0.0


def test_summary_statistics():
    s = summarize([3.0, 1.0, 2.0])
    assert s["median"] == 2.0 and s["runs"] == 3 and s["min"] == 1.0 and s["max"] == 3.0
    assert summarize([])["runs"] == 0


def test_minimal_run_json_shape(config, ruckig_ref):
    settings = dataclasses.replace(suite.Settings.make(True, ("lookup",)), lookups=3)
    result = suite.run(settings, log=lambda m: None)
    assert set(result) == TOP_KEYS
    assert result["machine"]["cpus"] >= 1
    assert result["solve"] == {"skipped": True} and result["service"] == {"skipped": True}
    for value in result["lookup"].values():
        assert "available" in value
        if value["available"]:
            assert value["with_verification"]["runs"] == 3
            assert value["without_verification"]["median"] > 0
    row = P.peer_row("Ruckig", ruckig_ref, config, (7.5,), aostp_time=1.34)
    result["peers"] = [row]
    text = json.dumps(result, default=str)
    back = json.loads(text)
    peer = back["peers"][0]
    for key in ("name", "t_motion_s", "energy", "peak_torque_ratio", "torque_violations",
                "control_effort", "aostp_over_peer"):
        assert key in peer
    assert peer["torque_violations"] in (0, 1)
    assert peer["aostp_over_peer"] == pytest.approx(1.34 / peer["t_motion_s"])
    table = suite.format_tables(back)
    assert "Ruckig" in table and "lookup" in table


def test_service_settings() -> None:
    quick, full = suite.Settings.make(True), suite.Settings.make(False)
    assert (quick.service_calls, quick.estimate_bags) == (500, 15)
    assert (full.service_calls, full.estimate_bags) == (2000, 50)


def _figure(calls: int, methods: dict, seconds: float) -> dict:
    return {"calls": calls, "successes": sum(methods.values()), "verified": sum(methods.values()),
            "methods": methods, "refusals": {}, "round_trip": summarize([seconds] * calls),
            "p50_s": seconds, "p99_s": seconds}


def test_service_table_rows() -> None:
    """The service section's JSON shape (as bench_service returns it) and its table rows."""
    service = {
        "scenario": 2, "domain": 173, "service_ready_after_s": 9.0, "note": "which is which",
        "lookup": {**_figure(4, {"ORDER1": 3, "NEIGHBOUR": 1}, 0.0105),
                   "mass_range_kg": [0.15, 15.0]},
        "transport": {**_figure(4, {}, 0.0012), "refused_as_intended": 4},
        "solve": _figure(2, {"SOLVE": 2}, 1.5),
        "estimate_to_reference": {
            "scenario": 5, "bags": 3, "arrived": 2, "missing": 1,
            "failures": {"no stage-1 reference within 5 s": 1}, "methods": {"ORDER1": 2},
            "verified": 2, "starts_at_t0_plus_t1": 2, "latency": summarize([0.018, 0.02]),
            "p50_s": 0.019, "p99_s": 0.02, "note": "wall time"},
    }
    result = {"machine": suite.machine_info(suite.Settings.make(True)), "service": service}
    table = suite.format_tables(json.loads(json.dumps(result)))
    assert "service by lookup (DB 2) p50/p99 [ms]" in table and "10.50 / 10.50" in table
    assert "NEIGHBOUR 1, ORDER1 3" in table and "refused, transport only" in table
    assert "online solve (sigma > 0)" in table and "1500 / 1500" in table
    assert "estimate -> stage-1 ref." in table and "2/3 arrived" in table
    assert "missing: no stage-1 reference within 5 s 1" in table
    broken = {"machine": result["machine"], "service": {"error": "RuntimeError: no planner",
                                                        "estimate_to_reference": {
                                                            "error": "RuntimeError: gone"}}}
    table = suite.format_tables(broken)
    assert "RuntimeError: no planner" in table and "RuntimeError: gone" in table
