# The reproduction catalogue: one entry per table and figure of the dissertation's chapters 8-11.
# Rendered by `aostp report --reproduction` (aostp_bench/reproduction.py); "ours" values are read
# from the evidence files by key at render time. Schema: reproduction.py validate().
title: Reproduction of the dissertation's chapters 8-11
source: the German text of the dissertation; captions "Tabelle N.M:" and "Abbildung N.M:" of chapters 8-11 were
  extracted once into caption_ids
statuses:
  REPRODUCED: our value or figure agrees (within the tolerance where one is given)
  DIFFERS: we have our side and it differs; the reason says why
  NOT_YET: our side is missing; the reason says what is needed
  NOT_APPLICABLE: nothing to reproduce; the reason says why
work_items:
  jump-curves: export the course of the jump heights over the grid and over time from `aostp db jumps` (today only
    their maxima, Tables 9.1-9.5) and plot them
  trajectory-families: a study that plans (solve or database lookup) at the published parameter values and plots
    the trajectory families (TCP paths, theta_i(t), beta(t) / beta(s))
  kt099-t005-databases: build the k_t = 0.99 and t_1 = 0.05 s databases (aostp db build with that weighting / correction
    time), then their coefficient curves, run times and energies
  db4-sigma-sweep: a sigma_0 sweep of robust solves at mean 10 kg (outside our database-4 grid)
  active-set-shares: the per-scenario shares of active / inactive inequality constraints from the stored active
    sets of the databases
  error-curves: the approximation-error curves over the grid (e_0, e_1 outside, Delta gamma inside)
# Every caption "Tabelle N.M:" / "Abbildung N.M:" of chapters 8-11 in the text, extracted once.
caption_ids: [
  table-8.1, table-8.2, table-8.3, table-8.4, fig-8.1, fig-8.2, fig-8.3, fig-8.4, fig-8.5,
  fig-8.6, fig-8.7, fig-8.8, fig-8.9, fig-8.10, fig-8.11, fig-8.12, fig-8.13, fig-8.14, fig-8.15,
  fig-8.16, fig-8.17, fig-8.18, fig-8.19, fig-8.20, fig-8.21, fig-8.22, fig-8.23, fig-8.24,
  fig-8.25, fig-8.26, fig-8.27, fig-8.28, fig-8.29, fig-8.30, fig-8.31, fig-8.32, fig-8.33,
  fig-8.34, fig-8.35, fig-8.36, fig-8.37, fig-8.38, fig-8.39, fig-8.40, fig-8.41, fig-8.42,
  fig-8.43, fig-8.44, fig-8.45, fig-8.46, fig-8.47, table-9.1, table-9.2, table-9.3, table-9.4,
  table-9.5, fig-9.1, fig-9.2, fig-9.3, fig-9.4, fig-9.5, fig-9.6, fig-9.7, fig-9.8, fig-9.9,
  fig-9.10, fig-9.11, fig-9.12, fig-9.13, fig-9.14, fig-9.15, fig-9.16, fig-9.17, fig-9.18,
  fig-9.19, fig-9.20, fig-9.21, fig-9.22, fig-9.23, fig-9.24, fig-9.25, fig-9.26, fig-9.27,
  fig-9.28, fig-9.29, fig-9.30, fig-9.31, fig-9.32, fig-9.33, fig-9.34, fig-9.35, fig-9.36,
  fig-9.37, fig-9.38, fig-9.39, fig-9.40, fig-9.41, fig-9.42, fig-9.43, fig-9.44, fig-9.45,
  fig-9.46, fig-9.47, fig-9.48, fig-9.49, fig-9.50, fig-9.51, fig-9.52, fig-9.53, fig-9.54,
  fig-9.55, fig-9.56, fig-10.1, fig-10.2, fig-10.3, fig-10.4, fig-10.5, fig-10.6, fig-10.7,
  fig-10.8, fig-10.9, fig-10.10, fig-10.11, fig-10.12, fig-10.13, fig-10.14, fig-10.15, fig-10.16,
  fig-10.17, fig-10.18, fig-10.19, fig-10.20, fig-10.21, fig-10.22, fig-10.23, fig-10.24,
  fig-10.25, fig-10.26, fig-10.27, fig-10.28, fig-10.29, fig-10.30, fig-10.31, fig-10.32,
  fig-10.33, fig-10.34, fig-10.35, fig-10.36, fig-10.37, fig-10.38, fig-10.39, fig-10.40,
  fig-10.41, fig-10.42, fig-10.43, fig-10.44, fig-10.45, fig-10.46, fig-10.47, fig-10.48,
  table-11.1, fig-11.1, fig-11.2, fig-11.4, fig-11.5, fig-11.6]
# Numbers the text skips (no caption there).
missing_captions: [fig-11.3]
entries:
- id: table-8.1
  kind: table
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 2 - Anzahl der Singularitätsintervalle aufgrund von Verletzungen des Singularitätskriteriums
    (8.7) Die angegebenen Prozentsätze beziehen ...
  title: 'Scenario 2: number of singularity intervals (criterion (8.7)), of 1495 intervals in m'
  shows: count of grid intervals of database 2 violating the singularity criterion
  published: 29 of 1495 intervals
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima'
  evidence:
  - docs/results/jumps2.json
  - docs/results/studies/weighting.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
  values:
  - label: singularity intervals, database 2
    published: 29
    unit: ''
    ours:
      path: docs/results/jumps2.json
      key: singular_intervals
  figure: singularities
- id: table-8.2
  kind: table
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 4 - Anzahl der Singularitätsintervalle aufgrund von Verletzungen des Singularitätskriteriums
    (8.7) in $\bar{m}_0$ -Richtung mit $\sigma_0$ ...
  title: 'Scenario 4: singularity intervals along m_0 per sigma_0 line (100 intervals per line)'
  shows: per-sigma_0 counts of intervals of database 4 violating (8.7)
  published: sum 96 (2-6 per sigma_0 line, 2-6 %)
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima. The printed rows add up to 97
    (per-line counts), the printed sum is 96'
  evidence:
  - docs/results/jumps4.json
  - docs/results/studies/weighting.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
  values:
  - label: singularity intervals, database 4 (sum)
    published: 96
    unit: ''
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
  - label: sigma_0 = 3.1 kg line (the largest)
    published: 6
    unit: ''
    ours:
      path: docs/results/jumps4.json
      key: singular_per_line.15
  figure: singularities
- id: table-8.3
  kind: table
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 5 - Anzahl der Singularitätsintervalle aufgrund von Verletzungen des Singularitätskriteriums
    (8.7) in $\bar{m}_1$ -Richtung mit $\sigma_1$ ...
  title: 'Scenario 5: singularity intervals along m_1 per sigma_1 line (495 intervals per line)'
  shows: per-sigma_1 counts of stage-1 intervals of database 5 violating (8.7)
  published: 40 / 28 / 31 / 18 / 26 for sigma_1 = 0.02..0.06 kg, sum 223
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima. The printed rows add up to 143,
    the printed sum (and Fig. 8.41) says 223'
  evidence:
  - docs/results/jumps5.json
  - docs/results/studies/weighting.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
  values:
  - label: singularity intervals, database 5 (printed sum)
    published: 223
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
  - label: sigma_1 = 0.02 kg line
    published: 40
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.0
  - label: sigma_1 = 0.03 kg line
    published: 28
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.1
  - label: sigma_1 = 0.04 kg line
    published: 31
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.2
  - label: sigma_1 = 0.05 kg line
    published: 18
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.3
  - label: sigma_1 = 0.06 kg line
    published: 26
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.4
  figure: singularities
- id: table-8.4
  kind: table
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 6 - Anzahl der Singularitätsintervalle aufgrund von Verletzungen des Singularitätskriteriums
    (8.7) in $\theta_{3f}$ -Richtung mit ...
  title: 'Scenario 6: singularity intervals along theta_3f per theta_1f slice (110 intervals per slice)'
  shows: per-theta_1f-slice counts (summed over theta_2f) of stage-1 intervals of database 6 violating (8.7)
  published: sum 64 (0-15 per slice)
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima. The printed rows add up to 62,
    the printed sum is 64 (the last row''s 13.63 % is 15 of 110, not 13)'
  evidence:
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  - docs/results/studies/weighting.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
  values:
  - label: singularity intervals, database 6 (sum)
    published: 64
    unit: ''
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
  - label: 'database 7 (the text: no singularity interval)'
    published: 0
    unit: ''
    ours:
      path: docs/results/jumps7.json
      key: singular_intervals
  figure: singularities
- id: fig-8.1
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Steigungsdreiecke der Datenbasis des Szenarios 2
  title: Slope triangles of the scenario-2 database (the absolute-slope part of criterion (8.7))
  shows: Slope triangles of the scenario-2 database (the absolute-slope part of criterion (8.7))
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.2
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Singularitätsstelle $m_s$ mit benachbarten Gitterpunkten $m_s^-$ und $m_s^+$
  title: Singularity point m_s with its neighbouring grid points m_s- and m_s+
  shows: Singularity point m_s with its neighbouring grid points m_s- and m_s+
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.3
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 5 - $\gamma_{\beta_4}^*$ in Abhängigkeit von $\bar{m}_1$ bei $\sigma_1 = 0.04 \text{ kg}$
    für $k_t = 0.9$ , $k_e = 0.1$ , $t_0 = 0.0 \text{ ...
  title: 'Scenario 5: gamma_beta4* over the estimate mean m_1 at sigma_1 = 0.04 kg (k_t 0.9, t_1 0.2 s, t_f 1.35
    s)'
  shows: 'one stage-1 coefficient along the m_1 grid line: many near-vertical steps (numerical singularities)'
  published: many singularities along m_1 (stage 1)
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - docs/results/jumps5.json
  command: aostp db build --scenario 5 --workers 2
  values: &id001
  - label: singularity intervals on the sigma_1 = 0.04 kg line (Table 8.3)
    published: 31
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_per_line.2
  db_line:
    scenario: 5
    coefficient: beta_4
    fixed:
      mass_sigma:
      - 0.04
- id: fig-8.4
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Koeffizient $\gamma_{\beta_4}^*$ in Abhängigkeit von $\sigma_0$ bei $\bar{m}_0 = 10.0 \text{ kg}$
    für $k_t = 0.9$ , $k_e = 0.1$ , $t_0 = 0.0 \text{ ...
  title: gamma_beta4* over sigma_0 at mean m_0 = 10.0 kg (stage 0, k_t 0.9)
  shows: 'a stage-0 coefficient over the standard deviation: a clear dependence on sigma_0 but no singularities'
  published: smooth in sigma_0, no singularity
  status: NOT_YET
  reason: our database 4 covers mean 6.0-9.0 kg only; needs a sigma_0 sweep of robust solves at 10 kg
  work: db4-sigma-sweep
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
- id: fig-8.5
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Approximationsmethoden und -fehler in der Datenbasis des Szenarios 2
  title: Approximation methods (order 0 and 1) and their errors in the scenario-2 database
  shows: Approximation methods (order 0 and 1) and their errors in the scenario-2 database
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.6
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Abarbeitungsreihenfolge für Singularitäts- und Entscheidungskriterium
  title: Order in which the singularity and the decision criterion are applied
  shows: Order in which the singularity and the decision criterion are applied
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.7
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Fall 2 - Fehler der Approximationsverfahren 0-ter und 1-ter Ordnung bei positiver Steigung
  title: 'Case 2: errors of order-0 and order-1 approximation at a positive slope'
  shows: 'Case 2: errors of order-0 and order-1 approximation at a positive slope'
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.8
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Fall 3 - Fehler der Approximationsverfahren 0-ter und 1-ter Ordnung bei negativer Steigung
  title: 'Case 3: errors of order-0 and order-1 approximation at a negative slope'
  shows: 'Case 3: errors of order-0 and order-1 approximation at a negative slope'
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.9
  kind: figure
  chapter: 8
  section: '8'
  caption_de: 'Außerhalb von Singularitätsintervallen: Funktion $\tilde{\gamma}_k^g$ als Abfolge von Sprung- und
    Rampenfunktionen infolge der Anwendung des ...'
  title: 'Outside singularity intervals: gamma_k^g as a sequence of steps and ramps from the decision criterion'
  shows: 'Outside singularity intervals: gamma_k^g as a sequence of steps and ramps from the decision criterion'
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.10
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 2 - in den 10 hintereinanderliegenden Intervallen zwischen $m = 10.96 \text{ kg}$ und $m
    = 11.06 \text{ kg}$ werden nach Auswertung des ...
  title: 'Scenario 2: ten consecutive intervals between m = 10.96 and 11.06 kg approximated only to order 0'
  shows: a stretch of the scenario-2 grid where the decision criterion (8.27)/(8.28) picks order 0 for every coefficient
  published: 10 intervals, 10.96-11.06 kg, order 0 only
  status: DIFFERS
  reason: 'the decision criterion (8.27)/(8.28) applied to the stored optima and sensitivities of our database (database/criteria.py
    first_order_flags, as the lookup does) picks first order for at least one coefficient in every interval: our
    grid lines are smooth, and d (q - d/2) > 0 wherever the derivative d and the secant slope q agree; the published
    order-0 stretches sit next to the dissertation''s singularities'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  command: aostp db build --scenario 2 --workers 2
  db_line:
    scenario: 2
    coefficient: beta_4
    panel: order0
- id: fig-8.11
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 5 - in den 12 Intervallen ( $\bar{m}_1 = 4.23 \text{ kg}$ , $\bar{m}_0 = 4.26 \text{ kg}$
    ) mit jeweils $\sigma_1 = 0.02 \text{ kg}, 0.03 ...
  title: 'Scenario 5: the 12 intervals (around m_1 = 4.23-5.34 kg, various sigma_1) approximated only to order 0'
  shows: the stage-1 grid cells of database 5 where only order-0 approximation is used
  published: 12 intervals listed in the caption
  status: DIFFERS
  reason: 'the decision criterion (8.27)/(8.28) applied to the stored optima and sensitivities of our database (database/criteria.py
    first_order_flags, as the lookup does) picks first order for at least one coefficient in every interval: our
    grid lines are smooth, and d (q - d/2) > 0 wherever the derivative d and the secant slope q agree; the published
    order-0 stretches sit next to the dissertation''s singularities'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  command: aostp db build --scenario 5 --workers 2
  db_line:
    scenario: 5
    coefficient: beta_4
    fixed:
      mass_sigma:
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
    panel: order0
