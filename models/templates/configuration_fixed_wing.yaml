# TEMPLATE: a fixed-wing aircraft as a DESIGN (configuration family `fixed_wing`): a wing,
# horizontal and vertical tails with their control surfaces and one forward propeller, no
# lift rotors. ftsizing estimates every derivative from the geometry (docs/estimation.md:
# strip theory for the surfaces, eq 34-36 for the propeller), u0 (the cruise drag of the
# parabolic polar) and, unless you give it, the inertia.
# Here: a 2.5 kg fixed-wing, 1.6 m span, two ailerons, two elevator halves, a rudder and a
# nose propeller, cruise at 17 m/s.
# Copy it, rename (`name:`), replace the numbers. Reference: docs/formats.md
# ("Configuration model", "Configuration inputs").
#   ftsizing check models/templates/configuration_fixed_wing.yaml      (the model alone)
#   ftsizing check models/templates/scenario_configuration_fixed_wing.yaml
# The numbers are illustrative. `assumed: true` marks the ones a design source (a kit's
# data, FAST-OAD) usually does not give: keep the mark on every value you guess; results
# list them (vehicle.design.assumed, with the defaults you left out).
#
# Conventions: body axes X forward, Y right, Z down; L, M, N the roll, pitch and yaw
# moments. The propeller thrusts along +X (X = f_max, L = spin k f_max per unit setting
# 0..1). Surfaces (input in deg in files, rad inside): ailerons and elevators lift along -Z
# for a positive (trailing edge down) deflection, the rudder pushes +Y (trailing edge
# left); their drag is even in the deflection (eq 33: d |delta| on X and on one moment).
configuration: fixed_wing         # REQUIRED: multirotor | quadplane | fixed_wing
name: my_fixed_wing               # REQUIRED: scenarios and results know the vehicle by this
description: Fixed-wing, two ailerons, two elevators, rudder, nose propeller; cruise 17 m/s (template).
source: template numbers, replace with yours
# inputs: FAST-OAD `data:` variables, each {value: V, units: U, assumed: bool, note: text};
# converted to SI on load. Dimensionless inputs take no units (or "-").
inputs:
  # ---- REQUIRED: mass
  data:weight:mtow: {value: 2.5, units: kg}
  # ---- OPTIONAL: environment (defaults 9.80665 m/s**2 and 1.225 kg/m**3, reported as
  #   assumed when left out); a condition's air_density_kg_m3 overrides the density
  # data:environment:gravity: {value: 9.80665, units: m/s**2}
  # data:environment:air_density: {value: 1.225, units: kg/m**3}
  # ---- REQUIRED: wing and drag polar (u0 in cruise: D = q S CD0 + (m g)**2 / (q pi e b**2))
  data:geometry:wing:surface: {value: 0.36, units: m**2}        # reference area S
  data:geometry:wing:span: {value: 1.60, units: m}              # span b
  data:geometry:wing:MAC:length: {value: 0.225, units: m}       # mean aerodynamic chord
  data:geometry:wing:lambda: {value: 1.0, note: rectangular}    # OPTIONAL taper, default 1
  data:aerodynamics:CD0: {value: 0.030, assumed: true}          # parasitic drag coefficient
  data:aerodynamics:CDi:e: {value: 0.80, assumed: true}         # Oswald factor e
  # OPTIONAL tail dynamic-pressure ratio eta, default 0.9 (Nelson: 0.8 to 1.2)
  # data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true}
  # ---- REQUIRED: tails. arm: CG to the tail's aerodynamic centre (the tail is behind the
  #   CG, at x = -arm); the fin's span is its height (its root on the CG's plane, above it)
  data:geometry:tail:horizontal:surface: {value: 0.070, units: m**2}
  data:geometry:tail:horizontal:span: {value: 0.50, units: m}
  data:geometry:tail:horizontal:arm: {value: 0.80, units: m}
  # data:geometry:tail:horizontal:lambda: {value: 1.0}          # OPTIONAL, default 1
  data:geometry:tail:vertical:surface: {value: 0.035, units: m**2}
  data:geometry:tail:vertical:span: {value: 0.22, units: m}
  data:geometry:tail:vertical:arm: {value: 0.80, units: m}
  data:geometry:tail:vertical:lambda: {value: 0.7}              # OPTIONAL, default 1
  # ---- REQUIRED for each surface type present: chord ratio (surface chord / local chord,
  #   0 < c_f/c <= 1) and span fractions of its panel (0 <= inner < outer <= 1; a wing panel
  #   is the half-span, an elevator's the half-tail, the rudder's the fin height)
  data:geometry:wing:aileron:chord_ratio: {value: 0.25, assumed: true}
  data:geometry:wing:aileron:span_ratio:inner: {value: 0.40, assumed: true}
  data:geometry:wing:aileron:span_ratio:outer: {value: 0.95, assumed: true}
  data:geometry:tail:horizontal:elevator:chord_ratio: {value: 0.35, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:outer: {value: 1.0, assumed: true}
  data:geometry:tail:vertical:rudder:chord_ratio: {value: 0.40, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:outer: {value: 1.0, assumed: true}
  # ---- REQUIRED: forward propeller, max thrust (N) and its k = C_Q D / C_T (m); here
  #   T/W 0.35 and a 10 in propeller with C_T 0.11, C_P 0.045 (C_Q = C_P / 2 pi)
  data:propulsion:fixedwing:propeller:thrust:max: {value: 8.6, units: N}
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.0165, units: m, assumed: true}
  # ---- OPTIONAL: inertia about the CG, body axes, kg*m**2: Ixx, Iyy, Izz (all three; Ixz
  #   optional, default 0) or none. Left out, it is ESTIMATED (ftsizing.model.inertia) by
  #   Raymer's radii of gyration of a high-wing light monoplane (0.242, 0.397, 0.393) with
  #   the span and the fuselage length below. For this file: about Ixx 0.094, Iyy 0.12,
  #   Izz 0.18.
  # data:weight:inertia:Ixx: {value: 0.094, units: kg*m**2}
  # data:weight:inertia:Iyy: {value: 0.12, units: kg*m**2}
  # data:weight:inertia:Izz: {value: 0.18, units: kg*m**2}
  # data:weight:inertia:Ixz: {value: 0.0, units: kg*m**2}
  # ---- REQUIRED only to estimate the inertia
  data:geometry:fuselage:length: {value: 1.10, units: m, assumed: true}
# surfaces: REQUIRED in practice (the propeller alone controls X and L only). Each has:
#   name        REQUIRED identifier (failure strings: ail_r:lock@+25deg, ail_r:loss)
#   label       optional pretty name
#   type        REQUIRED aileron | elevator | rudder (which inputs above size it)
#   side        aileron: REQUIRED right | left; elevator: right | left (a half-tail) or both
#               (the whole tail as one surface, default); rudder: leave out
#   limits_deg  [lower, upper], lower < 0 < upper, default [-25, 25]
#   partner     default: the other side's surface of the same type (ail_r <-> ail_l); a
#               partner is not resized when its pair fails
# Two elevator halves of one effector group must have equal areas (the loop sizes one ratio).
surfaces:
  - {name: ail_r, label: "δa,r", type: aileron, side: right}
  - {name: ail_l, label: "δa,l", type: aileron, side: left}
  - {name: elev_r, type: elevator, side: right, limits_deg: [-20, 20]}
  - {name: elev_l, type: elevator, side: left, limits_deg: [-20, 20]}
  - {name: rudder, type: rudder}
# rotors: REQUIRED, one or more forward propellers (role forward; position optional,
# default on the X axis (0, 0): an offset y_m, e.g. twin wing motors, adds N = -y f_max);
# no lift rotors (with them it is a quadplane).
#   spin  REQUIRED +1 or -1 (eq 36's omega): the reactive torque on the airframe adds
#         spin * k * f_max on L, so +1 rolls the right wing down: the propeller turns
#         counter-clockwise seen from behind (clockwise seen from the front)
rotors:
  - {name: prop, role: forward, spin: 1}
# conditions: REQUIRED, at least one, all at speed_m_s > 0 (a fixed-wing has no hover: its
# surfaces carry nothing at 0); the FIRST is the one load_vehicle returns. Optional:
# air_density_kg_m3 (default data:environment:air_density) and axes.
conditions:
  - {name: cruise, speed_m_s: 17.0}
# cruise_axes: OPTIONAL authority axes at speed > 0, default [X, L, M, N]
cruise_axes: [X, L, M, N]
