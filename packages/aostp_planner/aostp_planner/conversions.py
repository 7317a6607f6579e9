"""Message <-> value conversions of the planner (times, trajectories, outcomes, inputs).

The planner node, the bench and the report use these; importing this module imports no ROS
package (each function imports the message types it needs), so value-only callers need no
ROS environment. Times are in seconds (ROS time), masses in kg, angles in rad.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from aostp_common import topics
from aostp_common.stamps import s_to_ns, s_to_stamp, stamp_to_s
from aostp_planner.config import AostpConfig, default_config
from aostp_planner.inputs import BsmInput, MassEstimateInput
from aostp_planner.mass_model import MassModel
from aostp_planner.outcomes import PlanOutcome
from aostp_planner.request_checks import PlanRequest
from aostp_planner.return_motion import ReturnPlan
from aostp_planner.trajectory import Trajectory, Verification


# -- trajectories --------------------------------------------------------------------------------
def trajectory_to_msg(traj: Trajectory, start_time_s: float, msg: Any | None = None):
    """Fill a SplineTrajectory's spline fields from a Trajectory (start_time absolute, s)."""
    from aostp_msgs.msg import SplineTrajectory

    msg = msg if msg is not None else SplineTrajectory()
    msg.start_time = s_to_stamp(start_time_s)
    msg.start_path_parameter = float(traj.s_start)
    msg.duration_s = float(traj.duration)
    # tolist(): Python floats, the same values as float(v) of each entry
    msg.knots = np.asarray(traj.basis.knots, dtype=float).tolist()
    msg.spline_order = int(traj.basis.order)
    msg.beta_coefficients = np.asarray(traj.gamma_beta, dtype=float).tolist()
    theta = np.asarray(traj.gamma_theta, dtype=float).tolist()
    msg.theta1_coefficients, msg.theta2_coefficients, msg.theta3_coefficients = theta
    return msg


def msg_to_trajectory(msg: Any, config: AostpConfig | None = None,
                      time_origin_s: float = 0.0) -> Trajectory:
    """Trajectory of a SplineTrajectory; t_start = start_time - time_origin_s [s].

    Raises ValueError if the knots or order do not match the configured basis (the NLP's
    spline.intervals or the retimed time_optimal.intervals, config/problem.yaml).
    """
    config = config or default_config()
    problem = config.problem
    intervals = len(msg.knots) - 2 * problem.order + 1
    if intervals not in (problem.intervals, problem.time_optimal.intervals):
        raise ValueError(f"{len(msg.knots)} knots fit neither configured B-spline basis")
    k = intervals + problem.order - 1
    beta = np.asarray(list(msg.beta_coefficients), dtype=float)
    theta = np.asarray([list(msg.theta1_coefficients), list(msg.theta2_coefficients),
                        list(msg.theta3_coefficients)], dtype=float)
    if beta.shape != (k,) or theta.shape != (3, k):
        raise ValueError(f"coefficient arrays must have {k} entries each")
    traj = Trajectory(beta, theta, stamp_to_s(msg.start_time) - time_origin_s,
                      float(msg.start_path_parameter), config)
    knots = np.asarray(list(msg.knots), dtype=float)
    if int(msg.spline_order) != traj.basis.order or knots.shape != traj.basis.knots.shape or \
            not np.allclose(knots, traj.basis.knots):
        raise ValueError("knots/order differ from the configured B-spline basis")
    return traj


def _reference_msg(traj: Trajectory, start_time_s: float, *, tag: str, trajectory_id: int,
                   stage: int, scenario: int, mass: MassModel, method: int, verified: bool,
                   verification: Verification, objective: float, energy: float,
                   msg: Any | None = None):
    """A SplineTrajectory with every field: spline, identity, planned mass and figures
    (``msg``: the message to fill, else a new one)."""
    from aostp_msgs.msg import MassDistribution

    msg = trajectory_to_msg(traj, start_time_s, msg)
    msg.tag_number = tag
    msg.trajectory_id = trajectory_id
    msg.stage = stage
    msg.scenario = scenario
    msg.mass_mean_kg = float(mass.mean)
    msg.mass_stddev_kg = float(mass.sigma)
    msg.distribution = (MassDistribution.UNIFORM if mass.distribution == "uniform"
                        else MassDistribution.NORMAL)
    msg.method = method
    msg.verified = verified
    msg.max_violation = float(verification.max_violation)
    msg.peak_torque_ratio = float(verification.peak_torque_ratio)
    msg.objective = float(objective)
    msg.energy = float(energy)
    msg.check_points = int(verification.check_points)
    return msg


def outcome_to_msg(out: PlanOutcome, start_time_s: float, scenario: int, trajectory_id: int,
                   msg: Any | None = None):
    """The SplineTrajectory of a verified outcome (``msg``: fill this one, e.g. a service
    response's own, instead of a new message)."""
    from aostp_msgs.msg import SplineTrajectory

    sol = out.solution
    assert sol is not None
    return _reference_msg(
        sol.trajectory, start_time_s, msg=msg, tag=out.tag, trajectory_id=trajectory_id,
        stage=SplineTrajectory.STAGE_1 if out.stage == 1 else SplineTrajectory.STAGE_0,
        scenario=scenario, mass=sol.input.mass, method=int(getattr(SplineTrajectory, out.method)),
        verified=bool(sol.verified and out.verified), verification=sol.verification,
        objective=sol.objective, energy=sol.energy)


