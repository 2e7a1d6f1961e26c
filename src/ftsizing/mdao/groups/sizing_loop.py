"""``FaultTolerantSizing``: the sizing paper's XDSM (Fig. 2) as an OpenMDAO group.

::

    ┌───────────────────────────── loop (NonlinearBlockGS) ─────────────────────────────┐
    │ MTOW, K_max ─▶ initial_sizing ─▶ effectiveness ─▶ nominal_trim ─▶ xacai          │
    │   ▲                                                                  │            │
    │   └── mtow ◀── mass ◀── k_max ◀── sizing (stacked per failure case) ◀┘            │
    └────────────────────────────────────────────────────────────────────────────────────┘
                                        ▼
                   outcome, failure_rank (after convergence)

Every box is a component with local names (``mtow``, ``Bl``, ``k_max``), built
from the set-up (``Box.from_setup(su, c)``: its options) and added with
``promotes=box.promotes(key)``, the aliases to its FAST-OAD names. With several
flight conditions (a scenario's ``conditions:``) the boxes of one condition —
effectiveness, nominal trim, XACAI, sizing allocation — form one subgroup per
condition, ``loop.<c>``, whose boxes promote their local names to that
condition's names (a multipoint model; names in :mod:`ftsizing.mdao.points`),
and k_max takes the maximum over conditions × cases. The calibration's
coefficients (:class:`~ftsizing.mdao.boxes.effectiveness.EffectivenessCalibration`,
a constant output beside each condition's effectiveness) are inputs of the
effectiveness, not hidden state. After convergence
there is one ``failure_rank_<c>`` per condition.

The sizing factors K_max of the current design (eq 53) size the effectors, whose
masses give a new MTOW; the MTOW changes the rotors' initial max thrust (T/W)
and the induced drag in u0, hence the effectiveness, the trim and the sizing
factors. :class:`om.NonlinearBlockGS` iterates until the fault-tolerant sizing
stops changing; :class:`om.DirectSolver` serves the derivatives a gradient-based
driver would ask for.
"""

from __future__ import annotations

from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import LocalNames, ScenarioOptions
from ftsizing.mdao.boxes.effectiveness import ControlEffectivenessComp, EffectivenessCalibration
from ftsizing.mdao.boxes.estimated_effectiveness import EstimatedEffectivenessComp, SurfaceAreaRatiosComp
from ftsizing.mdao.boxes.failure_rank import FailureRankComp
from ftsizing.mdao.boxes.initial_sizing import InitialSizingComp
from ftsizing.mdao.boxes.kmax import KmaxComp, SizingOutcomeComp
from ftsizing.mdao.boxes.mass import EffectorMassComp, MaximumTakeoffWeightComp
from ftsizing.mdao.boxes.nominal_trim import NominalTrimComp
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocationComp
from ftsizing.mdao.boxes.vlm_effectiveness import VlmEffectivenessComp
from ftsizing.mdao.boxes.xacai import XACAIComp
from ftsizing.mdao.variables import K_MAX, MTOW

__all__ = [
    "FaultTolerantSizing",
    "SizingLoop",
    "add_box",
    "effectiveness_boxes",
    "geometry_boxes",
]

_SOLVER_KEYS = ("maxiter", "atol", "rtol", "use_aitken")


def add_box(group: om.Group, name: str, box, key: str | None = None, **kwargs):
    """Add ``box`` to ``group`` under its FAST-OAD names at the condition ``key``.

    A box with local names (:class:`~ftsizing.mdao._base.LocalNames`) is promoted
    through its aliases (``box.promotes(key)``); a system that already carries
    FAST-OAD names is promoted whole (``"*"``).

    Parameters
    ----------
    group : om.Group
        The parent.
    name : str
        The subsystem's name.
    box : om.System
        The box.
    key : str or None
        The condition's key (None: the one-point names).
    **kwargs
        Further arguments of ``add_subsystem``.

    Returns
    -------
    om.System
        The box, added.
    """
    promotes = box.promotes(key) if isinstance(box, LocalNames) else ["*"]
    return group.add_subsystem(name, box, promotes=promotes, **kwargs)


def effectiveness_boxes(su, c: int = 0) -> list[tuple[str, om.System]]:
    """The "control effectiveness" box for condition ``c`` of this set-up, and what it reads.

    :class:`~ftsizing.mdao.boxes.effectiveness.ControlEffectivenessComp` (coefficients
    calibrated on the vehicle, eq 34-37) after its
    :class:`~ftsizing.mdao.boxes.effectiveness.EffectivenessCalibration` (the
    coefficients C, a constant output) for a vehicle given by its derivatives;
    :class:`~ftsizing.mdao.boxes.estimated_effectiveness.EstimatedEffectivenessComp` (the textbook estimate of
    :mod:`ftsizing.model.estimation`, recomputed from the geometry) for a
    configuration model, or :class:`~ftsizing.mdao.boxes.vlm_effectiveness.VlmEffectivenessComp`
    (AVL through OptVL) when the model says ``aero: vlm``; its surface areas come
    from :func:`geometry_boxes`.
    Every group that needs the box builds it here.

    Parameters
    ----------
    su : MdaoSetup
        The set-up.
    c : int
        Index of the flight condition.

    Returns
    -------
    list of (str, om.System)
        (name, box) pairs, in execution order; add each with :func:`add_box`.
    """
    if su.vehicle.design is not None:
        box = VlmEffectivenessComp if su.vehicle.design.spec.aero == "vlm" else EstimatedEffectivenessComp
        return [("effectiveness", box.from_setup(su, c))]
    return [
        ("calibration", EffectivenessCalibration.from_setup(su, c)),
        ("effectiveness", ControlEffectivenessComp.from_setup(su, c)),
    ]


