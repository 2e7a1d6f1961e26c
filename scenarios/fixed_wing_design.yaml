name: fixed_wing_design
description: >-
  The sizing paper's fixed-wing (Ultra Stick 25e) as a fixed_wing configuration, derivatives
  estimated from its geometry, in cruise at 19 m/s: single and double losses of
  effectiveness of the control surfaces (Table 3's cases), sized through the XDSM loop with
  the derivatives following the design.
vehicle: fixed_wing_design
reference: {vehicle: fixed_wing_design}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - {enumerate: {modes: [loss], orders: [1, 2], kinds: [surface]}}
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
    - {alpha: 0.5, label: 50% deterioration}
mdao:
  case: 1
  effector_groups:
    aileron: [rho1, rho2]
    elevator: [eta1, eta2]
    rudder: [zeta]
    forward_rotor: [tau_p]
  # no design: the wing, tails, surface fractions and T/W are the model's inputs
  mass_model:
    # as scenarios/paper_case_study.yaml (assumptions): a 600 gf propulsion unit, balsa-and-
    # film panels and 9 g servos
    rotor: {max_thrust_N: 6.0, propeller_kg: 0.008, motor_kg: 0.040, esc_kg: 0.012}
    surface: {areal_density_kg_m2: 1.5, servo_kg: 0.009, servo_area_m2: 0.02}
  solver: {maxiter: 30, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:tail:horizontal:surface", lower: 0.05, upper: 0.09, units: "m**2"}
    - {name: "data:geometry:tail:vertical:arm", lower: 0.6, upper: 0.9, units: m}
  responses: ["data:weight:mtow", "data:sizing:K_max"]
