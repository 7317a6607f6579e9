"""Uniform mass distributions in the planner: weighed bags and the lookup route (no ROS).

A BSM states a bag's weight to the check-in scale's resolution (``.W/K/1/23``, the parser
keeps one decimal; the simulated check-in rounds the true mass to 0.1 kg), so the true mass
of a weighed bag is uniform on [w - res/2 - tol, w + res/2 + tol] (resolution ``res`` and
error bound ``tol`` of the scale, ``config/planner.yaml`` ``bsm_weight``). With
``bsm_weight.model: uniform`` the planner plans such a bag robustly for that distribution
instead of deterministically at w (``exact``, the default).

Lookup route (dissertation (6.12)/(6.13), (6.34)-(6.41), (6.18)): the torque is affine in the
payload mass, so the robust torque rows depend on the distribution only through the ends of
its chance interval (``AostpProblem`` constrains tau at m_lo and m_hi). A normal (mean,
sigma_n) whose chance interval equals the uniform's (:func:`equal_interval_normal`) has the
same constraints; its objective, the expected energy, differs by k_e (sigma_u^2 - sigma_n^2)
integral sum_i tau_i1^2 / (rho_i V_i)^2 dt. A uniform is therefore looked up in a held
database of normal distributions (database 4) at the equal-interval point; the answer is
re-verified on the uniform's own chance interval and carried with the uniform's mass model
(objective and energy re-evaluated for it: the optimum of the normal problem, a verified and
slightly suboptimal answer to the uniform one). Where no database describes it (database 4
holds sigma 1.6-4.5 kg; a weighed bag's equal-interval sigma is some 0.02-0.2 kg) it is
solved warm from the nearest known-mass optima (database 2 at w, the deterministic cache).

Edge cases: w - res/2 - tol < 0 clips the interval at 0 kg (the mean moves up); an interval
end above the cell limit is planned as it is (the cell sends bags whose stated weight is
above the limit to manual handling before this is asked).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from aostp_common.config_schema import NONNEGATIVE, POSITIVE, load, setting
from aostp_common.verdicts import Cause
from aostp_planner.mass_model import MassModel, equal_interval_normal, uniform_mass
from aostp_planner.outcomes import LOOKUP_METHODS, PlanOutcome
from aostp_planner.request_checks import database_query
from aostp_planner.return_motion import ReturnMotionSettings
from aostp_planner.scenario_policies import LookupAnswer
from aostp_planner.solve import Solution

PLANNER_FILE = Path(__file__).resolve().parent / "config" / "planner.yaml"
BSM_WEIGHT_MODELS = ("exact", "uniform")
KEY_DIGITS = 4
"""Interval ends [kg] are rounded to this many decimals for the cache of uniform solves."""


@dataclass(frozen=True)
class BsmWeightSettings:
    """How a BSM weight is read (``planner.yaml`` ``bsm_weight``): ``exact`` (deterministic
    at the stated weight) or ``uniform`` on [w - res/2 - tol, w + res/2 + tol] [kg]."""

    model: str = setting(choices=BSM_WEIGHT_MODELS, doc="exact | uniform")
    resolution_kg: float = setting("kg", POSITIVE, doc="the check-in scale's resolution")
    tolerance_kg: float = setting("kg", NONNEGATIVE, doc="the scale's error bound beyond "
                                  "its resolution")

    @property
    def uniform(self) -> bool:
        return self.model == "uniform"

    def interval(self, weight_kg: float) -> tuple[float, float]:
        """[lo, hi] [kg] the true mass of a bag weighed at ``weight_kg`` lies in (lo >= 0)."""
        half = 0.5 * self.resolution_kg + self.tolerance_kg
        return max(0.0, weight_kg - half), weight_kg + half


@dataclass(frozen=True)
class PlannerSettings:
    """``config/planner.yaml``: settings of the planner service that do not change the NLP
    (not part of the problem hash: the databases stay valid)."""

    bsm_weight: BsmWeightSettings = setting()
    return_motion: ReturnMotionSettings = setting()


@lru_cache(maxsize=4)
def load_planner_settings(path: Path | str | None = None) -> PlannerSettings:
    """Load ``planner.yaml`` (default: the packaged file); ConfigError names the key."""
    return load(PlannerSettings, path if path is not None else PLANNER_FILE, root="planner")


def weighed_mass(settings: BsmWeightSettings, weight_kg: float, alpha: float) -> MassModel:
    """The uniform mass model of a bag weighed at ``weight_kg`` [kg]."""
    return uniform_mass(*settings.interval(weight_kg), alpha)


def as_uniform(solver: Any, sol: Solution, mass: MassModel) -> Solution | None:
    """``sol`` (a verified answer to the equal-interval normal problem) as an answer for the
    uniform ``mass``: verified again on ``mass``'s chance interval, objective and energy
    re-evaluated at the uniform's mean and sigma (6.18); None if it does not verify."""
    verification = sol.trajectory.verify(mass.interval)
    if not (sol.success and verification.ok):
        return None
    inp = replace(sol.input, mass=mass)
    objective, duration, energy = solver.evaluate(inp, sol.x)
    return replace(sol, input=inp, objective=objective, duration=duration, energy=energy,
                   verification=verification)


