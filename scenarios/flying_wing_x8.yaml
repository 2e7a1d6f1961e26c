name: flying_wing_x8
description: >-
  A Skywalker-X8-class flying wing (two elevons, one pusher, no tail) in cruise at 18 m/s,
  derivatives estimated from its geometry: every single elevon loss and lock and the
  pusher's loss, sized and looped. One elevon left still moves the aircraft in roll and in
  pitch, but only along one line of the L-M plane: pure pitch or pure roll is lost with it.
vehicle: flying_wing_x8_design
reference: {vehicle: flying_wing_x8_design}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - none
  - {enumerate: {modes: [loss], orders: [1], effectors: [elevon_r, elevon_l, pusher]}}
  - elevon_r:lock@+5deg
  - elevon_r:lock@-5deg
  - elevon_l:lock@+5deg
  - elevon_l:lock@-5deg
  - elevon_r:loss=0.5
  - elevon_l:loss=0.5
sizing:
  cases:
    - {alpha: 0.5, label: 50% deterioration}
    - {alpha: 0.25, label: 75% deterioration}
mdao:
  case: 1
  effector_groups:
    aileron: [elevon_r, elevon_l]
    forward_rotor: [pusher]
  # no design: the wing, the elevons' fractions and T/W are the model's inputs
  mass_model:
    # assumed: an 18 N pusher unit, foam-and-carbon elevons and 20 g servos
    rotor: {max_thrust_N: 18.0, propeller_kg: 0.020, motor_kg: 0.120, esc_kg: 0.030}
    surface: {areal_density_kg_m2: 1.2, servo_kg: 0.020, servo_area_m2: 0.05}
  solver: {maxiter: 30, atol: 1.0e-6, rtol: 1.0e-8, use_aitken: false}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {name: "data:geometry:wing:elevon:chord_ratio", lower: 0.18, upper: 0.28}
    - {name: "data:geometry:wing:arm", lower: 0.02, upper: 0.05, units: m}
  responses: ["data:weight:mtow", "data:sizing:K_max"]
