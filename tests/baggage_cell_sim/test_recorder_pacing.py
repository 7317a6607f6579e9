"""When lockstep sim time waits for the recorder (baggage_cell_sim/recorder_pacing.py)."""

from baggage_cell_sim.recorder_pacing import RecorderPacing


def test_holds_only_while_more_than_the_lag_ahead_of_the_recorder() -> None:
    pacing = RecorderPacing(lag_s=0.5, stale_s=10.0)
    assert not pacing.holds(100.6, wall=0.0)             # no progress heard yet
    pacing.on_progress(0.0, wall=0.0)                     # recorder up, nothing written
    assert not pacing.holds(None, wall=0.1)              # nothing published yet
    assert pacing.holds(100.0, wall=0.1)                 # first samples not yet written
    pacing.on_progress(100.0, wall=0.2)
    assert not pacing.holds(100.5, wall=0.3)
    assert pacing.holds(100.504, wall=0.3)
    pacing.on_progress(99.0, wall=0.4)                   # an older stamp changes nothing
    assert pacing.recorded_t == 100.0


def test_a_recorder_that_stops_advancing_is_no_longer_waited_for() -> None:
    pacing = RecorderPacing(lag_s=0.5, stale_s=10.0)
    pacing.on_progress(100.0, wall=0.0)
    assert pacing.holds(101.0, wall=9.9)
    pacing.on_progress(100.0, wall=9.95)                  # heard, but not advanced
    assert not pacing.holds(101.0, wall=10.1) and pacing.given_up
    pacing.on_progress(101.0, wall=11.0)
    assert not pacing.holds(102.0, wall=11.1)            # given up for the rest of the run
