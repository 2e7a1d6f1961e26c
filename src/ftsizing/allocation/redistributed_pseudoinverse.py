"""Redistributed pseudo-inverse (cascaded generalised inverse) allocation.

Iterate, starting with every effector free (F = all, u = 0):

.. math::

    u_F = P_F \\big(v - B_{\\bar F} u_{\\bar F}\\big), \\qquad
    P_F = W_F^{-1} (B_F W_F^{-1})^{+}

then saturate every free effector that violates a limit at that limit and
remove it from F; stop when no free effector violates its limits (the command
is reproduced if ``B_F`` still reaches the remainder) or none is left. At most
m passes. ``weights=None`` (default) is the plain Moore–Penrose inverse of the
paper's baseline; ``'range'`` or a vector weight it as
:mod:`~ftsizing.allocation.weighted_pseudoinverse`. The result is always within
the limits; a command it cannot reach is ``"saturated"``.

Vectorised over commands: each pass groups the commands by their free set and
applies one pseudo-inverse per group.

References
----------
Durham, Bordignon and Beck, *Aircraft Control Allocation*, Wiley 2017, §5.3
(the allocation paper's [7]); Johansen and Fossen, "Control allocation — a
survey", Automatica 49(5), 2013, §2.2.1 (the paper's [8]); Bordignon, PhD
thesis, Virginia Tech 1996 (cascaded generalised inverses).
"""

from __future__ import annotations

import numpy as np

from ftsizing.allocation._common import RTOL_U, RTOL_V, classify, prepare, single
from ftsizing.allocation.weighted_pseudoinverse import inverse_weights

__all__ = ["allocate", "allocate_many"]

LINEAR = False


def _winv(lower, upper, weights) -> np.ndarray:
    if weights is None:
        return np.where(upper - lower > 0, 1.0, 0.0)
    return inverse_weights(lower, upper, weights)


def allocate_many(
    B, lower, upper, V, *, weights=None, rcond: float = 1e-12, rtol_u: float = RTOL_U, rtol_v: float = RTOL_V
):
    """Redistributed pseudo-inverse of every row of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    winv = _winv(pb.lower, pb.upper, weights)
    N, m = len(pb.V), pb.m
    U = np.zeros((N, m))
    free = np.tile(winv > 0, (N, 1))
    active = np.ones(N, dtype=bool)  # still iterating
    passes = np.zeros(N, dtype=int)
    tol = rtol_u * np.maximum(pb.span, 1e-300)
    for _ in range(m + 1):
        rows = np.flatnonzero(active)
        if rows.size == 0:
            break
        passes[rows] += 1
        masks, group = np.unique(free[rows], axis=0, return_inverse=True)
        for g, mask in enumerate(masks):
            r = rows[group.ravel() == g]
            fixed = np.where(mask, 0.0, U[r])
            rhs = pb.V[r] - fixed @ pb.B.T
            P = winv[mask][:, None] * np.linalg.pinv(pb.B[:, mask] * winv[mask], rcond=rcond)
            U[np.ix_(r, np.flatnonzero(mask))] = rhs @ P.T
        over = free & ((U < pb.lower - tol) | (U > pb.upper + tol))
        over[~active] = False
        U = np.where(over, np.clip(U, pb.lower, pb.upper), U)
        free &= ~over
        active &= over.any(axis=1) & free.any(axis=1)
    return classify(pb, U, rtol_u=rtol_u, rtol_v=rtol_v, iterations=passes)


def allocate(B, lower, upper, v, **options):
    """Allocate one command by the redistributed pseudo-inverse.

    Parameters
    ----------
    weights : None, 'range' or array_like (m,)
        Weights of the pseudo-inverse of each pass (None: Moore–Penrose).
    rcond : float
        Cut-off for small singular values.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
