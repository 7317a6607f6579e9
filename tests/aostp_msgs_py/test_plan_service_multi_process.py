"""PlanTrajectory across processes: server in a helper process, client here."""

from __future__ import annotations

from pathlib import Path

import pytest
from ros_fixtures import finish_helper, spin_until, start_helper

from aostp_msgs.msg import MassDistribution, SplineTrajectory
from aostp_msgs.srv import PlanTrajectory

HELPER = Path(__file__).parent / "helpers" / "plan_server.py"
SERVICE = "/test/planner/plan"


def _request(stage: int) -> PlanTrajectory.Request:
    req = PlanTrajectory.Request()
    req.scenario = 5
    req.stage = stage
    req.mass_mean_kg = 7.5 + stage
    req.mass_stddev_kg = 2.5 / (1 + stage)
    req.distribution = MassDistribution.UNIFORM if stage else MassDistribution.NORMAL
    req.target_joint_angles = [0.1, -0.2, 0.3 + stage]
    req.start_time_s = 0.75 * stage
    if stage:
        req.start_state_theta = [0.05, -0.1, 0.2]
        req.start_state_thetadot = [0.5, -0.4, 0.3]
    req.start_path_parameter = 0.4 * stage
    req.start_beta = 2.0 + stage
    return req


@pytest.fixture
def plan_server():
    """The helper server process; after the test it must exit 0 on SIGINT."""
    proc = start_helper(HELPER, SERVICE)
    try:
        first_line = proc.stdout.readline().strip()  # "ready", or "" if it died
        if first_line == "ready":
            yield proc
    finally:
        rc, _, err = finish_helper(proc)
    assert first_line == "ready", f"server did not start (rc {rc}): {err[-2000:]}"
    assert rc == 0, f"server exit code {rc}: {err[-2000:]}"


def test_plan_trajectory_across_processes(plan_server, make_node, ros_executor) -> None:
    client = make_node("plan_client").create_client(PlanTrajectory, SERVICE)
    assert spin_until(ros_executor, client.service_is_ready, 25.0), "service never appeared"
    for stage in (SplineTrajectory.STAGE_0, SplineTrajectory.STAGE_1):
        req = _request(stage)
        future = client.call_async(req)
        assert spin_until(ros_executor, future.done, 10.0), f"no answer for stage {stage}"
        res = future.result()
        t = res.trajectory
        assert res.success and res.message == f"echo of stage {stage}"
        assert (t.stage, t.scenario, t.trajectory_id) == (stage, 5, 1000 + stage)
        assert t.tag_number == f"tag-5-{stage}"
        assert t.start_time.sec + t.start_time.nanosec * 1e-9 == pytest.approx(req.start_time_s)
        assert t.start_path_parameter == req.start_path_parameter
        assert t.duration_s == pytest.approx(1.5 - req.start_time_s)
        assert list(t.beta_coefficients) == [req.start_beta] * 6
        for joint, coefficients in enumerate(
            (t.theta1_coefficients, t.theta2_coefficients, t.theta3_coefficients)
        ):
            assert list(coefficients) == [req.target_joint_angles[joint]] * 6
        assert len(t.knots) == 11 and t.spline_order == 5
        assert (t.mass_mean_kg, t.mass_stddev_kg, t.distribution) == (
            req.mass_mean_kg, req.mass_stddev_kg, req.distribution)
        expected_method = SplineTrajectory.SOLVE if stage == 0 else SplineTrajectory.ORDER1
        assert t.method == expected_method and t.verified
        assert t.check_points == 100 + len(req.start_state_theta)
