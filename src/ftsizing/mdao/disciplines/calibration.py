"""Calibration of the initial design, and the physical basis of eq 34-37.

Each control derivative is ``C[a, i] · basis[a, i]``: the basis is the
physics of the sizing paper §IV.B (rotor thrust and its moment arms, eq 34-36;
½ρv²·S for a surface, eq 37), ``C`` a coefficient fixed once by
:func:`calibrate` so that the initial design reproduces the vehicle's matrix
(eq 83) exactly. The same calibration fixes the parasitic drag coefficient and
the fixed (non-effector) mass, so that the initial design also reproduces the
vehicle's u0 and mass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.mdao.disciplines.physics import (
    effector_masses,
    induced_drag_coefficient,
    initial_specifications,
)
from ftsizing.mdao.variables import AREA, MTOW, OSWALD, SPAN
from ftsizing.model.physics.rotor import rotor_column
from ftsizing.model.vehicle import AXES, Vehicle

__all__ = [
    "ROTOR_ARMS",
    "Calibration",
    "calibrate",
    "effectiveness_basis",
    "rotor_basis",
    "surface_basis",
    "thrust_axis",
]

_FORCE = ("X", "Y", "Z")
#: For a rotor thrusting along an axis: (moment axis, position coordinate) pairs of eq 34-35,
#: each basis entry f_max × that coordinate (:func:`rotor_basis`); the moment about the
#: thrust axis itself is the reactive torque of eq 36.
ROTOR_ARMS = {"X": {"M": "z", "N": "y"}, "Y": {"L": "z", "N": "x"}, "Z": {"L": "y", "M": "x"}}
#: The body-axis rotor column behind each thrust axis's basis, and the sign per row
#: (X Y Z L M N) that turns it into f_max times +1, +coordinate or +ω (see rotor_basis).
_BASIS_THRUST = {"X": "+X", "Y": "+Y", "Z": "-Z"}
_BASIS_SIGN = {
    "X": np.array([1.0, 1.0, 1.0, 1.0, 1.0, -1.0]),  # N = -y f
    "Y": np.array([1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),  # N = x f
    "Z": np.array([1.0, 1.0, -1.0, -1.0, 1.0, 1.0]),  # Z = -f, L = -y f
}


@dataclass(frozen=True)
class Calibration:
    """Coefficients fixed once so that the initial design reproduces the vehicle.

    Attributes
    ----------
    coefficients : ndarray, shape (6, m)
        Per axis and effector: surfaces ``C`` of eq 37 (derivative = ½ρv²·S·C);
        rotors the factor on eq 34-36's physical basis (thrust, thrust × arm,
        thrust × spin for the reactive torque, whose factor is C_Q·D/C_T in m).
    cd0 : float
        Parasitic drag coefficient such that the drag at the initial MTOW, induced
        drag included, equals the vehicle's nominal effort on X.
    fixed_mass : float
        MTOW minus the effector masses of the initial design, kg.
    """

    coefficients: np.ndarray
    cd0: float
    fixed_mass: float


def rotor_basis(thrust_axis: str, f_max: float, x: float, y: float, spin: float) -> np.ndarray:
    """Physical basis of a rotor's derivatives on X Y Z L M N (eq 34-36).

    Force along the thrust axis: f_max; moments: f_max times the position
    coordinate of eq 34-35 (``ROTOR_ARMS``); about the thrust axis, the reactive torque
    of eq 36, ω·C_Q ρ n² D⁵ = ω (C_Q D / C_T) f_max — basis ω·f_max (the ratio
    C_Q D / C_T goes into the coefficient).

    The basis is :func:`ftsizing.model.physics.rotor_column` (``_BASIS_THRUST``:
    −Z for a lift rotor, +X or +Y otherwise, torque ratio 1) with each row's sign
    turned by ``_BASIS_SIGN`` so that every entry is f_max times +1, +x, +y or +ω.
    The basis is unsigned on purpose: the calibrated coefficient takes the sign of
    the vehicle's own derivative, whichever way its model writes the thrust (the
    sizing paper's eq 83 writes lift as +Z, body axes as −Z). ``+ 0.0`` turns the
    −0.0 of a turned zero into 0.0.
    """
    column = rotor_column(_BASIS_THRUST[thrust_axis], f_max, x, y, spin, 1.0)
    return _BASIS_SIGN[thrust_axis] * column + 0.0


def thrust_axis(vehicle: Vehicle, column: int) -> str:
    """The force axis on which a rotor acts most (X: forward propulsion, Z: VTOL)."""
    d = vehicle.effectors[column].derivatives[:3]
    return _FORCE[int(np.argmax(np.abs(d)))]


def surface_basis(q: float, area: float) -> float:
    """Eq 37's ½ρv²·S (derivative = basis · C)."""
    return q * area


