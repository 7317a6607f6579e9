"""Topic names and QoS profiles of the baggage cell: the one table every node imports.

Plain constants plus functions returning fresh ``rclpy.qos.QoSProfile`` objects (rclpy is
imported lazily inside the functions, so this module imports without ROS). It lives in
``aostp_common``, below every node package (docs/architecture.md); the check-in, vision,
controller, estimator and planner nodes, the recorder and the launcher all take their names
and QoS from here.

Names are relative, so a cell started in a namespace (``aostp cell --namespace cellA``, or
``--ros-args -r __ns:=/cellA``) has all its topics under ``/cellA/`` and several cells share one
DDS domain; in the root namespace they resolve to the absolute names below, as before. What
stays absolute (:data:`ABSOLUTE_NAMES`) and why:

- ``/diagnostics``: by convention one bus for a site (an aggregator listens there); every
  status's ``name`` starts with its node's namespace (``cellA/aostp_planner``), so two cells'
  statuses stay apart (:mod:`aostp_common.diagnostics`).
- ``/clock`` is *not* absolute: in sim time each cell's controller drives its own clock, so it
  publishes the relative ``clock``. rclpy's time source always subscribes ``/clock``; every
  node of a cell therefore gets the remap :data:`CLOCK_REMAP` (``-r /clock:=clock``, resolved
  in the node's namespace; the identity in the root namespace).
- ROS's own ``/rosout`` and ``/parameter_events`` (not in this table) stay global; a
  namespaced recorder does not record them.

:func:`qualified` gives a name's fully qualified form in a namespace (what a recording of that
namespace holds); :func:`namespace` checks and normalises a namespace given by a user.

QoS: R = reliable, TL = transient local, V = volatile; depth = keep last N. Names as resolved
in the root namespace (``NS/`` in front of every one but /diagnostics in namespace NS):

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
    /recorder/progress          rosgraph_msgs/Clock (recorder -> controller, sim time)   R V 1 (***)
    /diagnostics (absolute)     diagnostic_msgs/DiagnosticArray (all nodes)              R V 100
    /planner/plan (service)     PlanTrajectory (planner)                                 default

(*) rclpy's own /clock subscription (the time source) is best effort, depth 1: it matches.
(**) each writer keeps its latest announcement for late joiners; readers keep 100 (many nodes
share the topic).
(***) the header stamp of the newest /r3/joint_states sample the recorder has written; a lockstep
controller keeps sim time close to it (docs/lockstep.md) so the recorder's queue cannot overflow.

/planner/reference carries one message per (tag_number, stage); with transient local and
depth 10 a controller that (re)joins gets the last few and must match tag and stage itself.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rclpy.qos import QoSProfile

# -- names --------------------------------------------------------------------------------------
# Relative: a node resolves them in its namespace (``/cell/bsm`` in the root namespace, as
# before; ``/cellA/cell/bsm`` under ``-r __ns:=/cellA``). None is private (``~/``): every
# topic of the table connects two or more nodes of one cell.
BSM = "cell/bsm"
BAG_TRUTH = "sim/bag_truth"
BAG_EVENT = "cell/bag_event"
FLIGHT_STATS = "cell/flight_stats"
END_POSITION = "vision/end_position"
JOINT_STATES = "r3/joint_states"
MASS_ESTIMATE = "estimator/mass"
REFERENCE = "planner/reference"
RETURN_REFERENCE = "planner/return_reference"
JOINT_TRAJECTORY = "planner/joint_trajectory"
PLANNER_STATUS = "planner/status"
PLANNER_VERDICT = "planner/verdict"
NODE_READY = "cell/node_ready"
CYCLE_REPORT = "cell/cycle_report"
CLOCK = "clock"
"""Relative: each sim-time cell's controller drives its own clock. rclpy's time source
subscribes the absolute ``/clock``; :data:`CLOCK_REMAP` points it at this one."""
RECORDER_PROGRESS = "recorder/progress"
"""The recorder's progress on /r3/joint_states (see the table's note (***)); not recorded."""
DIAGNOSTICS = "/diagnostics"
"""Absolute: by convention one bus for a whole site; each status names its node's namespace
(:mod:`aostp_common.diagnostics`)."""
PLAN_SERVICE = "planner/plan"

ABSOLUTE_NAMES = (DIAGNOSTICS,)
"""The table's names that stay absolute (the same topic for every cell)."""
CLOCK_REMAP = ("/clock", CLOCK)
"""``-r /clock:=clock``: every node's time source (rclpy subscribes ``/clock``) follows the
clock of its own namespace; in the root namespace it is the identity."""

