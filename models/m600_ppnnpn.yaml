# M600-class multirotor, 6 rotors, spin pattern PPNNPN (written by tools/make_m600.py;
# the tool's docstring says which numbers are FAST-UAV's and which are ASSUMED).
name: m600_ppnnpn
description: M600-class hexacopter, spins PPNNPN, hover.
source: FAST-UAV 0.2.0b0 DJI M600 MDO case (mass, arms, thrust, torque); inertia, spins and the octocopter assumed
mass_kg: 15.42
inertia_kg_m2: {Ixx: 0.4028, Iyy: 0.4028, Izz: 0.6883}   # ASSUMED (tool docstring)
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
  - {name: f1, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: 0, M: 24.3033, N: 1.2425}, basis: {azimuth_deg: 0, arm_m: 0.489, spin: 1, max_thrust_N: 49.7}}
  - {name: f2, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: -21.0472752, M: 12.15165, N: 1.2425}, basis: {azimuth_deg: 60, arm_m: 0.489, spin: 1, max_thrust_N: 49.7}}
  - {name: f3, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: -21.0472752, M: -12.15165, N: -1.2425}, basis: {azimuth_deg: 120, arm_m: 0.489, spin: -1, max_thrust_N: 49.7}}
  - {name: f4, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: 0, M: -24.3033, N: -1.2425}, basis: {azimuth_deg: 180, arm_m: 0.489, spin: -1, max_thrust_N: 49.7}}
  - {name: f5, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: 21.0472752, M: -12.15165, N: 1.2425}, basis: {azimuth_deg: 240, arm_m: 0.489, spin: 1, max_thrust_N: 49.7}}
  - {name: f6, kind: rotor, limits: [0, 1], derivatives: {Z: -49.7, L: 21.0472752, M: 12.15165, N: -1.2425}, basis: {azimuth_deg: 300, arm_m: 0.489, spin: -1, max_thrust_N: 49.7}}
extras: {reactive_torque_to_thrust_m: 0.025, propeller_diameter_m: 0.4890}
