name: lilium_class_24_hover
description: >-
  Lilium-class eVTOL (24 tilted ducted fans, assumed geometry) in hover on six axes
  X Y Z L M N: the healthy vehicle and every single fan loss (25 cases).
vehicle: lilium_class_24
reference: {vehicle: lilium_class_24}
# degenerate: skip. The fans have no even (drag) terms, so the XACAI is the ACAI of a
# zonotope, and wherever u0 is inside it the degenerate subsets (fans of one flap row
# span a plane: many 5-subsets have a 2-D or 3-D null space) cannot set the index;
# skipping them changes no verdict. Where u0 is outside (an index < 0) the paper's
# minimum over a 3-D null space with 19 terms or more is not computed at all.
requirement: {k_cap: 3, alpha_min: 0.25, degenerate: skip}
failures:
  - none
  - {enumerate: {modes: [loss], orders: [1]}}
