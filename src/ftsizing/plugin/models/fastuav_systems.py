"""FAST-UAV adapter systems (ids ``ftsizing.fastuav.*``), registered when FAST-UAV is installed.

``ftsizing.fastuav.multirotor_fault_tolerance``
    :class:`ftsizing.plugin.fastuav.multirotor.MultirotorFaultTolerance`: one block added to a
    FAST-UAV multirotor configuration gives every single-rotor loss in hover, its
    margin, the counts and the thrust / T/W that make the sizable losses pass.
``ftsizing.fastuav.hybrid_fault_tolerance``
    :class:`ftsizing.plugin.fastuav.hybrid.HybridFaultTolerance`: one block added to
    FAST-UAV's hybrid VTOL configuration gives every lift-rotor loss in hover and every
    surface lock in cruise, their margins, the counts, the lift thrust / T/W the sizable
    rotor losses need.
``ftsizing.fastuav.fixedwing_fault_tolerance``
    :class:`ftsizing.plugin.fastuav.fixedwing.FixedwingFaultTolerance`: one block added to
    FAST-UAV's fixed-wing configuration gives every surface lock in cruise, its margin, the
    counts and the smallest margin ratio over the sizable locks.
``ftsizing.fastuav.control_surfaces``
    :class:`ftsizing.plugin.fastuav.control_surfaces.ControlSurfacesMass`: the control surfaces'
    area and mass, written into FAST-UAV's ``data:weight:misc:mass`` (before ``mtow``).
``ftsizing.fastuav.mission``
    FAST-UAV's own ``fastuav.performance.mission`` whose ``file_path`` also takes
    ``fastuav::NAME`` (the installed FAST-UAV's mission NAME) and paths of FAST-UAV's
    configurations (``../missions/NAME``), so that a shipped configuration runs from any
    folder without copying FAST-UAV's (GPL-3.0) mission files.
"""

from __future__ import annotations

from fastoad.module_management.constants import ModelDomain
from fastoad.module_management.service_registry import RegisterOpenMDAOSystem

from ftsizing.plugin.fastuav import control_surfaces, files, fixedwing, hybrid, multirotor

__all__ = [
    "ControlSurfacesMass",
    "FastuavMission",
    "FixedwingFaultTolerance",
    "HybridFaultTolerance",
    "MultirotorFaultTolerance",
]


@RegisterOpenMDAOSystem("ftsizing.fastuav.multirotor_fault_tolerance", domain=ModelDomain.HANDLING_QUALITIES)
class MultirotorFaultTolerance(multirotor.MultirotorFaultTolerance):
    """FAST-UAV multirotor: single-rotor losses in hover, margins, counts, required thrust and T/W."""


@RegisterOpenMDAOSystem("ftsizing.fastuav.hybrid_fault_tolerance", domain=ModelDomain.HANDLING_QUALITIES)
class HybridFaultTolerance(hybrid.HybridFaultTolerance):
    """FAST-UAV hybrid VTOL: lift-rotor losses in hover, surface locks in cruise, margins, T/W."""


@RegisterOpenMDAOSystem("ftsizing.fastuav.fixedwing_fault_tolerance", domain=ModelDomain.HANDLING_QUALITIES)
class FixedwingFaultTolerance(fixedwing.FixedwingFaultTolerance):
    """FAST-UAV fixed wing: every control-surface lock in cruise, margins, counts."""


@RegisterOpenMDAOSystem("ftsizing.fastuav.control_surfaces", domain=ModelDomain.WEIGHT)
class ControlSurfacesMass(control_surfaces.ControlSurfacesMass):
    """FAST-UAV hybrid: the control surfaces' area and mass, written into FAST-UAV's misc mass."""


FastuavMission = None
if files.available():
    from fastuav.models.performance.mission.mission_builder import MissionBuilder

    @RegisterOpenMDAOSystem("ftsizing.fastuav.mission", domain=ModelDomain.PERFORMANCE)
    class FastuavMission(MissionBuilder):
        """FAST-UAV's mission builder, its ``file_path`` resolved in the installed FAST-UAV."""

        def setup(self):
            self.options["file_path"] = files.resolve_mission(self.options["file_path"])
            super().setup()