- id: fig-8.12
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 5 - $\gamma_{\beta_5}^*$ auf Stufe 1 in Abhängigkeit von $\bar{m}_1$ bei $\sigma_1 = 0.04
    \text{ kg}$ für $k_t = 0.9$ , $k_e = 0.1$ , $t_0 = ...
  title: 'Scenario 5: stage-1 gamma_beta5* over m_1 at sigma_1 = 0.04 kg (k_t 0.9, t_1 0.2 s)'
  shows: a stage-1 coefficient along m_1 with many singularities (compare with Fig. 8.13, t_1 = 0.05 s)
  published: many singularities at t_1 = 0.2 s
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - docs/results/jumps5.json
  command: aostp db build --scenario 5 --workers 2
  values: *id001
  db_line:
    scenario: 5
    coefficient: beta_5
    fixed:
      mass_sigma:
      - 0.04
- id: fig-8.13
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 5 - $\gamma_{\beta_5}^*$ auf Stufe 1 in Abhängigkeit von $\bar{m}_1$ bei $\sigma_1 = 0.04
    \text{ kg}$ für $k_t = 0.9$ , $k_e = 0.1$ , $t_0 = ...
  title: 'Scenario 5: stage-1 gamma_beta5* over m_1 at sigma_1 = 0.04 kg with t_1 = 0.05 s'
  shows: 'the same coefficient with an earlier correction time: far fewer singularities'
  published: the number of stage-1 singularities drops drastically with t_1 = 0.05 s
  status: NOT_YET
  reason: the database for this weighting / correction time was not built (only k_t = 0.9, k_e = 0.1, t_1 = 0.2
    s databases exist); needs `aostp db build` with that configuration, then the coefficient curve
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.14
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 2 - $\gamma_{\beta_5}^*$ in Abhängigkeit von $m$ für $k_t = 0.9$ , $k_e = 0.1$
  title: 'Scenario 2: gamma_beta5* over m (k_t 0.9, k_e 0.1)'
  shows: 'a stage-0 coefficient of database 2 over the mass: few singularities (compare with Fig. 8.15)'
  published: few singularities at k_t = 0.9
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database 2: one branch switch between 4.89 and 4.90 kg (gamma_beta4
    0.23 -> 2.40, gamma_theta3,7 0.83 -> 1.24) and four small steps at 1.05, 2.20, 3.41 and 4.84 kg are its 5 intervals
    violating (8.7), against the published 29 at other masses; our build keeps each line on one optimum branch (database/build.py)
    where the dissertation solved every grid point independently with SQP. At our switch only 0.19 % of the constraint
    rows change status (the dissertation: at least 0.8 % at every singularity), so the 0.8 % rule does not carry
    over to our discretisation (2596 rows per point)'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  - docs/results/jumps2.json
  command: aostp db build --scenario 2 --workers 2
  values:
  - label: singularity intervals of database 2 (Table 8.1)
    published: 29
    unit: ''
    ours:
      path: docs/results/jumps2.json
      key: singular_intervals
  db_line:
    scenario: 2
    coefficient: beta_5
- id: fig-8.15
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 2 - $\gamma_{\beta_5}^*$ in Abhängigkeit von $m$ für $k_t = 0.99$ , $k_e = 0.01$
  title: 'Scenario 2: gamma_beta5* over m (k_t 0.99, k_e 0.01)'
  shows: 'the same coefficient with a stronger time weighting: massively more singularities'
  published: singularities increase massively with k_t = 0.99
  status: NOT_YET
  reason: the database for this weighting / correction time was not built (only k_t = 0.9, k_e = 0.1, t_1 = 0.2
    s databases exist); needs `aostp db build` with that configuration, then the coefficient curve
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.16
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 4 - $\gamma_{\beta_7}^*$ in Abhängigkeit von $\bar{m}_0$ bei $\sigma_0 = 1.5 \text{ kg} +
    \iota \cdot 0.1 \text{ kg}$ , $\iota = 0, 1, 2, ...
  title: 'Scenario 4: gamma_beta7* over m_0 for sigma_0 = 1.5-2.4 kg (k_t 0.9)'
  shows: a stage-0 robust coefficient over the mean for ten sigma lines (compare with Fig. 8.17)
  published: few singularities at k_t = 0.9
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP; our grid starts at sigma_0 = 1.6 kg (the published 1.5 kg line is not in it)'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
  command: aostp db build --scenario 4 --workers 2
  db_line:
    scenario: 4
    coefficient: beta_7
    fixed:
      mass_sigma:
      - 1.6
      - 1.7
      - 1.8
      - 1.9
      - 2.0
      - 2.1
      - 2.2
      - 2.3
      - 2.4
- id: fig-8.17
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 4 - $\gamma_{\beta_7}^*$ in Abhängigkeit von $\bar{m}_0$ bei $\sigma_0 = 1.5 \text{ kg} +
    \iota \cdot 0.1 \text{ kg}$ , $\iota = 0, 1, 2, ...
  title: 'Scenario 4: gamma_beta7* over m_0 for sigma_0 = 1.5-2.4 kg (k_t 0.99)'
  shows: 'the same with k_t = 0.99: many more singularities'
  published: singularities increase massively with k_t = 0.99
  status: NOT_YET
  reason: the database for this weighting / correction time was not built (only k_t = 0.9, k_e = 0.1, t_1 = 0.2
    s databases exist); needs `aostp db build` with that configuration, then the coefficient curve
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.18
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 5 - $\gamma_{\beta_5}^*$ auf Stufe 1 in Abhängigkeit von $\bar{m}_1$ bei $\sigma_1 = 0.04
    \text{ kg}$ für $k_t = 0.99$ , $k_e = 0.01$ , $t_0 ...
  title: 'Scenario 5: stage-1 gamma_beta5* over m_1 at sigma_1 = 0.04 kg (k_t 0.99, t_1 0.05 s, t_f 1.25 s)'
  shows: 'the stage-1 coefficient with k_t = 0.99: more singularities; scenario-5 run time 1.25 s instead of 1.35
    s'
  published: scenario-5 run time 1.25 s at k_t = 0.99, t_1 = 0.05 s
  status: NOT_YET
  reason: 'the database for this weighting / correction time was not built (only k_t = 0.9, k_e = 0.1, t_1 = 0.2
    s databases exist); needs `aostp db build` with that configuration, then the coefficient curve. The run time
    differs, and not by another local optimum: the weighting study''s time/energy front (every verified local
    optimum of a multistart, at eight k_t from 0.9 to 0.99) has at k_t = 0.99 only optima of 0.98-0.99 s, and takes
    the published 1.25 s at k_t = 0.93; the published value fits an energy term weighted about 7.6 times more
    (k_e/k_t 0.076 against 0.0101) or a solve stopped before convergence, which the text does not let us tell
    apart. At k_t = 0.9 the same problem reproduces Table 11.1 within 1.2 %'
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
  values:
  - label: scenario-5 run time t_f, k_t 0.99, t_1 0.05 s
    published: 1.25
    unit: s
    ours:
      path: docs/results/studies/weighting.json
      key: rows[k_t=0.99,t_1=0.05].scenario5_t_f
  - label: k_t at which our front takes the published 1.25 s
    published: 0.99
    unit: '1'
    ours:
      path: docs/results/studies/weighting.json
      key: front.k_t_at_published_t_f
- id: fig-8.19
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 2 und 4 - Laufzeit in Abhängigkeit von $m$ und $\bar{m}_0$ bei $\sigma_0 = 1.5 \text{ kg}
    + \nu \cdot 0.1 \text{ kg}$ , $\nu = 0, 1, 2, ...
  title: 'Scenarios 2 and 4: run time over m and m_0 (sigma_0 = 1.5-2.4 kg), k_t 0.99'
  shows: run time of the deterministic (over m) and robust (over m_0, ten sigma lines) optima
  published: robust trajectories only marginally slower than deterministic ones
  status: NOT_YET
  reason: needs the k_t = 0.99 databases 2 and 4 (not built); the k_t = 0.99 nominal solve exists only at 7.5 kg
    (weighting study, stage-0 t_f 0.988 s)
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.20
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 2 und 4 - Energiebedarf in Abhängigkeit von $m$ und $\bar{m}_0$ bei $\sigma_0 = 1.5 \text{
    kg} + \iota \cdot 0.1 \text{ kg}$ , $\iota = 0, ...
  title: 'Scenarios 2 and 4: energy over m and m_0 (sigma_0 = 1.5-2.4 kg), k_t 0.99'
  shows: energy of the deterministic and robust optima
  published: robust trajectories need less energy than deterministic ones; energy grows with the mean
  status: NOT_YET
  reason: needs the k_t = 0.99 databases 2 and 4 (not built); the k_t = 0.99 nominal solve exists only at 7.5 kg
    (weighting study, stage-0 t_f 0.988 s)
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.21
  kind: figure
  chapter: 8
  section: '8'
  caption_de: Szenario 4 - Energiebedarf in Abhängigkeit von $\sigma_0$ bei $\bar{m}_0 = 6.0 \text{ kg} + \iota
    \cdot 0.3 \text{ kg}$ , $\iota = 0, 1, 2, \dots, 9$ ...
  title: 'Scenario 4: energy over sigma_0 for m_0 = 6.0-8.7 kg, k_t 0.99'
  shows: energy of robust optima over the standard deviation, ten mean lines
  published: energy decreases with growing sigma_0
  status: NOT_YET
  reason: needs the k_t = 0.99 databases 2 and 4 (not built); the k_t = 0.99 nominal solve exists only at 7.5 kg
    (weighting study, stage-0 t_f 0.988 s)
  work: kt099-t005-databases
  evidence:
  - docs/results/studies/weighting.json
  command: aostp study weighting --json docs/results/studies/weighting.json
- id: fig-8.22
  kind: figure
  chapter: 8
  section: 8.1.5
  caption_de: Szenario 6 - Solltrajektorien im Arbeitsraum für verschiedene Endpunkte $\theta_f$
  title: 'Scenario 6: workspace paths for different end points theta_f'
  shows: stage-1 paths branching at t_1 towards the grid of end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that evaluates the database optima at the grid points
    (database 6) and plots them; the databases exist'
  work: trajectory-families
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario6.npz
- id: fig-8.23
  kind: figure
  chapter: 8
  section: 8.1.5
  caption_de: Szenario 7 - Solltrajektorien im Arbeitsraum für verschiedene Endpunkte $\theta_f$
  title: 'Scenario 7: workspace paths for different end points theta_f'
  shows: stage-0 paths to the grid of end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that evaluates the database optima at the grid points
    (database 7) and plots them; the databases exist'
  work: trajectory-families
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario7.npz
- id: fig-8.24
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Eindimensionale Singularitätsintervalle (modellhaft)
  title: One-dimensional singularity intervals (model sketch)
  shows: One-dimensional singularity intervals (model sketch)
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.25
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Gestalt von analytischen Singularitäten im eindimensionalen Gitter
  title: Shape of analytic singularities in a one-dimensional grid
  shows: Shape of analytic singularities in a one-dimensional grid
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.26
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Singularitäten im zweidimensionalen Gitter
  title: Singularities in a two-dimensional grid
  shows: Singularities in a two-dimensional grid
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.27
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Eingangsvektor in einem Singularitätsintervall (Beispiel) - Da der Eingangsvektor $\mathbf{p}_E$ rechts
    von der effektiven Singularität $m_S$ liegt, ...
  title: 'Input vector inside a singularity interval (example: the nearest grid point is on the wrong branch)'
  shows: 'Input vector inside a singularity interval (example: the nearest grid point is on the wrong branch)'
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.28
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Szenarienweise prozentuale Darstellung der aktiven UNB
  title: Per-scenario share (%) of active inequality constraints
  shows: 'bar chart: percentage of active constraints in each scenario''s database'
  published: ''
  status: NOT_YET
  reason: the active sets are stored (bit-packed) in our databases, but the per-scenario shares of active / inactive
    inequality constraints have not been computed
  work: active-set-shares
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - packages/aostp_planner/aostp_planner/data/scenario6.npz
  - packages/aostp_planner/aostp_planner/data/scenario7.npz
- id: fig-8.29
  kind: figure
  chapter: 8
  section: '8.2'
  caption_de: Szenarienweise prozentuale Darstellung der inaktiven UNB
  title: Per-scenario share (%) of inactive inequality constraints
  shows: 'bar chart: percentage of inactive constraints in each scenario''s database'
  published: ''
  status: NOT_YET
  reason: the active sets are stored (bit-packed) in our databases, but the per-scenario shares of active / inactive
    inequality constraints have not been computed
  work: active-set-shares
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - packages/aostp_planner/aostp_planner/data/scenario6.npz
  - packages/aostp_planner/aostp_planner/data/scenario7.npz
- id: fig-8.30
  kind: figure
  chapter: 8
  section: 8.2.1
  caption_de: Szenario 2 - Koeffizient $\gamma_{\theta_{37}}^*$ sowie prozentualer Anteil der ihren Status wechselnden
    UNB
  title: 'Scenario 2: gamma_theta37* and the share of constraints changing status'
  shows: a path coefficient over m with the percentage of inequality constraints changing active/inactive status
  published: singularities at 0.54, 0.83, 0.90, 3.13, 6.45, 7.09, 7.94, 8.63 (and 13.84) kg, where 18.84 / 1.16
    / 0.92 / 1.10 / 3.58 / 1.95 / 1.37 / 2.52 / 0.84 % of the constraints change status (>= 0.8 %)
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database 2: one branch switch between 4.89 and 4.90 kg (gamma_beta4
    0.23 -> 2.40, gamma_theta3,7 0.83 -> 1.24) and four small steps at 1.05, 2.20, 3.41 and 4.84 kg are its 5 intervals
    violating (8.7), against the published 29 at other masses; our build keeps each line on one optimum branch (database/build.py)
    where the dissertation solved every grid point independently with SQP. At our switch only 0.19 % of the constraint
    rows change status (the dissertation: at least 0.8 % at every singularity), so the 0.8 % rule does not carry
    over to our discretisation (2596 rows per point)'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  - docs/results/jumps2.json
  command: aostp db build --scenario 2 --workers 2
  values:
  - label: singularity intervals of database 2 (Table 8.1)
    published: 29
    unit: ''
    ours:
      path: docs/results/jumps2.json
      key: singular_intervals
  db_line:
    scenario: 2
    coefficient: theta_3_7
    panel: status_change
