"""The planner node: ROS plumbing around :class:`~aostp_planner.planner_service.PlannerService`.

Subscribes /cell/bsm, /cell/bag_event, /cell/flight_stats, /estimator/mass and
/vision/end_position; publishes /planner/reference (SplineTrajectory, one per tag and stage),
/planner/joint_trajectory (samples with positions, velocities, accelerations and feed-forward
efforts at the planned mean mass), /planner/verdict (PlannerVerdict: the typed decision for
every tag and stage), /planner/status, /cell/node_ready (NodeReady; READY once its inputs are
matched, :mod:`aostp_common.readiness`) and /diagnostics; serves /planner/plan
(PlanTrajectory: a database lookup where the scenario's stage-0 database describes the
request, else an online solve; see :meth:`PlannerService.plan_request`; it answers in its
response, no verdict). Names and QoS come from :mod:`aostp_common.topics`; the protocol is
docs/lockstep.md.

Verdicts: every per-tag decision (stage 0: REFERENCE or MANUAL_HANDLING; stage 1: REFERENCE or
NO_CORRECTION) is one PlannerVerdict, published right after its SplineTrajectory, with the
typed ``cause`` and ``method``, the wall latency from receiving the triggering input (stage 0:
AT_PICKUP; stage 1: the estimate or mid-motion correction; the watchdog: PICKED) and the
real-time budget (stage 0: ``pickup_dwell_s``; stage 1: t_0 + t_1 - the input's stamp).
PlannerStatus.message and /diagnostics say the same in prose, for people; nothing is decided
from prose. A repeated AT_PICKUP (the controller re-sends it while it waits) gets the earlier
answers again, never a new plan.

Timing: on AT_PICKUP (stamp T) the stage-0 reference starts at T + ``pickup_dwell_s``; the
stage-1 reference (scenarios 5 and 6) starts at t_0 + ``t_1`` with t_0 the PICKED stamp (or
T + dwell before it). An estimate published (header stamp) after t_0 + t_1 is late. If no
usable estimate (or correction) was decided by t_0 + t_1 + ``watchdog_grace_s`` of ROS time,
the node says NO_CORRECTION (INPUT_MISSING; "keeping theta_0R (principle 2)" on
/planner/status and /diagnostics) and sends no stage 1. With ``lockstep`` (sim time; the
controller holds the clock until the verdict) the waits for owed inputs are wall time
instead, at most ``lockstep_input_timeout_s`` from PICKED (stage 1) or from AT_PICKUP
(every stage 0 waits for the bag's BSM, scenario 7 also for its vision correction), on a
steady-clock timer: the ROS clock stands still.

The node spins a SingleThreadedExecutor: rclpy's MultiThreadedExecutor busy-loops
in its wait set and starves the planning thread of the GIL (estimate -> stage-1 reference
p50/p99 149/1126 ms with 20 of 50 too late, against 7.1/8.0 ms and 50 of 50 single-threaded;
`aostp bench --only service`). An online solve therefore holds the callbacks (status timer
included) for up to ``solve_time_limit_s`` per IPOPT run; events queue meanwhile (reliable
QoS), and a controller that hears no NodeReady heartbeat for its planner_timeout_s takes no
new bag.

Heavy bags (BSM weight above the cell limit): no reference is published for the tag, only a
MANUAL_HANDLING verdict (cause OVER_LIMIT), a status and a diagnostics entry; the controller
sends the bag to manual handling (see :mod:`aostp_planner.planner_service`).

Start-up refusals (exit code 2, one line naming the cause): a parameter of the wrong type or
out of range, a corrupt or mismatching database, or a missing one while ``require_databases``.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from aostp_common import topics
from aostp_common.readiness import ReadinessAnnouncer, unmatched_inputs
from aostp_common.verdicts import Cause, Method, Verdict
from aostp_planner.config import AostpConfig, ConfigError, default_config
from aostp_planner.planner_service import (
    DB_SCENARIOS,
    PRINCIPLE_2,
    VERDICT_MANUAL,
    VERDICT_NO_CORRECTION,
    VERDICT_REFERENCE,
    PlannerService,
    PlanOutcome,
    ServiceLimits,
    status_text,
)
from aostp_planner.trajectory import Trajectory


class StartupError(Exception):
    """The node cannot start; ``str()`` is the one-line reason (exit code 2)."""


# -- conversions (no node state) -----------------------------------------------------------------
def seconds_to_time(t: float):
    from builtin_interfaces.msg import Time

    sec = math.floor(t)
    nanosec = int(round((t - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    return Time(sec=int(sec), nanosec=nanosec)


def time_to_seconds(stamp: Any) -> float:
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def trajectory_to_msg(traj: Trajectory, start_time_s: float, msg: Any | None = None):
    """Fill a SplineTrajectory's spline fields from a Trajectory (start_time absolute, s)."""
    from aostp_msgs.msg import SplineTrajectory

    msg = msg if msg is not None else SplineTrajectory()
    msg.start_time = seconds_to_time(start_time_s)
    msg.start_path_parameter = float(traj.s_start)
    msg.duration_s = float(traj.duration)
    msg.knots = [float(v) for v in traj.basis.knots]
    msg.spline_order = int(traj.basis.order)
    msg.beta_coefficients = [float(v) for v in traj.gamma_beta]
    msg.theta1_coefficients = [float(v) for v in traj.gamma_theta[0]]
    msg.theta2_coefficients = [float(v) for v in traj.gamma_theta[1]]
    msg.theta3_coefficients = [float(v) for v in traj.gamma_theta[2]]
    return msg


