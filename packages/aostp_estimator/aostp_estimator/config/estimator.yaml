# Payload-mass estimator, flight statistics and the sensor model of the simulated MANUTEC r3.
# Loaded by aostp_estimator.config.load_estimator_config (schema: the dataclasses there, with
# unit and range of every key; every key is required, errors name it).
# Units: s, rad, rad/s, N m, kg. Joint vectors are [joint 1, joint 2, joint 3].
# t_1 and the category prior (mean, sigma) are shared constants: t_1_s, prior_mean_kg and
# prior_sigma_kg of aostp_common/config/cell_constants.yaml.
#
# Sensor figures (not given in the dissertation; chosen to be plausible for the r3):
#  - encoder: 4096 lines x 4 (quadrature) on the motor shaft, seen through the gear ratios
#    rho = [-105, 210, 60]: resolution 2 pi / (16384 |rho|) at the joint.
#  - tachometer: kappa_T = 0.03 V s/rad on the motor shaft (section 13.2.5) with 3 mV rms
#    noise -> 0.1 rad/s at the motor -> 0.1 / |rho| rad/s at the joint.
#  - actuator: 5 mV rms noise on the amplifier voltage -> |rho V| * 0.005 N m at the joint
#    (rho V = [126, -252, -72] N m/V).

sensors:                                      # used by baggage_cell_sim.measurement
  encoder_resolution: [3.652e-6, 1.826e-6, 6.392e-6]   # rad, quantisation step per joint
  velocity_noise_std: [9.5e-4, 4.8e-4, 1.7e-3]          # rad/s, tachometer white noise
  torque_noise_std: [0.63, 1.26, 0.36]                  # N m, actuator noise on tau_applied

mass_estimator:             # the estimate is delivered at t_0 + t_1 (cell_constants.yaml)
  prior:                    # the category prior (cell_constants.yaml)
    use_in_estimate: false  # true: Bayesian RLS with the prior as initial information;
                            # false: the prior is only reported while the estimate is invalid
  filter:
    window_samples: 41      # odd; sliding window for the Savitzky-Golay fit of q and qdot:
                            # 41 at 1 kHz = 40 ms, delay 20 ms (the offline default; the node
                            # sees 250 Hz joint states and uses node.window_samples)
    poly_order: 3           # polynomial order of the fit (1..4, < window_samples)
    torque_hold: zoh        # zoh: tau_k is held on [t_k, t_k+1); the centred fit at t_c is
                            # paired with (tau_c-1 + tau_c)/2; sample: paired with tau_c
    instrument: model       # model: recursive instrumental variables, the instrument is tau1 at
                            # the model acceleration M^-1 (tau - h) for the prior mass, free of
                            # the differentiation noise that is in the regressor;
                            # none: plain (weighted) RLS, biased by that noise (errors in variables)
  noise:                    # the estimator's noise model (weights of the three joints)
    velocity_std: [9.5e-4, 4.8e-4, 1.7e-3]   # rad/s, tachometer
    torque_std: [0.63, 1.26, 0.36]           # N m, applied-torque uncertainty
  standard_error:
    method: rls             # rls: sqrt(s^2 z'Wz)/z'W phi (= sqrt(P s^2) without instrument),
                            # s^2 the weighted residual variance; Monte Carlo (tests): the
                            # spread of the estimates is ~0.8 of it (slightly conservative);
                            # hac: Newey-West (Bartlett) sandwich over correlated residuals;
                            # ma: truncated kernel at lag N-1 (the filter's MA order); both
                            # are noisy with ~200 samples and overstate here
    hac_lags: 0             # 0 = 2 * window_samples
  validity:
    min_equations: 20       # regression samples (after the filter delay) before valid
    max_standard_error: 0.25 # kg (a tenth of the prior sigma); larger means the motion did not
                             # excite the mass enough and noise, not the payload, drives phi
    mass_range: [0.0, 30.0]  # kg; a data mean more than 3 standard errors outside is implausible
    max_abs_input: 10000.0   # |q|, |qdot|, |tau| above this are rejected as corrupt

flight_statistics:          # the category prior (cell_constants.yaml) holds until ...
  min_samples: 5            # ... this many weights are in; then the running statistics do
  change_threshold: 0.1     # kg; publish when mean or std moved more than this
  # the largest weight counted: cell_constants.yaml flight_weight_max_kg (shared with the
  # planner, which counts the weights the statistics owe it)

node:                       # defaults of the ROS parameters of aostp_estimator.estimator_node
  delta_s: 0.05             # s; publish at t_0 + t_1 - delta: the stage-1 lookup, its
                            # verification and the DDS hops must fit in (20 ms was too short
                            # on a loaded 2-core machine)
  window_samples: 11        # the Savitzky-Golay window at the node's input, the controller's
                            # 250 Hz /r3/joint_states: 11 = 40 ms, delay 20 ms, as 41 at 1 kHz
                            # (41 at 250 Hz would be 164 ms: no fit before t_1 - delta)
