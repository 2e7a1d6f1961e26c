# FAST-UAV's hybrid VTOL as a design (quadplane configuration): the "hybrid MDO" column of
# FAST-UAV 0.2.0b0's documented variables (the hybrid MDO run) and its inputs file
# problem_inputs_hybrid.xml (taper ratios, cruise 16 m/s at 150 m). Everything marked
# assumed is not in FAST-UAV (control surfaces, spins, the forward propeller's torque).
configuration: quadplane
name: fastuav_hybrid
description: >-
  FAST-UAV hybrid VTOL (15 kg, 1.2 m2 wing, 4 lift rotors, pusher), cruise at 16 m/s
  (first condition) and hover.
source: FAST-UAV 0.2.0b0 hybrid MDO values; assumptions marked
inputs:
  data:weight:mtow: {value: 15.0, units: kg}
  # ISA at the 150 m cruise altitude of FAST-UAV's sizing mission
  data:environment:air_density: {value: 1.207, units: kg/m**3}
  data:geometry:wing:surface: {value: 1.201, units: m**2}
  data:geometry:wing:span: {value: 4.259, units: m}
  data:geometry:wing:MAC:length: {value: 0.282, units: m}
  data:geometry:wing:lambda: {value: 0.7}
  data:aerodynamics:CD0: {value: 0.034}
  data:aerodynamics:CDi:e: {value: 0.633}
  data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true}
  data:geometry:tail:horizontal:surface: {value: 0.264, units: m**2}
  data:geometry:tail:horizontal:arm: {value: 0.707, units: m}
  # spans from FAST-UAV's default tail aspect ratios (4 and 1.5): sqrt(AR * S)
  data:geometry:tail:horizontal:span: {value: 1.028, units: m}
  data:geometry:tail:horizontal:lambda: {value: 0.9}
  data:geometry:tail:vertical:surface: {value: 0.253, units: m**2}
  data:geometry:tail:vertical:arm: {value: 0.707, units: m}
  data:geometry:tail:vertical:span: {value: 0.616, units: m}
  data:geometry:tail:vertical:lambda: {value: 0.9}
  data:geometry:wing:aileron:chord_ratio: {value: 0.25, assumed: true}
  data:geometry:wing:aileron:span_ratio:inner: {value: 0.5, assumed: true}
  data:geometry:wing:aileron:span_ratio:outer: {value: 0.95, assumed: true}
  data:geometry:tail:horizontal:elevator:chord_ratio: {value: 0.3, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:outer: {value: 1.0, assumed: true}
  data:geometry:tail:vertical:rudder:chord_ratio: {value: 0.35, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:outer: {value: 1.0, assumed: true}
  data:propulsion:multirotor:propeller:thrust:takeoff: {value: 47.8, units: N}
  data:propulsion:multirotor:propeller:torque:takeoff: {value: 1.176, units: N*m}
  # FAST-UAV's climb thrust (the forward propeller's sizing point) taken as its max
  data:propulsion:fixedwing:propeller:thrust:max: {value: 41.4, units: N}
  # C_Q D / C_T of a 0.66 m propeller with C_T 0.11, C_P 0.045 (C_Q = C_P / 2 pi)
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.043, units: m, assumed: true}
  # inertia estimated (ftsizing.model.inertia): Raymer's radii of gyration + rotor units
  data:geometry:fuselage:length: {value: 1.4, units: m, assumed: true}
  data:weight:propulsion:multirotor:propeller:mass: {value: 0.076, units: kg}
  data:weight:propulsion:multirotor:motor:mass: {value: 0.272, units: kg}
  data:weight:propulsion:multirotor:esc:mass: {value: 0.032, units: kg}
surfaces:
  - {name: ail_r, type: aileron, side: right}
  - {name: ail_l, type: aileron, side: left}
  - {name: elev_r, type: elevator, side: right}
  - {name: elev_l, type: elevator, side: left}
  - {name: rudder, type: rudder}
# lift rotors: FAST-UAV's propeller y 0.670 m, x front 0.177 m / rear 1.138 m from the
# nose, CoG at 0.665 m: body x = 0.488 m / -0.473 m. Spins assumed (diagonal pairs).
rotors:
  - {name: pusher, role: forward, spin: 1}
  - {name: lift_fr, role: vtol, x_m: 0.488, y_m: 0.670, spin: -1}
  - {name: lift_rr, role: vtol, x_m: -0.473, y_m: 0.670, spin: 1}
  - {name: lift_rl, role: vtol, x_m: -0.473, y_m: -0.670, spin: -1}
  - {name: lift_fl, role: vtol, x_m: 0.488, y_m: -0.670, spin: 1}
conditions:
  - {name: cruise, speed_m_s: 16.0}
  - {name: hover, speed_m_s: 0.0}