def msg_to_trajectory(msg: Any, config: AostpConfig | None = None,
                      time_origin_s: float = 0.0) -> Trajectory:
    """Trajectory of a SplineTrajectory; t_start = start_time - time_origin_s [s].

    Raises ValueError if the knots or order do not match the configured basis.
    """
    config = config or default_config()
    k = config.problem.n_coefficients
    beta = np.asarray(list(msg.beta_coefficients), dtype=float)
    theta = np.asarray([list(msg.theta1_coefficients), list(msg.theta2_coefficients),
                        list(msg.theta3_coefficients)], dtype=float)
    if beta.shape != (k,) or theta.shape != (3, k):
        raise ValueError(f"coefficient arrays must have {k} entries each")
    traj = Trajectory(beta, theta, time_to_seconds(msg.start_time) - time_origin_s,
                      float(msg.start_path_parameter), config)
    knots = np.asarray(list(msg.knots), dtype=float)
    if int(msg.spline_order) != traj.basis.order or knots.shape != traj.basis.knots.shape or \
            not np.allclose(knots, traj.basis.knots):
        raise ValueError("knots/order differ from the configured B-spline basis")
    return traj


def outcome_to_msg(out: PlanOutcome, start_time_s: float, scenario: int, trajectory_id: int):
    """The SplineTrajectory of a verified outcome."""
    from aostp_msgs.msg import MassDistribution, SplineTrajectory

    sol = out.solution
    assert sol is not None
    msg = trajectory_to_msg(sol.trajectory, start_time_s)
    msg.tag_number = out.tag
    msg.trajectory_id = trajectory_id
    msg.stage = SplineTrajectory.STAGE_1 if out.stage == 1 else SplineTrajectory.STAGE_0
    msg.scenario = scenario
    mass = sol.input.mass
    msg.mass_mean_kg = float(mass.mean)
    msg.mass_stddev_kg = float(mass.sigma)
    msg.distribution = (MassDistribution.UNIFORM if mass.distribution == "uniform"
                        else MassDistribution.NORMAL)
    msg.method = int(getattr(SplineTrajectory, out.method))
    v = sol.verification
    msg.verified = bool(sol.verified and out.verified)
    msg.max_violation = float(v.max_violation)
    msg.peak_torque_ratio = float(v.peak_torque_ratio)
    msg.objective = float(sol.objective)
    msg.energy = float(sol.energy)
    msg.check_points = int(v.check_points)
    return msg


def joint_trajectory_msg(traj: Trajectory, start_time_s: float, mass_kg: float,
                         points: int = 100):
    """trajectory_msgs/JointTrajectory: ``points`` samples from t_j to t_f with efforts [N m]."""
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    msg = JointTrajectory()
    msg.header.stamp = seconds_to_time(start_time_s)
    msg.joint_names = list(topics.JOINT_NAMES)
    rel = np.linspace(0.0, traj.duration, max(2, points))
    s = traj.sample(traj.t_start + rel, mass_kg)
    for i, dt in enumerate(rel):
        p = JointTrajectoryPoint()
        p.positions = [float(v) for v in s["theta"][:, i]]
        p.velocities = [float(v) for v in s["thetadot"][:, i]]
        p.accelerations = [float(v) for v in s["thetaddot"][:, i]]
        p.effort = [float(v) for v in s["tau"][:, i]]
        sec = math.floor(dt)
        p.time_from_start = Duration(sec=int(sec), nanosec=int((dt - sec) * 1e9))
        msg.points.append(p)
    return msg


# -- databases ---------------------------------------------------------------------------------
def load_database(scenario: int, config: AostpConfig, directory: str, require: bool):
    """The scenario's TrajectoryDatabase, or None (solve-only) when missing and not required.

    Raises StartupError for a corrupt/mismatching file, or a missing one while required.
    """
    if scenario not in DB_SCENARIOS:
        return None, ""
    try:
        from aostp_planner.database.lookup import DatabaseError, TrajectoryDatabase
    except ImportError as exc:
        if require:
            raise StartupError(f"database {scenario} required but the database module is not "
                               f"available ({exc}); set require_databases:=false for "
                               "solve-only mode") from exc
        return None, "database module not available: solve-only mode"
    kwargs: dict[str, Any] = {}
    if directory:
        from aostp_planner.database.storage import default_path

        kwargs["path"] = default_path(scenario, directory)
    try:
        return TrajectoryDatabase.load(scenario, config, **kwargs), ""
    except DatabaseError as exc:
        text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        missing = isinstance(exc, FileNotFoundError) or getattr(exc, "missing", False) or \
            isinstance(exc.__cause__, FileNotFoundError) or "missing" in text.lower() or \
            "not found" in text.lower() or "no such file" in text.lower()
        if missing and not require:
            return None, f"database {scenario} missing ({text}): solve-only mode"
        raise StartupError(f"database {scenario}: {text}") from exc


