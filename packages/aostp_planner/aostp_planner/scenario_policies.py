"""One small policy per scenario: how stage 0 (and stage 1 where the scenario has a trigger) is
answered from what is known (no ROS).

A policy works against the narrow :class:`PlanningContext` of the planner service (lookup,
solve, the early/robust solves and their caches, the reference and keep outcomes); it is
chosen from :data:`POLICIES` by the scenario number. What each scenario knows when, which
database it uses and which fallback principle applies is the scenario table
(:mod:`aostp_common.scenarios`, dissertation section 2.3.4, Tables 2.1 and 2.2; databases
section 8.1; principles section 8.3.6). The policies are called under the service's lock;
the service stamps the latency and verifies every answer once more.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Protocol

from aostp_common.scenarios import SCENARIOS, Scenario
from aostp_common.verdicts import Cause, MassInformation, TargetInformation, VisionApplies
from aostp_planner.inputs import (
    FlightDistribution,
    LookupQuery,
    MassEstimateInput,
    ServiceLimits,
    finite,
)
from aostp_planner.mass_model import MassModel
from aostp_planner.outcomes import BagRecord, PlanOutcome
from aostp_planner.problem import PlanningInput, StartState
from aostp_planner.solve import Solution


@dataclass(frozen=True)
class LookupAnswer:
    """What the scenario's database said: the method name (None: the lookup itself failed),
    the solution if any, whether it verified, and why not (``error``)."""

    method: str | None
    solution: Solution | None
    verified: bool
    error: str = ""

    @property
    def usable(self) -> bool:
        """A verified answer to use."""
        return self.solution is not None and self.verified


class PlanningContext(Protocol):
    """What a policy may use of the planner service."""

    prior: MassModel
    theta_0r: Solution
    theta_f_nominal: tuple[float, float, float]
    flight: FlightDistribution
    previous_stage0: Solution | None
    stage1_seeds: list[Solution]
    limits: ServiceLimits

    @property
    def has_database(self) -> bool: ...

    def mass(self, mean: float, sigma: float) -> MassModel: ...

    def lookup(self, query: LookupQuery, previous: Solution | None = None,
               start: StartState | None = None, db: int | None = None) -> LookupAnswer: ...

    def solve(self, inp: PlanningInput, seeds: list[Solution]) -> Solution | None: ...

    def stage0_input(self, mass: MassModel, theta_f=None) -> PlanningInput: ...

    def stage1_input(self, previous: Solution, mass: MassModel, theta_f=None
                     ) -> PlanningInput: ...

    def remember_stage1_seed(self, sol: Solution) -> None: ...

    def deterministic(self, tag: str, weight: float, knowledge: str) -> PlanOutcome: ...

    @property
    def weighs_uniform(self) -> bool: ...

    def weighed(self, tag: str, weight: float, knowledge: str) -> PlanOutcome: ...

    def robust(self, mean: float, sigma: float) -> tuple[Solution | None, str]: ...

    def reference_outcome(self, tag: str, reason: str, cause: Cause, *,
                          fallback: bool = True) -> PlanOutcome: ...

    def keep(self, tag: str, reason: str, knowledge: str, cause: Cause, mean: float = math.nan,
             sigma: float = math.nan, *, source: str = "estimate", lookup: bool = False,
             solved: bool = False) -> PlanOutcome: ...

    def target_outside_grid(self, target: tuple[float, float, float], db: int | None = None
                            ) -> str: ...

    def check_estimate(self, tag: str, mean: object, standard_error: object, valid: bool = True,
                       late: bool = False, estimate_tag: str | None = None
                       ) -> tuple[Cause, str]: ...


class ScenarioPolicy:
    """The answers of one scenario (``number``); subclasses implement :meth:`stage0` and, where
    the scenario has a stage-1 trigger, :meth:`stage1`."""

    number: ClassVar[int]

    def __init__(self, ctx: PlanningContext) -> None:
        self.ctx = ctx
        self.spec: Scenario = SCENARIOS[self.number]

    @property
    def db(self) -> int | None:
        """The scenario's database id (for the prose)."""
        return self.spec.database

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        """The stage-0 answer for the bag at the pick-up (not yet verified again)."""
        raise NotImplementedError

    def stage1(self, bag: BagRecord, previous: Solution, estimate: MassEstimateInput
               ) -> PlanOutcome:
        """The stage-1 answer at t_1 from the stage-0 solution ``previous`` (stage-1 scenarios)."""
        raise NotImplementedError(f"scenario {self.number} has no stage 1")

    def stage1_seed_mass(self) -> MassModel | None:
        """The mass of the stage-1 seed solved at start-up without a database (None: none)."""
        return None

    # -- shared answers ----------------------------------------------------------------------
    def _prior_outcome(self, bag: BagRecord) -> PlanOutcome:
        """No usable BSM weight: theta_0R on the category prior, saying why."""
        note = bag.weight_note or "no bsm for this tag"
        out = self.ctx.reference_outcome(bag.tag, f"{note}: robust on the category prior",
                                         bag.weight_cause)
        out.knowledge = "category prior (weight unknown)"
        return out

    def _flight_outcome(self, tag: str, sol: Solution, method: str, *, lookup: bool = False,
                        solved: bool = False, reason: str = "") -> PlanOutcome:
        """The answer planned for the flight distribution in force."""
        mean, std, n, source = self.ctx.flight
        return PlanOutcome.answer(tag, 0, method, sol, mean=mean, sigma=std,
                                  knowledge=f"flight distribution ({source}, n={n})",
                                  source=source, theta_f=self.ctx.theta_f_nominal,
                                  lookup=lookup, solved=solved, reason=reason)

    def _theta_0r_outcome(self, tag: str) -> PlanOutcome:
        """theta_0R as the scenario's normal stage 0 (its stage 1 corrects it)."""
        out = self.ctx.reference_outcome(tag, "", Cause.NONE, fallback=False)
        out.method = "FALLBACK_REFERENCE" if self.ctx.has_database else "CACHED_SOLVE"
        out.knowledge = "theta_0R (robust prior)"
        return out