- id: fig-8.31
  kind: figure
  chapter: 8
  section: 8.2.2
  caption_de: Szenario 4 - Koeffizient $\gamma_{\beta_4}^*$ in Abhängigkeit vom Erwartungswert $\bar{m}_0$ bei $\sigma_0
    = 1.5 \text{ kg} + \iota \cdot 0.3 \text{ ...
  title: 'Scenario 4: gamma_beta4* over m_0 for sigma_0 = 1.8-4.5 kg and the share of status changes'
  shows: a robust coefficient over the mean (ten sigma lines) with the status-change percentage
  published: four small singularities (the last three move with sigma_0); status changes >= 0.8 % there
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
  command: aostp db build --scenario 4 --workers 2
  db_line:
    scenario: 4
    coefficient: beta_4
    fixed: &id002
      mass_sigma:
      - 1.8
      - 2.1
      - 2.4
      - 2.7
      - 3.0
      - 3.3
      - 3.6
      - 3.9
      - 4.2
      - 4.5
    panel: status_change
- id: fig-8.32
  kind: figure
  chapter: 8
  section: 8.2.3
  caption_de: Szenario 5 - Koeffizient $\gamma_{\beta_4}^*$ in Abhängigkeit von $\bar{m}_1$ bei $\sigma_1 = 0.04
    \text{ kg}$ (rote Kurve) sowie prozentuale ...
  title: 'Scenario 5: gamma_beta4* over m_1 at sigma_1 = 0.04 kg and its % difference to the left neighbour'
  shows: the stage-1 coefficient (red) and its relative change per interval (green)
  published: 'four regions of singularities: m_1 3.63-7.47, 8.88-10.14, 13.59-13.65, 14.28-14.46 kg'
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - docs/results/jumps5.json
  command: aostp db build --scenario 5 --workers 2
  values: *id001
  db_line:
    scenario: 5
    coefficient: beta_4
    fixed:
      mass_sigma:
      - 0.04
    panel: relative_change
- id: fig-8.33
  kind: figure
  chapter: 8
  section: 8.2.3
  caption_de: Szenario 5 - prozentualer Anteil der ihren Status wechselnden UNB in Abhängigkeit vom Mittelwert $\bar{m}_1$
    bei $\sigma_1 = 0.04 \text{ kg}$
  title: 'Scenario 5: share of constraints changing status over m_1 at sigma_1 = 0.04 kg'
  shows: percentage of inequality constraints (3800 in the dissertation) changing status per interval along m_1
  published: above 0.8 % at the singularities of the four regions
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP; our discretisation has 2596 inequality rows per point, the dissertation 3800'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  command: aostp db build --scenario 5 --workers 2
  db_line:
    scenario: 5
    coefficient: beta_4
    fixed:
      mass_sigma:
      - 0.04
    panel: status_change
- id: fig-8.34
  kind: figure
  chapter: 8
  section: 8.2.4
  caption_de: Abhängigkeit des optimalen $\gamma_{\beta_4}^*$ -Koeffizienten von der Standardabweichung $\sigma_0$
    bei $\bar{m}_0 = 10.0 \text{ kg}$
  title: Optimal gamma_beta4* over sigma_0 at m_0 = 10.0 kg
  shows: dependence of a robust coefficient on the standard deviation
  published: smooth in sigma_0
  status: NOT_YET
  reason: our database 4 covers mean 6.0-9.0 kg only; needs a sigma_0 sweep of robust solves at 10 kg
  work: db4-sigma-sweep
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
- id: fig-8.35
  kind: figure
  chapter: 8
  section: 8.2.4
  caption_de: Abhängigkeit des optimalen $\gamma_{\beta_3}^*$ -Koeffizienten von der Standardabweichung $\sigma_0$
    bei $\bar{m}_0 = 10.0 \text{ kg}$
  title: Optimal gamma_beta3* over sigma_0 at m_0 = 10.0 kg
  shows: dependence of another robust coefficient on the standard deviation
  published: smooth in sigma_0
  status: NOT_YET
  reason: our database 4 covers mean 6.0-9.0 kg only; needs a sigma_0 sweep of robust solves at 10 kg
  work: db4-sigma-sweep
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
- id: fig-8.36
  kind: figure
  chapter: 8
  section: 8.3.1
  caption_de: Koeffizient $\gamma_{\theta_{3,7}}^*$ in Abhängigkeit von $m$ sowie Singularitätsintervalle
  title: gamma_theta3,7* over m with the singularity intervals (scenario 2)
  shows: a path coefficient over the mass with the intervals violating (8.7) marked
  published: 29 intervals (Table 8.1)
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database 2: one branch switch between 4.89 and 4.90 kg (gamma_beta4
    0.23 -> 2.40, gamma_theta3,7 0.83 -> 1.24) and four small steps at 1.05, 2.20, 3.41 and 4.84 kg are its 5 intervals
    violating (8.7), against the published 29 at other masses; our build keeps each line on one optimum branch (database/build.py)
    where the dissertation solved every grid point independently with SQP. At our switch only 0.19 % of the constraint
    rows change status (the dissertation: at least 0.8 % at every singularity), so the 0.8 % rule does not carry
    over to our discretisation (2596 rows per point)'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario2.npz
  - docs/results/jumps2.json
  command: aostp db build --scenario 2 --workers 2
  values:
  - label: singularity intervals of database 2 (Table 8.1)
    published: 29
    unit: ''
    ours:
      path: docs/results/jumps2.json
      key: singular_intervals
  db_line:
    scenario: 2
    coefficient: theta_3_7
    panel: criterion
- id: fig-8.37
  kind: figure
  chapter: 8
  section: 8.3.2
  caption_de: Koeffizient $\gamma_{\beta_4}^*$ in Abhängigkeit von $\bar{m}_0$ bei $\sigma_0 = 1.5 \text{ kg} +
    \iota \cdot 0.3 \text{ kg}$ , $\iota = 1, 2, \dots, ...
  title: gamma_beta4* over m_0 for sigma_0 = 1.8-4.5 kg with the singularity intervals (scenario 4)
  shows: a robust coefficient over the mean with the intervals violating (8.7) marked
  published: 96 intervals over all sigma_0 lines (Table 8.2)
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario4.npz
  - docs/results/jumps4.json
  command: aostp db build --scenario 4 --workers 2
  values:
  - label: singularity intervals of database 4 (Table 8.2)
    published: 96
    unit: ''
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
  db_line:
    scenario: 4
    coefficient: beta_4
    fixed: *id002
    panel: criterion
- id: fig-8.38
  kind: figure
  chapter: 8
  section: 8.3.3
  caption_de: Koeffizient $\gamma_{\beta_4}^*$ in Abhängigkeit vom Mittelwert $\bar{m}_1$ bei $\sigma_1 = 0.04 \text{
    kg}$ sowie Singularkriterium
  title: gamma_beta4* over m_1 at sigma_1 = 0.04 kg with the singularity criterion (scenario 5)
  shows: the stage-1 coefficient with the value of criterion (8.7) per interval
  published: 31 intervals on this line (Table 8.3)
  status: DIFFERS
  reason: 'ours is drawn from the stored optima of our database along the same line: smooth, without the near-vertical
    steps of the published curve, because our build keeps every grid line on one optimum branch (multistart anchors,
    continuation, a better branch carried outward: database/build.py) where the dissertation solved every grid point
    independently with SQP'
  evidence:
  - packages/aostp_planner/aostp_planner/data/scenario5.npz
  - docs/results/jumps5.json
  command: aostp db build --scenario 5 --workers 2
  values: *id001
  db_line:
    scenario: 5
    coefficient: beta_4
    fixed:
      mass_sigma:
      - 0.04
    panel: criterion
- id: fig-8.39
  kind: figure
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 2 - 29 Singularitätsintervalle gemäß des Singularitätskriteriums (8.7)
  title: 'Scenario 2: the 29 singularity intervals of criterion (8.7)'
  shows: where on the grid of database 2 the singularity intervals lie
  published: 29 intervals
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima (counts: Table 8.1)'
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
  values:
  - label: singularity intervals, database 2
    published: 29
    unit: ''
    ours:
      path: docs/results/jumps2.json
      key: singular_intervals
  figure: singularities
- id: fig-8.40
  kind: figure
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 4 - 96 Singularitätsintervalle gemäß des Singularitätskriteriums (8.7) in $\bar{m}_0$ -Richtung
    mit $\sigma_0$ als Parameter
  title: 'Scenario 4: the 96 singularity intervals of criterion (8.7) along the mean, sigma as parameter'
  shows: where on the grid of database 4 the singularity intervals lie
  published: 96 intervals
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima (counts: Table 8.2)'
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
  values:
  - label: singularity intervals, database 4
    published: 96
    unit: ''
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
  figure: singularities
- id: fig-8.41
  kind: figure
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 5 - 223 Singularitätsintervalle gemäß des Singularitätskriteriums (8.7) in $\bar{m}_1$ -Richtung
    mit $\sigma_1$ als Parameter
  title: 'Scenario 5: the 223 singularity intervals of criterion (8.7) along the mean, sigma as parameter'
  shows: where on the grid of database 5 the singularity intervals lie
  published: 223 intervals
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima (counts: Table 8.3)'
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
  values:
  - label: singularity intervals, database 5
    published: 223
    unit: ''
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
  figure: singularities
- id: fig-8.42
  kind: figure
  chapter: 8
  section: 8.3.5
  caption_de: Szenario 6 - Singularitätsintervalle aufgrund von Verletzungen des Singularitätskriteriums (8.7) in
    $\theta_{3f}$ -Richtung mit $\theta_{1f}$ als ...
  title: 'Scenario 6: singularity intervals along theta_3f with theta_1f as parameter'
  shows: where on the grid of database 6 the singularity intervals lie
  published: 64 intervals
  status: DIFFERS
  reason: 'our build keeps every grid line on one optimum branch (a multistart anchor per segment, continuation
    by warm active-set Newton steps, a better branch carried outward from each switch: database/build.py), so the
    stored optima are smooth and criterion (8.7) is violated in few or no intervals; the dissertation solved every
    grid point independently with SQP, whose solutions switch between local optima (counts: Table 8.4)'
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
  values:
  - label: singularity intervals, database 6
    published: 64
    unit: ''
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
  figure: singularities
- id: fig-8.43
  kind: figure
  chapter: 8
  section: '8.4'
  caption_de: Ablauf der Echtzeitapproximation
  title: Flow of the real-time approximation
  shows: Flow of the real-time approximation
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-8.44
  kind: figure
  chapter: 8
  section: '8.4'
  caption_de: Szenario 2, 4 und 5 - Fehler $e_0(m)$ und $e_1(m)$ bzw. $e_0(\bar{m})$ und $e_1(\bar{m})$ außerhalb
    von Singularitätsintervallen
  title: 'Scenarios 2, 4 and 5: errors e_0 and e_1 outside singularity intervals'
  shows: order-0 and order-1 approximation errors along the grid lines
  published: ''
  status: NOT_YET
  reason: the error curves over the grid are not drawn; the maxima of the real lookup error (the lookup against
    true solves between the grid points, the error the dissertation could not measure) are in jumpsN.json "offgrid"
  work: error-curves
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  command: aostp db jumps --scenario N --json
- id: fig-8.45
  kind: figure
  chapter: 8
  section: '8.4'
  caption_de: Szenario 2 - Fehler $\Delta\gamma = 0$ innerhalb von Singularitätsintervallen
  title: 'Scenario 2: error Delta gamma = 0 inside singularity intervals'
  shows: inside the singularity intervals the fallback (a full solve) has no approximation error
  published: zero error inside
  status: NOT_YET
  reason: the error curves over the grid are not drawn; the maxima of the real lookup error (the lookup against
    true solves between the grid points, the error the dissertation could not measure) are in jumpsN.json "offgrid";
    inside our 5 singular intervals of database 2 the verified neighbour choice is used, not a solve (largest coefficient
    error 2.9e-4 relative, "inside" in jumps2.json)
  work: error-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-8.46
  kind: figure
  chapter: 8
  section: '8.4'
  caption_de: Szenario 4 und 5 - Fehler $\Delta\gamma$ innerhalb von Singularitätsintervallen
  title: 'Scenarios 4 and 5: error Delta gamma inside singularity intervals'
  shows: approximation error of the fallback strategy inside the singularity intervals
  published: ''
  status: NOT_APPLICABLE
  reason: our databases 4 and 5 have no singularity interval (jumps4.json, jumps5.json), so there is no inside error
    to show
  evidence:
  - docs/results/jumps4.json
  - docs/results/jumps5.json
- id: fig-8.47
  kind: figure
  chapter: 8
  section: '8.4'
  caption_de: Szenario 6 - Fehler $\Delta\gamma$ innerhalb von Singularitätsintervallen
  title: 'Scenario 6: error Delta gamma inside singularity intervals'
  shows: approximation error of the fallback strategy inside the singularity intervals
  published: ''
  status: NOT_APPLICABLE
  reason: our database 6 has no singularity interval (jumps6.json)
  evidence:
  - docs/results/jumps6.json