# -- depths ---------------------------------------------------------------------------------------
BSM_DEPTH = 1000
BAG_TRUTH_DEPTH = 1000
BAG_EVENT_DEPTH = 100
FLIGHT_STATS_DEPTH = 1
END_POSITION_DEPTH = 10
JOINT_STATES_DEPTH = 1000  # several seconds at 250 Hz: a busy subscriber catches up, no drops
MASS_ESTIMATE_DEPTH = 10
REFERENCE_DEPTH = 10
RETURN_REFERENCE_DEPTH = 10  # a bag's return from its target, then the nominal one again
JOINT_TRAJECTORY_DEPTH = 1
PLANNER_STATUS_DEPTH = 10
PLANNER_VERDICT_DEPTH = 100
NODE_READY_WRITER_DEPTH = 1
NODE_READY_READER_DEPTH = 100
CYCLE_REPORT_DEPTH = 1000
CLOCK_DEPTH = 1
RECORDER_PROGRESS_DEPTH = 1
DIAGNOSTICS_DEPTH = 100

JOINT_NAMES = ("joint_1", "joint_2", "joint_3")
"""sensor_msgs/JointState names of the MANUTEC r3's three main axes, in order."""


_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def namespace(text: str) -> str:
    """A ROS namespace from user input: ``"cellA"``, ``"/cellA"`` or ``"/site/cellA/"`` ->
    ``"/cellA"``, ``"/site/cellA"``; ``""`` or ``"/"`` -> ``"/"`` (the root). ValueError
    naming the rule for anything else (tokens of letters, digits and ``_``, not starting with a
    digit, no ``__``: the rules of rcl's namespace validation)."""
    body = text.strip().strip("/")
    tokens = body.split("/") if body else []
    for token in tokens:
        if not _TOKEN.fullmatch(token) or "__" in token:
            raise ValueError(f"namespace {text!r}: each part must be letters, digits and _, "
                             f"not start with a digit and hold no '__' (got {token!r})")
    return "/" + "/".join(tokens)


def qualified(name: str, ns: str = "/") -> str:
    """The fully qualified form of table name ``name`` for a node in namespace ``ns``: an
    absolute name as it is, a relative one below ``ns`` (``qualified(BSM)`` = "/cell/bsm",
    ``qualified(BSM, "/cellA")`` = "/cellA/cell/bsm"). Private (``~/``) names are refused
    (ValueError): they need a node name, and the table has none."""
    if name.startswith("/"):
        return name
    if name.startswith("~"):
        raise ValueError(f"{name!r} is private: qualify it with its node's name")
    root = namespace(ns)
    return f"{root.rstrip('/')}/{name}"


def root_name(full: str, ns: str) -> str:
    """The inverse of :func:`qualified` for a recording of namespace ``ns``: a fully qualified
    name below ``ns`` as the same topic is named in the root namespace
    (``"/cellA/cell/bsm"`` -> ``"/cell/bsm"``); any other name (``/diagnostics``, another
    namespace's) as it is."""
    prefix = namespace(ns).rstrip("/") + "/"
    return "/" + full[len(prefix):] if prefix != "/" and full.startswith(prefix) else full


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
    """/planner/return_reference: reliable, transient local, depth 10: the nominal return
    motion (kept for a controller that starts or restarts later) and a bag's return from its
    corrected target, each followed by the nominal one again (depth 1 would let the second
    replace the first before a busy reader took it)."""
    return _profile(RETURN_REFERENCE_DEPTH, latched=True)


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


def recorder_progress_qos() -> QoSProfile:
    """/recorder/progress: reliable, volatile, depth 1 (only the newest stamp matters)."""
    return _profile(RECORDER_PROGRESS_DEPTH, latched=False)


def diagnostics_qos() -> QoSProfile:
    """/diagnostics: reliable, volatile, depth 100."""
    return _profile(DIAGNOSTICS_DEPTH, latched=False)
