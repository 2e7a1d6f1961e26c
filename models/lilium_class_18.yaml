# Lilium-class eVTOL in hover, 18 tilted ducted fans (written by tools/make_lilium_class.py).
# ASSUMED geometry, not the manufacturer's data (the script's docstring gives every choice):
# canard fans at x = 3.2 m, wing fans at x = -1.6 m, 0.5 m apart; flaps tilted
# +/-10 deg fore/aft, fans canted +/-5 deg sideways; thrust 0-2336 N each; reactive torque
# 0.03 N m per N, spins alternating; mass 3175 kg. Do not edit the numbers by hand.
name: lilium_class_18
description: Lilium-class eVTOL, 18 tilted ducted fans, hover, six axes (assumed geometry).
source: assumed geometry of a canard-and-wing ducted-fan eVTOL (tools/make_lilium_class.py)
mass_kg: 3175.0
inertia_kg_m2: {Ixx: 12000.0, Iyy: 9000.0, Izz: 20000.0}
flight_condition: {u_b0_m_s: 0.0, g_m_s2: 9.81}
state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.81, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.81, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
authority_axes: [X, Y, Z, L, M, N]
nominal_effort: {method: weight}   # u0: Z = -m g
effectors:
  - {name: cl1, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 0.877865157923, M: 3.14232768604, N: -0.089551077846}, basis: {x_m: 3.2, y_m: -0.900, spin: -1}}
  - {name: cl2, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 1.36845147692, M: 3.13717719707, N: -0.546338016387}, basis: {x_m: 3.2, y_m: -1.400, spin: 1}}
  - {name: cl3, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: 1.85903779591, M: 3.13717719707, N: 0.632841620792}, basis: {x_m: 3.2, y_m: -1.900, spin: -1}}
  - {name: cr1, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -0.877865157923, M: 3.14232768604, N: 0.089551077846}, basis: {x_m: 3.2, y_m: 0.900, spin: 1}}
  - {name: cr2, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -1.36845147692, M: 3.13717719707, N: 0.546338016387}, basis: {x_m: 3.2, y_m: 1.400, spin: -1}}
  - {name: cr3, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: -1.85903779591, M: 3.13717719707, N: -0.632841620792}, basis: {x_m: 3.2, y_m: 1.900, spin: 1}}
  - {name: wl1, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 1.17221694932, M: -1.56730097629, N: 0.374390202168}, basis: {x_m: -1.6, y_m: -1.200, spin: -1}}
  - {name: wl2, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 1.66280326831, M: -1.57245146526, N: -0.186201061659}, basis: {x_m: -1.6, y_m: -1.700, spin: 1}}
  - {name: wl3, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: 2.15338958731, M: -1.57245146526, N: 0.272704666064}, basis: {x_m: -1.6, y_m: -2.200, spin: -1}}
  - {name: wl4, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: 2.6439759063, M: -1.56730097629, N: -0.633901015383}, basis: {x_m: -1.6, y_m: -2.700, spin: 1}}
  - {name: wl5, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 3.13456222529, M: -1.56730097629, N: 0.720404619788}, basis: {x_m: -1.6, y_m: -3.200, spin: -1}}
  - {name: wl6, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: 3.62514854428, M: -1.57245146526, N: -0.532215479279}, basis: {x_m: -1.6, y_m: -3.700, spin: 1}}
  - {name: wr1, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -1.17221694932, M: -1.56730097629, N: -0.374390202168}, basis: {x_m: -1.6, y_m: 1.200, spin: 1}}
  - {name: wr2, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -1.66280326831, M: -1.57245146526, N: 0.186201061659}, basis: {x_m: -1.6, y_m: 1.700, spin: -1}}
  - {name: wr3, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: -2.15338958731, M: -1.57245146526, N: -0.272704666064}, basis: {x_m: -1.6, y_m: 2.200, spin: 1}}
  - {name: wr4, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: -0.085841482786, Z: -0.981172637986, L: -2.6439759063, M: -1.56730097629, N: 0.633901015383}, basis: {x_m: -1.6, y_m: 2.700, spin: -1}}
  - {name: wr5, kind: rotor, limits_N: [0, 2336], derivatives: {X: 0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -3.13456222529, M: -1.56730097629, N: -0.720404619788}, basis: {x_m: -1.6, y_m: 3.200, spin: 1}}
  - {name: wr6, kind: rotor, limits_N: [0, 2336], derivatives: {X: -0.17300720881, Y: 0.085841482786, Z: -0.981172637986, L: -3.62514854428, M: -1.57245146526, N: 0.532215479279}, basis: {x_m: -1.6, y_m: 3.700, spin: -1}}
