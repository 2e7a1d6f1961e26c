name: m600_hexacopter_hover
description: >-
  DJI M600-class hexacopter (multirotor configuration, derivatives eq 34-36 from its rotor
  layout) in hover: every single-rotor loss, assessed and sized (PNPNPN: none is
  controllable, as Du et al. 2015 found for this spin pattern).
vehicle: m600_hexacopter
reference: {vehicle: m600_hexacopter}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - {enumerate: {modes: [loss], orders: [1]}}
sizing:
  cases:
    - {alpha: 0.5, label: 50% deterioration}
    - {alpha: 0.25, label: 75% deterioration}
mdao:
  case: 1
  effector_groups:
    multirotor_rotor: [f1, f2, f3, f4, f5, f6]
  # no design: MTOW, rotor thrust (T/W) and arm length are the model's inputs
  mass_model:
    # one FAST-UAV M600 propulsion unit (propeller, motor, ESC) at its takeoff thrust
    rotor: {max_thrust_N: 49.7, propeller_kg: 0.08, motor_kg: 0.285, esc_kg: 0.033}
  solver: {maxiter: 20, atol: 1.0e-6, rtol: 1.0e-8}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:arms:length", lower: 0.4, upper: 0.6, units: m}
  responses: ["data:weight:mtow", "data:sizing:K_max"]
