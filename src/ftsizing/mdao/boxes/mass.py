"""XDSM box "effector masses" and the MTOW they feed back.

Scaling laws (Budinger, Reysset, Ochotorena, Delbecq, "Scaling laws and
similarity models for the preliminary design of multirotor drones", Aerospace
Science and Technology 98, 105658, 2020; the same laws are FAST-UAV's
estimation models):

* propeller mass ∝ D³ (geometric similarity);
* motor mass ∝ T^(3/3.5), T its torque;
* ESC mass ∝ P, its power.

A rotor of max thrust f scales from a reference unit (f_ref; propeller, motor
and ESC masses) with a geometrically similar propeller at fixed C_T, C_Q and
fixed tip speed (n·D constant, the usual tip-Mach limit): f = C_T ρ n² D⁴ ∝ D²,
so D ∝ f^½, the torque Q = C_Q ρ n² D⁵ ∝ f^(3/2) and the power 2πnQ ∝ f:

    m_rotor(f) = m_prop (f/f_ref)^(3/2) + m_mot (f/f_ref)^(9/7) + m_esc (f/f_ref).

A control surface of area S weighs σ·S (panel of areal density σ) plus its
servo. The servo holds the hinge moment q·S·c̄·C_h ∝ S^(3/2) (c̄ ∝ √S) and, being
a motor and gearbox, scales like a motor on its torque (Budinger, Liscouët,
Hospital, Maré, "Estimation models for the preliminary design of
electromechanical actuators", Proc. IMechE Part G 226(3), 2012):

    m_surface(S) = σ S + m_servo (S/S_ref)^(9/7).

MTOW = fixed mass + Σ effector masses; the fixed mass (structure, battery,
avionics, payload) is calibrated so that the initial design weighs the
vehicle's mass. All laws are smooth power laws: partials are analytic.

Local names: ``k_max``, ``<f>:initial_spec``, the laws' references
``rotor:<key>`` / ``surface:<key>`` (keys of the ``mass_model``), outputs
``<f>:mass`` and ``effectors_mass`` (:class:`EffectorMassComp`); ``fixed_mass``,
``term_<i>``, ``mtow`` (:class:`MaximumTakeoffWeightComp`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, LocalNames
from ftsizing.mdao.disciplines.physics import (
    effector_masses,
    rotor_mass,
    rotor_mass_reference_partials,
    surface_mass,
    surface_mass_reference_partials,
)
from ftsizing.mdao.variables import (
    EFFECTORS_MASS,
    FIXED_MASS,
    K_MAX,
    MTOW,
    REFERENCE_DESC,
    ROTOR_REF,
    SURFACE_REF,
    by_group,
    group_desc,
)

__all__ = [
    "EffectorMass",
    "EffectorMassComp",
    "MaximumTakeoffWeight",
    "MaximumTakeoffWeightComp",
    "effector_masses",
    "rotor_mass",
    "surface_mass",
]

#: Kind of effector -> (local prefix of its reference inputs, its reference table).
_REFERENCES = {"rotor": ROTOR_REF, "surface": SURFACE_REF}


class EffectorMassComp(LocalNames, om.ExplicitComponent):
    """Masses of the fault-tolerant effectors, per effector group and in total, local names.

    The effectors are sized by K_max applied to the initial sizing (eq 49, 53):
    spec_i = k_i,max · initial_i, the value the initial sizing reports as
    ``<f>:spec``. The product is taken here, from this iteration's K_max, so that
    the mass of a Gauss-Seidel pass belongs to the sizing factors of the same pass
    (K_max is relative to the initial sizing it was computed on; pairing it with
    the previous pass's would make the loop oscillate).

    Options
    -------
    layout : Layout
        The effector groups.
    mass_model : dict
        The scenario's ``mdao.mass_model``: initial values of the laws' references.
    defaults : dict
        Initial values of the inputs by local name.

    Inputs: ``k_max``, the effector groups' ``<f>:initial_spec`` and the references
    ``rotor:<key>`` / ``surface:<key>``. Outputs: ``<f>:mass`` (kg, one per
    effector) and ``effectors_mass`` (kg).
    """

    def initialize(self):
        self.options.declare(
            "layout", recordable=False, desc="effector groups (ftsizing.model.layout.Layout)"
        )
        self.options.declare(
            "mass_model", default={}, types=dict, desc="initial values of the scaling laws' references"
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"layout": su.layout, "mass_model": su.mass_model}

    def _kinds(self):
        layout = self.options["layout"]
        return [k for k, present in (("rotor", layout.rotors), ("surface", layout.surfaces)) if present]

    def fastoad_names(self, key=None):
        out = {f"{kind}:{k}": name for kind in self._kinds() for k, (name, _) in _REFERENCES[kind].items()}
        out["k_max"] = K_MAX
        for f in self.options["layout"].groups:
            out[f"{f.name}:initial_spec"] = f.initial_spec_name
            out[f"{f.name}:mass"] = f.mass_name
        out["effectors_mass"] = EFFECTORS_MASS
        return out

    def setup(self):
        layout, mm = self.options["layout"], self.options["mass_model"]
        for kind in self._kinds():
            for key, (_, units) in _REFERENCES[kind].items():
                val = (mm.get(kind) or {}).get(key, 1.0)
                self.add_input(f"{kind}:{key}", val=val, units=units, desc=REFERENCE_DESC[key])
        self.add_input("k_max", val=np.ones(layout.m), units=None, desc="sizing factors K_max (eq 53)")
        for f in layout.groups:
            initial = group_desc(f, "initial_spec")
            self.add_input(f"{f.name}:initial_spec", val=np.ones(f.size), units=f.spec_units, desc=initial)
            mass = group_desc(f, "mass")
            self.add_output(
                f"{f.name}:mass", val=np.zeros(f.size), units="kg", tags=[by_group(f.name)], desc=mass
            )
        self.add_output("effectors_mass", val=0.0, units="kg", desc="total mass of the effectors")

    def setup_partials(self):
        for f in self.options["layout"].groups:
            ar = np.arange(f.size)
            refs = [f"{f.kind}:{k}" for k in _REFERENCES[f.kind]]
            mass, initial = f"{f.name}:mass", f"{f.name}:initial_spec"
            self.declare_partials(mass, initial, rows=ar, cols=ar)
            self.declare_partials(mass, "k_max", rows=ar, cols=np.array(f.columns))
            self.declare_partials(mass, refs)
            self.declare_partials("effectors_mass", [initial, *refs])
        self.declare_partials("effectors_mass", "k_max")

    def _sized(self, inputs, f):
        return inputs["k_max"][list(f.columns)] * inputs[f"{f.name}:initial_spec"]

    def _refs(self, inputs, kind):
        return {k: inputs[f"{kind}:{k}"][0] for k in _REFERENCES[kind]}

    def compute(self, inputs, outputs):
        total = 0.0
        for f in self.options["layout"].groups:
            law = surface_mass if f.kind == "surface" else rotor_mass
            mass, _ = law(self._sized(inputs, f), self._refs(inputs, f.kind))
            outputs[f"{f.name}:mass"] = mass
            total = total + mass.sum()
        outputs["effectors_mass"] = total

    def compute_partials(self, inputs, partials):
        totals = {}
        dK = np.zeros((1, self.options["layout"].m))
        for f in self.options["layout"].groups:
            refs = self._refs(inputs, f.kind)
            spec = self._sized(inputs, f)
            k = inputs["k_max"][list(f.columns)]
            if f.kind == "surface":
                (_, dmass), dref = surface_mass(spec, refs), surface_mass_reference_partials(spec, refs)
            else:
                (_, dmass), dref = rotor_mass(spec, refs), rotor_mass_reference_partials(spec, refs)
            mass, initial = f"{f.name}:mass", f"{f.name}:initial_spec"
            partials[mass, initial] = dmass * k
            partials["effectors_mass", initial] = (dmass * k).reshape(1, -1)
            partials[mass, "k_max"] = dmass * inputs[initial]
            dK[0, list(f.columns)] = dmass * inputs[initial]
            for key in _REFERENCES[f.kind]:
                name = f"{f.kind}:{key}"
                partials[mass, name] = dref[key].reshape(-1, 1)
                totals[name] = totals.get(name, 0.0) + dref[key].sum()
        for name, val in totals.items():
            partials["effectors_mass", name] = val
        partials["effectors_mass", "k_max"] = dK


class MaximumTakeoffWeightComp(LocalNames, om.ExplicitComponent):
    r"""The MTOW closure: the fixed mass plus every mass term's change from the initial design.

    .. math::
        \mathrm{MTOW} = m_\mathrm{fixed} + \sum_k \left(m_k - m_{k,0}\right)

    The calibrated fixed mass (:func:`~ftsizing.mdao.disciplines.calibration.calibrate`)
    already holds each term's initial value m_k,0, so only its change is added. The
    loop of Fig. 2 has one term, the effector masses (m_0 = 0: the fixed mass is
    the vehicle's mass less its initial effectors); the constraint form adds the
    arms, the tail structure and the battery (:mod:`~ftsizing.mdao.boxes.arm_structure`).

    Options
    -------
    terms : dict, optional
        FAST-OAD name of each mass term -> its initial-design value m_k,0 (kg), summed
        in this order (local names ``term_0``, ``term_1``, ...); default
        ``{data:weight:effectors:mass: 0}``.
    fixed_mass : float
        Initial value of the input ``fixed_mass`` (the calibration's), kg.
    defaults : dict
        Initial values of the inputs by local name (``mtow``: the initial guess).
    """

    def initialize(self):
        self.options.declare(
            "terms",
            default=None,
            allow_none=True,
            types=dict,
            desc="mass variable name -> its initial-design value (kg); default: the effector masses",
        )
        self.options.declare("fixed_mass", default=0.0, types=float, desc="calibrated fixed mass, kg")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"fixed_mass": float(su.calibration.fixed_mass)}

    def _terms(self) -> dict:
        terms = self.options["terms"]
        return {EFFECTORS_MASS: 0.0} if terms is None else dict(terms)

    def fastoad_names(self, key=None):
        out = {"fixed_mass": FIXED_MASS}
        out.update({f"term_{i}": name for i, name in enumerate(self._terms())})
        out["mtow"] = MTOW
        return out

    def setup(self):
        self.add_input("fixed_mass", val=self.options["fixed_mass"], units="kg", desc="calibrated fixed mass")
        self._initial = []
        for i, initial in enumerate(self._terms().values()):
            self.add_input(f"term_{i}", val=0.0, units="kg", desc="mass term of the MTOW")
            self._initial.append(initial)
        self.add_output("mtow", val=self.default("mtow", 1.0), units="kg", desc="maximum takeoff weight")
        self.declare_partials(
            "mtow", ["fixed_mass", *(f"term_{i}" for i in range(len(self._initial)))], val=1.0
        )

    def compute(self, inputs, outputs):
        total = inputs["fixed_mass"][0]
        for i, initial in enumerate(self._initial):
            total = total + inputs[f"term_{i}"][0]
            if initial:
                total = total - initial
        outputs["mtow"] = total


class EffectorMass(FastoadNames):
    """:class:`EffectorMassComp` under its FAST-OAD names, built from the scenario."""

    box_class = EffectorMassComp


class MaximumTakeoffWeight(FastoadNames):
    """:class:`MaximumTakeoffWeightComp` under its FAST-OAD names, built from the scenario."""

    box_class = MaximumTakeoffWeightComp
