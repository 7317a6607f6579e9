"""ROS 2 node: the vision system, publishing end-position corrections per bag.

Scenario 7: at AT_PICKUP (before the motion, applies BEFORE_START); scenario 6: at t_0 +
``offset_s`` (t_0 = the PICKED event's stamp, offset < t_1; applies MID_MOTION); scenario 8
(the mixed flight): every bag is measured twice, at AT_PICKUP and at t_0 + ``offset_s``; its
vision case (:func:`baggage_cell_sim.mixed_flight.mixed_bag` of the seed and the bag number -
the tag's place in /sim/bag_truth, else among the AT_PICKUPs seen -, shares in checkin.yaml's
``mixed_flight:`` or the ``mixed_shares`` parameter, the same draw as check-in's) says which
measurement finds the free place moved: BEFORE_T0 -> BEFORE_START with the correction, then
CONFIRMED_MID_MOTION; MID_MOTION -> CONFIRMED_BEFORE_START, then MID_MOTION with the
correction; NONE -> both confirmed. A confirmation carries the nominal target theta_f (joint
target and its TCP point, reachable). Other scenarios: nothing. The correction (point + IK
joint target, or reachable=false with the reason) comes from
:class:`baggage_cell_sim.vision.VisionModel` (one draw per correction, in publication order).

Repeated events are answered idempotently (docs/lockstep.md: while the clock waits, and when a
new instance becomes READY, the controller re-sends the bag's AT_PICKUP with its original
stamp): an AT_PICKUP is counted once per tag; a repeated triggering event (AT_PICKUP in 7,
PICKED in 6; both in 8) for a tag whose measurement was published re-publishes that same
EndPositionCorrection message (cached per tag and stage), one for a tag still pending (6, 8)
is ignored.
Neither draws from the model, so the draws stay a function of the seed and the bag order.

Readiness (/cell/node_ready, :class:`aostp_common.readiness.ReadinessAnnouncer`): READY while
/cell/bag_event has a matched publisher and, in scenario 8, once a /sim/bag_truth arrived (the
check-in publishes every truth at once, transient local: a restarted instance knows the bag
numbers before the controller re-sends the bag's AT_PICKUP to it).

Fault injection per bag (tests, soak): ``faults`` = ``"BAG:KIND,..."`` (BAG counts the tags of
AT_PICKUP events from 1, each tag once, i.e. the cell's bag number; it changes the bag's first
published measurement): ``nan`` (NaN point),
``unreachable`` (a point 10 m away), and two that a faulty vision system could send as
``reachable``: ``outside_limits`` (joint 2 target 10 rad) and ``outside_range`` (theta_f + 0.05
rad per joint: within the joint limits, outside the databases' +-0.005 rad grid).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import Point
from rclpy.node import Node

from aostp_common import topics
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.node_params import ParameterError, declare, declare_faults, run_node
from aostp_common.readiness import ReadinessAnnouncer, unmatched_inputs
from aostp_common.scenarios import SCENARIO_RANGE, SCENARIO_TEXT, SCENARIOS, VisionCorrection
from aostp_common.stamps import s_to_stamp, stamp_to_s
from aostp_common.verdicts import VisionApplies
from aostp_msgs.msg import BagEvent, BagTruth, EndPositionCorrection
from baggage_cell_sim.mixed_flight import VisionCase, mixed_bag, parse_shares
from baggage_cell_sim.vision import FAULTS, VisionModel, load_perturbations

FAULT_KINDS = ("nan", "unreachable", "outside_limits", "outside_range")
TIMER_PERIOD_S = 0.002
"""Period of the scenario-6/8 check for measurements due, s (node clock)."""
MEASURES_BEFORE_T0 = (VisionCorrection.BEFORE_T0, VisionCorrection.PER_BAG)
MEASURES_MID_MOTION = (VisionCorrection.MID_MOTION, VisionCorrection.PER_BAG)


class VisionNode(Node):
    """Publishes one EndPositionCorrection per bag in scenarios 6 and 7, two in 8."""

    def __init__(self, **kwargs) -> None:
        super().__init__("aostp_vision", **kwargs)
        from aostp_planner.config import default_config

        config = default_config()
        self.scenario = declare(self, "scenario", 7, f"scenario {SCENARIO_TEXT} (corrections "
                                "where the scenario table has vision)",
                                int_range=SCENARIO_RANGE)
        box = declare(self, "box_rad", [0.005, 0.005, 0.005],
                      "half-widths of the perturbation box per joint, rad")
        seed = declare(self, "seed", 0, "seed of the perturbation draws", int_range=(0, 2**31 - 1))
        self.offset_s = declare(self, "offset_s", 0.1, "scenarios 6, 8: publish at t_0 + "
                                "offset, s", float_range=(0.0, 10.0))
        path = declare(self, "perturbation_file", "", "rows of 3 perturbations, rad ('' = box)")
        fault = declare(self, "fault", "none", "test fault: none, nan, unreachable", choices=FAULTS)
        self.faults = declare_faults(self, FAULT_KINDS)
        self.seed = seed
        self.at_pickup = 0
        self.pickup_tags: set[str] = set()
        self.number_of: dict[str, int] = {}     # tag -> the cell's bag number (AT_PICKUP order)
        self.truth_number: dict[str, int] = {}  # tag -> its place in /sim/bag_truth (8)
        self.fault_of: dict[str, str] = {}
        box = [float(v) for v in box]
        if len(box) != 3 or not all(math.isfinite(v) and 0.0 <= v <= 0.5 for v in box):
            raise ParameterError(f"parameter 'box_rad' must be 3 numbers in [0, 0.5] rad, "
                                 f"got {box!r}")
        # when this scenario's vision system measures: before t_0 (at AT_PICKUP), mid motion
        # (at PICKED + offset_s) or never (the scenario table)
        self.measures = SCENARIOS[self.scenario].vision
        t_1 = config.problem.nominal.t_1
        if self.measures in MEASURES_MID_MOTION and self.offset_s >= t_1:
            raise ParameterError(f"parameter 'offset_s' must be < t_1 = {t_1} s, "
                                 f"got {self.offset_s}")
        try:
            rows = load_perturbations(path) if path else None
        except (OSError, ValueError) as exc:
            raise ParameterError(f"parameter 'perturbation_file': {exc}") from exc
        self.model = VisionModel(config, tuple(box), seed, rows, fault)
        shares_text = declare(self, "mixed_shares", "", "scenario 8: shares 'EARLY,LATE,NEVER/"
                              "NONE,BEFORE_T0,MID_MOTION' ('' = checkin.yaml's mixed_flight)")
        self.shares = None
        if self.measures is VisionCorrection.PER_BAG:
            from baggage_cell_sim.flights import default_checkin_config

            try:
                self.shares = (parse_shares(shares_text) if shares_text
                               else default_checkin_config().mixed_flight)
            except ValueError as exc:
                raise ParameterError(f"parameter 'mixed_shares': {exc}") from exc
        self.pending: list[tuple[float, str]] = []
        # per (tag, stage 0/1): the measurement published, re-sent on a repeated event
        self.answers: dict[tuple[str, int], EndPositionCorrection] = {}
        self.pub = self.create_publisher(EndPositionCorrection, topics.END_POSITION,
                                         topics.end_position_qos())
        self.diagnostics = DiagnosticsPublisher(self, "aostp_vision", "vision")
        self.diagnostics.start_periodic(self._periodic_status)
        inputs = {topics.BAG_EVENT: self.create_subscription(
            BagEvent, topics.BAG_EVENT, self._on_event, topics.bag_event_qos())}
        if self.shares is not None:
            # the cell's bag numbers from the check-in's truths (transient local, flight
            # order): a restarted instance still draws each bag's own case
            self.create_subscription(BagTruth, topics.BAG_TRUTH, self._on_truth,
                                     topics.bag_truth_qos())
        self.create_timer(TIMER_PERIOD_S, self._on_timer)
        self._inputs = inputs
        self.announcer = ReadinessAnnouncer(self, self._readiness)

    def _on_event(self, msg: BagEvent) -> None:
        tag = msg.tag_number
        if msg.event == BagEvent.AT_PICKUP and tag not in self.pickup_tags:
            self.pickup_tags.add(tag)                  # a re-sent AT_PICKUP is no new bag
            self.at_pickup += 1
            self.number_of[tag] = self.at_pickup
            if self.at_pickup in self.faults:
                self.fault_of[tag] = self.faults[self.at_pickup]
        if msg.event == BagEvent.AT_PICKUP and self.measures in MEASURES_BEFORE_T0:
            stage = 0
        elif msg.event == BagEvent.PICKED and self.measures in MEASURES_MID_MOTION:
            stage = 1
        else:
            return
        if (tag, stage) in self.answers:               # re-sent: the earlier answer again
            self.pub.publish(self.answers[tag, stage])
        elif stage == 0:
            self._publish(tag, self._applies(tag, 0))
        elif all(p[1] != tag for p in self.pending):   # one still pending is ignored
            t0 = stamp_to_s(msg.stamp)
            self.pending.append((t0 + self.offset_s, tag))
            # the clock may already be past the due time (lockstep: it then stands still at
            # t_1 - delta and the sim-time timer would not fire again): publish now
            self._on_timer()

    def _on_timer(self) -> None:
        if not self.pending:
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        for item in [p for p in self.pending if p[0] <= now + 1e-9]:
            self.pending.remove(item)
            self._publish(item[1], self._applies(item[1], 1), item[0])

    def _readiness(self) -> str:
        """'' (READY) once /cell/bag_event has a publisher and, in scenario 8, the bag
        numbers are known (a truth arrived: the check-in publishes them all at once)."""
        waiting = unmatched_inputs(self._inputs)
        if not waiting and self.shares is not None and not self.truth_number:
            waiting = f"waiting for {topics.BAG_TRUTH} (the bag numbers of the mixed flight)"
        return waiting

    def _on_truth(self, msg: BagTruth) -> None:
        if msg.tag_number and msg.tag_number not in self.truth_number:
            self.truth_number[msg.tag_number] = len(self.truth_number) + 1

    def _applies(self, tag: str, stage: int) -> VisionApplies:
        """What the tag's measurement at ``stage`` (0: pick-up, 1: t_0 + offset) says: the
        scenario's correction (6, 7), or per the bag's vision case (8). The bag number: the
        tag's place in /sim/bag_truth (the flight's order, which the controller takes the bags
        in; also right for an instance restarted mid-flight), else its place among the
        AT_PICKUPs this instance saw (a tag seen in neither counts as the next bag)."""
        correct = VisionApplies.BEFORE_START if stage == 0 else VisionApplies.MID_MOTION
        if self.shares is None:
            return correct
        number = self.truth_number.get(tag) or self.number_of.get(tag, self.at_pickup + 1)
        case = mixed_bag(self.seed, number, self.shares).vision
        moved = VisionCase.BEFORE_T0 if stage == 0 else VisionCase.MID_MOTION
        if case is moved:
            return correct
        return (VisionApplies.CONFIRMED_BEFORE_START if stage == 0
                else VisionApplies.CONFIRMED_MID_MOTION)

    def _publish(self, tag: str, applies: VisionApplies, due_s: float | None = None) -> None:
        """Publish the tag's measurement, stamped ``due_s`` [s] in sim time when it was
        scheduled (scenarios 6, 8: t_0 + offset; the sim clock may be ahead of it), else now.
        A correction draws from the model; a confirmation is the nominal target theta_f."""
        c = self.model.next() if applies.corrects else self.model.nominal()
        kind = self.fault_of.pop(tag, None)
        if kind == "nan":
            c = self.model.correct(np.full(3, math.nan))
        elif kind == "unreachable":
            c = self.model.correct(np.array([10.0, 0.0, 0.0]))
        elif kind in ("outside_limits", "outside_range"):
            target = np.array(self.model.theta_f, dtype=float)
            if kind == "outside_limits":
                target[1] = 10.0
            else:
                target += 0.05
            c = dataclasses.replace(c, joint_target=target, reachable=True, reason="")
        msg = EndPositionCorrection(
            tag_number=tag, applies=int(applies), reachable=c.reachable, reason=c.reason,
            target_point=Point(x=float(c.point[0]), y=float(c.point[1]), z=float(c.point[2])),
            joint_target=[float(v) for v in c.joint_target])
        if due_s is not None and self.get_parameter("use_sim_time").value:
            msg.header.stamp = s_to_stamp(due_s)
        else:
            msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = "r3_base"
        self.pub.publish(msg)
        self.answers[tag, applies.stage] = msg
        if not c.reachable:
            self.diagnostics.publish(DiagnosticStatus.WARN,
                                     f"end position of {tag} not reachable: {c.reason}",
                                     {"tag_number": tag}, stamp=msg.header.stamp)

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        return 0, f"{len(self.answers)} corrections sent", {
            "bags_handled": self.at_pickup, "corrections_sent": len(self.answers),
            "pending": len(self.pending)}

    def destroy_node(self) -> None:
        """Say STOPPING (once, while the context is up), then destroy the node."""
        if getattr(self, "announcer", None) is not None:
            self.announcer.stopping()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    """Run the vision node (exit 2 on a bad parameter)."""
    raise SystemExit(run_node("aostp_vision", VisionNode, args=args))


if __name__ == "__main__":
    main()
