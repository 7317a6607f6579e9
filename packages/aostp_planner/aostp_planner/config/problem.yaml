# The AOSTP NLP (7.15)-(7.19) and its discretisation (chapter 7).
spline:
  intervals: 4        # L, equal subintervals of [0, 1]
  order: 5            # M (degree 4)
weights:
  k_t: 0.9            # time weight [1]
  k_e: 0.1            # energy weight [1/V^2]; energy = integral of sum u_i^2 dt, u = tau/(rho V)
chance:
  distribution: normal
  # alpha_tau (probability that every torque stays within its limits): alpha of
  # aostp_common/config/cell_constants.yaml
collocation_points: 200      # n_p, equidistant on [0, 1], both ends included
check_points: 2000           # fine grid (in time) on which every returned trajectory is verified
torque_margin: 0.0           # relative margin kept at the collocation points (0 = none)
beta_start: 0.1              # 1/s^2, gamma_1beta at stage 0, (7.11)
beta_upper_bound: 60.0       # 1/s^2, box on the free beta coefficients; never binds at an optimum
quadrature_points: 16         # Gauss-Legendre nodes per spline interval for the time/energy integrals
# Row screening (exact): IPOPT starts with every k-th collocation point's rows and adds rows
# that come within the band of their bound, until no row of the full problem is violated.
screening_stride: 1          # 1 = all rows from the start
screening_band: 0.02         # relative distance to a bound that puts a row into the subset
nominal:
  theta_0: [0.0, 0.785, 1.57]     # rad, pickup (section 8.1)
  theta_f: [2.35, 1.047, 0.785]   # rad, drop-off (section 8.1)
  # t_1 (correction time of stage 1) and prior_mean / prior_sigma (category prior):
  # t_1_s, prior_mean_kg, prior_sigma_kg of aostp_common/config/cell_constants.yaml
# Pure-time retiming (aostp_planner/time_optimal.py, k_e = 0): along the NLP's optimal path,
# the time-optimal beta(s) = sdot^2 on a refined knot vector (the path inserted exactly),
# a convex problem (time convex in beta, torques (7.15)-(7.19) and velocities linear in beta).
time_optimal:
  intervals: 256             # equal subintervals (rounded up to a multiple of spline.intervals);
                             # robust 7.5/2.5 kg, k_t 1: 128 -> 0.94906 s, 256 -> 0.94783 s,
                             # 512 -> 0.94728 s; TOPP-RA on the path at 2000/4000/8000 grid
                             # points 0.94913/0.94797/0.94739 s (first order, limit ~0.9468)
  collocation_points: 900    # limits imposed here (both ends included; half equidistant in s,
                             # half at equidistant times), then the check grid
  tol: 1.0e-9                # relative optimality tolerance of the interior-point method
  max_iter: 100              # interior-point iterations per round
  tightening_rounds: 6       # re-solves with the check-grid points that exceeded a limit
                             # added (in the second half also those limits tightened)
  # The planner node's pure-time references (time_mode pure_time) use this share of each
  # joint's usable torque min(limits.tau_max, |rho V| u_max) (945 N m on joint 1, not 1134):
  # a time-optimal reference uses its limits up, the joint controller needs headroom.
  # aostp plan --kt 1 and retime() without torque_limits use the full limits.tau_max.
  planner_torque_share: 0.9
solver:
  tol: 1.0e-9
  acceptable_tol: 1.0e-6
  compl_inf_tol: 1.0e-11     # complementarity: small, so the KKT sensitivities (8.36) hold
  max_iter: 400
  print_level: 0
  linear_solver: mumps
  # Cold solves (no warm start): "ipopt", or "condensed_ipm" (the 21 x 21 primal-dual method
  # of condensed_ipm.py, IPOPT as its fallback). condensed_ipm costs about 11 ms CPU per
  # iteration against IPOPT's 20 ms and needs 30-40 iterations from the default guess, but on
  # some inputs (robust stage 0, stage 1) it reaches another local optimum than IPOPT, and
  # one stage-1 case measured did not converge: opt-in.
  cold_method: ipopt
  ipm_mu_init: 1.0e-5        # initial barrier parameter of condensed_ipm
  ipm_max_iter: 100          # then IPOPT (converged runs measured: 26-70 iterations)
  # Stage 1 from the previous stage's solution (solve(..., previous=...)): the remainder of its
  # trajectory from t_1 fitted in the stage-1 coefficients, its multipliers moved to the nearest
  # stage-1 collocation points, then IPOPT warm with this barrier parameter and bound push.
  stage1_mu_init: 1.0e-6
  stage1_bound_push: 1.0e-5
  # Verification tightening rounds (solve.py): Newton on the active set of the round before
  # (with its full optimality test) instead of a warm IPOPT run; IPOPT if Newton fails.
  tightening_newton: true
