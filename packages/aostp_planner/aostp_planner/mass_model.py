"""The payload mass as the planner knows it: the chance-constraint interval and the mass model.

Pure Python (NumPy, statistics); section 6.3 of the dissertation (chance constraints on the
motor torques, (6.34)-(6.41)). Units: kg.
"""

from __future__ import annotations

from dataclasses import dataclass
from statistics import NormalDist

import numpy as np


def chance_interval(
    mean: float, sigma: float, distribution: str, alpha: float
) -> tuple[float, float]:
    """Mass interval [m_lo, m_hi] whose probability is alpha under the mass distribution [kg].

    normal: mean -+ z sigma with z = Phi^-1((1 + alpha)/2) (6.36)-(6.41); z = 2.99998 for
    alpha = 0.9973, the dissertation's 3 sigma. uniform on mean -+ sqrt(3) sigma: mean -+
    sqrt(3) sigma alpha (6.34)-(6.39). sigma = 0 gives the deterministic problem.
    """
    if sigma == 0.0:
        return mean, mean
    if distribution == "normal":
        half = NormalDist().inv_cdf(0.5 * (1.0 + alpha)) * sigma
    elif distribution == "uniform":
        half = np.sqrt(3.0) * sigma * alpha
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
