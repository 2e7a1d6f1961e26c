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
