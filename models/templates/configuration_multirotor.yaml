# TEMPLATE: a multirotor as a DESIGN (configuration family `multirotor`): you give the
# geometry, the masses and the rotors' thrust; ftsizing estimates the derivatives
# (eq 34-36 of the sizing paper), u0 (the weight) and, unless you give it, the inertia.
# Here: a 3.5 kg hexacopter, 6 rotors on 0.35 m arms, spins PPNNPN (Du et al. 2015's
# layout that keeps some single-rotor losses controllable). Hover only.
# Copy it, rename (`name:`), replace the numbers. Reference: docs/formats.md
# ("Configuration model", "Configuration inputs") and docs/estimation.md (the method).
#   ftsizing check models/templates/configuration_multirotor.yaml      (the model alone)
#   ftsizing check models/templates/scenario_configuration_multirotor.yaml
# The numbers are illustrative. `assumed: true` marks the ones a design source (FAST-UAV,
# a datasheet) usually does not give: keep the mark on every value you guess; results list
# them (vehicle.design.assumed, with the defaults you left out).
#
# Conventions: body axes X forward, Y right, Z down; L, M, N the roll, pitch and yaw
# moments about them. Lift rotors thrust along -Z, so each rotor's estimated derivatives
# per unit thrust setting (0..1) are Z = -f_max, L = -y f_max, M = +x f_max,
# N = spin k f_max (k = torque / thrust). Angles in files are degrees.
configuration: multirotor         # REQUIRED: multirotor | quadplane | fixed_wing
name: my_hexacopter               # REQUIRED: scenarios and results know the vehicle by this
description: Hexacopter, 6 rotors PPNNPN, hover (configuration template).   # optional
source: template numbers, replace with yours                               # optional
# inputs: FAST-OAD `data:` variables, each {value: V, units: U, assumed: bool, note: text}.
# Every value is converted to SI on load; a unit of the wrong kind (kg for a length) is an
# error naming the field. Accepted units per input: docs/formats.md#configuration-inputs.
inputs:
  # ---- REQUIRED for every family
  data:weight:mtow: {value: 3.5, units: kg}                     # take-off mass (kg or g)
  # ---- REQUIRED with lift rotors: max thrust of ONE rotor (all lift rotors share it), N
  data:propulsion:multirotor:propeller:thrust:takeoff: {value: 15.0, units: N}
  # ---- REQUIRED with lift rotors, exactly ONE of these two (the reactive torque, eq 36):
  #   torque_to_thrust k = C_Q D / C_T, m (a length: N*m per N), or the takeoff torque of
  #   one rotor, N*m (then k = torque / thrust). Here k of a 13 in propeller with
  #   C_T 0.11, C_P 0.045 (C_Q = C_P / 2 pi): 0.022 m.
  data:propulsion:multirotor:propeller:torque_to_thrust: {value: 0.022, units: m, assumed: true}
  # data:propulsion:multirotor:propeller:torque:takeoff: {value: 0.33, units: N*m}
  # ---- REQUIRED when a rotor is placed by azimuth_deg without its own arm_m: the
  #   distance of the rotors from the CG, m
  data:geometry:arms:length: {value: 0.35, units: m}
  # ---- OPTIONAL: environment (defaults 9.80665 m/s**2 and 1.225 kg/m**3, reported as
  #   assumed when left out; the density does nothing in hover)
  # data:environment:gravity: {value: 9.80665, units: m/s**2}
  # data:environment:air_density: {value: 1.225, units: kg/m**3}
  # ---- OPTIONAL: inertia about the CG, body axes, kg*m**2. Give Ixx, Iyy and Izz (all
  #   three; Ixz optional, default 0, the product -Ixz in the tensor) or none: then it is
  #   ESTIMATED (ftsizing.model.inertia) from the five inputs below: each rotor unit
  #   (propeller + motor + ESC) a point mass at its (x, y), each arm a rod from the centre
  #   (m l**2 / 3), the rest of the MTOW a solid sphere of data:geometry:body:radius
  #   (2/5 m r**2). For this file: about Ixx = Iyy = 0.06, Izz = 0.11 kg*m**2.
  # data:weight:inertia:Ixx: {value: 0.06, units: kg*m**2}
  # data:weight:inertia:Iyy: {value: 0.06, units: kg*m**2}
  # data:weight:inertia:Izz: {value: 0.11, units: kg*m**2}
  # ---- REQUIRED only to estimate the inertia (the masses are of ONE unit, the arms' of all)
  data:weight:propulsion:multirotor:propeller:mass: {value: 0.025, units: kg}
  data:weight:propulsion:multirotor:motor:mass: {value: 0.090, units: kg}
  data:weight:propulsion:multirotor:esc:mass: {value: 0.020, units: kg}
  data:weight:airframe:arms:mass: {value: 0.180, units: kg}
  data:geometry:body:radius: {value: 0.10, units: m, assumed: true}   # the central body as a sphere
# rotors: REQUIRED, at least 4 lift rotors (hover controls Z L M N). All are role vtol
# (a multirotor has no forward propeller). Each has:
#   name          REQUIRED identifier used in failure strings (f1:loss) and mdao.effector_groups
#   label         optional pretty name for tables and figures (default: name)
#   role          vtol (default): thrust along -Z
#   position      EITHER x_m/y_m (body axes, m: x forward, y right; a missing one is 0)
#                 OR azimuth_deg from the nose towards the right (x = arm cos, y = arm sin)
#                 with optional arm_m (> 0; default data:geometry:arms:length)
#   spin          REQUIRED +1 or -1 (eq 36's omega): the reactive torque on the airframe
#                 adds spin * k * f_max on N, so +1 yaws the nose right: the rotor turns
#                 counter-clockwise seen from above (clockwise seen from below)
# The input of every rotor is a thrust setting 0..1 (0 to f_max); failures are written
# f1:loss, f1:loss=0.5 (half its effectiveness) or f1:lock@0.3 (stuck at 30 %).
rotors:
  - {name: f1, azimuth_deg: 0, spin: 1}      # front
  - {name: f2, azimuth_deg: 60, spin: 1}     # front right
  - {name: f3, azimuth_deg: 120, spin: -1}   # rear right
  - {name: f4, azimuth_deg: 180, spin: -1}   # rear
  - {name: f5, azimuth_deg: 240, spin: 1}    # rear left
  - {name: f6, azimuth_deg: 300, spin: -1}   # front left
# the same rotor by position: {name: f2, x_m: 0.175, y_m: 0.303, spin: 1}
# surfaces: none (a multirotor carries no control surface; a winged design is a quadplane).
# conditions: REQUIRED, at least one; the FIRST is the one load_vehicle returns. A multirotor
# is estimated in hover only (speed_m_s: 0): u0 = the weight along the rotors' thrust, axes
# Z L M N. Optional per condition: air_density_kg_m3 (> 0), axes (default Z L M N).
conditions:
  - {name: hover, speed_m_s: 0.0}
# cruise_axes: unused by a multirotor (it never flies at speed > 0 here).