class BsmWeightEarly(ScenarioPolicy):
    """Scenario 1: the bag's weight known early; solved when its BSM arrives, cached by tag."""

    number = 1

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        if bag.weight_kg is None:
            return self._prior_outcome(bag)
        if bag.cached is not None:
            out = bag.cached.from_cache(bag.tag)
            bag.cached = None
            return out
        out = self.ctx.weighed(bag.tag, bag.weight_kg, "bsm weight (early)")
        out.reason = out.reason or "not solved at bsm arrival: solved at pick-up"
        return out


DB_KNOWN_MASS = 2
"""The known-mass database (grids.yaml scenario 2, section 8.1.1)."""


def weight_at_pickup(ctx: PlanningContext, bag: BagRecord, db: int | None) -> PlanOutcome:
    """A usable BSM weight known at the pick-up (scenario 2; the mixed flight's late weights):
    the known-mass database ``db`` (None: solve-only mode), else a warm solve (principle 1);
    with the scale's uniform model (config/planner.yaml ``bsm_weight``) robust for its
    interval instead (aostp_planner.uniform_route)."""
    w = float(bag.weight_kg)
    knowledge = "bsm weight (at pick-up)"
    if ctx.weighs_uniform:
        return ctx.weighed(bag.tag, w, knowledge)
    if db is None:
        out = ctx.deterministic(bag.tag, w, knowledge)
        out.reason = f"solve-only mode (no database {DB_KNOWN_MASS}): warm solve from the " \
            "nearest cached"
        return out
    ans = ctx.lookup(LookupQuery.known_mass(w), db=db)
    if ans.usable:
        return PlanOutcome.answer(bag.tag, 0, ans.method, ans.solution, mean=w, sigma=0.0,
                                  knowledge=knowledge, source="bsm", theta_f=ctx.theta_f_nominal,
                                  lookup=True, solved=ans.method == "SOLVE")
    out = ctx.deterministic(bag.tag, w, knowledge)
    if out.cause == Cause.NONE:  # solved: the reason is the database's missing answer
        out.reason = f"database {db}: {ans.error or 'no verified answer'}; solved (principle 1)"
    out.lookup, out.fallback, out.cause = True, True, Cause.NO_VERIFIED_ANSWER
    return out


