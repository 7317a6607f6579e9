"""The seven scenarios of the cell as data: what is known when, what triggers a stage 1, which
database answers, which fallback principle applies (pure Python, no ROS).

Dissertation section 2.3.4 (Tables 2.1 and 2.2; described further in 2.4.5): scenarios 1-5
differ in what is known about the bag's weight and when, scenarios 6 and 7 are the emergency
procedures for an inaccurate end position measured by a vision system. The databases are
those of section 8.1 (8.1.1-8.1.5; ``aostp_planner/config/grids.yaml``), the fallback
principles those of section 8.3.6 as the database issue states them (section 3):

* principle 1: no verified database answer before the bag moves -> solve online (warm);
* principle 2: no verified stage-1 answer -> keep theta_0R (the robust prior reference);
* principle 3: no verified answer for new flight statistics -> keep the previous trajectory.

===  ==========================================  ==================  =====================
 #   known at stage 0 (Table 2.1 / 2.2)           stage 1 (at t_1)    database, fallback
===  ==========================================  ==================  =====================
 1   the bag's BSM weight, long before loading   -                   - (a failed solve:
                                                                     theta_0R)
 2   the bag's BSM weight, at the pick-up        -                   DB 2, principle 1
 3   the flight's distribution (early)           -                   - (theta_0R)
 4   running flight statistics (check-in data)   -                   DB 4, principle 3
 5   the categories' prior (theta_0R)            mass estimate       DB 5, principle 2
 6   the prior, nominal end point                vision correction   DB 6, keep stage 0
 7   the prior, end point by vision before t_0   -                   DB 7, principle 1
===  ==========================================  ==================  =====================

Every component that branches on the scenario (planner service and node, launcher, cell
runtime, controller, vision node) reads a field of :data:`SCENARIOS` instead of comparing
numbers.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class MassKnowledge(Enum):
    """What the planner knows about the bag's mass when it plans stage 0."""

    BSM_WEIGHT_EARLY = "the bag's weight from its BSM, known long before loading"
    BSM_WEIGHT_AT_PICKUP = "the bag's weight from its BSM, known shortly before the pick-up"
    FLIGHT_DISTRIBUTION = "mean and standard deviation of the flight (else the category prior)"
    RUNNING_FLIGHT_STATISTICS = "running mean and standard deviation from the check-in data"
    CATEGORY_PRIOR = "the categories' prior only (theta_0R, 7.5/2.5 kg)"
    PER_BAG = ("per bag, what its BSM and the flight's check-in data say (weight early, at "
               "the pick-up, running statistics, or nothing: the estimate at t_1)")


class VisionCorrection(Enum):
    """When the vision system measures the end position (section 2.3.4, Table 2.2)."""

    NONE = "no vision system: the nominal end point"
    BEFORE_T0 = "before the motion (at the pick-up, before t_0)"
    MID_MOTION = "during the motion (between t_0 and t_1)"
    PER_BAG = ("every bag measured twice, at the pick-up and during the motion; each "
               "measurement a correction or a confirmation")


class Stage1Trigger(Enum):
    """What starts a stage-1 correction at t_1 = t_0 + t_1 (none: stage 0 runs to the end)."""

    NONE = "none"
    MASS_ESTIMATE = "the estimator's mass estimate at t_1"
    VISION_CORRECTION = "the vision system's mid-motion end-point correction"
    PER_BAG = "per bag: the estimate (stage 0 on the prior) and the mid-motion measurement"


class Fallback(Enum):
    """What a bag gets when the scenario's normal answer (lookup or solve) has none verified."""

    THETA_0R = "theta_0R: the robust reference on the category prior"
    SOLVE = "principle 1: solve online (warm), the bag is not moving yet"
    KEEP_THETA_0R = "principle 2: keep theta_0R (no stage 1)"
    KEEP_PREVIOUS = "principle 3: keep the previous stage-0 trajectory"
    KEEP_STAGE0 = "keep the stage-0 reference (no stage 1)"


