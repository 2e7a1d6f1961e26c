# TEMPLATE: a multirotor in hover (here a quadrotor in X), in the plain model format.
# Copy it, change the numbers, keep the comments you need. Reference: docs/formats.md.
# Check it with:  ftsizing assess models/templates/scenario_template.yaml
name: my_quad                       # scenarios and results know the vehicle by this name
description: Quadrotor in X, hover (template).
source: template numbers, replace with yours
mass_kg: 1.2                        # take-off mass, kg
inertia_kg_m2: {Ixx: 0.012, Iyy: 0.012, Izz: 0.022}   # about the body axes, kg m^2
flight_condition:
  u_b0_m_s: 0.0                     # 0: hover
  g_m_s2: 9.80665
# Linearised dynamics, states u v w p q r phi theta psi (9x9). In hover only gravity
# couples attitude to velocity: u_dot = -g theta, v_dot = g phi; the last three rows
# are the kinematics. Leave it out for a zero matrix.
state_matrix:
  - [0, 0, 0, 0, 0, 0, 0, -9.80665, 0]
  - [0, 0, 0, 0, 0, 0, 9.80665, 0, 0]
  - [0, 0, 0, 0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 1, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 1, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 1, 0, 0, 0]
# In hover the index is measured on vertical force and the three moments.
authority_axes: [Z, L, M, N]
# u0, the effort the effectors must hold: the weight, Z = -m g (thrust along -Z).
nominal_effort: {method: weight}
# Rotors: limits_N in newtons, so the derivatives are per newton of thrust.
# Sign convention (body axes X forward, Y right, Z down): thrust T points along -Z,
# so dZ/dT = -1; a rotor at (x, y) gives dL/dT = -y and dM/dT = +x; its reaction
# torque gives dN/dT = spin * k (k = torque / thrust, m; spin +1 or -1: +1 yaws the
# nose right, a rotor turning counter-clockwise seen from above).
# 4 x 6 N = 24 N of thrust for 11.8 N of weight: thrust below weight is warned about.
effectors:
  - {name: m1, kind: rotor, limits_N: [0, 6.0], derivatives: {Z: -1, L: -0.159, M: 0.159, N: 0.016},
     basis: {x_m: 0.159, y_m: 0.159, spin: 1}}     # front right
  - {name: m2, kind: rotor, limits_N: [0, 6.0], derivatives: {Z: -1, L: 0.159, M: 0.159, N: -0.016},
     basis: {x_m: 0.159, y_m: -0.159, spin: -1}}   # front left
  - {name: m3, kind: rotor, limits_N: [0, 6.0], derivatives: {Z: -1, L: 0.159, M: -0.159, N: 0.016},
     basis: {x_m: -0.159, y_m: -0.159, spin: 1}}   # rear left
  - {name: m4, kind: rotor, limits_N: [0, 6.0], derivatives: {Z: -1, L: -0.159, M: -0.159, N: -0.016},
     basis: {x_m: -0.159, y_m: 0.159, spin: -1}}   # rear right