class BsmWeightAtPickup(ScenarioPolicy):
    """Scenario 2: the bag's weight known at the pick-up; database 2, else a warm solve."""

    number = 2

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        if bag.weight_kg is None:
            return self._prior_outcome(bag)
        return weight_at_pickup(self.ctx, bag, self.db if self.ctx.has_database else None)


class FlightDistributionEarly(ScenarioPolicy):
    """Scenario 3: one robust solve per flight distribution (solved when it arrives)."""

    number = 3

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        mean, std, _, _ = self.ctx.flight
        sol, method = self.ctx.robust(mean, std)
        if sol is None:
            return self.ctx.reference_outcome(
                bag.tag, f"robust solve for {mean:.3f}/{std:.3f} kg failed: theta_0R",
                Cause.NO_VERIFIED_ANSWER)
        return self._flight_outcome(bag.tag, sol, method, solved=method == "SOLVE")


class RunningFlightStatistics(ScenarioPolicy):
    """Scenario 4: database 4 on the running statistics; principle 3 keeps the previous one."""

    number = 4

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        ctx, tag = self.ctx, bag.tag
        mean, std, _, _ = ctx.flight
        previous = ctx.previous_stage0
        if ctx.has_database:
            ans = ctx.lookup(LookupQuery.distribution(mean, std), previous)
            if ans.usable and ans.method == "FALLBACK_KEEP_PREVIOUS":
                # the database's own principle 3 (no verified approximation): its answer is
                # the previous trajectory
                return self._keep_previous(tag, ans.solution,
                                           f"database {self.db}: no verified approximation",
                                           lookup=True)
            if ans.usable:
                return self._flight_outcome(tag, ans.solution, ans.method, lookup=True,
                                            solved=ans.method == "SOLVE")
            return self._keep_previous(
                tag, previous or ctx.theta_0r,
                f"database {self.db}: {ans.error or ans.method or 'no verified answer'}",
                lookup=True)
        sol, method = ctx.robust(mean, std)
        if sol is None:
            return self._keep_previous(tag, previous or ctx.theta_0r, "solve failed")
        return self._flight_outcome(tag, sol, method, solved=method == "SOLVE",
                                    reason=f"solve-only mode (no database {self.db})")

    def _keep_previous(self, tag: str, keep: Solution, why: str, *, lookup: bool = False
                       ) -> PlanOutcome:
        """Principle 3: the previous stage-0 trajectory, reported with the distribution it was
        planned for (not the flight statistics it was not verified for)."""
        return PlanOutcome.answer(
            tag, 0, "FALLBACK_KEEP_PREVIOUS", keep, mean=keep.input.mass.mean,
            sigma=keep.input.mass.sigma, knowledge="previous flight distribution",
            source="flight_statistics", theta_f=self.ctx.theta_f_nominal,
            reason=f"{why}; keeping the previous trajectory (principle 3)", lookup=lookup,
            fallback=True, cause=Cause.NO_VERIFIED_ANSWER)


