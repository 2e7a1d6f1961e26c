# TEMPLATE: a scenario for your own vehicle. Paths are read from this file's folder;
# the vehicle is then known by its `name:` (my_quad). Reference: docs/formats.md.
#   ftsizing check models/templates/scenario_template.yaml   (everything, before any work)
#   ftsizing assess models/templates/scenario_template.yaml
#   ftsizing size models/templates/scenario_template.yaml
name: my_quad_study                 # a plain name: it becomes part of folder names
description: Every single rotor loss of the template quadrotor, then a sizing for it.
vehicle: multirotor_hover.yaml
# rho_ref, the nominal index that alpha scales: the vehicle itself, healthy.
reference: {vehicle: multirotor_hover.yaml}
# The verdict: controllable if max XACAI with sizing factors K <= k_cap reaches
# alpha_min * rho_ref (and the rank test passes).
requirement: {k_cap: 3, alpha_min: 0.25}
# The quadrotor survives none of the failures below at this requirement (a lost rotor leaves
# no yaw authority, as Du et al. 2015 found): `assess` and `size` answer them UNCONTROLLABLE,
# name them, and exit with status 3 once every output is written (docs/exit_status.md).
failures:
  - none                             # the healthy vehicle
  - {enumerate: {modes: [loss], orders: [1]}}     # each rotor lost, one at a time
  - m1:loss=0.5                      # half the thrust of m1 (loss of effectiveness)
  - m2:lock@3                        # m2 stuck at 3 N (a bare number: the unit of its limits)
sizing:
  cases: [0.25]                      # alpha of each requirement case (Table 5 numbering)
