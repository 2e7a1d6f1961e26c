# The sizing paper's fixed-wing (E-flite Ultra Stick 25e) as a design (fixed_wing
# configuration): models/hybrid_fw_vtol_design.yaml without its VTOL rotors. Pollet et al.
# 2023, Table 2 and §VII; the wing area and C_D0 of models/fixed_wing_ultrastick25e.yaml's
# u0; the Oswald factor and tail areas assumed as in scenarios/paper_case_study.yaml.
# Everything marked assumed is not in the paper.
configuration: fixed_wing
name: fixed_wing_design
description: >-
  Ultra Stick 25e fixed-wing (two ailerons, two elevators, rudder, nose propeller), estimated
  from its geometry; cruise at 19 m/s.
source: Pollet et al. 2023, Table 2 and §VII; assumptions marked
inputs:
  data:weight:mtow: {value: 1.959, units: kg}
  data:environment:gravity: {value: 9.80, units: m/s**2}
  data:environment:air_density: {value: 1.225, units: kg/m**3}
  data:weight:inertia:Ixx: {value: 0.089, units: kg*m**2}
  data:weight:inertia:Iyy: {value: 0.144, units: kg*m**2}
  data:weight:inertia:Izz: {value: 0.162, units: kg*m**2}
  data:geometry:wing:surface: {value: 0.31, units: m**2}
  data:geometry:wing:span: {value: 1.27, units: m}
  data:geometry:wing:MAC:length: {value: 0.25, units: m}
  data:geometry:wing:lambda: {value: 1.0, note: rectangular wing (1.27 m x 0.25 m)}
  data:aerodynamics:CD0: {value: 0.03}
  data:aerodynamics:CDi:e: {value: 0.8, assumed: true}
  data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true, note: Nelson's typical 0.8-1.2}
  data:geometry:tail:horizontal:surface: {value: 0.07, units: m**2, assumed: true}
  data:geometry:tail:horizontal:span: {value: 0.50, units: m, assumed: true}
  data:geometry:tail:horizontal:arm: {value: 0.75, units: m, assumed: true}
  data:geometry:tail:vertical:surface: {value: 0.03, units: m**2, assumed: true}
  data:geometry:tail:vertical:span: {value: 0.20, units: m, assumed: true}
  data:geometry:tail:vertical:arm: {value: 0.75, units: m, assumed: true}
  data:geometry:wing:aileron:chord_ratio: {value: 0.25, assumed: true}
  data:geometry:wing:aileron:span_ratio:inner: {value: 0.30, assumed: true}
  data:geometry:wing:aileron:span_ratio:outer: {value: 0.95, assumed: true}
  data:geometry:tail:horizontal:elevator:chord_ratio: {value: 0.40, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:horizontal:elevator:span_ratio:outer: {value: 1.0, assumed: true}
  data:geometry:tail:vertical:rudder:chord_ratio: {value: 0.50, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:vertical:rudder:span_ratio:outer: {value: 1.0, assumed: true}
  # T/W 0.35: 0.35 * 1.959 kg * 9.80 = 6.72 N
  data:propulsion:fixedwing:propeller:thrust:max: {value: 6.72, units: N}
  # C_Q D / C_T of a 10 in propeller (C_T 0.11, C_P 0.045: C_Q = C_P / 2 pi; D = 0.254 m)
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.0165, units: m, assumed: true}
# rho1/eta1 on the right (eq 83: rho1 rolls left for delta > 0 and its drag yaws right).
surfaces:
  - {name: rho1, label: "ρ1", type: aileron, side: right, limits_deg: [-25, 25]}
  - {name: rho2, label: "ρ2", type: aileron, side: left, limits_deg: [-25, 25]}
  - {name: eta1, label: "η1", type: elevator, side: right, limits_deg: [-25, 25]}
  - {name: eta2, label: "η2", type: elevator, side: left, limits_deg: [-25, 25]}
  - {name: zeta, label: "ζ", type: rudder, limits_deg: [-25, 25]}
rotors:
  - {name: tau_p, label: "τp", role: forward, spin: 1}
conditions:
  - {name: cruise, speed_m_s: 19.0}