class MassEstimateAtT1(ScenarioPolicy):
    """Scenario 5: theta_0R at the pick-up; at t_1 database 5 on the estimate (principle 2:
    keep theta_0R), without a database a warm solve."""

    number = 5
    #: The standard error [kg] of the start-up stage-1 seed (an estimate's typical one).
    SEED_SIGMA_KG = 0.04

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        return self._theta_0r_outcome(bag.tag)

    def stage1_seed_mass(self) -> MassModel:
        return self.ctx.mass(self.ctx.prior.mean, self.SEED_SIGMA_KG)

    def stage1(self, bag: BagRecord, previous: Solution, estimate: MassEstimateInput
               ) -> PlanOutcome:
        ctx, tag = self.ctx, bag.tag
        mean, se = estimate.mean_kg, estimate.standard_error_kg
        cause, why = ctx.check_estimate(tag, mean, se, bool(estimate.valid),
                                        bool(estimate.late), estimate.tag_number)
        knowledge = "estimate at t_1"
        if why:
            return ctx.keep(tag, why, knowledge, cause,
                            float(mean) if finite(mean) else math.nan,
                            float(se) if finite(se) else math.nan)
        sigma = max(float(se), ctx.limits.min_standard_error_kg)
        mass = ctx.mass(float(mean), sigma)
        if ctx.has_database:
            ans = ctx.lookup(LookupQuery.distribution(float(mean), sigma), previous)
            if ans.usable:
                return PlanOutcome.answer(tag, 1, ans.method, ans.solution, mean=float(mean),
                                          sigma=sigma, knowledge=knowledge, source="estimate",
                                          theta_f=ctx.theta_f_nominal, lookup=True,
                                          solved=ans.method == "SOLVE")
            return ctx.keep(tag, f"database {self.db}: {ans.error or ans.method or 'no answer'}",
                            knowledge, Cause.NO_VERIFIED_ANSWER, float(mean), sigma, lookup=True)
        inp = ctx.stage1_input(previous, mass)
        seeds = sorted(ctx.stage1_seeds, key=lambda s: abs(s.input.mass.mean - mass.mean))
        sol = ctx.solve(inp, seeds + [previous])
        if sol is None:
            return ctx.keep(tag, "stage-1 solve failed", knowledge, Cause.NO_VERIFIED_ANSWER,
                            float(mean), sigma, solved=True)
        ctx.remember_stage1_seed(sol)
        return PlanOutcome.answer(tag, 1, "SOLVE", sol, mean=float(mean), sigma=sigma,
                                  knowledge=knowledge, source="estimate",
                                  theta_f=ctx.theta_f_nominal,
                                  reason=f"solve-only mode (no database {self.db})", solved=True)


class VisionAtT1(ScenarioPolicy):
    """Scenario 6: theta_0R at the pick-up; at t_1 database 6 on the mid-motion vision
    correction (inside singularities: approximate anyway), else keep stage 0."""

    number = 6

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        return self._theta_0r_outcome(bag.tag)

    def stage1_seed_mass(self) -> MassModel:
        return self.ctx.mass(self.ctx.prior.mean, self.ctx.prior.sigma)

    def stage1(self, bag: BagRecord, previous: Solution, estimate: MassEstimateInput
               ) -> PlanOutcome:
        ctx, tag = self.ctx, bag.tag
        knowledge = "vision correction (at t_1)"
        if bag.correction is None or bag.correction_applies != 1:
            note = bag.correction_note or "no mid-motion vision correction"
            return ctx.keep(tag, f"{note}; bag keeps its nominal target", knowledge,
                            bag.correction_cause, source="vision")
        target = bag.correction
        outside = ctx.target_outside_grid(target)
        if outside:  # outside the database grid: no stage-1 answer for this input
            return ctx.keep(tag, f"{outside}; bag keeps its nominal target", knowledge,
                            Cause.INPUT_REJECTED, source="vision")
        mean, sigma = ctx.prior.mean, ctx.prior.sigma
        if ctx.has_database:
            ans = ctx.lookup(LookupQuery.target(target), previous)
            if ans.usable:
                return PlanOutcome.answer(tag, 1, ans.method, ans.solution, mean=mean,
                                          sigma=sigma, knowledge=knowledge, source="vision",
                                          theta_f=target, lookup=True,
                                          solved=ans.method == "SOLVE")
            return ctx.keep(tag, f"database {self.db}: {ans.error or ans.method or 'no answer'}",
                            knowledge, Cause.NO_VERIFIED_ANSWER, mean, sigma, source="vision",
                            lookup=True)
        inp = ctx.stage1_input(previous, ctx.mass(mean, sigma), theta_f=target)
        sol = ctx.solve(inp, ctx.stage1_seeds[-1:] + [previous])
        if sol is None:
            return ctx.keep(tag, "stage-1 solve failed", knowledge, Cause.NO_VERIFIED_ANSWER,
                            mean, sigma, source="vision", solved=True)
        ctx.remember_stage1_seed(sol)
        return PlanOutcome.answer(tag, 1, "SOLVE", sol, mean=mean, sigma=sigma,
                                  knowledge=knowledge, source="vision", theta_f=target,
                                  reason=f"solve-only mode (no database {self.db})", solved=True)


