# Hexacopter PPNNPN of Du et al., JGCD 38(5), 2015 (written by tools/make_hexacopters.py).
name: hexacopter_ppnnpn
description: Hexacopter, rotor spin pattern PPNNPN, hover.
source: Du, Quan, Yang, Cai, JGCD 38(5) 2015, section V
mass_kg: 1.535
inertia_kg_m2: {Ixx: 0.0411, Iyy: 0.0478, Izz: 0.0599}
flight_condition: {u_b0_m_s: 0.0, g_m_s2: 9.8}
state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.8, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
authority_axes: [Z, L, M, N]   # Du's T = -Z
nominal_effort: {method: weight}   # u0: Z = -m g
effectors:
  - {name: f1, label: 'f1', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: 0, M: 0.275, N: 0.1}, basis: {azimuth_deg: 0, arm_m: 0.275, spin: 1}}
  - {name: f2, label: 'f2', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: -0.238156986041, M: 0.1375, N: 0.1}, basis: {azimuth_deg: 60, arm_m: 0.275, spin: 1}}
  - {name: f3, label: 'f3', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: -0.238156986041, M: -0.1375, N: -0.1}, basis: {azimuth_deg: 120, arm_m: 0.275, spin: -1}}
  - {name: f4, label: 'f4', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: 0, M: -0.275, N: -0.1}, basis: {azimuth_deg: 180, arm_m: 0.275, spin: -1}}
  - {name: f5, label: 'f5', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: 0.238156986041, M: -0.1375, N: 0.1}, basis: {azimuth_deg: 240, arm_m: 0.275, spin: 1}}
  - {name: f6, label: 'f6', kind: rotor, limits_N: [0, 6.125], derivatives: {Z: -1.0, L: 0.238156986041, M: 0.1375, N: -0.1}, basis: {azimuth_deg: 300, arm_m: 0.275, spin: -1}}
