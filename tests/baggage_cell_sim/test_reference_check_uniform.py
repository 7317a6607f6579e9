"""The controller's re-check honours SplineTrajectory.distribution: a reference planned for a
uniform mass is checked on the uniform's chance interval, not on a normal one of the same mean
and standard deviation (whose 3-sigma interval is wider than the uniform's sqrt(3)-sigma one).
Torque limits at 30 % of the nominal ones, so that a torque row binds."""

from __future__ import annotations

import numpy as np
import pytest

from aostp_msgs.msg import MassDistribution
from aostp_planner import conversions as conv
from aostp_planner.config import default_config
from aostp_planner.mass_model import uniform_mass
from aostp_planner.outcomes import PlanOutcome
from aostp_planner.solve import AostpSolver
from baggage_cell_sim.reference_check import ReferenceRejected, check_reference


def test_uniform_reference_checked_on_the_uniform_interval() -> None:
    base = default_config()
    config = base.with_limits(tau_max=tuple(0.3 * t for t in base.limits.tau_max))
    solver = AostpSolver(config)
    mass = uniform_mass(6.5, 7.5, config.problem.alpha_tau)
    sol = solver.solve(solver.stage0_input(mass))
    assert sol.verified
    out = PlanOutcome.answer("0123456789", 0, "SOLVE", sol, mean=mass.mean, sigma=mass.sigma,
                             knowledge="test", source="bsm", theta_f=None, solved=True)
    msg = conv.outcome_to_msg(out, 0.0, 2, 1)
    start = np.asarray(config.problem.nominal.theta_0)
    checked = check_reference(msg, config=config, tag_number="0123456789", stage=0,
                              theta_start=start)
    assert checked.max_violation <= 1e-6
    msg.distribution = MassDistribution.NORMAL     # the same mean/stddev read as normal
    with pytest.raises(ReferenceRejected, match="re-check failed"):
        check_reference(msg, config=config, tag_number="0123456789", stage=0,
                        theta_start=start)
