"""The textbook aerodynamics source: today's estimates of :mod:`ftsizing.model.estimation`.

Strip theory with thin-airfoil flap effectiveness for the linear part of every
surface's column and Raymer's deployed-flap drag for its even part (eq 33 of the
sizing paper); :meth:`~ftsizing.model.configuration.Configuration.effectiveness`
assembles them. This module only selects the surfaces' columns.
"""

from __future__ import annotations

import numpy as np

__all__ = ["surface_columns"]


def surface_columns(design, values: dict, *, speed: float, density: float) -> np.ndarray:
    """The surfaces' columns (6, n_surfaces), linear and even parts together, SI per rad.

    Parameters
    ----------
    design : Configuration
    values : dict
        FAST-OAD name → SI value.
    speed, density : float
        Flight condition (q = ½ρV²).

    Returns
    -------
    ndarray, shape (6, n_surfaces)
    """
    n = len(design.spec.surfaces)
    return np.real(design.effectiveness(values, speed=speed, density=density))[:, :n]
