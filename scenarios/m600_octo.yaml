# M600 multirotor study (written by tools/make_m600.py): every single-rotor
# loss in hover, through the loop (docs/m600_study.md compares the layouts).
name: m600_octo
description: >-
  M600-class octocopter (PNPNPNPN) in hover:
  every single-rotor loss, sized so that half the nominal authority remains (alpha 0.5).
vehicle: m600_octo
# rho_ref: the nominal authority of all rotors in hover
reference: {vehicle: m600_octo}
requirement: {k_cap: 3, alpha_min: 0.25}
conditions:
  - {name: hover, speed_m_s: 0}
failures:
  - {enumerate: {modes: [loss], orders: [1]}}
sizing:
  cases:
    - {alpha: 0.5, label: 50% deterioration}
mdao:
  effector_groups:
    multirotor_rotor: [f1, f2, f3, f4, f5, f6, f7, f8]
  design:
    thrust_to_weight: {multirotor_rotor: 1.9713}   # 8 x 37.27 N over 15.42 kg
  mass_model:
    # one FAST-UAV M600 propulsion unit (propeller, motor, ESC) at its takeoff thrust
    rotor: {max_thrust_N: 49.7, propeller_kg: 0.08, motor_kg: 0.285, esc_kg: 0.033}
  solver: {maxiter: 20, atol: 1.0e-6, rtol: 1.0e-8}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:arms:length", lower: 0.498, upper: 0.609, units: m}
  responses: ["data:weight:mtow", "data:sizing:K_max", "data:sizing:unmet_cases"]
