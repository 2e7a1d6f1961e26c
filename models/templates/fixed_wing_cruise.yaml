# TEMPLATE: a fixed-wing aircraft in cruise, in the plain model format.
# Copy it, change the numbers. Reference: docs/formats.md.
name: my_plane
description: Small fixed wing with split ailerons, elevator, rudder and a pusher (template).
source: template numbers, replace with yours
mass_kg: 2.0
inertia_kg_m2: {Ixx: 0.09, Iyy: 0.15, Izz: 0.17}
flight_condition:
  u_b0_m_s: 19.0                    # cruise airspeed, m/s
  air_density_kg_m3: 1.225
  theta0_deg: 0.0                   # pitch attitude of the trim, deg
  g_m_s2: 9.80665
# The 9x9 linear model, states u v w p q r phi theta psi, from your aerodynamic
# model. The rank (PBH) test of the verdict needs it: a zero matrix fails it.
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
# In cruise the index is measured on axial force and the three moments.
authority_axes: [X, L, M, N]
# u0: the drag the pusher holds, X = 1/2 rho S u^2 CD0.
nominal_effort: {method: cruise_drag, wing_area_m2: 0.31, cd0: 0.03}
# Surfaces: limits_deg in degrees; the derivatives are per RADIAN of deflection
# (force in N, moment in N m). `even:` lists the axes on which the effect is d*|delta|
# (drag of a deflected surface, the same sign both ways). Partners (left/right) name
# each other and are not resized when one of them fails.
effectors:
  - {name: ail_r, kind: surface, limits_deg: [-25, 25], partner: ail_l,
     derivatives: {X: -0.1, L: -6.0, N: 1.4}, even: [X]}
  - {name: ail_l, kind: surface, limits_deg: [-25, 25], partner: ail_r,
     derivatives: {X: -0.1, L: 6.0, N: -1.4}, even: [X]}
  - {name: elev, kind: surface, limits_deg: [-25, 25],
     derivatives: {X: -0.35, Z: -3.5, M: -10.0}, even: [X]}
  - {name: rud, kind: surface, limits_deg: [-25, 25],
     derivatives: {X: -0.1, Y: 5.8, L: 0.6, N: -4.3}, even: [X]}
  # A rotor with a 0-1 thrust setting (`limits`): derivatives per unit of setting,
  # i.e. the full thrust in N along +X for a pusher/puller.
  - {name: prop, kind: rotor, limits: [0, 1], derivatives: {X: 7.0},
     basis: {role: forward, max_thrust_N: 7.0}}
