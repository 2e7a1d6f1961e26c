# DJI M600-class hexacopter as a design (multirotor configuration): FAST-UAV 0.2's DJI
# M600 MDO values (its documented variables, problem_outputs_DJI_M600_mdo):
# MTOW 15.42 kg, 6 rotors on 0.489 m arms, 49.7 N takeoff (max) thrust per rotor, the
# propeller, motor and ESC masses and the arms' mass. Spin PNPNPN. Everything marked
# assumed is not from FAST-UAV.
configuration: multirotor
name: m600_hexacopter
description: DJI M600-class hexacopter (6 rotors, PNPNPN), hover.
source: FAST-UAV 0.2.0b0 DJI M600 MDO outputs; assumptions marked
inputs:
  data:weight:mtow: {value: 15.42, units: kg}
  data:geometry:arms:length: {value: 0.489, units: m}
  data:propulsion:multirotor:propeller:thrust:takeoff: {value: 49.7, units: N}
  # FAST-UAV's takeoff torque over takeoff thrust is 1.245 N*m / 49.7 N = 0.0251 m
  data:propulsion:multirotor:propeller:torque_to_thrust: {value: 0.025, units: m, assumed: true}
  # inertia estimated (ftsizing.model.inertia): rotor units as point masses, arms as rods,
  # the rest as a sphere
  data:weight:propulsion:multirotor:propeller:mass: {value: 0.080, units: kg}
  data:weight:propulsion:multirotor:motor:mass: {value: 0.285, units: kg}
  data:weight:propulsion:multirotor:esc:mass: {value: 0.033, units: kg}
  data:weight:airframe:arms:mass: {value: 0.156, units: kg}
  data:geometry:body:radius: {value: 0.15, units: m, assumed: true}
# arms at 30 + 60 k deg from the nose (the M600's front lies between two arms)
rotors:
  - {name: f1, azimuth_deg: 30, spin: 1}
  - {name: f2, azimuth_deg: 90, spin: -1}
  - {name: f3, azimuth_deg: 150, spin: 1}
  - {name: f4, azimuth_deg: 210, spin: -1}
  - {name: f5, azimuth_deg: 270, spin: 1}
  - {name: f6, azimuth_deg: 330, spin: -1}
conditions:
  - {name: hover, speed_m_s: 0.0}
