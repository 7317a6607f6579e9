# Trajectory databases of section 8.1 (dissertation (8.37)-(8.41)): one grid per scenario.
# axes: the varying input components, each from start to stop (inclusive) in steps of step.
# fixed: the other input components; mass_mean and mass_sigma that are neither axes nor fixed
# (and no mass axis) take the category prior of aostp_common/config/cell_constants.yaml.
# direction: the axis along which the singularity
# criterion (8.7) runs and along which the build continues (warm starts along grid lines).
# sensitivities: the components of d gamma*/d p_E stored at every point.
# fallback (section 8.3.6): solve (principle 1), keep_previous (principle 3),
# reference (principle 2, keep theta_0R), approximate (scenario 6), none.
# Loaded by aostp_planner.database.spec.load_grids (schema: GridsFile, ScenarioGrid there).
# reference (theta_0R, the stage-0 robust trajectory the stage-1 databases start from at t_1):
# the category prior and t_1_s of cell_constants.yaml, not repeated here.
build:               # defaults; a scenario may override any of them under its own build:
  chunk: 200          # grid points per work unit along a line (continuation inside a unit)
  anchor_spacing: 200 # a multistart anchor every this many points along a line ...
  anchor_lines: 1     # ... on every this-many-th grid line in each cross direction
  best_of_rounds: 3   # rounds of propagation across the units' boundaries, at most
  switch_multistart: 1  # 1: a multistart where the sweep's coefficients jump (8.7)
  backward_pass: 0    # 1: every point also re-solved once from its right neighbour
  interval_checks: 3  # lookups per interval after the build (1/4, 1/2, 3/4 of the step) ...
  inner_per_interval: 3  # ... and at most this many optima stored inside an interval where
                         # neither node's prediction verifies (0: none stored)
scenarios:
  2:
    stage: 0
    axes:
      - {name: mass, start: 0.15, stop: 15.10, step: 0.01}
    fixed: {}
    direction: mass
    sensitivities: [mass]
    fallback: solve
    # 4 segments; many nearby optima: a backward pass; the multistarts at (8.7) jumps found
    # nothing better than continuation here (same objective at every point), so none
    build: {chunk: 374, anchor_spacing: 374, backward_pass: 1, switch_multistart: 0}
  4:
    stage: 0
    axes:
      - {name: mass_mean, start: 6.0, stop: 9.0, step: 0.03}
      - {name: mass_sigma, start: 1.6, stop: 4.5, step: 0.1}
    fixed: {}
    direction: mass_mean
    sensitivities: [mass_mean, mass_sigma]
    fallback: keep_previous
    build: {anchor_lines: 5}
  5:
    stage: 1
    axes:
      - {name: mass_mean, start: 0.15, stop: 15.0, step: 0.03}
      - {name: mass_sigma, start: 0.02, stop: 0.06, step: 0.01}
    fixed: {}
    direction: mass_mean
    sensitivities: [mass_mean, mass_sigma]
    fallback: reference
    build: {chunk: 248, anchor_spacing: 248, anchor_lines: 4}
  6:
    stage: 1
    axes:
      - {name: theta_f1, start: 2.345, stop: 2.355, step: 0.001}
      - {name: theta_f2, start: 1.042, stop: 1.052, step: 0.001}
      - {name: theta_f3, start: 0.780, stop: 0.790, step: 0.001}
    fixed: {}                           # mass_mean, mass_sigma: the category prior
    direction: theta_f3
    sensitivities: [theta_f1, theta_f2, theta_f3]
    fallback: approximate
    build: {anchor_lines: 10}
  7:
    stage: 0
    axes:
      - {name: theta_f1, start: 2.345, stop: 2.355, step: 0.001}
      - {name: theta_f2, start: 1.042, stop: 1.052, step: 0.001}
      - {name: theta_f3, start: 0.780, stop: 0.790, step: 0.001}
    fixed: {}                           # mass_mean, mass_sigma: the category prior
    direction: theta_f3
    sensitivities: [theta_f1, theta_f2, theta_f3]
    fallback: none
    build: {anchor_lines: 10}
