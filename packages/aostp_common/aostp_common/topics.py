"""Topic names and QoS profiles of the baggage cell: the one table every node imports.

Plain constants plus functions returning fresh ``rclpy.qos.QoSProfile`` objects (rclpy is
imported lazily inside the functions, so this module imports without ROS). It lives in
``aostp_common``, below every node package (docs/architecture.md); the check-in, vision,
controller, estimator and planner nodes, the recorder and the launcher all take their names
and QoS from here.

QoS: R = reliable, TL = transient local, V = volatile; depth = keep last N.

    topic                       type (publisher -> subscribers)                          QoS
    /cell/bsm                   BaggageSourceMessage (check-in -> planner, estimator)    R TL 1000
    /sim/bag_truth              BagTruth (check-in -> controller; sim only)              R TL 1000
    /cell/bag_event             BagEvent (controller -> planner, estimator, vision)      R V 100
    /cell/flight_stats          MassDistribution (estimator -> planner)                  R TL 1
    /vision/end_position        EndPositionCorrection (vision -> planner)                R V 10
    /r3/joint_states            sensor_msgs/JointState (controller -> estimator)         R V 1000
    /estimator/mass             MassEstimate (estimator -> planner)                      R V 10
    /planner/reference          SplineTrajectory (planner -> controller)                 R TL 10
    /planner/return_reference   SplineTrajectory, STAGE_RETURN (planner -> controller)   R TL 1
    /planner/joint_trajectory   trajectory_msgs/JointTrajectory (planner -> tools)       R TL 1
    /planner/status             PlannerStatus (planner -> controller, tools)             R V 10
    /planner/verdict            PlannerVerdict (planner -> controller, launcher)         R V 100
    /cell/node_ready            NodeReady (every node -> controller, launcher)           R TL 1 (**)
    /cell/cycle_report          CycleReport (controller -> launcher, recorder)           R TL 1000
    /clock                      rosgraph_msgs/Clock (controller, sim time -> all)        R V 1 (*)
    /diagnostics                diagnostic_msgs/DiagnosticArray (all nodes)              R V 100
    /planner/plan (service)     PlanTrajectory (planner)                                 default

(*) rclpy's own /clock subscription (the time source) is best effort, depth 1: it matches.
(**) each writer keeps its latest announcement for late joiners; readers keep 100 (many nodes
share the topic).

/planner/reference carries one message per (tag_number, stage); with transient local and
depth 10 a controller that (re)joins gets the last few and must match tag and stage itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rclpy.qos import QoSProfile

# -- names --------------------------------------------------------------------------------------
BSM = "/cell/bsm"
BAG_TRUTH = "/sim/bag_truth"
BAG_EVENT = "/cell/bag_event"
FLIGHT_STATS = "/cell/flight_stats"
END_POSITION = "/vision/end_position"
JOINT_STATES = "/r3/joint_states"
MASS_ESTIMATE = "/estimator/mass"
REFERENCE = "/planner/reference"
RETURN_REFERENCE = "/planner/return_reference"
JOINT_TRAJECTORY = "/planner/joint_trajectory"
PLANNER_STATUS = "/planner/status"
PLANNER_VERDICT = "/planner/verdict"
NODE_READY = "/cell/node_ready"
CYCLE_REPORT = "/cell/cycle_report"
CLOCK = "/clock"
DIAGNOSTICS = "/diagnostics"
PLAN_SERVICE = "/planner/plan"

# -- depths ---------------------------------------------------------------------------------------
BSM_DEPTH = 1000
BAG_TRUTH_DEPTH = 1000
BAG_EVENT_DEPTH = 100
FLIGHT_STATS_DEPTH = 1
END_POSITION_DEPTH = 10
JOINT_STATES_DEPTH = 1000  # several seconds at 250 Hz: a busy subscriber catches up, no drops
MASS_ESTIMATE_DEPTH = 10
REFERENCE_DEPTH = 10
JOINT_TRAJECTORY_DEPTH = 1
PLANNER_STATUS_DEPTH = 10
PLANNER_VERDICT_DEPTH = 100
NODE_READY_WRITER_DEPTH = 1
NODE_READY_READER_DEPTH = 100
CYCLE_REPORT_DEPTH = 1000
CLOCK_DEPTH = 1
DIAGNOSTICS_DEPTH = 100

JOINT_NAMES = ("joint_1", "joint_2", "joint_3")
"""sensor_msgs/JointState names of the MANUTEC r3's three main axes, in order."""


