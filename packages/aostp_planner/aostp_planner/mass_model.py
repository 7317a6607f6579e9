"""The payload mass as the planner knows it: the chance-constraint interval and the mass model.

Pure Python (math, statistics); section 6.3 of the dissertation (chance constraints on the
motor torques, (6.34)-(6.41)). Units: kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist

SQRT3 = math.sqrt(3.0)
SQRT12 = math.sqrt(12.0)
DISTRIBUTION_NAMES: dict[int, str] = {0: "normal", 1: "uniform"}
"""MassDistribution.NORMAL / UNIFORM (the message constants) -> the name used here."""
DISTRIBUTION_CODES: dict[str, int] = {name: code for code, name in DISTRIBUTION_NAMES.items()}
"""The name -> its MassDistribution constant."""


def distribution_name(code: int) -> str:
    """The name of a MassDistribution constant; an unknown one is ``"unknown (<code>)"`` (no
    model: whoever receives it refuses it rather than plan it as normal)."""
    return DISTRIBUTION_NAMES.get(int(code), f"unknown ({code})")


def chance_interval(
    mean: float, sigma: float, distribution: str, alpha: float
) -> tuple[float, float]:
    """Mass interval [m_lo, m_hi] whose probability is alpha under the mass distribution [kg].

    normal: mean -+ z sigma with z = Phi^-1((1 + alpha)/2) (6.36)-(6.41); z = 2.99998 for
    alpha = 0.9973, the dissertation's 3 sigma. uniform on [LO, HI] = mean -+ sqrt(3) sigma:
    mean -+ sqrt(3) sigma alpha (6.34)-(6.39), i.e. the central share alpha of [LO, HI]
    (each end loses (1 - alpha)/2 of the width: 0.135 % at alpha = 0.9973); alpha = 1 is the
    whole [LO, HI]. sigma = 0 gives the deterministic problem.
    """
    if sigma == 0.0:
        return mean, mean
    if distribution == "normal":
        half = NormalDist().inv_cdf(0.5 * (1.0 + alpha)) * sigma
    elif distribution == "uniform":
        half = SQRT3 * sigma * alpha
    else:
        raise ValueError(f"distribution must be 'normal' or 'uniform', got {distribution!r}")
    return mean - half, mean + half


@dataclass(frozen=True)
class MassModel:
    """What is known about the payload mass at planning time: mean and sigma [kg], the
    distribution ("normal" | "uniform") and the chance-constraint probability alpha.

    No field has a default: build it from the configuration
    (:meth:`AostpConfig.mass_model <aostp_planner.config.AostpConfig.mass_model>`), which
    takes alpha (and the distribution) from it, or give all four explicitly.
    """

    mean: float
    sigma: float
    distribution: str
    alpha: float

    @property
    def interval(self) -> tuple[float, float]:
        return chance_interval(self.mean, self.sigma, self.distribution, self.alpha)


def uniform_mass(lo: float, hi: float, alpha: float) -> MassModel:
    """The mass uniform on [lo, hi] [kg]: mean (lo + hi)/2, sigma (hi - lo)/sqrt(12).

    Its chance interval at ``alpha`` (:func:`chance_interval`) is the central share alpha of
    [lo, hi]. lo = hi is the deterministic mass. Raises ValueError for lo > hi or a bound that
    is not finite (the callers check ranges with their own messages).
    """
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
        raise ValueError(f"uniform mass needs finite lo <= hi, got [{lo}, {hi}] kg")
    return MassModel(0.5 * (lo + hi), (hi - lo) / SQRT12, "uniform", alpha)


def uniform_bounds(mass: MassModel) -> tuple[float, float]:
    """[LO, HI] = mean -+ sqrt(3) sigma of a uniform mass model [kg] (its support)."""
    half = SQRT3 * mass.sigma
    return mass.mean - half, mass.mean + half


def equal_interval_normal(mass: MassModel) -> MassModel:
    """The normal mass model whose chance interval equals ``mass``'s (same mean and alpha).

    The robust torque rows depend on the mass only through the chance interval's ends (tau
    affine in m, (6.12)/(6.13)), so both problems have the same constraints; the objective
    (6.18) differs by k_e (sigma_u^2 - sigma_n^2) * integral of sum_i tau_i1^2/(rho_i V_i)^2
    dt. sigma_n = sqrt(3) sigma_u alpha / z with z = Phi^-1((1 + alpha)/2): for alpha =
    0.9973 sigma_n = 0.576 sigma_u. A normal ``mass`` or sigma = 0 is returned unchanged.
    """
    if mass.distribution == "normal" or mass.sigma == 0.0:
        return mass
    z = NormalDist().inv_cdf(0.5 * (1.0 + mass.alpha))
    return MassModel(mass.mean, SQRT3 * mass.sigma * mass.alpha / z, "normal", mass.alpha)
