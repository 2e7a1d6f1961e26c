"""XDSM box "nominal trim": mass and flight condition → u0 (eq 11) and δ0.

In hover (a condition of speed 0) u0 is the weight instead, and no wing enters
(:class:`NominalTrim`).

The effort the effectors must hold in steady level cruise is the airframe drag
on X (the sizing paper's u0 = [D, 0, 0, 0], eq 11 and its supplemental script).
The mass reaches it through the **induced drag** of the lift that balances the
weight (classical drag polar, e.g. Anderson, *Aircraft Performance and Design*,
1999, §2.9):

    C_L = m g / (q S),   C_D = C_D0 + C_L² / (π e A),   A = b² / S,
    D = q S C_D = q S C_D0 + (m g)² / (q π e b²),      q = ½ ρ v².

C_D0 is calibrated once (:func:`~ftsizing.mdao.disciplines.calibration.calibrate`) so that the
initial design gives the vehicle's u0 exactly; a heavier design then needs more
thrust from the forward rotor at trim, which is the mass feedback on the
controllability side of the loop. The trimmed nominal inputs δ0 (eq 48, exact,
:func:`ftsizing.controllability.trim.trim`) are reported beside u0.

Partials: u0, C_L and D are smooth (analytic); δ0 is the solution of a
non-smooth allocation (|δ| terms, active bounds): finite differences, declared.
"""

from __future__ import annotations

import math

import numpy as np
import openmdao.api as om

from ftsizing.controllability.trim import trim
from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.disciplines.physics import cruise_drag, induced_drag_coefficient
from ftsizing.mdao.variables import (
    AREA,
    BL,
    BNL,
    BY_AXIS,
    BY_EFFECTOR,
    CD0,
    DENSITY,
    LOWER,
    MODEL_DESC,
    MTOW,
    OSWALD,
    SPAN,
    SPEED,
    U0,
    UPPER,
)
from ftsizing.model.conditions import hover_effort
from ftsizing.model.vehicle import AXES, axis_indices

__all__ = ["AREA", "CD0", "OSWALD", "SPAN", "NominalTrim", "cruise_drag", "induced_drag_coefficient"]

CL = "data:aerodynamics:aircraft:cruise:CL"
DRAG = "data:aerodynamics:aircraft:cruise:drag"
TRIM = "data:control:nominal_trim"


