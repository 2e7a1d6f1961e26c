# Y6 coaxial hexacopter: three arms at 60, 180 and 300 deg, a coaxial pair of
# counter-rotating rotors on each (u: upper, spin +1; l: lower, spin -1).
# 3 kg, arms 0.35 m, yaw-to-thrust ratio k = Q/T = 0.02 m, 10 N per rotor: in hover
# each rotor gives W/6 = 4.9 N (49 % throttle); after a rotor loss its partner alone
# carries its arm's W/3 = 9.8 N. Principal inertias estimated for a 3 kg frame of this
# size (a point-mass model of motors on the arms plus a central body).
name: y6_coaxial
description: Y6 coaxial hexacopter, 3 kg, three arms of coaxial counter-rotating pairs, hover.
source: this package's illustrative model (geometry as above; k = Q/T = 0.02 m)
mass_kg: 3.0
inertia_kg_m2: {Ixx: 0.075, Iyy: 0.075, Izz: 0.13}
flight_condition: {u_b0_m_s: 0.0, g_m_s2: 9.80665}
state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.80665, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.80665, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
authority_axes: [Z, L, M, N]
nominal_effort: {method: weight}   # u0: Z = -m g
effectors:
  - {name: au, label: 'au', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: -0.303108891325, M: 0.175, N: 0.02}, basis: {azimuth_deg: 60, arm_m: 0.35, spin: 1}}
  - {name: al, label: 'al', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: -0.303108891325, M: 0.175, N: -0.02}, basis: {azimuth_deg: 60, arm_m: 0.35, spin: -1}}
  - {name: bu, label: 'bu', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: -4.28626379702e-17, M: -0.35, N: 0.02}, basis: {azimuth_deg: 180, arm_m: 0.35, spin: 1}}
  - {name: bl, label: 'bl', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: -4.28626379702e-17, M: -0.35, N: -0.02}, basis: {azimuth_deg: 180, arm_m: 0.35, spin: -1}}
  - {name: cu, label: 'cu', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: 0.303108891325, M: 0.175, N: 0.02}, basis: {azimuth_deg: 300, arm_m: 0.35, spin: 1}}
  - {name: cl, label: 'cl', kind: rotor, limits_N: [0, 10.0], derivatives: {Z: -1.0, L: 0.303108891325, M: 0.175, N: -0.02}, basis: {azimuth_deg: 300, arm_m: 0.35, spin: -1}}