# -- parameters ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class PlannerParameters:
    scenario: int
    pickup_dwell_s: float
    t_1: float
    require_databases: bool
    database_dir: str
    status_period_s: float
    joint_trajectory_points: int
    watchdog_grace_s: float
    max_standard_error_kg: float
    solve_time_limit_s: float
    lockstep: bool
    lockstep_input_timeout_s: float


_PARAMETERS: tuple[tuple[str, Any, str], ...] = (
    ("scenario", 5, "scenario 1..7"),
    ("pickup_dwell_s", 1.25, "pick-up dwell (strapping) [s], as baggage_cell_sim cell.yaml"),
    ("t_1", 0.2, "stage-1 correction time after t_0 [s]"),
    ("require_databases", True, "refuse to start if the scenario's database is missing"),
    ("database_dir", "", "folder of the databases (empty: the package's default)"),
    ("status_period_s", 1.0, "period of /planner/status [s] (steady clock)"),
    ("joint_trajectory_points", 100, "samples per /planner/joint_trajectory message"),
    ("watchdog_grace_s", 0.1, "ROS time after t_0 + t_1 before a missing estimate is reported"),
    ("max_standard_error_kg", ServiceLimits.max_standard_error_kg,
     "estimates with a larger standard error are refused [kg]"),
    ("solve_time_limit_s", ServiceLimits.solve_time_limit_s,
     "wall-time limit of each online IPOPT run [s]; past it the bag's fallback applies (a "
     "service request is refused); a solve holds the node"),
    ("lockstep", False, "sim time: wait for inputs other nodes owe (vision correction, "
     "estimate) by wall-clock timeouts instead of ROS-time deadlines"),
    ("lockstep_input_timeout_s", 10.0, "lockstep: wall time [s] from the triggering bag event "
     "(AT_PICKUP in scenario 7, PICKED in 5 and 6) before an owed input is given up "
     "(INPUT_MISSING, docs/lockstep.md)"),
)


def read_parameters(node: Any) -> PlannerParameters:
    """Declare and validate the parameters; StartupError names the offending one."""
    from rcl_interfaces.msg import ParameterDescriptor
    from rclpy.exceptions import InvalidParameterTypeException, ParameterException

    values: dict[str, Any] = {}
    for name, default, description in _PARAMETERS:
        try:
            node.declare_parameter(name, default, ParameterDescriptor(description=description))
        except InvalidParameterTypeException as exc:
            raise StartupError(f"parameter '{name}' must be of type {type(default).__name__} "
                               f"({description})") from exc
        except ParameterException as exc:
            raise StartupError(f"parameter '{name}': {exc}") from exc
        values[name] = node.get_parameter(name).value

    def check(name: str, ok: bool, what: str) -> None:
        if not ok:
            raise StartupError(f"parameter '{name}' must be {what}, got {values[name]!r}")

    def finite(name: str) -> bool:
        v = values[name]
        return isinstance(v, float) and math.isfinite(v)

    check("scenario", values["scenario"] in range(1, 8), "an integer 1..7")
    check("pickup_dwell_s", finite("pickup_dwell_s") and 0.0 <= values["pickup_dwell_s"] <= 60.0,
          "a number in [0, 60] s")
    check("t_1", finite("t_1") and 0.0 < values["t_1"] < 1.0, "a number in (0, 1) s")
    check("status_period_s", finite("status_period_s") and 0.01 <= values["status_period_s"]
          <= 60.0, "a number in [0.01, 60] s")
    check("joint_trajectory_points", 2 <= values["joint_trajectory_points"] <= 10000,
          "an integer in [2, 10000]")
    check("watchdog_grace_s", finite("watchdog_grace_s") and 0.0 <= values["watchdog_grace_s"]
          <= 10.0, "a number in [0, 10] s")
    check("max_standard_error_kg", finite("max_standard_error_kg")
          and 0.0 < values["max_standard_error_kg"] <= 10.0, "a number in (0, 10] kg")
    check("solve_time_limit_s", finite("solve_time_limit_s")
          and 0.1 <= values["solve_time_limit_s"] <= 600.0, "a number in [0.1, 600] s")
    check("lockstep", isinstance(values["lockstep"], bool), "a boolean")
    check("lockstep_input_timeout_s", finite("lockstep_input_timeout_s")
          and 0.1 <= values["lockstep_input_timeout_s"] <= 600.0, "a number in [0.1, 600] s")
    return PlannerParameters(**values)


# -- the node ------------------------------------------------------------------------------------
#: Scenario 7 (not lockstep): how long [s] of the pickup dwell stage 0 waits for the vision
#: correction (ROS time).
VISION_WAIT_S = 0.5
WATCHDOG_PERIOD_S = 0.01
"""Period of the watchdog that gives up owed inputs [s] (ROS clock; steady clock in lockstep)."""
_SAME_STAMP_S = 1e-9
"""Two AT_PICKUP stamps this close [s] are the same event (a re-sent request)."""
_VERDICT_TEXT = {Verdict.REFERENCE: VERDICT_REFERENCE, Verdict.NO_CORRECTION:
                 VERDICT_NO_CORRECTION, Verdict.MANUAL_HANDLING: VERDICT_MANUAL}
