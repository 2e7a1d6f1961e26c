"""FAST-UAV adapters: ftsizing's fault-tolerance blocks under FAST-UAV's own variable names.

Each adapter is an OpenMDAO Group of small boxes, each with its own partials, added to a
FAST-UAV configuration as one block (docs/fastuav.md):

:mod:`~ftsizing.plugin.fastuav.names`
    the FAST-UAV variable names the adapters read and write;
:mod:`~ftsizing.plugin.fastuav.multirotor`
    :class:`MultirotorFaultTolerance`: every single-rotor loss of a multirotor in hover;
:mod:`~ftsizing.plugin.fastuav.hybrid`
    :class:`~ftsizing.plugin.fastuav.hybrid.HybridFaultTolerance`: the hybrid VTOL's
    lift-rotor losses in hover and surface locks in cruise (boxes in
    :mod:`~ftsizing.plugin.fastuav.conditions`, its quadplane in
    :mod:`~ftsizing.plugin.fastuav.quadplane`);
:mod:`~ftsizing.plugin.fastuav.control_surfaces`
    :class:`~ftsizing.plugin.fastuav.control_surfaces.ControlSurfacesMass`: the surfaces'
    mass in FAST-UAV's MTOW;
:mod:`~ftsizing.plugin.fastuav.files`
    FAST-UAV's configurations, missions and source files in the installed package;
:mod:`~ftsizing.plugin.fastuav.partials`
    the multirotor block's analytic partials (numpy only).

The package's own names are the multirotor adapter's (re-exported from
:mod:`~ftsizing.plugin.fastuav.multirotor`).
"""

from ftsizing.plugin.fastuav.multirotor import (
    ALPHA,
    FT,
    IsaAirDensity,
    MultirotorFaultTolerance,
    MultirotorHoverRotorLoss,
    multirotor_hover_effectiveness,
    multirotor_hover_effectiveness_derivatives,
    rotor_loss_margins,
    spins_from_pattern,
)

__all__ = [
    "ALPHA",
    "FT",
    "IsaAirDensity",
    "MultirotorFaultTolerance",
    "MultirotorHoverRotorLoss",
    "multirotor_hover_effectiveness",
    "multirotor_hover_effectiveness_derivatives",
    "rotor_loss_margins",
    "spins_from_pattern",
]