@dataclass(frozen=True)
class Scenario:
    """One scenario: what is known when and how the cell plans for it.

    ``stage0_database`` / ``stage1_database``: the database (DB id, the grid's number in
    grids.yaml) that answers stage 0 / stage 1, None: the stage is solved. ``fallback``: the
    principle when that answer (or the solve) is not verified. ``wait_for_all_bsms``: the
    launcher waits until the planner has read (scenario 1: planned) every BSM of the flight
    before the first bag, so that what the planner knows at a pick-up does not depend on how
    fast the nodes started (docs/lockstep.md). ``report_knowledge`` /
    ``report_knowledge_stage1``: the ``CycleReport.knowledge`` of a bag moved on its stage-0 /
    applied stage-1 reference.
    """

    number: int
    title: str
    mass_knowledge: MassKnowledge
    vision: VisionCorrection
    stage1_trigger: Stage1Trigger
    stage0_database: int | None
    stage1_database: int | None
    fallback: Fallback
    wait_for_all_bsms: bool
    report_knowledge: str
    report_knowledge_stage1: str = ""
    #: Every database the scenario's planner loads (default: its one database, if any).
    databases: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        if not self.databases and self.database is not None:
            object.__setattr__(self, "databases", (self.database,))
        if self.per_bag != (self.stage1_trigger is Stage1Trigger.PER_BAG
                            and self.vision is VisionCorrection.PER_BAG):
            raise ValueError(f"scenario {self.number}: per-bag knowledge, vision and stage-1 "
                             "trigger come together")
        if not self.per_bag and (self.stage1_trigger is Stage1Trigger.VISION_CORRECTION) != (
                self.vision is VisionCorrection.MID_MOTION):
            raise ValueError(f"scenario {self.number}: a mid-motion vision correction is the "
                             "stage-1 trigger, and only it")
        if self.stage1_database is not None and not self.has_stage1:
            raise ValueError(f"scenario {self.number}: a stage-1 database without stage 1")
        if self.stage0_database is not None and self.stage1_database is not None:
            raise ValueError(f"scenario {self.number}: one database per scenario")

    # -- derived ---------------------------------------------------------------------------------
    @property
    def per_bag(self) -> bool:
        """Whether each bag is planned from what is known about it (the mixed flight)."""
        return self.mass_knowledge is MassKnowledge.PER_BAG

    @property
    def has_stage1(self) -> bool:
        """Whether a stage-1 correction is planned at t_1 (the bag expects one)."""
        return self.stage1_trigger is not Stage1Trigger.NONE

    @property
    def database(self) -> int | None:
        """The scenario's database (stage 0 or stage 1), None: solved online."""
        return self.stage0_database if self.stage0_database is not None else \
            self.stage1_database

    @property
    def needs_vision(self) -> bool:
        """Whether the vision node runs (and the planner needs its corrections)."""
        return self.vision is not VisionCorrection.NONE

    @property
    def needs_mass_estimate(self) -> bool:
        """Whether the planner needs the estimator's per-bag mass estimates."""
        return self.stage1_trigger in (Stage1Trigger.MASS_ESTIMATE, Stage1Trigger.PER_BAG)

    @property
    def stage0_waits_for_vision(self) -> bool:
        """Whether stage 0 waits for the bag's vision measurement (end point before t_0)."""
        return self.vision in (VisionCorrection.BEFORE_T0, VisionCorrection.PER_BAG)

    @property
    def stage1_waits_for_vision(self) -> bool:
        """Whether stage 1 waits for the bag's mid-motion vision measurement."""
        return self.vision in (VisionCorrection.MID_MOTION, VisionCorrection.PER_BAG)

    @property
    def uses_bsm_weight(self) -> bool:
        """Whether stage 0 plans on the bag's own BSM weight (where the BSM has one)."""
        return self.mass_knowledge in (MassKnowledge.BSM_WEIGHT_EARLY,
                                       MassKnowledge.BSM_WEIGHT_AT_PICKUP,
                                       MassKnowledge.PER_BAG)

    @property
    def solves_at_bsm(self) -> bool:
        """Whether a weighed bag is solved when its BSM arrives (known early)."""
        return self.mass_knowledge in (MassKnowledge.BSM_WEIGHT_EARLY, MassKnowledge.PER_BAG)

    @property
    def solves_at_flight_stats(self) -> bool:
        """Whether the robust stage 0 is solved when new flight statistics arrive."""
        return self.mass_knowledge is MassKnowledge.FLIGHT_DISTRIBUTION

    @property
    def stage1_input_roles(self) -> tuple[str, ...]:
        """The launcher roles of the nodes whose inputs stage 1 needs (empty: no stage 1)."""
        return {Stage1Trigger.MASS_ESTIMATE: ("estimator",),
                Stage1Trigger.VISION_CORRECTION: ("vision",),
                Stage1Trigger.PER_BAG: ("estimator", "vision")}.get(self.stage1_trigger, ())


