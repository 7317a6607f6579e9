# The as-published database builds (`aostp study as-published`, aostp_bench/study_as_published.py):
# grids solved the dissertation's way (aostp_planner/database/as_published.py), their
# singularity intervals of criterion (8.7) next to Tables 8.1-8.4 and the normal build.
# Loaded by aostp_bench.study_as_published.load_as_published_config.
directory: build/as-published   # where the builds were written (repository-relative)
normal_jumps: docs/results/jumps{scenario}.json   # the normal build's `aostp db jumps --json`
runs:
  # id: one build, `aostp db build --scenario N --as-published MODE [--axis NAME=A:B:STEP]
  #   --output <directory>/<id>.npz`; its jumps (if run) in <directory>/<id>.jumps.json
  #   (`aostp db jumps --scenario N --path <file> [--axis ...] --json`).
  # axes: the grid cut to these (start, stop, step) (a window or a subset of lines); runs of
  #   one scenario and mode are pooled and scaled to the full grid by the interval count.
  scenario2-continuation: {scenario: 2, mode: continuation}
  # scenario 2 cold: three windows of 75 points, 3.75 kg apart from 0.15 kg (a fourth at
  # 11.40 kg did not fit the compute budget)
  scenario2-independent-w1: {scenario: 2, mode: independent, axes: {mass: [0.15, 0.89, 0.01]}}
  scenario2-independent-w2: {scenario: 2, mode: independent, axes: {mass: [3.90, 4.64, 0.01]}}
  scenario2-independent-w3: {scenario: 2, mode: independent, axes: {mass: [7.65, 8.39, 0.01]}}
  # the first window again with IPOPT stopped early (tol, acceptable and complementarity
  # tolerance 1e-4: the published solver may have stopped early)
  scenario2-independent-tol1e-4-w1: {scenario: 2, mode: independent, solver_tol: 1.0e-4,
                                     axes: {mass: [0.15, 0.89, 0.01]}}
  # scenario 4: the lines sigma_0 = 1.6 and 3.1 kg (Table 8.2: 2 and 6 intervals)
  scenario4-independent: {scenario: 4, mode: independent,
                          axes: {mass_sigma: [1.6, 3.1, 1.5]}}
  scenario4-continuation: {scenario: 4, mode: continuation,
                           axes: {mass_sigma: [1.6, 3.1, 1.5]}}
  # scenario 5: the line sigma_1 = 0.04 kg of Figs. 8.38/8.41 (Table 8.3: 31 intervals);
  # cold: its half 0.15..7.62 kg (regions 1 and 2 of Fig. 8.38), continuation: all of it
  scenario5-independent: {scenario: 5, mode: independent,
                          axes: {mass_mean: [0.15, 7.62, 0.03], mass_sigma: [0.04, 0.04, 0.01]}}
  scenario5-continuation: {scenario: 5, mode: continuation,
                           axes: {mass_sigma: [0.04, 0.04, 0.01]}}
  # scenario 6: the theta_1f = 2.354 rad slice (Table 8.4: 13 intervals); scenario 7 (none
  # published) did not fit the compute budget
  scenario6-independent: {scenario: 6, mode: independent,
                          axes: {theta_f1: [2.354, 2.354, 0.001]}}
published:
  # Tables 8.1-8.4 (section 8.3.5) as printed: the total the text states and, per line (a
  # value of line_axis; Table 8.4: per theta_1f slice, summed over its 11 theta_2f lines),
  # the count of the table's rows. The printed totals and the rows disagree: Table 8.2's rows
  # sum to 97 (printed 96), Table 8.3's to 143 (printed 223), Table 8.4's to 62 (printed 64).
  2: {table: "8.1", total: 29, intervals: 1495, line_axis: "", line_values: [],
      line_counts: [], row_intervals: 1495}
  4:
    table: "8.2"
    total: 96
    intervals: 3000
    line_axis: mass_sigma
    line_values: [1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0,
                  3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9, 4.0, 4.1, 4.2, 4.3, 4.4, 4.5]
    line_counts: [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3,
                  6, 4, 2, 3, 5, 4, 4, 5, 4, 4, 5, 5, 5, 3, 3]
    row_intervals: 100
  5:
    table: "8.3"
    total: 223
    intervals: 2475
    line_axis: mass_sigma
    line_values: [0.02, 0.03, 0.04, 0.05, 0.06]
    line_counts: [40, 28, 31, 18, 26]
    row_intervals: 495
  6:
    table: "8.4"
    total: 64
    intervals: 1210
    line_axis: theta_f1
    line_values: [2.345, 2.346, 2.347, 2.348, 2.349, 2.350, 2.351, 2.352, 2.353, 2.354, 2.355]
    line_counts: [0, 3, 2, 2, 1, 7, 4, 7, 10, 13, 13]
    row_intervals: 110
  7: {table: "8.4 (text 8.3.4)", total: 0, intervals: 1210, line_axis: theta_f1,
      line_values: [], line_counts: [], row_intervals: 1210}
