"""The typed vocabulary the cell's nodes talk in: methods, planner verdicts, readiness, outcomes.

Plain ``IntEnum`` classes without ROS imports, equal value for value to the constants of the
``aostp_msgs`` messages (``SplineTrajectory`` methods, ``PlannerVerdict``, ``NodeReady``,
``CycleReport``; tests/aostp_common/test_verdicts.py checks every one). Nodes fill and read
the typed message fields with these; prose (``reason``, ``PlannerStatus.message``) is for
people and is never parsed. The lockstep protocol that uses them is described in
docs/lockstep.md.
"""

from __future__ import annotations

from enum import IntEnum


class Method(IntEnum):
    """How a trajectory was obtained (``SplineTrajectory.ORDER0`` ...)."""

    ORDER0 = 0
    ORDER1 = 1
    SOLVE = 2
    FALLBACK_KEEP_PREVIOUS = 3
    FALLBACK_REFERENCE = 4
    NEIGHBOUR = 5
    APPROXIMATE_IN_SINGULARITY = 6
    CACHED_SOLVE = 7


def method_name(value: int) -> str:
    """``Method`` name of a message's method field; the number itself if unknown."""
    try:
        return Method(int(value)).name
    except ValueError:
        return str(value)


class Verdict(IntEnum):
    """``PlannerVerdict.verdict``: what the planner decided for one bag and stage."""

    REFERENCE = 0
    NO_CORRECTION = 1
    MANUAL_HANDLING = 2
    REFUSED = 3


class Cause(IntEnum):
    """``PlannerVerdict.cause``: why an answer is not the scenario's normal one."""

    NONE = 0
    OVER_LIMIT = 1
    INPUT_REJECTED = 2
    INPUT_MISSING = 3
    INPUT_LATE = 4
    NO_VERIFIED_ANSWER = 5
    NOT_FINISHED = 6


class NodeState(IntEnum):
    """``NodeReady.state``."""

    STARTING = 0
    READY = 1
    STOPPING = 2


class ManualCause(IntEnum):
    """``CycleReport.manual_cause``: why a bag went to manual handling (NONE: it moved)."""

    NONE = 0
    OVER_LIMIT = 1
    PLANNER_REFUSED = 2
    NO_REFERENCE = 3
    REFERENCE_REJECTED = 4
    PROTECTIVE_STOP = 5
    DEADLINE_MISSED = 6


class Stage1Outcome(IntEnum):
    """``CycleReport.stage1_outcome``: what happened at t_1 (scenarios 5, 6)."""

    NONE = 0
    APPLIED = 1
    NO_CORRECTION = 2
    LATE = 3
    REJECTED = 4
    DEADLINE_MISSED = 5
    NODE_RESTARTED = 6


class MassInformation(IntEnum):
    """``PlannerVerdict.mass_information``: what an answer knew about the bag's mass
    (dissertation section 2.3.4, Table 2.1: what is known when)."""

    PRIOR = 0
    BSM_EARLY = 1
    BSM_AT_PICKUP = 2
    FLIGHT_DISTRIBUTION = 3
    FLIGHT_STATISTICS = 4
    ESTIMATE = 5
    SERVICE_REQUEST = 6


class TargetInformation(IntEnum):
    """``PlannerVerdict.target_information``: where an answer's end position came from
    (section 2.3.4, Table 2.2)."""

    NOMINAL = 0
    VISION_BEFORE_T0 = 1
    VISION_MID_MOTION = 2
    REQUEST = 3


class VisionApplies(IntEnum):
    """``EndPositionCorrection.applies``: when the vision system measured and whether the
    free place moved (CONFIRMED_*: measured, no correction)."""

    BEFORE_START = 0
    MID_MOTION = 1
    CONFIRMED_BEFORE_START = 2
    CONFIRMED_MID_MOTION = 3

    @property
    def corrects(self) -> bool:
        """Whether the message carries a new end position."""
        return self in (VisionApplies.BEFORE_START, VisionApplies.MID_MOTION)

    @property
    def stage(self) -> int:
        """The stage the measurement belongs to: 0 before t_0, 1 between t_0 and t_1."""
        return 0 if self in (VisionApplies.BEFORE_START,
                             VisionApplies.CONFIRMED_BEFORE_START) else 1


#: Outcomes that mean the *system* was late (a failure of the run unless a fault caused it).
LATE_MANUAL_CAUSES = frozenset({ManualCause.NO_REFERENCE})
LATE_STAGE1_OUTCOMES = frozenset({Stage1Outcome.LATE})

#: Prefixes of the message constants each enum mirrors (``CycleReport.CAUSE_NONE`` ...).
MESSAGE_CONSTANTS: dict[type[IntEnum], tuple[str, str]] = {
    Method: ("SplineTrajectory", ""),
    Verdict: ("PlannerVerdict", ""),
    Cause: ("PlannerVerdict", "CAUSE_"),
    NodeState: ("NodeReady", ""),
    ManualCause: ("CycleReport", "CAUSE_"),
    Stage1Outcome: ("CycleReport", "STAGE1_"),
    MassInformation: ("PlannerVerdict", "MASS_"),
    TargetInformation: ("PlannerVerdict", "TARGET_"),
    VisionApplies: ("EndPositionCorrection", ""),
}
