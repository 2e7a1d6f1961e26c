"""XDSM box "control effectiveness": specifications + flight condition → B_l, B_nl, limits.

Physics of the sizing paper §IV.B, one column per effector:

* rotor (eq 34-36): force f_max along its thrust axis, moments f_max·y (L) and
  f_max·x (M) for a VTOL rotor, reactive torque ω·(C_Q D/C_T)·f_max about the
  thrust axis;
* control surface (eq 37): every derivative is ½ρv²·S_i·C_a,i.

Each derivative is ``C[a, i] · basis[a, i]`` where the basis is the physical
expression above and ``C`` the coefficient :func:`~ftsizing.mdao.disciplines.calibration.calibrate`
fixed once on the initial design, so that the initial design gives the vehicle's
matrix (eq 83) exactly. The split into linear and even ("drag", |δ|) parts is
the vehicle's (eq 40-42). Limits are the vehicle's (±25° deflections, thrust
settings in [0, 1]). Everything is linear in the specifications and polynomial
in speed and density: partials are analytic.

One box per flight condition (``condition=c``, :mod:`ftsizing.mdao.points`): the
surfaces follow the condition's ½ρv² through the coefficients calibrated at the
vehicle's own condition — in hover (v = 0) they vanish — and the rotors are the
same at every condition.
"""

from __future__ import annotations

import math

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.disciplines.calibration import ROTOR_ARMS, effectiveness_basis, thrust_axis
from ftsizing.mdao.variables import BL, BNL, BY_AXIS, BY_EFFECTOR, DENSITY, LOWER, SPEED, UPPER, family_desc
from ftsizing.model.vehicle import AXES

__all__ = ["ControlEffectiveness", "effectiveness"]


def effectiveness(su, spec, x, y, speed, density):
    """Linear and even-term effectiveness (6, m) of the design ``spec`` (eq 34-37, 40).

    Parameters
    ----------
    su : MdaoSetup
    spec : ndarray, shape (m,)
        Initial areas (m²) and max thrusts (N).
    x, y : ndarray, shape (m,)
        Rotor positions, m.
    speed, density : float
        Flight condition (v_air of eq 37, ρ_air).
    """
    B = su.calibration.coefficients * effectiveness_basis(su.vehicle, su.layout, spec, x, y, speed, density)
    even = np.column_stack([e.even_mask for e in su.vehicle.effectors])
    return np.where(even, 0.0, B), np.where(even, B, 0.0)


