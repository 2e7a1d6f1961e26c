# TEMPLATE: a scenario for a configuration model (configuration family fixed_wing): assessment,
# sizing and the MDAO loop with the derivatives following the design. Paths are read from
# this file's folder; the vehicle is then known by its `name:` (my_fixed_wing).
# Reference: docs/formats.md ("Scenario", "Which commands need which scenario sections").
#   ftsizing check models/templates/scenario_configuration_fixed_wing.yaml
#   ftsizing assess models/templates/scenario_configuration_fixed_wing.yaml
#   ftsizing size models/templates/scenario_configuration_fixed_wing.yaml
#   ftsizing run models/templates/scenario_configuration_fixed_wing.yaml
name: my_fixed_wing_study           # REQUIRED, a plain name: it becomes part of folder names
description: >-
  Single control-surface losses and locks of the template fixed-wing in cruise at 17 m/s,
  sized and looped.
vehicle: configuration_fixed_wing.yaml   # the model file (or a bundled model's name)
# rho_ref, the nominal index that alpha scales: every effector of the healthy vehicle.
reference: {vehicle: configuration_fixed_wing.yaml}
# The verdict: controllable if max XACAI with sizing factors K <= k_cap (>= 1) reaches
# alpha_min (0..1) * rho_ref, and the rank test passes.
requirement: {k_cap: 3, alpha_min: 0.25}
# conditions: speed_m_s > 0 only for a fixed-wing (axes: the model's cruise_axes, u0 the
# drag at that speed). Here the design's cruise and a faster dash at another density.
conditions:
  - {name: cruise, speed_m_s: 17.0}
  - {name: dash, speed_m_s: 24.0, air_density_kg_m3: 1.19}
failures:
  - none                                                     # the healthy vehicle
  # the ailerons and elevator halves lost, one at a time. The rudder's full loss is left
  # out: the ailerons' drag is too little yaw to replace it (assess says "no" for it: add
  # `kinds: [surface]` instead of `effectors:` to see it).
  - {enumerate: {modes: [loss], orders: [1], effectors: [ail_r, ail_l, elev_r, elev_l]}}
  - rudder:loss=0.5         # half the rudder's effectiveness lost
  # positions are in the unit of the limits (deg for a surface)
  - ail_r:lock@+10deg
  - elev_r:lock@-5deg
  - prop:loss=0.3           # 30 % of the propeller's thrust lost (loss of effectiveness)
# sizing: needed by `size` and `run`; each case is a requirement alpha (Table 5 numbering).
sizing:
  cases:
    - {alpha: 0.5, label: 50% deterioration}
    - {alpha: 0.25, label: 75% deterioration}
# mdao: needed by `run` (the XDSM loop). No mdao.design: the configuration's inputs are the
# initial design (wing, tails, surface fractions, T/W), and a field there is refused.
mdao:
  case: 1                   # which sizing case the loop sizes for (or alpha: A instead)
  # effector_groups: effectors sized together (FAST-OAD names data:geometry:wing:aileron:*, ...).
  # Surfaces of one effector group need equal areas. OPTIONAL for a configuration model: omitted,
  # they are inferred (surfaces by type, pushers forward_rotor, lift rotors vtol_rotor).
  effector_groups:
    aileron: [ail_r, ail_l]
    elevator: [elev_r, elev_l]
    rudder: [rudder]
    forward_rotor: [prop]
  mass_model:
    # a reference propulsion unit at a reference max thrust, scaled with the thrust the loop
    # asks for; panels and servos of the control surfaces
    rotor: {max_thrust_N: 8.6, propeller_kg: 0.012, motor_kg: 0.060, esc_kg: 0.015}
    surface: {areal_density_kg_m2: 1.5, servo_kg: 0.009, servo_area_m2: 0.02}
  solver: {maxiter: 30, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}   # NonlinearBlockGS
