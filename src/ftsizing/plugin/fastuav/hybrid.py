r"""FAST-UAV adapter, hybrid VTOL: lift-rotor losses in hover, surface locks in cruise.

Added to FAST-UAV's hybrid configuration (``configurations/hybrid_mdo.yaml``) as one
block (``ftsizing.fastuav.hybrid_fault_tolerance``), with no ``connections:`` and no
renaming. Its inputs are FAST-UAV's own variables and units (``fastuav==0.2.0b0``:
``models/geometry/geometry_hybrid.py`` and ``geometry_fixedwing.py``,
``models/stability``, ``models/scenarios``, ``models/aerodynamics``):

========================================================== ====== =========================
FAST-UAV input                                              units  use
========================================================== ====== =========================
``data:geometry:wing:surface`` / ``:span`` / ``:MAC:length`` m², m  ailerons (strip theory)
``data:geometry:wing:root:chord`` / ``:tip:chord``          m      wing taper λ = tip/root
``data:geometry:wing:MAC:LE:x``                             m      wing AC (MAC/4) → tail arms about the CoG
``data:geometry:tail:{horizontal,vertical}:surface|span``   m², m  elevator, rudder
``data:geometry:tail:{horizontal,vertical}:arm|lambda``     m, –   (arm: wing AC to tail AC)
``data:geometry:multirotor:propeller:y|x:front|x:rear``     m      lift rotors (x from the nose)
``data:stability:CoG:x``                                    m      body x = CoG − x
``data:propulsion:multirotor:propeller:number``             –      = letters of ``spin_pattern``
``data:propulsion:multirotor:propeller:thrust:takeoff``     N      lift rotor max thrust (eq 34)
``data:propulsion:multirotor:propeller:torque:takeoff``     N·m    reactive torque ratio Q/T (eq 36)
``data:propulsion:fixedwing:propeller:thrust:climb``        N      pusher max thrust (its sizing point)
``data:propulsion:fixedwing:propeller:torque:climb``        N·m    pusher Q/T
``data:aerodynamics:CD0`` / ``:CDi:e``                      –      cruise drag, u0 on X
``data:weight:mtow``                                        kg     weight (hover u0), lift in cruise
``mission:sizing:main_route:cruise:speed:fixedwing``        m/s    cruise speed
``mission:sizing:main_route:cruise:altitude``, ``mission:sizing:dISA`` m, K  ISA density in cruise
========================================================== ====== =========================

What FAST-UAV does not have, ftsizing supplies as ``data:`` inputs with documented
defaults (the values of ``models/fastuav_hybrid.yaml``, marked assumed there):
control surfaces (:data:`SURFACE_DEFAULTS`: aileron chord 25 % over 50-95 % of the
semi-span, a split elevator of 30 % chord and a rudder of 35 % chord over the whole
tails), the tail dynamic-pressure ratio η = 0.9, spins (option ``spin_pattern``), the
requirement α = 0.25 (the sizing paper's weakest, Table 5); the surfaces' servo and
hinge mass go into FAST-UAV's MTOW through
:class:`~ftsizing.plugin.fastuav.control_surfaces.ControlSurfacesMass`.

Failure cases (:func:`case_names`), chosen as FAST-UAV flies its hybrid:

* **hover** (axes Z L M N, u0 the weight; the lift rotors alone, as FAST-UAV's hover
  and takeoff scenarios size them, the pusher idle): the loss of every lift rotor;
* **cruise** (axes X L M N, u0 the drag; surfaces and pusher): the lock of every
  control surface at ± ``lock_deg`` (default: full deflection). FAST-UAV does not use
  its lift rotors in cruise (``thrust:cruise`` is 0), so they are not effectors there
  and their losses are not cruise cases; a pusher loss in cruise leaves no X authority
  (a forced transition, out of scope).

Indices: hover, the exact index (:func:`ftsizing.exact_index`, equal to ACAI for rotors;
continuous, for optimisers); cruise, XACAI (eq 43, the sizing paper's), because the exact
index of the nominal cruise set (five surfaces with drag, 32 branch zonotopes) takes
tens of seconds a call (docs/performance.md); option ``cruise_index='exact'`` gives it.
ρ_ref at each condition is the healthy vehicle's index there (cruise: the fixed-wing
effector set, §VII.C).

Required sets: ``index: required_set`` measures at each condition λ, the largest scale of
the condition's required set R with u0 + λR attainable (the cruise follows unless
``cruise_index`` says otherwise). The option ``required_set`` gives one set for both
conditions or ``by_condition: {hover: ..., cruise: ...}`` (hover: thrust headroom and
roll, pitch, yaw on Z L M N; cruise: X L M N), converted with FAST-UAV's
``data:weight:mtow`` at both conditions (the mass of a battery aircraft does not change
along the mission; :mod:`~ftsizing.plugin.fastuav.conditions` says why) and the option
``inertia`` (Ixx, Iyy, Izz in kg·m², which FAST-UAV does not compute). ρ_ref is then 1
and the margins λ_j − α; the hover box's partials are finite differences and the cruise
box's analytic, with the set's move on the MTOW (:mod:`~ftsizing.plugin.fastuav.conditions`).

A case is **sizable** when resizing can make it pass: in hover, when a uniform scale
k ≤ ``k_cap`` of the lift rotors' thrust (FAST-UAV's one T/W) does, ρ_ref recomputed at
the scaled design (:func:`ftsizing.plugin.fastuav.multirotor.rotor_loss_margins`); in cruise, when
the largest index over 1 ≤ K ≤ ``k_cap`` of the surviving surfaces and pusher, the locked
surface and its partner frozen, reaches α ρ_ref (the sizing paper's screening, §VI).

Constraints for an optimiser: ``margin_ratio:sizable_min`` (the worst margin / ρ_ref over
every sizable case, ≥ 0), or, as the shipped configuration does, its two halves:
``hover:thrust_weight_ratio:margin`` (lift T/W − the T/W the sizable rotor losses need) and
``cruise:margin_ratio:sizable_min``. The T/W form stays informative where the healthy
vehicle cannot hover yet (ρ_ref ≤ 0 makes every hover margin ratio −1, flat).

The block is a Group of small boxes, in this order, each with its own partials:

``hover_air_density``, ``cruise_air_density``
    :class:`~ftsizing.plugin.fastuav.atmosphere.IsaAirDensity`: the takeoff and the
    cruise altitude with ΔISA → ISA density (analytic partials);
``hover``
    :class:`~ftsizing.plugin.fastuav.conditions.HoverRotorLosses`: every lift-rotor
    loss, its index, margin, ratio and sizable flag, the thrust scale k* and its driving
    rotor;
``cruise``
    :class:`~ftsizing.plugin.fastuav.conditions.CruiseSurfaceLocks`: every surface lock,
    its index, margin, ratio and sizable flag, their smallest ratio;
``thrust_requirement``
    :class:`HoverThrustRequirement`: lift T/W, the thrust and T/W k* gives, the T/W
    margin (analytic);
``summary``
    :class:`CaseSummary`: the counts and the smallest ratio over every sizable case
    (analytic).

Partials. Cruise: analytic, the XACAI gradient of its binding facet pair
(:mod:`ftsizing.mdao.disciplines.margins`) on B_l, B_nl and u0, chained with ∂(B, u0)/∂inputs by
complex step of the complex-step-safe estimate
(:meth:`ftsizing.model.configuration.Configuration.effectiveness`,
:func:`~ftsizing.model.estimation.cruise_drag`); the density is the cruise air density
box's, with its analytic partials (:func:`~ftsizing.model.physics.atmosphere.isa_air_density_partials`);
at a degenerate binding subset :mod:`ftsizing.mdao.disciplines.margins` falls back to central
differences of XACAI. Hover: analytic too, the exact index's active-facet gradient
(:func:`~ftsizing.controllability.exact_index.exact_index_gradient`, whose facet preimage
stays in the box where the facet's generators are dependent, as at FAST-UAV's coaxial
layout with two rotors at one point) chained the same way. The required thrust scale
comes from the implicit function theorem on the driving case's margin, m_j*(k*, x) = 0:
dk*/dx = −(∂m/∂x)/(∂m/∂k), both at the scaled design. Counts, masks and the
driving rotor are piecewise constant (no partials).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.constants import g as G

from ftsizing.controllability.indices import index_names
from ftsizing.controllability.indices.required_set import is_set_index
from ftsizing.plugin.fastuav.atmosphere import IsaAirDensity
from ftsizing.plugin.fastuav.conditions import CruiseSurfaceLocks, HoverRotorLosses
from ftsizing.plugin.fastuav.control_surfaces import ControlSurfacesMass
from ftsizing.plugin.fastuav.multirotor import spins_from_pattern
from ftsizing.plugin.fastuav.names import (
    CRUISE_AIR_DENSITY,
    CRUISE_ALTITUDE,
    LIFT_THRUST,
    MTOW,
    SURFACE_DEFAULTS,
)
from ftsizing.plugin.fastuav.names import FT_HYBRID as FT
from ftsizing.plugin.fastuav.quadplane import SURFACES, case_names, hybrid_configuration

__all__ = [
    "FT",
    "SURFACES",
    "SURFACE_DEFAULTS",
    "SYSTEMS",
    "CaseSummary",
    "ControlSurfacesMass",
    "HoverThrustRequirement",
    "HybridFaultTolerance",
    "case_names",
    "hybrid_configuration",
    "with_hybrid_systems",
]

#: The two ftsizing systems of a FAST-UAV hybrid configuration, and the FAST-UAV system each
#: goes before (None: at the end). FAST-UAV's solver makes one pass, so the surfaces' mass
#: must be computed before its MTOW sum.
SYSTEMS = {
    "control_surfaces": ({"id": "ftsizing.fastuav.control_surfaces"}, "mtow"),
    "fault_tolerance": ({"id": "ftsizing.fastuav.hybrid_fault_tolerance"}, None),
}

_K = f"{FT}:hover:thrust_scale:required"


def with_hybrid_systems(conf: dict, **block_options) -> dict:
    """A FAST-UAV hybrid configuration (a dict) with :data:`SYSTEMS` placed in its ``model:``.

    Parameters
    ----------
    conf : dict
        A FAST-UAV hybrid configuration (e.g. ``hybrid_mdo.yaml`` read as a dict).
    **block_options
        Options of the fault-tolerance block (``spin_pattern``, ``alpha``...).

    Returns
    -------
    dict
        ``conf`` with the control surfaces' system before FAST-UAV's ``mtow`` and the
        fault-tolerance block at the end.
    """
    model = {k: v for k, v in conf["model"].items() if k not in SYSTEMS}
    for name, (system, before) in SYSTEMS.items():
        system = {**system, **(block_options if name == "fault_tolerance" else {})}
        keys = list(model)
        at = keys.index(before) if before in keys else len(keys)
        model = {**{k: model[k] for k in keys[:at]}, name: system, **{k: model[k] for k in keys[at:]}}
    return {**conf, "model": model}


class HoverThrustRequirement(om.ExplicitComponent):
    r"""Lift T/W of the design and what the required thrust scale k* makes of it.

    .. math::

        \frac{T}{W} = \frac{N\,T_{to}}{MTOW\,g},\qquad T^* = k^* T_{to},\qquad
        \frac{T}{W}^* = k^* \frac{T}{W},\qquad
        \Delta\frac{T}{W} = \frac{T}{W} - \frac{T}{W}^*\ (0 \text{ when } k^* = 0)

    (N lift rotors; k* = 0 when no rotor loss is sizable). Partials analytic.
    """

    def initialize(self):
        self.options.declare("n_lift", types=int, desc="number of lift rotors")

    def setup(self):
        self.add_input(LIFT_THRUST, val=np.nan, units="N", desc="max thrust of one lift rotor")
        self.add_input(MTOW, val=np.nan, units="kg", desc="maximum takeoff weight")
        self.add_input(_K, val=0.0, units=None, desc="lift thrust scale k* (0 if none)")
        for name, units, desc in (
            ("propeller:thrust:required", "N", "lift rotor max thrust that scale gives"),
            ("thrust_weight_ratio:required", None, "lift T/W that scale gives"),
            ("thrust_weight_ratio", None, "lift T/W of the design, N T_to / (MTOW g)"),
            (
                "thrust_weight_ratio:margin",
                None,
                "lift T/W − the T/W the sizable rotor losses need (0 if none): constrain ≥ 0",
            ),
        ):
            self.add_output(f"{FT}:hover:{name}", val=0.0, units=units, desc=desc)
        for name, wrt in (
            ("propeller:thrust:required", [LIFT_THRUST, _K]),
            ("thrust_weight_ratio:required", [LIFT_THRUST, MTOW, _K]),
            ("thrust_weight_ratio", [LIFT_THRUST, MTOW]),
            ("thrust_weight_ratio:margin", [LIFT_THRUST, MTOW, _K]),
        ):
            self.declare_partials(f"{FT}:hover:{name}", wrt)

    def _values(self, inputs):
        thrust, mass, k = (inputs[n][0] for n in (LIFT_THRUST, MTOW, _K))  # complex-step safe
        return thrust, mass, k, self.options["n_lift"] * thrust / (mass * G)

    def compute(self, inputs, outputs):
        thrust, _, k, tw = self._values(inputs)
        outputs[f"{FT}:hover:propeller:thrust:required"] = k * thrust
        outputs[f"{FT}:hover:thrust_weight_ratio:required"] = k * tw
        outputs[f"{FT}:hover:thrust_weight_ratio"] = tw
        outputs[f"{FT}:hover:thrust_weight_ratio:margin"] = tw - k * tw if k.real > 0 else 0.0

    def compute_partials(self, inputs, partials):
        thrust, mass, k, tw = self._values(inputs)
        dtw = {LIFT_THRUST: tw / thrust, MTOW: -tw / mass}
        out = f"{FT}:hover:"
        partials[out + "propeller:thrust:required", LIFT_THRUST] = k
        partials[out + "propeller:thrust:required", _K] = thrust
        partials[out + "thrust_weight_ratio:required", _K] = tw
        partials[out + "thrust_weight_ratio:margin", _K] = -tw if k > 0 else 0.0
        for name, d in dtw.items():
            partials[out + "thrust_weight_ratio", name] = d
            partials[out + "thrust_weight_ratio:required", name] = k * d
            partials[out + "thrust_weight_ratio:margin", name] = (1.0 - k) * d if k > 0 else 0.0


class CaseSummary(om.ExplicitComponent):
    r"""Counts over both conditions and the smallest margin ratio over every sizable case.

    .. math::

        \min_{j\ \text{sizable}} \frac{m_j}{\rho_{ref}} \quad (0 \text{ if none}),

    hover cases first, then cruise (ties: the first). A case is tolerated when the failed
    vehicle keeps α of a healthy authority that exists: ρ_ref > 0, m_j ≥ 0 and ρ_j > 0.
    Partials: the smallest ratio's is 1 on its own case (analytic); the counts are
    piecewise constant (none).
    """

    def initialize(self):
        self.options.declare("n_hover", types=int, desc="number of hover cases (lift-rotor losses)")
        self.options.declare("n_cruise", types=int, desc="number of cruise cases (surface locks)")

    def _conditions(self):
        opt = self.options
        return ("hover", "rotor_loss", opt["n_hover"]), ("cruise", "surface_lock", opt["n_cruise"])

    def setup(self):
        for tag, kind, n in self._conditions():
            self.add_input(f"{FT}:{tag}:reference_index", val=0.0, units=None, desc=f"ρ_ref in {tag}")
            for name, desc in (
                ("index", "index of every case"),
                ("margin", "index − α ρ_ref"),
                ("margin_ratio", "margin / ρ_ref"),
                ("sizable", "1 if resizing makes the case pass"),
            ):
                self.add_input(f"{FT}:{tag}:{kind}:{name}", val=np.zeros(n), units=None, desc=desc)
        for name, desc in (
            ("tolerated_count", "cases tolerated as designed"),
            ("sizable_count", "cases some resizing within k_cap tolerates"),
            ("case_count", "cases assessed"),
            (
                "margin_ratio:sizable_min",
                "smallest margin / ρ_ref over the sizable cases (0 if none): constrain ≥ 0",
            ),
        ):
            self.add_output(f"{FT}:{name}", val=0.0, units=None, desc=desc)
        for tag, kind, _ in self._conditions():
            self.declare_partials(f"{FT}:margin_ratio:sizable_min", f"{FT}:{tag}:{kind}:margin_ratio")

    def _sizable_ratios(self, inputs):
        """(condition, case) and ratio of every sizable case, hover first."""
        where, ratios = [], []
        for tag, kind, _ in self._conditions():
            sizable = inputs[f"{FT}:{tag}:{kind}:sizable"] > 0.5
            ratio = inputs[f"{FT}:{tag}:{kind}:margin_ratio"]
            where.extend((f"{FT}:{tag}:{kind}:margin_ratio", j) for j in np.flatnonzero(sizable))
            ratios.extend(ratio[sizable])
        return where, ratios

    def compute(self, inputs, outputs):
        tolerated = sizable = 0
        for tag, kind, _ in self._conditions():
            ref = float(inputs[f"{FT}:{tag}:reference_index"][0])
            index, margin = inputs[f"{FT}:{tag}:{kind}:index"], inputs[f"{FT}:{tag}:{kind}:margin"]
            tolerated += int(np.sum((margin >= 0.0) & (index > 0.0))) if ref > 0 else 0
            sizable += int(np.sum(inputs[f"{FT}:{tag}:{kind}:sizable"] > 0.5))
        _, ratios = self._sizable_ratios(inputs)
        outputs[f"{FT}:tolerated_count"] = tolerated
        outputs[f"{FT}:sizable_count"] = sizable
        outputs[f"{FT}:case_count"] = self.options["n_hover"] + self.options["n_cruise"]
        outputs[f"{FT}:margin_ratio:sizable_min"] = min(ratios) if ratios else 0.0

    def compute_partials(self, inputs, partials):
        where, ratios = self._sizable_ratios(inputs)
        for tag, kind, n in self._conditions():
            partials[f"{FT}:margin_ratio:sizable_min", f"{FT}:{tag}:{kind}:margin_ratio"] = np.zeros((1, n))
        if ratios:
            name, j = where[int(np.argmin(ratios))]
            partials[f"{FT}:margin_ratio:sizable_min", name][0, j] = 1.0


class HybridFaultTolerance(om.Group):
    """FAST-UAV hybrid VTOL + ftsizing: rotor losses in hover, surface locks in cruise (module doc).

    Options: ``spin_pattern``, ``alpha``, ``k_cap``, ``lock_deg``, ``index`` (hover) and
    ``cruise_index`` (default: XACAI, or ``index`` when that is a set index), and for
    ``required_set`` the options ``required_set`` (one set, or ``by_condition: {hover: ...,
    cruise: ...}``) and ``inertia`` (:mod:`ftsizing.plugin.fastuav.required_sets`); the boxes
    are in the module doc's table.
    """

    def initialize(self):
        HoverRotorLosses.initialize(self)
        self.options.declare(
            "cruise_index",
            default=None,
            allow_none=True,
            values=index_names("maximum", "gradient"),
            desc="cruise index (exact: 25-40 s a call, see the module doc); None: xacai, or the "
            "hover index when that is required_set",
        )

    def setup(self):
        opt = self.options
        keys = ("spin_pattern", "alpha", "k_cap", "lock_deg", "required_set", "inertia")
        common = {k: opt[k] for k in keys}
        hover, cruise = case_names(opt["spin_pattern"], opt["lock_deg"])
        n_lift = spins_from_pattern(opt["spin_pattern"]).size
        self.add_subsystem(
            "hover_air_density",
            IsaAirDensity(
                altitude_desc="takeoff altitude (hover density)",
                defaults=(0.0, np.nan),
                air_density=f"{FT}:hover:air_density",
                air_density_desc="ISA density at the takeoff altitude",
            ),
            promotes=["*"],
        )
        self.add_subsystem(
            "cruise_air_density",
            IsaAirDensity(
                altitude=CRUISE_ALTITUDE,
                altitude_desc="cruise altitude",
                defaults=(np.nan, np.nan),
                air_density=CRUISE_AIR_DENSITY,
                air_density_desc="ISA density at the cruise altitude",
            ),
            promotes=["*"],
        )
        self.add_subsystem("hover", HoverRotorLosses(**common, index=opt["index"]), promotes=["*"])
        cruise_index = opt["cruise_index"] or (opt["index"] if is_set_index(opt["index"]) else "xacai")
        self.add_subsystem("cruise", CruiseSurfaceLocks(**common, index=cruise_index), promotes=["*"])
        self.add_subsystem("thrust_requirement", HoverThrustRequirement(n_lift=n_lift), promotes=["*"])
        self.add_subsystem("summary", CaseSummary(n_hover=len(hover), n_cruise=len(cruise)), promotes=["*"])
