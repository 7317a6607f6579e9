# Published points and lines of the chapter-9 figures (jump curves, dissertation section 9.1),
# read by `aostp db jumps --curves` (aostp_planner.database.jumps.load_jump_curve_config).
# Per scenario:
#   coefficient: the free coefficient the figures show, beta<k> = gamma_k,beta (k = 2..7) or
#     theta<i>_<k> = gamma_k,theta_i (k = 3..7); Delta_r gamma_k (9.5) over the line and the
#     course of gamma_k^g (steps and ramps) around its largest relative jump.
#   coefficient_line: the cross-axis values of that line (the nearest grid line is used).
#   coefficient_max_at: direction value of the published largest relative jump (or absent).
#   points: the published points of the time-course figures (all axes; a value outside our
#     grid is snapped to the nearest node and reported so): the zone the caption names
#     (outside / inside a singularity interval), the joint of its Delta theta_i, Delta
#     thetadot_i, and the times of the cuts over the line (Delta theta_i(m, t = ...)).
#   published: the printed maxima outside singularity intervals, Tables 9.1-9.5
#     (coeff_rel_max as a fraction, theta rad, thetadot rad/s, A m, Adot m/s).
time_samples: 100        # samples per exported time course (downsampled from the jump grid)
coefficient_window: 8    # intervals either side of the largest relative jump (Fig. 9.6)
node_count: 3            # neighbouring grid points whose optima are exported (Figs. 9.7, 9.14)
scenarios:
  2:
    coefficient: beta3                       # Figs. 9.5, 9.6
    coefficient_line: {}
    coefficient_max_at: [3.15]
    points:
      - {zone: outside, joint: 3, at: {mass: 7.09}, cut_times_s: [0.97],
         figures: [fig-9.10, fig-9.11, fig-9.12, fig-9.15, fig-9.17]}
    published: {coeff_rel_max: 0.0484, theta_abs_rad: 0.004, thetadot_abs_radps: 0.012,
                A_abs_m: 0.0042, Adot_abs_mps: 0.015}
  4:
    coefficient: beta3                       # Figs. 9.19, 9.20
    coefficient_line: {mass_sigma: 3.9}
    coefficient_max_at: []
    points:
      - {zone: outside, joint: 3, at: {mass_mean: 7.02, mass_sigma: 1.6}, cut_times_s: [0.99],
         figures: [fig-9.29, fig-9.30, fig-9.31, fig-9.42, fig-9.44]}
      - {zone: inside, joint: 3, at: {mass_mean: 8.58, mass_sigma: 3.1}, cut_times_s: [],
         figures: [fig-9.29, fig-9.42]}
      - {zone: inside, joint: 3, at: {mass_mean: 8.55, mass_sigma: 3.1}, cut_times_s: [],
         figures: [fig-9.31, fig-9.44]}
    published: {coeff_rel_max: 0.0488, theta_abs_rad: 0.0046, thetadot_abs_radps: 0.014,
                A_abs_m: 0.0049, Adot_abs_mps: 0.018}
  5:
    coefficient: beta4                       # Figs. 9.22, 9.23
    coefficient_line: {mass_sigma: 0.03}
    coefficient_max_at: []
    points:
      - {zone: outside, joint: 3, at: {mass_mean: 7.29, mass_sigma: 0.03}, cut_times_s: [0.96],
         figures: [fig-9.32, fig-9.33, fig-9.46]}
      - {zone: outside, joint: 3, at: {mass_mean: 4.29, mass_sigma: 0.06}, cut_times_s: [],
         figures: [fig-9.34, fig-9.48]}
      - {zone: inside, joint: 3, at: {mass_mean: 3.54, mass_sigma: 0.03}, cut_times_s: [],
         figures: [fig-9.32, fig-9.34, fig-9.46, fig-9.48]}
    published: {coeff_rel_max: 0.049, theta_abs_rad: 0.011, thetadot_abs_radps: 0.033,
                A_abs_m: 0.012, Adot_abs_mps: 0.038}
  6:
    coefficient: beta4                       # Figs. 9.25, 9.26
    coefficient_line: {theta_f1: 2.354, theta_f2: 1.045}
    coefficient_max_at: []
    points:
      # theta_f2 = 1.054 rad lies outside our grid (1.042-1.052 rad): snapped to 1.052
      - {zone: outside, joint: 1, at: {theta_f1: 2.354, theta_f2: 1.054, theta_f3: 0.785},
         cut_times_s: [0.77], figures: [fig-9.35, fig-9.36, fig-9.37, fig-9.50, fig-9.52]}
      - {zone: inside, joint: 1, at: {theta_f1: 2.354, theta_f2: 1.048, theta_f3: 0.79},
         cut_times_s: [], figures: [fig-9.35, fig-9.37, fig-9.50, fig-9.52]}
    published: {coeff_rel_max: 0.0469, theta_abs_rad: 0.008, thetadot_abs_radps: 0.028,
                A_abs_m: 0.008, Adot_abs_mps: 0.034}
  7:
    coefficient: beta3                       # Figs. 9.27, 9.28
    coefficient_line: {theta_f1: 2.355, theta_f2: 1.045}
    coefficient_max_at: []
    points:
      - {zone: outside, joint: 3, at: {theta_f1: 2.355, theta_f2: 1.048, theta_f3: 0.782},
         cut_times_s: [1.02], figures: [fig-9.38, fig-9.39, fig-9.40, fig-9.54, fig-9.56]}
    published: {coeff_rel_max: 0.0242, theta_abs_rad: 0.0033, thetadot_abs_radps: 0.0074,
                A_abs_m: 0.0033, Adot_abs_mps: 0.013}
