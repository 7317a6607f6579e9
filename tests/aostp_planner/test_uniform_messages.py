"""The UNIFORM constant of MassDistribution carried through the planner's message conversions
(SplineTrajectory.distribution, PlanTrajectory.distribution, /cell/flight_stats)."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from aostp_msgs.msg import MassDistribution
from aostp_planner import conversions as conv
from aostp_planner.mass_model import DISTRIBUTION_CODES, distribution_name, uniform_mass
from aostp_planner.outcomes import PlanOutcome


def test_distribution_codes_are_the_message_constants() -> None:
    assert DISTRIBUTION_CODES == {"normal": MassDistribution.NORMAL,
                                  "uniform": MassDistribution.UNIFORM}
    assert distribution_name(MassDistribution.UNIFORM) == "uniform"
    assert distribution_name(7) == "unknown (7)"      # never silently "normal"


def test_reference_message_says_uniform(solver) -> None:
    mass = uniform_mass(6.5, 7.5, solver.config.problem.alpha_tau)
    sol = solver.solve(solver.stage0_input(mass))
    assert sol.verified
    out = PlanOutcome.answer("0123456789", 0, "SOLVE", sol, mean=mass.mean, sigma=mass.sigma,
                             knowledge="test", source="bsm", theta_f=None, solved=True)
    msg = conv.outcome_to_msg(out, 0.0, 2, 1)
    assert msg.distribution == MassDistribution.UNIFORM
    assert (msg.mass_mean_kg, msg.mass_stddev_kg) == pytest.approx((mass.mean, mass.sigma))


def test_plan_request_conversion_keeps_the_distribution() -> None:
    request = SimpleNamespace(
        scenario=2, stage=0, mass_mean_kg=7.0, mass_stddev_kg=0.3,
        distribution=MassDistribution.UNIFORM, target_joint_angles=[], start_time_s=0.0,
        start_state_theta=[], start_state_thetadot=[], start_path_parameter=0.0,
        start_beta=0.0)
    assert conv.plan_request(request).distribution == MassDistribution.UNIFORM