class NominalTrim(ScenarioOptions, om.ExplicitComponent):
    """Nominal effort u0 (6,) from the drag or the weight, and the nominal trimmed inputs δ0 (m,).

    At a condition with speed > 0, u0 is the vehicle's with X the drag above. In hover
    (speed 0) it is the weight along the rotors' own thrust direction,
    u0_Z = MTOW g · sign(Σ_i B_Z,i) (:func:`ftsizing.model.conditions.hover_effort`),
    with no wing and no drag: only MTOW (and the effectiveness, for δ0) are inputs and
    ∂u0_Z/∂MTOW = g · sign(Σ_i B_Z,i), analytic (the sign is piecewise constant).
    """

    def setup(self):
        su = self.su
        d, m = su.design, su.layout.m
        self._hover = self.condition.is_hover
        self._u0, self._trim = self.var(U0), self.var(TRIM)
        self._drag, self._cl = self.var(DRAG), self.var(CL)
        self._bl, self._bnl = self.var(BL), self.var(BNL)
        self._smooth = (
            [MTOW] if self._hover else [MTOW, self.var(SPEED), self.var(DENSITY), AREA, SPAN, CD0, OSWALD]
        )
        self.add_input(MTOW, val=d[MTOW], units="kg", desc="maximum takeoff weight")
        if not self._hover:
            self.add_input(self.var(SPEED), val=d[self.var(SPEED)], units="m/s", desc="flight speed")
            self.add_input(self.var(DENSITY), val=d[self.var(DENSITY)], units="kg/m**3", desc="air density")
            self.add_input(AREA, val=d[AREA], units="m**2", desc="wing reference area")
            self.add_input(SPAN, val=d[SPAN], units="m", desc="wing span")
            self.add_input(
                CD0, val=su.calibration.cd0, units=None, desc="parasitic drag coefficient (calibrated)"
            )
            self.add_input(OSWALD, val=d[OSWALD], units=None, desc="Oswald efficiency factor of the wing")
        for name, val in (
            (BL, np.zeros((6, m))),
            (BNL, np.zeros((6, m))),
            (LOWER, su.vehicle.lower),
            (UPPER, su.vehicle.upper),
        ):
            self.add_input(self.var(name), val=val, units=None, desc=MODEL_DESC[name])
        self.add_output(
            self._u0,
            val=su.vehicle.u0_full,
            tags=[BY_AXIS],
            units=None,
            desc="nominal effort X Y Z L M N (eq 11)",
        )
        if not self._hover:
            self.add_output(self._cl, val=0.5, units=None, desc="lift coefficient in level flight")
            self.add_output(self._drag, val=1.0, units="N", desc="airframe drag in level flight")
        self.add_output(
            self._trim,
            val=np.zeros(m),
            tags=[BY_EFFECTOR],
            units=None,
            desc="nominal trimmed inputs (eq 48), SI",
        )

    def setup_partials(self):
        smooth = self._smooth
        self.declare_partials(self._u0, smooth)
        if not self._hover:
            self.declare_partials(self._drag, smooth)
            self.declare_partials(self._cl, smooth[:4])
        self.declare_partials(
            self._trim, [*smooth, self._bl, self._bnl, self.var(LOWER), self.var(UPPER)], method="fd"
        )

    def _values(self, inputs):
        return [inputs[k][0] for k in self._smooth]

    def _thrust_sign(self, inputs) -> float:
        """sign(Σ_i B_Z,i): the direction the effectors' thrust acts on Z."""
        u = hover_effort(
            inputs[self._bl] + inputs[self._bnl], 1.0, 1.0, source=self.su.study.source, field="conditions"
        )
        return float(u[AXES.index("Z")])

    def compute(self, inputs, outputs):
        su = self.su
        g = su.vehicle.flight.g
        if self._hover:
            u0 = hover_effort(
                inputs[self._bl] + inputs[self._bnl],
                inputs[MTOW][0],
                g,
                source=su.study.source,
                field="conditions",
            )
        else:
            mass, v, rho, S, b, cd0, e = self._values(inputs)
            drag = cruise_drag(mass, g, v, rho, S, b, cd0, e)
            u0 = su.vehicle.u0_full.copy()
            u0[0] = drag
            outputs[self._drag] = drag
            outputs[self._cl] = mass * g / (0.5 * rho * v**2 * S)
        outputs[self._u0] = u0
        rows = axis_indices(self.condition.axes or su.vehicle.authority_axes)
        sol = trim(
            inputs[self._bl][rows],
            inputs[self._bnl][rows],
            inputs[self.var(LOWER)],
            inputs[self.var(UPPER)],
            u0[rows],
        )
        outputs[self._trim] = sol.delta

    def compute_partials(self, inputs, partials):
        g = self.su.vehicle.flight.g
        if self._hover:  # u0_Z = m g sign(Σ B_Z)
            col = np.zeros((6, 1))
            col[AXES.index("Z"), 0] = g * self._thrust_sign(inputs)
            partials[self._u0, MTOW] = col
            return
        mass, v, rho, S, b, cd0, e = self._values(inputs)
        q = 0.5 * rho * v**2
        W = mass * g
        ind = W**2 / (q * math.pi * e * b**2)  # induced drag, N
        dD_dq = S * cd0 - ind / q
        grad = dict(
            zip(
                self._smooth,
                (2 * ind / mass, dD_dq * rho * v, dD_dq * 0.5 * v**2, q * cd0, -2 * ind / b, q * S, -ind / e),
            )
        )
        for k, val in grad.items():
            partials[self._drag, k] = val
            col = np.zeros((6, 1))
            col[0, 0] = val
            partials[self._u0, k] = col
        cl = W / (q * S)
        mtow, speed, density, area = self._smooth[:4]
        partials[self._cl, mtow] = g / (q * S)
        partials[self._cl, speed] = -2 * cl / v
        partials[self._cl, density] = -cl / rho
        partials[self._cl, area] = -cl / S
