"""The planner node's stage 1 from the measured arm state (scenario 5, database 5, lockstep on
a sim clock standing still): the estimate alone does not trigger stage 1 while a joint-state
publisher exists; the node waits for the sample stamped t_0 + t_1 - lead, then plans from it
(the reference starts where the arm is predicted at t_1, 0.05 rad off theta_0R on joint 2)
with the sample's stamp as the decision's input (budget = lead). In real time it plans at the
estimate from the newest sample."""

from __future__ import annotations

import numpy as np
import pytest
from ros_fixtures import spin_until

from aostp_common import topics
from aostp_common.stamps import s_to_stamp
from aostp_common.verdicts import Verdict
from aostp_planner.conversions import msg_to_trajectory
from aostp_planner.measured_state import settings

TAG = "0220000081"
DWELL = 1.25
T = 1000.0


@pytest.fixture
def db5_planner(ros_context, ros_executor, solver):
    from rclpy.parameter import Parameter

    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.planner_node import PlannerNode
    from aostp_planner.planner_service import PlannerService

    db = TrajectoryDatabase.load(5, solver.config, solver=solver)
    service = PlannerService(solver.config, 5, {5: db}, solver=solver)
    node = PlannerNode(context=ros_context, service=service, parameter_overrides=[
        Parameter("scenario", value=5), Parameter("pickup_dwell_s", value=DWELL),
        Parameter("lockstep", value=True), Parameter("lockstep_input_timeout_s", value=30.0),
        Parameter("use_sim_time", value=True), Parameter("stage1_start", value="measured")])
    ros_executor.add_node(node)
    try:
        yield node
    finally:
        ros_executor.remove_node(node)
        node.destroy_node()


def test_stage1_waits_for_the_joint_state_and_starts_at_the_arm(db5_planner, make_node,
                                                                 ros_executor) -> None:
    from sensor_msgs.msg import JointState

    from aostp_msgs.msg import (
        BagEvent,
        BaggageSourceMessage,
        MassEstimate,
        PlannerVerdict,
        SplineTrajectory,
    )

    planner = db5_planner
    probe = make_node("probe_measured_start")
    refs, verdicts = [], []
    probe.create_subscription(SplineTrajectory, topics.REFERENCE, refs.append,
                              topics.reference_qos())
    probe.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, verdicts.append,
                              topics.planner_verdict_qos())
    events = probe.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
    estimates = probe.create_publisher(MassEstimate, topics.MASS_ESTIMATE,
                                       topics.mass_estimate_qos())
    joints = probe.create_publisher(JointState, topics.JOINT_STATES, topics.joint_states_qos())
    bsm = probe.create_publisher(BaggageSourceMessage, topics.BSM, topics.bsm_qos())
    assert spin_until(ros_executor, lambda: events.get_subscription_count() > 0
                      and bsm.get_subscription_count() > 0
                      and estimates.get_subscription_count() > 0
                      and joints.get_subscription_count() > 0
                      and planner.pub_verdict.get_subscription_count() > 0, 10.0)

    def event(kind: int, t: float) -> None:
        msg = BagEvent(tag_number=TAG, event=kind, stamp=s_to_stamp(t))
        msg.header.stamp = s_to_stamp(t)
        events.publish(msg)

    def stage1() -> list:
        return [v for v in verdicts if v.tag_number == TAG and v.stage == 1]

    # lockstep: stage 0 waits for the bag's BSM (scenario 5 plans theta_0R whatever it says)
    bsm.publish(BaggageSourceMessage(tag_number=TAG, valid=True, weight_known=False))
    event(BagEvent.AT_PICKUP, T)
    assert spin_until(ros_executor, lambda: len(refs) == 1, 10.0)
    t_0 = T + DWELL
    t_1 = t_0 + planner.service.t_1
    ref0 = msg_to_trajectory(refs[0], planner.config)             # absolute times
    event(BagEvent.PICKED, t_0)
    spin_until(ros_executor, lambda: False, 0.2)
    est = MassEstimate(tag_number=TAG, mean_kg=9.0, standard_error_kg=0.05, valid=True)
    est.header.stamp = s_to_stamp(t_1 - 0.05)
    estimates.publish(est)
    offset = np.array([0.0, 0.05, 0.0])

    def sample(t: float) -> None:
        th, qd, _ = ref0.kinematic_state(t)
        msg = JointState(name=list(topics.JOINT_NAMES), position=list(th[:, 0] + offset),
                         velocity=list(qd[:, 0]), effort=[0.0, 0.0, 0.0])
        msg.header.stamp = s_to_stamp(t)
        joints.publish(msg)

    lead = settings().lockstep_sample_lead_s
    sample(t_1 - lead - 0.004)                                    # one period too early
    spin_until(ros_executor, lambda: False, 0.5)
    assert not stage1(), "stage 1 planned before its joint-state sample"
    sample(t_1 - lead)
    assert spin_until(ros_executor, lambda: stage1() and len(refs) == 2, 20.0), \
        [v.reason for v in verdicts]
    (v,) = stage1()
    assert v.verdict == Verdict.REFERENCE and "measured arm state" in v.reason
    assert v.wall_budget_s == pytest.approx(lead, abs=1e-6)
    ref1 = msg_to_trajectory(refs[1], planner.config)
    th1, qd1, _ = ref1.kinematic_state(t_1)
    th_r, qd_r, _ = ref0.kinematic_state(t_1)
    assert th1[:, 0] == pytest.approx(th_r[:, 0] + offset, abs=1e-6)
    assert qd1[:, 0] == pytest.approx(qd_r[:, 0], abs=1e-6)
