# Equal-guarantee rows of `aostp bench` (aostp_bench/equal_guarantee.py): every plan keeps the
# torque limits for every mass of the chance interval of the category prior (both interval
# ends, tau affine in m), for the planning limits (aostp_planner/config/limits.yaml) and for
# the motor limits the simulated plant enforces (baggage_cell_sim/config/cell.yaml).
# Loaded by aostp_bench.equal_guarantee.load_equal_guarantee_config; every key is required.
aostp:
  multistart: true          # the pure-time NLP (k_t = 1): best verified of its multistart guesses
toppra:
  gridpoints: 1000          # first grid: equal steps in the path parameter s in [0, 1]
  max_gridpoints: 16000     # the grid is doubled until converged, at most to this
  grid_tolerance: 5.0e-4    # converged: the motion time changes less than this (relative) when doubled
  tightening_rounds: 4      # reruns with the limits lowered by 1.2 x the verified excess
ruckig:
  # a_max = lambda * A, j_max = jerk_factor * J with A, J the per-joint peaks of |thetaddot|
  # and |jerk| of AOSTP's k_t = 1 NLP plan for the same limits (Ruckig may jerk as hard as
  # AOSTP does); lambda is the largest scale whose plan verifies at both interval ends.
  jerk_factor: 1.0
  scale_start: 1.0          # first lambda tried; the bracket is widened by factors of 2
  scale_max: 64.0           # largest lambda (and lambda x per-joint factor) tried
  scale_tolerance: 1.0e-4   # relative width of the final bisection bracket on lambda
  per_joint_rounds: 2       # then rounds raising each joint's a_max alone while it verifies
