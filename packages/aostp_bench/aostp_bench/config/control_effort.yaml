# Controller gain sets of the control-effort study (Figs. 10.19/10.20): `aostp study
# control-effort` runs with the simulated cell's gains (baggage_cell_sim/config/cell.yaml,
# K_p 400 1/s^2, K_d 40 1/s), `aostp study control-effort-published-gains` with these.
# Loaded by aostp_bench.control_effort_gains.load_control_effort_config; every key is required.
published:
  kp: [34.08, 34.08, 34.08]   # 1/s^2, dissertation section 5.1.2 (5.25)
  kd: [0.89, 1.12, 1.34]      # 1/s, (5.26)
  source: dissertation section 5.1.2, (5.24)-(5.26)
  protective_stop: false      # the dissertation's simulation (section 10.1) has no watchdog;
                              # the cell's stops at 0.15 rad tracking error would cut motions
                              # short that these lightly damped gains track less tightly
plans:
  sigma_step_kg: 1.0          # the robust plans continue in sigma_0 from the deterministic one
                              # in these steps: with 5 kg steps the warm start left the fast
                              # branch at 20 kg (t_f 1.76 s at mean 7.5 kg, where the best
                              # optimum takes 1.39 s; docs/results/reproduction/branches.md)
