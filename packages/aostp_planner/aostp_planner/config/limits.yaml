# Limits of chapter 6, (6.2)-(6.15). Symmetric: min = -max.
theta_max: [2.97, 2.01, 2.86]        # rad   (170, 115, 164 deg)
thetadot_max: [3.0, 1.5, 5.2]        # rad/s (172, 86, 298 deg/s)
# N m at the gear output shaft. Printed (6.14)/(6.15) and used in chapter 9. Note that
# |V rho| u_max = 1.2 * 105 * 7.5 = 945 N m for joint 1; 1134 N m would need |V_1| = 1.44 N m/V.
# The printed value is the default; set 945.0 here to use the motor-consistent bound.
tau_max: [1134.0, 1890.0, 540.0]
