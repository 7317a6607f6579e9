"""ROS 2 node: payload-mass estimator (scenarios 5, 8) and flight statistics (3, 4, 8).

(a) Mass: on PICKED (stamp t_0) the :class:`PayloadMassEstimator` is reset and fed the
controller's measured joint states (position = encoder angle, velocity = tachometer,
effort = commanded torque) with stamps >= t_0 - recent samples are buffered, so a joint
state that overtakes the PICKED event is not lost; at the first sample stamped
>= t_0 + t_1 - delta one MassEstimate is published (valid flag and reason from the
estimator; NaN/inf samples are rejected by it and counted).
The mass is estimated for every bag in every scenario (the planner uses it where the scenario
table says ``needs_mass_estimate``: 5, and 8 for the bags planned on the prior).
(b) Flight statistics: BSM weights update :class:`FlightStatistics`; a MassDistribution is
published (transient local) at start-up (the prior, sample_count 0) and whenever it moved by
more than ``change_threshold``; in a per-bag scenario (8, the mixed flight: weights arrive
at the start and at the pick-ups) after *every* usable weight, so its ``sample_count`` is
always the number of usable weights received so far. A BSM's weight is *usable* (counted in
``sample_count``) if and only if it is the first BSM of its (non-empty) tag number - a later
one of the same tag is ignored, whatever it says, also when the first had no usable weight -
and :func:`aostp_common.bsm.counts_in_flight_statistics` holds: the message is ``valid``,
``weight_known`` is true and ``weight_kg`` is a finite number with 0 < weight_kg <=
``flight_weight_max_kg`` (cell_constants.yaml, 50 kg: the statistics' plausibility bound, not
the cell's payload limit - a heavy bag above the payload limit still counts). The planner
counts the weights it received by the same rule. Until ``min_samples`` weights are in, the
published mean and stddev are the category prior (``source`` "category_prior") with the true
count.

Repeated events are answered idempotently (docs/lockstep.md: while the clock waits, and when a
new instance becomes READY, the controller re-sends the bag's AT_PICKUP with its original
stamp): an AT_PICKUP is counted once per tag; a repeated PICKED for the tag being estimated does
not reset the estimator, and one for a tag whose estimate was published re-publishes that same
MassEstimate message (cached per tag; nothing for a withheld one).

Readiness (/cell/node_ready, :class:`aostp_common.readiness.ReadinessAnnouncer`): READY while
/r3/joint_states and /cell/bag_event each have a matched publisher.

Fault injection (tests, soak): ``faults`` = ``"BAG:KIND,..."`` (BAG counts the tags of AT_PICKUP
events from 1, each tag once, i.e. the cell's bag number): ``nan`` / ``inf`` (mean),
``negative_se`` / ``huge_se`` (standard error -0.1 / 1e6 kg), ``wrong_tag`` (another tag
number), ``withhold`` (no estimate for that bag), ``late`` (published at the normal due time
but with header stamp t_0 + t_1 + 0.05 s: the planner judges lateness by the stamp, and in
lockstep sim time no joint state after t_1 comes before the planner has decided).
"""

from __future__ import annotations

import dataclasses
from collections import deque

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from sensor_msgs.msg import JointState

from aostp_common import topics
from aostp_common.bsm import counts_in_flight_statistics
from aostp_common.diagnostics import DiagnosticsPublisher
from aostp_common.node_params import ParameterError, declare, declare_faults, run_node
from aostp_common.readiness import ReadinessAnnouncer, unmatched_inputs
from aostp_common.scenarios import SCENARIO_RANGE, SCENARIO_TEXT, SCENARIOS
from aostp_common.stamps import s_to_stamp, stamp_to_s
from aostp_estimator.config import default_estimator_config
from aostp_estimator.flight_statistics import FlightStatistics
from aostp_estimator.mass_estimator import PayloadMassEstimator
from aostp_msgs.msg import BagEvent, BaggageSourceMessage, MassDistribution, MassEstimate

FAULT_KINDS = ("nan", "inf", "negative_se", "huge_se", "wrong_tag", "withhold", "late")
LATE_BY_S = 0.05
"""A ``late`` estimate is stamped this long after t_0 + t_1, s."""