class ControlEffectiveness(ScenarioOptions, om.ExplicitComponent):
    """B_l and B_nl on X Y Z L M N (eq 40-42) and the input limits.

    Inputs: the families' ``initial_area`` / ``initial_max_thrust``, rotor
    positions, ``data:mission:cruise:speed`` (m/s) and ``air_density`` (kg/m**3).
    Outputs: ``data:control:effectiveness:linear`` and ``:even`` (6, m; N or N·m
    per rad or per unit thrust setting), ``data:control:limits:lower`` / ``upper``
    (m,; rad or thrust setting).
    """

    def setup(self):
        su = self.su
        m = su.layout.m
        self._speed, self._density = self.var(SPEED), self.var(DENSITY)
        self._bl, self._bnl = self.var(BL), self.var(BNL)
        self.add_input(self._speed, val=su.design[self._speed], units="m/s", desc="flight speed")
        self.add_input(self._density, val=su.design[self._density], units="kg/m**3", desc="air density")
        for f in su.layout.families:
            self.add_input(
                f.initial_spec_name,
                val=np.ones(f.size),
                units=f.spec_units,
                desc=family_desc(f, "initial_spec"),
            )
            for axis in ("x", "y") if f.has_position else ():
                self.add_input(
                    f.position_name(axis), val=np.zeros(f.size), units="m", desc=family_desc(f, "position")
                )
        self.add_output(
            self._bl,
            val=np.zeros((6, m)),
            tags=[BY_AXIS, BY_EFFECTOR],
            units=None,
            desc="linear effectiveness, rows X Y Z L M N",
        )
        self.add_output(
            self._bnl,
            val=np.zeros((6, m)),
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
        self._even = np.column_stack([e.even_mask for e in su.vehicle.effectors]).ravel()

    def setup_partials(self):
        """Sparse partials: only the entries whose coefficient C is non-zero can move."""
        su = self.su
        m = su.layout.m
        C = su.calibration.coefficients
        nz = (C != 0).ravel()
        surf = np.zeros((6, m), dtype=bool)
        for f in su.layout.surfaces:
            surf[:, list(f.columns)] = True
        patterns = {self._speed: (nz & surf.ravel())[:, None], self._density: (nz & surf.ravel())[:, None]}
        for f in su.layout.families:
            P = np.zeros((6 * m, f.size), dtype=bool)
            for j, i in enumerate(f.columns):
                P[np.arange(6) * m + i, j] = C[:, i] != 0
            patterns[f.initial_spec_name] = P
            for axis in ("x", "y") if f.has_position else ():
                patterns[f.position_name(axis)] = self._arm_jacobian(f, axis, np.ones(m), m) != 0
        self._sparsity = {}
        for wrt, P in patterns.items():
            for of, keep in ((self._bl, ~self._even), (self._bnl, self._even)):
                rows, cols = np.nonzero(P & keep[:, None])
                if rows.size:
                    self._sparsity[of, wrt] = (rows, cols)
                    self.declare_partials(of, wrt, rows=rows, cols=cols)

    def _design(self, inputs):
        su = self.su
        spec = su.layout.gather(inputs, lambda f: f.initial_spec_name)
        x, y = np.zeros(su.layout.m), np.zeros(su.layout.m)
        for f in su.layout.families:
            if f.has_position:
                x[list(f.columns)] = inputs[f.position_name("x")]
                y[list(f.columns)] = inputs[f.position_name("y")]
        return spec, x, y, inputs[self._speed][0], inputs[self._density][0]

    def compute(self, inputs, outputs):
        Bl, Bnl = effectiveness(self.su, *self._design(inputs))
        outputs[self._bl] = Bl
        outputs[self._bnl] = Bnl

    def compute_partials(self, inputs, partials):
        su = self.su
        spec, x, y, v, rho = self._design(inputs)
        C = su.calibration.coefficients
        m = su.layout.m
        B_q = C * _basis(su, spec, x, y, math.sqrt(2.0), 1.0)  # surfaces at q = ½ρv² = 1
        surf = np.zeros(m, dtype=bool)
        for f in su.layout.surfaces:
            surf[list(f.columns)] = True
        # speed and density enter the surfaces only (eq 37): B = B_q ½ρv² (also at v = 0)
        dv = np.where(surf, B_q * rho * v, 0.0).ravel()
        drho = np.where(surf, B_q * 0.5 * v**2, 0.0).ravel()
        self._put(partials, self._speed, dv[:, None])
        self._put(partials, self._density, drho[:, None])
        per_unit = C * _basis(su, np.ones(m), x, y, v, rho)  # B is linear in each spec
        for f in su.layout.families:
            J = np.zeros((6 * m, f.size))
            for j, i in enumerate(f.columns):
                J[np.arange(6) * m + i, j] = per_unit[:, i]
            self._put(partials, f.initial_spec_name, J)
            for axis in ("x", "y") if f.has_position else ():
                self._put(partials, f.position_name(axis), self._arm_jacobian(f, axis, spec, m))

    def _arm_jacobian(self, f, axis, spec, m):
        su = self.su
        C = su.calibration.coefficients
        J = np.zeros((6 * m, f.size))
        for j, i in enumerate(f.columns):
            for moment, coord in ROTOR_ARMS[thrust_axis(su.vehicle, i)].items():
                if coord == axis:  # moment = C · f_max · coordinate (eq 34-35)
                    a = AXES.index(moment)
                    J[a * m + i, j] = C[a, i] * spec[i]
        return J

    def _put(self, partials, wrt, J):
        for of in (self._bl, self._bnl):
            if (of, wrt) in self._sparsity:
                rows, cols = self._sparsity[of, wrt]
                partials[of, wrt] = J[rows, cols]


def _basis(su, spec, x, y, v, rho):
    return effectiveness_basis(su.vehicle, su.layout, spec, x, y, v, rho)