- id: table-9.1
  kind: table
  chapter: 9
  section: '9.2'
  caption_de: Maximale relative Sprunghöhen $\Delta_r \tilde{\gamma}^{max}$ außer- und innerhalb der Singularitätszonen;
    der Wert in den Klammern gibt den ...
  title: Maximum relative jump heights Delta_r gamma^max of the coefficients outside / inside singularity zones
  shows: per scenario the largest relative coefficient jump (9.6), always at a velocity-profile coefficient
  published: outside 4.84 / 4.88 / 4.90 / 4.69 / 2.42 %; inside 0.0 / 18.33 / 422.32 / 18.71 % / none (scenarios
    2, 4, 5, 6, 7)
  status: DIFFERS
  reason: 'our grids are smooth (one optimum branch per line, see Table 8.1), so the jumps between neighbouring
    grid points outside singularity intervals are 1-3 orders of magnitude smaller; inside: our databases 4-7 have
    no singularity interval, and inside database 2''s five intervals we report the error of what the planner does
    there (the verified neighbour choice at the midpoint against a true optimum), not a jump'
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  command: aostp db jumps --scenario N --json > docs/results/jumpsN.json
  values:
  - label: scenario 2, outside
    published: 4.84
    unit: '%'
    ours:
      path: docs/results/jumps2.json
      key: outside.coeff_rel_max
      scale: 100.0
  - label: scenario 2, inside
    published: 0.0
    unit: '%'
    ours:
      path: docs/results/jumps2.json
      key: inside.coeff_rel_max
      scale: 100.0
  - label: scenario 4, outside
    published: 4.88
    unit: '%'
    ours:
      path: docs/results/jumps4.json
      key: outside.coeff_rel_max
      scale: 100.0
  - label: scenario 4, inside
    published: 18.33
    unit: '%'
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 5, outside
    published: 4.9
    unit: '%'
    ours:
      path: docs/results/jumps5.json
      key: outside.coeff_rel_max
      scale: 100.0
  - label: scenario 5, inside
    published: 422.32
    unit: '%'
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 6, outside
    published: 4.69
    unit: '%'
    ours:
      path: docs/results/jumps6.json
      key: outside.coeff_rel_max
      scale: 100.0
  - label: scenario 6, inside
    published: 18.71
    unit: '%'
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 7, outside
    published: 2.42
    unit: '%'
    ours:
      path: docs/results/jumps7.json
      key: outside.coeff_rel_max
      scale: 100.0
  figure: jumps
- id: table-9.2
  kind: table
  chapter: 9
  section: '9.3'
  caption_de: Absolute Sprunghöhen $\Delta\theta^{abs}$ (Szenario 2) bzw. $\Delta\bar{\theta}^{abs}$ (Szenarien
    4 bis 7) außer- und innerhalb der ...
  title: Absolute jump heights Delta theta^abs of the joint angles outside / inside singularity zones
  shows: per scenario the largest joint-angle difference between approximated and SQP trajectories
  published: outside 0.004 / 0.0046 / 0.011 / 0.008 / 0.0033 rad; inside 0.0 / 0.014 / 0.48 / 0.030 rad / none
  status: DIFFERS
  reason: 'our grids are smooth (one optimum branch per line, see Table 8.1), so the jumps between neighbouring
    grid points outside singularity intervals are 1-3 orders of magnitude smaller; inside: our databases 4-7 have
    no singularity interval, and inside database 2''s five intervals we report the error of what the planner does
    there (the verified neighbour choice at the midpoint against a true optimum), not a jump'
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  command: aostp db jumps --scenario N --json > docs/results/jumpsN.json
  values:
  - label: scenario 2, outside
    published: 0.004
    unit: rad
    ours:
      path: docs/results/jumps2.json
      key: outside.theta_abs_rad
  - label: scenario 2, inside
    published: 0.0
    unit: rad
    ours:
      path: docs/results/jumps2.json
      key: inside.theta_abs_rad
  - label: scenario 4, outside
    published: 0.0046
    unit: rad
    ours:
      path: docs/results/jumps4.json
      key: outside.theta_abs_rad
  - label: scenario 4, inside
    published: 0.014
    unit: rad
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 5, outside
    published: 0.011
    unit: rad
    ours:
      path: docs/results/jumps5.json
      key: outside.theta_abs_rad
  - label: scenario 5, inside
    published: 0.48
    unit: rad
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 6, outside
    published: 0.008
    unit: rad
    ours:
      path: docs/results/jumps6.json
      key: outside.theta_abs_rad
  - label: scenario 6, inside
    published: 0.03
    unit: rad
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 7, outside
    published: 0.0033
    unit: rad
    ours:
      path: docs/results/jumps7.json
      key: outside.theta_abs_rad
  figure: jumps
- id: table-9.3
  kind: table
  chapter: 9
  section: '9.3'
  caption_de: Absolute Sprunghöhen $\Delta\dot{\theta}^{abs}$ (Szenario 2) bzw. $\Delta\dot{\theta}^{abs}$ (Szenarien
    4 bis 7) außer- und innerhalb der ...
  title: Absolute jump heights Delta theta_dot^abs of the joint velocities outside / inside singularity zones
  shows: per scenario the largest joint-velocity difference (always at joint 3)
  published: outside 0.012 / 0.014 / 0.033 / 0.028 / 0.0074 rad/s; inside 0.0 / 0.077 / 1.26 / 0.1 rad/s / none
  status: DIFFERS
  reason: 'our grids are smooth (one optimum branch per line, see Table 8.1), so the jumps between neighbouring
    grid points outside singularity intervals are 1-3 orders of magnitude smaller; inside: our databases 4-7 have
    no singularity interval, and inside database 2''s five intervals we report the error of what the planner does
    there (the verified neighbour choice at the midpoint against a true optimum), not a jump'
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  command: aostp db jumps --scenario N --json > docs/results/jumpsN.json
  values:
  - label: scenario 2, outside
    published: 0.012
    unit: rad/s
    ours:
      path: docs/results/jumps2.json
      key: outside.thetadot_abs_radps
  - label: scenario 2, inside
    published: 0.0
    unit: rad/s
    ours:
      path: docs/results/jumps2.json
      key: inside.thetadot_abs_radps
  - label: scenario 4, outside
    published: 0.014
    unit: rad/s
    ours:
      path: docs/results/jumps4.json
      key: outside.thetadot_abs_radps
  - label: scenario 4, inside
    published: 0.077
    unit: rad/s
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 5, outside
    published: 0.033
    unit: rad/s
    ours:
      path: docs/results/jumps5.json
      key: outside.thetadot_abs_radps
  - label: scenario 5, inside
    published: 1.26
    unit: rad/s
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 6, outside
    published: 0.028
    unit: rad/s
    ours:
      path: docs/results/jumps6.json
      key: outside.thetadot_abs_radps
  - label: scenario 6, inside
    published: 0.1
    unit: rad/s
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 7, outside
    published: 0.0074
    unit: rad/s
    ours:
      path: docs/results/jumps7.json
      key: outside.thetadot_abs_radps
  figure: jumps
- id: table-9.4
  kind: table
  chapter: 9
  section: '9.4'
  caption_de: Absolute Sprunghöhen $\Delta A^{abs}$ außer- und innerhalb der Singularitätszonen; die Prozentwerte
    in den Klammer geben die relativen Sprunghöhen ...
  title: Absolute jump heights Delta A^abs of the TCP position norm outside / inside singularity zones
  shows: per scenario the largest TCP position difference
  published: outside 0.0042 / 0.0049 / 0.012 / 0.008 / 0.0033 m; inside 0.0 / 0.018 / 0.47 / 0.031 m / none
  status: DIFFERS
  reason: 'our grids are smooth (one optimum branch per line, see Table 8.1), so the jumps between neighbouring
    grid points outside singularity intervals are 1-3 orders of magnitude smaller; inside: our databases 4-7 have
    no singularity interval, and inside database 2''s five intervals we report the error of what the planner does
    there (the verified neighbour choice at the midpoint against a true optimum), not a jump'
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  command: aostp db jumps --scenario N --json > docs/results/jumpsN.json
  values:
  - label: scenario 2, outside
    published: 0.0042
    unit: m
    ours:
      path: docs/results/jumps2.json
      key: outside.A_abs_m
  - label: scenario 2, inside
    published: 0.0
    unit: m
    ours:
      path: docs/results/jumps2.json
      key: inside.A_abs_m
  - label: scenario 4, outside
    published: 0.0049
    unit: m
    ours:
      path: docs/results/jumps4.json
      key: outside.A_abs_m
  - label: scenario 4, inside
    published: 0.018
    unit: m
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 5, outside
    published: 0.012
    unit: m
    ours:
      path: docs/results/jumps5.json
      key: outside.A_abs_m
  - label: scenario 5, inside
    published: 0.47
    unit: m
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 6, outside
    published: 0.008
    unit: m
    ours:
      path: docs/results/jumps6.json
      key: outside.A_abs_m
  - label: scenario 6, inside
    published: 0.031
    unit: m
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 7, outside
    published: 0.0033
    unit: m
    ours:
      path: docs/results/jumps7.json
      key: outside.A_abs_m
  figure: jumps
- id: table-9.5
  kind: table
  chapter: 9
  section: '9.4'
  caption_de: Absolute Sprunghöhen $\Delta \dot{A}^{abs}$ außer- und innerhalb der Singularitätszonen; die Prozentwerte
    in den Klammer geben die relativen ...
  title: Absolute jump heights Delta A_dot^abs of the TCP velocity norm outside / inside singularity zones
  shows: per scenario the largest TCP velocity difference
  published: outside 0.015 / 0.018 / 0.038 / 0.034 / 0.013 m/s; inside 0.0 / 0.12 / 1.53 / 0.13 m/s / none
  status: DIFFERS
  reason: 'our grids are smooth (one optimum branch per line, see Table 8.1), so the jumps between neighbouring
    grid points outside singularity intervals are 1-3 orders of magnitude smaller; inside: our databases 4-7 have
    no singularity interval, and inside database 2''s five intervals we report the error of what the planner does
    there (the verified neighbour choice at the midpoint against a true optimum), not a jump'
  evidence:
  - docs/results/jumps2.json
  - docs/results/jumps4.json
  - docs/results/jumps5.json
  - docs/results/jumps6.json
  - docs/results/jumps7.json
  command: aostp db jumps --scenario N --json > docs/results/jumpsN.json
  values:
  - label: scenario 2, outside
    published: 0.015
    unit: m/s
    ours:
      path: docs/results/jumps2.json
      key: outside.Adot_abs_mps
  - label: scenario 2, inside
    published: 0.0
    unit: m/s
    ours:
      path: docs/results/jumps2.json
      key: inside.Adot_abs_mps
  - label: scenario 4, outside
    published: 0.018
    unit: m/s
    ours:
      path: docs/results/jumps4.json
      key: outside.Adot_abs_mps
  - label: scenario 4, inside
    published: 0.12
    unit: m/s
    ours:
      path: docs/results/jumps4.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 5, outside
    published: 0.038
    unit: m/s
    ours:
      path: docs/results/jumps5.json
      key: outside.Adot_abs_mps
  - label: scenario 5, inside
    published: 1.53
    unit: m/s
    ours:
      path: docs/results/jumps5.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 6, outside
    published: 0.034
    unit: m/s
    ours:
      path: docs/results/jumps6.json
      key: outside.Adot_abs_mps
  - label: scenario 6, inside
    published: 0.13
    unit: m/s
    ours:
      path: docs/results/jumps6.json
      key: singular_intervals
    compare: false
    note: 'the number of our singular intervals: none, so no inside jump'
  - label: scenario 7, outside
    published: 0.013
    unit: m/s
    ours:
      path: docs/results/jumps7.json
      key: outside.Adot_abs_mps
  figure: jumps
- id: fig-9.1
  kind: figure
  chapter: 9
  section: '9.1'
  caption_de: Ablauf der Echtzeitapproximation zur Bestimmung der absoluten Sprunghöhen $\Delta A^{max}$ der Norm
    des Positionsvektors des WZP und $\Delta ...
  title: Flow of the real-time approximation for the absolute jump heights of the TCP position and velocity norms
  shows: Flow of the real-time approximation for the absolute jump heights of the TCP position and velocity norms
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-9.2
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Szenario 2, 4 und 5 - Sprunghöhen $\Delta\tilde{\gamma}_k$ außerhalb von Singularitätsintervallen
  title: 'Scenarios 2, 4 and 5: jump heights Delta gamma_k outside singularity intervals'
  shows: coefficient jumps at the grid points outside singularity intervals
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.3
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: '*Sprunghöhen* $\Delta \tilde{\gamma}_k$ außerhalb von Singularitätsintervallen - Die Funktion $\tilde{\gamma}_k^{\sigma}(m^{\eta})$
    ist mit den ...'
  title: Jump heights Delta gamma_k outside singularity intervals (principle sketch)
  shows: Jump heights Delta gamma_k outside singularity intervals (principle sketch)
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-9.4
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Szenario 2 - Fehler $\Delta\gamma$ innerhalb von Singularitätsintervallen
  title: 'Scenario 2: error Delta gamma inside singularity intervals'
  shows: 'the coefficient error inside the singularity intervals (zero: full solve)'
  published: zero inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; our inside maximum (verified neighbour choice at the midpoints
    of our 5 intervals): jumps2.json "inside"'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.5
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Szenario 2 - Sprunghöhen $\Delta_r \tilde{\gamma}_3(m)$ (zum Koeffizienten $\gamma_{3\beta}$ gehörig)
  title: 'Scenario 2: relative jump heights Delta_r gamma_3(m) of coefficient gamma_3beta'
  shows: relative jumps of one velocity-profile coefficient over the mass
  published: maximum 4.84 %
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.6
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Szenario 2 - Verlauf des sich aus Sprüngen und Rampen zusammensetzenden Koeffizienten $\gamma_{3\beta}^g$
    in der Umgebung der *maximalen relativen ...
  title: 'Scenario 2: gamma_3beta^g (steps and ramps) around the maximum relative jump at m = 3.15 kg'
  shows: the approximated coefficient near its largest relative jump
  published: maximum at m = 3.15 kg
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.7
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Sollverläufe der Gelenkwinkelgeschwindigkeit $\dot{\theta}_{2_0}^n(t) := \dot{\theta}_{2_0}(t, \gamma^n)$
  title: Reference joint velocity theta_2dot_0(t, gamma^eta) at neighbouring grid points
  shows: joint-2 velocity profiles of the approximated trajectories
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.8
  kind: figure
  chapter: 9
  section: 9.1.1
  caption_de: Sollverläufe der Gelenkwinkelgeschwindigkeit $\dot{\theta}_{3_0}^\eta(t) := \dot{\theta}_{3_0}(t,
    \gamma^\eta)$
  title: Reference joint velocity theta_3dot_0(t, gamma^eta) at neighbouring grid points
  shows: joint-3 velocity profiles of the approximated trajectories
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.9
  kind: figure
  chapter: 9
  section: 9.1.2
  caption_de: Sprunghöhe $\Delta\theta_i(t, m)$ der Gelenkwinkel $\theta_i(t, \gamma^g(m^\eta))$ (Primzipskizze)
  title: Jump height Delta theta_i(t, m) of the joint angles (principle sketch)
  shows: Jump height Delta theta_i(t, m) of the joint angles (principle sketch)
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-9.10
  kind: figure
  chapter: 9
  section: 9.1.2
  caption_de: Szenario 2 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta\theta_3(m = 7.09 \text{ kg},
    t)$ (zum 3. Gelenk gehörig)
  title: 'Scenario 2: jump height Delta theta_3(m = 7.09 kg, t) over time'
  shows: time course of the joint-3 angle jump at the worst mass
  published: worst at m = 7.09 kg
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.11
  kind: figure
  chapter: 9
  section: 9.1.2
  caption_de: Szenario 2 - Sprunghöhen $\Delta\theta_3(m, t = 0.97 \text{ sec})$ in der Umgebung von $\Delta\theta^{abs}$
  title: 'Scenario 2: jump heights Delta theta_3(m, t = 0.97 s) around the maximum'
  shows: joint-3 angle jumps over the mass at the worst time
  published: 0.004 rad at t = 0.97 s
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.12
  kind: figure
  chapter: 9
  section: 9.1.2
  caption_de: Szenario 2 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta\dot{\theta}_3(m = 7.09 \text{
    kg}, t)$ (zum 3. Gelenk gehörig)
  title: 'Scenario 2: jump height Delta theta_3dot(m = 7.09 kg, t) over time'
  shows: time course of the joint-3 velocity jump at the worst mass
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.13
  kind: figure
  chapter: 9
  section: 9.1.3
  caption_de: Absolute Sprunghöhe $\Delta A(t)$ Norm des Positionsvektors des WZP (Prinzipskizze)
  title: Absolute jump height Delta A(t) of the TCP position norm (principle sketch)
  shows: Absolute jump height Delta A(t) of the TCP position norm (principle sketch)
  published: ''
  status: NOT_APPLICABLE
  reason: a principle sketch or flow chart of the method, no data to compare
