"""Forward kinematics (3.5)-(3.7), Jacobian and analytic inverse kinematics."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest

from aostp_planner.config import default_config
from aostp_planner.errors import AostpError, InputError, JointLimitError, UnreachableError
from aostp_planner.model import kinematics as kin

CFG = default_config()
P = CFG.robot
LIMITS = CFG.limits
A1, A3, A4 = P.a1, P.a3, P.a4


@pytest.mark.parametrize(
    ("q", "expected"),
    [
        ((0.0, 0.0, 0.0), (0.0, 0.0, A1 + A3 + A4)),
        ((0.0, math.pi / 2, 0.0), (A3 + A4, 0.0, A1)),
        ((math.pi / 2, math.pi / 2, -math.pi / 2), (0.0, A3, A1 + A4)),
        ((math.pi, math.pi / 2, math.pi / 2), (-A3, 0.0, A1 - A4)),
        ((math.pi / 4, 0.0, math.pi / 2), (A4 / math.sqrt(2), A4 / math.sqrt(2), A1 + A3)),
    ],
)
def test_forward_kinematics_hand_values(q: tuple, expected: tuple) -> None:
    np.testing.assert_allclose(kin.tcp_position(P, np.array(q)), expected, atol=1e-15)


def test_forward_kinematics_vectorised_and_symbolic() -> None:
    rng = np.random.default_rng(0)
    q = rng.uniform(-3.0, 3.0, (3, 25))
    pos = kin.tcp_position(P, q)
    assert pos.shape == (3, 25)
    for k in range(25):
        # NumPy may evaluate sin/cos of a contiguous row with a SIMD loop and of a scalar
        # with libm (CPU-dependent): equal to a few ulp of a 1-2 m coordinate, not bitwise
        np.testing.assert_allclose(pos[:, k], kin.tcp_position(P, q[:, k]), rtol=0, atol=1e-14)
    s = ca.SX.sym("q", 3)
    f = ca.Function("fk", [s], [kin.tcp_position(P, s), kin.tcp_jacobian(P, s)])
    x, jac = f(q[:, 0])
    np.testing.assert_allclose(np.asarray(x).ravel(), pos[:, 0], atol=1e-15)
    np.testing.assert_allclose(np.asarray(jac), kin.tcp_jacobian(P, q[:, 0]), atol=1e-15)


def test_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(1)
    h = 1e-6
    for q in rng.uniform(-3.0, 3.0, (50, 3)):
        fd = np.column_stack(
            [
                (kin.tcp_position(P, q + h * e) - kin.tcp_position(P, q - h * e)) / (2 * h)
                for e in np.eye(3)
            ]
        )
        np.testing.assert_allclose(kin.tcp_jacobian(P, q), fd, atol=1e-9)


def test_velocity_is_jacobian_times_qd_vectorised() -> None:
    rng = np.random.default_rng(2)
    q = rng.uniform(-3.0, 3.0, (3, 10))
    qd = rng.uniform(-2.0, 2.0, (3, 10))
    v = kin.tcp_velocity(P, q, qd)
    jac = kin.tcp_jacobian(P, q)
    assert v.shape == (3, 10) and jac.shape == (3, 3, 10)
    for k in range(10):
        np.testing.assert_allclose(v[:, k], kin.tcp_jacobian(P, q[:, k]) @ qd[:, k], atol=1e-14)
    # d/dt of the position along q(t) = q0 + t qd
    h = 1e-6
    fd = (kin.tcp_position(P, q + h * qd) - kin.tcp_position(P, q - h * qd)) / (2 * h)
    np.testing.assert_allclose(v, fd, atol=1e-8)


def test_ik_round_trip_random_configurations_within_limits() -> None:
    rng = np.random.default_rng(3)
    qmax = np.array(LIMITS.theta_max)
    for q in rng.uniform(-qmax, qmax, (500, 3)):
        point = kin.tcp_position(P, q)
        solutions = kin.inverse_kinematics(P, point, LIMITS)
        assert 1 <= len(solutions) <= 4
        for s in solutions:
            assert s.q.shape == (3,)
            assert np.all(np.abs(s.q) <= qmax + 1e-12)
            assert np.all((s.q > -math.pi) & (s.q <= math.pi))
            np.testing.assert_allclose(kin.tcp_position(P, s.q), point, rtol=0, atol=1e-10)
        assert min(np.max(np.abs(s.q - q)) for s in solutions) < 1e-7
        nearest = kin.inverse_kinematics_nearest(P, point, q, LIMITS)
        np.testing.assert_allclose(nearest.q, q, atol=1e-7)


def test_ik_generic_point_has_four_distinct_branches() -> None:
    theta_0 = np.array(CFG.problem.nominal.theta_0)
    point = kin.tcp_position(P, theta_0)
    solutions = kin.inverse_kinematics(P, point)
    assert sorted(s.branch for s in solutions) == [
        "back/elbow_down",
        "back/elbow_up",
        "front/elbow_down",
        "front/elbow_up",
    ]
    front_up = next(s for s in solutions if s.branch == "front/elbow_up")
    np.testing.assert_allclose(front_up.q, theta_0, atol=1e-12)
    for s in solutions:
        np.testing.assert_allclose(kin.tcp_position(P, s.q), point, atol=1e-12)


def test_ik_limits_drop_branches() -> None:
    point = kin.tcp_position(P, np.array(CFG.problem.nominal.theta_0))
    everything = kin.inverse_kinematics(P, point)
    limited = kin.inverse_kinematics(P, point, LIMITS)
    assert 0 < len(limited) < len(everything)
    assert all(kin.within_limits(s.q, LIMITS) for s in limited)


def test_ik_stretched_arm_merges_elbow_branches() -> None:
    q = np.array([0.3, 0.7, 0.0])
    solutions = kin.inverse_kinematics(P, kin.tcp_position(P, q))
    assert len(solutions) == 2
    assert {s.shoulder for s in solutions} == {"front", "back"}


def test_ik_on_joint1_axis_uses_reference_q1() -> None:
    point = np.array([0.0, 0.0, A1 + 1.0])
    solutions = kin.inverse_kinematics(P, point)
    assert {round(abs(s.q[0]), 12) for s in solutions} == {0.0, round(math.pi, 12)}
    nearest = kin.inverse_kinematics_nearest(P, point, np.array([0.7, 0.5, -1.0]), LIMITS)
    assert nearest.q[0] == pytest.approx(0.7)
    np.testing.assert_allclose(kin.tcp_position(P, nearest.q), point, atol=1e-12)


@pytest.mark.parametrize(
    "point",
    [(2.0, 0.0, A1), (0.0, 0.0, A1 + A3 + A4 + 1e-6), (0.1, 0.1, A1 + 0.2), (0.0, 0.0, A1)],
)
def test_ik_unreachable_point_raises(point: tuple) -> None:
    with pytest.raises(UnreachableError, match=r"unreachable.*r = .*reaches only") as exc:
        kin.inverse_kinematics(P, point)
    assert isinstance(exc.value, ValueError) and isinstance(exc.value, AostpError)


@pytest.mark.parametrize(
    "point",
    [(math.nan, 0.0, 1.0), (0.0, math.inf, 1.0), (1.0, 2.0), "abc", [[1.0, 2.0, 3.0]]],
)
def test_ik_invalid_input_raises(point: object) -> None:
    with pytest.raises(InputError, match="target point"):
        kin.inverse_kinematics(P, point)


def test_ik_out_of_limit_only_target_raises() -> None:
    # arm pointing steeply downwards: every branch needs |theta_2| > 2.01 rad
    point = kin.tcp_position(P, np.array([0.0, 2.4, 0.3]))
    unlimited = kin.inverse_kinematics(P, point)
    assert len(unlimited) == 4
    assert not any(kin.within_limits(s.q, LIMITS) for s in unlimited)
    with pytest.raises(JointLimitError, match="no branch satisfies") as exc:
        kin.inverse_kinematics(P, point, LIMITS)
    assert isinstance(exc.value, ValueError)
    with pytest.raises(JointLimitError):
        kin.inverse_kinematics_nearest(P, point, np.zeros(3), LIMITS)


def test_wrap_angle() -> None:
    np.testing.assert_allclose(
        kin.wrap_angle(np.array([math.pi, -math.pi, 3 * math.pi, 0.5, -4.0])),
        [math.pi, math.pi, math.pi, 0.5, -4.0 + 2 * math.pi],
    )
