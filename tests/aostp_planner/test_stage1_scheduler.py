"""The planner node's timing (Stage1Scheduler) on fake clocks: the stage-0 start, the stage-0
input waits, t_0 + t_1, late inputs and the watchdog's give-up times, in real time (ROS
deadlines) and in lockstep (wall-clock input timeouts while the ROS clock stands still)."""

from __future__ import annotations

import pytest

from aostp_common.scenarios import SCENARIOS
from aostp_planner.stage1_scheduler import VISION_WAIT_S, Stage1Scheduler

TAG = "0220000042"
DWELL, T_1, GRACE, TIMEOUT = 1.25, 0.2, 0.1, 10.0


class FakeClock:
    def __init__(self, t: float = 0.0) -> None:
        self.t = t

    def __call__(self) -> float:
        return self.t


def _scheduler(scenario: int, lockstep: bool = False):
    ros, wall = FakeClock(100.0), FakeClock(5000.0)
    sched = Stage1Scheduler(SCENARIOS[scenario], pickup_dwell_s=DWELL, t_1=T_1,
                            watchdog_grace_s=GRACE, lockstep=lockstep, input_timeout_s=TIMEOUT,
                            ros_now=ros, wall_now=wall)
    return sched, ros, wall


def test_pickup_start_and_t0_before_picked() -> None:
    sched, _, _ = _scheduler(5)
    assert sched.t_0(TAG) is None and sched.deadline(TAG) is None
    assert sched.at_pickup(TAG, 100.0) == 100.0 + DWELL
    assert sched.start_time(TAG) == 100.0 + DWELL
    # before PICKED, t_0 is the planned start of the motion
    assert sched.t_0(TAG) == 100.0 + DWELL
    assert sched.deadline(TAG) == 100.0 + DWELL + T_1


def test_picked_makes_stage1_pending_once_in_stage1_scenarios_only() -> None:
    sched, _, _ = _scheduler(5)
    sched.at_pickup(TAG, 100.0)
    assert sched.picked(TAG, 101.3, received_wall_s=5000.0)
    assert not sched.picked(TAG, 101.4, received_wall_s=5000.1)   # a repeat: the first stands
    pend = sched.pending(TAG)
    assert (pend.t_0, pend.deadline) == (101.3, 101.3 + T_1)
    assert pend.give_up_s == 101.3 + T_1 + GRACE                  # ROS time
    assert sched.t_0(TAG) == 101.3 and sched.undecided() == [TAG]
    pend.decided = True
    assert sched.undecided() == []
    for scenario in (1, 2, 3, 4, 7):
        other, _, _ = _scheduler(scenario)
        assert not other.picked(TAG, 101.3, 5000.0) and other.pending(TAG) is None


def test_late_input_is_stamped_after_t0_plus_t1() -> None:
    sched, _, _ = _scheduler(5)
    sched.picked(TAG, 101.0, 5000.0)
    assert not sched.is_late(TAG, 101.0 + T_1)
    assert not sched.is_late(TAG, 101.0 + T_1 + 0.5e-9)
    assert sched.is_late(TAG, 101.0 + T_1 + 2e-9)
    assert not sched.is_late("0220000099", 1e6)   # a bag never seen: unknown t_0, not late


def test_watchdog_real_time_runs_on_the_ros_clock() -> None:
    sched, ros, wall = _scheduler(6)
    sched.picked(TAG, 101.0, wall())
    wall.t += 1000.0                               # the wall clock does not matter
    assert sched.watch_now() == ros()
    assert sched.expired_stage1(101.0 + T_1 + GRACE) == []      # not past it yet
    (tag, pend), = sched.expired_stage1(101.0 + T_1 + GRACE + 1e-6)
    assert tag == TAG and not pend.decided
    pend.decided = True
    assert sched.expired_stage1(1e9) == []         # decided: never again


def test_watchdog_lockstep_runs_on_the_wall_clock() -> None:
    sched, ros, wall = _scheduler(5, lockstep=True)
    sched.picked(TAG, 101.0, received_wall_s=5000.0)
    assert sched.pending(TAG).give_up_s == 5000.0 + TIMEOUT
    assert sched.watch_now() == wall()
    ros.t = 1e6                                    # the ROS clock does not matter
    assert sched.expired_stage1(sched.watch_now()) == []
    wall.t = 5000.0 + TIMEOUT + 0.01
    assert [t for t, _ in sched.expired_stage1(sched.watch_now())] == [TAG]


def test_stage0_waits_for_the_bsm_in_lockstep_and_for_vision_before_t0() -> None:
    real7, _, _ = _scheduler(7)
    assert real7.stage0_waits_for(has_bsm=False, has_correction=False) == "vision correction"
    assert real7.stage0_waits_for(has_bsm=False, has_correction=True) == ""
    lock2, _, _ = _scheduler(2, lockstep=True)
    assert lock2.stage0_waits_for(has_bsm=False, has_correction=False) == "bsm"
    assert lock2.stage0_waits_for(has_bsm=True, has_correction=False) == ""
    lock7, _, _ = _scheduler(7, lockstep=True)
    assert lock7.stage0_waits_for(has_bsm=False, has_correction=False) == "bsm"
    assert lock7.stage0_waits_for(has_bsm=True, has_correction=False) == "vision correction"
    for scenario in (1, 2, 3, 4, 5, 6):
        real, _, _ = _scheduler(scenario)
        assert real.stage0_waits_for(has_bsm=False, has_correction=False) == ""


@pytest.mark.parametrize("lockstep, give_up", [(False, 100.0 + VISION_WAIT_S),
                                               (True, 5000.0 + TIMEOUT)])
def test_stage0_wait_gives_up(lockstep, give_up) -> None:
    sched, _, _ = _scheduler(7, lockstep=lockstep)
    sched.at_pickup(TAG, 100.0)
    sched.await_stage0(TAG, 100.0, received_wall_s=5000.0)
    assert sched.is_awaiting(TAG)
    assert sched.expired_stage0(give_up) == [] and sched.is_awaiting(TAG)
    (tag, wait), = sched.expired_stage0(give_up + 1e-6)
    assert tag == TAG and wait.received_wall_s == 5000.0 and wait.give_up_s == give_up
    assert not sched.is_awaiting(TAG)               # removed: planned once
    assert sched.expired_stage0(1e9) == []


def test_stop_awaiting_and_forget() -> None:
    sched, _, _ = _scheduler(5)
    sched.at_pickup(TAG, 100.0)
    sched.await_stage0(TAG, 100.0, 5000.0)
    assert sched.stop_awaiting(TAG).received_wall_s == 5000.0
    assert sched.stop_awaiting(TAG) is None
    sched.await_stage0(TAG, 100.0, 5000.0)
    sched.picked(TAG, 101.25, 5001.0)
    sched.forget(TAG)
    assert sched.start_time(TAG) is None and sched.pending(TAG) is None
    assert not sched.is_awaiting(TAG) and sched.t_0(TAG) is None
