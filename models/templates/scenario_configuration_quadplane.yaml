# TEMPLATE: a scenario for a configuration model (configuration family quadplane) in two flight
# conditions, hover and cruise: K_max is taken over conditions x failure cases. Paths are
# read from this file's folder; the vehicle is then known by its `name:` (my_quadplane).
# Reference: docs/formats.md ("Scenario", "Which commands need which scenario sections").
#   ftsizing check models/templates/scenario_configuration_quadplane.yaml
#   ftsizing assess models/templates/scenario_configuration_quadplane.yaml
#   ftsizing size models/templates/scenario_configuration_quadplane.yaml
#   ftsizing run models/templates/scenario_configuration_quadplane.yaml
name: my_quadplane_study            # REQUIRED, a plain name: it becomes part of folder names
description: >-
  Single surface locks and a half-thrust pusher of the template quadplane, in hover
  and in cruise at 18 m/s, sized over both conditions and looped.
vehicle: configuration_quadplane.yaml    # the model file (or a bundled model's name)
# rho_ref, the nominal index that alpha scales: every effector of the healthy vehicle, at
# each condition (in hover the surfaces carry nothing, so a fixed-wing-only set would have
# no authority there; `exclude: [...]` or `only: [...]` choose a subset).
reference: {vehicle: configuration_quadplane.yaml}
# The verdict: controllable if max XACAI with sizing factors K <= k_cap (>= 1) reaches
# alpha_min (0..1) * rho_ref, and the rank test passes.
requirement: {k_cap: 3, alpha_min: 0.25}
# conditions: where the vehicle must survive its failures. speed_m_s 0 is hover (axes
# Z L M N, u0 the weight); above 0 the model's cruise_axes and u0 the drag. Optional per
# condition: air_density_kg_m3 (default the model's), axes.
conditions:
  - {name: hover, speed_m_s: 0.0}
  - {name: cruise, speed_m_s: 18.0}
failures:
  - none                                                          # the healthy vehicle
  # the ailerons and elevator halves locked, one at a time, at either end of their travel
  # (each case is assessed at both ends; the worse is reported; locks apply to surfaces)
  - {enumerate: {modes: [lock], orders: [1], effectors: [ail_r, ail_l, elev_r, elev_l]}}
  # positions are in the unit of the limits (deg for a surface, a 0..1 setting for a rotor)
  - rudder:lock@0deg          # the rudder stuck at neutral
  - ail_r:lock@+10deg
  - pusher:loss=0.25          # a quarter of the forward propeller's thrust lost (loss of effectiveness)
  # Left out, as no size recovers them: any lift-rotor loss, even half of one (with 4
  # lift rotors, balancing M and N ties the others' thrust to the failed one's: the weight
  # is lost in hover, assess gives XACAI <= 0), and the rudder locked at full deflection
  # in cruise (its yaw moment exceeds what the rest can oppose). Add
  #   - {enumerate: {modes: [loss], orders: [1], effectors: [lift_fr, lift_rr, lift_rl, lift_fl]}}
  # or {enumerate: {modes: [lock], orders: [1], kinds: [surface]}} to see `assess` say "no"
  # for them.
# sizing: needed by `size` and `run`; each case is a requirement alpha (Table 5 numbering).
sizing:
  cases:
    - {alpha: 0.5, label: 50% deterioration}
    - {alpha: 0.25, label: 75% deterioration}
# mdao: needed by `run` (the XDSM loop). No mdao.design: the configuration's inputs are the
# initial design (wing, tails, surface fractions, T/W, rotor arms), and a field there is
# refused. The derivatives follow the design at every iteration.
mdao:
  case: 1                   # which sizing case the loop sizes for (or alpha: A instead)
  # effector_groups: effectors sized together (FAST-OAD names data:geometry:wing:aileron:*, ...).
  # Surfaces of one effector group need equal areas; rotor effector groups hold rotors of their role.
  # OPTIONAL for a configuration model: omitted, they are inferred (surfaces by type,
  # pushers forward_rotor, lift rotors vtol_rotor).
  effector_groups:
    aileron: [ail_r, ail_l]
    elevator: [elev_r, elev_l]
    rudder: [rudder]
    forward_rotor: [pusher]
    vtol_rotor: [lift_fr, lift_rr, lift_rl, lift_fl]
  mass_model:
    # a reference propulsion unit at a reference max thrust (here the model's lift unit),
    # scaled with the thrust the loop asks for
    rotor: {max_thrust_N: 25.0, propeller_kg: 0.030, motor_kg: 0.120, esc_kg: 0.025}
    # needed with surface effector groups: panel mass per area and a reference servo per area
    surface: {areal_density_kg_m2: 2.0, servo_kg: 0.030, servo_area_m2: 0.03}
  solver: {maxiter: 30, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}   # NonlinearBlockGS