- id: fig-9.14
  kind: figure
  chapter: 9
  section: 9.1.3
  caption_de: Szenario 2 - Norm des Positionsvektors des Werkzeugzentrierpunktes sowie seine Komponenten $x(t)$
    , $y(t)$ und $z(t)$ von mit SQP berechneten ...
  title: 'Scenario 2: TCP position norm and x, y, z of SQP trajectories'
  shows: the tool-centre-point position over time for the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.15
  kind: figure
  chapter: 9
  section: 9.1.3
  caption_de: Szenario 2 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta A(m = 7.09 \text{ kg}, t)$
  title: 'Scenario 2: jump height Delta A(m = 7.09 kg, t) over time'
  shows: time course of the TCP position-norm jump
  published: maximum 0.0042 m
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.16
  kind: figure
  chapter: 9
  section: 9.1.3
  caption_de: Szenario 2 - Norm des Geschwindigkeitsvektors und Geschwindigkeiten in x-, y- und z-Richtung von mit
    SQP berechneten Trajektorien
  title: 'Scenario 2: TCP velocity norm and x, y, z velocities of SQP trajectories'
  shows: the tool-centre-point velocity over time for the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.17
  kind: figure
  chapter: 9
  section: 9.1.3
  caption_de: Szenario 2 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta \dot{A}(m = 7.09 \text{ kg},
    t)$
  title: 'Scenario 2: jump height Delta A_dot(m = 7.09 kg, t) over time'
  shows: time course of the TCP velocity-norm jump
  published: maximum 0.015 m/s
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps2.json
  command: aostp db jumps --scenario 2 --json > docs/results/jumps2.json