def calibrate(
    vehicle: Vehicle, layout, design: dict, mass_model: dict, *, source=None, drag_needed: bool = True
) -> Calibration:
    """Fix the coefficients that make the initial design reproduce ``vehicle`` exactly.

    See :class:`Calibration`. The coefficients are fixed at the vehicle's own flight
    condition (its model's u_b0 and ρ). Entries of the vehicle's effectiveness whose
    physical basis is zero (a rotor on its own axis, a surface of a model at speed 0)
    must be zero too, or the physics cannot reproduce them: that is an InputError.
    ``drag_needed``: some condition of the loop flies (speed > 0), so the drag polar's
    C_D0 must be calibrated (from the vehicle's X effort at its own speed); without a
    wing or without such a condition C_D0 is 0 and unused.
    """

    spec, x, y = initial_specifications(layout, design, vehicle.flight.g)
    speed, density = vehicle.flight.u_b0, vehicle.flight.air_density
    basis = effectiveness_basis(vehicle, layout, spec, x, y, speed, density)
    target = vehicle.Bf_full
    C = np.zeros_like(target)
    nz = np.abs(basis) > 0
    C[nz] = target[nz] / basis[nz]
    bad = np.argwhere(~nz & (np.abs(target) > 0))
    if bad.size:
        a, i = bad[0]
        e = vehicle.effectors[i]
        why = (
            f"{vehicle.name}'s model is at speed 0, where eq 37 gives a surface no effort"
            if e.kind == "surface"
            else "give the rotor's position (x_m/y_m or arm_m/azimuth_deg)"
        )
        raise InputError(
            f"{e.name}: derivative on {AXES[a]} is {target[a, i]:g} but its "
            f"physical basis (eq 34-37) is zero; {why}",
            source=source,
            field=f"effectors.{e.name}.basis",
        )
    cd0 = _parasitic_drag(vehicle, design, source) if drag_needed and AREA in design else 0.0
    masses = effector_masses(layout, spec, mass_model)
    fixed = design[MTOW] - masses.sum()
    if fixed <= 0:
        raise InputError(
            f"effector masses ({masses.sum():.3g} kg) exceed the MTOW", source=source, field="mdao.mass_model"
        )
    return Calibration(C, float(cd0), float(fixed))


def _parasitic_drag(vehicle: Vehicle, design: dict, source) -> float:
    """C_D0 such that the drag polar at the initial MTOW gives the vehicle's X effort (eq 11)."""
    speed, density = vehicle.flight.u_b0, vehicle.flight.air_density
    if speed <= 0:
        raise InputError(
            f"{vehicle.name}'s model is at speed 0: its nominal effort says nothing of "
            "the drag that a condition with speed > 0 needs (C_D0 is calibrated at "
            "the model's own cruise speed)",
            source=source,
            field="conditions",
        )
    q = 0.5 * density * speed**2
    S = design[AREA]
    cdi = induced_drag_coefficient(design[MTOW], vehicle.flight.g, q, S, design[SPAN], design[OSWALD])
    cd0 = vehicle.u0_full[0] / (q * S) - cdi
    if cd0 < 0:
        raise InputError(
            f"induced drag alone ({cdi * q * S:.3g} N) exceeds the vehicle's nominal "
            f"X effort ({vehicle.u0_full[0]:.3g} N)",
            source=source,
            field="mdao.design.wing.oswald",
        )
    return cd0


def effectiveness_basis(
    vehicle: Vehicle, layout, spec: np.ndarray, x: np.ndarray, y: np.ndarray, speed: float, density: float
) -> np.ndarray:
    """Per-axis physical basis (6, m) of every derivative, eq 34-37."""
    q = 0.5 * density * speed**2
    basis = np.zeros((6, layout.m))
    for f in layout.groups:
        for i in f.columns:
            if f.kind == "surface":
                basis[:, i] = surface_basis(q, spec[i])
            else:
                spin = float(vehicle.effectors[i].basis.get("spin", 1.0))
                basis[:, i] = rotor_basis(thrust_axis(vehicle, i), spec[i], x[i], y[i], spin)
    return basis
