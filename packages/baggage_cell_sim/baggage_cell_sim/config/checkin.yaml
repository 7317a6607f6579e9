# Check-in simulation: bag mass distributions per category, which scenarios announce the
# weight in the BSM, and the default flight. Loaded by baggage_cell_sim.flights.load_checkin_config
# (schema: CheckinConfig there; errors name the key as checkin.<key>).
#
# All masses are in kg at the dissertation's 1:2 scale for the MANUTEC r3 (spec section 1.2).
# Masses are drawn from a normal distribution truncated to [0, max_mass_kg], the cell's payload
# limit: max_mass_kg of aostp_common/config/cell_constants.yaml (shared, not repeated here).

# Categories (spec section 1.2): 1 charter, 2 scheduled shuttle route, 3 other scheduled flight.
# ASSUMPTION: the dissertation gives numbers only for category 3 (15/5 kg at full scale): the
# category prior of cell_constants.yaml (prior_mean_kg, prior_sigma_kg), which a category
# without mean_kg / sigma_kg takes. The category 1 and 2 values below are plausible choices of
# this project, not the dissertation's: charter passengers (holiday travel) carry heavier bags;
# shuttle routes (business, short stays) lighter ones with a narrower spread.
categories:
  1: {name: charter, mean_kg: 8.5, sigma_kg: 2.0}
  2: {name: scheduled shuttle, mean_kg: 6.5, sigma_kg: 1.8}
  3: {name: other}             # the category prior

# Scenario -> does the bag's BSM carry its weight (.W/K/1/<kg>)?
# 1: weight known early, 2: known at short notice (both from the BSM); 4: the check-in data
# of the flight carry weights (Table 2.1: "a-priori mean/variance + check-in bag data"), from
# which the estimator keeps running flight statistics - the planner plans on those, not on
# the bag's own weight (that would be scenario 2); 3: only the flight's long-run statistics;
# 5: no BSM weight, the robot estimates the mass itself; 6/7: end-position emergencies on
# category statistics; 8: the mixed flight - per bag, the mixed_flight shares below decide
# whether its BSM carries the weight and when it is published (this row only says that BSMs
# of the flight may carry one).
weight_in_bsm:
  1: true
  2: true
  3: false
  4: true
  5: false
  6: false
  7: false
  8: true

# Licence plates: leading digit 0 (interline/online) + this 3-digit IATA numeric airline code
# + 6-digit serial. 220 = Lufthansa.
airline_prefix: "220"

station: FRA                  # sending airport of the BSMs (.V/1L<station>)

default_flight:
  flight: LH400
  date: 15MAR                 # DDMMM
  destination: JFK
  travel_class: Y
  category: 3

# Flight or airline designator -> category, for the BSM parser (others: category 3).
flight_categories:
  DE: 1                       # Condor, charter
  LH1100: 2                   # FRA-ZRH shuttle (example)
  LX1071: 2                   # ZRH-FRA shuttle (example)

# Scenario 8, the mixed flight (baggage_cell_sim/mixed_flight.py): per bag, drawn from (seed,
# bag number), when its weight is known and whether the vision system finds the free place
# moved. Each group: shares in [0, 1] summing to 1.
# ASSUMPTION: plausible shares of this project, not the dissertation's: most bags' weights do
# not reach the cell in time (or are not forwarded), a third arrive shortly before the
# pick-up, few are known early; the free place moves for two bags in five.
mixed_flight:
  weight:
    early: 0.15               # BSM with weight at the start of the run (scenario 1)
    late: 0.35                # BSM with weight when the bag reaches the pick-up (scenario 2)
    never: 0.5                # BSM without weight at the start (scenarios 4/5)
  vision:
    none: 0.6                 # the nominal end position (measured, confirmed twice)
    before_t0: 0.2            # corrected at the pick-up (scenario 7)
    mid_motion: 0.2           # corrected at t_0 + offset (scenario 6)
