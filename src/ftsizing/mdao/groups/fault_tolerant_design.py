"""``FaultTolerantDesign``: the constraint form of the XDSM as one group, for a gradient-based driver.

::

    MTOW ─▶ initial_sizing (K = 1) ─▶ effectiveness ─▶ arms ─▶ trade (C_D0) ─▶ nominal ─▶ constraints
      ▲                                   │                                      │ (drag)
      └── mtow ◀── trade (masses) ◀── mass ◀─┘◀──────────────────────────────────┘

The boxes of the loop have local names, promoted under their FAST-OAD names
(:func:`~ftsizing.mdao.groups.sizing_loop.add_box`); with ``mtow='input'`` the
MTOW box's output ``mtow`` is aliased to ``data:weight:mtow_ftsizing``
instead.

The design (rotor arms, T/W ratios, tail areas, area ratios) gives the
effectors at K = 1, their effectiveness (the loop's box,
:func:`~ftsizing.mdao.groups.sizing_loop.effectiveness_boxes`, or any component
writing B_l, B_nl, limits), the arm tubes (:mod:`~ftsizing.mdao.boxes.arm_structure`),
the parasitic drag and the nominal effort u0, and the fault-tolerance margins of
:class:`~ftsizing.mdao.boxes.constraints.FaultToleranceConstraints`.

``mtow='closed'`` (default): the masses close the loop (effectors, arms, tail
structure, battery → MTOW → rotor thrusts and induced drag), converged by
NonlinearBlockGS, with a DirectSolver for the total derivatives. ``mtow='input'``:
MTOW is an input (the host tool, e.g. FAST-UAV, closes its own mass loop); the
mass boxes still report what they would give, ``data:weight:mtow_ftsizing``.
Either way the sum is the loop's :class:`~ftsizing.mdao.boxes.mass.MaximumTakeoffWeight`,
with the terms of :func:`~ftsizing.mdao.boxes.arm_structure.mtow_terms`.
Every partial derivative on the path from the design
variables to the objective and constraints is analytic.
"""

from __future__ import annotations

from ftsizing.io.variables import MTOW_ESTIMATE
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.boxes.arm_structure import AirframeTradeComp, ArmStructureComp, mtow_terms
from ftsizing.mdao.boxes.constraints import FaultToleranceConstraints
from ftsizing.mdao.boxes.initial_sizing import InitialSizingComp
from ftsizing.mdao.boxes.mass import EffectorMassComp, MaximumTakeoffWeightComp
from ftsizing.mdao.boxes.nominal_trim import NominalTrimComp
from ftsizing.mdao.groups.sizing_loop import add_box, effectiveness_boxes, geometry_boxes

__all__ = ["MTOW_ESTIMATE", "FaultTolerantDesign", "NominalEffort"]

#: With ``mtow='input'``: the MTOW ftsizing's own mass boxes would give (for comparison).


class NominalEffort(NominalTrimComp):
    """:class:`~ftsizing.mdao.boxes.nominal_trim.NominalTrimComp` whose trimmed inputs δ0 carry
    no derivatives.

    The constraint form needs u0 (smooth, analytic); δ0 is reported but nothing
    downstream uses it, so its finite-difference partials (a trim per step) are
    not declared.
    """

    def setup_partials(self):
        self.declare_effort_partials()


class FaultTolerantDesign(ScenarioOptions, om.Group):
    """Design → effectiveness → margins (and the mass loop): the optimiser's constraint form.

    Options
    -------
    scenario : str
    mtow : {'closed', 'input'}
    ks_weight, cases, reference :
        Options of :class:`FaultToleranceConstraints`.
    effectiveness : callable, optional
        Factory ``f(setup) -> System`` of the effectiveness box (default
        :func:`~ftsizing.mdao.groups.sizing_loop.effectiveness_boxes`, the loop's).
    maxiter, atol, rtol : NonlinearBlockGS options of the mass loop.
    """

    def initialize(self):
        self._declare_scenario_options()
        self.options.declare(
            "mtow",
            default="closed",
            values=("closed", "input"),
            desc="MTOW closed by the mass boxes, or an input (the host closes its mass loop)",
        )
        self.options.declare(
            "ks_weight", default=100.0, types=(int, float), desc="KS aggregation weight k of the constraints"
        )
        self.options.declare(
            "cases",
            default="screened",
            values=("screened", "all"),
            desc="the constrained failure cases: those the screening admits at the initial design, or all",
        )
        self.options.declare(
            "reference",
            default="design",
            values=("design", "input"),
            desc="rho_ref from the current design's reference effectors, or an input",
        )
        self.options.declare(
            "effectiveness",
            default=None,
            allow_none=True,
            desc="factory f(setup) -> System of the effectiveness box; None: the loop's",
        )
        self.options.declare(
            "maxiter", default=30, types=int, desc="NonlinearBlockGS iterations of the mass loop"
        )
        self.options.declare("atol", default=1e-10, types=float, desc="absolute tolerance of the mass loop")
        self.options.declare("rtol", default=1e-12, types=float, desc="relative tolerance of the mass loop")

    def setup(self):
        su = self.su
        kw = {"setup": su}
        eff = self.options["effectiveness"]
        closed = self.options["mtow"] == "closed"
        loop = self.add_subsystem("loop", om.Group(), promotes=["*"])
        for name, box in geometry_boxes(su):
            add_box(loop, name, box)
        add_box(loop, "initial_sizing", InitialSizingComp.from_setup(su))
        for name, box in [("effectiveness", eff(su))] if eff else effectiveness_boxes(su):
            add_box(loop, name, box)
        add_box(loop, "arms", ArmStructureComp.from_setup(su))
        add_box(loop, "mass", EffectorMassComp.from_setup(su))
        add_box(loop, "trade", AirframeTradeComp.from_setup(su))
        mtow = MaximumTakeoffWeightComp.from_setup(su, terms=mtow_terms(su))
        names = mtow.fastoad_names()
        if not closed:
            names["mtow"] = MTOW_ESTIMATE
        loop.add_subsystem("mtow", mtow, promotes=list(names.items()))
        add_box(loop, "nominal", NominalEffort.from_setup(su))
        if closed:
            loop.nonlinear_solver = om.NonlinearBlockGS(
                maxiter=self.options["maxiter"],
                atol=self.options["atol"],
                rtol=self.options["rtol"],
                iprint=0,
                use_aitken=True,
                err_on_non_converge=False,
            )
            loop.linear_solver = om.DirectSolver()
        self.add_subsystem(
            "constraints",
            FaultToleranceConstraints(
                **kw,
                ks_weight=self.options["ks_weight"],
                cases=self.options["cases"],
                reference=self.options["reference"],
            ),
            promotes=["*"],
        )
