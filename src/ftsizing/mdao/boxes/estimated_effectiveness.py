"""XDSM box "control effectiveness" for a configuration: the derivatives follow the design.

When the loop's vehicle is a configuration model (``vehicle.design``, see
:mod:`ftsizing.model.configuration`), B_l and B_nl are not calibrated
coefficients times a physical basis (:mod:`ftsizing.mdao.boxes.effectiveness`) but the
textbook estimate of :mod:`ftsizing.model.estimation`, recomputed from the
connected inputs at every pass: wing and tail areas, spans, tail arms, taper
ratios, control-surface chord and span ratios, tail efficiency, the rotors'
initial max thrust (T/W × MTOW g / n) and positions, speed and density.

Names: the configuration's FAST-OAD inputs keep their names, except those the
loop already holds under its own (:data:`LOOP_NAMES`: the wing area is the
loop's ``data:geometry:wing:area``, which also sets the ailerons' mass and the
drag, so that one variable moves all three).

:class:`SurfaceAreaRatios` gives the loop's ``<surface family>:area_ratio`` from
the same geometry (chord ratio × strip / parent area), so that the surfaces'
masses follow the chord and span ratios too.

Partials: complex step (the estimate is written complex-step safe).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.disciplines.physics import initial_specifications
from ftsizing.mdao.variables import BL, BNL, BY_AXIS, BY_EFFECTOR, DENSITY, LOWER, SPEED, UPPER, family_desc
from ftsizing.model.design_inputs import VARIABLES

__all__ = ["LOOP_NAMES", "EstimatedEffectiveness", "SurfaceAreaRatios", "geometry_inputs"]

#: configuration input -> the loop's name for the same quantity.
LOOP_NAMES = {
    "data:geometry:wing:surface": "data:geometry:wing:area",
    "data:geometry:tail:horizontal:surface": "data:geometry:horizontal_tail:area",
    "data:geometry:tail:vertical:surface": "data:geometry:vertical_tail:area",
}
#: Inputs that are not geometry of the effectiveness (the loop sets them otherwise).
_NOT_GEOMETRY = (
    "data:weight:",
    "data:environment:",
    "data:aerodynamics:CD0",
    "data:aerodynamics:CDi:e",
    "data:geometry:fuselage:",
    "data:geometry:body:",
    "data:geometry:arms:",
    "data:propulsion:multirotor:propeller:thrust:",
    "data:propulsion:fixedwing:propeller:thrust:",
)
_OM_UNITS = {"length": "m", "area": "m**2", "force": "N", "torque": "N*m", "dimensionless": None}


def geometry_inputs(config) -> dict[str, tuple[str, float, str | None]]:
    """Configuration input → (loop variable name, initial value, OpenMDAO units)."""
    out = {}
    for name, value in config.inputs.items():
        if name.startswith(_NOT_GEOMETRY):
            continue
        out[name] = (LOOP_NAMES.get(name, name), value, _OM_UNITS[VARIABLES[name][0]])
    return out


class _GeometryInputs(ScenarioOptions, om.ExplicitComponent):
    """Declares the configuration's geometry inputs and reads them back by configuration name."""

    def _input(self, name, val, **kw):
        """``add_input``, remembering the initial value (for the partials' probe)."""
        self._initial[name] = val
        self.add_input(name, val=val, **kw)

    def _output(self, name, val, **kw):
        self._shapes[name] = np.shape(val)
        self.add_output(name, val=val, **kw)

    def _add_geometry(self):
        self._geometry = geometry_inputs(self.su.vehicle.design)
        for loop_name, value, units in self._geometry.values():
            self._input(loop_name, value, units=units, desc="configuration geometry")

    def _declare_cs_partials(self, outputs):
        """Complex-step partials for the (output, input) pairs the estimate connects.

        The pairs are found once, at setup, by a complex-step probe of every input
        at its initial value (a pair whose probe moves nothing is not declared).
        """
        base = {n: np.array(v, dtype=complex, ndmin=1) for n, v in self._initial.items()}
        out = {n: np.zeros(shape, dtype=complex) for n, shape in self._shapes.items() if n in outputs}
        for wrt, val in base.items():
            moved = set()
            for k in range(val.size):
                probe = {n: v.copy() for n, v in base.items()}
                probe[wrt].flat[k] += 1e-30j
                self.compute(probe, out)
                # derivative (imag / h) above round-off of the value (a ratio of two
                # areas that grow together moves by 1e-17 relative, not by 0)
                moved |= {
                    n
                    for n in outputs
                    if np.any(np.abs(out[n].imag) * 1e30 > 1e-12 * (1.0 + np.abs(out[n].real)))
                }
            for of in sorted(moved):
                self.declare_partials(of, wrt, method="cs")

    def _values(self, inputs) -> dict:
        v = dict(self.su.vehicle.design.inputs)
        for name, (loop_name, _, _) in self._geometry.items():
            v[name] = inputs[loop_name][0]
        return v


