# MANUTEC r3, first three joints, point payload at the tool centre point (TCP).
# Source: Table 4.1 (= Table 13.1) of the dissertation; kinematics (3.5)-(3.7).
# Units: kg, m, kg m^2; gear ratios dimensionless; g in m/s^2.
kinematics:
  a1: 0.6     # m, height of joint 2 above the base frame origin. Not given in the source;
              # implied by the workspace box of section 8.1.4 (z - a1 in [-0.015, 0.009] m).
  a3: 0.5     # m, joint 2 -> joint 3
  a4: 0.98    # m, joint 3 -> TCP
links:
  I_A1: 1.16          # kg m^2, arm 1 about joint axis 1 (= I_A1,33)
  I_A2:               # kg m^2, inertia tensor of arm 2 about its centre of mass, frame O2
    xx: 2.58
    xy: 0.0
    xz: -0.46
    yy: 2.73
    yz: 0.0
    zz: 0.064
  I_A3:               # kg m^2, inertia tensor of arm 3 incl. hand about its centre of mass, frame O3
    xx: 5.41
    xy: 0.0
    xz: 0.33
    yy: 5.6
    yz: 0.0
    zz: 0.39
  m_G2: 56.5          # kg, total arm 2
  m_G3: 60.3          # kg, total arm 3 incl. hand
  s2: [0.172, 0.0, 0.205]   # m, centre of mass of arm 2 in frame O2
  s3: [0.028, 0.0, 0.202]   # m, centre of mass of arm 3 in frame O3
motors:
  I_R: [0.0013, 0.0013, 0.0013]   # kg m^2, rotor inertia about its axis
  rho: [-105.0, 210.0, 60.0]      # gear reduction ratios
  V: [-1.2, -1.2, -1.2]           # N m/V, motor torque per volt, (5.6) u = tau / (rho V)
  # u_max (V, |u| <= u_max): u_max_v of aostp_common/config/cell_constants.yaml
gravity: 9.81                     # m/s^2
