"""Aerodynamics sources of a configuration: ``textbook`` (default) and ``vlm`` (AVL via OptVL).

:mod:`~ftsizing.model.aero.sources` chooses; :mod:`~ftsizing.model.aero.geometry`
describes a design's lifting and control surfaces generically,
:mod:`~ftsizing.model.aero.classical` builds that description from a classical
layout's inputs, :mod:`~ftsizing.model.aero.avl` writes it for AVL,
:mod:`~ftsizing.model.aero.vlm` solves it, :mod:`~ftsizing.model.aero.sensitivities`
differentiates it (OptVL's adjoints, for the MDAO loop's optimiser),
:mod:`~ftsizing.model.aero.axes` maps coefficients to forces and moments. OptVL is
imported only when the ``vlm`` source runs.
"""

from ftsizing.model.aero.axes import COEFFICIENT_NAMES, coefficients, dimensional
from ftsizing.model.aero.geometry import AeroGeometry, GeometrySpec
from ftsizing.model.aero.sources import (
    AERO_SOURCES,
    AeroDerivatives,
    aero_state_matrix,
    design_geometry,
    surface_derivatives,
)
from ftsizing.model.aero.summary import derivative_summary

__all__ = [
    "AERO_SOURCES",
    "COEFFICIENT_NAMES",
    "AeroDerivatives",
    "AeroGeometry",
    "GeometrySpec",
    "aero_state_matrix",
    "coefficients",
    "derivative_summary",
    "design_geometry",
    "dimensional",
    "surface_derivatives",
]
