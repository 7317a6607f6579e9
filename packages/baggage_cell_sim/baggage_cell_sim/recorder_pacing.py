"""Lockstep sim time paced on the recorder: a recording that loses no joint-state sample.

In lockstep sim time (docs/lockstep.md) the controller steps as fast as the machine allows; a
recorder that gets less CPU than the controller (a loaded machine) falls behind, and past its
queue depth (aostp_common/topics.py JOINT_STATES_DEPTH, 4 s of samples) the oldest samples are
overwritten before it reads them. With ``pace_on_recorder`` the controller therefore does not
step while its newest published sample is more than ``lag_s`` of sim time ahead of the newest
one the recorder has written (/recorder/progress). Only wall time changes, never the outcome.

Edge cases: no progress heard yet, or nothing published yet: no pacing (the recorder is an
awaited node, READY once subscribed, so the first samples find it); a recorder whose progress
has not advanced for ``stale_s`` of wall time while the controller waits for it (it died, or it
does not record the joint states): pacing ends for the run, and the caller warns once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class RecorderPacing:
    """When the controller must wait for the recorder (module docstring). Times: sim s for
    stamps, monotonic wall s for ``wall``."""

    lag_s: float
    stale_s: float
    recorded_t: float | None = None     # newest sample stamp the recorder has written [s]
    advanced_wall: float = -math.inf    # wall time at which recorded_t last grew [s]
    given_up: bool = False

    def on_progress(self, stamp_s: float, wall: float) -> None:
        """A /recorder/progress message: its stamp [s] (0 = nothing written yet)."""
        if self.recorded_t is None or stamp_s > self.recorded_t:
            self.recorded_t = stamp_s
            self.advanced_wall = wall

    def holds(self, published_t: float | None, wall: float) -> bool:
        """True while sim time must wait: the newest published sample ``published_t`` [s] is
        more than ``lag_s`` ahead of the recorder. Sets ``given_up`` (and returns False) once
        the recorder has not advanced for ``stale_s`` while it was waited for."""
        if self.given_up or self.recorded_t is None or published_t is None:
            return False
        if published_t - self.recorded_t <= self.lag_s:
            return False
        if wall - self.advanced_wall > self.stale_s:
            self.given_up = True
            return False
        return True
