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
# category statistics.
weight_in_bsm:
  1: true
  2: true
  3: false
  4: true
  5: false
  6: false
  7: false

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
