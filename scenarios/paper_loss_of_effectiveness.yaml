name: paper_loss_of_effectiveness
description: >-
  Sizing paper Table 3: single and double complete losses of effectiveness, fixed-wing
  and hybrid FW-VTOL in cruise, verdict with K <= 3 and alpha_min = 0.25.
vehicles: [fixed_wing_ultrastick25e, hybrid_fw_vtol]
# rho_ref: nominal XACAI of the hybrid's effectors without its VTOL rotors (Table 5).
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - {case: "rho1:loss", label: "ρ1 or ρ2"}
  - {case: "rho2:loss", label: "ρ1 or ρ2"}
  - {case: "eta1:loss", label: "η1 or η2"}
  - {case: "eta2:loss", label: "η1 or η2"}
  - {case: "zeta:loss", label: "ζ"}
  - {case: "rho1:loss, rho2:loss", label: "ρ1 & ρ2"}
  - {case: "eta1:loss, eta2:loss", label: "η1 & η2"}
  - {case: "rho1:loss, eta1:loss", label: "ρ & η"}
  - {case: "rho1:loss, eta2:loss", label: "ρ & η"}
  - {case: "rho2:loss, eta1:loss", label: "ρ & η"}
  - {case: "rho2:loss, eta2:loss", label: "ρ & η"}
  - {case: "rho1:loss, tau1:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:loss, tau2:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:loss, tau3:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho1:loss, tau4:loss", label: "ρ1 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:loss, tau1:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:loss, tau2:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:loss, tau3:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
  - {case: "rho2:loss, tau4:loss", label: "ρ2 & τ", vehicles: [hybrid_fw_vtol]}