def return_reference_msg(plan: ReturnPlan, scenario: int, trajectory_id: int, tag: str = ""):
    """The SplineTrajectory of an empty return motion (stage STAGE_RETURN, 0 kg, start_time
    0: the controller starts it at the end of the drop dwell). ``tag`` empty: the nominal
    return (from the nominal end point, after every bag); a bag's tag: the return from that
    bag's corrected target (its first point)."""
    from aostp_msgs.msg import SplineTrajectory

    return _reference_msg(
        plan.trajectory, 0.0, tag=tag, trajectory_id=trajectory_id,
        stage=SplineTrajectory.STAGE_RETURN, scenario=scenario,
        mass=MassModel(0.0, 0.0, "normal", 1.0),   # the empty arm; sigma 0: alpha is moot
        method=SplineTrajectory.CACHED_SOLVE if plan.cached else SplineTrajectory.SOLVE,
        verified=bool(plan.verification.ok), verification=plan.verification,
        objective=plan.objective, energy=plan.energy)


def joint_trajectory_msg(traj: Trajectory, start_time_s: float, mass_kg: float,
                         points: int = 100):
    """trajectory_msgs/JointTrajectory: ``points`` (at least 2) samples equally spaced in time
    from t_j to t_f with positions [rad], velocities [rad/s], accelerations [rad/s^2] and
    efforts [N m] at payload ``mass_kg``; ``time_from_start`` in whole ns (rounded).

    The samples are computed at once (:meth:`Trajectory.joint_samples`) and each point's
    arrays filled from one transposed block, without a per-value conversion.
    """
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    msg = JointTrajectory()
    msg.header.stamp = s_to_stamp(start_time_s)
    msg.joint_names = list(topics.JOINT_NAMES)
    rel = np.linspace(0.0, traj.duration, max(2, points))
    theta, thetadot, thetaddot, tau = traj.joint_samples(traj.t_start + rel, mass_kg)
    # (N, 3) rows of Python floats, the same values as float(v) of each array entry
    rows = zip(theta.T.tolist(), thetadot.T.tolist(), thetaddot.T.tolist(), tau.T.tolist(),
               (s_to_ns(dt) for dt in rel.tolist()), strict=True)
    msg.points = [
        JointTrajectoryPoint(positions=q, velocities=qd, accelerations=qdd, effort=eff,
                             time_from_start=Duration(sec=ns // 1_000_000_000,
                                                      nanosec=ns % 1_000_000_000))
        for q, qd, qdd, eff, ns in rows]
    return msg


def bsm_input(msg: Any) -> BsmInput:
    """The planner's view of a BaggageSourceMessage."""
    return BsmInput(tag_number=str(msg.tag_number), valid=bool(msg.valid),
                    weight_known=bool(msg.weight_known), weight_kg=msg.weight_kg,
                    category=int(msg.category or 0), reject_reason=str(msg.reject_reason or ""))


def estimate_input(msg: Any, late: bool) -> MassEstimateInput:
    """A MassEstimate for the bag in hand; ``late``: stamped after t_0 + t_1."""
    return MassEstimateInput(mean_kg=msg.mean_kg, standard_error_kg=msg.standard_error_kg,
                             valid=bool(msg.valid), late=bool(late),
                             tag_number=msg.tag_number)


def plan_request(request: Any) -> PlanRequest:
    """The fields of a PlanTrajectory request."""
    return PlanRequest(
        scenario=int(request.scenario), stage=int(request.stage),
        mass_mean_kg=float(request.mass_mean_kg), mass_stddev_kg=float(request.mass_stddev_kg),
        distribution=int(request.distribution),
        target_joint_angles=list(request.target_joint_angles),
        start_time_s=float(request.start_time_s),
        start_state_theta=list(request.start_state_theta),
        start_state_thetadot=list(request.start_state_thetadot),
        start_path_parameter=float(request.start_path_parameter),
        start_beta=float(request.start_beta))


# -- reports -------------------------------------------------------------------------------------
def verdict_msg(tag: str, stage: int, verdict: int, cause: int, method: int, ref: Any | None,
                mass_mean_kg: float, mass_stddev_kg: float, budget_s: float, reason: str):
    """A PlannerVerdict (without stamp and wall latency); ``ref``: its SplineTrajectory."""
    from aostp_msgs.msg import PlannerVerdict, SplineTrajectory

    msg = PlannerVerdict(
        tag_number=tag, verdict=int(verdict), cause=int(cause), method=int(method),
        stage=SplineTrajectory.STAGE_1 if stage == 1 else SplineTrajectory.STAGE_0,
        mass_mean_kg=float(mass_mean_kg), mass_stddev_kg=float(mass_stddev_kg),
        wall_budget_s=float(budget_s), reason=reason)
    if ref is not None:
        msg.trajectory_id, msg.start_time = ref.trajectory_id, ref.start_time
    return msg


def status_msg(service: Any, scenario: int, message: str):
    """A PlannerStatus of the service's counters (without stamp)."""
    from aostp_msgs.msg import PlannerStatus, SplineTrajectory

    c = service.counters
    msg = PlannerStatus()
    msg.scenario = scenario
    msg.mode = service.mode
    msg.database_loaded = service.databases_loaded
    msg.lookups, msg.solves, msg.fallbacks = c.lookups, c.solves, c.fallbacks
    msg.latency_p50_s = c.percentile(50)
    msg.latency_p99_s = c.percentile(99)
    if c.last_method:
        msg.last_method = int(getattr(SplineTrajectory, c.last_method))
    msg.bsms_planned = service.bsms_processed
    msg.message = message
    return msg