- id: fig-9.18
  kind: figure
  chapter: 9
  section: 9.2.1
  caption_de: Szenario 4 - Sprunghöhe innerhalb von Singularitätsintervallen
  title: 'Scenario 4: jump heights inside singularity intervals'
  shows: coefficient jumps inside the intervals
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.19
  kind: figure
  chapter: 9
  section: 9.2.1
  caption_de: Szenario 4 - Sprunghöhen $\Delta_r \tilde{\gamma}_3(\bar{m}_0, \sigma_0 = 3.9 \text{ kg})$ ausserhalb
    (links, rot) und innerhalb (rechts, grün) der ...
  title: 'Scenario 4: relative jumps Delta_r gamma_3(m_0, sigma_0 = 3.9 kg) outside and inside'
  shows: relative jumps of gamma_3beta along one sigma line, outside (red) and inside (green)
  published: 4.88 % outside, 18.33 % inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.20
  kind: figure
  chapter: 9
  section: 9.2.1
  caption_de: Szenario 4 - Verlauf des sich aus Sprüngen und Rampen zusammensetzenden Koeffizienten $\gamma_{3\beta}^g$
    in der Umgebung der maximalen relativen ...
  title: 'Scenario 4: gamma_3beta^g around the maximum relative jump outside singularity intervals'
  shows: the approximated coefficient near its largest jump
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.21
  kind: figure
  chapter: 9
  section: 9.2.2
  caption_de: Szenario 5 - Sprunghöhe innerhalb von Singularitätsintervallen
  title: 'Scenario 5: jump heights inside singularity intervals'
  shows: coefficient jumps inside the intervals
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.22
  kind: figure
  chapter: 9
  section: 9.2.2
  caption_de: Szenario 5 - Sprunghöhen $\Delta_r \tilde{\gamma}_4(\bar{m}_1, \sigma_1 = 0.03 \text{ kg})$ ausserhalb
    (links, rot) und innerhalb (rechts, grün) der ...
  title: 'Scenario 5: relative jumps Delta_r gamma_4(m_1, sigma_1 = 0.03 kg) outside and inside'
  shows: relative jumps of gamma_4beta along one sigma line, outside and inside
  published: 4.90 % outside, 422.32 % inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.23
  kind: figure
  chapter: 9
  section: 9.2.2
  caption_de: Szenario 5 - Verlauf des sich aus Sprüngen und Rampen zusammensetzenden Koeffizienten $\gamma_{4\beta}^g$
    in der Umgebung der *maximalen relativen ...
  title: 'Scenario 5: gamma_4beta^g around the maximum relative jump outside singularity intervals'
  shows: the approximated coefficient near its largest jump
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.24
  kind: figure
  chapter: 9
  section: 9.2.3
  caption_de: Szenario 6 - Sprunghöhen innerhalb von Singularitätsintervallen
  title: 'Scenario 6: jump heights inside singularity intervals'
  shows: coefficient jumps inside the intervals
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.25
  kind: figure
  chapter: 9
  section: 9.2.3
  caption_de: Szenario 6 - Sprunghöhen $\Delta_r \tilde{\gamma}_4(\theta_{1f} = 2.354, \theta_{2f} = 1.045, \theta_{3f})$
    außerhalb (links, rot) und innerhalb ...
  title: 'Scenario 6: relative jumps Delta_r gamma_4(theta_1f = 2.354, theta_2f = 1.045, theta_3f) outside and inside'
  shows: relative jumps of gamma_4beta along one theta_3f line
  published: 4.69 % outside, 18.71 % inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.26
  kind: figure
  chapter: 9
  section: 9.2.3
  caption_de: Szenario 6 - Verlauf des sich aus Sprüngen und Rampen zusammensetzenden Koeffizienten $\gamma_{4\beta}^g$
    in der Umgebung der maximalen relativen ...
  title: 'Scenario 6: gamma_4beta^g around the maximum relative jump outside singularity intervals'
  shows: the approximated coefficient near its largest jump
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.27
  kind: figure
  chapter: 9
  section: 9.2.4
  caption_de: 'Szenario 7: Sprunghöhen $\Delta_r \tilde{\gamma}_3(\theta_{1f} = 2.355, \theta_{2f} = 1.045, \theta_{3f})$
    (in beiden Fällen zum Koeffizienten ...'
  title: 'Scenario 7: relative jumps Delta_r gamma_3(theta_1f = 2.355, theta_2f = 1.045, theta_3f)'
  shows: relative jumps of gamma_3beta along one theta_3f line (no singularity intervals)
  published: 2.42 %
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.28
  kind: figure
  chapter: 9
  section: 9.2.4
  caption_de: Szenario 7 - Verlauf des sich aus Sprüngen und Rampen zusammensetzenden Koeffizienten $\gamma_{3\beta}^g$
    in der Umgebung der *maximalen relativen ...
  title: 'Scenario 7: gamma_3beta^g around the maximum relative jump'
  shows: the approximated coefficient near its largest jump
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.29
  kind: figure
  chapter: 9
  section: 9.3.1
  caption_de: Szenario 4 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\bar{\theta}_3(\bar{m}_0
    = 7.02 \text{ kg}, \sigma_0 = 1.6 \text{ kg}, ...
  title: 'Scenario 4: joint-3 angle jump Delta theta_3(t)'
  shows: joint-3 angle jump Delta theta_3(t) of the worst approximated trajectory (m_0 = 7.02 kg, sigma_0 = 1.6
    kg outside; 8.58 / 3.1 kg inside)
  published: m_0 = 7.02 kg, sigma_0 = 1.6 kg outside; 8.58 / 3.1 kg inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.30
  kind: figure
  chapter: 9
  section: 9.3.1
  caption_de: Szenario 4 - Sprunghöhen $\Delta\bar{\theta}_3(\bar{m}_0, \sigma_0 = 1.6\text{ kg}, t = 0.99\text{
    sec})$ in der Umgebung von ...
  title: 'Scenario 4: joint-3 angle jumps over m_0 (sigma_0 = 1.6 kg, t = 0.99 s)'
  shows: joint-3 angle jumps over m_0 (sigma_0 = 1.6 kg, t = 0.99 s) of the worst approximated trajectory (around
    the maximum)
  published: around the maximum
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.31
  kind: figure
  chapter: 9
  section: 9.3.1
  caption_de: Szenario 4 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\dot{\bar{\theta}}_3(\bar{m}_0
    = 7.02\text{ kg}, \sigma_0 = 1.6\text{ ...
  title: 'Scenario 4: joint-3 velocity jump Delta theta_3dot(t)'
  shows: joint-3 velocity jump Delta theta_3dot(t) of the worst approximated trajectory (m_0 = 7.02 kg outside;
    inside)
  published: m_0 = 7.02 kg outside; inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.32
  kind: figure
  chapter: 9
  section: 9.3.2
  caption_de: Szenario 5 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\bar{\theta}_3(\bar{m}_1
    = 7.29 \text{ kg}, \sigma_1 = 0.03 \text{ kg}, ...
  title: 'Scenario 5: joint-3 angle jump Delta theta_3(t)'
  shows: joint-3 angle jump Delta theta_3(t) of the worst approximated trajectory (m_1 = 7.29 kg outside; 3.54 kg
    inside (sigma_1 = 0.03 kg))
  published: m_1 = 7.29 kg outside; 3.54 kg inside (sigma_1 = 0.03 kg)
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.33
  kind: figure
  chapter: 9
  section: 9.3.2
  caption_de: Szenario 5 - Sprunghöhen $\Delta\bar{\theta}_3(\bar{m}_1, \sigma_1 = 0.03 \text{ kg}, t = 0.96 \text{
    sec})$ in der Umgebung von ...
  title: 'Scenario 5: joint-3 angle jumps over m_1 (sigma_1 = 0.03 kg, t = 0.96 s)'
  shows: joint-3 angle jumps over m_1 (sigma_1 = 0.03 kg, t = 0.96 s) of the worst approximated trajectory (around
    the maximum, outside)
  published: around the maximum, outside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.34
  kind: figure
  chapter: 9
  section: 9.3.2
  caption_de: Szenario 5 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\dot{\theta}_3(\bar{m}_1
    = 4.29 \text{ kg}, \sigma_1 = 0.06 \text{ kg}, ...
  title: 'Scenario 5: joint-3 velocity jump Delta theta_3dot(t)'
  shows: joint-3 velocity jump Delta theta_3dot(t) of the worst approximated trajectory (m_1 = 4.29 kg outside;
    3.54 kg inside)
  published: m_1 = 4.29 kg outside; 3.54 kg inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.35
  kind: figure
  chapter: 9
  section: 9.3.3
  caption_de: Szenario 6 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\bar{\theta}_1(\theta_{1f}
    = 2.354 \text{ rad}, \theta_{2f} = 1.054 ...
  title: 'Scenario 6: joint-1 angle jump Delta theta_1(t)'
  shows: joint-1 angle jump Delta theta_1(t) of the worst approximated trajectory (theta_f = (2.354, 1.054, 0.785)
    outside; inside)
  published: theta_f = (2.354, 1.054, 0.785) outside; inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.36
  kind: figure
  chapter: 9
  section: 9.3.3
  caption_de: Szenario 6 - Sprunghöhen $\Delta\bar{\theta}_1(\theta_{1f} = 2.354\text{ rad}, \theta_{2f} = 1.054\text{
    rad}, \theta_{3f}, t = 0.77\text{ sec})$ in ...
  title: 'Scenario 6: joint-1 angle jumps over theta_3f (t = 0.77 s)'
  shows: joint-1 angle jumps over theta_3f (t = 0.77 s) of the worst approximated trajectory (around the maximum,
    outside)
  published: around the maximum, outside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.37
  kind: figure
  chapter: 9
  section: 9.3.3
  caption_de: Szenario 6 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\dot{\theta}_3(\theta_{1f}
    = 2.354\text{ rad}, \theta_{2f} = 1.054\text{ ...
  title: 'Scenario 6: joint-3 velocity jump Delta theta_3dot(t)'
  shows: joint-3 velocity jump Delta theta_3dot(t) of the worst approximated trajectory (theta_f = (2.354, 1.054,
    0.785) outside; inside)
  published: theta_f = (2.354, 1.054, 0.785) outside; inside
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.38
  kind: figure
  chapter: 9
  section: 9.3.4
  caption_de: Szenario 7 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta\bar{\theta}_3(\theta_{1f} = 2.355
    \text{ rad}, \theta_{2f} = 1.048 \text{ rad}, ...
  title: 'Scenario 7: joint-3 angle jump Delta theta_3(t)'
  shows: joint-3 angle jump Delta theta_3(t) of the worst approximated trajectory (theta_f = (2.355, 1.048, 0.782))
  published: theta_f = (2.355, 1.048, 0.782)
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.39
  kind: figure
  chapter: 9
  section: 9.3.4
  caption_de: Szenario 7 - Sprunghöhen $\Delta\bar{\theta}_3(\theta_{1f} = 2.355 \text{ rad}, \theta_{2f} = 1.048
    \text{ rad}, \theta_{3f}, t = 1.02 \text{ sec})$ ...
  title: 'Scenario 7: joint-3 angle jumps over theta_3f (t = 1.02 s)'
  shows: joint-3 angle jumps over theta_3f (t = 1.02 s) of the worst approximated trajectory (around the maximum)
  published: around the maximum
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.40
  kind: figure
  chapter: 9
  section: 9.3.4
  caption_de: Szenario 7 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta\dot{\bar{\theta}}_3(\theta_{1f}
    = 2.355 \text{ rad}, \theta_{2f} = 1.048 \text{ ...
  title: 'Scenario 7: joint-3 velocity jump Delta theta_3dot(t)'
  shows: joint-3 velocity jump Delta theta_3dot(t) of the worst approximated trajectory (theta_f = (2.355, 1.048,
    0.782); 0.0074 rad/s at t = 0.89 s)
  published: theta_f = (2.355, 1.048, 0.782); 0.0074 rad/s at t = 0.89 s
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.41
  kind: figure
  chapter: 9
  section: 9.4.1
  caption_de: Szenario 4 - Norm des Positionsvektors des Werkzeugzentrierpunktes sowie seiner Komponenten $x(t)$
    , $y(t)$ und $z(t)$ von mit SQP berechneten ...
  title: 'Scenario 4: TCP position norm and x, y, z of the grid optima'
  shows: TCP position norm and x, y, z of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.42
  kind: figure
  chapter: 9
  section: 9.4.1
  caption_de: Szenario 4 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta A(\bar{m}_0 = 7.02 \text{
    kg}, \sigma_0 = 1.6 \text{ kg}, t)$ außerhalb ...
  title: 'Scenario 4: jump heights Delta A(t) outside (7.02 / 1.6 kg) and inside (8.58 / 3.1 kg)'
  shows: jump heights Delta A(t) outside (7.02 / 1.6 kg) and inside (8.58 / 3.1 kg)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.43
  kind: figure
  chapter: 9
  section: 9.4.1
  caption_de: Szenario 4 - Norm des Geschwindigkeitsvektors und Geschwindigkeiten in x-, y- und z-Richtung von mit
    SQP berechneten Trajektorien (Gitterpunkte der ...
  title: 'Scenario 4: TCP velocity norm and x, y, z velocities of the grid optima'
  shows: TCP velocity norm and x, y, z velocities of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.44
  kind: figure
  chapter: 9
  section: 9.4.1
  caption_de: Szenario 4 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta \dot{A}(\bar{m}_0 = 7.02
    \text{ kg}, \sigma_0 = 1.6 \text{ kg}, t)$ ...
  title: 'Scenario 4: jump heights Delta A_dot(t) outside (7.02 / 1.6 kg) and inside (8.55 / 3.1 kg)'
  shows: jump heights Delta A_dot(t) outside (7.02 / 1.6 kg) and inside (8.55 / 3.1 kg)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 4 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps4.json
  command: aostp db jumps --scenario 4 --json > docs/results/jumps4.json
- id: fig-9.45
  kind: figure
  chapter: 9
  section: 9.4.2
  caption_de: Szenario 5 - Norm des Positionsvektors des Werkzeugzentrierpunktes sowie seine Komponenten $x(t)$
    , $y(t)$ und $z(t)$ von mit SQP berechneten ...
  title: 'Scenario 5: TCP position norm and x, y, z of the grid optima'
  shows: TCP position norm and x, y, z of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.46
  kind: figure
  chapter: 9
  section: 9.4.2
  caption_de: Szenario 5 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta A(\bar{m}_1 = 7.29 \text{
    kg}, \sigma_1 = 0.03 \text{ kg}, t)$ außerhalb ...
  title: 'Scenario 5: jump heights Delta A(t) outside (7.29 / 0.03 kg) and inside (3.54 / 0.03 kg)'
  shows: jump heights Delta A(t) outside (7.29 / 0.03 kg) and inside (3.54 / 0.03 kg)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.47
  kind: figure
  chapter: 9
  section: 9.4.2
  caption_de: Szenario 5 - Norm des Handgeschwindigkeitsvektors und Geschwindigkeiten in x-, y- und z-Richtung von
    mit SQP berechneten Trajektorien (Gitterpunkte ...
  title: 'Scenario 5: TCP velocity norm and x, y, z velocities of the grid optima'
  shows: TCP velocity norm and x, y, z velocities of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.48
  kind: figure
  chapter: 9
  section: 9.4.2
  caption_de: Szenario 5 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta\dot{A}(\bar{m}_1 = 4.29
    \text{ kg}, \sigma_1 = 0.06 \text{ kg}, t)$ ...
  title: 'Scenario 5: jump heights Delta A_dot(t) outside (4.29 / 0.06 kg) and inside (3.54 / 0.03 kg)'
  shows: jump heights Delta A_dot(t) outside (4.29 / 0.06 kg) and inside (3.54 / 0.03 kg)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 5 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps5.json
  command: aostp db jumps --scenario 5 --json > docs/results/jumps5.json
- id: fig-9.49
  kind: figure
  chapter: 9
  section: 9.4.3
  caption_de: Szenario 6 - Norm des Positionsvektors des Werkzeugzentrierpunktes zur Roboterbasis sowie seiner Komponenten
    $x(t)$ , $y(t)$ und $z(t)$ von mit SQP ...
  title: 'Scenario 6: TCP position norm and x, y, z of the grid optima'
  shows: TCP position norm and x, y, z of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.50
  kind: figure
  chapter: 9
  section: 9.4.3
  caption_de: Szenario 6 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta A(\theta_{1f} = 2.354
    \text{ rad}, \theta_{2f} = 1.054 \text{ rad}, ...
  title: 'Scenario 6: jump heights Delta A(t) outside and inside'
  shows: jump heights Delta A(t) outside and inside
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.51
  kind: figure
  chapter: 9
  section: 9.4.3
  caption_de: Szenario 6 - Norm des Geschwindigkeitsvektors und Geschwindigkeiten in x-, y- und z-Richtung von mit
    SQP berechneten Trajektorien (Gitterpunkte der ...
  title: 'Scenario 6: TCP velocity norm and x, y, z velocities of the grid optima'
  shows: TCP velocity norm and x, y, z velocities of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.52
  kind: figure
  chapter: 9
  section: 9.4.3
  caption_de: Szenario 6 - Darstellung der Zeitabhängigkeit der beiden Sprunghöhen $\Delta \dot{A}(\theta_{1f} =
    2.354 \text{ rad}, \theta_{2f} = 1.054 \text{ ...
  title: 'Scenario 6: jump heights Delta A_dot(t) outside and inside'
  shows: jump heights Delta A_dot(t) outside and inside
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time; besides, our database 6 has no singularity interval, so the "inside"
    half has nothing to show'
  work: jump-curves
  evidence:
  - docs/results/jumps6.json
  command: aostp db jumps --scenario 6 --json > docs/results/jumps6.json
- id: fig-9.53
  kind: figure
  chapter: 9
  section: 9.4.4
  caption_de: Szenario 7 - Norm des Positionsvektors des Werkzeugzentrierpunktes sowie seiner Komponenten $x(t)$
    -, $y(t)$ - und $z(t)$ -Koordinate über der Zeit ...
  title: 'Scenario 7: TCP position norm and x, y, z of the grid optima'
  shows: TCP position norm and x, y, z of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.54
  kind: figure
  chapter: 9
  section: 9.4.4
  caption_de: Szenario 7 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta A(\theta_{1f} = 2.355 \text{
    rad}, \theta_{2f} = 1.048 \text{ rad}, \theta_{3f} ...
  title: 'Scenario 7: jump height Delta A(t) at theta_f = (2.355, 1.048, 0.782)'
  shows: jump height Delta A(t) at theta_f = (2.355, 1.048, 0.782)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.55
  kind: figure
  chapter: 9
  section: 9.4.4
  caption_de: Szenario 7 - Norm des Geschwindigkeitsvektors und Geschwindigkeiten in x-, y- und z-Richtung von mit
    SQP berechneten Trajektorien (Gitterpunkte der ...
  title: 'Scenario 7: TCP velocity norm and x, y, z velocities of the grid optima'
  shows: TCP velocity norm and x, y, z velocities of the grid optima
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-9.56
  kind: figure
  chapter: 9
  section: 9.4.4
  caption_de: Szenario 7 - Darstellung der Zeitabhängigkeit der Sprunghöhe $\Delta\dot{A}(\theta_{1f} = 2.355 \text{
    rad}, \theta_{2f} = 1.048 \text{ rad}, ...
  title: 'Scenario 7: jump height Delta A_dot(t) at theta_f = (2.355, 1.048, 0.782)'
  shows: jump height Delta A_dot(t) at theta_f = (2.355, 1.048, 0.782)
  published: ''
  status: NOT_YET
  reason: 'the curve is not drawn: `aostp db jumps` stores only the maxima of the jump heights (Tables 9.1-9.5),
    not their course over the grid or over time'
  work: jump-curves
  evidence:
  - docs/results/jumps7.json
  command: aostp db jumps --scenario 7 --json > docs/results/jumps7.json
- id: fig-10.1
  kind: figure
  chapter: 10
  section: 10.2.1
  caption_de: Szenario 1 - Solltrajektorien im Arbeitsraum
  title: 'Scenario 1: reference paths in the workspace'
  shows: deterministic optima for a range of masses
  published: all paths join start and end point
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the TCP paths; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.2
  kind: figure
  chapter: 10
  section: 10.2.2
  caption_de: Szenario 1 - Sollverläufe der Gelenkwinkel $\theta_{1_0}^*(t)$ , zusätzlich Gelenkwinkel $\bar{\theta}_{1_0}^*(t,
    \bar{m}_0 = 7.5 \text{ kg}, \sigma ...
  title: 'Scenario 1: joint-1 angles theta_1,0*(t), plus the robust trajectory (7.5 / 2.5 kg)'
  shows: joint-1 angle of the deterministic family with the robust trajectory in its middle
  published: the robust trajectory runs in the middle of the deterministic family, no extreme values
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.3
  kind: figure
  chapter: 10
  section: 10.2.2
  caption_de: Szenario 1 - Sollverläufe der Gelenkwinkel $\theta_{2_0}^*(t)$ , zusätzlich Gelenkwinkel $\bar{\theta}_{2_0}^*(t,
    \bar{m}_0 = 7.5 \text{ kg}, \sigma ...
  title: 'Scenario 1: joint-2 angles theta_2,0*(t), plus the robust trajectory (7.5 / 2.5 kg)'
  shows: joint-2 angle of the deterministic family with the robust trajectory in its middle
  published: the robust trajectory runs in the middle of the deterministic family, no extreme values
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.4
  kind: figure
  chapter: 10
  section: 10.2.2
  caption_de: Szenario 1 - Sollverläufe der Gelenkwinkel $\theta_{3_0}^*(t)$ , zusätzlich Gelenkwinkel $\bar{\theta}_{3_0}^*(t,
    \bar{m}_0 = 7.5 \text{ kg}, \sigma ...
  title: 'Scenario 1: joint-3 angles theta_3,0*(t), plus the robust trajectory (7.5 / 2.5 kg)'
  shows: joint-3 angle of the deterministic family with the robust trajectory in its middle
  published: the robust trajectory runs in the middle of the deterministic family, no extreme values
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.5
  kind: figure
  chapter: 10
  section: 10.2.2
  caption_de: Szenario 1 - Verläufe der Geschwindigkeitsprofile $\beta_0(t)$ , zusätzlich $\bar{\beta}_0(t, \bar{m}_0
    = 7.5 \text{ kg}, \sigma = 2.5 \text{ kg})$ ...
  title: 'Scenario 1: velocity profiles beta_0(t), plus the robust profile (7.5 / 2.5 kg)'
  shows: beta(t) of the deterministic family with the robust one
  published: start at the common start point, end at the common end point; beta starts at 0.1 1/s^2, ends at 0.0
    and stays positive
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.6
  kind: figure
  chapter: 10
  section: 10.2.3
  caption_de: Deterministisch-optimales Geschwindigkeitsprofil $\beta(s, m = 1 \text{ kg}, 7.5 \text{ kg}, 14 \text{
    kg})$ für $k_t = 0.9$ und $k_e = 0.1$ über $s$
  title: Deterministic optimal velocity profile beta(s) for m = 1, 7.5, 14 kg (k_t 0.9)
  shows: beta over the path parameter for three masses
  published: beta decreases with growing mass
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.7
  kind: figure
  chapter: 10
  section: 10.2.3
  caption_de: Deterministisch-optimaler Abstand der Hand von der Roboterbasis bei $m = 1 \text{ kg}$ , $7.5 \text{
    kg}$ , $14 \text{ kg}$ für $k_t = 0.9$ und $k_e ...
  title: Deterministic optimal distance of the hand from the robot base for m = 1, 7.5, 14 kg
  shows: hand distance over s for three masses
  published: the distance decreases with growing mass
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the hand distance over s; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.8
  kind: figure
  chapter: 10
  section: 10.2.3
  caption_de: Verlauf der Gelenkwinkelgeschwindigkeit des 1. Gelenkes $\dot{\theta}_1^*(s, m_0 = 1 \text{ kg}, 7.5
    \text{ kg}, 14 \text{ kg})$ für $k_t = 0.9$ und ...
  title: Joint-1 velocity theta_1dot*(s) for m_0 = 1, 7.5, 14 kg
  shows: joint-1 velocity over s for three masses
  published: decreases with growing mass
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1dot(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.9
  kind: figure
  chapter: 10
  section: 10.3.1
  caption_de: Szenario 2 - Solltrajektorien im Arbeitsraum zu den $\gamma^g$ -Werten an den Gitterpunkten gemäß
    Entscheidungskriterium (8.27) und (8.28)
  title: 'Scenario 2: workspace paths of the gamma^g values at the grid points'
  shows: the database-2 trajectories at the grid points
  published: all paths join start and end point
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the TCP paths from database 2; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.10
  kind: figure
  chapter: 10
  section: 10.3.2
  caption_de: Szenario 2 - Sollverläufe der Gelenkwinkel $\theta_{1_0}^g$ zu den $\gamma^g$ -Werten an den Gitterpunkten
    gemäß Entscheidungskriterium (8.27) und ...
  title: 'Scenario 2: joint-1 angles of the gamma^g values at the grid points'
  shows: joint-1 angle of the database-2 trajectories
  published: start and end conditions held
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t) from database 2; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.11
  kind: figure
  chapter: 10
  section: 10.3.2
  caption_de: Szenario 2 - Sollverläufe der Gelenkwinkel $\theta_{2_0}^g$ zu den $\gamma^g$ -Werten an den Gitterpunkten
    gemäß Entscheidungskriterium (8.27) und ...
  title: 'Scenario 2: joint-2 angles of the gamma^g values at the grid points'
  shows: joint-2 angle of the database-2 trajectories
  published: start and end conditions held
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t) from database 2; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.12
  kind: figure
  chapter: 10
  section: 10.3.2
  caption_de: Szenario 2 - Sollverläufe der Gelenkwinkel $\theta_{3_0}^g$ zu den $\gamma^g$ -Werten an den Gitterpunkten
    gemäß Entscheidungskriterium (8.27) und ...
  title: 'Scenario 2: joint-3 angles of the gamma^g values at the grid points'
  shows: joint-3 angle of the database-2 trajectories
  published: start and end conditions held
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t) from database 2; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.13
  kind: figure
  chapter: 10
  section: 10.3.2
  caption_de: Szenario 2 - Verläufe der Geschwindigkeitsprofile $\beta_0^g$ zu den $\gamma^g$ -Werten an den Gitterpunkten
    gemäß Entscheidungskriterium (8.27) und ...
  title: 'Scenario 2: velocity profiles beta_0^g of the gamma^g values at the grid points'
  shows: beta(t) of the database-2 trajectories
  published: start at the common start point, end at the common end point; beta starts at 0.1 1/s^2, ends at 0.0
    and stays positive
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t) from database 2; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.14
  kind: figure
  chapter: 10
  section: 10.4.1
  caption_de: Szenario 3 - Solltrajektorien im Arbeitsraum
  title: 'Scenario 3: reference paths in the workspace'
  shows: robust optima for a range of means and sigmas
  published: all paths join start and end point
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the TCP paths; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.15
  kind: figure
  chapter: 10
  section: 10.4.2
  caption_de: Szenario 3 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{10}^*(t)$
  title: 'Scenario 3: joint-1 angles of the robust optima'
  shows: joint-1 angle of the robust family
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.16
  kind: figure
  chapter: 10
  section: 10.4.2
  caption_de: Szenario 3 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{2_0}^*(t)$
  title: 'Scenario 3: joint-2 angles of the robust optima'
  shows: joint-2 angle of the robust family
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.17
  kind: figure
  chapter: 10
  section: 10.4.2
  caption_de: Szenario 3 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{3_0}^*(t)$
  title: 'Scenario 3: joint-3 angles of the robust optima'
  shows: joint-3 angle of the robust family
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.18
  kind: figure
  chapter: 10
  section: 10.4.2
  caption_de: Szenario 3 - Verläufe der Geschwindigkeitsprofile $\bar{\beta}_0^*(t)$
  title: 'Scenario 3: velocity profiles of the robust optima'
  shows: beta(t) of the robust family
  published: start at the common start point, end at the common end point; beta starts at 0.1 1/s^2, ends at 0.0
    and stays positive
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.19
  kind: figure
  chapter: 10
  section: 10.4.3
  caption_de: aufintegrierter Gesamtregelungsaufwand $\mathcal{R}_{ge}(t, m, \theta^*(m_0 = 5.0 \text{ kg}, 7.5
    \text{ kg}, 10 \text{ kg}))$ (rot) und ...
  title: 'Integrated total control effort over the realised mass: deterministic (m_0 = 5, 7.5, 10 kg) vs robust
    (sigma_0 = 5-20 kg)'
  shows: control effort R_ge(t_f) of 3 deterministic and 12 robust plans executed with other masses (k_t 0.9)
  published: parabolas touching zero at 5, 7.5, 10 kg; robust plans with sigma_0 = 20 kg need up to 14 % less effort
  status: DIFFERS
  reason: 'partly reproduced: the effort is parabolic in the realised mass, zero at the nominal mass and decreases
    with sigma_0 as published; the saving at sigma_0 = 20 kg is 16-45 % instead of up to 14 %, because our robust
    plans for means 7.5 and 10 kg at sigma_0 = 20 kg are much slower (t_f 1.76 / 1.81 s against 1.35-1.38 s); at
    sigma_0 = 15 kg the saving is 7-13 %'
  evidence:
  - docs/results/studies/control-effort.json
  command: aostp study control-effort --json docs/results/studies/control-effort.json
  values:
  - label: largest saving of a robust plan at sigma_0 = 20 kg
    published: 14.0
    unit: '%'
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[sigma=20.0].saving_percent_at_extremes
      reduce: max
  - label: largest saving of a robust plan at sigma_0 = 15 kg
    published: null
    unit: '%'
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[sigma=15.0].saving_percent_at_extremes
      reduce: max
  - label: effort of the deterministic 7.5 kg plan at its nominal mass
    published: 0.0
    unit: V^2 s
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[mean=7.5,sigma=0.0].effort.3
  figure: control_effort
- id: fig-10.20
  kind: figure
  chapter: 10
  section: 10.4.3
  caption_de: Fehler der Endgelenkwinkelstellung des dritten Gelenkes $\Delta\theta_3(s_f, m_0 = 5.0 \text{ kg},
    7.5 \text{ kg}, 10 \text{ kg})$ (rot) und ...
  title: Error of the final joint-3 angle Delta theta_3(s_f) over the realised mass, deterministic vs robust
  shows: 'end-position error of joint 3 when executing a plan with another mass: smaller with larger sigma, but
    larger than the deterministic plan''s'
  published: the end error decreases with sigma_0 but stays above the deterministic one
  status: DIFFERS
  reason: 'the control-effort study (the cell''s gains Kp 400 / Kd 40, not the printed ones) records theta_3(t_f)
    - theta_3f per realised mass: it decreases with sigma_0 from 5 to 15 kg as published, but lies below the
    deterministic plan''s for every mean (the dissertation: above); at sigma_0 = 20 kg the robust optimum jumps to a
    much slower one (t_f 1.76-1.81 s) whose end error is as large as the deterministic one again'
  evidence:
  - docs/results/studies/control-effort.json
  command: aostp study control-effort --json docs/results/studies/control-effort.json
  values:
  - label: theta_3 end error at m = 0, deterministic m_0 = 7.5 kg
    published: null
    unit: rad
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[mean=7.5,sigma=0.0].final_error_theta3_rad.0
  - label: theta_3 end error at m = 0, robust 7.5 / 5 kg
    published: null
    unit: rad
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[mean=7.5,sigma=5.0].final_error_theta3_rad.0
  - label: theta_3 end error at m = 0, robust 7.5 / 15 kg
    published: null
    unit: rad
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[mean=7.5,sigma=15.0].final_error_theta3_rad.0
  - label: theta_3 end error at m = 0, robust 7.5 / 20 kg
    published: null
    unit: rad
    ours:
      path: docs/results/studies/control-effort.json
      key: rows[mean=7.5,sigma=20.0].final_error_theta3_rad.0
- id: fig-10.21
  kind: figure
  chapter: 10
  section: 10.4.4
  caption_de: Stochastisch-optimale Geschwindigkeitsprofile $\bar{\beta}(s, \bar{m}_0 = 1 \text{ kg}, 7.5 \text{
    kg}, 14 \text{ kg}, \sigma = 5 \text{ kg})$ für ...
  title: Robust optimal velocity profiles beta(s) for m_0 = 1, 7.5, 14 kg, sigma = 5 kg
  shows: beta over s for three means
  published: beta decreases with growing mean
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.22
  kind: figure
  chapter: 10
  section: 10.4.4
  caption_de: Stochastisch-optimaler Abstand der Hand von der Roboterbasis bei $\bar{m}_0 = 1 \text{ kg}, 7.5 \text{
    kg}, 14 \text{ kg}, \sigma = 5 \text{ kg}$ für ...
  title: Robust optimal distance of the hand from the base for m_0 = 1, 7.5, 14 kg, sigma = 5 kg
  shows: hand distance over s for three means
  published: decreases with growing mean
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the hand distance over s; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.23
  kind: figure
  chapter: 10
  section: 10.4.4
  caption_de: Verlauf der Gelenkwinkelgeschwindigkeit des 1. Gelenkes $\dot{\theta}_1^*(s, \bar{m}_0 = 1\text{ kg},
    7.5\text{ kg}, 14\text{ kg}, \sigma = 5\text{ ...
  title: Joint-1 velocity of robust optima for m_0 = 1, 7.5, 14 kg, sigma = 5 kg
  shows: joint-1 velocity over s for three means
  published: decreases with growing mean
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1dot(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.24
  kind: figure
  chapter: 10
  section: 10.4.5
  caption_de: Optimales deterministisches Geschwindigkeitsprofil $\beta(s, m_0 = 7.5\text{ kg})$ (rot) und stochastisch-optimale
    Geschwindigkeitsprofile ...
  title: Deterministic beta(s, 7.5 kg) vs robust beta(s, 7.5 kg, sigma = 5-20 kg)
  shows: 'velocity profiles: the robust ones lie below the deterministic one and decrease with sigma'
  published: 'robust beta below the deterministic one, decreasing with sigma (our control-effort study: t_f at 7.5
    kg is 1.345 s deterministic, 1.340 / 1.347 / 1.360 / 1.756 s robust for sigma 5 / 10 / 15 / 20 kg)'
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.25
  kind: figure
  chapter: 10
  section: 10.4.5
  caption_de: Optimales deterministisches Geschwindigkeitsprofil $\dot{\theta}^*(s, m_0 = 7.5 \text{ kg})$ (rot)
    und stochastisch-optimale Geschwindigkeitsprofile ...
  title: Deterministic vs robust joint velocities theta_dot(s) at 7.5 kg, sigma = 5-20 kg
  shows: 'joint-1 velocity: robust below deterministic, decreasing with sigma'
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_dot(s); no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.26
  kind: figure
  chapter: 10
  section: 10.4.5
  caption_de: Optimale stochastische Handbeschleunigung bei $m_0 = 7.5 \text{ kg}$ (rot) und stochastisch-optimale
    Handbeschleunigungen bei $\bar{m}_0 = 7.5 \text{ ...
  title: Deterministic vs robust hand acceleration at 7.5 kg, sigma = 5-20 kg
  shows: 'hand acceleration magnitude: robust below deterministic, decreasing with sigma'
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the hand acceleration over s; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.27
  kind: figure
  chapter: 10
  section: 10.5.1
  caption_de: Szenario 4 - Solltrajektorien im Arbeitsraum zu den $\gamma^g$ -Werten an den Gitterpunkten gemäß
    Entscheidungskriterium (8.27) und (8.28)
  title: 'Scenario 4: workspace paths of the gamma^g values at the grid points'
  shows: the database-4 trajectories
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the TCP paths from database 4; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.28
  kind: figure
  chapter: 10
  section: 10.5.2
  caption_de: Szenario 4 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{1_0}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 4: joint-1 angles of the gamma^g values at the grid points'
  shows: joint-1 angle of the database-4 trajectories
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t) from database 4; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.29
  kind: figure
  chapter: 10
  section: 10.5.2
  caption_de: Szenario 4 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{20}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 4: joint-2 angles of the gamma^g values at the grid points'
  shows: joint-2 angle of the database-4 trajectories
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t) from database 4; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.30
  kind: figure
  chapter: 10
  section: 10.5.2
  caption_de: Szenario 4 - Sollverläufe der Gelenkwinkel $\bar{\theta}_{30}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 4: joint-3 angles of the gamma^g values at the grid points'
  shows: joint-3 angle of the database-4 trajectories
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t) from database 4; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.31
  kind: figure
  chapter: 10
  section: 10.5.2
  caption_de: Szenario 4 - Verläufe der Geschwindigkeitsprofile $\bar{\beta}_0^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium ...
  title: 'Scenario 4: velocity profiles of the gamma^g values at the grid points'
  shows: beta(t) of the database-4 trajectories
  published: start at the common start point, end at the common end point; beta starts at 0.1 1/s^2, ends at 0.0
    and stays positive
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t) from database 4; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.32
  kind: figure
  chapter: 10
  section: 10.6.1
  caption_de: Szenario 5 - Solltrajektorien im Arbeitsraum zu den $\gamma^g$ -Werten an den Gitterpunkten gemäß
    Entscheidungskriterium (8.27) und (8.28)
  title: 'Scenario 5: workspace paths of the gamma^g values at the grid points'
  shows: stage-1 paths branching from theta_0R at t_1 = 0.2 s and joining at the end point
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the stage-1 TCP paths from database 5; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.33
  kind: figure
  chapter: 10
  section: 10.6.2
  caption_de: Szenario 5 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{10R}$ und $\bar{\theta}_{11}^g$ zu den
    $\gamma^g$ -Werten an den Gitterpunkten gemäß ...
  title: 'Scenario 5: joint-1 angle of theta_0R and the stage-1 theta_1,1^g at the grid points'
  shows: 'joint-1 angle: the reference and the corrections branching at t_1'
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t) from database 5; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.34
  kind: figure
  chapter: 10
  section: 10.6.2
  caption_de: Szenario 5 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{20R}$ und $\bar{\theta}_{21}^g$ zu den
    $\gamma^g$ -Werten an den Gitterpunkten gemäß ...
  title: 'Scenario 5: joint-2 angle of theta_0R and the stage-1 theta_2,1^g at the grid points'
  shows: 'joint-2 angle: the reference and the corrections branching at t_1'
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t) from database 5; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.35
  kind: figure
  chapter: 10
  section: 10.6.2
  caption_de: Szenario 5 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{30R}$ und $\bar{\theta}_{31}^g$ zu den
    $\gamma^g$ -Werten an den Gitterpunkten gemäß ...
  title: 'Scenario 5: joint-3 angle of theta_0R and the stage-1 theta_3,1^g at the grid points'
  shows: 'joint-3 angle: the reference and the corrections branching at t_1'
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t) from database 5; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.36
  kind: figure
  chapter: 10
  section: 10.6.2
  caption_de: Szenario 5 - Verläufe des Geschwindigkeitsprofil $\bar{\beta}_1^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 5: velocity profiles beta_1^g of the gamma^g values at the grid points'
  shows: stage-1 beta branching from beta_0R at t_1 = 0.2 s and ending at 0
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t) from database 5; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.37
  kind: figure
  chapter: 10
  section: 10.6.3
  caption_de: Szenario 5 - Aufintegrierter Gesamtregelungsaufwandes der Gelenke 1 bis 3 über der Zeit $t$ mit der
    Nutzlast $m$ als Parameter
  title: 'Scenario 5: integrated total control effort of joints 1-3 over time, payload m as parameter'
  shows: 'effort over t for the four cases: keep theta_0R (1), switch at t_1 with m_1 = m (2), m = m_1 -/+ 3 sigma_1
    (3, 4)'
  published: cases 2-4 flat after t_1 (increase below the integrator accuracy)
  status: REPRODUCED
  reason: 'qualitatively: after t_1 cases 2-4 add almost no effort (at most 0.4 % of case 1''s), as the flat curves
    of the figure show; the curve over t itself is not drawn (the study stores the totals at t_f and after t_1)'
  evidence:
  - docs/results/studies/scenario5-cases.json
  command: aostp study scenario5-cases --json docs/results/studies/scenario5-cases.json
  values:
  - label: case 1 (keep theta_0R), effort after t_1 at m = 0 kg
    published: null
    unit: V^2 s
    ours:
      path: docs/results/studies/scenario5-cases.json
      key: rows[case=1,true_mass=0.0].effort_after_t1
  - label: cases 2-4, largest effort after t_1
    published: 0.0
    unit: V^2 s
    ours:
      path: docs/results/studies/scenario5-cases.json
      key: rows[switched=true].effort_after_t1
      reduce: max
  figure: scenario5_cases
- id: fig-10.38
  kind: figure
  chapter: 10
  section: 10.6.3
  caption_de: Szenario 5 - Summe des aufintegrierten Regelungsaufwandes der Gelenke 1 bis 3 über der Nutzlast $m$
    am Endzeitpunkt $t_f$ für die Referenztrajektorie ...
  title: 'Scenario 5: summed control effort at t_f over the payload m, theta_0R vs the new trajectory'
  shows: 'R_ge(t_f) over m: a steep parabola for theta_0R (case 1), a flat one for cases 2-4 with no difference
    between them'
  published: red steep parabola for theta_0R, one flat parabola for cases 2-4
  status: REPRODUCED
  reason: 'qualitatively: case 1 is the steep parabola (0.41 V^2 s at 0 kg), cases 2-4 a flat one (0.03 V^2 s, the
    effort before t_1) with no visible difference between them'
  evidence:
  - docs/results/studies/scenario5-cases.json
  command: aostp study scenario5-cases --json docs/results/studies/scenario5-cases.json
  values:
  - label: case 1 total effort at m = 0 kg
    published: null
    unit: V^2 s
    ours:
      path: docs/results/studies/scenario5-cases.json
      key: rows[case=1,true_mass=0.0].effort_total
  - label: case 2 total effort at m = 0 kg
    published: null
    unit: V^2 s
    ours:
      path: docs/results/studies/scenario5-cases.json
      key: rows[case=2,true_mass=0.0].effort_total
  - label: case 4 total effort at m = 0 kg
    published: null
    unit: V^2 s
    ours:
      path: docs/results/studies/scenario5-cases.json
      key: rows[case=4,true_mass=0.0].effort_total
  figure: scenario5_cases
- id: fig-10.39
  kind: figure
  chapter: 10
  section: 10.7.1
  caption_de: Szenario 6 - Solltrajektorien im Arbeitsraum zu den $\gamma^g$ -Werten an den Gitterpunkten gemäß
    Entscheidungskriterium (8.27) und (8.28)
  title: 'Scenario 6: workspace paths of the gamma^g values at the grid points'
  shows: stage-1 paths branching at t_1 and fanning out to the new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the stage-1 TCP paths from database 6; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.40
  kind: figure
  chapter: 10
  section: 10.7.2
  caption_de: Szenario 6 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{11N}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 6: joint-1 angle theta_1,1N^g at the grid points'
  shows: joint-1 angle of the stage-1 corrections to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t) from database 6; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.41
  kind: figure
  chapter: 10
  section: 10.7.2
  caption_de: Szenario 6 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{21N}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 6: joint-2 angle theta_2,1N^g at the grid points'
  shows: joint-2 angle of the stage-1 corrections to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t) from database 6; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.42
  kind: figure
  chapter: 10
  section: 10.7.2
  caption_de: Szenario 6 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{3_{1N}}^g$ zu den $\gamma^g$ -Werten an
    den Gitterpunkten gemäß Entscheidungskriterium ...
  title: 'Scenario 6: joint-3 angle theta_3,1N^g at the grid points'
  shows: joint-3 angle of the stage-1 corrections to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t) from database 6; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.43
  kind: figure
  chapter: 10
  section: 10.7.2
  caption_de: Szenario 6 - Verläufe des Geschwindigkeitsprofil $\bar{\beta}_{1_{1N}}^g$ zu den $\gamma^g$ -Werten
    an den Gitterpunkten gemäß Entscheidungskriterium ...
  title: 'Scenario 6: velocity profiles beta_1N^g at the grid points'
  shows: stage-1 beta branching at t_1 = 0.2 s and ending at 0
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t) from database 6; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.44
  kind: figure
  chapter: 10
  section: 10.8.1
  caption_de: Szenario 7 - Solltrajektorien im Arbeitsraum zu den $\gamma^g$ -Werten an den Gitterpunkten gemäß
    Entscheidungskriterium (8.27) und (8.28)
  title: 'Scenario 7: workspace paths of the gamma^g values at the grid points'
  shows: stage-0 paths fanning out to the grid of end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots the TCP paths from database 7; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.45
  kind: figure
  chapter: 10
  section: 10.8.2
  caption_de: Szenario 7 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{10N}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 7: joint-1 angle theta_1,0N^g at the grid points'
  shows: joint-1 angle of the stage-0 plans to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_1(t) from database 7; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.46
  kind: figure
  chapter: 10
  section: 10.8.2
  caption_de: Szenario 7 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{20N}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 7: joint-2 angle theta_2,0N^g at the grid points'
  shows: joint-2 angle of the stage-0 plans to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_2(t) from database 7; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.47
  kind: figure
  chapter: 10
  section: 10.8.2
  caption_de: Szenario 7 - Sollverläufe des Gelenkwinkels $\bar{\theta}_{30N}^g$ zu den $\gamma^g$ -Werten an den
    Gitterpunkten gemäß Entscheidungskriterium (8.27) ...
  title: 'Scenario 7: joint-3 angle theta_3,0N^g at the grid points'
  shows: joint-3 angle of the stage-0 plans to new end points
  published: ''
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots theta_3(t) from database 7; no evidence file holds these curves yet'
  work: trajectory-families
- id: fig-10.48
  kind: figure
  chapter: 10
  section: 10.8.2
  caption_de: Szenario 7 - Verläufe des Geschwindigkeitsprofil $\bar{\beta}_{0N}^g$ zu den $\gamma^g$ -Werten an
    den Gitterpunkten gemäß Entscheidungskriterium ...
  title: 'Scenario 7: velocity profiles beta_0N^g at the grid points'
  shows: beta(t) of the database-7 plans
  published: start at the common start point, end at the common end point; beta starts at 0.1 1/s^2, ends at 0.0
    and stays positive
  status: NOT_YET
  reason: 'our trajectory family is not drawn: needs a study that plans (solve or database lookup) at the published
    parameter values and plots beta(t) from database 7; no evidence file holds these curves yet'
  work: trajectory-families
- id: table-11.1
  kind: table
  chapter: 11
  section: '11.1'
  caption_de: Wesentliche Eigenschaften der Szenarien und ihrer Referenztrajektorien; die Restriktionen für Anfangsposition
    und -geschwindigkeit, Endposition und ...
  title: Main properties of the scenarios and their reference trajectories
  shows: 'per scenario: how the trajectory is made, stage, constraint probabilities, run time, energy and objective'
  published: run time 1.349 / 1.349 / 1.350 / 1.350 / 1.334 / 1.334 / 1.35 s; energy 8.691 / 8.691 / 8.720 / 8.720
    / 8.784 / 8.821 / 8.72; objective 2.084 / 2.084 / 2.088 / 2.088 / 2.080 / 2.083 / 2.088; drive limits kept with
    100 % (1, 2) and 99.73 % (3-7)
  status: REPRODUCED
  reason: all seven scenarios' run time, energy and objective within 1.2 % (scenario 5 run time -1.1 %); our energy
    is the integral of E[sum u^2] dt with u = tau/(rho V) (the study's definition), which the table labels (Nm)^2
    s
  evidence:
  - docs/results/studies/table-11-1.json
  - docs/results/studies/table-11-1.txt
  command: aostp study table-11-1 --json docs/results/studies/table-11-1.json
  values:
  - label: scenario 1, run time
    published: 1.349
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=1].run_time_s
  - label: scenario 2, run time
    published: 1.349
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=2].run_time_s
  - label: scenario 3, run time
    published: 1.35
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=3].run_time_s
  - label: scenario 4, run time
    published: 1.35
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=4].run_time_s
  - label: scenario 5, run time
    published: 1.334
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=5].run_time_s
  - label: scenario 6, run time
    published: 1.334
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=6].run_time_s
  - label: scenario 7, run time
    published: 1.35
    unit: s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=7].run_time_s
  - label: scenario 1, energy
    published: 8.691
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=1].energy
  - label: scenario 2, energy
    published: 8.691
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=2].energy
  - label: scenario 3, energy
    published: 8.72
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=3].energy
  - label: scenario 4, energy
    published: 8.72
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=4].energy
  - label: scenario 5, energy
    published: 8.784
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=5].energy
  - label: scenario 6, energy
    published: 8.821
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=6].energy
  - label: scenario 7, energy
    published: 8.72
    unit: V^2 s
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=7].energy
  - label: scenario 1, objective
    published: 2.084
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=1].objective
  - label: scenario 2, objective
    published: 2.084
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=2].objective
  - label: scenario 3, objective
    published: 2.088
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=3].objective
  - label: scenario 4, objective
    published: 2.088
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=4].objective
  - label: scenario 5, objective
    published: 2.08
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=5].objective
  - label: scenario 6, objective
    published: 2.083
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=6].objective
  - label: scenario 7, objective
    published: 2.088
    unit: ''
    tolerance_rel: 0.012
    ours:
      path: docs/results/studies/table-11-1.json
      key: rows[scenario=7].objective
  figure: table_11_1
