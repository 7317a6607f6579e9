"""The controller's stage-1 continuity check with the arm's state at the switch (8.64)-(8.66):
a stage 1 planned from the measured arm state starts where the arm is, not where the active
stage 0 is; it passes when the arm's state at t_1 is given, and is rejected otherwise. The
arm's state at t_1 is predicted from its state shortly before along the stage-0 reference
(:func:`arm_state_at`). Pure Python, the real solver's stage 0 (cell_probes)."""

from __future__ import annotations

import numpy as np
import pytest
from cell_probes import reference_msg, solved_stage0, to_time

from aostp_planner.config import default_config
from baggage_cell_sim.reference_check import ReferenceRejected, arm_state_at, check_reference

TAG = "0220000042"
T0 = 101.25
CONFIG = default_config()


def test_arm_state_at_carries_the_tracking_error_forward() -> None:
    stage0 = solved_stage0().trajectory
    t, t_1 = stage0.t_start + 0.184, stage0.t_start + 0.2
    th, qd, _ = stage0.kinematic_state(np.array([t, t_1]))
    err, err_rate = np.array([0.03, -0.01, 0.0]), np.array([0.2, 0.0, -0.1])
    q1, qd1 = arm_state_at(stage0, t, th[:, 0] + err, qd[:, 0] + err_rate, t_1)
    assert q1 == pytest.approx(th[:, 1] + err + err_rate * 0.016)
    assert qd1 == pytest.approx(qd[:, 1] + err_rate)


def test_stage1_from_the_arm_state_passes_only_with_the_arm_state() -> None:
    """The stage-0 spline itself restarted at t_1 from rest at theta_0 plays a stage 1 whose
    start (theta_0, at rest) is where the 'arm' is, 0.0x rad away from the active stage 0."""
    stage0 = solved_stage0().trajectory
    th, qd, _ = stage0.kinematic_state(stage0.t_start + 0.2)
    msg = reference_msg(solved_stage0(), TAG, T0, stage=1, start_time=to_time(T0 + 0.2))
    theta_arm = np.asarray(CONFIG.problem.nominal.theta_0, dtype=float)
    kw = {"config": CONFIG, "tag_number": TAG, "stage": 1, "theta_start": th[:, 0],
          "thetadot_start": qd[:, 0], "start_time_s": T0 + 0.2}
    with pytest.raises(ReferenceRejected, match="active reference"):
        check_reference(msg, **kw)
    checked = check_reference(msg, arm_theta=theta_arm, arm_thetadot=np.zeros(3), **kw)
    assert checked.stage == 1
    # the arm somewhere else again: rejected, both reasons named
    with pytest.raises(ReferenceRejected, match="active reference.*arm at the switch"):
        check_reference(msg, arm_theta=theta_arm + 0.05, arm_thetadot=np.zeros(3), **kw)
    with pytest.raises(ReferenceRejected, match="velocity .* off the arm at the switch"):
        check_reference(msg, arm_theta=theta_arm, arm_thetadot=np.full(3, 0.2), **kw)
