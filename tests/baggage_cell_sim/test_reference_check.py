"""The controller's invariant checker (reference_check) fed doctored references
(docs/reliability.md).

Every doctored SplineTrajectory must be rejected with a one-line reason that names what is
wrong; the genuine one (the real solver's verified theta_0R) passes. Pure Python: the message
is the aostp_msgs type filled by :func:`cell_probes.reference_msg`.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from cell_probes import reference_msg, solved_stage0, to_time

from aostp_planner.config import default_config
from baggage_cell_sim.reference_check import ReferenceRejected, check_reference

TAG = "0220000042"
T0 = 101.25
CONFIG = default_config()
THETA_0 = np.asarray(CONFIG.problem.nominal.theta_0, dtype=float)


def _check(msg, **kw):
    args = {"config": CONFIG, "tag_number": TAG, "stage": 0, "theta_start": THETA_0}
    args.update(kw)
    return check_reference(msg, **args)


def _msg(**override):
    return reference_msg(solved_stage0(), TAG, T0, **override)


def test_genuine_reference_passes():
    checked = _check(_msg(), not_before_s=T0 - 1.0)
    assert checked.stage == 0 and checked.start_time_s == pytest.approx(T0)
    assert checked.max_violation <= 1e-6


def _scaled(name: str, factor: float):
    return [factor * v for v in getattr(_msg(), name)]


def _nan_at(name: str, index: int):
    values = list(getattr(_msg(), name))
    values[index] = math.nan
    return values


DOCTORED = {
    # the planner's own figures
    "not verified": ({"verified": False}, "verified = false"),
    "figures missing": ({"check_points": 0, "max_violation": 0.0}, "figures missing"),
    "max_violation above the limit": ({"max_violation": 1e-3}, "max_violation"),
    "max_violation NaN": ({"max_violation": math.nan}, "max_violation"),
    "peak torque ratio above 1": ({"peak_torque_ratio": 1.2}, "peak_torque_ratio"),
    "peak torque ratio NaN": ({"peak_torque_ratio": math.nan}, "peak_torque_ratio"),
    # identity
    "another tag": ({"tag_number": "0220000043"}, "not the bag in hand"),
    "stage 1 where stage 0 is due": ({"stage": 1}, "stage 1 where stage 0"),
    # shape
    "wrong spline order": ({"spline_order": 4}, "spline_order"),
    "wrong knots": ({"knots": [0.0] * 3 + list(np.linspace(0, 1, 9)) + [1.0] * 3}, "knots"),
    "short coefficient array": ({"theta2_coefficients": [0.0, 1.0]}, "theta2_coefficients"),
    "NaN coefficient": ({"theta1_coefficients": "nan"}, "not finite"),
    "inf beta coefficient": ({"beta_coefficients": "inf"}, "not finite"),
    "start path parameter at stage 0": ({"start_path_parameter": 0.3}, "start_path_parameter"),
    "planned mass NaN": ({"mass_mean_kg": math.nan}, "planned mass"),
    "negative planned stddev": ({"mass_stddev_kg": -1.0}, "planned mass"),
    "unknown distribution": ({"distribution": 7}, "distribution"),
    # the controller's own re-check against the limits (figures on the message lie)
    "velocity/torque limit broken (beta x 4)": ({"beta_coefficients": "x4"}, "re-check failed"),
    "claims robustness up to 112 kg": ({"mass_stddev_kg": 35.0}, "re-check failed"),
}


@pytest.mark.parametrize("case", sorted(DOCTORED))
def test_doctored_reference_is_rejected_with_a_reason(case):
    override, reason = DOCTORED[case]
    override = dict(override)
    for name, value in list(override.items()):
        if value == "nan":
            override[name] = _nan_at(name, 3)
        elif value == "inf":
            override[name] = [math.inf] + list(getattr(_msg(), name))[1:]
        elif value == "x4":
            override[name] = _scaled(name, 4.0)
    with pytest.raises(ReferenceRejected, match=reason) as err:
        _check(_msg(**override))
    assert "\n" not in str(err.value) and str(err.value)


def test_start_time_in_the_past_or_not_the_expected_one():
    with pytest.raises(ReferenceRejected, match="in the past"):
        _check(_msg(), not_before_s=T0 + 0.5)
    with pytest.raises(ReferenceRejected, match="not the expected"):
        _check(_msg(), start_time_s=T0 + 0.2)
    msg = _msg()
    fake = type("Msg", (), {k: getattr(msg, k) for k in msg.get_fields_and_field_types()})()
    fake.start_time = type("Stamp", (), {"sec": math.inf, "nanosec": 0})()
    with pytest.raises(ReferenceRejected, match="not finite"):
        _check(fake)


def test_stage0_must_start_where_the_arm_is():
    with pytest.raises(ReferenceRejected, match="rad away from the arm"):
        _check(_msg(), theta_start=THETA_0 + np.array([0.0, 0.05, 0.0]))


def test_stage1_whose_start_state_does_not_match_stage0():
    """A stage-1 reference at t_1 must continue the active stage 0 in angle and velocity.

    The doctored stage 1 is the stage-0 spline restarted at t_1 (from rest at theta_0): a
    valid, verified trajectory, but not where stage 0 is at t_1.
    """
    stage0 = solved_stage0().trajectory
    t_1 = 0.2
    th, qd, _ = stage0.kinematic_state(stage0.t_start + t_1)
    msg = _msg(stage=1, start_time=to_time(T0 + t_1))
    expected = {"stage": 1, "start_time_s": T0 + t_1}
    with pytest.raises(ReferenceRejected, match="rad away|velocity"):
        _check(msg, theta_start=th[:, 0], thetadot_start=qd[:, 0], **expected)
    # where stage 0 is, but at rest while stage 0 moves at t_1: the velocity check catches it
    assert np.max(np.abs(qd[:, 0])) > 0.1
    with pytest.raises(ReferenceRejected, match="velocity"):
        _check(msg, theta_start=THETA_0, thetadot_start=qd[:, 0], **expected)
    # consistent start state: accepted
    assert _check(msg, theta_start=THETA_0, thetadot_start=np.zeros(3), **expected).stage == 1
