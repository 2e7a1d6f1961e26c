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

Local names: inputs ``mtow``, ``speed``, ``density``, ``wing_area``,
``wing_span``, ``cd0``, ``oswald``, ``Bl``, ``Bnl``, ``lower``, ``upper``;
outputs ``u0``, ``CL``, ``drag``, ``delta0`` (:meth:`NominalTrimComp.fastoad_names`).
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.controllability.trim import trim
from ftsizing.io.variables import CL, DRAG, TRIM
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import MODEL_NAMES, FastoadNames, VehicleModelInputs
from ftsizing.mdao.disciplines.physics import cruise_drag, induced_drag_coefficient
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import (
    AREA,
    BY_AXIS,
    BY_EFFECTOR,
    CD0,
    DENSITY,
    MODEL_DESC,
    MTOW,
    OSWALD,
    SPAN,
    SPEED,
)
from ftsizing.model.conditions import hover_effort
from ftsizing.model.vehicle import AXES, axis_indices

__all__ = [
    "AREA",
    "CD0",
    "OSWALD",
    "SPAN",
    "NominalTrim",
    "NominalTrimComp",
    "cruise_drag",
    "induced_drag_coefficient",
]

#: The inputs of the drag polar, in the order of :meth:`NominalTrimComp._values`.
_POLAR = ("mtow", "speed", "density", "wing_area", "wing_span", "cd0", "oswald")


