"""Running mean and standard deviation of a flight's BSM bag weights (scenarios 3 and 4).

Pure Python. Welford's algorithm (numerically stable, one pass). Until ``min_samples`` valid
weights are in, the distribution reported is the category prior. ``update`` tells the caller
whether the reported distribution moved by more than ``change_threshold`` kg (in the mean or
in the standard deviation) since the last time it said so, i.e. whether to publish.
"""

from __future__ import annotations

import math

from aostp_estimator.config import FlightStatisticsConfig, default_estimator_config


class FlightStatistics:
    """Welford statistics of valid bag weights [kg] with a prior and a publish threshold."""

    def __init__(self, config: FlightStatisticsConfig | None = None) -> None:
        self.config = config if config is not None else default_estimator_config().flight_statistics
        self.reset()

    def reset(self) -> None:
        """Start a new flight; the last published distribution becomes the prior."""
        self._n = 0
        self._mean = 0.0
        self._m2 = 0.0
        self._invalid = 0
        self._published = (self.config.prior_mean, self.config.prior_sigma)

    @property
    def invalid(self) -> int:
        """Weights ignored so far (None, NaN/inf, <= 0, above ``max_weight``, not a number)."""
        return self._invalid

    @property
    def count(self) -> int:
        """Valid weights so far."""
        return self._n

    def _valid(self, weight: object) -> float | None:
        if weight is None or isinstance(weight, bool):
            return None
        try:
            w = float(weight)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            return None
        if not math.isfinite(w) or w <= 0.0 or w > self.config.max_weight:
            return None
        return w

    def running(self) -> tuple[float, float, int]:
        """The data statistics (mean [kg], sample std [kg], n), NaN where undefined."""
        if self._n == 0:
            return math.nan, math.nan, 0
        std = math.sqrt(self._m2 / (self._n - 1)) if self._n > 1 else math.nan
        return self._mean, std, self._n

    def distribution(self) -> tuple[float, float, int]:
        """(mean [kg], std [kg], n): the running statistics once n >= min_samples,
        otherwise the prior (category mean and sigma) with the current n."""
        if self._n >= self.config.min_samples:
            mean, std, n = self.running()
            return mean, std, n
        return self.config.prior_mean, self.config.prior_sigma, self._n

    def update(self, weight_kg: object) -> bool:
        """Add one bag weight [kg]; invalid ones are counted and ignored.

        Returns True if the distribution moved by more than ``change_threshold`` kg in mean
        or std since the last publication (which this call then becomes).
        """
        w = self._valid(weight_kg)
        if w is None:
            self._invalid += 1
            return False
        self._n += 1
        delta = w - self._mean
        self._mean += delta / self._n
        self._m2 += delta * (w - self._mean)
        mean, std, _ = self.distribution()
        last_mean, last_std = self._published
        threshold = self.config.change_threshold
        if abs(mean - last_mean) > threshold or abs(std - last_std) > threshold:
            self._published = (mean, std)
            return True
        return False

    @property
    def published(self) -> tuple[float, float]:
        """The distribution (mean, std) [kg] last reported as changed (initially the prior)."""
        return self._published
