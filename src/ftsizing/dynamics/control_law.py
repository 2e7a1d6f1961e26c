"""The control law: a linear-quadratic regulator on the virtual control.

The flight controller commands the virtual control ``ν`` (forces and moments on the
vehicle's authority axes, the allocators' input) from the state error,

.. math::

    ν = -K (x - x_{ref}),\\qquad K = R^{-1} B_ν^\\top P,

where ``P`` solves the continuous algebraic Riccati equation
``A^\\top P + P A - P B_ν R^{-1} B_ν^\\top P + Q = 0`` (Anderson & Moore, *Optimal
Control: Linear Quadratic Methods*, 1990, ch. 3; ``scipy.linalg.solve_continuous_are``)
for the healthy model, ``B_ν`` the columns of ``B = [J⁻¹; 0]`` (sizing paper eq 82) of
the authority axes. The weights follow Bryson's rule, ``Q = diag(1/x_max²)`` and
``R = diag(1/ν_max²)`` (Bryson & Ho, *Applied Optimal Control*, 1975, §5.4), with
``ν_max`` half the effort range of the healthy effectors on each axis and the
``x_max`` of :data:`STATE_SCALES`. The gains are those of the healthy model: the
controller does not change after a failure, the allocator does.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import solve_continuous_are

from ftsizing.dynamics.plant import LinearPlant
from ftsizing.io.errors import InputError

__all__ = ["STATE_SCALES", "bryson_weights", "lqr_gain"]

#: Bryson's ``x_max`` per state u v w (m/s), p q r (rad/s), φ θ ψ (rad).
STATE_SCALES = (2.0, 2.0, 2.0, *(math.radians(90.0),) * 3, *(math.radians(10.0),) * 3)


def bryson_weights(plant: LinearPlant, state_scales=STATE_SCALES) -> tuple[np.ndarray, np.ndarray]:
    """Bryson's weights ``Q = diag(1/x_max²)``, ``R = diag(1/ν_max²)``.

    Parameters
    ----------
    plant : LinearPlant
        The healthy plant; ``ν_max = ½ Σ_j |B_ij| (δ_max,j − δ_min,j)`` on each authority axis.
    state_scales : sequence of float, length 9
        The largest acceptable deviation of each state.

    Returns
    -------
    Q : ndarray, shape (9, 9)
    R : ndarray, shape (n, n)
    """
    scales = np.asarray(state_scales, dtype=float)
    B = np.abs(plant.Bl + plant.Bnl)[plant.rows]
    nu_max = 0.5 * B @ (plant.upper - plant.lower)
    if np.any(nu_max <= 0):
        raise InputError(
            "an authority axis has no effector acting on it; no LQR weight", field="authority_axes"
        )
    return np.diag(1.0 / scales**2), np.diag(1.0 / nu_max**2)


def lqr_gain(plant: LinearPlant, Q: np.ndarray | None = None, R: np.ndarray | None = None) -> np.ndarray:
    """The LQR gain ``K = R⁻¹ B_νᵀ P`` of the healthy plant (module docstring).

    Parameters
    ----------
    plant : LinearPlant
        The healthy plant.
    Q, R : ndarray, optional
        State (9, 9) and virtual-control (n, n) weights (default: :func:`bryson_weights`).

    Returns
    -------
    ndarray, shape (n, 9)

    Raises
    ------
    InputError
        When the Riccati equation has no stabilising solution (the authority axes do not
        reach every unstable mode).
    """
    if Q is None or R is None:
        Qb, Rb = bryson_weights(plant)
        Q = Qb if Q is None else Q
        R = Rb if R is None else R
    B_nu = plant.M[:, plant.rows]
    # the Riccati equation in the virtual control scaled by its weights, ν = N ν̃ with
    # N = diag(R)^-1/2: the same P, without R's spread (1e-11 to 1 on NASA's LPC) in the solver
    N = np.diag(1.0 / np.sqrt(np.diag(R)))
    try:
        P = solve_continuous_are(plant.A, B_nu @ N, Q, N @ R @ N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise InputError(
            f"no LQR gain for {plant.vehicle.name}: the authority axes {list(plant.vehicle.authority_axes)} "
            f"do not stabilise the model ({exc})",
            source=plant.vehicle.source,
            field="authority_axes",
        ) from None
    K = np.linalg.solve(R, B_nu.T @ P)
    closed = np.linalg.eigvals(plant.A - B_nu @ K)
    if np.max(closed.real) >= 0:
        raise InputError(
            f"the LQR closed loop of {plant.vehicle.name} is not stable (largest real part "
            f"{np.max(closed.real):.3g}); the authority axes do not reach every mode",
            source=plant.vehicle.source,
            field="authority_axes",
        )
    return K
