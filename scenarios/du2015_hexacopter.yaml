name: du2015_hexacopter
description: >-
  Du et al. (JGCD 2015): hexacopters PNPNPN and PPNNPN in hover, healthy and with each
  rotor lost; the classical verdict (full rank and ACAI > 0, no resizing).
vehicles: [hexacopter_pnpnpn, hexacopter_ppnnpn]
requirement: {k_cap: 1, alpha_min: 0}
failures:
  - none
  - {enumerate: {modes: [loss], orders: [1]}}
