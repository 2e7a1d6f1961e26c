# M600-class multirotor, 8 rotors, spin pattern PNPNPNPN (written by tools/make_m600.py;
# the tool's docstring says which numbers are FAST-UAV's and which are ASSUMED).
name: m600_octo
description: M600-class octocopter, spins PNPNPNPN, hover.
source: FAST-UAV 0.2.0b0 DJI M600 MDO case (mass, arms, thrust, torque); inertia, spins and the octocopter assumed
mass_kg: 15.42
inertia_kg_m2: {Ixx: 0.4828, Iyy: 0.4828, Izz: 0.8484}   # ASSUMED (tool docstring)
flight_condition: {u_b0_m_s: 0.0, air_density_kg_m3: 1.225, g_m_s2: 9.81}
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
authority_axes: [Z, L, M, N]
nominal_effort: {method: weight}   # u0: Z = -m g
effectors:
  - {name: f1, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: 0, M: 20.6242575, N: 0.931875}, basis: {azimuth_deg: 0, arm_m: 0.5533, spin: 1, max_thrust_N: 37.275}}
  - {name: f2, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: -14.58355234, M: 14.58355234, N: -0.931875}, basis: {azimuth_deg: 45, arm_m: 0.5533, spin: -1, max_thrust_N: 37.275}}
  - {name: f3, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: -20.6242575, M: 0, N: 0.931875}, basis: {azimuth_deg: 90, arm_m: 0.5533, spin: 1, max_thrust_N: 37.275}}
  - {name: f4, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: -14.58355234, M: -14.58355234, N: -0.931875}, basis: {azimuth_deg: 135, arm_m: 0.5533, spin: -1, max_thrust_N: 37.275}}
  - {name: f5, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: 0, M: -20.6242575, N: 0.931875}, basis: {azimuth_deg: 180, arm_m: 0.5533, spin: 1, max_thrust_N: 37.275}}
  - {name: f6, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: 14.58355234, M: -14.58355234, N: -0.931875}, basis: {azimuth_deg: 225, arm_m: 0.5533, spin: -1, max_thrust_N: 37.275}}
  - {name: f7, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: 20.6242575, M: 0, N: 0.931875}, basis: {azimuth_deg: 270, arm_m: 0.5533, spin: 1, max_thrust_N: 37.275}}
  - {name: f8, kind: rotor, limits: [0, 1], derivatives: {Z: -37.275, L: 14.58355234, M: 14.58355234, N: -0.931875}, basis: {azimuth_deg: 315, arm_m: 0.5533, spin: -1, max_thrust_N: 37.275}}
extras: {reactive_torque_to_thrust_m: 0.025, propeller_diameter_m: 0.4235}
