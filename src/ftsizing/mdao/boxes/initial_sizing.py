"""XDSM box "initial effector sizing": MTOW, ratios, geometry, K_max → specifications.

For every family of effectors (sizing paper §VII.A, Table 2):

* a surface's initial area is a fixed share of its parent's area,
  S_i = r_f · S_parent;
* a rotor's initial max thrust shares its system's thrust-to-weight ratio,
  f_max,i = (T/W)_f · MTOW · g / n_f (forward 0.35, VTOL 1.25 in Table 2);
* rotor positions keep the initial layout's pattern scaled by the family's arms,
  x_i = x_arm · p_x,i (the paper puts the VTOL rotors at ±2 MAC and at the
  middle of each half-wing); a multirotor's rotors move radially with one arm
  length, (x_i, y_i) = L_arm · (r_i / r_max) (cos ψ_i, sin ψ_i)
  (``data:geometry:arms:length``, FAST-UAV's name).

The sized specification applies the fault-tolerant sizing factors,
``spec = K_max · initial`` (eq 49-50, 53: effectiveness is proportional to the
area of a surface, eq 37, and to the max thrust of a rotor, eq 34-36). In the
loop it is reported with the K_max of the previous Gauss-Seidel pass;
:class:`~ftsizing.mdao.boxes.mass.EffectorMass` forms the same product from the
current pass's K_max, and at convergence the two agree.
Every output is smooth in every input: partials are analytic.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.disciplines.physics import initial_specifications
from ftsizing.mdao.variables import K_MAX, MTOW, by_family, family_desc

__all__ = ["InitialEffectorSizing", "initial_specifications"]


class InitialEffectorSizing(ScenarioOptions, om.ExplicitComponent):
    """Initial and fault-tolerant specifications of the effectors.

    Inputs: ``data:weight:aircraft:MTOW`` (kg), per surface family
    ``<prefix>:area_ratio`` and ``<parent>:area`` (m**2), per rotor family
    ``<system>:thrust_to_weight`` and, with positions, ``<geometry>:x_arm`` /
    ``y_arm`` (m); ``data:sizing:K_max`` (m,).

    Outputs per family: ``<prefix>:initial_area`` / ``initial_max_thrust`` (K = 1),
    ``<prefix>:area`` / ``max_thrust`` (K_max applied) and rotor positions
    ``<geometry>:x`` / ``y``.
    """

    def setup(self):
        su = self.su
        d = su.design
        self.add_input(MTOW, val=d[MTOW], units="kg", desc="maximum takeoff weight")
        self.add_input(K_MAX, val=np.ones(su.layout.m), units=None, desc="sizing factors K_max (eq 53)")
        parents = set()
        for f in su.layout.families:
            tags = [by_family(f.name)]
            self.add_input(f.ratio_name, val=d[f.ratio_name], units=None, desc=family_desc(f, "ratio"))
            if f.kind == "surface" and f.parent_area_name not in parents:
                parents.add(f.parent_area_name)
                self.add_input(
                    f.parent_area_name,
                    val=d[f.parent_area_name],
                    units="m**2",
                    desc=family_desc(f, "parent_area"),
                )
            for arm in f.arm_names:
                self.add_input(arm, val=d[arm], units="m", desc=family_desc(f, "arm"))
            for axis in ("x", "y") if f.has_position else ():
                position = family_desc(f, "position")
                self.add_output(
                    f.position_name(axis), val=np.zeros(f.size), units="m", tags=tags, desc=position
                )
            initial = family_desc(f, "initial_spec")
            self.add_output(
                f.initial_spec_name, val=np.ones(f.size), units=f.spec_units, tags=tags, desc=initial
            )
            spec = family_desc(f, "spec")
            self.add_output(f.spec_name, val=np.ones(f.size), units=f.spec_units, tags=tags, desc=spec)

    def setup_partials(self):
        for f in self.su.layout.families:
            ar = np.arange(f.size)
            cols = np.array(f.columns)
            wrt = [f.ratio_name, f.parent_area_name if f.kind == "surface" else MTOW]
            for of in (f.initial_spec_name, f.spec_name):
                self.declare_partials(of, wrt)
            self.declare_partials(f.spec_name, K_MAX, rows=ar, cols=cols)
            for axis in ("x", "y") if f.has_position else ():
                self.declare_partials(
                    f.position_name(axis), f.arm_name(axis), val=getattr(f, f"pattern_{axis}").reshape(-1, 1)
                )

    def compute(self, inputs, outputs):
        su = self.su
        spec, x, y = initial_specifications(su.layout, inputs, su.vehicle.flight.g)
        K = inputs[K_MAX]
        for f in su.layout.families:
            cols = list(f.columns)
            outputs[f.initial_spec_name] = spec[cols]
            outputs[f.spec_name] = K[cols] * spec[cols]
            if f.has_position:
                outputs[f.position_name("x")] = x[cols]
                outputs[f.position_name("y")] = y[cols]

    def compute_partials(self, inputs, partials):
        su = self.su
        g = su.vehicle.flight.g
        K = inputs[K_MAX]
        mtow = inputs[MTOW][0]
        for f in su.layout.families:
            kf = K[list(f.columns)].reshape(-1, 1)
            ratio = inputs[f.ratio_name][0]
            if f.kind == "surface":  # S = r · S_parent
                other_name, base, d_other = f.parent_area_name, inputs[f.parent_area_name][0], ratio
            else:  # f_max = (T/W) · MTOW · g / n
                other_name, base, d_other = MTOW, mtow * g / f.size, ratio * g / f.size
            ones = np.ones((f.size, 1))
            partials[f.initial_spec_name, f.ratio_name] = base * ones
            partials[f.initial_spec_name, other_name] = d_other * ones
            partials[f.spec_name, f.ratio_name] = base * kf
            partials[f.spec_name, other_name] = d_other * kf
            partials[f.spec_name, K_MAX] = np.full(f.size, ratio * base)
