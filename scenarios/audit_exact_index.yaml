name: audit_exact_index
description: >-
  The authority-index audit: every failure case of Tables 3 and 4 and of the sizing study
  assessed under the paper's XACAI and under the exact index of the nonlinear attainable set
  (with its certified bracket), rho_ref under each, K_max of the four Table 5 cases under
  each, and the verdicts that change. Run with `ftsizing audit audit_exact_index --out DIR`.
vehicles: [fixed_wing_ultrastick25e, hybrid_fw_vtol]
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25, index: exact}
audit:
  scenarios: [paper_loss_of_effectiveness, paper_lock_in_place, paper_sizing]
  sizing: paper_sizing
  indices: [xacai, exact]
