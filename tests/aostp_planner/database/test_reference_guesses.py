"""theta_0R solved as one task per multistart guess equals the serial multistart."""

from __future__ import annotations

import numpy as np
import pytest
from planner_db_helpers import tiny_spec

from aostp_planner.config import default_config
from aostp_planner.database.build import GridBuilder
from aostp_planner.database.pipeline import (
    reference_from_guesses,
    reference_guesses,
    unit_reference_guess,
)

pytestmark = pytest.mark.slow


def test_reference_from_separate_guesses_equals_the_serial_multistart() -> None:
    spec = tiny_spec(5, 7.5, 7.52)
    config = default_config()
    results = [unit_reference_guess(spec, config, k) for k in range(reference_guesses(spec,
                                                                                      config))]
    parallel = reference_from_guesses(spec, config, results)
    serial = GridBuilder(spec, config).reference
    assert serial is not None
    np.testing.assert_allclose(parallel.x, serial.x, atol=1e-12)
    assert parallel.objective == pytest.approx(serial.objective, rel=1e-12)
    np.testing.assert_allclose(parallel.start.theta, serial.start.theta, atol=1e-12)
    assert parallel.start.s == pytest.approx(serial.start.s, abs=1e-12)
