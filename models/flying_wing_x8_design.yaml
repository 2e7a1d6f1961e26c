# A Skywalker-X8-class flying wing as a design (fixed_wing configuration without tails): a
# swept, tapered wing with two elevons, one pusher, no fin. The span is the X8 kit's
# (2.12 m); the area, mass and every other number are ASSUMED for an aircraft of that class
# (marked assumed), not measured on an X8. No tail: pitch comes from the elevons' lift behind
# the CG (the sweep puts their strips aft of the wing's aerodynamic centre), roll from their
# lift at their spanwise station. Yaw: no rudder; only the differential drag of the elevons
# (the even part of eq 33) yaws it directly, and the winglets' weathercock stability
# (C_n_beta, in the state matrix) turns a bank into a yaw: the authority axes are X L M
# (docs/layouts.md).
configuration: fixed_wing
name: flying_wing_x8_design
description: >-
  Skywalker-X8-class flying wing (2.12 m span, two elevons, one pusher, no tail), estimated
  from its geometry; cruise at 18 m/s. Geometry and mass assumed for the class.
source: span of the Skywalker X8 kit; everything marked assumed is an assumption
inputs:
  data:weight:mtow: {value: 3.4, units: kg, assumed: true}
  data:weight:inertia:Ixx: {value: 0.33, units: kg*m**2, assumed: true}
  data:weight:inertia:Iyy: {value: 0.15, units: kg*m**2, assumed: true}
  data:weight:inertia:Izz: {value: 0.45, units: kg*m**2, assumed: true}
  data:geometry:wing:surface: {value: 0.80, units: m**2, assumed: true}
  data:geometry:wing:span: {value: 2.12, units: m}
  # trapezoidal panels of taper 0.45: root chord 2 S / (b (1 + taper)) = 0.520 m, MAC
  # (2/3) c_r (1 + l + l**2) / (1 + l) = 0.396 m
  data:geometry:wing:lambda: {value: 0.45, assumed: true}
  data:geometry:wing:MAC:length: {value: 0.396, units: m, assumed: true}
  # quarter-chord sweep 25 deg: the tip's quarter chord 1.06 m * tan 25 deg = 0.494 m aft
  data:geometry:wing:tip:quarter_chord:x:local: {value: 0.494, units: m, assumed: true}
  # static margin 8 % of the MAC: the wing's aerodynamic centre 0.032 m behind the CG
  data:geometry:wing:arm: {value: 0.032, units: m, assumed: true}
  data:aerodynamics:CD0: {value: 0.020, assumed: true}
  data:aerodynamics:CDi:e: {value: 0.85, assumed: true}
  # static stability, in the state matrix (not effectors): C_m_alpha = -C_L_alpha x the
  # static margin = -4.34 x 0.08 (the elevons lift in one ratio of Z to M: without it the
  # rank test cannot tell the pitch attitude from the heave); the winglets' weathercock
  # stability C_n_beta (no yaw control: a bank makes the sideslip the aircraft yaws into)
  data:aerodynamics:aircraft:cruise:CmAlpha: {value: -0.35, assumed: true}
  data:aerodynamics:aircraft:cruise:CnBeta: {value: 0.03, assumed: true}
  data:geometry:wing:elevon:chord_ratio: {value: 0.22, assumed: true}
  data:geometry:wing:elevon:span_ratio:inner: {value: 0.30, assumed: true}
  data:geometry:wing:elevon:span_ratio:outer: {value: 0.95, assumed: true}
  # T/W 0.54: 18 N for 3.4 kg; k = C_Q D / C_T of an 11 in pusher (assumed)
  data:propulsion:fixedwing:propeller:thrust:max: {value: 18.0, units: N, assumed: true}
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.020, units: m, assumed: true}
surfaces:
  - {name: elevon_r, label: "δe,r", type: elevon, side: right, limits_deg: [-25, 25]}
  - {name: elevon_l, label: "δe,l", type: elevon, side: left, limits_deg: [-25, 25]}
rotors:
  - {name: pusher, role: forward, x_m: -0.45, y_m: 0.0, spin: 1}
conditions:
  - {name: cruise, speed_m_s: 18.0}
cruise_axes: [X, L, M]