def route_lookup(service: Any, mass: MassModel) -> LookupAnswer:
    """A uniform stage-0 ``mass`` to the nominal target looked up at its equal-interval
    normal in the first held database that describes it (database 4), re-verified for the
    uniform (:func:`as_uniform`). ``error`` says why there is no usable answer."""
    normal = equal_interval_normal(mass)
    why = (f"no database held describes its equal-interval normal {normal.mean:.3f}/"
           f"{normal.sigma:.3f} kg")
    for db_id, db in sorted(service.databases.items()):
        query = database_query(db, f"database {db_id}", normal, None, None,
                               service.theta_f_nominal, "normal")
        if isinstance(query, str):
            continue
        try:
            result = db.lookup(query.values(), allow_solve=False)
        except Exception as exc:  # noqa: BLE001 - any lookup failure: solve instead
            why = f"database {db_id} lookup failed: {exc}"
            continue
        method = LOOKUP_METHODS.get(str(result.method), "SOLVE")
        if not result.verified or result.solution is None:
            why = (f"database {db_id} at the equal-interval normal {normal.mean:.3f}/"
                   f"{normal.sigma:.3f} kg: {result.reason or result.method}")
            continue
        sol = as_uniform(service.solver, result.solution, mass)
        if sol is not None:
            return LookupAnswer(method, sol, True)
        why = f"database {db_id}: the answer does not verify on the uniform's interval"
    return LookupAnswer(None, None, False, why)


@dataclass
class WeighedBags:
    """The uniform solves of weighed bags, cached by interval [kg]."""

    settings: BsmWeightSettings
    cache: dict[tuple[float, float], Solution] = field(default_factory=dict)

    def outcome(self, service: Any, tag: str, weight: float, knowledge: str) -> PlanOutcome:
        """The robust answer for a bag weighed at ``weight`` [kg]: cached, else the lookup
        route, else a warm solve (seeds: the cached uniform solves nearest, the known-mass
        optima at ``weight``: database 2's nearest points and the deterministic cache,
        theta_0R); theta_0R with NO_VERIFIED_ANSWER if nothing verifies."""
        started = time.perf_counter()
        mass = weighed_mass(self.settings, weight, service.config.problem.alpha_tau)
        lo, hi = self.settings.interval(weight)
        key = (round(lo, KEY_DIGITS), round(hi, KEY_DIGITS))
        text = f"{knowledge}, uniform [{lo:.3f}, {hi:.3f}] kg"
        sol, method, lookup, reason = self.cache.get(key), "CACHED_SOLVE", False, ""
        if sol is None:
            ans = route_lookup(service, mass)
            if ans.usable:
                sol, method, lookup = ans.solution, ans.method or "SOLVE", True
            else:
                reason = f"{ans.error}; solved warm"
                sol, method = self._solve(service, mass, weight, key), "SOLVE"
            if sol is None:
                out = service.reference_outcome(
                    tag, f"uniform solve for [{lo:g}, {hi:g}] kg failed: theta_0R",
                    Cause.NO_VERIFIED_ANSWER)
                out.latency_s = time.perf_counter() - started
                return out
            self.cache[key] = sol
        return PlanOutcome.answer(tag, 0, method, sol, mean=mass.mean, sigma=mass.sigma,
                                  knowledge=text, source="bsm",
                                  theta_f=service.theta_f_nominal, reason=reason,
                                  lookup=lookup, solved=method == "SOLVE",
                                  latency_s=time.perf_counter() - started)

    def _solve(self, service: Any, mass: MassModel, weight: float,
               key: tuple[float, float]) -> Solution | None:
        near = sorted(self.cache, key=lambda k: abs(k[0] - key[0]) + abs(k[1] - key[1]))
        seeds = [self.cache[k] for k in near[:2]]
        deterministic = service.stage0_input(service.mass(weight, 0.0))
        if service.warm_seeds:
            seeds += service.warm_seeds.for_input(deterministic)
        det = getattr(service, "_det_cache", {})
        seeds += [det[k] for k in sorted(det, key=lambda k: abs(k - weight))[:1]]
        return service.solve(service.stage0_input(mass), seeds + [service.theta_0r])
