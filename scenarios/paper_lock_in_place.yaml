name: paper_lock_in_place
description: >-
  Sizing paper Table 4: single and double lock-in-place of the surfaces at full deflection (worst sign), and an aileron lock with a VTOL-rotor loss, fixed-wing
  and hybrid FW-VTOL in cruise, verdict with K <= 3 and alpha_min = 0.25.
vehicles: [fixed_wing_ultrastick25e, hybrid_fw_vtol]
# rho_ref: nominal XACAI of the hybrid's effectors without its VTOL rotors (Table 5).
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - {case: "rho1:lock@limits", label: "ρ1 or ρ2"}
  - {case: "rho2:lock@limits", label: "ρ1 or ρ2"}
  - {case: "eta1:lock@limits", label: "η1 or η2"}
  - {case: "eta2:lock@limits", label: "η1 or η2"}
  - {case: "zeta:lock@limits", label: "ζ"}
  - {case: "rho1:lock@limits, rho2:lock@limits", label: "ρ1 & ρ2"}
  - {case: "eta1:lock@limits, eta2:lock@limits", label: "η1 & η2"}
  - {case: "rho1:lock@limits, eta1:lock@limits", label: "ρ & η"}
  - {case: "rho1:lock@limits, eta2:lock@limits", label: "ρ & η"}
  - {case: "rho2:lock@limits, eta1:lock@limits", label: "ρ & η"}
  - {case: "rho2:lock@limits, eta2:lock@limits", label: "ρ & η"}
  - {case: "rho1:lock@limits, tau1:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:lock@limits, tau2:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:lock@limits, tau3:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:lock@limits, tau4:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:lock@limits, tau1:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:lock@limits, tau2:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:lock@limits, tau3:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:lock@limits, tau4:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
