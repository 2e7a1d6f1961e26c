"""The control surfaces FAST-UAV does not size: their area and mass, in FAST-UAV's MTOW."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.plugin.fastuav.names import (
    FASTUAV_INPUTS,
    HORIZONTAL_TAIL,
    MISC_MASS,
    OTHER_MISC,
    SERVO_MASS,
    SURFACE_AREAL_MASS,
    SURFACE_DEFAULTS,
    VERTICAL_TAIL,
    WING,
)
from ftsizing.plugin.fastuav.names import FT_HYBRID as FT
from ftsizing.plugin.fastuav.quadplane import SURFACES, hybrid_configuration

__all__ = ["ControlSurfacesMass"]


class ControlSurfacesMass(om.ExplicitComponent):
    r"""The control surfaces FAST-UAV does not size: their area and mass, in FAST-UAV's misc mass.

    .. math::

        S_{cs} = \sum_s (c_f/c)_s \int_{\eta_i b}^{\eta_o b} c\,dy,\qquad
        m_{cs} = n_s\,m_{servo} + \sigma_{hinge} S_{cs}

    (each surface's strip of its trapezoidal wing or tail,
    :func:`~ftsizing.model.estimation.strip_integrals`; five surfaces). The surfaces' skin
    is already in FAST-UAV's wing and tail masses (area × areal density), so only the
    servos (55 g each, assumed) and hinges and reinforcement (0.5 kg/m², assumed) are
    added. FAST-UAV's MTOW sums ``data:weight:misc:mass`` (its input for non-modelled
    parts); this system writes it, as the surfaces' mass plus
    ``data:fault_tolerance:hybrid:misc:mass:other`` (the rest of the user's misc mass), and
    must come before FAST-UAV's ``mtow`` system: FAST-UAV's solver makes one pass (its first
    residuals are NaN), so the MTOW sees only what was computed before it.

    Drag: FAST-UAV's CD0 is the sum of its wing, tail and fuselage outputs, with no input a
    system could add to without renaming; the profile drag of the surfaces' area is in
    those already, and a deflected surface's drag (Raymer's plain-flap law, zero below
    10°) is in the cruise cases' even terms (eq 33), not in FAST-UAV's cruise CD0.

    Partials: complex step.
    """

    def setup(self):
        for name in (
            f"{WING}:surface",
            f"{WING}:span",
            f"{WING}:root:chord",
            f"{WING}:tip:chord",
            *(f"{t}:{k}" for t in (HORIZONTAL_TAIL, VERTICAL_TAIL) for k in ("surface", "span", "lambda")),
        ):
            units, desc = FASTUAV_INPUTS[name]
            self.add_input(name, val=np.nan, units=units, desc=desc)
        for name, value in SURFACE_DEFAULTS.items():
            if ":span_ratio:" in name or name.endswith("chord_ratio"):
                self.add_input(
                    name, val=value, units=None, desc="(ftsizing) control surface, default assumed"
                )
        self.add_input(SERVO_MASS, val=0.055, units="kg", desc="servo mass per control surface (assumed)")
        self.add_input(
            SURFACE_AREAL_MASS,
            val=0.5,
            units="kg/m**2",
            desc="hinge and reinforcement mass per m² of control surface (assumed)",
        )
        self.add_input(OTHER_MISC, val=0.0, units="kg", desc="the rest of FAST-UAV's misc mass")
        self.add_output(
            f"{FT}:control_surfaces:area", val=0.0, units="m**2", desc="area of the five control surfaces"
        )
        self.add_output(
            f"{FT}:control_surfaces:mass",
            val=0.0,
            units="kg",
            desc="servos, hinges and reinforcement of the control surfaces",
        )
        self.add_output(
            MISC_MASS, val=0.0, units="kg", desc="miscellaneous mass: control surfaces (ftsizing) + other"
        )
        self._config = hybrid_configuration(np.array([-1.0, 1.0, -1.0, 1.0]))  # NPNP: spins do not matter
        self.declare_partials("*", "*", method="cs")

    def compute(self, inputs, outputs):
        x = {k: inputs[k][0] for k in inputs}
        v = dict(x)
        v[f"{WING}:lambda"] = x[f"{WING}:tip:chord"] / x[f"{WING}:root:chord"]
        areas = self._config.surface_areas(v)
        area = sum(areas[s] for s, _, _ in SURFACES)
        mass = len(SURFACES) * x[SERVO_MASS] + x[SURFACE_AREAL_MASS] * area
        outputs[f"{FT}:control_surfaces:area"] = area
        outputs[f"{FT}:control_surfaces:mass"] = mass
        outputs[MISC_MASS] = mass + x[OTHER_MISC]
