"""The plant: the vehicle's linear model about trim, driven by its effectors.

States ``x = (u v w p q r φ θ ψ)`` are deviations from the reference condition
(sizing paper eq 10), the effectors' positions ``δ`` are absolute (SI). The forces
and moments of the effectors are eq 33 and 40 of the sizing paper on all six axes,
with the after-actuator effect ``g`` of a failure (1 healthy, 1 − F for a loss),

.. math::

    F(δ) = \\sum_j g_j \\left(B_{l,j}\\, δ_j + B_{nl,j}\\, |δ_j|\\right),

and they reach the states through the mass and inertia, ``B = [J⁻¹; 0]`` (eq 82):

.. math::

    \\dot x = A x + B \\left(F(δ) - F(δ_0)\\right) - A_{:,uvw}\\, w_g(t),

where ``δ0`` is the healthy trim of eq 48 (:func:`ftsizing.controllability.trim.trim`)
on the authority axes and ``w_g`` a gust velocity in body axes: the aerodynamic
derivatives of the u, v, w columns of A act on the velocity relative to the air
(Etkin & Reid, *Dynamics of Flight*, §13.3). At ``x = 0, δ = δ0`` and no gust the
derivative is zero exactly, so the trim holds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.trim import trim
from ftsizing.io.errors import InputError
from ftsizing.model.vehicle import Vehicle

__all__ = ["LinearPlant", "linear_plant"]


@dataclass(frozen=True)
class LinearPlant:
    """The arrays of the linear model (see the module docstring).

    Attributes
    ----------
    vehicle : Vehicle
        The vehicle the model is of.
    A : ndarray, shape (9, 9)
        State matrix (eq 10 / 81).
    M : ndarray, shape (9, 6)
        Forces and moments to state derivatives, ``[J⁻¹; 0]`` (eq 82).
    Bl, Bnl : ndarray, shape (6, m)
        Linear and even-term effectiveness on X Y Z L M N (eq 33, 40).
    rows : list of int
        The authority axes' rows of X Y Z L M N.
    delta0 : ndarray, shape (m,)
        The healthy trim inputs (eq 48).
    F0 : ndarray, shape (6,)
        ``F(δ0)``, the effort at trim.
    lower, upper : ndarray, shape (m,)
        Input limits, SI.
    """

    vehicle: Vehicle
    A: np.ndarray
    M: np.ndarray
    Bl: np.ndarray
    Bnl: np.ndarray
    rows: list
    delta0: np.ndarray
    F0: np.ndarray
    lower: np.ndarray
    upper: np.ndarray

    @property
    def m(self) -> int:
        """Number of effectors."""
        return self.Bl.shape[1]

    @property
    def B_alloc(self) -> np.ndarray:
        """The allocators' linear model on the authority axes, ``Bl + Bnl diag(sign δ0)`` (n, m).

        The even terms are linearised about the trim; where ``|δ0|`` is below 0.1 % of
        the effector's range their slope is taken as zero (a drag term has no
        first-order effect at zero, and its sign there is arbitrary).
        """
        small = np.abs(self.delta0) <= 1e-3 * (self.upper - self.lower)
        return (self.Bl + self.Bnl * np.where(small, 0.0, np.sign(self.delta0)))[self.rows]

    def effort(self, delta: np.ndarray, gain: np.ndarray | float = 1.0) -> np.ndarray:
        """``F(δ)`` of the module docstring, for rows of ``delta`` (..., m) → (..., 6).

        Parameters
        ----------
        delta : ndarray, shape (..., m)
            Effector positions, SI.
        gain : ndarray or float
            After-actuator effect per effector (1: healthy).

        Returns
        -------
        ndarray, shape (..., 6)
        """
        return (gain * delta) @ self.Bl.T + (gain * np.abs(delta)) @ self.Bnl.T


def linear_plant(vehicle: Vehicle) -> LinearPlant:
    """The linear plant of ``vehicle`` about its healthy trim.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its A, mass, inertia, effectors and nominal effort u0).

    Returns
    -------
    LinearPlant

    Raises
    ------
    InputError
        When the healthy vehicle cannot trim (eq 48 leaves a residual): a closed loop about
        a point that is not an equilibrium has no meaning.
    """
    sol = trim(vehicle.Bl, vehicle.Bnl, vehicle.lower, vehicle.upper, vehicle.u0)
    delta0 = np.asarray(sol.delta, dtype=float)
    residual = vehicle.effort(delta0) - vehicle.u0
    scale = max(1.0, float(np.max(np.abs(vehicle.u0))))
    if np.max(np.abs(residual)) > 1e-6 * scale:
        raise InputError(
            f"{vehicle.name} cannot trim healthy (residual {np.max(np.abs(residual)):.3g} on the authority "
            "axes); the closed loop needs an equilibrium",
            source=vehicle.source,
            field="nominal_effort",
        )
    Bl, Bnl = vehicle.Bl_full, vehicle.Bnl_full
    F0 = Bl @ delta0 + Bnl @ np.abs(delta0)
    return LinearPlant(
        vehicle=vehicle,
        A=vehicle.A.copy(),
        M=vehicle.B,
        Bl=Bl,
        Bnl=Bnl,
        rows=vehicle.axis_rows,
        delta0=delta0,
        F0=F0,
        lower=vehicle.lower,
        upper=vehicle.upper,
    )