"""PlannerStatus.message wording of each verdict (prose; :func:`status_text`)."""


@dataclass
class _Pending:
    """A bag in motion whose stage-1 decision is due at t_0 + t_1 (ROS time, s).

    picked_wall_s: time.monotonic() [s] when its PICKED was received; give_up_s: when the
    watchdog stops waiting for the input (ROS s: t_0 + t_1 + grace; lockstep: wall s).
    """

    t_0: float
    deadline: float
    picked_wall_s: float
    give_up_s: float
    decided: bool = False
    in_progress: bool = False


@dataclass
class _Awaiting:
    """Scenario 7: a stage 0 waiting for the tag's vision correction.

    received_wall_s: time.monotonic() [s] when the AT_PICKUP was received; give_up_s: when it
    plans on the nominal target (ROS s: stamp + VISION_WAIT_S; lockstep: wall s).
    """

    received_wall_s: float
    give_up_s: float


@dataclass
class _Answer:
    """What was published for one tag and stage; a repeated request gets it again."""

    verdict: Any                       # PlannerVerdict
    reference: Any | None = None       # SplineTrajectory of a REFERENCE verdict
    outcome: PlanOutcome | None = None  # None: the watchdog's NO_CORRECTION
    start_time_s: float = math.nan     # start time the answer was planned for (ROS s)


class PlannerNode:
    """Factory wrapper: ``PlannerNode(context=..., parameter_overrides=...)`` builds the node.

    The class is created lazily so that importing this module does not import rclpy.
    """

    def __new__(cls, *args: Any, **kwargs: Any):  # noqa: D102
        return _node_class()(*args, **kwargs)


_NODE_CLASS: type | None = None


