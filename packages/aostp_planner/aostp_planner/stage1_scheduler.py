"""When the planner node acts on a bag: the pick-up start, the stage-0 input waits, the stage-1
deadline t_0 + t_1 and the watchdog that gives owed inputs up (pure Python, no ROS; the clocks
are injected).

Two clocks: ``ros_now`` (the node's ROS clock, sim or wall time [s]) and ``wall_now``
(``time.monotonic()`` [s]). The waits for owed inputs run on :meth:`Stage1Scheduler.watch_now`:
the ROS clock in real time (deadlines of a real cell: the vision correction ``vision_wait_s``
into the dwell, the stage-1 input by t_0 + t_1 + ``watchdog_grace_s``), the wall clock in
lockstep (the controller holds sim time until the planner answers, so the waits are at most
``input_timeout_s`` from the triggering bag event; docs/lockstep.md).

Per bag: AT_PICKUP (stamp T) -> the stage-0 reference starts at T + ``pickup_dwell_s``; a stage
0 that still waits for an input (the BSM in lockstep, the vision correction in a scenario
whose end point is measured before t_0) is *awaiting* until it came or the watchdog gives up.
PICKED (stamp t_0) in a stage-1 scenario -> *pending* until decided, due at t_0 + t_1.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from aostp_common.scenarios import Scenario

VISION_WAIT_S = 0.5
"""Real time: how long [s] of the pick-up dwell stage 0 waits for a vision correction due
before t_0 (ROS time)."""
LATE_TOLERANCE_S = 1e-9
"""An input stamped more than this [s] after t_0 + t_1 is late."""


@dataclass
class Pending:
    """A bag in motion whose stage-1 decision is due at ``deadline`` = t_0 + t_1 (ROS s).

    picked_wall_s: wall time [s] when its PICKED was received; give_up_s: when the watchdog
    stops waiting for the input (ROS s: t_0 + t_1 + grace; lockstep: wall s).
    """

    t_0: float
    deadline: float
    picked_wall_s: float
    give_up_s: float
    decided: bool = False
    in_progress: bool = False


@dataclass(frozen=True)
class Awaiting:
    """A stage 0 waiting for an input: ``received_wall_s`` wall time [s] of its AT_PICKUP,
    ``give_up_s`` when it plans on what it knows (ROS s: stamp + vision wait; lockstep: wall s)."""

    received_wall_s: float
    give_up_s: float


class Stage1Scheduler:
    """The timing state of the planner node's bags (see the module docstring)."""

    def __init__(self, spec: Scenario, *, pickup_dwell_s: float, t_1: float,
                 watchdog_grace_s: float, lockstep: bool, input_timeout_s: float,
                 ros_now: Callable[[], float], wall_now: Callable[[], float],
                 vision_wait_s: float = VISION_WAIT_S) -> None:
        self.spec = spec
        self.pickup_dwell_s = pickup_dwell_s
        self.t_1 = t_1
        self.watchdog_grace_s = watchdog_grace_s
        self.lockstep = lockstep
        self.input_timeout_s = input_timeout_s
        self.vision_wait_s = vision_wait_s
        self.ros_now = ros_now
        self.wall_now = wall_now
        self._start: dict[str, float] = {}        # tag -> stage-0 start time (ROS s)
        self._pending: dict[str, Pending] = {}
        self._awaiting: dict[str, Awaiting] = {}

    # -- clocks ---------------------------------------------------------------------------------
    def watch_now(self) -> float:
        """The clock the owed-input waits run on: wall s in lockstep, else ROS s."""
        return self.wall_now() if self.lockstep else self.ros_now()

    def _give_up_at(self, ros_deadline_s: float, received_wall_s: float) -> float:
        """When the wait for an owed input ends, on :meth:`watch_now`'s clock [s]."""
        return received_wall_s + self.input_timeout_s if self.lockstep else ros_deadline_s

    # -- stage 0 --------------------------------------------------------------------------------
    def at_pickup(self, tag: str, stamp_s: float) -> float:
        """An AT_PICKUP stamped ``stamp_s``: the stage-0 start time (stamp + dwell) [s]."""
        start = stamp_s + self.pickup_dwell_s
        self._start[tag] = start
        return start

    def start_time(self, tag: str) -> float | None:
        """The stage-0 start time of the bag's last AT_PICKUP [s], None: none seen."""
        return self._start.get(tag)

    def stage0_waits_for(self, has_bsm: bool, has_correction: bool) -> str:
        """What a stage 0 still waits for: '' (nothing), 'bsm' (lockstep: the controller holds
        sim time, so the BSM check-in sent is owed to the decision) or 'vision correction'
        (the scenario's end point is measured before t_0)."""
        if self.lockstep and not has_bsm:
            return "bsm"
        if self.spec.stage0_waits_for_vision and not has_correction:
            return "vision correction"
        return ""

    def await_stage0(self, tag: str, stamp_s: float, received_wall_s: float) -> None:
        """The bag's stage 0 waits for an input (real time: part of the dwell)."""
        self._awaiting[tag] = Awaiting(received_wall_s,
                                       self._give_up_at(stamp_s + self.vision_wait_s,
                                                        received_wall_s))

    def is_awaiting(self, tag: str) -> bool:
        return tag in self._awaiting

    def awaiting(self) -> list[str]:
        """The tags whose stage 0 waits for an input."""
        return list(self._awaiting)

    def stop_awaiting(self, tag: str) -> Awaiting | None:
        """The bag's stage-0 wait, ended (None: it was not waiting)."""
        return self._awaiting.pop(tag, None)

    # -- stage 1 --------------------------------------------------------------------------------
    def picked(self, tag: str, t_0: float, received_wall_s: float) -> bool:
        """A PICKED at ``t_0`` [s]: the bag's stage 1 is pending (True) unless the scenario has
        none or it already is."""
        if not self.spec.has_stage1 or tag in self._pending:
            return False
        deadline = t_0 + self.t_1
        self._pending[tag] = Pending(t_0, deadline, received_wall_s,
                                     self._give_up_at(deadline + self.watchdog_grace_s,
                                                      received_wall_s))
        return True

    def pending(self, tag: str) -> Pending | None:
        return self._pending.get(tag)

    def undecided(self) -> list[str]:
        """The tags in motion whose stage 1 is not decided yet."""
        return [t for t, p in self._pending.items() if not p.decided]

    def t_0(self, tag: str) -> float | None:
        """The bag's t_0 [s]: its PICKED stamp, else its stage-0 start time; None: unknown."""
        pend = self._pending.get(tag)
        return pend.t_0 if pend is not None else self._start.get(tag)

    def deadline(self, tag: str) -> float | None:
        """t_0 + t_1 [s] of the bag (None: t_0 unknown)."""
        t_0 = self.t_0(tag)
        return None if t_0 is None else t_0 + self.t_1

    def is_late(self, tag: str, stamp_s: float) -> bool:
        """Whether an input stamped ``stamp_s`` [s] comes after the bag's t_0 + t_1."""
        deadline = self.deadline(tag)
        return deadline is not None and stamp_s > deadline + LATE_TOLERANCE_S

    # -- the watchdog ---------------------------------------------------------------------------
    def expired_stage0(self, now: float) -> list[tuple[str, Awaiting]]:
        """The stage-0 waits past their give-up time at ``now`` (removed)."""
        out = [(tag, w) for tag, w in self._awaiting.items() if now > w.give_up_s]
        for tag, _ in out:
            del self._awaiting[tag]
        return out

    def expired_stage1(self, now: float) -> list[tuple[str, Pending]]:
        """The undecided stage-1 bags past their give-up time at ``now``."""
        return [(tag, p) for tag, p in self._pending.items()
                if not p.decided and now > p.give_up_s]

    def idle(self) -> bool:
        """True if no bag waits for an input: no stage 0 waiting, no stage 1 undecided (the
        watchdog has nothing to give up)."""
        return not self._awaiting and not any(not p.decided for p in self._pending.values())

    def forget(self, tag: str) -> None:
        """The bag left the cell (dropped, manual handling, protective stop)."""
        self._start.pop(tag, None)
        self._pending.pop(tag, None)
        self._awaiting.pop(tag, None)
