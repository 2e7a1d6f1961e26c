# TEMPLATE: a quadplane (fixed wing + four VTOL rotors) in cruise, in the plain model
# format; the sizing paper's hybrid (models/hybrid_fw_vtol.yaml) is the full example.
name: my_quadplane
description: Fixed wing with four VTOL rotors, cruise (template).
source: template numbers, replace with yours
mass_kg: 2.0
inertia_kg_m2: {Ixx: 0.09, Iyy: 0.15, Izz: 0.17}
flight_condition: {u_b0_m_s: 19.0, air_density_kg_m3: 1.225, g_m_s2: 9.80665}
state_matrix:   # eq 81 of the sizing paper (the hybrid's); replace with your aircraft's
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
nominal_effort: {method: cruise_drag, wing_area_m2: 0.31, cd0: 0.03}
effectors:
  - {name: ail_r, kind: surface, limits_deg: [-25, 25], partner: ail_l,
     derivatives: {L: -6.0, N: 1.4}, even: [X, N]}
  - {name: ail_l, kind: surface, limits_deg: [-25, 25], partner: ail_r,
     derivatives: {L: 6.0, N: -1.4}, even: [X, N]}
  - {name: elev, kind: surface, limits_deg: [-25, 25], derivatives: {X: -0.35, Z: -3.5, M: -10.0},
     even: [X]}
  - {name: rud, kind: surface, limits_deg: [-25, 25], derivatives: {Y: 5.8, L: 0.6, N: -4.3},
     even: [X]}
  - {name: prop, kind: rotor, limits: [0, 1], derivatives: {X: 7.0},
     basis: {role: forward, max_thrust_N: 7.0}}
  # VTOL rotors with a 0-1 setting: derivatives per unit setting = f_max (N) times the
  # thrust direction and lever arms. This template writes thrust along -Z (dZ = -f_max,
  # dL = -y f_max, dM = x f_max, dN = spin k f_max); the paper's hybrid writes +Z:
  # keep one convention in a model.
  - {name: v1, kind: rotor, limits: [0, 1], derivatives: {Z: -6.0, L: -1.9, M: 3.0, N: 0.1},
     basis: {role: vtol, max_thrust_N: 6.0, x_m: 0.5, y_m: 0.32, spin: 1}}
  - {name: v2, kind: rotor, limits: [0, 1], derivatives: {Z: -6.0, L: 1.9, M: 3.0, N: -0.1},
     basis: {role: vtol, max_thrust_N: 6.0, x_m: 0.5, y_m: -0.32, spin: -1}}
  - {name: v3, kind: rotor, limits: [0, 1], derivatives: {Z: -6.0, L: 1.9, M: -3.0, N: 0.1},
     basis: {role: vtol, max_thrust_N: 6.0, x_m: -0.5, y_m: -0.32, spin: 1}}
  - {name: v4, kind: rotor, limits: [0, 1], derivatives: {Z: -6.0, L: -1.9, M: -3.0, N: -0.1},
     basis: {role: vtol, max_thrust_N: 6.0, x_m: -0.5, y_m: 0.32, spin: -1}}
