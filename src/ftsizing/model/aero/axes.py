"""Coefficients ↔ forces and moments: one mapping for every aerodynamics source.

ftsizing's axes: X forward, Y right, Z down, moments about the centre of gravity.
A column of derivatives (X, Y, Z, L, M, N) per rad of deflection and the same as
coefficients (C_D, C_Y, C_L, C_l, C_m, C_n) per rad are related by

.. math:: (X, Y, Z) = q S\\,(-C_D, C_Y, -C_L), \\qquad
          (L, M, N) = q S\\,(b\\,C_l, c\\,C_m, b\\,C_n)

(Etkin and Reid, *Dynamics of Flight*, 3rd ed., 1996, §2.4: lift and drag in
stability axes, moment coefficients on the span b and the chord c).
"""

from __future__ import annotations

import numpy as np

__all__ = ["COEFFICIENT_NAMES", "coefficients", "dimensional"]

#: Coefficient rows, in the order of the force rows X Y Z L M N they map to.
COEFFICIENT_NAMES = ("CD", "CY", "CL", "Cl", "Cm", "Cn")


def _scale(q, area, span, chord) -> np.ndarray:
    return q * area * np.array([-1.0, 1.0, -1.0, span, chord, span])


def dimensional(coeffs, q: float, area: float, span: float, chord: float) -> np.ndarray:
    """Forces (N) and moments (N m) from coefficients, per rad.

    Parameters
    ----------
    coeffs : array_like, shape (6,) or (6, m)
        C_D, C_Y, C_L, C_l, C_m, C_n.
    q : float
        Dynamic pressure, Pa.
    area, span, chord : float
        Reference area (m²), span and chord (m).

    Returns
    -------
    ndarray
        X, Y, Z, L, M, N, the shape of ``coeffs``.
    """
    c = np.asarray(coeffs, dtype=float)
    s = _scale(q, area, span, chord)
    return s * c if c.ndim == 1 else s[:, None] * c


def coefficients(columns, q: float, area: float, span: float, chord: float) -> np.ndarray:
    """Coefficients from forces and moments: the inverse of :func:`dimensional`.

    Parameters
    ----------
    columns : array_like, shape (6,) or (6, m)
        X, Y, Z (N) and L, M, N (N m).
    q, area, span, chord : float
        As :func:`dimensional` (q > 0).

    Returns
    -------
    ndarray
        C_D, C_Y, C_L, C_l, C_m, C_n.
    """
    c = np.asarray(columns, dtype=float)
    s = _scale(q, area, span, chord)
    return c / s if c.ndim == 1 else c / s[:, None]
