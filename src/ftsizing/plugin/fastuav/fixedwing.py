r"""FAST-UAV adapter, fixed wing: every control-surface lock in cruise.

Added to FAST-UAV's fixed-wing configuration (``configurations/fixedwing_mdo.yaml``) as
one block (``ftsizing.fastuav.fixedwing_fault_tolerance``), with no ``connections:`` and
no renaming. FAST-UAV's fixed wing shares the hybrid's geometry, drag polar, CoG, cruise
condition and pusher names (``fastuav==0.2.0b0``: ``models/geometry/geometry_fixedwing.py``,
``models/stability``, ``models/scenarios``, ``models/aerodynamics``), so the block reads
the inputs of the hybrid's cruise box (:mod:`ftsizing.plugin.fastuav.hybrid`'s table,
without the lift rotors): wing area, span, MAC and its leading edge, root and tip
chords; the tails' area, span, arm and taper; the CoG; the pusher's climb thrust and
torque; C_D0 and the Oswald factor; the MTOW; the cruise speed, altitude and ΔISA.
The control surfaces FAST-UAV does not size are ftsizing's ``data:`` inputs with the
hybrid's documented defaults (:data:`~ftsizing.plugin.fastuav.names.SURFACE_DEFAULTS`).

Cases: the lock of every control surface (two ailerons, a split elevator, the rudder)
at ± ``lock_deg`` (default full deflection) in cruise (axes X L M N, u0 the drag): the
condition FAST-UAV sizes a fixed wing's mission by. Index XACAI (eq 43) by default, as
for the hybrid's cruise (option ``cruise_index``); ρ_ref the healthy aircraft's. A lock
is sizable when the largest index over 1 ≤ K ≤ ``k_cap`` of the surviving surfaces
and pusher, the locked surface and its partner frozen, reaches α ρ_ref.

The block is a Group of small boxes, each with its own partials:

``cruise_air_density``
    :class:`~ftsizing.plugin.fastuav.atmosphere.IsaAirDensity`: cruise altitude with
    ΔISA → ISA density (analytic);
``cruise``
    :class:`FixedwingSurfaceLocks`: the hybrid's cruise box
    (:class:`~ftsizing.plugin.fastuav.conditions.CruiseSurfaceLocks`, analytic
    partials: the binding facet's XACAI gradient chained with the estimate's complex
    step) on a fixed-wing configuration, its names aliased to this block's (:data:`NAMES`);
``summary``
    :class:`LockSummary`: the counts (piecewise constant, no partials).

Constraint for an optimiser: ``data:fault_tolerance:fixedwing:cruise:margin_ratio:sizable_min``
≥ 0 (the worst margin / ρ_ref over the sizable locks).

Required set: with ``cruise_index: required_set`` the block measures λ of the option
``required_set`` (one set, or ``by_condition: {cruise: ...}``), on X L M N, converted with
FAST-UAV's ``data:weight:mtow`` (the cruise mass: FAST-UAV's fixed wing is electric, and its
cruise scenario flies the MTOW) and the ``inertia`` option (Ixx, Iyy, Izz, kg·m²), as
:mod:`ftsizing.plugin.fastuav.conditions` states; ρ_ref = 1 and the margins are λ − α.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.controllability.indices import index_names
from ftsizing.io.errors import InputError
from ftsizing.io.units import si_units
from ftsizing.io.variables import FT_FIXEDWING, INERTIA
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.design_inputs import VARIABLES
from ftsizing.model.failures import FailureCase
from ftsizing.plugin.fastuav.atmosphere import IsaAirDensity
from ftsizing.plugin.fastuav.conditions import CruiseSurfaceLocks
from ftsizing.plugin.fastuav.names import (
    CRUISE_AIR_DENSITY,
    CRUISE_ALTITUDE,
    FT_HYBRID,
    HYBRID_ALPHA,
    PUSHER_PROPELLER,
    SURFACE_DEFAULTS,
)
from ftsizing.plugin.fastuav.quadplane import SURFACES, airframe_placeholders, case_names
from ftsizing.plugin.fastuav.required_sets import declare_required_set_options

__all__ = [
    "FT",
    "NAMES",
    "FixedwingFaultTolerance",
    "FixedwingSurfaceLocks",
    "LockSummary",
    "fixedwing_configuration",
    "lock_names",
    "with_fixedwing_system",
]

#: Prefix of the variables ftsizing adds to a FAST-UAV fixed-wing design.
FT = FT_FIXEDWING
#: The cruise box's names (the hybrid's) → this block's, every name the block adds.
NAMES = {
    HYBRID_ALPHA: f"{FT}:requirement:alpha",
    CRUISE_AIR_DENSITY: f"{FT}:cruise:air_density",
    **{
        f"{FT_HYBRID}:cruise:{k}": f"{FT}:cruise:{k}"
        for k in (
            "reference_index",
            "surface_lock:index",
            "surface_lock:margin",
            "surface_lock:margin_ratio",
            "surface_lock:sizable",
            "margin_ratio:sizable_min",
        )
    },
}
#: The block in a FAST-UAV fixed-wing configuration's ``model:`` (at the end).
SYSTEM = {"fault_tolerance": {"id": "ftsizing.fastuav.fixedwing_fault_tolerance"}}


def lock_names(lock_deg: float = 25.0) -> list[str]:
    """The failure cases in output order: each surface of ``SURFACES`` locked at +, then −."""
    return case_names("NPNP", lock_deg)[1]


def fixedwing_configuration(lock_deg: float = 25.0):
    """The fixed-wing :class:`~ftsizing.model.configuration.Configuration` of FAST-UAV's fixed wing.

    Values are placeholders (every compute passes FAST-UAV's); the structure is fixed: the
    five surfaces of the hybrid (limits ± ``lock_deg``) and a pusher (spin +1), no lift rotor.
    """
    unit = {
        **airframe_placeholders(),
        f"{PUSHER_PROPELLER}:thrust:max": 40.0,
        f"{PUSHER_PROPELLER}:torque_to_thrust": 0.05,
        **SURFACE_DEFAULTS,
        # the authority indices do not use the inertia (only the rank test's A would)
        **{INERTIA[k]: 1.0 for k in ("Ixx", "Iyy", "Izz")},
    }
    surfaces = [
        {"name": n, "type": t, **({"side": side} if side else {}), "limits_deg": [-lock_deg, lock_deg]}
        for n, t, side in SURFACES
    ]
    data = {
        "configuration": "fixed_wing",
        "name": "fastuav_fixedwing_block",
        "inputs": {k: {"value": v, "units": si_units(VARIABLES[k][0]) or "-"} for k, v in unit.items()},
        "surfaces": surfaces,
        "rotors": [{"name": "pusher", "role": "forward", "spin": 1}],
        "conditions": [{"name": "cruise", "speed_m_s": 16.0}],
    }
    return configuration_from_data(data, source="ftsizing.plugin.fastuav.fixedwing")


class FixedwingSurfaceLocks(CruiseSurfaceLocks):
    """The hybrid's cruise surface-lock box on FAST-UAV's fixed wing (no lift rotors).

    Inputs and outputs as :class:`~ftsizing.plugin.fastuav.conditions.CruiseSurfaceLocks`
    (local names; :class:`FixedwingFaultTolerance` aliases them by :data:`NAMES`).
    """

    def _set_up_vehicle(self, condition_speed):
        lock = self.options["lock_deg"]
        if not 0.0 < lock <= 60.0:
            raise InputError(f"expected 0 < lock_deg <= 60 deg, got {lock}", field="lock_deg")
        self._config = fixedwing_configuration(lock)
        self._template = self._config.at(condition_speed).subset(self.effectors())
        self._cases = [FailureCase.parse(c).check(self._template) for c in lock_names(lock)]
        self._cache = (None, None)
        self._set_up_required_set()


class LockSummary(om.ExplicitComponent):
    """Counts of the locks: assessed, tolerated as designed (ρ_ref > 0, m ≥ 0, ρ > 0), sizable.

    Piecewise constant in the inputs: no partials.
    """

    def initialize(self):
        self.options.declare("n_cases", types=int, desc="number of surface locks")

    def setup(self):
        n = self.options["n_cases"]
        self.add_input(f"{FT}:cruise:reference_index", val=0.0, units=None, desc="ρ_ref in cruise")
        for name, desc in (("index", "index"), ("margin", "index − α ρ_ref"), ("sizable", "1 if sizable")):
            self.add_input(f"{FT}:cruise:surface_lock:{name}", val=np.zeros(n), units=None, desc=desc)
        for name, desc in (
            ("case_count", "surface locks assessed"),
            ("tolerated_count", "surface locks tolerated as designed"),
            ("sizable_count", "surface locks some resizing within k_cap tolerates"),
        ):
            self.add_output(f"{FT}:{name}", val=0.0, units=None, desc=desc)

    def compute(self, inputs, outputs):
        ref = float(inputs[f"{FT}:cruise:reference_index"][0])
        index, margin = inputs[f"{FT}:cruise:surface_lock:index"], inputs[f"{FT}:cruise:surface_lock:margin"]
        outputs[f"{FT}:case_count"] = self.options["n_cases"]
        outputs[f"{FT}:tolerated_count"] = int(np.sum((margin >= 0.0) & (index > 0.0))) if ref > 0 else 0
        outputs[f"{FT}:sizable_count"] = int(np.sum(inputs[f"{FT}:cruise:surface_lock:sizable"] > 0.5))


class FixedwingFaultTolerance(om.Group):
    """FAST-UAV fixed wing + ftsizing: every control-surface lock in cruise (module doc).

    Options: ``alpha``, ``k_cap``, ``lock_deg``, ``cruise_index``, and ``required_set`` and
    ``inertia`` for ``cruise_index='required_set'``
    (:mod:`ftsizing.plugin.fastuav.required_sets`).
    """

    def initialize(self):
        self.options.declare("alpha", default=0.25, types=float, desc="default required fraction of ρ_ref")
        self.options.declare("k_cap", default=3.0, types=float, desc="largest sizing factor for 'sizable'")
        self.options.declare("lock_deg", default=25.0, types=float, desc="lock deflection and limit, deg")
        self.options.declare(
            "cruise_index",
            default="xacai",
            values=index_names("maximum", "gradient"),
            desc="cruise index (exact: tens of seconds a call; required_set: with the option required_set)",
        )
        declare_required_set_options(self.options)

    def setup(self):
        opt = self.options
        self.add_subsystem(
            "cruise_air_density",
            IsaAirDensity(
                altitude=CRUISE_ALTITUDE,
                altitude_desc="cruise altitude",
                defaults=(np.nan, np.nan),
                air_density=NAMES[CRUISE_AIR_DENSITY],
                air_density_desc="ISA density at the cruise altitude",
            ),
            promotes=["*"],
        )
        keys = ("alpha", "k_cap", "lock_deg", "required_set", "inertia")
        box = FixedwingSurfaceLocks(**{k: opt[k] for k in keys}, index=opt["cruise_index"])
        inputs = [(k, v) for k, v in NAMES.items() if k in (HYBRID_ALPHA, CRUISE_AIR_DENSITY)]
        outputs = [(k, v) for k, v in NAMES.items() if (k, v) not in inputs]
        self.add_subsystem("cruise", box, promotes_inputs=[*inputs, "*"], promotes_outputs=outputs)
        self.add_subsystem("summary", LockSummary(n_cases=len(lock_names(opt["lock_deg"]))), promotes=["*"])


def with_fixedwing_system(conf: dict, **block_options) -> dict:
    """A FAST-UAV fixed-wing configuration (a dict) with the block at the end of its ``model:``.

    Parameters
    ----------
    conf : dict
        A FAST-UAV fixed-wing configuration (``fixedwing_mdo.yaml`` read as a dict).
    **block_options
        Options of the block (``alpha``, ``lock_deg``...).

    Returns
    -------
    dict
    """
    model = {k: v for k, v in conf["model"].items() if k not in SYSTEM}
    model["fault_tolerance"] = {**SYSTEM["fault_tolerance"], **block_options}
    return {**conf, "model": model}
