name: paper_case_study
description: >-
  Sizing paper case study (Section VII): the hybrid FW-VTOL under single and double
  lock-in-place failures and aileron-lock plus VTOL-rotor-loss, sized for fully preserved
  control authority (Table 5, case 1) through the XDSM loop of Fig. 2 to convergence.
vehicle: hybrid_fw_vtol
# rho_ref: nominal XACAI of the hybrid's effectors without its VTOL rotors (Section VII.C).
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  # every single and double lock of the control surfaces at full deflection (both signs)
  - {enumerate: {modes: [lock], orders: [1, 2]}}
  # an aileron locked at full deflection together with the loss of a VTOL rotor
  - {case: "rho1:lock@limits, tau1:loss", label: "ρ1 & τ"}
  - {case: "rho1:lock@limits, tau2:loss", label: "ρ1 & τ"}
  - {case: "rho1:lock@limits, tau3:loss", label: "ρ1 & τ"}
  - {case: "rho1:lock@limits, tau4:loss", label: "ρ1 & τ"}
  - {case: "rho2:lock@limits, tau1:loss", label: "ρ2 & τ"}
  - {case: "rho2:lock@limits, tau2:loss", label: "ρ2 & τ"}
  - {case: "rho2:lock@limits, tau3:loss", label: "ρ2 & τ"}
  - {case: "rho2:lock@limits, tau4:loss", label: "ρ2 & τ"}
# Table 5: required control authority after failure, alpha * rho_ref (eq 51).
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
    - {alpha: 0.75, label: 25% deterioration}
    - {alpha: 0.5, label: 50% deterioration}
    - {alpha: 0.25, label: 75% deterioration}
mdao:
  case: 1               # the loop sizes for Table 5, case 1 (authority fully preserved)
  effector_groups:
    aileron: [rho1, rho2]
    elevator: [eta1, eta2]
    rudder: [zeta]
    forward_rotor: [tau_p]
    vtol_rotor: [tau1, tau2, tau3, tau4]
  design:
    # Table 2: mass 1.959 kg, T/W 0.35 (forward) and 1.25 (VTOL) and span 1.27 m come
    # from the vehicle file, and so do the VTOL rotor arms (x: 2 MAC = 0.5 m, y: 0.318 m);
    # the wing area is the one of its u0.
    wing: {area_m2: 0.31, oswald: 0.8}          # Oswald factor: assumption
    # Assumptions (not published): tail areas of a 1.27 m trainer and each control
    # surface's share of its lifting surface. They set masses, not effectiveness
    # (the aerodynamic coefficients are calibrated so that eq 83 is reproduced).
    tails: {horizontal_tail_area_m2: 0.07, vertical_tail_area_m2: 0.03}
    area_ratio: {aileron: 0.06, elevator: 0.2, rudder: 0.35}
  mass_model:
    # Assumptions: a 600 gf class propulsion unit (10 in propeller, 22 mm motor, 20 A ESC)
    # as the reference of the scaling laws, balsa-and-film panels and 9 g servos.
    rotor: {max_thrust_N: 6.0, propeller_kg: 0.008, motor_kg: 0.040, esc_kg: 0.012}
    surface: {areal_density_kg_m2: 1.5, servo_kg: 0.009, servo_area_m2: 0.02}
  solver: {maxiter: 10, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}
  # The trade on the constraint form (docs/optimisation.md; FAST-OAD:
  # fault_tolerant_design_optim.yaml): min MTOW s.t. KS(exact-index margins) >= 0.
  optimisation:
    # rho_ref held at the initial design's value: a fixed requirement, not one that
    # moves with the fin being optimised
    reference: input
    # The lateral arm stays at the mid-half-wing station and the horizontal tail at its
    # area (its size is set by longitudinal stability, which the margins do not see).
    design_variables:
      - {name: "data:geometry:vtol:rotor:x_arm", lower: 0.3, upper: 0.9, units: m}
      - {name: "data:propulsion:vtol:thrust_to_weight", lower: 1.0, upper: 4.0}
      - {name: "data:geometry:tail:vertical:surface", lower: 0.015, upper: 0.08, units: "m**2"}
    objective: {name: "data:weight:mtow", units: kg}
    constraints:
      - {name: "data:fault_tolerance:margin:ks", lower: 0.0}
    driver: {optimizer: SLSQP, options: {tol: 1.0e-6, maxiter: 100, disp: false}}
# ftsizing run also assesses these scenarios: Tables 3 and 4 of the sizing paper.
outputs:
  assessment: [paper_loss_of_effectiveness, paper_lock_in_place]
# ftsizing doe paper_case_study: MTOW and K_max over the VTOL layout and thrust-to-weight
# (Latin hypercube; "mpirun -n N ftsizing doe paper_case_study" spreads it over N ranks).
doe:
  generator: lhs
  samples: 8
  seed: 0
  design_variables:
    - {name: "data:geometry:vtol:rotor:x_arm", lower: 0.35, upper: 0.6, units: m}
    - {name: "data:geometry:vtol:rotor:y_arm", lower: 0.25, upper: 0.5, units: m}
    - {name: "data:propulsion:vtol:thrust_to_weight", lower: 1.1, upper: 1.5}
  responses: ["data:weight:mtow", "data:sizing:K_max"]