def geometry_boxes(su) -> list[tuple[str, om.ExplicitComponent]]:
    """What a configuration model's effectiveness needs upstream of the initial sizing.

    The surface area ratios from the configuration's geometry
    (:class:`~ftsizing.mdao.boxes.estimated_effectiveness.SurfaceAreaRatiosComp`);
    nothing for a vehicle given by its derivatives.
    """
    return [] if su.vehicle.design is None else [("surface_ratios", SurfaceAreaRatiosComp.from_setup(su))]


def _add_point(group, su, c: int) -> None:
    """The boxes of condition ``c``: effectiveness, nominal trim, XACAI, sizing allocation."""
    key = su.keys[c]
    for name, box in effectiveness_boxes(su, c):
        add_box(group, name, box, key)
    add_box(group, "nominal_trim", NominalTrimComp.from_setup(su, c), key)
    add_box(group, "xacai", XACAIComp.from_setup(su, c), key)
    add_box(group, "sizing", SizingAllocationComp.from_setup(su, c), key)


class SizingLoop(ScenarioOptions, om.Group):
    """The coupled boxes of Fig. 2, in data-flow order; the cycle is closed by promotion.

    The calibration's coefficients are constant outputs (their change is zero at
    every pass, so they add nothing to the solver's residual norm).

    Every solve starts from the initial design: the feedback variables (MTOW and
    K_max) are reset to the scenario's MTOW and K_max = 1 before the first
    Gauss-Seidel pass. A converged point therefore never depends on the points
    solved before it (DOE order, MPI distribution of cases, optimizer history).
    """

    def setup(self):
        su = self.su
        for name, box in geometry_boxes(su):
            add_box(self, name, box)
        add_box(self, "initial_sizing", InitialSizingComp.from_setup(su))
        if not su.multipoint:  # the sizing paper's loop, boxes and names as in Fig. 2
            _add_point(self, su, 0)
        for c, key in enumerate(su.keys if su.multipoint else ()):
            _add_point(self.add_subsystem(key, om.Group(), promotes=["*"]), su, c)
        add_box(self, "k_max", KmaxComp.from_setup(su))
        add_box(self, "mass", EffectorMassComp.from_setup(su))
        add_box(self, "mtow", MaximumTakeoffWeightComp.from_setup(su))

    def guess_nonlinear(self, inputs, outputs, residuals, discrete_inputs=None, discrete_outputs=None):
        outputs[MTOW] = self.su.design[MTOW]
        outputs[K_MAX] = 1.0


class FaultTolerantSizing(ScenarioOptions, om.Group):
    """Initial sizing → XACAI → sizing allocation → K_max → masses → MTOW, to convergence.

    Options
    -------
    scenario : str
        Scenario name or path; its ``mdao:`` section sets the study up.
    setup : MdaoSetup, optional
        An already resolved set-up (overrides ``scenario``).
    maxiter, atol, rtol, use_aitken : optional
        NonlinearBlockGS options; None takes the scenario's ``mdao.solver``.
    iprint : int
        Solver verbosity (2: one line per iteration).
    """

    def initialize(self):
        self._declare_scenario_options()
        scenario = "; None: the scenario's mdao.solver"
        self.options.declare(
            "maxiter", default=None, allow_none=True, types=int, desc="NonlinearBlockGS iterations" + scenario
        )
        self.options.declare(
            "atol",
            default=None,
            allow_none=True,
            types=float,
            desc="NonlinearBlockGS absolute tolerance" + scenario,
        )
        self.options.declare(
            "rtol",
            default=None,
            allow_none=True,
            types=float,
            desc="NonlinearBlockGS relative tolerance" + scenario,
        )
        self.options.declare(
            "use_aitken",
            default=None,
            allow_none=True,
            types=bool,
            desc="Aitken relaxation of the loop" + scenario,
        )
        self.options.declare(
            "iprint", default=0, types=int, desc="solver verbosity (2: one line per iteration)"
        )

    def solver_options(self) -> dict:
        """The NonlinearBlockGS options in effect (explicit options over the scenario's)."""
        out = dict(self.su.solver)
        out.update({k: self.options[k] for k in _SOLVER_KEYS if self.options[k] is not None})
        return out

    def setup(self):
        loop = self.add_subsystem("loop", SizingLoop(setup=self.su), promotes=["*"])
        loop.nonlinear_solver = om.NonlinearBlockGS(
            **self.solver_options(), iprint=self.options["iprint"], err_on_non_converge=False
        )
        loop.linear_solver = om.DirectSolver()
        su = self.su
        add_box(self, "outcome", SizingOutcomeComp.from_setup(su))
        for c, key in enumerate(su.keys):
            name = "failure_rank" if key is None else f"failure_rank_{key}"
            add_box(self, name, FailureRankComp.from_setup(su, c), key)
