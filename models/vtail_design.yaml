# An example V-tail design (fixed_wing configuration): a 2.5 kg motor-glider-like trainer with
# two ailerons, two ruddervators on a V-tail of 40 deg dihedral, no fin and a nose propeller.
# The numbers are illustrative (all assumed). The V-tail is the horizontal tail with a
# dihedral (lifting_surfaces): its span is measured along its panels, and each ruddervator's
# lift, normal to its panel, splits into Z = -L cos(dihedral) and Y = -/+ L sin(dihedral):
# deflected together they pitch, against each other they yaw (docs/layouts.md).
#   ftsizing check models/vtail_design.yaml
configuration: fixed_wing
name: vtail_design
description: >-
  V-tail trainer (two ailerons, two ruddervators on a 40 deg V-tail, nose propeller),
  estimated from its geometry; cruise at 16 m/s. Illustrative numbers.
source: illustrative numbers, all assumed
inputs:
  data:weight:mtow: {value: 2.5, units: kg, assumed: true}
  data:geometry:wing:surface: {value: 0.36, units: m**2, assumed: true}
  data:geometry:wing:span: {value: 1.80, units: m, assumed: true}
  data:geometry:wing:MAC:length: {value: 0.20, units: m, assumed: true}
  data:aerodynamics:CD0: {value: 0.028, assumed: true}
  data:aerodynamics:CDi:e: {value: 0.80, assumed: true}
  # V-tail: the area of both panels (about the horizontal and vertical tails' together), the
  # span along the panels, the arm to its aerodynamic centre
  data:geometry:tail:horizontal:surface: {value: 0.075, units: m**2, assumed: true}
  data:geometry:tail:horizontal:span: {value: 0.56, units: m, assumed: true}
  data:geometry:tail:horizontal:arm: {value: 0.85, units: m, assumed: true}
  data:geometry:wing:aileron:chord_ratio: {value: 0.25, assumed: true}
  data:geometry:wing:aileron:span_ratio:inner: {value: 0.45, assumed: true}
  data:geometry:wing:aileron:span_ratio:outer: {value: 0.95, assumed: true}
  data:geometry:tail:horizontal:ruddervator:chord_ratio: {value: 0.35, assumed: true}
  data:geometry:tail:horizontal:ruddervator:span_ratio:inner: {value: 0.0, assumed: true}
  data:geometry:tail:horizontal:ruddervator:span_ratio:outer: {value: 1.0, assumed: true}
  data:propulsion:fixedwing:propeller:thrust:max: {value: 8.6, units: N, assumed: true}
  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.0165, units: m, assumed: true}
  # the inertia is estimated (Raymer's radii of gyration) from the span and this length
  data:geometry:fuselage:length: {value: 1.10, units: m, assumed: true}
lifting_surfaces:
  horizontal_tail: {dihedral_deg: 40}
surfaces:
  - {name: ail_r, label: "δa,r", type: aileron, side: right}
  - {name: ail_l, label: "δa,l", type: aileron, side: left}
  - {name: rv_r, label: "δrv,r", type: ruddervator, side: right, limits_deg: [-20, 20]}
  - {name: rv_l, label: "δrv,l", type: ruddervator, side: left, limits_deg: [-20, 20]}
rotors:
  - {name: prop, role: forward, spin: 1}
conditions:
  - {name: cruise, speed_m_s: 16.0}
cruise_axes: [X, L, M, N]
