name: hybrid_hover_cruise
description: >-
  The sizing paper's hybrid FW-VTOL sized in hover and in cruise together: every VTOL-rotor
  loss and every single surface lock at full deflection, at both conditions; K_max over
  conditions x failure cases (the calibrated route: eq 83's derivatives at 19 m/s, the
  surfaces scaled by the condition's dynamic pressure, zero in hover).
vehicle: hybrid_fw_vtol
# rho_ref per condition: the nominal authority of all the effectors at that condition
# (the paper's reference without the VTOL rotors has no authority in hover).
reference: {vehicle: hybrid_fw_vtol}
requirement: {k_cap: 3, alpha_min: 0.25}
conditions:
  - {name: hover, speed_m_s: 0}        # axes Z L M N, u0 = the weight
  - {name: cruise, speed_m_s: 19}      # the vehicle's own: axes X L M N, u0 = the drag
failures:
  - {enumerate: {modes: [loss], orders: [1], kinds: [rotor], effectors: [tau1, tau2, tau3, tau4]}}
  - {enumerate: {modes: [lock], orders: [1]}}
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
mdao:
  effector_groups:
    aileron: [rho1, rho2]
    elevator: [eta1, eta2]
    rudder: [zeta]
    forward_rotor: [tau_p]
    vtol_rotor: [tau1, tau2, tau3, tau4]
  design:
    wing: {area_m2: 0.31, oswald: 0.8}          # as paper_case_study (assumptions there)
    tails: {horizontal_tail_area_m2: 0.07, vertical_tail_area_m2: 0.03}
    area_ratio: {aileron: 0.06, elevator: 0.2, rudder: 0.35}
  mass_model:
    rotor: {max_thrust_N: 6.0, propeller_kg: 0.008, motor_kg: 0.040, esc_kg: 0.012}
    surface: {areal_density_kg_m2: 1.5, servo_kg: 0.009, servo_area_m2: 0.02}
  solver: {maxiter: 20, atol: 1.0e-6, rtol: 1.0e-8}
# ftsizing doe hybrid_hover_cruise: MTOW, K_max and the unmet pairs over the VTOL rotors' T/W
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:propulsion:vtol:thrust_to_weight", lower: 1.2, upper: 1.5}
  responses: ["data:weight:mtow", "data:sizing:K_max", "data:sizing:unmet_cases"]