_TABLE = (
    Scenario(1, "BSM weight, known early", MassKnowledge.BSM_WEIGHT_EARLY,
             VisionCorrection.NONE, Stage1Trigger.NONE, None, None, Fallback.THETA_0R,
             wait_for_all_bsms=True, report_knowledge="bsm weight (early)"),
    Scenario(2, "BSM weight, known late (at the pick-up)", MassKnowledge.BSM_WEIGHT_AT_PICKUP,
             VisionCorrection.NONE, Stage1Trigger.NONE, 2, None, Fallback.SOLVE,
             wait_for_all_bsms=False, report_knowledge="bsm weight (late)"),
    Scenario(3, "flight distribution, known early", MassKnowledge.FLIGHT_DISTRIBUTION,
             VisionCorrection.NONE, Stage1Trigger.NONE, None, None, Fallback.THETA_0R,
             wait_for_all_bsms=True, report_knowledge="flight statistics"),
    Scenario(4, "running flight statistics from the check-in data",
             MassKnowledge.RUNNING_FLIGHT_STATISTICS, VisionCorrection.NONE, Stage1Trigger.NONE,
             4, None, Fallback.KEEP_PREVIOUS, wait_for_all_bsms=True,
             report_knowledge="running flight statistics"),
    Scenario(5, "no bag data: the robot estimates the mass by t_1",
             MassKnowledge.CATEGORY_PRIOR, VisionCorrection.NONE, Stage1Trigger.MASS_ESTIMATE,
             None, 5, Fallback.KEEP_THETA_0R, wait_for_all_bsms=False,
             report_knowledge="prior (robust theta_0R)",
             report_knowledge_stage1="estimate at t_1"),
    Scenario(6, "end point corrected by vision between t_0 and t_1",
             MassKnowledge.CATEGORY_PRIOR, VisionCorrection.MID_MOTION,
             Stage1Trigger.VISION_CORRECTION, None, 6, Fallback.KEEP_STAGE0,
             wait_for_all_bsms=False, report_knowledge="nominal end position",
             report_knowledge_stage1="vision correction at t_1"),
    Scenario(7, "end point corrected by vision before t_0", MassKnowledge.CATEGORY_PRIOR,
             VisionCorrection.BEFORE_T0, Stage1Trigger.NONE, 7, None, Fallback.SOLVE,
             wait_for_all_bsms=False, report_knowledge="vision correction before t_0"),
    # The mixed flight (spec section 1.4: the scenarios compose): each bag from what is known
    # about it at that moment - weight early (1), at the pick-up (2, DB 2), running flight
    # statistics (4, DB 4), nothing (5, DB 5 at t_1); vision before t_0 (7, DB 7) and during
    # the motion (6, DB 6) for any of them (aostp_planner/scenario_policies.py MixedFlight).
    Scenario(8, "mixed flight: every bag from what is known about it", MassKnowledge.PER_BAG,
             VisionCorrection.PER_BAG, Stage1Trigger.PER_BAG, None, None, Fallback.SOLVE,
             wait_for_all_bsms=True, report_knowledge="per bag",
             report_knowledge_stage1="per bag", databases=(2, 4, 5, 6, 7)),
)

SCENARIOS: dict[int, Scenario] = {s.number: s for s in _TABLE}
"""Scenario number -> :class:`Scenario`, 1..8."""

SCENARIO_RANGE: tuple[int, int] = (min(SCENARIOS), max(SCENARIOS))
"""The first and last scenario number (node parameter ranges, CLI choices)."""
SCENARIO_TEXT = f"{SCENARIO_RANGE[0]}..{SCENARIO_RANGE[1]}"


def scenario(number: int) -> Scenario:
    """The :class:`Scenario` of a number; ValueError names the valid ones."""
    try:
        return SCENARIOS[number]
    except (KeyError, TypeError):
        raise ValueError(f"scenario must be one of {SCENARIO_TEXT}, got {number!r}") from None


def database_scenarios() -> tuple[int, ...]:
    """The scenarios with a database, in order."""
    return tuple(s.number for s in _TABLE if s.database is not None)
