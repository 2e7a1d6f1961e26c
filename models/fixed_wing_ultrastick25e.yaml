# Fixed-wing UAV of the sizing paper (the hybrid without its four VTOL rotors):
# Pollet, Liscouët, Budinger, Delbecq, Moschetta, "Controllability assessment and
# fault-tolerant sizing of UAVs under effector failures", 2023 (hal-04659651).
# Table 2 (mass, inertia, limits), eq 81 (A0), eq 82 (B), eq 83 (Bf), eq 33/41/42
# (which entries are even in the deflection).
name: fixed_wing_ultrastick25e
description: >-
  E-flite Ultra Stick 25e fixed-wing (two ailerons, two elevators, rudder, nose rotor), cruise at 19 m/s.
source: Pollet et al. 2023, Table 2 and eqs 81-83
mass_kg: 1.959
inertia_kg_m2: {Ixx: 0.089, Iyy: 0.144, Izz: 0.162}
flight_condition:
  u_b0_m_s: 19.0
  air_density_kg_m3: 1.225
  theta0_deg: 0.0
  g_m_s2: 9.80
# eq 81, states u v w p q r phi theta psi (as printed, two decimals)
state_matrix:
  - [-0.38, 0.00, 0.60, 0.00, 0.00, 0.00, 0.00, -9.80, 0.00]
  - [0.00, -0.64, 0.00, 0.46, 0.00, -18.21, 9.50, 0.00, 0.00]
  - [-0.98, 0.00, -10.65, 0.00, 16.74, 0.00, 0.00, -0.21, 0.00]
  - [0.00, -2.02, 0.00, -12.47, 0.00, 4.05, 0.00, 0.00, 0.00]
  - [0.18, 0.00, -5.39, 0.00, -16.55, 0.00, 0.00, 0.00, 0.00]
  - [0.00, 1.30, 0.00, 0.86, 0.00, -3.09, 0.00, 0.00, 0.00]
  - [0.00, 0.00, 0.00, 1.00, 0.00, 0.00, 0.00, 0.00, 0.00]
  - [0.00, 0.00, 0.00, 0.00, 1.00, 0.00, 0.00, 0.00, 0.00]
  - [0.00, 0.00, 0.00, 0.00, 0.00, 1.00, 0.00, 0.00, 0.00]
authority_axes: [X, L, M, N]
# u0 = [D, 0, 0, 0], D = 1/2 rho S_w u_b0^2 C_D0 = 2.056 N, as the paper's
# supplemental script takes it.
nominal_effort: {method: cruise_drag, wing_area_m2: 0.31, cd0: 0.03}
# Derivatives per rad (surfaces) or per unit thrust setting (rotors), eq 83.
# even: axes where the effect is d*|delta| (drag), eq 33 / 41 / 42.
# dynamics: the servos and motor of NASA's UltraStick25e simulation (Effectors.xml):
# servos a first-order lag of 33 1/s (time constant 0.030 s) and a 20 ms delay; their
# +-30 deg travel is wider than the +-25 deg limits of Table 2, which are kept; the file
# gives no servo rate limit, so none is set. Motor: a 15 ms delay and a total time
# constant of 0.150 s, here a 0.135 s lag after the delay. The static indices ignore these.
effectors:
  - {name: rho1, label: "ρ1", kind: surface, limits_deg: [-25, 25], partner: rho2,
     derivatives: {L: -6.19, N: 1.39}, even: [X, N],
     dynamics: {time_constant_s: 0.030, delay_s: 0.020}}
  - {name: rho2, label: "ρ2", kind: surface, limits_deg: [-25, 25], partner: rho1,
     derivatives: {L: 6.19, N: -1.39}, even: [X, N],
     dynamics: {time_constant_s: 0.030, delay_s: 0.020}}
  - {name: eta1, label: "η1", kind: surface, limits_deg: [-25, 25], partner: eta2,
     derivatives: {X: -0.35, Z: -3.55, M: -10.19}, even: [X, N],
     dynamics: {time_constant_s: 0.030, delay_s: 0.020}}
  - {name: eta2, label: "η2", kind: surface, limits_deg: [-25, 25], partner: eta1,
     derivatives: {X: -0.35, Z: -3.55, M: -10.19}, even: [X, N],
     dynamics: {time_constant_s: 0.030, delay_s: 0.020}}
  - {name: zeta, label: "ζ", kind: surface, limits_deg: [-25, 25],
     derivatives: {Y: 5.84, L: 0.58, N: -4.28}, even: [X, M],
     dynamics: {time_constant_s: 0.030, delay_s: 0.020}}
  # Rotors: thrust setting in [0, 1]; derivatives from f_max and position (eq 34-36).
  # f_max: forward T/W 0.35 -> 6.73 N; VTOL T/W 1.25 over four rotors -> 6.01 N.
  - {name: tau_p, label: "τp", kind: rotor, limits: [0, 1],
     derivatives: {X: 6.73, L: 0.02},
     basis: {role: forward, max_thrust_N: 6.73},
     dynamics: {time_constant_s: 0.135, delay_s: 0.015}}
extras:
  wing_span_m: 1.27
  mean_aerodynamic_chord_m: 0.25
  thrust_to_weight_forward: 0.35
