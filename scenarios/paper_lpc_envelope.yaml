# The allocation paper's study (Asper & Woolsey 2025, §4): seven allocators on the
# NASA Lift+Cruise's longitudinal (ΔX, ΔZ, ΔM) and lateral (ΔY, ΔL, ΔN) attainable
# sets at GUAM's 28 table speeds (0-66.9 m/s), nominal and with the paper's two
# loss-of-effectiveness sets (Fig. 4: n1 + left aileron; Fig. 6: n1, n4, n8 + right
# aileron). Run: ftsizing evaluate paper_lpc_envelope --out runs/lpc
name: paper_lpc_envelope
description: >-
  Allocation paper: coverage, effort and time of seven allocators over NASA LPC's
  transition envelope, nominal and with two fault sets.
vehicle: nasa_lpc
failures:
  - {case: "n1:loss, aileron_left:loss", label: "n1+aL"}
  - {case: "n1:loss, n4:loss, n8:loss, aileron_right:loss", label: "n1+n4+n8+aR"}
evaluation:
  speeds_m_s: table
  axes: [longitudinal, lateral]
  allocators: [pseudoinverse, weighted_pseudoinverse, redistributed_pseudoinverse,
               sign_preserving, direct_allocation, mixed_l1, wls_active_set]
  # The weighted pseudo-inverse uses GUAM's own allocation weights (models/nasa_lpc.yaml);
  # 'range' (1 / input range) is the unit-free alternative.
  allocator_options:
    weighted_pseudoinverse: {weights: vehicle}
  # limits: paper        # the allocation paper's 550-1550 rpm lift-rotor limits instead of GUAM's
  coverage:
    methods: [paper, exact]
    candidates: 2000       # uniform interior commands added where a vertex fails (paper's method)
    directions: 500        # radial directions of the exact method (non-linear allocators)
    bisection_steps: 12
    rtol_v: 1.0e-5         # reproduced: |B u - v| <= 1e-5 of Φ's half-width on every axis
    seed: 0
  effort: {samples: 500}   # commands uniform in Φ for the control effort
  timing: {solves: 50}     # single allocate() calls timed per condition
  workers: 2
  figures:
    speeds_m_s: [0.0, 30.8667, 66.8778]   # hover, mid-transition, cruise (Figs 3-4)
    hull_case: "n1+aL"
    effort_case: "n1+n4+n8+aR"
    formats: [png, svg]
