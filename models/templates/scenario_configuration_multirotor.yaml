# TEMPLATE: a scenario for a configuration model (configuration family multirotor): assessment,
# sizing and the MDAO loop with the derivatives following the design. Paths are read from
# this file's folder; the vehicle is then known by its `name:` (my_hexacopter).
# Reference: docs/formats.md ("Scenario", "Which commands need which scenario sections").
#   ftsizing check models/templates/scenario_configuration_multirotor.yaml
#   ftsizing assess models/templates/scenario_configuration_multirotor.yaml
#   ftsizing size models/templates/scenario_configuration_multirotor.yaml
#   ftsizing run models/templates/scenario_configuration_multirotor.yaml
name: my_hexacopter_study           # REQUIRED, a plain name: it becomes part of folder names
description: Single-rotor losses of the template hexacopter in hover, sized and looped.
vehicle: configuration_multirotor.yaml   # the model file (or a bundled model's name)
# rho_ref, the nominal index that alpha scales: the healthy vehicle, all six rotors.
reference: {vehicle: configuration_multirotor.yaml}
# The verdict: controllable if max XACAI with sizing factors K <= k_cap (>= 1) reaches
# alpha_min (0..1) * rho_ref, and the rank test passes.
requirement: {k_cap: 3, alpha_min: 0.25}
# conditions: optional for a multirotor; left out, the model's first condition (hover) is
# the only one. A multirotor accepts speed_m_s: 0 only.
conditions:
  - {name: hover, speed_m_s: 0.0}
failures:
  - none                                            # the healthy vehicle
  # each of f1..f4 lost, one at a time. f5 and f6 are left out: in PPNNPN their loss leaves
  # no yaw authority (XACAI 0 at any K, as Du et al. 2015 found); add them (or drop
  # `effectors:`) and `assess`/`size`/`run` report those cases UNCONTROLLABLE and exit
  # with status 3 (docs/exit_status.md).
  - {enumerate: {modes: [loss], orders: [1], effectors: [f1, f2, f3, f4]}}
  - f1:loss=0.5                                     # half the thrust of f1
# sizing: needed by `size` and `run`. Each case is a requirement alpha (Table 5 numbering
# 1, 2, ...): K_max sizes the effectors so every failure keeps alpha * rho_ref.
# Here K_max is 1: the layout already keeps alpha 0.25 after each of these losses. The
# f2 and f3 losses cap alpha near 0.38 (their max XACAI does not grow with K), so a case
# above that is reported NOT MET (exit status 3).
sizing:
  cases:
    - {alpha: 0.25, label: 75% deterioration}
# mdao: needed by `run` (the XDSM loop). No mdao.design: the configuration's inputs are the
# initial design (MTOW, rotor thrust as T/W, arm length), and a field there is refused.
mdao:
  case: 1                    # which sizing case the loop sizes for (or alpha: A instead)
  # effector_groups: the effectors sized together. A multirotor's rotors are one radial effector group
  # (one arm length moves them all). OPTIONAL for a configuration model: omitted, they are
  # inferred (surfaces by type, rotors by role; a multirotor's rotors: multirotor_rotor).
  effector_groups:
    multirotor_rotor: [f1, f2, f3, f4, f5, f6]
  mass_model:
    # a reference propulsion unit at a reference max thrust (here the model's own), scaled
    # with the thrust the loop asks for
    rotor: {max_thrust_N: 15.0, propeller_kg: 0.025, motor_kg: 0.090, esc_kg: 0.020}
  solver: {maxiter: 20, atol: 1.0e-6, rtol: 1.0e-8}   # NonlinearBlockGS options
