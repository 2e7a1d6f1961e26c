"""Registration of the ftsizing OpenMDAO systems with FAST-OAD.

The boxes of :mod:`ftsizing.mdao` are components with local variable names
(``mtow``, ``Bl``, ``k_max``); a group gives them their FAST-OAD names with
OpenMDAO's promotion aliases, ``promotes=[("mtow", "data:weight:mtow")]``.
FAST-OAD adds a registered system with ``promotes=["*"]`` and reads the variable
names from it, so a registered box must itself carry the ``data:`` names. Each
one is therefore a thin :class:`~ftsizing.mdao._base.FastoadNames` group (the
public classes of :mod:`ftsizing.mdao`, e.g. ``ControlEffectiveness``) that reads
the scenario once, builds its component(s) from it and promotes them under their
aliases. A wrapping group was chosen over a component that renames itself: the
promotion is then OpenMDAO's own mechanism, the same one the library's groups
use for the multipoint copies, and the component stays a plain
``ExplicitComponent`` that knows nothing of FAST-OAD.

Each registered class is subclassed here only so that FAST-OAD's registry owns a
class defined in this package (its variable descriptions live beside it). Every
system takes the option ``scenario`` (a bundled scenario name or a path) whose
``mdao:`` section sets the study up; the scenario is read once per process,
whatever the number of systems.
"""

from __future__ import annotations

from fastoad.module_management.constants import ModelDomain
from fastoad.module_management.service_registry import RegisterOpenMDAOSystem

from ftsizing import mdao
from ftsizing.mdao.boxes import arm_structure, constraints, required_ratios
from ftsizing.mdao.groups import fault_tolerant_design

__all__ = [
    "AirframeTrade",
    "ArmStructure",
    "ControlEffectiveness",
    "EffectorMass",
    "FailureTrimAndRank",
    "FaultToleranceConstraints",
    "FaultTolerantDesign",
    "FaultTolerantSizing",
    "InitialEffectorSizing",
    "KmaxAggregation",
    "MaximumTakeoffWeight",
    "NominalTrim",
    "RequiredRatios",
    "SizingAllocation",
    "XACAIPerFailure",
]


@RegisterOpenMDAOSystem("ftsizing.initial_effector_sizing", domain=ModelDomain.GEOMETRY)
class InitialEffectorSizing(mdao.InitialEffectorSizing):
    """MTOW, thrust-to-weight ratios, geometry and K_max → rotor max thrusts, surface areas."""


@RegisterOpenMDAOSystem("ftsizing.control_effectiveness", domain=ModelDomain.AERODYNAMICS)
class ControlEffectiveness(mdao.ControlEffectiveness):
    """Effector specifications and flight condition → B_l, B_nl, limits (eq 34-37)."""


@RegisterOpenMDAOSystem("ftsizing.nominal_trim", domain=ModelDomain.AERODYNAMICS)
class NominalTrim(mdao.NominalTrim):
    """MTOW → cruise drag (induced drag included) → nominal effort u0 and trim δ0."""


@RegisterOpenMDAOSystem("ftsizing.xacai_per_failure", domain=ModelDomain.HANDLING_QUALITIES)
class XACAIPerFailure(mdao.XACAIPerFailure):
    """ρ_ref, XACAI of every failure case, screening of the cases to size."""


@RegisterOpenMDAOSystem("ftsizing.sizing_allocation", domain=ModelDomain.HANDLING_QUALITIES)
class SizingAllocation(mdao.SizingAllocation):
    """Sizing control allocation (eq 52) of every screened failure case: K and δ0'."""


@RegisterOpenMDAOSystem("ftsizing.k_max", domain=ModelDomain.HANDLING_QUALITIES)
class KmaxAggregation(mdao.KmaxAggregation):
    """K_max over the failure cases (eq 53)."""


@RegisterOpenMDAOSystem("ftsizing.effector_mass", domain=ModelDomain.WEIGHT)
class EffectorMass(mdao.EffectorMass):
    """Rotor (propeller, motor, ESC) and control-surface (panel, servo) masses, scaling laws."""


@RegisterOpenMDAOSystem("ftsizing.mtow", domain=ModelDomain.WEIGHT)
class MaximumTakeoffWeight(mdao.MaximumTakeoffWeight):
    """MTOW = fixed mass + effector masses."""


@RegisterOpenMDAOSystem("ftsizing.failure_trim_and_rank", domain=ModelDomain.HANDLING_QUALITIES)
class FailureTrimAndRank(mdao.FailureTrimAndRank):
    """After convergence: A' of every failure case and its PBH rank check."""


@RegisterOpenMDAOSystem("ftsizing.fault_tolerant_sizing", domain=ModelDomain.OTHER)
class FaultTolerantSizing(mdao.FaultTolerantSizing):
    """The whole loop of the sizing paper's Fig. 2 as one system (its own NonlinearBlockGS)."""


@RegisterOpenMDAOSystem("ftsizing.fault_tolerance_constraints", domain=ModelDomain.HANDLING_QUALITIES)
class FaultToleranceConstraints(constraints.FaultToleranceConstraints):
    """Constraint form (K = 1): exact-index margin per failure case, KS aggregate, count."""


@RegisterOpenMDAOSystem("ftsizing.arm_structure", domain=ModelDomain.GEOMETRY)
class ArmStructure(arm_structure.ArmStructure):
    """Lift-rotor arm tubes sized on the rotor thrust's bending moment: lengths, diameters, mass."""


@RegisterOpenMDAOSystem("ftsizing.airframe_trade", domain=ModelDomain.WEIGHT)
class AirframeTrade(arm_structure.AirframeTrade):
    """Arm and tail drag (C_D0), tail structure and battery mass, MTOW."""


@RegisterOpenMDAOSystem("ftsizing.fault_tolerant_design", domain=ModelDomain.OTHER)
class FaultTolerantDesign(fault_tolerant_design.FaultTolerantDesign):
    """The constraint form as one system: design -> effectiveness -> margins, mass loop closed."""


@RegisterOpenMDAOSystem("ftsizing.required_ratios", domain=ModelDomain.HANDLING_QUALITIES)
class RequiredRatios(required_ratios.RequiredRatios):
    """Per effector group, the T/W or area ratio at which every constrained failure case holds."""
