# Payload-mass estimator, flight statistics and the sensor model of the simulated MANUTEC r3.
# Units: s, rad, rad/s, N m, kg. Joint vectors are [joint 1, joint 2, joint 3].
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

mass_estimator:
  t_1: 0.2                  # s after motion start t_0 at which the estimate is delivered
  prior:
    mean: 7.5               # kg, category prior (1:2 scale, section 2.3)
    sigma: 2.5              # kg
    use_in_estimate: false  # true: Bayesian RLS with the prior as initial information;
                            # false: the prior is only reported while the estimate is invalid
  filter:
    window_samples: 41      # odd; sliding window for the Savitzky-Golay fit of q and qdot:
                            # 41 at 1 kHz = 40 ms, delay 20 ms; at 250 Hz use 11 (delay 20 ms)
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

flight_statistics:
  prior_mean: 7.5           # kg, category prior used until min_samples weights are in
  prior_sigma: 2.5          # kg
  min_samples: 5            # weights needed before the running statistics replace the prior
  change_threshold: 0.1     # kg; publish when mean or std moved more than this
  max_weight: 50.0          # kg; larger weights are absurd for the cell (bag limit 15 kg at 1:2,
                            # 32 kg IATA heavy-bag limit) and are ignored
