"""Weighted pseudo-inverse allocation.

.. math::

    \\min_u \\|W (u - u_p)\\|_2 \\ \\text{s.t.}\\ B u = v
    \\;\\Rightarrow\\; u = u_p + W^{-1} (B W^{-1})^{+} (v - B u_p), \\qquad W = \\mathrm{diag}(w)

Larger ``w_j`` makes effector j more expensive. ``weights="range"`` (default)
takes ``w_j = 1 / (upper_j - lower_j)``, the minimum-norm solution in inputs
normalised by their ranges, independent of units; a vector gives any other
weighting (e.g. GUAM's own allocation weights, see ``nasa_lpc``). An effector
with zero range gets ``W⁻¹_jj = 0`` (not used). Like the plain pseudo-inverse
it ignores the limits (``clip=True`` saturates afterwards).

References
----------
Durham, Bordignon and Beck, *Aircraft Control Allocation*, Wiley 2017, ch. 5
(the allocation paper's [7]); Johansen and Fossen, "Control allocation — a
survey", Automatica 49(5), 2013, §2.2.1.
"""

from __future__ import annotations

import numpy as np

from ftsizing.allocation._common import RTOL_U, RTOL_V, classify, option_vector, prepare, single
from ftsizing.allocation.attainable import check_box
from ftsizing.io.errors import InputError

__all__ = ["allocate", "allocate_many", "inverse_weights", "matrix"]

LINEAR = True


def inverse_weights(lower, upper, weights="range") -> np.ndarray:
    """Diagonal of ``W⁻¹``: ``1/w_j``, or the ranges for ``weights="range"``; 0 where unused."""
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    span = upper - lower
    if isinstance(weights, str):
        if weights != "range":
            raise InputError(f"unknown weights {weights!r}; expected 'range' or a vector", field="weights")
        return span.copy()
    w = option_vector(weights, len(span), "weights", positive=True)
    return np.where(span > 0, 1.0 / w, 0.0)


def matrix(B, lower, upper, *, weights="range", rcond: float = 1e-12) -> np.ndarray:
    """The allocator matrix ``P = W⁻¹ (B W⁻¹)⁺`` (m, n)."""
    B, lower, upper = check_box(B, lower, upper)
    winv = inverse_weights(lower, upper, weights)
    return winv[:, None] * np.linalg.pinv(B * winv, rcond=rcond)


def allocate_many(
    B,
    lower,
    upper,
    V,
    *,
    weights="range",
    u_pref=None,
    rcond: float = 1e-12,
    clip: bool = False,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
):
    """Weighted pseudo-inverse of every row of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    P = matrix(pb.B, pb.lower, pb.upper, weights=weights, rcond=rcond)
    up = option_vector(u_pref, pb.m, "u_pref", default=0.0)
    U = up + (pb.V - up @ pb.B.T) @ P.T
    if clip:
        U = np.clip(U, pb.lower, pb.upper)
    return classify(pb, U, rtol_u=rtol_u, rtol_v=rtol_v)


def allocate(B, lower, upper, v, **options):
    """Allocate one command by the weighted pseudo-inverse.

    Parameters
    ----------
    weights : 'range' or array_like (m,)
        Cost weights ``w``; ``'range'`` uses ``1 / (upper - lower)``.
    u_pref : array_like (m,), optional
        Preferred input (default 0, the trim).
    rcond, clip
        As :func:`ftsizing.allocation.pseudoinverse.allocate`.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