class VisionBeforeT0(ScenarioPolicy):
    """Scenario 7: the vision correction before t_0; database 7, outside it a warm solve
    (principle 1); no usable correction: theta_0R to the nominal target."""

    number = 7

    def stage0(self, bag: BagRecord) -> PlanOutcome:
        ctx, tag = self.ctx, bag.tag
        if bag.correction is None or bag.correction_applies != 0:
            note = bag.correction_note or "no vision correction before t_0"
            out = ctx.reference_outcome(tag, f"{note}: nominal target (theta_0R)",
                                        bag.correction_cause)
            out.knowledge = "nominal end position"
            return out
        target = bag.correction
        outside = ctx.target_outside_grid(target)
        knowledge = "vision correction (before t_0)"
        mean, sigma = ctx.prior.mean, ctx.prior.sigma
        if ctx.has_database and not outside:
            ans = ctx.lookup(LookupQuery.target(target))
            if ans.usable:
                return PlanOutcome.answer(tag, 0, ans.method, ans.solution, mean=mean,
                                          sigma=sigma, knowledge=knowledge, source="vision",
                                          theta_f=target, lookup=True,
                                          solved=ans.method == "SOLVE")
            outside = f"database {self.db}: {ans.error or 'no verified answer'}"
        sol = ctx.solve(ctx.stage0_input(ctx.prior, theta_f=target), [ctx.theta_0r])
        if sol is None:
            return ctx.reference_outcome(tag, "solve to the corrected target failed: nominal "
                                         "target (theta_0R)", Cause.NO_VERIFIED_ANSWER)
        reason = f"{outside}; solved warm (principle 1)" if outside else (
            "" if ctx.has_database else f"solve-only mode (no database {self.db})")
        return PlanOutcome.answer(tag, 0, "SOLVE", sol, mean=mean, sigma=sigma,
                                  knowledge=knowledge, source="vision", theta_f=target,
                                  reason=reason, solved=True, fallback=bool(outside),
                                  cause=Cause.NO_VERIFIED_ANSWER if outside else Cause.NONE)


#: Stage-0 knowledge that the estimate at t_1 improves (mixed flight): nothing about the bag,
#: or only its flight's statistics (a robust plan for the flight's spread, whose feed-forward
#: is off by the bag's deviation from the flight's mean).
ESTIMATE_CORRECTS = frozenset({MassInformation.PRIOR, MassInformation.FLIGHT_STATISTICS})


