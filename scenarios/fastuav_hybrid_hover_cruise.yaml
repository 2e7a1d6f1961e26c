name: fastuav_hybrid_hover_cruise
description: >-
  FAST-UAV's hybrid VTOL (quadplane configuration, derivatives estimated from its geometry)
  sized in hover and in cruise at 16 m/s together: single lift-rotor losses and single locks
  of the control surfaces at full deflection, K_max over both conditions, the derivatives
  following the design (wing, tails, control-surface fractions, rotor layout, T/W).
vehicle: fastuav_hybrid
# rho_ref: nominal XACAI of every effector at each condition (in hover the surfaces carry
# nothing, so the fixed-wing set would have no authority there)
reference: {vehicle: fastuav_hybrid}
requirement: {k_cap: 3, alpha_min: 0.25}
conditions:
  - {name: hover, speed_m_s: 0.0}
  - {name: cruise, speed_m_s: 16.0}
failures:
  - {enumerate: {modes: [lock], orders: [1], kinds: [surface]}}
  - {enumerate: {modes: [loss], orders: [1], effectors: [lift_fr, lift_rr, lift_rl, lift_fl]}}
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
    - {alpha: 0.5, label: 50% deterioration}
mdao:
  case: 1
  effector_groups:
    aileron: [ail_r, ail_l]
    elevator: [elev_r, elev_l]
    rudder: [rudder]
    forward_rotor: [pusher]
    vtol_rotor: [lift_fr, lift_rr, lift_rl, lift_fl]
  # no design: the wing, tails, surface fractions, T/W and rotor arms are the model's inputs
  mass_model:
    # FAST-UAV's hybrid MDO lift unit (47.8 N: propeller 76 g, motor 272 g, ESC 32 g) as the
    # scaling laws' reference; FAST-UAV's tail areal density (2 kg/m2); a 55 g servo per
    # 0.05 m2 of surface (assumed)
    rotor: {max_thrust_N: 47.8, propeller_kg: 0.076, motor_kg: 0.272, esc_kg: 0.032}
    surface: {areal_density_kg_m2: 2.0, servo_kg: 0.055, servo_area_m2: 0.05}
  solver: {maxiter: 30, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:tail:horizontal:surface", lower: 0.2, upper: 0.35, units: "m**2"}
    - {name: "data:geometry:wing:aileron:chord_ratio", lower: 0.2, upper: 0.3}
  responses: ["data:weight:mtow", "data:sizing:K_max"]
