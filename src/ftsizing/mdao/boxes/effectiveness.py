"""XDSM box "control effectiveness": specifications + flight condition → B_l, B_nl, limits.

Physics of the sizing paper §IV.B, one column per effector:

* rotor (eq 34-36): force f_max along its thrust axis, moments f_max·y (L) and
  f_max·x (M) for a VTOL rotor, reactive torque ω·(C_Q D/C_T)·f_max about the
  thrust axis;
* control surface (eq 37): every derivative is ½ρv²·S_i·C_a,i.

Each derivative is ``C[a, i] · basis[a, i]`` where the basis is the physical
expression above and ``C`` the coefficient :func:`~ftsizing.mdao.disciplines.calibration.calibrate`
fixed once on the initial design (an input, ``coefficients``, that the small
:class:`EffectivenessCalibration` component beside the box produces, one per
condition like every control variable), so that the initial design gives the
vehicle's matrix (eq 83) exactly. The split into linear and even ("drag", |δ|) parts is
the vehicle's (eq 40-42). Limits are the vehicle's (±25° deflections, thrust
settings in [0, 1]). Everything is linear in the specifications and polynomial
in speed, density and the coefficients: partials are analytic.

One box per flight condition (its ``speed`` and ``density`` inputs are that
condition's, :mod:`ftsizing.mdao.points`): the surfaces follow the condition's
½ρv² through the coefficients calibrated at the vehicle's own condition — in
hover (v = 0) they vanish — and the rotors are the same at every condition.

Local names: ``speed``, ``density``, ``coefficients``, per effector group ``<f>``
``<f>:initial_spec`` and ``<f>:x`` / ``<f>:y``; outputs ``Bl``, ``Bnl``,
``lower``, ``upper`` (:meth:`ControlEffectivenessComp.fastoad_names`).
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import MODEL_NAMES, FastoadNames, LocalNames
from ftsizing.mdao.disciplines.calibration import ROTOR_ARMS, effectiveness_basis, thrust_axis
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import BY_AXIS, BY_EFFECTOR, COEFFICIENTS, DENSITY, SPEED, group_desc
from ftsizing.model.vehicle import AXES

__all__ = ["ControlEffectiveness", "ControlEffectivenessComp", "EffectivenessCalibration", "effectiveness"]

_COEFFICIENTS_DESC = (
    "calibrated coefficients C of eq 34-37 (derivative = C * physical basis), rows X Y Z L M N"
)


def effectiveness(vehicle, layout, coefficients, spec, x, y, speed, density):
    """Linear and even-term effectiveness (6, m) of the design ``spec`` (eq 34-37, 40).

    Parameters
    ----------
    vehicle : Vehicle
        The template: thrust axes, spins and the linear/even pattern.
    layout : Layout
        The effector groups.
    coefficients : ndarray, shape (6, m)
        The calibrated C of each derivative (derivative = C · basis).
    spec : ndarray, shape (m,)
        Initial areas (m²) and max thrusts (N).
    x, y : ndarray, shape (m,)
        Rotor positions, m.
    speed, density : float
        Flight condition (v_air of eq 37, ρ_air).

    Returns
    -------
    Bl, Bnl : ndarray, shape (6, m)
        Linear and even-term parts.
    """
    B = coefficients * effectiveness_basis(vehicle, layout, spec, x, y, speed, density)
    even = np.column_stack([e.even_mask for e in vehicle.effectors])
    return np.where(even, 0.0, B), np.where(even, B, 0.0)


class EffectivenessCalibration(LocalNames, om.ExplicitComponent):
    """The calibration's coefficients C (eq 34-37 against eq 83) as an output, ``coefficients``.

    Options
    -------
    coefficients : ndarray, shape (6, m)
        :attr:`~ftsizing.mdao.disciplines.calibration.Calibration.coefficients`.
    """

    def initialize(self):
        self.options.declare("coefficients", recordable=False, desc="calibrated coefficients (6, m)")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"coefficients": su.calibration.coefficients}

    def fastoad_names(self, key=None):
        return {"coefficients": point_name(COEFFICIENTS, key)}

    def setup(self):
        C = np.asarray(self.options["coefficients"], dtype=float)
        self.add_output(
            "coefficients", val=C, tags=[BY_AXIS, BY_EFFECTOR], units=None, desc=_COEFFICIENTS_DESC
        )

    def compute(self, inputs, outputs):
        outputs["coefficients"] = self.options["coefficients"]


class ControlEffectivenessComp(LocalNames, om.ExplicitComponent):
    """B_l and B_nl on X Y Z L M N (eq 40-42) and the input limits, local names.

    Options
    -------
    vehicle : Vehicle
        The template: thrust axes, spins, linear/even pattern, limits.
    layout : Layout
        The effector groups.
    defaults : dict
        Initial values of the inputs by local name.

    Inputs: ``speed`` (m/s), ``density`` (kg/m**3), ``coefficients`` (6, m), the
    effector groups' ``<f>:initial_spec`` and rotor positions ``<f>:x`` / ``<f>:y`` (m).
    Outputs: ``Bl`` and ``Bnl`` (6, m; N or N·m per rad or per unit thrust
    setting), ``lower`` / ``upper`` (m,; rad or thrust setting).
    """

    def initialize(self):
        self.options.declare("vehicle", recordable=False, desc="the vehicle: thrust axes, pattern, limits")
        self.options.declare(
            "layout", recordable=False, desc="effector groups (ftsizing.model.layout.Layout)"
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"vehicle": su.vehicle, "layout": su.layout}

    def fastoad_names(self, key=None):
        out = {
            "speed": point_name(SPEED, key),
            "density": point_name(DENSITY, key),
            "coefficients": point_name(COEFFICIENTS, key),
        }
        for f in self.options["layout"].groups:
            out[f"{f.name}:initial_spec"] = f.initial_spec_name
            for axis in ("x", "y") if f.has_position else ():
                out[f"{f.name}:{axis}"] = f.position_name(axis)
        out.update({k: point_name(MODEL_NAMES[k], key) for k in ("Bl", "Bnl", "lower", "upper")})
        return out

    def setup(self):
        veh, layout = self.options["vehicle"], self.options["layout"]
        m = layout.m
        self.add_input("speed", val=self.default("speed", veh.flight.u_b0), units="m/s", desc="flight speed")
        self.add_input(
            "density",
            val=self.default("density", veh.flight.air_density),
            units="kg/m**3",
            desc="air density",
        )
        self.add_input("coefficients", val=np.ones((6, m)), units=None, desc=_COEFFICIENTS_DESC)
        for f in layout.groups:
            self.add_input(
                f"{f.name}:initial_spec",
                val=np.ones(f.size),
                units=f.spec_units,
                desc=group_desc(f, "initial_spec"),
            )
            for axis in ("x", "y") if f.has_position else ():
                self.add_input(
                    f"{f.name}:{axis}", val=np.zeros(f.size), units="m", desc=group_desc(f, "position")
                )
        for name, desc in (
            ("Bl", "linear effectiveness, rows X Y Z L M N"),
            ("Bnl", "even-term effectiveness (|delta|)"),
        ):
            self.add_output(name, val=np.zeros((6, m)), tags=[BY_AXIS, BY_EFFECTOR], units=None, desc=desc)
        self.add_output("lower", val=veh.lower, tags=[BY_EFFECTOR], units=None, desc="input lower limits, SI")
        self.add_output("upper", val=veh.upper, tags=[BY_EFFECTOR], units=None, desc="input upper limits, SI")
        self._even = np.column_stack([e.even_mask for e in veh.effectors]).ravel()
        self._surf = np.zeros(m, dtype=bool)
        for f in layout.surfaces:
            self._surf[list(f.columns)] = True

    def setup_partials(self):
        """Sparse partials: only the entries whose physical basis can be non-zero can move."""
        layout = self.options["layout"]
        m = layout.m
        ones = np.ones(m)
        nz = (_basis(self, ones, ones, ones, 1.0, 1.0) != 0).ravel()  # structural pattern
        surf = np.broadcast_to(self._surf, (6, m)).ravel()
        diag = np.flatnonzero(nz)
        patterns = {
            "speed": (nz & surf)[:, None],
            "density": (nz & surf)[:, None],
            "coefficients": np.zeros((6 * m, 6 * m), dtype=bool),
        }
        patterns["coefficients"][diag, diag] = True
        for f in layout.groups:
            P = np.zeros((6 * m, f.size), dtype=bool)
            for j, i in enumerate(f.columns):
                P[np.arange(6) * m + i, j] = nz[np.arange(6) * m + i]
            patterns[f"{f.name}:initial_spec"] = P
            for axis in ("x", "y") if f.has_position else ():
                patterns[f"{f.name}:{axis}"] = self._arm_jacobian(f, axis, np.ones((6, m)), ones) != 0
        self._sparsity = {}
        for wrt, P in patterns.items():
            for of, keep in (("Bl", ~self._even), ("Bnl", self._even)):
                rows, cols = np.nonzero(P & keep[:, None])
                if rows.size:
                    self._sparsity[of, wrt] = (rows, cols)
                    self.declare_partials(of, wrt, rows=rows, cols=cols)

    def _design(self, inputs):
        layout = self.options["layout"]
        spec = np.zeros(layout.m)
        x, y = np.zeros(layout.m), np.zeros(layout.m)
        for f in layout.groups:
            cols = list(f.columns)
            spec[cols] = inputs[f"{f.name}:initial_spec"]
            if f.has_position:
                x[cols] = inputs[f"{f.name}:x"]
                y[cols] = inputs[f"{f.name}:y"]
        return spec, x, y, inputs["speed"][0], inputs["density"][0]

    def compute(self, inputs, outputs):
        C = inputs["coefficients"]
        outputs["Bl"], outputs["Bnl"] = effectiveness(
            self.options["vehicle"], self.options["layout"], C, *self._design(inputs)
        )

    def compute_partials(self, inputs, partials):
        spec, x, y, v, rho = self._design(inputs)
        C = inputs["coefficients"]
        m = self.options["layout"].m
        B_q = C * _basis(self, spec, x, y, math.sqrt(2.0), 1.0)  # surfaces at q = ½ρv² = 1
        # speed and density enter the surfaces only (eq 37): B = B_q ½ρv² (also at v = 0)
        dv = np.where(self._surf, B_q * rho * v, 0.0).ravel()
        drho = np.where(self._surf, B_q * 0.5 * v**2, 0.0).ravel()
        self._put(partials, "speed", dv[:, None])
        self._put(partials, "density", drho[:, None])
        self._put(partials, "coefficients", np.diag(_basis(self, spec, x, y, v, rho).ravel()))
        per_unit = C * _basis(self, np.ones(m), x, y, v, rho)  # B is linear in each spec
        for f in self.options["layout"].groups:
            J = np.zeros((6 * m, f.size))
            for j, i in enumerate(f.columns):
                J[np.arange(6) * m + i, j] = per_unit[:, i]
            self._put(partials, f"{f.name}:initial_spec", J)
            for axis in ("x", "y") if f.has_position else ():
                self._put(partials, f"{f.name}:{axis}", self._arm_jacobian(f, axis, C, spec))

    def _arm_jacobian(self, f, axis, C, spec):
        """∂B/∂(position ``axis``) of effector group ``f``: moment = C · f_max · coordinate (eq 34-35)."""
        veh = self.options["vehicle"]
        m = self.options["layout"].m
        J = np.zeros((6 * m, f.size))
        for j, i in enumerate(f.columns):
            for moment, coord in ROTOR_ARMS[thrust_axis(veh, i)].items():
                if coord == axis:
                    a = AXES.index(moment)
                    J[a * m + i, j] = C[a, i] * spec[i]
        return J

    def _put(self, partials, wrt, J):
        for of in ("Bl", "Bnl"):
            if (of, wrt) in self._sparsity:
                rows, cols = self._sparsity[of, wrt]
                partials[of, wrt] = J[rows, cols]


def _basis(box, spec, x, y, v, rho):
    return effectiveness_basis(box.options["vehicle"], box.options["layout"], spec, x, y, v, rho)


class ControlEffectiveness(FastoadNames):
    """:class:`ControlEffectivenessComp` and its :class:`EffectivenessCalibration`, FAST-OAD names."""

    box_class = ControlEffectivenessComp

    def boxes(self, c):
        return [
            ("calibration", EffectivenessCalibration.from_setup(self.su, c)),
            ("box", ControlEffectivenessComp.from_setup(self.su, c)),
        ]
