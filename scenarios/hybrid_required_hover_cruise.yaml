name: hybrid_required_hover_cruise
description: >-
  The sizing paper's hybrid FW-VTOL sized in hover and in cruise to required sets in physical
  units, one per condition: in hover 20 % thrust headroom and roll, pitch and yaw accelerations
  (multirotor_hover); in cruise 0.1 g along X and roll, pitch and yaw accelerations
  (fixed_wing_cruise). Every VTOL-rotor loss and every single surface lock at full deflection,
  at both conditions; K_max over conditions x failure cases.
vehicle: hybrid_fw_vtol
reference: {value: 1.0}   # rho_ref of a set index is 1: each set states its requirement
requirement: {k_cap: 3, alpha_min: 1.0, index: required_set}
required_set:
  by_condition:
    hover: {template: multirotor_hover}
    cruise: {template: fixed_wing_cruise, accelerations: {X: 0.981}}
conditions:
  - {name: hover, speed_m_s: 0}        # axes Z L M N, u0 = the weight
  - {name: cruise, speed_m_s: 19}      # the vehicle's own: axes X L M N, u0 = the drag
failures:
  - {enumerate: {modes: [loss], orders: [1], kinds: [rotor], effectors: [tau1, tau2, tau3, tau4]}}
  - {enumerate: {modes: [lock], orders: [1]}}
sizing:
  cases:
    - {alpha: 1.0, label: the required set of each condition}
  mode: lexicographic
  index: required_set