class EstimatedEffectiveness(_GeometryInputs):
    """B_l and B_nl on X Y Z L M N (eq 40-42) estimated from the design, and the input limits.

    Same outputs as :class:`~ftsizing.mdao.boxes.effectiveness.ControlEffectiveness`:
    ``data:control:effectiveness:linear`` and ``:even`` (6, m),
    ``data:control:limits:lower`` / ``upper`` (m,). Inputs: speed, density, the
    rotor families' ``initial_max_thrust`` and positions, and the configuration's
    geometry (:func:`geometry_inputs`).
    """

    def setup(self):
        su = self.su
        m = su.layout.m
        self._initial, self._shapes = {}, {}
        self._input(self.var(SPEED), su.design[self.var(SPEED)], units="m/s", desc="flight speed")
        self._input(self.var(DENSITY), su.design[self.var(DENSITY)], units="kg/m**3", desc="air density")
        spec, x, y = initial_specifications(su.layout, su.design, su.vehicle.flight.g)
        for f in su.layout.rotors:
            cols = list(f.columns)
            self._input(
                f.initial_spec_name, spec[cols], units=f.spec_units, desc=family_desc(f, "initial_spec")
            )
            for axis, pos in (("x", x), ("y", y)) if f.has_position else ():
                self._input(f.position_name(axis), pos[cols], units="m", desc=family_desc(f, "position"))
        self._add_geometry()
        self._output(
            self.var(BL),
            np.zeros((6, m)),
            tags=[BY_AXIS, BY_EFFECTOR],
            units=None,
            desc="linear effectiveness, rows X Y Z L M N",
        )
        self._output(
            self.var(BNL),
            np.zeros((6, m)),
            tags=[BY_AXIS, BY_EFFECTOR],
            units=None,
            desc="even-term effectiveness (|delta|)",
        )
        self.add_output(
            self.var(LOWER),
            val=su.vehicle.lower,
            tags=[BY_EFFECTOR],
            units=None,
            desc="input lower limits, SI",
        )
        self.add_output(
            self.var(UPPER),
            val=su.vehicle.upper,
            tags=[BY_EFFECTOR],
            units=None,
            desc="input upper limits, SI",
        )
        self._even = su.vehicle.design.even_masks

    def setup_partials(self):
        self._declare_cs_partials([self.var(BL), self.var(BNL)])

    def compute(self, inputs, outputs):
        su = self.su
        names = su.vehicle.names
        thrust, xy = {}, {}
        for f in su.layout.rotors:
            for j, i in enumerate(f.columns):
                thrust[names[i]] = inputs[f.initial_spec_name][j]
                if f.has_position:
                    xy[names[i]] = (inputs[f.position_name("x")][j], inputs[f.position_name("y")][j])
        B = su.vehicle.design.effectiveness(
            self._values(inputs),
            speed=inputs[self.var(SPEED)][0],
            density=inputs[self.var(DENSITY)][0],
            rotor_thrust=thrust,
            rotor_xy=xy,
        )
        outputs[self.var(BL)] = np.where(self._even, 0.0, B)
        outputs[self.var(BNL)] = np.where(self._even, B, 0.0)


class SurfaceAreaRatios(_GeometryInputs):
    """``<surface family>:area_ratio``: one surface's area over its parent's, from the geometry.

    The area is the chord ratio times the surface's strip of its lifting surface
    (:meth:`~ftsizing.model.configuration.Configuration.surface_areas`).
    """

    def setup(self):
        su = self.su
        self._initial, self._shapes = {}, {}
        self._add_geometry()
        for f in su.layout.surfaces:
            self._output(
                f.ratio_name,
                np.array([su.design[f.ratio_name]]),
                units=None,
                desc=f"area of one {f.name} over its lifting surface's",
            )

    def setup_partials(self):
        self._declare_cs_partials([f.ratio_name for f in self.su.layout.surfaces])

    def compute(self, inputs, outputs):
        su = self.su
        config = su.vehicle.design
        v = self._values(inputs)
        areas = config.surface_areas(v)
        for f in su.layout.surfaces:
            first = su.vehicle.names[f.columns[0]]
            outputs[f.ratio_name] = areas[first] / config.surface_parent_area(f.name, v)
