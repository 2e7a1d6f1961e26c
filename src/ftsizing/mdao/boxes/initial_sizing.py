"""XDSM box "initial effector sizing": MTOW, ratios, geometry, K_max → specifications.

For every effector group (sizing paper §VII.A, Table 2):

* a surface's initial area is a fixed share of its parent's area,
  S_i = r_f · S_parent;
* a rotor's initial max thrust shares its system's thrust-to-weight ratio,
  f_max,i = (T/W)_f · MTOW · g / n_f (forward 0.35, VTOL 1.25 in Table 2);
* rotor positions keep the initial layout's pattern scaled by the effector group's arms,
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

Local names (:meth:`InitialSizingComp.fastoad_names` gives their FAST-OAD names):
``mtow``, ``k_max`` and, per effector group ``<f>``, ``<f>:ratio``, ``<f>:x_arm`` /
``<f>:y_arm`` (``<f>:arm`` for a radial effector group), ``<f>:x`` / ``<f>:y``,
``<f>:initial_spec``, ``<f>:spec``; ``<parent>:area`` per parent surface.
"""

from __future__ import annotations

import numpy as np

from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, LocalNames
from ftsizing.mdao.disciplines.physics import initial_specifications
from ftsizing.mdao.variables import K_MAX, MTOW, by_group, group_desc
from ftsizing.model.layout import PARENT_AREA_KEY

__all__ = ["InitialEffectorSizing", "InitialSizingComp", "arm_local", "initial_specifications"]


def arm_local(f, axis: str) -> str:
    """Local name of the arm that scales effector group ``f``'s ``axis`` coordinates."""
    return f"{f.name}:arm" if f.radial else f"{f.name}:{axis}_arm"


def _parent_local(f) -> str:
    return f"{PARENT_AREA_KEY[f.parent]}:area"


class InitialSizingComp(LocalNames, om.ExplicitComponent):
    """Initial and fault-tolerant specifications of the effectors, local names.

    Options
    -------
    layout : Layout
        The effector groups.
    g : float
        Gravity, m/s**2.
    defaults : dict
        Initial values of the inputs by local name.

    Inputs: ``mtow`` (kg), ``k_max`` (m,), per surface effector group ``<f>:ratio`` and
    ``<parent>:area`` (m**2), per rotor effector group ``<f>:ratio`` (T/W) and, with
    positions, its arms (m). Outputs per effector group: ``<f>:initial_spec`` (K = 1),
    ``<f>:spec`` (K_max applied) and rotor positions ``<f>:x`` / ``<f>:y``.
    """

    def initialize(self):
        self.options.declare(
            "layout", recordable=False, desc="effector groups (ftsizing.model.layout.Layout)"
        )
        self.options.declare("g", default=9.81, types=float, desc="gravity, m/s**2")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"layout": su.layout, "g": float(su.vehicle.flight.g)}

    def fastoad_names(self, key=None):
        out = {"mtow": MTOW, "k_max": K_MAX}
        for f in self.options["layout"].groups:
            out[f"{f.name}:ratio"] = f.ratio_name
            if f.kind == "surface":
                out[_parent_local(f)] = f.parent_area_name
            for axis in ("x", "y") if f.has_position else ():
                out[arm_local(f, axis)] = f.arm_name(axis)
                out[f"{f.name}:{axis}"] = f.position_name(axis)
            out[f"{f.name}:initial_spec"] = f.initial_spec_name
            out[f"{f.name}:spec"] = f.spec_name
        return out

    def setup(self):
        layout = self.options["layout"]
        self.add_input("mtow", val=self.default("mtow", 1.0), units="kg", desc="maximum takeoff weight")
        self.add_input("k_max", val=np.ones(layout.m), units=None, desc="sizing factors K_max (eq 53)")
        self._values = {"mtow": MTOW}  # input -> the FAST-OAD name initial_specifications reads
        for f in layout.groups:
            tags = [by_group(f.name)]
            ratio = f"{f.name}:ratio"
            self.add_input(ratio, val=self.default(ratio, 1.0), units=None, desc=group_desc(f, "ratio"))
            self._values[ratio] = f.ratio_name
            parent = _parent_local(f) if f.kind == "surface" else None
            if parent is not None and parent not in self._values:
                self._values[parent] = f.parent_area_name
                self.add_input(
                    parent, val=self.default(parent, 1.0), units="m**2", desc=group_desc(f, "parent_area")
                )
            for axis in ("x", "y") if f.has_position else ():
                arm = arm_local(f, axis)
                if arm not in self._values:
                    self._values[arm] = f.arm_name(axis)
                    self.add_input(arm, val=self.default(arm, 1.0), units="m", desc=group_desc(f, "arm"))
                position = group_desc(f, "position")
                self.add_output(f"{f.name}:{axis}", val=np.zeros(f.size), units="m", tags=tags, desc=position)
            initial = group_desc(f, "initial_spec")
            self.add_output(
                f"{f.name}:initial_spec", val=np.ones(f.size), units=f.spec_units, tags=tags, desc=initial
            )
            spec = group_desc(f, "spec")
            self.add_output(f"{f.name}:spec", val=np.ones(f.size), units=f.spec_units, tags=tags, desc=spec)

    def setup_partials(self):
        for f in self.options["layout"].groups:
            ar = np.arange(f.size)
            cols = np.array(f.columns)
            wrt = [f"{f.name}:ratio", _parent_local(f) if f.kind == "surface" else "mtow"]
            for of in (f"{f.name}:initial_spec", f"{f.name}:spec"):
                self.declare_partials(of, wrt)
            self.declare_partials(f"{f.name}:spec", "k_max", rows=ar, cols=cols)
            for axis in ("x", "y") if f.has_position else ():
                self.declare_partials(
                    f"{f.name}:{axis}", arm_local(f, axis), val=getattr(f, f"pattern_{axis}").reshape(-1, 1)
                )

    def compute(self, inputs, outputs):
        layout = self.options["layout"]
        values = {name: inputs[local] for local, name in self._values.items()}
        spec, x, y = initial_specifications(layout, values, self.options["g"])
        K = inputs["k_max"]
        for f in layout.groups:
            cols = list(f.columns)
            outputs[f"{f.name}:initial_spec"] = spec[cols]
            outputs[f"{f.name}:spec"] = K[cols] * spec[cols]
            if f.has_position:
                outputs[f"{f.name}:x"] = x[cols]
                outputs[f"{f.name}:y"] = y[cols]

    def compute_partials(self, inputs, partials):
        g = self.options["g"]
        K = inputs["k_max"]
        mtow = inputs["mtow"][0]
        for f in self.options["layout"].groups:
            kf = K[list(f.columns)].reshape(-1, 1)
            ratio_name = f"{f.name}:ratio"
            ratio = inputs[ratio_name][0]
            if f.kind == "surface":  # S = r · S_parent
                other, base, d_other = _parent_local(f), inputs[_parent_local(f)][0], ratio
            else:  # f_max = (T/W) · MTOW · g / n
                other, base, d_other = "mtow", mtow * g / f.size, ratio * g / f.size
            initial, spec = f"{f.name}:initial_spec", f"{f.name}:spec"
            ones = np.ones((f.size, 1))
            partials[initial, ratio_name] = base * ones
            partials[initial, other] = d_other * ones
            partials[spec, ratio_name] = base * kf
            partials[spec, other] = d_other * kf
            partials[spec, "k_max"] = np.full(f.size, ratio * base)


class InitialEffectorSizing(FastoadNames):
    """:class:`InitialSizingComp` under its FAST-OAD names, built from the scenario."""

    box_class = InitialSizingComp
