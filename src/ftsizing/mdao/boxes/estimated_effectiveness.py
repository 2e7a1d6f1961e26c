"""XDSM box "control effectiveness" for a configuration: the derivatives follow the design.

When the loop's vehicle is a configuration model (``vehicle.design``, see
:mod:`ftsizing.model.configuration`), B_l and B_nl are not calibrated
coefficients times a physical basis (:mod:`ftsizing.mdao.boxes.effectiveness`) but the
textbook estimate of :mod:`ftsizing.model.estimation`, recomputed from the
connected inputs at every pass: wing and tail areas, spans, tail arms, taper
ratios, control-surface chord and span ratios, tail efficiency, the rotors'
initial max thrust (T/W × MTOW g / n) and positions, speed and density.

Names: the configuration's FAST-OAD inputs keep their names, which are the
loop's too (FAST-UAV's, :mod:`ftsizing.io.variables`): the wing area
``data:geometry:wing:surface`` sets the effectiveness, the ailerons' mass and the
drag, so that one variable moves all three.

:class:`SurfaceAreaRatios` gives the loop's ``<surface group>:area_ratio`` from
the same geometry (chord ratio × strip / parent area), so that the surfaces'
masses follow the chord and span ratios too.

Partials: complex step (the estimate is written complex-step safe).

Local names: ``speed``, ``density``, ``<f>:initial_spec``, ``<f>:x`` / ``<f>:y``,
``Bl``, ``Bnl``, ``lower``, ``upper`` (as :mod:`~ftsizing.mdao.boxes.effectiveness`),
``<f>:ratio`` (:class:`SurfaceAreaRatiosComp`) and, for each geometry input, its
loop name without the ``data:`` prefix (``geometry:wing:surface``).
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.units import si_units
from ftsizing.io.variables import (
    ARMS,
    BODY,
    ENVIRONMENT,
    FUSELAGE,
    LIFT_PROPELLER,
    POLAR_CD0,
    POLAR_OSWALD,
    PUSHER_PROPELLER,
    WEIGHT,
)
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import MODEL_NAMES, FastoadNames, LocalNames
from ftsizing.mdao.disciplines.physics import initial_specifications
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import BY_AXIS, BY_EFFECTOR, DENSITY, SPEED, group_desc
from ftsizing.model.design_inputs import VARIABLES

__all__ = [
    "EstimatedEffectiveness",
    "EstimatedEffectivenessComp",
    "SurfaceAreaRatios",
    "SurfaceAreaRatiosComp",
    "geometry_inputs",
]

#: Inputs that are not geometry of the effectiveness (the loop sets them otherwise).
_NOT_GEOMETRY = (
    *(f"{branch}:" for branch in (WEIGHT, ENVIRONMENT, FUSELAGE, BODY, ARMS)),
    POLAR_CD0,
    POLAR_OSWALD,
    f"{LIFT_PROPELLER}:thrust:",
    f"{PUSHER_PROPELLER}:thrust:",
)


def geometry_inputs(config) -> dict[str, tuple[str, float, str | None]]:
    """Configuration input → (loop variable name, initial value, OpenMDAO units).

    The loop's name is the configuration's (FAST-UAV's names, :mod:`ftsizing.io.variables`).
    """
    out = {}
    for name, value in config.inputs.items():
        if name.startswith(_NOT_GEOMETRY):
            continue
        out[name] = (name, value, si_units(VARIABLES[name][0]))
    return out


def _geometry_local(loop_name: str) -> str:
    """The local name of a geometry input: its loop name without ``data:``."""
    return loop_name.removeprefix("data:")


class _GeometryInputs(LocalNames, om.ExplicitComponent):
    """Declares the configuration's geometry inputs and reads them back by configuration name.

    Options: ``vehicle`` (a configuration model, ``vehicle.design``), ``layout`` and
    ``defaults``.
    """

    def initialize(self):
        self.options.declare("vehicle", recordable=False, desc="the vehicle, a configuration model")
        self.options.declare(
            "layout", recordable=False, desc="effector groups (ftsizing.model.layout.Layout)"
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"vehicle": su.vehicle, "layout": su.layout}

    def _geometry_names(self) -> dict[str, str]:
        config = self.options["vehicle"].design
        return {_geometry_local(loop): loop for loop, _, _ in geometry_inputs(config).values()}

    def _input(self, name, val, **kw):
        """``add_input``, remembering the initial value (for the partials' probe)."""
        self._initial[name] = val
        self.add_input(name, val=val, **kw)

    def _output(self, name, val, **kw):
        self._shapes[name] = np.shape(val)
        self.add_output(name, val=val, **kw)

    def _add_geometry(self):
        self._geometry = geometry_inputs(self.options["vehicle"].design)
        for loop_name, value, units in self._geometry.values():
            self._input(_geometry_local(loop_name), value, units=units, desc="configuration geometry")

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
        v = dict(self.options["vehicle"].design.inputs)
        for name, (loop_name, _, _) in self._geometry.items():
            v[name] = inputs[_geometry_local(loop_name)][0]
        return v


class EstimatedEffectivenessComp(_GeometryInputs):
    """B_l and B_nl on X Y Z L M N (eq 40-42) estimated from the design, and the input limits.

    Same outputs as :class:`~ftsizing.mdao.boxes.effectiveness.ControlEffectivenessComp`:
    ``Bl`` and ``Bnl`` (6, m), ``lower`` / ``upper`` (m,). Inputs: ``speed``,
    ``density``, the rotor effector groups' ``<f>:initial_spec`` and positions, and the
    configuration's geometry (:func:`geometry_inputs`).
    """

    @classmethod
    def from_setup(cls, su, c=0, **kwargs):
        box = super().from_setup(su, c, **kwargs)
        spec, x, y = initial_specifications(su.layout, su.design, su.vehicle.flight.g)
        for f in su.layout.rotors:
            cols = list(f.columns)
            box.options["defaults"][f"{f.name}:initial_spec"] = spec[cols]
            for axis, pos in (("x", x), ("y", y)) if f.has_position else ():
                box.options["defaults"][f"{f.name}:{axis}"] = pos[cols]
        return box

    def fastoad_names(self, key=None):
        out = {"speed": point_name(SPEED, key), "density": point_name(DENSITY, key)}
        for f in self.options["layout"].rotors:
            out[f"{f.name}:initial_spec"] = f.initial_spec_name
            for axis in ("x", "y") if f.has_position else ():
                out[f"{f.name}:{axis}"] = f.position_name(axis)
        out.update(self._geometry_names())
        out.update({k: point_name(MODEL_NAMES[k], key) for k in ("Bl", "Bnl", "lower", "upper")})
        return out

    def setup(self):
        veh, layout = self.options["vehicle"], self.options["layout"]
        m = layout.m
        self._initial, self._shapes = {}, {}
        self._input("speed", self.default("speed", veh.flight.u_b0), units="m/s", desc="flight speed")
        self._input(
            "density", self.default("density", veh.flight.air_density), units="kg/m**3", desc="air density"
        )
        for f in layout.rotors:
            self._input(
                f"{f.name}:initial_spec",
                self.default(f"{f.name}:initial_spec", np.ones(f.size)),
                units=f.spec_units,
                desc=group_desc(f, "initial_spec"),
            )
            for axis in ("x", "y") if f.has_position else ():
                self._input(
                    f"{f.name}:{axis}",
                    self.default(f"{f.name}:{axis}", np.zeros(f.size)),
                    units="m",
                    desc=group_desc(f, "position"),
                )
        self._add_geometry()
        self._output(
            "Bl",
            np.zeros((6, m)),
            tags=[BY_AXIS, BY_EFFECTOR],
            units=None,
            desc="linear effectiveness, rows X Y Z L M N",
        )
        self._output(
            "Bnl",
            np.zeros((6, m)),
            tags=[BY_AXIS, BY_EFFECTOR],
            units=None,
            desc="even-term effectiveness (|delta|)",
        )
        self.add_output("lower", val=veh.lower, tags=[BY_EFFECTOR], units=None, desc="input lower limits, SI")
        self.add_output("upper", val=veh.upper, tags=[BY_EFFECTOR], units=None, desc="input upper limits, SI")
        self._even = veh.design.even_masks

    def setup_partials(self):
        self._declare_cs_partials(["Bl", "Bnl"])

    def compute(self, inputs, outputs):
        veh = self.options["vehicle"]
        names = veh.names
        thrust, xy = {}, {}
        for f in self.options["layout"].rotors:
            for j, i in enumerate(f.columns):
                thrust[names[i]] = inputs[f"{f.name}:initial_spec"][j]
                if f.has_position:
                    xy[names[i]] = (inputs[f"{f.name}:x"][j], inputs[f"{f.name}:y"][j])
        B = veh.design.effectiveness(
            self._values(inputs),
            speed=inputs["speed"][0],
            density=inputs["density"][0],
            rotor_thrust=thrust,
            rotor_xy=xy,
        )
        outputs["Bl"] = np.where(self._even, 0.0, B)
        outputs["Bnl"] = np.where(self._even, B, 0.0)


class SurfaceAreaRatiosComp(_GeometryInputs):
    """``<f>:ratio``: one surface's area over its parent's, from the geometry, local names.

    The area is the chord ratio times the surface's strip of its lifting surface
    (:meth:`~ftsizing.model.configuration.Configuration.surface_areas`).
    """

    def fastoad_names(self, key=None):
        out = self._geometry_names()
        out.update({f"{f.name}:ratio": f.ratio_name for f in self.options["layout"].surfaces})
        return out

    def setup(self):
        self._initial, self._shapes = {}, {}
        self._add_geometry()
        for f in self.options["layout"].surfaces:
            self._output(
                f"{f.name}:ratio",
                np.array([self.default(f"{f.name}:ratio", 0.1)], dtype=float).reshape(-1)[:1],
                units=None,
                desc=f"area of one {f.name} over its lifting surface's",
            )

    def setup_partials(self):
        self._declare_cs_partials([f"{f.name}:ratio" for f in self.options["layout"].surfaces])

    def compute(self, inputs, outputs):
        veh = self.options["vehicle"]
        config = veh.design
        v = self._values(inputs)
        areas = config.surface_areas(v)
        for f in self.options["layout"].surfaces:
            first = veh.names[f.columns[0]]
            outputs[f"{f.name}:ratio"] = areas[first] / config.surface_parent_area(f.name, v)


class EstimatedEffectiveness(FastoadNames):
    """:class:`EstimatedEffectivenessComp` under its FAST-OAD names, built from the scenario."""

    box_class = EstimatedEffectivenessComp


class SurfaceAreaRatios(FastoadNames):
    """:class:`SurfaceAreaRatiosComp` under its FAST-OAD names, built from the scenario."""

    box_class = SurfaceAreaRatiosComp
