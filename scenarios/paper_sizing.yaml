name: paper_sizing
description: >-
  Sizing paper §VII.C (Table 5, Fig. 4-5): hybrid FW-VTOL in cruise, single and double
  lock-in-place of the five surfaces at full deflection (both signs) and an aileron lock with a
  VTOL-rotor loss; sizing factors and K_max for alpha = 1, 0.75, 0.5, 0.25, XACAI and ACAI.
vehicle: hybrid_fw_vtol
# rho_ref: nominal XACAI of the hybrid's fixed-wing effector set (no VTOL rotors), Table 5.
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
# Screening (the assessment of Table 4): only the controllable scenarios are sized.
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  # 5 single + 10 double locks of the surfaces, each at +-25 deg: 10 + 40 concrete scenarios
  - {enumerate: {modes: [lock], orders: [1, 2], kinds: [surface]}}
  # an aileron lock (+-25 deg) with the loss of one VTOL rotor: 16 concrete scenarios
  - "rho1:lock@limits, tau1:loss"
  - "rho1:lock@limits, tau2:loss"
  - "rho1:lock@limits, tau3:loss"
  - "rho1:lock@limits, tau4:loss"
  - "rho2:lock@limits, tau1:loss"
  - "rho2:lock@limits, tau2:loss"
  - "rho2:lock@limits, tau3:loss"
  - "rho2:lock@limits, tau4:loss"
sizing:
  cases:
    - {alpha: 1.0, label: control authority fully preserved}
    - {alpha: 0.75, label: 25% deterioration of control authority}
    - {alpha: 0.5, label: 50% deterioration of control authority}
    - {alpha: 0.25, label: 75% deterioration of control authority}
  k_cap: null          # eq 50: K in [1, +inf); the screening already capped K at 3
  mode: weighted       # eq 52 with lam << eps << 1
  lam: 1.0e-6
  eps: 1.0e-3
  index: xacai
  compare: [acai]      # Fig. 5: the same scenarios with drag terms left out of the index
