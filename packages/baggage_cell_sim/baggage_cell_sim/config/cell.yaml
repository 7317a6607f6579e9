# Simulated baggage cell: dwell times, rates, controller gains and protective-stop thresholds.
# Loaded by baggage_cell_sim.cycle.load_cell_config (schema: CellConfig there and the
# controller settings in baggage_cell_sim/controller.py; every key is required; errors name it).
# Units: s, Hz, 1/s^2, 1/s, V, rad, rad/s.
# Shared constants (aostp_common/config/cell_constants.yaml): the pick-up dwell
# (pickup_dwell_s, strapping, section 2.4.6), the stage-1 correction time t_1_s (on_t1
# callback) and the controller's voltage limit u_max_v.
cycle:
  drop_dwell_s: 0.45          # cutting the straps at the drop-off point
  position_tolerance_rad: 0.01   # |q(t_f) - theta_f| per joint above this is an anomaly
plant:
  rate_hz: 1000.0             # fixed-step RK4; must be an integer multiple of controller.rate_hz
  torque_limit: motor         # motor = |rho V| u_max = (945, 1890, 540) N m; planning =
                              # limits.tau_max (1134, 1890, 540) N m; or a list of 3 numbers
controller:
  rate_hz: 500.0              # zero-order hold of the command between ticks
  # Printed (5.26)/(5.27): kp 34.08, kd (0.89, 1.12, 1.34) -> damping ratio 0.08-0.11, too
  # weak for the 1.3 s motion (errors 0.12 rad, ringing through the drop dwell). Cell default:
  # omega_n = 20 rad/s, critically damped. See baggage_cell_sim/controller.py.
  kp: [400.0, 400.0, 400.0]   # 1/s^2
  kd: [40.0, 40.0, 40.0]      # 1/s
  gradient_terms: true        # include grad_theta F and grad_thetadot h of (5.24)
  protective_stop:            # the controller's watchdog (ControllerSettings.stop)
    enabled: true
    saturation_time_s: 0.05     # a joint clipped longer than this stops the robot
    tracking_error_rad: 0.15    # any |theta - theta_ref| beyond this stops the robot
    brake_gain_per_s: 15.0      # braking law qdd = -K_b qd (computed torque, planned mass)
    rest_velocity_rad_s: 0.02   # holding brakes engage once every |qd| is below this
    max_brake_time_s: 1.5       # ... or after this braking time at the latest