def _node_class() -> type:
    global _NODE_CLASS
    if _NODE_CLASS is not None:
        return _NODE_CLASS
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
    from rclpy.clock import Clock, ClockType
    from rclpy.node import Node
    from trajectory_msgs.msg import JointTrajectory

    from aostp_msgs.msg import (
        BagEvent,
        BaggageSourceMessage,
        EndPositionCorrection,
        MassDistribution,
        MassEstimate,
        PlannerStatus,
        PlannerVerdict,
        SplineTrajectory,
    )
    from aostp_msgs.srv import PlanTrajectory

    class _PlannerNode(Node):
        """rclpy node of the planner; see the module docstring."""

        def __init__(self, *, context: Any = None, parameter_overrides: Any = None,
                     service: PlannerService | None = None,
                     config: AostpConfig | None = None) -> None:
            super().__init__("aostp_planner", context=context,
                             parameter_overrides=parameter_overrides or [])
            self.params = p = read_parameters(self)
            try:
                self.config = config or default_config()
            except ConfigError as exc:
                raise StartupError(f"configuration: {exc}") from exc
            self.db_note = ""
            if service is None:
                db, self.db_note = load_database(p.scenario, self.config, p.database_dir,
                                                 p.require_databases)
                limits = ServiceLimits(max_standard_error_kg=p.max_standard_error_kg,
                                       solve_time_limit_s=p.solve_time_limit_s)
                try:
                    service = PlannerService(self.config, p.scenario,
                                             {p.scenario: db} if db is not None else {},
                                             t_1=p.t_1, limits=limits)
                except Exception as exc:  # noqa: BLE001 - refuse with one line
                    raise StartupError(f"planner service: {exc}") from exc
                service.warm_up()
            self.service = service
            self._trajectory_id = 0
            self._pickup: dict[str, float] = {}
            self._pending: dict[str, _Pending] = {}
            # tags whose stage 0 waits for an input (BSM in lockstep, vision in scenario 7)
            self._awaiting_stage0: dict[str, _Awaiting] = {}
            self._answers: dict[tuple[str, int], _Answer] = {}     # (tag, stage) -> answer
            self._last_message = self.db_note

            self.pub_reference = self.create_publisher(SplineTrajectory, topics.REFERENCE,
                                                       topics.reference_qos())
            self.pub_verdict = self.create_publisher(PlannerVerdict, topics.PLANNER_VERDICT,
                                                     topics.planner_verdict_qos())
            self.pub_joint = self.create_publisher(JointTrajectory, topics.JOINT_TRAJECTORY,
                                                   topics.joint_trajectory_qos())
            self.pub_status = self.create_publisher(PlannerStatus, topics.PLANNER_STATUS,
                                                    topics.planner_status_qos())
            self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS,
                                                  topics.diagnostics_qos())
            self.create_subscription(BaggageSourceMessage, topics.BSM, self._on_bsm,
                                     topics.bsm_qos())
            self.create_subscription(MassDistribution, topics.FLIGHT_STATS, self._on_flight,
                                     topics.flight_stats_qos())
            # the inputs the node cannot act without (its readiness check)
            self._inputs = {topics.BAG_EVENT: self.create_subscription(
                BagEvent, topics.BAG_EVENT, self._on_bag_event, topics.bag_event_qos())}
            estimates = self.create_subscription(MassEstimate, topics.MASS_ESTIMATE,
                                                 self._on_estimate, topics.mass_estimate_qos())
            vision = self.create_subscription(EndPositionCorrection, topics.END_POSITION,
                                              self._on_vision, topics.end_position_qos())
            if p.scenario == 5:
                self._inputs[topics.MASS_ESTIMATE] = estimates
            if p.scenario in (6, 7):
                self._inputs[topics.END_POSITION] = vision
            self.create_service(PlanTrajectory, topics.PLAN_SERVICE, self._on_plan)
            self.create_timer(p.status_period_s, self._publish_status,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))
            # lockstep: the ROS clock stands still while the controller waits for this node,
            # so the waits for owed inputs run on the steady clock (docs/lockstep.md)
            self.create_timer(WATCHDOG_PERIOD_S, self._watchdog,
                              clock=Clock(clock_type=ClockType.STEADY_TIME) if p.lockstep
                              else None)
            self.get_logger().info(
                f"planner ready: scenario {p.scenario}, mode {service.mode}, dwell "
                f"{p.pickup_dwell_s} s, t_1 {p.t_1} s"
                + (f", lockstep (input timeout {p.lockstep_input_timeout_s:g} s wall)"
                   if p.lockstep else "")
                + (f" ({self.db_note})" if self.db_note else ""))
            self._publish_status()
            # the database and theta_0R are loaded by now: READY once the inputs are matched
            self.announcer = ReadinessAnnouncer(self, self._readiness)

        # -- helpers ------------------------------------------------------------------------
        def _now(self) -> float:
            return self.get_clock().now().nanoseconds * 1e-9

        def _watch_now(self) -> float:
            """The clock the owed-input waits run on: wall s in lockstep, else ROS s."""
            return time.monotonic() if self.params.lockstep else self._now()

        def _give_up_at(self, ros_deadline_s: float, received_wall_s: float) -> float:
            """When the wait for an owed input ends, on :meth:`_watch_now`'s clock [s]."""
            p = self.params
            return received_wall_s + p.lockstep_input_timeout_s if p.lockstep \
                else ros_deadline_s

        def _readiness(self) -> str:
            """'' once the node can act (its inputs have publishers), else what it waits for."""
            return unmatched_inputs(self._inputs)

        def _diagnose(self, level: bytes, message: str, **values: Any) -> None:
            arr = DiagnosticArray()
            arr.header.stamp = self.get_clock().now().to_msg()
            st = DiagnosticStatus(level=level, name="aostp_planner", message=message[:500],
                                  hardware_id="aostp_planner")
            st.values = [KeyValue(key=str(k), value=str(v)) for k, v in values.items()]
            arr.status = [st]
            self.pub_diag.publish(arr)

        def _publish_status(self, message: str | None = None) -> None:
            svc = self.service
            c = svc.counters
            msg = PlannerStatus()
            msg.header.stamp = self.get_clock().now().to_msg()
            msg.scenario = self.params.scenario
            msg.mode = svc.mode
            msg.database_loaded = svc.database is not None
            msg.lookups, msg.solves, msg.fallbacks = c.lookups, c.solves, c.fallbacks
            msg.latency_p50_s = c.percentile(50)
            msg.latency_p99_s = c.percentile(99)
            if c.last_method:
                msg.last_method = int(getattr(SplineTrajectory, c.last_method))
            msg.bsms_planned = svc.bsms_processed
            if message is None:  # periodic: a summary, never a stale per-tag verdict
                methods = ", ".join(f"{k} {v}" for k, v in sorted(c.methods.items()))
                message = (f"{svc.mode} mode; methods: {methods or 'none yet'}; "
                           f"bsms planned {svc.bsms_processed}")
                if self.db_note:
                    message += f"; {self.db_note}"
            msg.message = message
            self.pub_status.publish(msg)

        def _reference(self, out: PlanOutcome, start_time_s: float) -> Any:
            """Publish the SplineTrajectory of a verified outcome (a new trajectory_id)."""
            self._trajectory_id += 1
            ref = outcome_to_msg(out, start_time_s, self.params.scenario, self._trajectory_id)
            ref.header.stamp = self.get_clock().now().to_msg()
            self.pub_reference.publish(ref)
            return ref

        def _verdict(self, tag: str, stage: int, verdict: Verdict, cause: Cause,
                     method: Method, ref: Any | None, mass_mean_kg: float,
                     mass_stddev_kg: float, received_wall_s: float, budget_s: float,
                     reason: str) -> Any:
            """Publish one PlannerVerdict (after its reference, if any) and return it.

            received_wall_s: time.monotonic() [s] when the triggering input was received;
            budget_s: the decision's real-time budget [s], NaN: none.
            """
            msg = PlannerVerdict(
                tag_number=tag, verdict=int(verdict), cause=int(cause), method=int(method),
                stage=SplineTrajectory.STAGE_1 if stage == 1 else SplineTrajectory.STAGE_0,
                mass_mean_kg=float(mass_mean_kg), mass_stddev_kg=float(mass_stddev_kg),
                wall_budget_s=float(budget_s), reason=reason)
            if ref is not None:
                msg.trajectory_id, msg.start_time = ref.trajectory_id, ref.start_time
            msg.header.stamp = self.get_clock().now().to_msg()
            msg.wall_latency_s = time.monotonic() - received_wall_s
            msg.deadline_missed = bool(math.isfinite(budget_s)
                                       and msg.wall_latency_s > budget_s)
            self.pub_verdict.publish(msg)
            return msg

        def _report(self, out: PlanOutcome, start_time_s: float, received_wall_s: float,
                    budget_s: float) -> None:
            """Publish an outcome: its reference if verified, then its verdict; status,
            /diagnostics and the log say the same in prose (arguments: :meth:`_verdict`)."""
            p = self.params
            ref = self._reference(out, start_time_s) if out.publishes else None
            if ref is not None:
                verdict = Verdict.REFERENCE
            else:
                verdict = Verdict.NO_CORRECTION if out.stage == 1 else Verdict.MANUAL_HANDLING
            detail = (f"stage {out.stage} {out.method} ({out.knowledge}, "
                      f"{1e3 * out.latency_s:.1f} ms)")
            if out.reason:
                detail = f"{out.reason}; {detail}" if not out.publishes else \
                    f"{detail}: {out.reason}"
            text = status_text(out.tag, _VERDICT_TEXT[verdict], detail)
            msg = self._verdict(out.tag, out.stage, verdict, out.cause, Method[out.method], ref,
                                out.mass_mean, out.mass_sigma, received_wall_s, budget_s, text)
            self._answers[(out.tag, out.stage)] = _Answer(msg, ref, out, start_time_s)
            if ref is not None:
                self.pub_joint.publish(joint_trajectory_msg(
                    out.solution.trajectory, start_time_s, out.solution.input.mass.mean,
                    p.joint_trajectory_points))
            self._last_message = text
            if msg.deadline_missed:
                text_log = (f"{text} [wall latency {1e3 * msg.wall_latency_s:.0f} ms > budget "
                            f"{1e3 * budget_s:.0f} ms]")
            else:
                text_log = text
            if out.fallback or out.manual_handling or not out.publishes or msg.deadline_missed:
                self.get_logger().warning(text_log)
                self._diagnose(DiagnosticStatus.WARN, text, tag=out.tag, stage=out.stage,
                               method=out.method, reason=out.reason, cause=Cause(out.cause).name)
            else:
                self.get_logger().info(text_log)
            self._publish_status(text)

        def _answer_again(self, tag: str, start_time_s: float, received_wall_s: float) -> None:
            """A repeated AT_PICKUP of a tag answered at stage 0 (docs/lockstep.md: re-sent
            while the controller waits, and after it lost the answer): the same stage-0
            reference and verdict again, then the stage-1 ones if decided; nothing is planned
            or counted. A new stamp (real time: a new dwell) re-times the stage-0 reference
            instead (new trajectory_id, start T + dwell), still without planning."""
            first = self._answers[(tag, 0)]
            if first.reference is not None and first.outcome is not None and \
                    abs(first.start_time_s - start_time_s) > _SAME_STAMP_S:
                v = first.verdict
                ref = self._reference(first.outcome, start_time_s)
                msg = self._verdict(tag, 0, Verdict(v.verdict), Cause(v.cause), Method(v.method),
                                    ref, v.mass_mean_kg, v.mass_stddev_kg, received_wall_s,
                                    self.params.pickup_dwell_s, v.reason)
                self._answers[(tag, 0)] = _Answer(msg, ref, first.outcome, start_time_s)
                self.get_logger().info(f"tag {tag}: new pick-up dwell, stage-0 reference "
                                       f"re-timed to start {start_time_s:.3f} s")
                return
            for stage in (0, 1):
                answer = self._answers.get((tag, stage))
                if answer is not None:
                    if answer.reference is not None:
                        self.pub_reference.publish(answer.reference)
                    self.pub_verdict.publish(answer.verdict)
            self.get_logger().debug(f"tag {tag}: repeated AT_PICKUP answered again")

        # -- callbacks ----------------------------------------------------------------------
        def _on_bsm(self, msg: Any) -> None:
            note = self.service.record_bsm({
                "tag_number": msg.tag_number, "valid": msg.valid,
                "weight_known": msg.weight_known, "weight_kg": msg.weight_kg,
                "category": msg.category, "reject_reason": msg.reject_reason})
            if note.text and (self.params.scenario in (1, 2) or note.cause == Cause.OVER_LIMIT
                              or note.duplicate):
                self._diagnose(DiagnosticStatus.WARN, f"tag {msg.tag_number}: {note.text}",
                               tag=msg.tag_number)
                self.get_logger().warning(f"tag {msg.tag_number}: {note.text}")
            self._plan_awaited(msg.tag_number)

        def _on_flight(self, msg: Any) -> None:
            note = self.service.on_flight_stats(msg.mean_kg, msg.stddev_kg, msg.sample_count,
                                                msg.source or "flight_statistics")
            if note:
                self._diagnose(DiagnosticStatus.WARN, note)
                self.get_logger().warning(note)

        def _on_bag_event(self, msg: Any) -> None:
            received = time.monotonic()
            stamp = time_to_seconds(msg.stamp) or time_to_seconds(msg.header.stamp) or \
                self._now()
            tag = msg.tag_number
            p = self.params
            if msg.event == BagEvent.AT_PICKUP:
                if self.service.finished(tag):
                    self.get_logger().warning(f"AT_PICKUP for tag {tag} ignored: the bag was "
                                              "already handled")
                    return
                start = stamp + p.pickup_dwell_s
                self._pickup[tag] = start
                if (tag, 0) in self._answers:
                    self._answer_again(tag, start, received)
                    return
                if tag in self._awaiting_stage0:  # a repeat while waiting for an input
                    return
                if self._stage0_inputs_missing(tag):
                    # scenario 7: the end position is measured before t_0: give the vision
                    # node part of the pickup dwell; lockstep: wait for the bag's BSM (and
                    # vision) until they came, at most the input timeout; then plan on
                    # whatever is known
                    self._awaiting_stage0[tag] = _Awaiting(
                        received, self._give_up_at(stamp + VISION_WAIT_S, received))
                    return
                self._report(self.service.plan_stage0(tag), start, received, p.pickup_dwell_s)
            elif msg.event == BagEvent.PICKED:
                t_0 = stamp
                if p.scenario in (5, 6) and tag not in self._pending and \
                        (tag, 1) not in self._answers:
                    deadline = t_0 + p.t_1
                    self._pending[tag] = _Pending(
                        t_0, deadline, received,
                        self._give_up_at(deadline + p.watchdog_grace_s, received))
            elif msg.event in (BagEvent.DROPPED, BagEvent.MANUAL_HANDLING,
                               BagEvent.PROTECTIVE_STOP):
                self._pickup.pop(tag, None)
                self._pending.pop(tag, None)
                self._awaiting_stage0.pop(tag, None)
                self._answers.pop((tag, 0), None)
                self._answers.pop((tag, 1), None)
                self.service.forget(tag)

        def _t0(self, tag: str) -> float | None:
            pend = self._pending.get(tag)
            if pend is not None:
                return pend.t_0
            return self._pickup.get(tag)

        def _stage1(self, tag: str, received_wall_s: float, input_stamp_s: float,
                    **kwargs: Any) -> None:
            """Plan and report stage 1 for an estimate or mid-motion correction received at
            ``received_wall_s`` (time.monotonic() s), stamped ``input_stamp_s`` (ROS s)."""
            t_0 = self._t0(tag)
            if t_0 is None:
                self.get_logger().warning(f"tag {tag}: stage-1 input for a bag never at the "
                                          "pick-up ignored")
                return
            pend = self._pending.get(tag)
            if (pend is not None and pend.decided) or (tag, 1) in self._answers:
                if kwargs.get("estimate", {}).get("late"):
                    self.get_logger().warning(f"tag {tag}: stage 1 already decided, input "
                                              "ignored (estimate late: after t_0 + t_1)")
                else:
                    self.get_logger().debug(f"tag {tag}: stage 1 already decided, input "
                                            "ignored")
                return
            if pend is not None:
                pend.in_progress = True
            try:
                out = self.service.plan_stage1(tag, **kwargs)
            finally:
                if pend is not None:
                    pend.in_progress = False
            if out is None:
                return
            if pend is not None:
                if pend.decided:  # the watchdog already said "no correction"
                    self.get_logger().warning(
                        f"tag {tag}: stage-1 answer ({out.method}, {1e3 * out.latency_s:.0f} ms)"
                        " came after t_0 + t_1 + grace; not published")
                    return
                pend.decided = True
            deadline = t_0 + self.params.t_1
            self._report(out, deadline, received_wall_s, deadline - input_stamp_s)

        def _on_estimate(self, msg: Any) -> None:
            received = time.monotonic()
            if self.params.scenario != 5:
                return
            tag = msg.tag_number
            if tag not in self._pending:
                in_hand = [t for t, p in self._pending.items() if not p.decided]
                text = (f"estimate for tag {tag!r} ignored: not the bag in hand "
                        f"({', '.join(in_hand) or 'none in motion'})")
                self.get_logger().warning(text)
                self._diagnose(DiagnosticStatus.WARN, text, tag=tag, stage=1)
                return
            t_0 = self._t0(tag)
            stamp = time_to_seconds(msg.header.stamp)
            late = t_0 is not None and stamp > t_0 + self.params.t_1 + 1e-9
            self._stage1(tag, received, stamp, estimate={
                "mean_kg": msg.mean_kg, "standard_error_kg": msg.standard_error_kg,
                "valid": msg.valid, "late": late, "tag_number": tag})

        def _on_vision(self, msg: Any) -> None:
            received = time.monotonic()
            tag = msg.tag_number
            if self.service.finished(tag):
                return
            note = self.service.on_vision(tag, list(msg.joint_target), msg.reachable,
                                          msg.applies, msg.reason)
            if note:
                self._diagnose(DiagnosticStatus.WARN, f"tag {tag}: {note}", tag=tag)
            if self.params.scenario == 6 and msg.applies == EndPositionCorrection.MID_MOTION:
                self._stage1(tag, received, time_to_seconds(msg.header.stamp), correction={})
            self._plan_awaited(tag)

        def _stage0_inputs_missing(self, tag: str) -> str:
            """What the tag's stage 0 still waits for: '' (nothing), 'bsm' (lockstep: the
            controller holds sim time, so the BSM check-in sent is owed to the decision) or
            'vision correction' (scenario 7)."""
            if self.params.lockstep and not self.service.has_bsm(tag):
                return "bsm"
            if self.params.scenario == 7 and not self.service.has_correction(tag):
                return "vision correction"
            return ""

        def _plan_awaited(self, tag: str) -> None:
            """Plan a waiting stage 0 once nothing it waits for is missing."""
            if tag in self._awaiting_stage0 and not self._stage0_inputs_missing(tag):
                wait = self._awaiting_stage0.pop(tag)
                self._report(self.service.plan_stage0(tag), self._pickup[tag],
                             wait.received_wall_s, self.params.pickup_dwell_s)

        def _watchdog(self) -> None:
            """Give up owed inputs: scenario 7's vision correction (stage 0 on the nominal
            target) and the stage-1 estimate or correction (NO_CORRECTION); ROS time, or
            wall time in lockstep."""
            now = self._watch_now()
            for tag, wait in list(self._awaiting_stage0.items()):
                if now > wait.give_up_s:
                    del self._awaiting_stage0[tag]
                    self._report(self.service.plan_stage0(tag), self._pickup[tag],
                                 wait.received_wall_s, self.params.pickup_dwell_s)
            for tag, pend in list(self._pending.items()):
                if not pend.decided and now > pend.give_up_s:
                    self._no_correction(tag, pend)

        def _no_correction(self, tag: str, pend: _Pending) -> None:
            """The watchdog's stage-1 NO_CORRECTION: no input came in time."""
            p = self.params
            pend.decided = True
            what = "estimate" if p.scenario == 5 else "vision correction"
            if pend.in_progress:
                cause, reason = (Cause.NOT_FINISHED,
                                 f"stage-1 planning of the {what} not finished by t_0 + t_1")
            elif p.lockstep:
                cause, reason = (Cause.INPUT_MISSING,
                                 f"no usable {what} within {p.lockstep_input_timeout_s:g} s "
                                 "(wall) of PICKED (lockstep)")
            else:
                cause, reason = Cause.INPUT_MISSING, f"no usable {what} by t_0 + t_1"
            keep = PRINCIPLE_2 if p.scenario == 5 else "keeping the stage-0 reference"
            text = status_text(tag, VERDICT_NO_CORRECTION, f"{keep}: {reason}; stage 1")
            msg = self._verdict(tag, 1, Verdict.NO_CORRECTION, cause,
                                Method.FALLBACK_REFERENCE, None, math.nan, math.nan,
                                pend.picked_wall_s, math.nan, text)
            self._answers[(tag, 1)] = _Answer(msg)
            self.service.counters.fallbacks += 1
            self._last_message = text
            self.get_logger().warning(text)
            self._diagnose(DiagnosticStatus.WARN, text, tag=tag, stage=1, cause=cause.name)
            self._publish_status(text)

        def _on_plan(self, request: Any, response: Any) -> Any:
            out = self.service.plan_request(
                scenario=int(request.scenario), stage=int(request.stage),
                mass_mean_kg=float(request.mass_mean_kg),
                mass_stddev_kg=float(request.mass_stddev_kg),
                distribution=int(request.distribution),
                target_joint_angles=list(request.target_joint_angles),
                start_time_s=float(request.start_time_s),
                start_state_theta=list(request.start_state_theta),
                start_state_thetadot=list(request.start_state_thetadot),
                start_path_parameter=float(request.start_path_parameter),
                start_beta=float(request.start_beta))
            response.success = out.publishes
            if out.publishes:
                self._trajectory_id += 1
                response.trajectory = outcome_to_msg(out, float(request.start_time_s),
                                                     int(request.scenario), self._trajectory_id)
                response.trajectory.header.stamp = self.get_clock().now().to_msg()
                response.message = (f"{out.method}: verified, t_f - t_j "
                                    f"{out.solution.duration:.4f} s, "
                                    f"{1e3 * out.latency_s:.1f} ms"
                                    + (f"; {out.reason}" if out.reason else ""))
            else:
                response.message = out.reason
                self._diagnose(DiagnosticStatus.WARN, f"plan request refused: {out.reason}")
            return response

    _NODE_CLASS = _PlannerNode
    return _NODE_CLASS


def main(args: list[str] | None = None) -> int:
    """Console script ``aostp_planner_node`` (exit 2 with one line on a refused start).

    A SingleThreadedExecutor (see the module docstring); start, signals and shutdown as
    every node of the cell (:func:`aostp_common.node_params.run_node`).
    """
    from aostp_common.node_params import run_node

    return run_node("aostp_planner_node", PlannerNode, args=args, refusals=(StartupError,))


if __name__ == "__main__":
    sys.exit(main())