def _profile(depth: int, *, latched: bool) -> QoSProfile:
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


def bsm_qos() -> QoSProfile:
    """/cell/bsm: reliable, transient local, depth 1000 (a late joiner gets the flight)."""
    return _profile(BSM_DEPTH, latched=True)


def bag_truth_qos() -> QoSProfile:
    """/sim/bag_truth: reliable, transient local, depth 1000 (sim-only ground truth)."""
    return _profile(BAG_TRUTH_DEPTH, latched=True)


def bag_event_qos() -> QoSProfile:
    """/cell/bag_event: reliable, volatile, depth 100."""
    return _profile(BAG_EVENT_DEPTH, latched=False)


def flight_stats_qos() -> QoSProfile:
    """/cell/flight_stats: reliable, transient local, depth 1 (the latest distribution)."""
    return _profile(FLIGHT_STATS_DEPTH, latched=True)


def end_position_qos() -> QoSProfile:
    """/vision/end_position: reliable, volatile, depth 10."""
    return _profile(END_POSITION_DEPTH, latched=False)


def joint_states_qos() -> QoSProfile:
    """/r3/joint_states: reliable, volatile, keep last 1000 (>= 250 Hz sim time)."""
    return _profile(JOINT_STATES_DEPTH, latched=False)


def mass_estimate_qos() -> QoSProfile:
    """/estimator/mass: reliable, volatile, depth 10."""
    return _profile(MASS_ESTIMATE_DEPTH, latched=False)


def reference_qos() -> QoSProfile:
    """/planner/reference: reliable, transient local, depth 10 (one message per tag, stage)."""
    return _profile(REFERENCE_DEPTH, latched=True)


def return_reference_qos() -> QoSProfile:
    """/planner/return_reference: reliable, transient local, depth 1 (the one return motion,
    kept for a controller that starts or restarts later)."""
    return _profile(1, latched=True)


def joint_trajectory_qos() -> QoSProfile:
    """/planner/joint_trajectory: reliable, transient local, depth 1."""
    return _profile(JOINT_TRAJECTORY_DEPTH, latched=True)


def planner_status_qos() -> QoSProfile:
    """/planner/status: reliable, volatile, depth 10."""
    return _profile(PLANNER_STATUS_DEPTH, latched=False)


def planner_verdict_qos() -> QoSProfile:
    """/planner/verdict: reliable, volatile, depth 100 (a lost one is re-requested)."""
    return _profile(PLANNER_VERDICT_DEPTH, latched=False)


def node_ready_writer_qos() -> QoSProfile:
    """/cell/node_ready publisher: reliable, transient local, depth 1 (its latest state)."""
    return _profile(NODE_READY_WRITER_DEPTH, latched=True)


def node_ready_reader_qos() -> QoSProfile:
    """/cell/node_ready subscription: reliable, transient local, depth 100 (many writers)."""
    return _profile(NODE_READY_READER_DEPTH, latched=True)


def cycle_report_qos() -> QoSProfile:
    """/cell/cycle_report: reliable, transient local, depth 1000 (every bag of a run)."""
    return _profile(CYCLE_REPORT_DEPTH, latched=True)


def clock_qos() -> QoSProfile:
    """/clock publisher: reliable, volatile, depth 1. rclpy's own /clock subscription (the
    time source) is best effort depth 1, which matches a reliable publisher."""
    return _profile(CLOCK_DEPTH, latched=False)


def diagnostics_qos() -> QoSProfile:
    """/diagnostics: reliable, volatile, depth 100."""
    return _profile(DIAGNOSTICS_DEPTH, latched=False)
