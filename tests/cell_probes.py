"""Test helpers for the cell's nodes: a solved stage-0 reference as a SplineTrajectory."""

from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=4)
def solved_stage0(mean: float = 7.5, sigma: float = 2.5):
    """The real solver's verified stage-0 solution for N(mean, sigma^2) kg (cached)."""
    from aostp_planner.solve import AostpSolver

    solver = AostpSolver()
    sol = solver.solve(solver.stage0_input(solver.config.mass_model(mean, sigma)))
    assert sol.verified
    return sol


def to_time(t: float):
    from builtin_interfaces.msg import Time

    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def reference_msg(sol, tag: str, start_time_s: float, **override):
    """SplineTrajectory of ``sol`` for ``tag`` starting at ``start_time_s``; fields overridable."""
    from aostp_msgs.msg import SplineTrajectory

    traj = sol.trajectory
    msg = SplineTrajectory(
        tag_number=tag, trajectory_id=1, stage=SplineTrajectory.STAGE_0, scenario=3,
        start_time=to_time(start_time_s), start_path_parameter=0.0, duration_s=sol.duration,
        knots=traj.basis.knots.tolist(), spline_order=traj.basis.order,
        beta_coefficients=traj.gamma_beta.tolist(),
        theta1_coefficients=traj.gamma_theta[0].tolist(),
        theta2_coefficients=traj.gamma_theta[1].tolist(),
        theta3_coefficients=traj.gamma_theta[2].tolist(),
        mass_mean_kg=sol.input.mass.mean, mass_stddev_kg=sol.input.mass.sigma, distribution=0,
        method=SplineTrajectory.SOLVE, verified=True,
        max_violation=sol.verification.max_violation,
        peak_torque_ratio=sol.verification.peak_torque_ratio, objective=sol.objective,
        energy=sol.energy, check_points=sol.verification.check_points)
    for key, value in override.items():
        setattr(msg, key, value)
    return msg


def return_reference_msg():
    """The planner's return motion as the planner node publishes it (aostp_planner)."""
    from aostp_planner.config import default_config
    from aostp_planner.conversions import return_reference_msg as to_msg
    from aostp_planner.return_motion import plan_return

    return to_msg(plan_return(default_config()), scenario=3, trajectory_id=1)
