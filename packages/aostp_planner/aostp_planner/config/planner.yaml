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
