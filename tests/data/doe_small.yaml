# A small study for the DOE tests: three failure cases of the hybrid, a 2 x 2 factorial.
name: doe_small
description: Hybrid FW-VTOL, double aileron and elevator locks and an aileron-rotor case, 2x2 DOE.
vehicle: hybrid_fw_vtol
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - "rho1:lock@limits, rho2:lock@limits"
  - "eta1:lock@-25deg, eta2:lock@-25deg"
  - "rho1:lock@-25deg, tau2:loss"
sizing:
  cases: [1.0]
mdao:
  effector_groups:
    aileron: [rho1, rho2]
    elevator: [eta1, eta2]
    rudder: [zeta]
    forward_rotor: [tau_p]
    vtol_rotor: [tau1, tau2, tau3, tau4]
  design:
    wing: {area_m2: 0.31, oswald: 0.8}
    tails: {horizontal_tail_area_m2: 0.07, vertical_tail_area_m2: 0.03}
    area_ratio: {aileron: 0.06, elevator: 0.2, rudder: 0.35}
  mass_model:
    rotor: {max_thrust_N: 6.0, propeller_kg: 0.008, motor_kg: 0.040, esc_kg: 0.012}
    surface: {areal_density_kg_m2: 1.5, servo_kg: 0.009, servo_area_m2: 0.02}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:vtol:rotor:y_arm", lower: 0.3, upper: 0.45, units: m}
    - {name: "data:propulsion:vtol:thrust_to_weight", lower: 1.15, upper: 1.35}
