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
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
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
    by_family,
    family_desc,
)

__all__ = ["EffectorMass", "MaximumTakeoffWeight", "effector_masses", "rotor_mass", "surface_mass"]


class EffectorMass(ScenarioOptions, om.ExplicitComponent):
    """Masses of the fault-tolerant effectors, per family and in total.

    The effectors are sized by K_max applied to the initial sizing (eq 49, 53):
    spec_i = k_i,max · initial_i, the value InitialEffectorSizing reports as
    ``area`` / ``max_thrust``. The product is taken here, from this iteration's
    K_max, so that the mass of a Gauss-Seidel pass belongs to the sizing factors
    of the same pass (K_max is relative to the initial sizing it was computed on;
    pairing it with the previous pass's would make the loop oscillate).

    Inputs: the families' ``initial_area`` / ``initial_max_thrust``,
    ``data:sizing:K_max`` and the reference data of the laws
    (``data:weight:propulsion:rotor:reference:*``, ``data:weight:flight_controls:*``).
    Outputs: per family
    ``data:weight:flight_controls:<family>:mass`` or
    ``data:weight:propulsion:<system>:rotor:mass`` (kg, one per effector) and
    ``data:weight:effectors:mass`` (kg).
    """

    def setup(self):
        su = self.su
        mm = su.mass_model
        for key, (name, units) in ROTOR_REF.items():
            if su.layout.rotors:
                self.add_input(name, val=mm["rotor"][key], units=units, desc=REFERENCE_DESC[key])
        for key, (name, units) in SURFACE_REF.items():
            if su.layout.surfaces:
                self.add_input(name, val=mm["surface"][key], units=units, desc=REFERENCE_DESC[key])
        self.add_input(K_MAX, val=np.ones(su.layout.m), units=None, desc="sizing factors K_max (eq 53)")
        for f in su.layout.families:
            initial = family_desc(f, "initial_spec")
            self.add_input(f.initial_spec_name, val=np.ones(f.size), units=f.spec_units, desc=initial)
            mass = family_desc(f, "mass")
            self.add_output(
                f.mass_name, val=np.zeros(f.size), units="kg", tags=[by_family(f.name)], desc=mass
            )
        self.add_output(EFFECTORS_MASS, val=0.0, units="kg", desc="total mass of the effectors")

    def setup_partials(self):
        for f in self.su.layout.families:
            ar = np.arange(f.size)
            refs = [n for n, _ in (ROTOR_REF if f.kind == "rotor" else SURFACE_REF).values()]
            self.declare_partials(f.mass_name, f.initial_spec_name, rows=ar, cols=ar)
            self.declare_partials(f.mass_name, K_MAX, rows=ar, cols=np.array(f.columns))
            self.declare_partials(f.mass_name, refs)
            self.declare_partials(EFFECTORS_MASS, [f.initial_spec_name, *refs])
        self.declare_partials(EFFECTORS_MASS, K_MAX)

    def _sized(self, inputs, f):
        return inputs[K_MAX][list(f.columns)] * inputs[f.initial_spec_name]

    def _refs(self, inputs, kind):
        table = ROTOR_REF if kind == "rotor" else SURFACE_REF
        return {k: inputs[name][0] for k, (name, _) in table.items()}

    def compute(self, inputs, outputs):
        total = 0.0
        for f in self.su.layout.families:
            law = surface_mass if f.kind == "surface" else rotor_mass
            mass, _ = law(self._sized(inputs, f), self._refs(inputs, f.kind))
            outputs[f.mass_name] = mass
            total = total + mass.sum()
        outputs[EFFECTORS_MASS] = total

    def compute_partials(self, inputs, partials):
        totals = {}
        dK = np.zeros((1, self.su.layout.m))
        for f in self.su.layout.families:
            refs = self._refs(inputs, f.kind)
            spec = self._sized(inputs, f)
            k = inputs[K_MAX][list(f.columns)]
            if f.kind == "surface":
                (_, dmass), dref, table = (
                    surface_mass(spec, refs),
                    surface_mass_reference_partials(spec, refs),
                    SURFACE_REF,
                )
            else:
                (_, dmass), dref, table = (
                    rotor_mass(spec, refs),
                    rotor_mass_reference_partials(spec, refs),
                    ROTOR_REF,
                )
            partials[f.mass_name, f.initial_spec_name] = dmass * k
            partials[EFFECTORS_MASS, f.initial_spec_name] = (dmass * k).reshape(1, -1)
            partials[f.mass_name, K_MAX] = dmass * inputs[f.initial_spec_name]
            dK[0, list(f.columns)] = dmass * inputs[f.initial_spec_name]
            for key, (name, _) in table.items():
                partials[f.mass_name, name] = dref[key].reshape(-1, 1)
                totals[name] = totals.get(name, 0.0) + dref[key].sum()
        for name, val in totals.items():
            partials[EFFECTORS_MASS, name] = val
        partials[EFFECTORS_MASS, K_MAX] = dK


class MaximumTakeoffWeight(ScenarioOptions, om.ExplicitComponent):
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
        Mass variable name -> its initial-design value m_k,0 (kg), summed in this
        order; default ``{data:weight:effectors:mass: 0}``.
    """

    def initialize(self):
        self._declare_scenario_options()
        self.options.declare(
            "terms",
            default=None,
            allow_none=True,
            types=dict,
            desc="mass variable name -> its initial-design value (kg); default: the effector masses",
        )

    def _terms(self) -> dict:
        terms = self.options["terms"]
        return {EFFECTORS_MASS: 0.0} if terms is None else dict(terms)

    def setup(self):
        su = self.su
        self.add_input(FIXED_MASS, val=su.calibration.fixed_mass, units="kg", desc="calibrated fixed mass")
        for name in self._terms():
            self.add_input(name, val=0.0, units="kg", desc="mass term of the MTOW")
        self.add_output(MTOW, val=su.design[MTOW], units="kg", desc="maximum takeoff weight")
        self.declare_partials(MTOW, [FIXED_MASS, *self._terms()], val=1.0)

    def compute(self, inputs, outputs):
        total = inputs[FIXED_MASS][0]
        for name, initial in self._terms().items():
            total = total + inputs[name][0]
            if initial:
                total = total - initial
        outputs[MTOW] = total
