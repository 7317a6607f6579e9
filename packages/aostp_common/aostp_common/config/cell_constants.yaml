# Constants of the baggage cell that several packages use, defined HERE ONCE.
# Loaded by aostp_common.config_schema.load_cell_constants (schema: CellConstants, with the
# unit and valid range of every key). The planner (aostp_planner/config/*.yaml), the trajectory
# databases (grids.yaml), the estimator (estimator.yaml), the simulated cell (cell.yaml) and the
# check-in (checkin.yaml) take these values from here; their loaders refuse a file that repeats
# one of them. The node parameters of the same meaning default to these values.

t_1_s: 0.2            # s, stage-1 correction time after the motion start t_0 (mass estimate,
                      # mid-motion vision correction, stage-1 databases, theta_0R's switch point)
prior_mean_kg: 7.5    # kg, category prior of the bag mass (dissertation 15 kg / 5 kg at the 1:2
prior_sigma_kg: 2.5   # kg  scale, spec section 1.2): theta_0R, the estimator's prior, the flight
                      # statistics until enough weights are in, check-in category 3
pickup_dwell_s: 1.25  # s, strapping at the pick-up point (section 2.4.6): the stage-0 budget
u_max_v: 7.5          # V, motor voltage limit |u| <= u_max (5.6): planner model and controller
max_mass_kg: 15.0     # kg, the cell's payload limit (1:2 scale); no generated bag is heavier
flight_weight_max_kg: 50.0  # kg, the largest BSM weight the flight statistics count (larger
                      # ones are absurd: IATA heavy-bag limit 32 kg); the estimator's running
                      # statistics and the planner's count of the weights they owe it
diagnostics_period_s: 1.0  # s, every node's periodic status on /diagnostics (steady clock:
                      # it runs while the sim time is held)
alpha: 0.9973         # probability that every torque stays within its limit, chance
                      # constraints (6.36)-(6.41): 3 sigma for a normal mass distribution
