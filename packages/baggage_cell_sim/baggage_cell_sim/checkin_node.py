"""ROS 2 node: simulated check-in, publishing a flight's BSMs and the sim-only bag truth.

Bags come from :func:`baggage_cell_sim.flights.generate_flight` (scenario, bags, seed,
flight, category) or from a BSM file (``bsm_file``, parsed by :mod:`aostp_common.bsm`).
Each bag: one BaggageSourceMessage on /cell/bsm, then its BagTruth on /sim/bag_truth
(generated bags: the drawn mass; file bags: the BSM weight, or a draw from the category's
truncated normal when the BSM carries none). A malformed file message is reported on
/diagnostics with its reason and published with valid=false and weight unknown; it gets a
bag (and a truth) only if a 10-digit tag can be read from its .N/ element. Paced by
``interval_s`` on the node clock (sim time if use_sim_time), 0 = all at once.

Scenario 8, the mixed flight (:mod:`baggage_cell_sim.mixed_flight`, shares in checkin.yaml's
``mixed_flight:`` or the ``mixed_shares`` parameter): per generated bag, drawn from (seed, bag
number), its BSM carries the weight or not and is published at the start (weight EARLY, NEVER)
or held back (LATE) until the bag's AT_PICKUP arrives on /cell/bag_event (stamped with the
event's stamp in sim time, else now); a re-sent AT_PICKUP re-publishes that same message, never
a new one. Every BagTruth is published at the start, so the controller's bag queue is the whole
flight. A BSM file is published as it is (the file decides the weights, all at the start).

Readiness (/cell/node_ready, :class:`aostp_common.readiness.ReadinessAnnouncer`): READY once
every BSM of the flight has been published (with ``interval_s`` = 0 that is before the first
announcement); with ``interval_s`` > 0 READY from the start, since it paces itself.

Fault injection (tests, soak): ``faults`` = ``"BAG:KIND,..."`` changes the n-th generated bag:
``malformed`` (garbled .W/ element), ``truncated`` (text cut after .N/, no ENDBSM),
``non_ascii`` (garbage bytes in .P/), ``duplicate`` (an extra, valid BSM repeating the previous
bag's tag number with another weight is published before this bag's), ``heavy`` (a bag of
17-25 kg weighed at check-in: the BSM carries its weight in every scenario), ``absurd_mass``
(true mass 60 kg while the BSM says what the flight generator drew: the controller must stop
protectively), ``pounds`` (weight given in pounds, ``.W/L/``), ``absent_weight`` (no .W/).
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node

from aostp_common import topics
from aostp_common.bsm import encode_bsm, parse_bsm_stream
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.node_params import ParameterError, declare, declare_faults, run_node
from aostp_common.readiness import ReadinessAnnouncer
from aostp_common.scenarios import SCENARIO_RANGE, SCENARIO_TEXT, SCENARIOS
from aostp_msgs.msg import BagEvent, BaggageSourceMessage, BagTruth
from baggage_cell_sim.flights import (
    FLIGHT_PATTERN,
    bsm_for_bag,
    default_checkin_config,
    generate_flight,
    reported_weight_kg,
    truncated_normal,
)
from baggage_cell_sim.mixed_flight import mixed_bag, parse_shares

_TAG_RE = re.compile(r"\.N/([0-9]{10})")

FAULT_KINDS = ("malformed", "truncated", "non_ascii", "duplicate", "heavy", "absurd_mass",
               "pounds", "absent_weight")
ABSURD_MASS_KG = 60.0


class CheckinNode(Node):
    """Publishes one BSM (+ truth) per bag, paced by ``interval_s``."""

    def __init__(self, **kwargs) -> None:
        super().__init__("aostp_checkin", **kwargs)
        cfg = default_checkin_config()
        home = cfg.default_flight       # defaults of flight and category: checkin.yaml
        self.scenario = declare(self, "scenario", 5, f"scenario {SCENARIO_TEXT}",
                                int_range=SCENARIO_RANGE)
        n_bags = declare(self, "bags", 20, "bags of the generated flight", int_range=(0, 999_999))
        seed = declare(self, "seed", 0, "seed of the mass draws", int_range=(0, 2**31 - 1))
        flight = declare(self, "flight", home.flight,
                         "flight designator ('' = checkin.yaml's default_flight)")
        category = declare(self, "category", home.category,
                           "bag category 1..3 (0 = checkin.yaml's default_flight category)",
                           int_range=(0, 3))
        interval = declare(self, "interval_s", 0.0, "time between BSMs, s (0 = all at once)",
                           float_range=(0.0, 3600.0))
        bsm_file = declare(self, "bsm_file", "", "publish the BSMs of this file instead")
        shares_text = declare(self, "mixed_shares", "", "scenario 8: shares 'EARLY,LATE,NEVER/"
                              "NONE,BEFORE_T0,MID_MOTION' ('' = checkin.yaml's mixed_flight)")
        try:
            shares = parse_shares(shares_text) if shares_text else cfg.mixed_flight
        except ValueError as exc:
            raise ParameterError(f"parameter 'mixed_shares': {exc}") from exc
        faults = declare_faults(self, FAULT_KINDS)
        if faults and bsm_file:
            raise ParameterError("parameter 'faults' applies to generated flights, not to "
                                 "'bsm_file'")
        if flight and not re.fullmatch(FLIGHT_PATTERN, flight):
            raise ParameterError(f"parameter 'flight' must be a flight designator such as "
                                 f"'LH400', got {flight!r}")
        self.rng = np.random.default_rng(seed)
        # scenario 8: tag -> its BSM, held back until the bag's AT_PICKUP (weight LATE)
        self.held: dict[str, BaggageSourceMessage] = {}
        self.late_published: set[str] = set()
        self.max_mass = cfg.max_mass_kg
        self.pub_bsm = self.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
        self.pub_truth = self.create_publisher(BagTruth, topics.BAG_TRUTH,
                                               topics.bag_truth_qos())
        self.diagnostics = DiagnosticsPublisher(self, "aostp_checkin: bsm", "checkin")
        self.diagnostics.start_periodic(self._periodic_status)
        if bsm_file:
            try:
                text = Path(bsm_file).read_text(encoding="utf-8", errors="replace")
            except OSError as exc:
                raise ParameterError(f"parameter 'bsm_file': cannot read {bsm_file}: "
                                     f"{exc.strerror}") from exc
            self.items = self._from_file(text, category or 3)
        else:
            bags = generate_flight(self.rng, flight or None, n_bags, category or None,
                                   scenario=self.scenario)
            self.items = []
            per_bag = SCENARIOS[self.scenario].per_bag
            for number, b in enumerate(bags, start=1):
                late = False
                if per_bag:     # the mixed flight: weight and publication time per bag
                    case = mixed_bag(seed, number, shares)
                    b = dataclasses.replace(b, weight_known_in_bsm=case.bsm_has_weight)
                    bags[number - 1] = b
                    late = not case.bsm_at_start
                kind = faults.get(number)
                if kind is None:
                    new = [(self._bag_msg(b), b.true_mass_kg)]
                else:
                    previous = bags[number - 2] if number > 1 else None
                    new = self._faulty(b, kind, previous)
                if late:        # the bag's own BSM waits for its AT_PICKUP; its truth does not
                    self.held[b.tag_number] = new[-1][0]
                self.items.extend(new)
        self.sent = 0
        self.paced = interval > 0.0
        if self.paced:
            self.timer = self.create_timer(interval, self._publish_next)
        else:
            self.timer = None
            while not self.done:
                self._publish_next()
        if self.held:
            self.create_subscription(BagEvent, topics.BAG_EVENT, self._on_event,
                                     topics.bag_event_qos())
        self.get_logger().info(f"{len(self.items) - len(self.held)} BSMs at the start, "
                               f"{len(self.held)} at the pick-up, scenario {self.scenario}")
        self.announcer = ReadinessAnnouncer(self, self._readiness)

    @property
    def done(self) -> bool:
        """True once every BSM was published."""
        return self.sent >= len(self.items)

    def _readiness(self) -> str:
        """'' when done or paced (``interval_s`` > 0), else what is still to be published."""
        if self.done or self.paced:
            return ""
        return f"publishing BSMs ({self.sent} of {len(self.items)} sent)"

    # -- building the messages --------------------------------------------------------------------
    def _bag_msg(self, bag) -> BaggageSourceMessage:
        known = bag.weight_known_in_bsm
        return BaggageSourceMessage(
            raw_text=bsm_for_bag(bag), tag_number=bag.tag_number, flight=bag.flight,
            flight_date=bag.flight_date, destination=bag.destination, pieces=1,
            weight_known=known, weight_kg=reported_weight_kg(bag) if known else math.nan,
            category=bag.category, valid=True)

    def _faulty(self, bag, kind: str, previous) -> list:
        """(message, true mass) items of a generated bag with an injected fault."""
        if kind == "duplicate":
            items = []
            if previous is not None:
                text = re.sub(r"\.W/K/1/[0-9.]+", ".W/K/1/3",
                              bsm_for_bag(previous, include_weight=True))
                dup, _ = self._from_text(text, bag.category)[0]
                items.append((dup, math.nan))          # no new bag: the same tag again
            return items + [(self._bag_msg(bag), bag.true_mass_kg)]
        if kind in ("heavy", "pounds", "absent_weight"):
            mass = bag.true_mass_kg
            if kind == "heavy":
                mass = round(float(self.rng.uniform(17.0, 25.0)), 1)
            unit = "L" if kind == "pounds" else "K"
            weight = round(mass / 0.45359237) if kind == "pounds" else round(mass, 1)
            text = encode_bsm(tag_number=bag.tag_number, flight=bag.flight,
                              flight_date=bag.flight_date, destination=bag.destination,
                              tag_count=1, pieces=None if kind == "absent_weight" else 1,
                              weight=None if kind == "absent_weight" else weight,
                              weight_unit=unit, travel_class="Y",
                              airport=default_checkin_config().station, line_ending="\r\n")
            msg, _ = self._from_text(text, bag.category)[0]
            msg.category = bag.category
            return [(msg, float(mass) if kind == "heavy" else bag.true_mass_kg)]
        text = bsm_for_bag(bag, include_weight=True)
        if kind == "malformed":
            text = re.sub(r"\.W/K/1/[0-9.]+", ".W/K/1/7,5KG", text)
        elif kind == "truncated":
            text = text[: text.index(".N/") + len(".N/") + 13]
        elif kind == "non_ascii":
            lines = text.split("\r\n")
            lines.insert(3, ".P/M\u00dcLLER\u20ac\u0000\ufffd")
            text = "\r\n".join(lines)
        mass = ABSURD_MASS_KG if kind == "absurd_mass" else bag.true_mass_kg
        if kind == "absurd_mass":
            return [(self._bag_msg(bag), mass)]
        msg, _ = self._from_text(text, bag.category)[0]
        return [(msg, mass)]

    def _from_text(self, text: str, category: int) -> list:
        return self._from_file(text, category or 3)

    def _draw(self, category: int) -> float:
        params = default_checkin_config().categories[category]
        return float(truncated_normal(self.rng, params.mean_kg, params.sigma_kg, 0.0,
                                      self.max_mass, 1)[0])

    def _from_file(self, text: str, default_category: int) -> list:
        items = []
        for result in parse_bsm_stream(text):
            m = result.message
            if m is not None:
                single = m.tag_count == 1
                msg = BaggageSourceMessage(
                    raw_text=m.raw_text, tag_number=m.tag_number, flight=m.flight,
                    flight_date=m.flight_date, destination=m.destination,
                    pieces=m.pieces or 0, weight_known=m.weight_known and single,
                    weight_kg=m.weight_kg if m.weight_known and single else math.nan,
                    category=m.category, valid=True)
                if not single:
                    msg.reject_reason = f"{m.tag_count} tags in one BSM: only the first is used"
                mass = m.weight_kg if msg.weight_known else self._draw(m.category)
                items.append((msg, mass))
                continue
            tag = _TAG_RE.search(result.raw_text)
            msg = BaggageSourceMessage(raw_text=result.raw_text, tag_number=tag[1] if tag else "",
                                       weight_known=False, weight_kg=math.nan,
                                       category=BaggageSourceMessage.CATEGORY_UNKNOWN,
                                       valid=False, reject_reason=result.reason)
            items.append((msg, self._draw(default_category) if tag else math.nan))
        return items

    # -- publishing -------------------------------------------------------------------------------
    def _publish_next(self) -> None:
        if self.done:
            if self.timer is not None:
                self.timer.cancel()
            return
        msg, mass = self.items[self.sent]
        now = self.get_clock().now().to_msg()
        held = self.held.get(msg.tag_number) is msg
        if not held:
            msg.header.stamp = now
            if not msg.valid:
                self._diagnose(msg, self.sent)
            self.pub_bsm.publish(msg)
        if msg.tag_number and math.isfinite(mass):
            truth = BagTruth(tag_number=msg.tag_number, true_mass_kg=float(mass))
            truth.header.stamp = now
            self.pub_truth.publish(truth)
        self.sent += 1

    def _on_event(self, msg: BagEvent) -> None:
        """Scenario 8: a held BSM goes out at its bag's AT_PICKUP (stamped then); a re-sent
        AT_PICKUP re-publishes the same message."""
        held = self.held.get(msg.tag_number)
        if msg.event != BagEvent.AT_PICKUP or held is None:
            return
        if msg.tag_number not in self.late_published:
            self.late_published.add(msg.tag_number)
            # sim time: the pick-up's stamp (the clock may already be ahead: lockstep)
            sim = self.get_parameter("use_sim_time").value
            held.header.stamp = msg.stamp if sim else self.get_clock().now().to_msg()
            if not held.valid:
                self._diagnose(held, next(i for i, item in enumerate(self.items)
                                          if item[0] is held))
        self.pub_bsm.publish(held)

    def _diagnose(self, msg: BaggageSourceMessage, index: int) -> None:
        self.diagnostics.publish(
            DiagnosticStatus.WARN,
            f"malformed BSM #{index}: {msg.reject_reason}; handled as weight unknown",
            {"index": index, "tag_number": msg.tag_number, "reason": msg.reject_reason},
            stamp=msg.header.stamp)

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        sent, total = getattr(self, "sent", 0), len(getattr(self, "items", ()))
        return 0, f"{sent} of {total} BSMs sent", {"bags_sent": sent, "bags_total": total,
                                                   "held": len(self.held)}

    def destroy_node(self) -> None:
        """Say STOPPING (once, while the context is up), then destroy the node."""
        if getattr(self, "announcer", None) is not None:
            self.announcer.stopping()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    """Run the check-in node (exit 2 on a bad parameter)."""
    raise SystemExit(run_node("aostp_checkin", CheckinNode, args=args))


if __name__ == "__main__":
    main()
