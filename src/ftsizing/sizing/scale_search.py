r"""The smallest uniform scale of some effectors' sizes that makes every case hold.

Both the MDAO loop's required T/W and area ratios and the FAST-UAV adapter's
required thrust ask the same question: the smallest factor k in [k_low, k_cap]
by which to scale some columns' limits (a rotor effector group's max thrust, T/W ∝ k;
a surface effector group's area, sizing paper eq 34-37: effectiveness ∝ size) so that
every constrained failure case j keeps its margin

.. math:: m(k) = \min_j \bigl(\rho_j(k) - \alpha\, \rho_{ref}\bigr) \ge 0

(sizing paper eq 51). :func:`smallest_passing_scale` answers it for any margin
function; the callers build m(k) from their own index.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.optimize import brentq

__all__ = ["smallest_passing_scale"]


def smallest_passing_scale(
    margin: Callable[[float], float],
    k_low: float,
    k_cap: float,
    *,
    grid: int | None = None,
    rtol: float = 1e-6,
    xtol: float = 1e-12,
) -> tuple[float, bool]:
    r"""Smallest k in [``k_low``, ``k_cap``] with ``margin(k) >= 0``, and whether one exists.

    .. math:: k^* = \min \{k \in [k_{low}, k_{cap}] : m(k) \ge 0\}

    Two root finders, for the two kinds of margin the callers have:

    ``grid=None`` — bisection, for a margin non-decreasing in k
        Exact when m is monotone, as the exact index of a column whose range holds
        0 is (scaling it only enlarges the attainable set; the proof is at
        :func:`ftsizing.max_exact_index`). Only the sign of m is read, so m may
        stop at its first failing case. ``(k_low, True)`` if k_low passes,
        ``(k_cap, False)`` if k_cap fails; else [lo, hi] is halved until
        hi − lo ≤ ``rtol`` · hi, and the passing end hi is returned.
    ``grid=N`` — a geometric grid, then Brent's method, for a margin not known to be monotone
        N scales from k_low to k_cap (``numpy.geomspace``); the first that passes
        and the one before it bracket the root, which Brent's method refines to
        ``xtol`` and ``rtol`` (:func:`scipy.optimize.brentq`). The first grid
        point is returned when it passes; ``(k_cap, False)`` when none does. m
        must then be continuous, its value (not only its sign) is used.

    Parameters
    ----------
    margin : callable
        k ↦ m(k); k passes when m(k) ≥ 0.
    k_low, k_cap : float
        The interval searched (k_low ≤ k_cap; k_low > 0 with a grid).
    grid : int, optional
        Number of grid scales; None for bisection.
    rtol : float
        Relative tolerance on k (bisection: of the bracket's width to its upper
        end; Brent: ``brentq``'s ``rtol``).
    xtol : float
        Brent's absolute tolerance (unused by bisection).

    Returns
    -------
    k : float
    met : bool
        False when no scale up to ``k_cap`` passes (k is then ``k_cap``).
    """
    if grid is None:
        return _bisection(margin, float(k_low), float(k_cap), rtol)
    return _grid_brent(margin, k_low, k_cap, grid, rtol, xtol)


def _bisection(margin, k_low: float, k_cap: float, rtol: float) -> tuple[float, bool]:
    """Bisection on the sign of a non-decreasing margin (see :func:`smallest_passing_scale`)."""
    if margin(k_low) >= 0.0:
        return k_low, True
    if not margin(k_cap) >= 0.0:
        return k_cap, False
    lo, hi = k_low, k_cap
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if margin(mid) >= 0.0 else (mid, hi)
    return hi, True


def _grid_brent(margin, k_low, k_cap, grid: int, rtol: float, xtol: float) -> tuple[float, bool]:
    """First passing scale of a geometric grid, refined by Brent (see :func:`smallest_passing_scale`)."""
    scales = np.geomspace(k_low, k_cap, grid)
    for i, k in enumerate(scales):
        if margin(k) >= 0.0:
            if i == 0:
                return float(k), True
            return float(brentq(margin, scales[i - 1], k, xtol=xtol, rtol=rtol)), True
    return float(k_cap), False
