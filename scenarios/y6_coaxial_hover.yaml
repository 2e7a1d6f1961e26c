name: y6_coaxial_hover
description: >-
  Y6 coaxial hexacopter (3 kg) in hover, sized to a required set in physical units after any
  single-rotor loss: 20 % thrust headroom above the weight, roll and pitch 2 rad/s², yaw
  0.5 rad/s² (the multirotor_hover template). The required-set index lambda >= 1 is the
  requirement; rho_ref of a set index is 1.
vehicle: y6_coaxial
required_set: {template: multirotor_hover}
reference: {value: 1.0}   # rho_ref of a set index is 1: the set states the requirement
# screening: lambda within K <= 3 must reach the whole set (alpha_min 1)
requirement: {k_cap: 3, alpha_min: 1.0, index: required_set}
failures:
  - {enumerate: {modes: [loss], orders: [1]}}
sizing:
  cases:
    - {alpha: 1.0, label: the required set after any single-rotor loss}
  k_cap: null
  mode: lexicographic   # balance first, then the least sizing, then energy
  index: required_set
