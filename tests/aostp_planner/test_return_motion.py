"""The empty return motion (return_motion.py): time-optimal at 0 kg within the limits the
motors can apply, verified, faster than the k_t = 0.9 return, its weighting from
planner.yaml, a disk cache keyed by the return problem, and a return per corrected target
that starts where the arm is."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from aostp_planner import return_motion as rm
from aostp_planner.config import default_config
from aostp_planner.return_motion import ReturnMotionSettings

FORMER = ReturnMotionSettings(k_t=0.9, torque_limit="planning", torque_margin=0.0,
                              retime=False)
"""The return before: the bag motions' weighting and torque limits."""


@pytest.fixture(scope="module")
def config():
    return default_config()


@pytest.fixture(scope="module")
def fast(config):
    return rm.plan_return(config)


def _start(plan) -> np.ndarray:
    traj = plan.trajectory
    return traj.kinematic_state(traj.t_start)[0][:, 0]


def test_settings_come_from_planner_yaml(config) -> None:
    settings = rm.default_settings()
    assert settings.k_t == 1.0 and settings.torque_limit == "motor"
    rcfg = rm.return_config(config, settings)
    assert (rcfg.problem.k_t, rcfg.problem.k_e) == (1.0, 0.0)
    assert rcfg.problem.torque_margin == settings.torque_margin
    # joint 1: the motor's |rho V| u_max = 945 N m, below the printed 1134 N m
    motor = np.abs(np.asarray(config.robot.tau_per_volt)) * config.robot.u_max
    assert np.allclose(rcfg.limits.tau_max, np.minimum(config.limits.tau_max, motor))
    assert rcfg.limits.tau_max[0] < config.limits.tau_max[0]
    assert rm.return_config(config, FORMER).problem.k_t == 0.9
    from aostp_planner.uniform_route import load_planner_settings

    assert load_planner_settings().return_motion == settings     # the file's one section


def test_bad_return_settings_are_one_config_error() -> None:
    from aostp_common.config_schema import ConfigError, build

    with pytest.raises(ConfigError, match="k_t"):
        build(ReturnMotionSettings, {"k_t": 1.5, "torque_limit": "motor",
                                     "torque_margin": 0.05, "retime": True},
              root="planner.return_motion")
    with pytest.raises(ConfigError, match="torque_limit"):
        build(ReturnMotionSettings, {"k_t": 1.0, "torque_limit": "fast",
                                     "torque_margin": 0.05, "retime": True},
              root="planner.return_motion")


def test_cache_is_keyed_by_the_return_problem(config) -> None:
    """A cached return of other settings (the former k_t = 0.9 one) is another file."""
    paths = {rm.cache_path(config, s) for s in (
        rm.default_settings(), FORMER, dataclasses.replace(FORMER, k_t=0.95),
        dataclasses.replace(rm.default_settings(), torque_margin=0.1),
        dataclasses.replace(rm.default_settings(), retime=not rm.default_settings().retime))}
    assert len(paths) == 5
    assert all(p.name.startswith("return_") and p.suffix == ".json" for p in paths)


def test_fast_return_is_verified_faster_and_executable_within_the_motor_limits(
        config, fast) -> None:
    former = rm.plan_return(config, FORMER)
    assert fast.verification.ok and former.verification.ok
    assert fast.duration < former.duration - 0.2, (fast.duration, former.duration)
    np.testing.assert_allclose(_start(fast), config.problem.nominal.theta_f, atol=1e-8)
    end = fast.trajectory.kinematic_state(fast.trajectory.t_end)
    np.testing.assert_allclose(end[0][:, 0], config.problem.nominal.theta_0, atol=1e-8)
    np.testing.assert_allclose(end[1][:, 0], 0.0, atol=1e-8)
    # every torque within the motor limit less the margin (the check grid, 0 kg)
    rcfg = rm.return_config(config, rm.default_settings())
    t = np.linspace(fast.trajectory.t_start, fast.trajectory.t_end, 1500)
    _, qd, _, tau = fast.trajectory.joint_samples(t, 0.0)
    assert np.all(np.abs(tau).max(axis=1) <= np.asarray(rcfg.limits.tau_max) * (1 + 1e-6))
    assert np.all(np.abs(qd).max(axis=1) <= np.asarray(config.limits.thetadot_max) * (1 + 1e-6))
    # time-optimal: some limit is reached
    assert fast.verification.peak_torque_ratio > 0.9 or np.any(
        np.abs(qd).max(axis=1) > 0.99 * np.asarray(config.limits.thetadot_max))


def test_cached_return_is_read_again_and_verified(config, fast) -> None:
    rm._NOMINAL.clear()
    again = rm.plan_return(config)
    assert again.cached and again.verification.ok
    np.testing.assert_allclose(again.trajectory.gamma_theta, fast.trajectory.gamma_theta)
    assert again.solution is not None       # the warm start of the per-target returns


def test_per_target_return_starts_at_the_target(config, fast) -> None:
    target = np.asarray(config.problem.nominal.theta_f) + np.array([0.004, -0.003, 0.005])
    plan = rm.plan_return(config, theta_start=target)
    assert plan.verification.ok and not plan.cached
    np.testing.assert_allclose(_start(plan), target, atol=1e-8)
    assert abs(plan.duration - fast.duration) < 0.05
    assert rm.plan_return(config, theta_start=target) is plan               # memoised
    assert rm.plan_return(config, theta_start=config.problem.nominal.theta_f) is \
        rm.plan_return(config)                  # the nominal end point: the nominal return


def test_bad_start_is_one_clear_error(config) -> None:
    from aostp_planner.errors import InputError

    with pytest.raises(InputError, match="3 finite angles"):
        rm.plan_return(config, theta_start=[0.0, float("nan"), 0.0])


def test_retiming_is_kept_only_if_verified_and_faster(config, fast, monkeypatch) -> None:
    """``retime: true``: the retimed nominal return replaces the NLP one only if it verifies
    and is faster; a failing or slower retiming keeps the NLP plan (time_optimal stubbed)."""
    import aostp_planner.time_optimal as to

    settings = dataclasses.replace(rm.default_settings(), retime=True)
    nlp = rm.plan_return(config, dataclasses.replace(settings, retime=False))

    def fails(*args, **kwargs):
        raise to.RetimeError("stub")

    monkeypatch.setattr(to, "retime", fails)
    assert rm._retimed(config, settings, nlp) is nlp
    monkeypatch.setattr(to, "retime", lambda traj, *a, **k: traj)      # not faster
    assert rm._retimed(config, settings, nlp) is nlp
    former = rm.plan_return(config, FORMER)                  # slower path: a "retiming" of it
    monkeypatch.setattr(to, "retime", lambda *a, **k: former.trajectory)
    assert rm._retimed(config, settings, nlp) is nlp