class MixedFlight(ScenarioPolicy):
    """Scenario 8, the mixed flight: every bag planned from what is known about it at that
    moment (the scenarios of section 2.3.4 composed, spec section 1.4).

    Stage 0, the mass (first that applies):

    1. a BSM weight stamped before the bag's AT_PICKUP, solved when it arrived: that cached
       solve (scenario 1; MASS_BSM_EARLY);
    2. a BSM weight that came with or after the pick-up: database 2, else a warm solve
       (scenario 2, principle 1; MASS_BSM_AT_PICKUP);
    3. no usable weight, running flight statistics from at least ``limits.min_flight_bags``
       weighed check-ins: database 4 on them, else the previous flight trajectory (scenario
       4, principle 3; MASS_FLIGHT_STATISTICS); the estimate at t_1 corrects it (a stage-1
       solve from it: no database holds that continuation);
    4. nothing known: theta_0R (MASS_PRIOR); the estimate at t_1 corrects it (database 5).

    Stage 0, the target: a vision correction before t_0 for a bag planned on the prior:
    database 7, else a warm solve (scenario 7); for any other mass knowledge a warm solve of
    that mass to the target, seeded by the mass plan and database 7's answer (no database
    holds both). A failed solve keeps the mass plan to the nominal target, said as such.

    Stage 1 (at t_1; the node waits for the mid-motion measurement of every bag and the
    estimate of a bag planned without its weight, :data:`ESTIMATE_CORRECTS`): from theta_0R,
    the estimate alone -> database 5, a mid-motion correction alone -> database 6 (principle
    2 / keep stage 0 where they give no verified answer); every other combination (an
    estimate and a correction, an estimate after a stage 0 on the flight's statistics or to a
    corrected target, a correction of a bag planned on its weight or the flight's statistics)
    -> a warm stage-1 solve from the bag's stage 0 (no database describes it), else keep
    stage 0. Nothing new at t_1 (weight known, place confirmed): no correction, cause NONE.
    Databases 5 and 6 hold stage-1 continuations of theta_0R only, so they answer only where
    stage 0 was theta_0R.
    """

    number = 8
    DB_FLIGHT, DB_ESTIMATE, DB_TARGET_MID, DB_TARGET_BEFORE = 4, 5, 6, 7

    def __init__(self, ctx: PlanningContext) -> None:
        super().__init__(ctx)
        self.previous_flight: Solution | None = None   # principle 3 of the flight plans

    def stage1_seed_mass(self) -> MassModel:
        """Solve-only mode: the stage-1 seed of scenario 5 (an estimate of the prior mean)."""
        return self.ctx.mass(self.ctx.prior.mean, MassEstimateAtT1.SEED_SIGMA_KG)

    # -- stage 0 -------------------------------------------------------------------------------
    def stage0(self, bag: BagRecord) -> PlanOutcome:
        out = self._mass_plan(bag)
        out.target_info = TargetInformation.NOMINAL
        if bag.correction_applies is None or \
                bag.correction_applies == VisionApplies.CONFIRMED_BEFORE_START:
            return out
        if bag.correction is None or bag.correction_applies != VisionApplies.BEFORE_START:
            note = bag.correction_note or "no vision measurement before t_0"
            return self._with_reason(out, f"{note}: nominal target")
        return self._to_target(bag, out, bag.correction)

    def _mass_plan(self, bag: BagRecord) -> PlanOutcome:
        """The stage-0 answer to the nominal target from what is known about the mass."""
        ctx, tag = self.ctx, bag.tag
        if bag.weight_kg is not None:
            early = (bag.bsm_stamp_s is not None and bag.pickup_s is not None
                     and bag.bsm_stamp_s < bag.pickup_s)
            if early and bag.cached is not None and bag.cached.solution is not None:
                out = bag.cached.from_cache(tag)
                bag.cached = None
                out.mass_info = MassInformation.PRIOR if out.fallback \
                    else MassInformation.BSM_EARLY
                return out
            out = weight_at_pickup(ctx, bag, DB_KNOWN_MASS)
            out.mass_info = MassInformation.PRIOR if out.method == "FALLBACK_REFERENCE" \
                else MassInformation.BSM_AT_PICKUP
            return out
        mean, std, n, source = ctx.flight
        note = bag.weight_note or "no bsm weight"
        if n >= ctx.limits.min_flight_bags and source != "category_prior":
            return self._flight_plan(tag, note)
        out = ctx.reference_outcome(
            tag, f"{note}, flight statistics from {n} weighed bags (< "
            f"{ctx.limits.min_flight_bags}): theta_0R, the estimate at t_1 corrects it",
            Cause.NONE, fallback=False)
        out.method = "CACHED_SOLVE"
        out.knowledge = "nothing known (category prior)"
        out.mass_info = MassInformation.PRIOR
        return out

    def _flight_plan(self, tag: str, note: str) -> PlanOutcome:
        """Database 4 on the running flight statistics; principle 3 keeps the previous."""
        ctx = self.ctx
        mean, std, n, source = ctx.flight
        ans = ctx.lookup(LookupQuery.distribution(mean, std), self.previous_flight,
                         db=self.DB_FLIGHT)
        if ans.usable and ans.method != "FALLBACK_KEEP_PREVIOUS":
            self.previous_flight = ans.solution
            out = PlanOutcome.answer(tag, 0, ans.method, ans.solution, mean=mean, sigma=std,
                                     knowledge=f"running flight statistics (n={n})",
                                     source=source, theta_f=ctx.theta_f_nominal, lookup=True,
                                     solved=ans.method == "SOLVE", reason=note)
            out.mass_info = MassInformation.FLIGHT_STATISTICS
            return out
        keep = ans.solution if ans.usable else (self.previous_flight or ctx.theta_0r)
        why = ans.error or ans.method or "no verified answer"
        out = PlanOutcome.answer(
            tag, 0, "FALLBACK_KEEP_PREVIOUS", keep, mean=keep.input.mass.mean,
            sigma=keep.input.mass.sigma, knowledge="previous flight distribution",
            source="flight_statistics", theta_f=ctx.theta_f_nominal,
            reason=f"database {self.DB_FLIGHT}: {why}; keeping the previous trajectory "
            "(principle 3)", lookup=True, fallback=True, cause=Cause.NO_VERIFIED_ANSWER)
        out.mass_info = MassInformation.PRIOR if keep is ctx.theta_0r \
            else MassInformation.FLIGHT_STATISTICS
        return out

    def _to_target(self, bag: BagRecord, mass_out: PlanOutcome,
                   target: tuple[float, float, float]) -> PlanOutcome:
        """The mass plan moved to the vision system's target measured before t_0."""
        ctx, tag = self.ctx, bag.tag
        plan = mass_out.solution
        on_prior = plan is ctx.theta_0r
        knowledge = f"{mass_out.knowledge} + vision correction (before t_0)"
        seeds = [plan] if plan is not None else [ctx.theta_0r]
        outside = ctx.target_outside_grid(target, self.DB_TARGET_BEFORE)
        if not outside:
            ans = ctx.lookup(LookupQuery.target(target), db=self.DB_TARGET_BEFORE)
            if ans.usable and on_prior:
                out = PlanOutcome.answer(tag, 0, ans.method, ans.solution,
                                         mean=ctx.prior.mean, sigma=ctx.prior.sigma,
                                         knowledge=knowledge, source="vision", theta_f=target,
                                         lookup=True, solved=ans.method == "SOLVE")
                out.mass_info, out.target_info = mass_out.mass_info, \
                    TargetInformation.VISION_BEFORE_T0
                return out
            if ans.usable:
                seeds.append(ans.solution)
        mass = plan.input.mass if plan is not None else ctx.prior
        sol = ctx.solve(ctx.stage0_input(mass, theta_f=target), seeds)
        if sol is None:
            return self._with_reason(mass_out, "solve to the vision-corrected target failed: "
                                     "nominal target", Cause.NO_VERIFIED_ANSWER)
        out = PlanOutcome.answer(tag, 0, "SOLVE", sol, mean=mass.mean, sigma=mass.sigma,
                                 knowledge=knowledge, source="vision", theta_f=target,
                                 solved=True, reason=(f"{outside}; solved warm" if outside else
                                                      "mass and target together: solved warm"))
        out.mass_info, out.target_info = mass_out.mass_info, TargetInformation.VISION_BEFORE_T0
        return out

    @staticmethod
    def _with_reason(out: PlanOutcome, reason: str, cause: Cause | None = None) -> PlanOutcome:
        out.reason = f"{out.reason}; {reason}" if out.reason else reason
        if cause is not None:
            out.cause, out.fallback = cause, True
        return out

    # -- stage 1 -------------------------------------------------------------------------------
    def stage1(self, bag: BagRecord, previous: Solution, estimate: MassEstimateInput
               ) -> PlanOutcome:
        ctx, tag = self.ctx, bag.tag
        stage0 = bag.stage0
        needs_estimate = stage0 is not None and stage0.mass_info in ESTIMATE_CORRECTS
        target = bag.correction if bag.correction_applies == VisionApplies.MID_MOTION else None
        mass, est_why, est_cause = None, "", Cause.NONE
        est = bag.estimate if isinstance(bag.estimate, MassEstimateInput) else estimate
        if needs_estimate:
            est_cause, est_why = ctx.check_estimate(tag, est.mean_kg, est.standard_error_kg,
                                                    bool(est.valid), bool(est.late),
                                                    est.tag_number)
            if not est_why:
                mass = ctx.mass(float(est.mean_kg),
                                max(float(est.standard_error_kg),
                                    ctx.limits.min_standard_error_kg))
        parts = (["estimate at t_1"] if mass is not None else []) + \
            (["vision correction (at t_1)"] if target is not None else [])
        knowledge = " + ".join(parts) or "nothing new at t_1"
        if target is None and mass is None:
            if needs_estimate:
                return ctx.keep(tag, est_why, "estimate at t_1", est_cause)
            note = bag.correction_note if bag.correction_applies == VisionApplies.MID_MOTION \
                else ""
            out = ctx.keep(tag, note or "nothing new at t_1 (mass known, free place "
                           "confirmed)", knowledge, Cause.INPUT_REJECTED if note else Cause.NONE,
                           source="vision")
            out.fallback = bool(note)
            return out
        if needs_estimate and est_why:
            knowledge += f" (estimate not usable: {est_why})"
        plan_mass = mass or previous.input.mass
        theta_f = target or tuple(previous.input.theta_f)
        from_theta_0r = previous is ctx.theta_0r
        out = None
        if from_theta_0r and target is None:
            out = self._stage1_lookup(tag, LookupQuery.distribution(plan_mass.mean,
                                                                    plan_mass.sigma),
                                      previous, self.DB_ESTIMATE, plan_mass, theta_f, knowledge)
        elif from_theta_0r and mass is None and not ctx.target_outside_grid(
                target, self.DB_TARGET_MID):
            out = self._stage1_lookup(tag, LookupQuery.target(target), previous,
                                      self.DB_TARGET_MID, plan_mass, theta_f, knowledge)
        if out is None:
            sol = ctx.solve(ctx.stage1_input(previous, plan_mass, theta_f=theta_f),
                            sorted(ctx.stage1_seeds,
                                   key=lambda s: abs(s.input.mass.mean - plan_mass.mean))
                            + [previous])
            if sol is None:
                return ctx.keep(tag, "stage-1 solve failed", knowledge, Cause.NO_VERIFIED_ANSWER,
                                plan_mass.mean, plan_mass.sigma, solved=True)
            ctx.remember_stage1_seed(sol)
            out = PlanOutcome.answer(tag, 1, "SOLVE", sol, mean=plan_mass.mean,
                                     sigma=plan_mass.sigma, knowledge=knowledge,
                                     source="estimate" if mass is not None else "vision",
                                     theta_f=theta_f, solved=True,
                                     reason="no database holds this stage 1: solved warm")
        out.mass_info = MassInformation.ESTIMATE if mass is not None else stage0.mass_info
        out.target_info = TargetInformation.VISION_MID_MOTION if target is not None \
            else stage0.target_info
        return out

    def _stage1_lookup(self, tag: str, query: LookupQuery, previous: Solution, db: int,
                       mass: MassModel, theta_f: tuple[float, float, float], knowledge: str
                       ) -> PlanOutcome:
        """Database 5 or 6 from theta_0R: its verified answer, else keep stage 0."""
        ctx = self.ctx
        ans = ctx.lookup(query, previous, db=db)
        if not ans.usable:
            return ctx.keep(tag, f"database {db}: {ans.error or ans.method or 'no answer'}",
                            knowledge, Cause.NO_VERIFIED_ANSWER, mass.mean, mass.sigma,
                            lookup=True)
        return PlanOutcome.answer(tag, 1, ans.method, ans.solution, mean=mass.mean,
                                  sigma=mass.sigma, knowledge=knowledge,
                                  source="estimate" if db == self.DB_ESTIMATE else "vision",
                                  theta_f=theta_f, lookup=True, solved=ans.method == "SOLVE")


POLICIES: dict[int, type[ScenarioPolicy]] = {p.number: p for p in (
    BsmWeightEarly, BsmWeightAtPickup, FlightDistributionEarly, RunningFlightStatistics,
    MassEstimateAtT1, VisionAtT1, VisionBeforeT0, MixedFlight)}
"""Scenario number -> its policy class (the keys are those of the scenario table)."""


def policy_for(number: int, ctx: PlanningContext) -> ScenarioPolicy:
    """The policy of a scenario around the service ``ctx`` (KeyError: no such scenario)."""
    return POLICIES[number](ctx)
