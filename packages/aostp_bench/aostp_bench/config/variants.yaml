# Database variants of dissertation section 8.3 (`aostp study variants`,
# aostp_bench/study_variants.py): the k_t = 0.99 / k_e = 0.01 and t_1 = 0.05 s databases next
# to the shipped k_t = 0.9 / t_1 = 0.2 s ones, the sigma_0 sweep of section 8.2.4 and the
# active-set shares of Figs. 8.28/8.29. Loaded by aostp_bench.study_variants.load_variants_config.
directory: build/variants   # where the variant databases were written (repository-relative)
curve_points: 250           # each curve in the JSON is downsampled to at most this many points
variants:
  # id: how it was built (aostp db build --scenario N --k-t K --t1 T [--axis ...], T the
  # correction_time_s); the study
  # reads <directory>/<id>.npz and, if present, <id>.jumps.json (aostp db jumps --json).
  # baseline: the variant (or "shipped": the scenario's shipped database) it is compared with.
  # line: values of the non-direction axes of the curves drawn (Figs. 8.12-8.21).
  # Reduced grids where the budget needed them: at k_t = 0.99 the active-set Newton step of
  # the continuation rarely carries over (a warm IPOPT solve, about 0.26 s CPU a point, and
  # every point counts as a branch switch for the build's propagation: 1.3 s a point and
  # more), so DB 2 takes every 10th mass of the shipped grid, DB 5 every 10th mean on the
  # sigma_1 = 0.04 kg line, DB 4 every 10th mean and every 3rd sigma_0 (1.5-2.4 kg); the
  # baseline is the shipped database on the same grid points (DB 4: from 1.6 kg).
  s2-kt099:
    scenario: 2
    k_t: 0.99
    correction_time_s: 0.2
    axes: {mass: [0.15, 15.05, 0.1]}
    coefficient: beta_5
    baseline: shipped
    figures: [fig-8.15, fig-8.19, fig-8.20]
    claim: "singularities increase massively with k_t = 0.99 (Fig. 8.14 vs 8.15)"
  # Scenario 5 on the line the figures show (sigma_1 = 0.04 kg) only, compared with the same
  # line of the shipped database.
  s5-kt099-line:
    scenario: 5
    k_t: 0.99
    correction_time_s: 0.2
    axes: {mass_mean: [0.15, 14.85, 0.3], mass_sigma: [0.04, 0.04, 0.01]}
    coefficient: beta_5
    baseline: shipped
    figures: [fig-8.18]
    claim: "singularities increase massively with k_t = 0.99 (Fig. 8.13 vs 8.18)"
  s5-t005-line:
    scenario: 5
    k_t: 0.9
    correction_time_s: 0.05
    axes: {mass_sigma: [0.04, 0.04, 0.01]}
    coefficient: beta_5
    baseline: shipped
    figures: [fig-8.12, fig-8.13]
    claim: "stage-1 singularities drop drastically with t_1 = 0.05 s (Fig. 8.12 vs 8.13)"
  s5-kt099-t005-line:
    scenario: 5
    k_t: 0.99
    correction_time_s: 0.05
    axes: {mass_mean: [0.15, 14.85, 0.3], mass_sigma: [0.04, 0.04, 0.01]}
    coefficient: beta_5
    baseline: s5-t005-line
    figures: [fig-8.18]
    claim: "Fig. 8.18's own setting (k_t 0.99, t_1 0.05 s): more singularities than
      Fig. 8.13 (k_t 0.9, t_1 0.05 s), scenario-5 run time 1.25 s"
  s4-kt099:
    scenario: 4
    k_t: 0.99
    correction_time_s: 0.2
    axes: {mass_mean: [6.0, 9.0, 0.3], mass_sigma: [1.5, 2.4, 0.3]}
    coefficient: beta_7
    line: {mass_sigma: [1.5, 1.8, 2.1, 2.4]}
    baseline: shipped
    figures: [fig-8.17, fig-8.19, fig-8.20, fig-8.21]
    claim: "singularities increase massively with k_t = 0.99 (Fig. 8.16 vs 8.17)"
published:
  singular_intervals: {2: 29, 4: 96, 5: 223}   # k_t 0.9, t_1 0.2 s: Tables 8.1-8.3
  scenario5_t_f_kt09_s: 1.35    # section 8.3: scenario 5 "von 1,35 sec auf 1,25 sec"
  scenario5_t_f_kt099_s: 1.25   # (k_t 0.9 -> 0.99, Fig. 8.18 caption t_f = 1.25 s)
  inequality_constraints: 3800                 # section 8.2: "3800 UNB"
  active_percent: [15.2, 16.8]                 # Figs. 8.28/8.29: range over the scenarios
  inactive_percent: [83.2, 84.8]
shares:                     # Figs. 8.28/8.29 beside the stored (strictly) active sets:
  near_bands: [0.01, 0.05]  # rows within this fraction of their bound, max(1, |bound|) scaled
  near_samples: 25          # at this many grid points per database, equally spaced
sigma_sweep:                # Figs. 8.4, 8.34, 8.35: robust stage-0 optima over sigma_0
  mean_kg: 10.0
  start_kg: 0.5             # the captions give no range; the text's singularities of
  stop_kg: 20.0             # gamma_beta3 at 16.5 and 16.7 kg lie inside, Fig. 10.19 uses
  step_kg: 0.5              # sigma up to 20 kg
  multistart_every: 10      # a multistart check every this many points (and at both ends)
  published_singular_sigma_kg: [16.5, 16.7]   # gamma_beta3* (Fig. 8.35); gamma_beta4*: none
  quick_points: 3           # points of the quick mode (tests)
