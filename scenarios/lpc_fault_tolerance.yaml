# The first fault-tolerant sizing of the allocation paper's vehicle (Asper & Woolsey
# 2025, Fig. 2): NASA Lift+Cruise, every single lift-rotor loss (n1..n8) and every
# single surface lock (at both limits) at each of GUAM's 28 table speeds, hover to
# 66.9 m/s cruise. Inputs are increments about GUAM's trim at each speed: a lost
# lift rotor stops (absolute speed zero, Δ = −trim), a locked surface holds an
# absolute limit. From 48.87 m/s the lift rotors are parked (trim 0 rpm, no
# effect): their losses there are the nominal vehicle and cost nothing.
# Run: ftsizing size lpc_fault_tolerance --out runs/lpc-ft
name: lpc_fault_tolerance
description: >-
  NASA Lift+Cruise sized for single lift-rotor losses and surface locks at its 28 table
  speeds (0-66.9 m/s): K_max against speed, rho_ref of the nominal vehicle at each speed.
vehicle: nasa_lpc
# rho_ref at each speed: the nominal XACAI of the intact vehicle at that speed (the
# failed vehicle keeps alpha of the authority the intact one has there; one reference
# speed would ask 60x too much in hover or nothing at 40 m/s).
reference: {vehicle: nasa_lpc}
# Screening: controllable if full rank and max XACAI within K <= 3 reaches 0.25 rho_ref.
# degenerate: skip. The scheduled model has no even (drag) terms, so the XACAI is the
# distance to the boundary of a zonotope, whose facets all have regular subsets:
# skipping the degenerate ones (twin elevators, parked rotors) gives the same index
# (tests/test_conditions.py checks it) about 100x faster.
requirement: {k_cap: 3, alpha_min: 0.25, degenerate: skip}
# Every table speed, in two regimes. While the lift rotors turn (to 48.77 m/s) they
# carry the weight: axes X Z L M N, the sizing paper's cruise axes plus Z. Wing-borne
# (from 48.87 m/s, lift rotors parked) Z is trimmed by the angle of attack: the sizing
# paper's X L M N. Y is left out throughout: no effector makes side force on purpose.
condition_table:
  - {speeds_m_s: [0, 48.8], axes: [X, Z, L, M, N]}
  - {speeds_m_s: [48.8, 70], axes: [X, L, M, N]}
failures:
  - {enumerate: {modes: [loss], orders: [1], effectors: [n1, n2, n3, n4, n5, n6, n7, n8]}}
  - {enumerate: {modes: [lock], orders: [1], kinds: [surface]}}
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
    - {alpha: 0.5, label: 50% deterioration of control authority}
  k_cap: null
  mode: weighted
  index: xacai
