r"""The rotor column of the sizing paper's eqs 34-36, and rotor positions, in body axes.

Body axes: X forward, Y right, Z down, origin at the centre of gravity; the six
efforts are (X, Y, Z, L, M, N), the moments about the centre of gravity

.. math:: (L, M, N) = r \times F = (y F_z - z F_y,\ z F_x - x F_z,\ x F_y - y F_x).

A rotor of max thrust f at r = (x, y, z) whose shaft lies along the body axis A
(X, Y or Z) and thrusts along ±A (a lift rotor along −Z, a pusher along +X) gives,
per unit thrust setting (sizing paper eq 34: F = f t̂; eq 35: r × F; eq 36: the
reactive torque ω C_Q ρ n² D⁵ = ω (C_Q D / C_T) f),

.. math:: b = \bigl(f\,\hat t,\ r \times f\,\hat t\bigr) + \omega\, k\, f\, \hat e_{M(A)},
          \qquad k = C_Q D / C_T,

with e_M(A) the moment axis about A (L for X, M for Y, N for Z).

Spin sign convention
    ω = +1 when the rotor turns counter-clockwise seen looking along the positive
    body axis of its shaft (from above a lift rotor, Z pointing down; from behind
    a pusher): the air's reaction on the airframe is then a positive moment about
    that axis (+N for a lift rotor, +L for a pusher), whichever way the rotor
    thrusts. ω = −1 turns the other way. A lift rotor at (x, y, 0) thus has
    Z = −f, L = −y f, M = x f, N = ω k f (Du et al., JGCD 2015, with P = +1).

Positions
    A rotor on an arm of length a at azimuth ψ, measured from the nose (+X)
    towards the right (+Y) (a positive rotation about the downward Z axis,
    clockwise seen from above), is at x = a cos ψ, y = a sin ψ.
"""

from __future__ import annotations

import numpy as np

__all__ = ["AXES", "moments", "rotor_column", "rotor_polar_position"]

#: The six efforts, in the order of every column.
AXES = ("X", "Y", "Z", "L", "M", "N")
_FORCE_AXES = ("X", "Y", "Z")


def moments(force, position):
    r"""The six efforts (X Y Z L M N) of ``force`` applied at ``position``: F and r × F.

    .. math:: (L, M, N) = (y F_z - z F_y,\ z F_x - x F_z,\ x F_y - y F_x)

    (body axes, moments about the centre of gravity; sizing paper eq 35).
    Complex-step safe.

    Parameters
    ----------
    force : sequence of 3
        (F_x, F_y, F_z), N.
    position : sequence of 3
        (x, y, z) of the point of application, m.

    Returns
    -------
    ndarray, shape (6,)
    """
    fx, fy, fz = force
    x, y, z = position
    return np.array([fx, fy, fz, y * fz - z * fy, z * fx - x * fz, x * fy - y * fx])


def _thrust_direction(thrust_axis: str) -> tuple[int, bool]:
    """``'-Z'`` → (2, True): the force axis and whether the thrust is along its negative."""
    if len(thrust_axis) != 2 or thrust_axis[0] not in "+-" or thrust_axis[1] not in _FORCE_AXES:
        raise ValueError(f"thrust axis: expected one of ±X, ±Y, ±Z, got {thrust_axis!r}")
    return _FORCE_AXES.index(thrust_axis[1]), thrust_axis[0] == "-"


def rotor_column(thrust_axis: str, f_max, x, y, spin, torque_ratio, *, z=0.0):
    r"""Derivatives (6,) of a rotor per unit thrust setting (sizing paper eqs 34-36).

    .. math:: b = \bigl(f\,\hat t,\ r \times f\,\hat t\bigr) + \omega\, k\, f\, \hat e_{M(A)}

    (module docstring: body axes, spin convention). A lift rotor (``'-Z'``) at
    (x, y, 0): Z = −f, L = −y f, M = x f, N = ω k f; a pusher (``'+X'``) at
    (x, y, 0): X = f, N = −y f, L = ω k f. Complex-step safe (no ``abs``).

    Parameters
    ----------
    thrust_axis : {'-Z', '+X', '+Z', '-X', '+Y', '-Y'}
        Body axis and sense of the thrust t̂: a lift rotor thrusts along −Z
        (Z points down), a pusher along +X.
    f_max : float
        Max thrust f, N.
    x, y : float
        Position, m (body axes, from the centre of gravity).
    spin : {+1, -1}
        ω of eq 36 (module docstring).
    torque_ratio : float
        k = C_Q D / C_T, m: the reactive torque is ω k f (eq 36 over eq 34).
    z : float
        Height of the rotor below the centre of gravity, m.

    Returns
    -------
    ndarray, shape (6,)
        On X Y Z L M N.
    """
    a, negative = _thrust_direction(thrust_axis)
    force = [0.0 * f_max, 0.0 * f_max, 0.0 * f_max]
    force[a] = -f_max if negative else f_max
    reactive = np.zeros(6)
    reactive[3 + a] = 1.0
    return moments(force, (x, y, z)) + reactive * (spin * torque_ratio * f_max)


def rotor_polar_position(arm, azimuth):
    r"""A rotor's (x, y) in body axes from its arm length and azimuth.

    .. math:: x = a \cos\psi, \qquad y = a \sin\psi

    ψ from the nose (+X) towards the right (+Y), a positive rotation about the
    downward Z axis (module docstring). This is Du et al.'s (JGCD 2015)
    convention: rotor i at ψ = (i−1)·60° has L = −a sin ψ_i and M = a cos ψ_i per
    unit upward thrust, i.e. L = −y, M = x.

    Parameters
    ----------
    arm : float or ndarray
        Arm length a, m (complex-step safe).
    azimuth : float or ndarray
        ψ, rad.

    Returns
    -------
    x, y : float or ndarray
        m; Python floats times ``arm`` for a scalar azimuth.
    """
    c, s = np.cos(azimuth), np.sin(azimuth)
    if np.ndim(c) == 0:
        c, s = float(c), float(s)
    return arm * c, arm * s