class EstimatorNode(Node):
    """Mass estimate at t_1 - delta and running flight statistics."""

    def __init__(self, **kwargs) -> None:
        super().__init__("aostp_estimator", **kwargs)
        cfg = default_estimator_config()
        me = cfg.mass_estimator
        # defaults from estimator.yaml (node:) and cell_constants.yaml (t_1)
        self.t_1 = declare(self, "t_1", me.t_1, "estimate for t_0 + t_1, s",
                           float_range=(0.01, 10.0))
        self.delta = declare(self, "delta", cfg.node.delta_s, "publish at t_0 + t_1 - delta, s",
                             float_range=(0.0, 1.0))
        window = declare(self, "window_samples", cfg.node.window_samples,
                         "Savitzky-Golay window (odd; 11 at 250 Hz = 40 ms)",
                         int_range=(3, 1001))
        if window % 2 == 0 or window <= me.poly_order:
            raise ParameterError(f"parameter 'window_samples' must be odd and > poly_order "
                                 f"{me.poly_order}, got {window}")
        if self.delta >= self.t_1:
            raise ParameterError(f"parameter 'delta' must be < t_1 = {self.t_1}, "
                                 f"got {self.delta}")
        scenario = declare(self, "scenario", 5, f"scenario {SCENARIO_TEXT} (8: flight "
                           "statistics after every usable weight)", int_range=SCENARIO_RANGE)
        self.publish_every_weight = SCENARIOS[scenario].per_bag
        self.faults = declare_faults(self, FAULT_KINDS)
        self.at_pickup = 0
        self.pickup_tags: set[str] = set()
        self.fault_of: dict[str, str] = {}
        self.fault = ""
        self.estimator = PayloadMassEstimator(dataclasses.replace(me, window_samples=window))
        self.stats = FlightStatistics(cfg.flight_statistics)
        self.seen_tags: set[str] = set()
        self.recent: deque[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = deque(maxlen=200)
        self.tag = ""
        self.t0: float | None = None
        self.published = True
        # per tag: the estimate published for it (None: withheld), re-sent on a repeated PICKED
        self.answers: dict[str, MassEstimate | None] = {}
        self.rejected = 0

        self.pub_mass = self.create_publisher(MassEstimate, topics.MASS_ESTIMATE,
                                              topics.mass_estimate_qos())
        self.pub_stats = self.create_publisher(MassDistribution, topics.FLIGHT_STATS,
                                               topics.flight_stats_qos())
        self.diagnostics = DiagnosticsPublisher(self, "aostp_estimator", "estimator")
        self.diagnostics.start_periodic(self._periodic_status)
        inputs = {
            topics.JOINT_STATES: self.create_subscription(
                JointState, topics.JOINT_STATES, self._on_joint_state, topics.joint_states_qos()),
            topics.BAG_EVENT: self.create_subscription(
                BagEvent, topics.BAG_EVENT, self._on_event, topics.bag_event_qos()),
        }
        self.create_subscription(BaggageSourceMessage, topics.BSM, self._on_bsm, topics.bsm_qos())
        self._publish_stats("category_prior")
        self.announcer = ReadinessAnnouncer(self, lambda: unmatched_inputs(inputs))

    # -- (a) mass ---------------------------------------------------------------------------
    def _on_event(self, msg: BagEvent) -> None:
        if msg.event == BagEvent.AT_PICKUP and msg.tag_number not in self.pickup_tags:
            self.pickup_tags.add(msg.tag_number)       # a re-sent AT_PICKUP is no new bag
            self.at_pickup += 1
            if self.at_pickup in self.faults:
                self.fault_of[msg.tag_number] = self.faults[self.at_pickup]
        if msg.event != BagEvent.PICKED:
            return
        if msg.tag_number in self.answers:             # re-sent: the earlier answer again
            answer = self.answers[msg.tag_number]
            if answer is not None:
                self.pub_mass.publish(answer)
            return
        if msg.tag_number == self.tag and self.t0 is not None:
            return                                     # re-sent while estimating: no reset
        self.tag, self.t0, self.published = msg.tag_number, stamp_to_s(msg.stamp), False
        self.fault = self.fault_of.pop(msg.tag_number, "")
        self.estimator.reset()
        for sample in [s for s in self.recent if s[0] >= self.t0 - 1e-9]:
            self._feed(*sample)

    def _on_joint_state(self, msg: JointState) -> None:
        try:
            sample = (stamp_to_s(msg.header.stamp), np.asarray(msg.position[:3], dtype=float),
                      np.asarray(msg.velocity[:3], dtype=float),
                      np.asarray(msg.effort[:3], dtype=float))
        except (TypeError, ValueError):
            self.rejected += 1
            return
        self.recent.append(sample)
        if self.t0 is not None and not self.published and sample[0] >= self.t0 - 1e-9:
            self._feed(*sample)

    def _feed(self, t: float, q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> None:
        if self.published:
            return
        self.estimator.update(t - self.t0, q, qd, tau)   # rejects NaN/inf and wrong shapes
        due = self.t0 + self.t_1 - self.delta
        if t >= due - 1e-9:
            if self.fault == "withhold":
                self.published = True
                self.answers[self.tag] = None
                self._diagnose(DiagnosticStatus.WARN, f"fault injected: estimate for {self.tag} "
                               "withheld")
                return
            self._publish_estimate(t)

    def _publish_estimate(self, t_sample: float) -> None:
        """Publish the estimate triggered by the joint state stamped ``t_sample`` [s].

        Stamp: in sim time the triggering sample's time, i.e. when a real estimator fed at
        that rate would publish (the sim clock may already be ahead of it; the planner's
        real-time budget t_0 + t_1 - stamp then is the estimator's lead ``delta``); on the
        wall clock the time of publication.
        """
        est = self.estimator.estimate()
        msg = MassEstimate(tag_number=self.tag, mean_kg=float(est.mean),
                           standard_error_kg=float(est.standard_error),
                           estimate_time=s_to_stamp(self.t0 + self.t_1),
                           elapsed_since_t0_s=self.t_1, sample_count=est.samples,
                           valid=est.valid)
        sim = self.get_parameter("use_sim_time").value
        msg.header.stamp = s_to_stamp(t_sample) if sim else self.get_clock().now().to_msg()
        if self.fault:
            self._inject(msg)
        self.pub_mass.publish(msg)
        self.published = True
        self.answers[self.tag] = msg
        if not est.valid or est.rejected:
            self._diagnose(DiagnosticStatus.WARN if not est.valid else DiagnosticStatus.OK,
                           f"estimate for {self.tag}: {est.reason}, {est.rejected} samples "
                           "rejected")

    def _inject(self, msg: MassEstimate) -> None:
        """Apply this bag's injected fault to its estimate (tests, soak)."""
        f = self.fault
        if f == "nan":
            msg.mean_kg = float("nan")
        elif f == "inf":
            msg.mean_kg = float("inf")
        elif f == "negative_se":
            msg.standard_error_kg = -0.1
        elif f == "huge_se":
            msg.standard_error_kg = 1e6
        elif f == "wrong_tag":
            msg.tag_number = "0000000000"
        elif f == "late":
            msg.header.stamp = s_to_stamp(self.t0 + self.t_1 + LATE_BY_S)
        self._diagnose(DiagnosticStatus.WARN, f"fault injected: {f} estimate for {self.tag}")

    # -- (b) flight statistics ---------------------------------------------------------------------
    def _on_bsm(self, msg: BaggageSourceMessage) -> None:
        tag = msg.tag_number
        if not tag or tag in self.seen_tags:
            return
        self.seen_tags.add(tag)               # the first BSM of a tag decides (the planner's)
        if not counts_in_flight_statistics(msg.valid, msg.weight_known, msg.weight_kg,
                                           self.stats.config.max_weight):
            return
        counted = self.stats.count
        moved = self.stats.update(msg.weight_kg)
        if moved or (self.publish_every_weight and self.stats.count > counted):
            self._publish_stats("flight_statistics")

    def _publish_stats(self, source: str) -> None:
        mean, std, n = self.stats.distribution()
        msg = MassDistribution(mean_kg=float(mean), stddev_kg=float(std), sample_count=n,
                               distribution=MassDistribution.NORMAL,
                               source=source if n >= self.stats.config.min_samples
                               else "category_prior")
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pub_stats.publish(msg)

    def _diagnose(self, level: bytes, message: str) -> None:
        self.diagnostics.publish(level, message, {"tag_number": self.tag})

    def _periodic_status(self) -> tuple[int, str, dict[str, object]]:
        """The periodic /diagnostics status (DiagnosticsPublisher.start_periodic):
        (level, message, key values)."""
        state = "estimating" if not self.published else "idle"
        return 0, f"estimator {state}", {"state": state, "bags_handled": len(self.seen_tags),
                                          "at_pickup": self.at_pickup, "tag_number": self.tag,
                                          "rejected": self.rejected}

    def destroy_node(self) -> None:
        """Say STOPPING (once, while the context is up), then destroy the node."""
        if getattr(self, "announcer", None) is not None:
            self.announcer.stopping()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    """Run the estimator node (exit 2 on a bad parameter)."""
    raise SystemExit(run_node("aostp_estimator", EstimatorNode, args=args))


if __name__ == "__main__":
    main()
