# TEMPLATE: a quadplane as a DESIGN (configuration family `quadplane`): a wing, horizontal
# and vertical tails with their control surfaces, four (or more) lift rotors and a forward
# propeller. ftsizing estimates every derivative from the geometry (docs/estimation.md:
# strip theory for the surfaces, eq 34-36 for the rotors), u0 (the cruise drag of the
# parabolic polar, or the weight in hover) and, unless you give it, the inertia.
# Here: a 6 kg quadplane, 2.4 m span, cruise at 18 m/s (first condition) and hover.
# Copy it, rename (`name:`), replace the numbers. Reference: docs/formats.md
# ("Configuration model", "Configuration inputs").
#   ftsizing check models/templates/configuration_quadplane.yaml       (the model alone)
#   ftsizing check models/templates/scenario_configuration_quadplane.yaml
# The numbers are illustrative. `assumed: true` marks the ones a design source (FAST-UAV,
# a datasheet) usually does not give: keep the mark on every value you guess; results list
# them (vehicle.design.assumed, with the defaults you left out).
#
# Conventions: body axes X forward, Y right, Z down; L, M, N the roll, pitch and yaw
# moments. Lift rotors thrust along -Z (Z = -f_max, L = -y f_max, M = +x f_max,
# N = spin k f_max per unit setting); the pusher along +X (X = f_max, L = spin k f_max).
# Surfaces (input in deg in files, rad inside): ailerons and elevators lift along -Z for a
# positive (trailing edge down) deflection, the rudder pushes +Y (trailing edge left);
# their drag is even in the deflection (eq 33: d |delta| on X and on one moment).
configuration: quadplane          # REQUIRED: multirotor | quadplane | fixed_wing
name: my_quadplane                # REQUIRED: scenarios and results know the vehicle by this
description: Quadplane, 4 lift rotors and a pusher, cruise 18 m/s and hover (template).
source: template numbers, replace with yours
# inputs: FAST-OAD `data:` variables, each {value: V, units: U, assumed: bool, note: text};
# converted to SI on load. Dimensionless inputs take no units (or "-").
inputs:
  # ---- REQUIRED: mass
  data:weight:mtow: {value: 6.0, units: kg}
  # ---- OPTIONAL: environment (defaults 9.80665 m/s**2 and 1.225 kg/m**3, reported as
  #   assumed when left out); a condition's air_density_kg_m3 overrides the density
  data:environment:air_density: {value: 1.225, units: kg/m**3}
  # data:environment:gravity: {value: 9.80665, units: m/s**2}
  # ---- REQUIRED: wing and drag polar (u0 in cruise: D = q S CD0 + (m g)**2 / (q pi e b**2))
  data:geometry:wing:surface: {value: 0.60, units: m**2}        # reference area S
  data:geometry:wing:span: {value: 2.40, units: m}              # span b
  data:geometry:wing:MAC:length: {value: 0.25, units: m}        # mean aerodynamic chord
  data:geometry:wing:lambda: {value: 0.8}                       # OPTIONAL taper, default 1
  data:aerodynamics:CD0: {value: 0.035, assumed: true}          # parasitic drag coefficient
  data:aerodynamics:CDi:e: {value: 0.75, assumed: true}         # Oswald factor e
  # OPTIONAL tail dynamic-pressure ratio eta, default 0.9 (Nelson)
  data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true}
  # ---- REQUIRED: tails. arm: CG to the tail's aerodynamic centre (the tail is behind the
  #   CG, at x = -arm); the fin's span is its height (its root on the CG's plane, above it)
  data:geometry:tail:horizontal:surface: {value: 0.12, units: m**2}
  data:geometry:tail:horizontal:span: {value: 0.70, units: m}
  data:geometry:tail:horizontal:arm: {value: 0.90, units: m}
  data:geometry:tail:horizontal:lambda: {value: 1.0}            # OPTIONAL, default 1
  data:geometry:tail:vertical:surface: {value: 0.07, units: m**2}
  data:geometry:tail:vertical:span: {value: 0.35, units: m}
  data:geometry:tail:vertical:arm: {value: 0.90, units: m}
  # data:geometry:tail:vertical:lambda: {value: 1.0}            # OPTIONAL, default 1
  # ---- REQUIRED for each surface type present: chord ratio (surface chord / local chord,
  #   0 < c_f/c <= 1) and span fractions of its panel (0 <= inner < outer <= 1; a wing panel
  #   is the half-span, an elevator's the half-tail, the rudder's the fin height)
  data:geometry:wing:aileron:chord_ratio: {value: 0.25, assumed: true}
  data:geometry:wing:aileron:span_ratio:inner: {value: 0.50, assumed: true}
  data:geometry:wing:aileron:span_ratio:outer: {value: 0.95, assumed: true}
  data:geometry:tail:horizontal:elevator:chord_ratio: {value: 0.30, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:outer: {value: 1.0, assumed: true}
  data:geometry:tail:vertical:rudder:chord_ratio: {value: 0.35, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:outer: {value: 1.0, assumed: true}
  # ---- REQUIRED: lift rotors, max thrust of ONE rotor (N) and exactly ONE of
  #   torque_to_thrust k = C_Q D / C_T (m) or the takeoff torque of one rotor (N*m)
  data:propulsion:multirotor:propeller:thrust:takeoff: {value: 25.0, units: N}
  data:propulsion:multirotor:propeller:torque_to_thrust: {value: 0.020, units: m, assumed: true}
  # data:propulsion:multirotor:propeller:torque:takeoff: {value: 0.5, units: N*m}
  # ---- REQUIRED: forward propeller, max thrust (N) and its k = C_Q D / C_T (m)
  data:propulsion:fixedwing:propeller:thrust:max: {value: 20.0, units: N}
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.020, units: m, assumed: true}
  # ---- OPTIONAL: inertia about the CG, body axes, kg*m**2: Ixx, Iyy, Izz (all three; Ixz
  #   optional, default 0) or none. Left out, it is ESTIMATED (ftsizing.model.inertia) by
  #   Raymer's radii of gyration of a high-wing light monoplane (0.242, 0.397, 0.393) with the
  #   span and the fuselage length below, plus each lift-rotor unit (propeller + motor + ESC)
  #   as a point mass at its (x, y). For this file: about Ixx 0.62, Iyy 0.44, Izz 0.98.
  # data:weight:inertia:Ixx: {value: 0.62, units: kg*m**2}
  # data:weight:inertia:Iyy: {value: 0.44, units: kg*m**2}
  # data:weight:inertia:Izz: {value: 0.98, units: kg*m**2}
  # data:weight:inertia:Ixz: {value: 0.0, units: kg*m**2}
  # ---- REQUIRED only to estimate the inertia (masses of ONE lift unit)
  data:geometry:fuselage:length: {value: 1.20, units: m, assumed: true}
  data:weight:propulsion:multirotor:propeller:mass: {value: 0.030, units: kg}
  data:weight:propulsion:multirotor:motor:mass: {value: 0.120, units: kg}
  data:weight:propulsion:multirotor:esc:mass: {value: 0.025, units: kg}
# surfaces: OPTIONAL (only with a condition at speed > 0). Each has:
#   name        REQUIRED identifier (failure strings: ail_r:lock@+25deg, ail_r:loss)
#   label       optional pretty name
#   type        REQUIRED aileron | elevator | rudder (which inputs above size it)
#   side        aileron: REQUIRED right | left; elevator: right | left (a half-tail) or both
#               (the whole tail, default); rudder: leave out (on the plane of symmetry)
#   limits_deg  [lower, upper], lower < 0 < upper, default [-25, 25]
#   partner     default: the other side's surface of the same type (ail_r <-> ail_l); a
#               partner is not resized when its pair fails
# Two elevator halves of one effector group must have equal areas (the loop sizes one ratio).
surfaces:
  - {name: ail_r, type: aileron, side: right}
  - {name: ail_l, type: aileron, side: left}
  - {name: elev_r, type: elevator, side: right}
  - {name: elev_l, type: elevator, side: left}
  - {name: rudder, type: rudder, limits_deg: [-30, 30]}
# rotors: REQUIRED, at least one forward propeller (role forward; position optional,
# default on the X axis (0, 0): an offset y_m adds N = -y f_max) and lift rotors (role
# vtol, at least 4 when a condition is a hover).
#   position  x_m/y_m (body axes, m) or azimuth_deg (from the nose towards the right) with
#             arm_m (default data:geometry:arms:length)
#   spin      REQUIRED +1 or -1 (eq 36's omega): the reactive torque on the airframe adds
#             spin * k * f_max on N (lift rotor: +1 yaws the nose right, the rotor turning
#             counter-clockwise seen from above) or on L (pusher: +1 rolls the right wing
#             down, the propeller turning counter-clockwise seen from behind)
# Rotor inputs are thrust settings 0..1; failures tau:loss, tau:loss=0.5, tau:lock@0.3.
rotors:
  - {name: pusher, role: forward, spin: 1}
  - {name: lift_fr, role: vtol, x_m: 0.45, y_m: 0.50, spin: -1}    # front right
  - {name: lift_rr, role: vtol, x_m: -0.45, y_m: 0.50, spin: 1}    # rear right
  - {name: lift_rl, role: vtol, x_m: -0.45, y_m: -0.50, spin: -1}  # rear left
  - {name: lift_fl, role: vtol, x_m: 0.45, y_m: -0.50, spin: 1}    # front left
# conditions: REQUIRED, at least one; the FIRST is the one load_vehicle returns (and the
# default of a scenario without conditions:). speed_m_s >= 0 (0: hover, where surfaces
# carry nothing, u0 is the weight and the axes Z L M N); optional air_density_kg_m3 and axes.
conditions:
  - {name: cruise, speed_m_s: 18.0}
  - {name: hover, speed_m_s: 0.0}
# cruise_axes: OPTIONAL authority axes at speed > 0, default [X, L, M, N]
cruise_axes: [X, L, M, N]
