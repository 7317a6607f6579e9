# Settings of the planner service that do not change the AOSTP problem (not in the problem
# hash: the databases stay valid). Loaded by aostp_planner.uniform_route.load_planner_settings
# (schema: PlannerSettings there); the planner node's parameters bsm_weight_model,
# bsm_weight_resolution_kg and bsm_weight_tolerance_kg default to these values.
bsm_weight:
  # How a BSM weight is read in scenarios 1 and 2: exact = the bag's mass is the stated
  # weight (deterministic solve / database 2); uniform = the true mass is uniform on
  # [w - resolution_kg/2 - tolerance_kg, w + resolution_kg/2 + tolerance_kg] and the bag is
  # planned robustly for it (chance constraints (6.34)-(6.39); aostp_planner/uniform_route.py).
  model: exact
  resolution_kg: 0.1   # kg, the check-in scale's display step: a BSM states the weight to
                       # 0.1 kg at most (aostp_common/bsm.py), the simulated check-in rounds
                       # the true mass to 0.1 kg (baggage_cell_sim/flights.py)
  tolerance_kg: 0.0    # kg, the scale's error bound beyond its rounding (the simulated
                       # scale has none)
return_motion:
  # The empty return theta_f -> theta_0 after each drop (aostp_planner/return_motion.py,
  # schema ReturnMotionSettings there): planned for 0 kg and verified like every reference.
  k_t: 1.0             # time weight [1], energy weight k_e = 1 - k_t (1: time-optimal)
  torque_limit: motor  # motor = min(tau_max, |rho V| u_max) per joint (945 N m for joint 1,
                       # what its motor gives); planning = limits.yaml tau_max
  torque_margin: 0.05  # share of the torque limit kept free for the controller's feedback
                       # (0: the feed-forward alone reaches the limit and the controller clips)
  retime: false        # true: the nominal return's NLP path retimed time-optimally within the
                       # same limits (aostp_planner/time_optimal.py; kept only if verified on
                       # the check grid and faster; per-target returns stay NLP solves). Off:
                       # measured 0.928 s against the NLP's 0.944 s, but 1.2e-5 (relative)
                       # over joint 1's velocity limit between the check points, where the
                       # NLP return stays within every limit on a 40001-point grid
