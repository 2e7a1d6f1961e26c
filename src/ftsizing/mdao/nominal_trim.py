"""XDSM box "nominal trim": mass and flight condition → u0 (eq 11) and δ0.

The effort the effectors must hold in steady level cruise is the airframe drag
on X (the sizing paper's u0 = [D, 0, 0, 0], eq 11 and its supplemental script).
The mass reaches it through the **induced drag** of the lift that balances the
weight (classical drag polar, e.g. Anderson, *Aircraft Performance and Design*,
1999, §2.9):

    C_L = m g / (q S),   C_D = C_D0 + C_L² / (π e A),   A = b² / S,
    D = q S C_D = q S C_D0 + (m g)² / (q π e b²),      q = ½ ρ v².

C_D0 is calibrated once (:func:`~ftsizing.mdao.calibration.calibrate`) so that the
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
from ftsizing.mdao.physics import cruise_drag, induced_drag_coefficient
from ftsizing.mdao.variables import BL, BNL, DENSITY, LOWER, MTOW, SPEED, U0, UPPER

__all__ = ["NominalTrim", "cruise_drag", "induced_drag_coefficient"]

AREA = "data:geometry:wing:area"
SPAN = "data:geometry:wing:span"
CD0 = "data:aerodynamics:aircraft:cruise:CD0"
OSWALD = "data:aerodynamics:wing:oswald_efficiency"
CL = "data:aerodynamics:aircraft:cruise:CL"
DRAG = "data:aerodynamics:aircraft:cruise:drag"
TRIM = "data:control:nominal_trim"


class NominalTrim(ScenarioOptions, om.ExplicitComponent):
    """Nominal effort u0 (6,) from the drag, and the nominal trimmed inputs δ0 (m,)."""

    def setup(self):
        su = self.su
        d, m = su.design, su.layout.m
        self.add_input(MTOW, val=d[MTOW], units="kg")
        self.add_input(SPEED, val=d[SPEED], units="m/s")
        self.add_input(DENSITY, val=d[DENSITY], units="kg/m**3")
        self.add_input(AREA, val=d[AREA], units="m**2")
        self.add_input(SPAN, val=d[SPAN], units="m")
        self.add_input(CD0, val=su.calibration.cd0, desc="parasitic drag coefficient (calibrated)")
        self.add_input(OSWALD, val=d[OSWALD])
        for name, val in ((BL, np.zeros((6, m))), (BNL, np.zeros((6, m))),
                          (LOWER, su.vehicle.lower), (UPPER, su.vehicle.upper)):
            self.add_input(name, val=val)
        self.add_output(U0, val=su.vehicle.u0_full, desc="nominal effort X Y Z L M N (eq 11)")
        self.add_output(CL, val=0.5)
        self.add_output(DRAG, val=1.0, units="N")
        self.add_output(TRIM, val=np.zeros(m), desc="nominal trimmed inputs (eq 48), SI")

    def setup_partials(self):
        smooth = [MTOW, SPEED, DENSITY, AREA, SPAN, CD0, OSWALD]
        self.declare_partials(U0, smooth)
        self.declare_partials(DRAG, smooth)
        self.declare_partials(CL, [MTOW, SPEED, DENSITY, AREA])
        self.declare_partials(TRIM, [*smooth, BL, BNL, LOWER, UPPER], method="fd")

    def _values(self, inputs):
        return [inputs[k][0] for k in (MTOW, SPEED, DENSITY, AREA, SPAN, CD0, OSWALD)]

    def compute(self, inputs, outputs):
        su = self.su
        g = su.vehicle.flight.g
        mass, v, rho, S, b, cd0, e = self._values(inputs)
        drag = cruise_drag(mass, g, v, rho, S, b, cd0, e)
        u0 = su.vehicle.u0_full.copy()
        u0[0] = drag
        outputs[U0] = u0
        outputs[DRAG] = drag
        outputs[CL] = mass * g / (0.5 * rho * v**2 * S)
        rows = su.vehicle.axis_rows
        sol = trim(inputs[BL][rows], inputs[BNL][rows], inputs[LOWER], inputs[UPPER], u0[rows])
        outputs[TRIM] = sol.delta

    def compute_partials(self, inputs, partials):
        g = self.su.vehicle.flight.g
        mass, v, rho, S, b, cd0, e = self._values(inputs)
        q = 0.5 * rho * v**2
        W = mass * g
        ind = W**2 / (q * math.pi * e * b**2)  # induced drag, N
        dD_dq = S * cd0 - ind / q
        grad = {MTOW: 2 * ind / mass, SPEED: dD_dq * rho * v, DENSITY: dD_dq * 0.5 * v**2,
                AREA: q * cd0, SPAN: -2 * ind / b, CD0: q * S, OSWALD: -ind / e}
        for k, val in grad.items():
            partials[DRAG, k] = val
            col = np.zeros((6, 1))
            col[0, 0] = val
            partials[U0, k] = col
        cl = W / (q * S)
        partials[CL, MTOW] = g / (q * S)
        partials[CL, SPEED] = -2 * cl / v
        partials[CL, DENSITY] = -cl / rho
        partials[CL, AREA] = -cl / S
