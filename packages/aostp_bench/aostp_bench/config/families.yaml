# Trajectory families of chapter 10 (and Figs. 8.22/8.23): the parameter values printed in the
# captions and text, and the tolerances of the checked properties. k_t = 0.9, k_e = 0.1 and the
# start / end points come from aostp_planner/config/problem.yaml, the category prior and t_1
# from aostp_common/config/cell_constants.yaml. Loaded by
# aostp_bench.study_families.load_families_config; every key is required.
samples: 40                 # points per stored time curve (the JSON keeps downsampled curves)
profile_samples: 50         # points per stored curve over the path parameter s
check_points: 2001          # points on which the properties are computed (full resolution)
multistart_profiles: true   # Figs. 10.6-10.8 / 10.21-10.26: also the best of continuation and
                            # multistart per member (the *_best groups)
checks:
  end_tolerance_m: 1.0e-6   # a TCP path joins its start / end point within this
  beta_tolerance: 1.0e-9    # |beta(0) - 0.1| and |beta(1)| [1/s^2] (6.2)/(6.3)
  envelope_tolerance: 1.0e-3  # rad (or 1/s^2 for beta): "inside the family" margin, Figs. 10.2-10.5
  interior_s: [0.05, 0.95]  # orderings over s are checked here (all curves meet at both ends)
  order_share: 0.9          # an ordering "holds" on at least this share of the interior samples,
  weak_tolerance: 1.0e-3    # counting ties within this x max|curve| (e.g. a common speed limit)
scenario1:                  # section 10.2: deterministic optima (OSTP solves)
  masses_kg: [0.5, 1.0, 2.5, 5.0, 7.5, 10.0, 12.5, 14.0, 15.0]
  robust_mean_kg: 7.5       # the robust trajectory of Figs. 10.2-10.5 (7.5 / 2.5 kg)
  robust_sigma_kg: 2.5
  profile_masses_kg: [1.0, 7.5, 14.0]   # Figs. 10.6-10.8
scenario3:                  # section 10.4: robust optima (OSTP solves)
  means_kg: [1.0, 5.0, 7.5, 10.0, 14.0]
  sigmas_kg: [2.5, 5.0, 10.0]
  profile_means_kg: [1.0, 7.5, 14.0]    # Figs. 10.21-10.23 ...
  profile_sigma_kg: 5.0                 # ... at sigma_0 = 5 kg
  sweep_mean_kg: 7.5                    # Figs. 10.24-10.26: m_0 = mean = 7.5 kg ...
  sweep_sigmas_kg: [5.0, 10.0, 15.0, 20.0]   # ... and these sigma_0
grid_points:                # the stored optima gamma^g drawn: this many grid points per axis
  2: [10]                   # (equally spaced indices, both ends included) of databases 2-7;
  4: [4, 3]                 # the JSON (written with indent 2) stays below 1 MB
  5: [6, 2]
  6: [3, 2, 2]
  7: [3, 2, 2]
end_box:                    # section 8.1.5: the workspace box of the end points of DB 6 / DB 7
  x_m: [0.9764, 0.9773]
  y_m: [0.9645, 0.9750]
  z_m: [0.5877, 0.6086]
quick:                      # `--quick` (tests): scenario 1 at these masses, database 2 only
  masses_kg: [1.0, 7.5, 14.0]
  grid_points: 3
