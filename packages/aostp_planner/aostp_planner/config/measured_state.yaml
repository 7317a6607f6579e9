# Stage 1 from the measured arm state, dissertation (8.64)-(8.66) (aostp_planner.measured_state;
# schema: MeasuredStartSettings there). Units: s, rad, rad/s.
# "measured": stage 1 starts at the arm's measured theta_1, thetadot_1 (from /r3/joint_states,
# the dissertation's choice); "reference": at the stage-0 reference theta_0R(t_1), as the
# dissertation's tables were computed. The planner node's parameter stage1_start overrides it.
stage1_start: measured
buffer_samples: 500          # 2 s of the controller's 250 Hz /r3/joint_states
# The newest sample before t_1 may be this old. Lockstep uses the sample 20 ms before t_1 (the
# hold below); in real time the planner plans at the estimate, which the estimator publishes
# 50 ms before t_1 (estimator.yaml delta_s): 50 ms plus two joint-state periods (4 ms each) and
# a margin. Measured over 20 ms (printed gains, 20 bags) the first-order prediction was off by
# 0.03 mrad / 2 mrad/s. Older: stage 1 starts at theta_0R(t_1) (said in the reason).
max_age_s: 0.06
max_gap_s: 0.01              # two samples around t_1 at most this far apart (2.5 periods)
# The error's acceleration from the tracking-error rate of the samples this far before the
# newest one (least squares; 0 s: first order). First order predicted the arm at t_1 better
# (printed gains, 20 bags: 0.03 mrad / 2 mrad/s against 0.05 mrad / 4 mrad/s with a 16 ms fit,
# whose tachometer noise dominates), so it is off.
fit_window_s: 0.0
# Lockstep sim time: the controller holds the clock at t_1 - 16 ms, after publishing the sample
# stamped t_1 - its lockstep_delta_s (0.02 s, controller_node); the planner waits for the sample
# stamped t_1 - this lead before it plans stage 1. Must equal the controller's lockstep_delta_s.
lockstep_sample_lead_s: 0.02
# Continuity check of a stage-1 answer at t_1 against the start it was planned from (the
# controller's start tolerances, baggage_cell_sim/reference_check.py).
tolerance_rad: 0.01
tolerance_rad_s: 0.05
