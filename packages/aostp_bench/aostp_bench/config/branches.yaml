# Local-optimum branch maps, `aostp study branches` (aostp_bench/study_branches.py): every
# distinct verified local optimum that a multistart (AostpSolver.local_optima) or a warm
# continuation from a neighbouring point meets, along one line of a database and along the
# robust sigma sweep of the control-effort study (Figs. 10.19/10.20).
# Loaded by aostp_bench.study_branches.load_branches_config; every key is required.
grouping:
  objective_tol: 5.0e-6    # two optima are one when their objectives differ by at most this ...
  t_f_tol_s: 2.0e-3        # ... and their end times by at most this [s]
  max_branches: 6          # continuation carries at most this many optima (least objective) per point
  switch_t_f_s: 5.0e-3     # a t_f jump [s] between sampled neighbours above this is a branch switch
lines:
  # scenario: the database; fixed: the other axes' values; every: every k-th grid point of the
  # line is sampled (continuation runs between sampled points, both ways); multistart_every:
  # a cold multistart at every k-th sampled point; include: values of the direction axis
  # always sampled with a multistart (and the only ones of --quick).
  db2:
    scenario: 2
    fixed: {}
    every: 20
    multistart_every: 8
    include: [4.89, 4.90]  # kg, the one branch switch of DB 2 (gamma_beta4 0.23 -> 2.40)
  db4:
    scenario: 4
    fixed: {mass_sigma: 3.0}
    every: 5
    multistart_every: 5
    include: [7.5]
  db5:
    scenario: 5
    fixed: {mass_sigma: 0.04}
    every: 20
    multistart_every: 5
    include: [7.5]
sigma_sweep:
  # robust stage-0 optima over sigma_0 at the means of study_control_effort (Fig. 10.19)
  means: [5.0, 7.5, 10.0]            # kg
  sigma_step: 1.0                     # kg, from 0 to sigma_max
  sigma_max: 20.0                     # kg
  multistart_sigmas: [0.0, 10.0, 15.0, 17.0, 18.0, 19.0, 20.0]  # kg
  chain_sigmas: [5.0, 10.0, 15.0, 20.0]  # kg, study_control_effort's warm chain from the det. plan
  fast_t_f_max_s: 1.5                 # s, an optimum with t_f below this is on the fast branch
  effort_sigma: 20.0                  # kg, where the effort saving is measured with the best optimum
  quick_means: [7.5]
  quick_sigmas: [15.0, 20.0]