- id: fig-11.1
  kind: figure
  chapter: 11
  section: '11.1'
  caption_de: Dezentrale Methode
  title: Decentralised baggage handling (one check-in desk, one loading station per gate)
  shows: airport conveyor layout
  published: ''
  status: NOT_APPLICABLE
  reason: an airport layout diagram, nothing computed
- id: fig-11.2
  kind: figure
  chapter: 11
  section: '11.1'
  caption_de: Zentrale Methode
  title: Centralised baggage handling (a central sorter feeding the loading stations)
  shows: airport conveyor layout
  published: ''
  status: NOT_APPLICABLE
  reason: an airport layout diagram, nothing computed
- id: fig-11.3
  kind: figure
  chapter: 11
  section: '11.1'
  caption_de: ''
  title: (no caption in the text version)
  shows: the text version of the dissertation numbers no figure 11.3 (the captions jump from 11.2 to 11.4)
  published: ''
  status: NOT_APPLICABLE
  reason: the caption is missing from the text we have; presumably a figure lost in the conversion
- id: fig-11.4
  kind: figure
  chapter: 11
  section: '11.2'
  caption_de: Verladezeiten Roboter mit stochastisch-optimalen Trajektorien und nicht-optimalen Trajektorien sowie
    manuell; die mit *Transport 1 bis 4* ...
  title: 'Loading times: robot with stochastic-optimal trajectories vs non-optimal trajectories vs manual'
  shows: 'timeline of one flight''s loading with the four apron transports: a 4 s robot cycle (15 bags per minute,
    900 bags/h per station) against 12 s for non-optimal trajectories and 90 bags/h per worker'
  published: cycle 4 s, 900 bags/h per station (9x manual); 600 bags of an A380 in 2 min 13 s on 18 stations
  status: DIFFERS
  reason: 'our simulated cell (scenario 5, 20 bags, lockstep sim time) cycles in 4.28 s, 840 bags/h instead of 900:
    the loaded motion matches (1.33 s against 1.334 s in Table 11.1), the rest of our cycle (pick-up and place dwells,
    the return) takes 2.95 s where the 4 s cycle leaves 2.67 s'
  evidence:
  - docs/results/cell-runs/scenario5-20bags-lockstep.json
  command: aostp cell --scenario 5 --bags 20 --sim-time --json docs/results/cell-runs/scenario5-20bags-lockstep.json
  values:
  - label: bags per hour per station
    published: 900.0
    unit: 1/h
    ours:
      path: docs/results/cell-runs/scenario5-20bags-lockstep.json
      key: bags_per_hour
  - label: cycle time
    published: 4.0
    unit: s
    ours:
      path: docs/results/cell-runs/scenario5-20bags-lockstep.json
      key: mean_cycle_time_s
  - label: motion time
    published: 1.334
    unit: s
    ours:
      path: docs/results/cell-runs/scenario5-20bags-lockstep.json
      key: mean_motion_time_s
- id: fig-11.5
  kind: figure
  chapter: 11
  section: '11.2'
  caption_de: Verladeintervalle für Roboter mit optimalen Trajektorien und nicht-optimalen Trajektorien sowie manuell;
    die mit *Transport 1 bis 4* bezeichneten ...
  title: Loading intervals for robots with optimal and non-optimal trajectories and manual loading
  shows: the loading split into four time slices 5 min apart (33 s each with optimal trajectories)
  published: slices of 1 min 40 s (non-optimal) and 33 s (optimal)
  status: NOT_APPLICABLE
  reason: an airport scheduling illustration derived from the cycle time (compared in fig-11.4), nothing else computed
- id: fig-11.6
  kind: figure
  chapter: 11
  section: '11.2'
  caption_de: Anschaffungs-, Integrations- und Verladekosten im Vergleich
  title: Purchase, integration and maintenance costs of the scenarios compared
  shows: a qualitative high / medium / low rating per scenario
  published: ''
  status: NOT_APPLICABLE
  reason: a qualitative economic rating, nothing computed