class NominalTrimComp(VehicleModelInputs, om.ExplicitComponent):
    """Nominal effort u0 (6,) from the drag or the weight, and the nominal trimmed inputs δ0 (m,).

    At a condition with speed > 0, u0 is the vehicle's with X the drag above. In hover
    (speed 0) it is the weight along the rotors' own thrust direction,
    u0_Z = MTOW g · sign(Σ_i B_Z,i) (:func:`ftsizing.model.conditions.hover_effort`),
    with no wing and no drag: only MTOW (and the effectiveness, for δ0) are inputs and
    ∂u0_Z/∂MTOW = g · sign(Σ_i B_Z,i), analytic (the sign is piecewise constant).

    Options
    -------
    vehicle : Vehicle
        The template: gravity, u0 off the X axis, limits, authority axes.
    condition : Condition or None
        The flight condition (None: the vehicle's own).
    cd0 : float
        Initial value of the parasitic drag coefficient input (the calibration's).
    source : str or None
        The scenario file, named by the errors of a hover trim.
    defaults : dict
        Initial values of the inputs by local name.
    """

    def initialize(self):
        self.declare_vehicle_options()
        self.options.declare("cd0", default=0.0, types=float, desc="initial parasitic drag coefficient")
        self.options.declare("source", default=None, allow_none=True, desc="scenario file named by errors")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "cd0": float(su.calibration.cd0),
            "source": su.study.source,
        }

    @property
    def hover(self) -> bool:
        """The box's condition is hover (speed 0): u0 is the weight, no wing."""
        return self.point.is_hover

    def fastoad_names(self, key=None):
        out = {"mtow": MTOW}
        if not self.hover:
            out.update(
                speed=point_name(SPEED, key),
                density=point_name(DENSITY, key),
                wing_area=AREA,
                wing_span=SPAN,
                cd0=CD0,
                oswald=OSWALD,
            )
        out.update({k: point_name(MODEL_NAMES[k], key) for k in ("Bl", "Bnl", "lower", "upper", "u0")})
        if not self.hover:
            out.update(CL=point_name(CL, key), drag=point_name(DRAG, key))
        out["delta0"] = point_name(TRIM, key)
        return out

    def setup(self):
        veh = self.options["vehicle"]
        m = veh.m
        self._smooth = ["mtow"] if self.hover else list(_POLAR)
        self.add_input("mtow", val=self.default("mtow", veh.mass), units="kg", desc="maximum takeoff weight")
        if not self.hover:
            speed, rho = self.point.speed, self.point.air_density
            self.add_input("speed", val=self.default("speed", speed), units="m/s", desc="flight speed")
            self.add_input("density", val=self.default("density", rho), units="kg/m**3", desc="air density")
            self.add_input(
                "wing_area", val=self.default("wing_area", 1.0), units="m**2", desc="wing reference area"
            )
            self.add_input("wing_span", val=self.default("wing_span", 1.0), units="m", desc="wing span")
            self.add_input(
                "cd0", val=self.options["cd0"], units=None, desc="parasitic drag coefficient (calibrated)"
            )
            self.add_input(
                "oswald",
                val=self.default("oswald", 0.8),
                units=None,
                desc="Oswald efficiency factor of the wing",
            )
        for name, val in (
            ("Bl", np.zeros((6, m))),
            ("Bnl", np.zeros((6, m))),
            ("lower", veh.lower),
            ("upper", veh.upper),
        ):
            self.add_input(name, val=val, units=None, desc=MODEL_DESC[MODEL_NAMES[name]])
        self.add_output(
            "u0", val=veh.u0_full, tags=[BY_AXIS], units=None, desc="nominal effort X Y Z L M N (eq 11)"
        )
        if not self.hover:
            self.add_output("CL", val=0.5, units=None, desc="lift coefficient in level flight")
            self.add_output("drag", val=1.0, units="N", desc="airframe drag in level flight")
        self.add_output(
            "delta0",
            val=np.zeros(m),
            tags=[BY_EFFECTOR],
            units=None,
            desc="nominal trimmed inputs (eq 48), SI",
        )

    def setup_partials(self):
        self.declare_effort_partials()
        self.declare_partials("delta0", [*self._smooth, "Bl", "Bnl", "lower", "upper"], method="fd")

    def declare_effort_partials(self) -> None:
        """Declare the analytic partials of u0, the drag and C_L."""
        self.declare_partials("u0", self._smooth)
        if not self.hover:
            self.declare_partials("drag", self._smooth)
            self.declare_partials("CL", self._smooth[:4])

    def _values(self, inputs):
        return [inputs[k][0] for k in self._smooth]

    def _hover_effort(self, inputs, mass, g):
        return hover_effort(
            inputs["Bl"] + inputs["Bnl"], mass, g, source=self.options["source"], field="conditions"
        )

    def compute(self, inputs, outputs):
        veh = self.options["vehicle"]
        g = veh.flight.g
        if self.hover:
            u0 = self._hover_effort(inputs, inputs["mtow"][0], g)
        else:
            mass, v, rho, S, b, cd0, e = self._values(inputs)
            drag = cruise_drag(mass, g, v, rho, S, b, cd0, e)
            u0 = veh.u0_full.copy()
            u0[0] = drag
            outputs["drag"] = drag
            outputs["CL"] = mass * g / (0.5 * rho * v**2 * S)
        outputs["u0"] = u0
        rows = axis_indices(self.point.axes or veh.authority_axes)
        sol = trim(inputs["Bl"][rows], inputs["Bnl"][rows], inputs["lower"], inputs["upper"], u0[rows])
        outputs["delta0"] = sol.delta

    def compute_partials(self, inputs, partials):
        g = self.options["vehicle"].flight.g
        if self.hover:  # u0_Z = m g sign(Σ B_Z)
            col = np.zeros((6, 1))
            col[AXES.index("Z"), 0] = g * float(self._hover_effort(inputs, 1.0, 1.0)[AXES.index("Z")])
            partials["u0", "mtow"] = col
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
            partials["drag", k] = val
            col = np.zeros((6, 1))
            col[0, 0] = val
            partials["u0", k] = col
        cl = W / (q * S)
        partials["CL", "mtow"] = g / (q * S)
        partials["CL", "speed"] = -2 * cl / v
        partials["CL", "density"] = -cl / rho
        partials["CL", "wing_area"] = -cl / S


class NominalTrim(FastoadNames):
    """:class:`NominalTrimComp` under its FAST-OAD names, built from the scenario."""

    box_class = NominalTrimComp
