"""Weighted least squares by an active-set method (Härkegård 2002).

.. math::

    \\min_{l ≤ u ≤ h}\\ \\|W_u (u - u_d)\\|_2^2 + γ \\|W_v (B u - v)\\|_2^2
    = \\min_{l ≤ u ≤ h} \\left\\| \\begin{bmatrix} \\sqrt γ\\, W_v B \\\\ W_u \\end{bmatrix} u
      - \\begin{bmatrix} \\sqrt γ\\, W_v v \\\\ W_u u_d \\end{bmatrix} \\right\\|_2^2

solved by the primal active-set iteration of QCAT's ``wls_alloc``: solve the
unconstrained least-squares step for the free inputs; if it stays within the
limits accept it and release the bound with the most negative Lagrange
multiplier (stop when none is negative), else step to the first limit hit and
fix that input there. Weights here are dimensionless: ``W_v = S⁻¹`` (Φ's
half-widths per axis) and ``W_u = diag(w)``, by default ``w_j = 1/(h_j - l_j)``.
A finite ``γ`` trades a command error of order ``1/γ`` (relative) for effort;
the default ``γ = 1e10`` keeps it near 1e-6 even with the LPC's weak
surfaces at hover while the stacked problem stays well conditioned (``√γ = 1e5``). Starts from the trim
(u = 0) with no active bound; reaching ``max_iter`` is ``"not_converged"``.

References
----------
Härkegård, O., "Efficient active set algorithms for solving constrained least
squares problems in aircraft control allocation", Proc. 41st IEEE CDC, 2002;
Härkegård, O., QCAT — Quadratic Control Allocation Toolbox (``wls_alloc.m``), 2004.
"""

from __future__ import annotations

import numpy as np

from ftsizing.allocation._common import (
    NOT_CONVERGED,
    RTOL_U,
    RTOL_V,
    option_vector,
    prepare,
    single,
    solve_each,
)

__all__ = ["allocate", "allocate_many", "wls_active_set"]

LINEAR = False


def wls_active_set(A, b, lo, hi, x0, *, max_iter: int = 100) -> tuple[np.ndarray, int, bool]:
    """``min ||A x - b||₂ s.t. lo ≤ x ≤ hi`` from a feasible ``x0`` with no active bound.

    Returns the solution, the iterations used and whether it converged.
    """
    x = np.clip(np.asarray(x0, dtype=float), lo, hi)
    k = len(x)
    W = np.zeros(k)  # -1 at lower, +1 at upper, 0 free
    W[(x <= lo) & (lo < hi)] = -1.0
    W[(x >= hi) & (lo < hi)] = 1.0
    W[lo == hi] = 1.0  # fixed inputs never free
    d = b - A @ x
    for it in range(1, max_iter + 1):
        free = W == 0
        p = np.zeros(k)
        if free.any():
            p[free] = np.linalg.lstsq(A[:, free], d, rcond=None)[0]
        x_opt = x + p
        bad = free & ((x_opt < lo) | (x_opt > hi))
        if not bad.any():
            x = x_opt
            d = b - A @ x
            lam = W * (A.T @ d)
            lam[lo == hi] = 0.0
            if np.all(lam >= -1e-12 * max(1.0, float(np.abs(A.T @ b).max(initial=0.0)))):
                return x, it, True
            j = int(np.argmin(lam))
            W[j] = 0.0
        else:
            with np.errstate(divide="ignore", invalid="ignore"):
                dist = np.where(free & (p < 0), (lo - x) / p, np.where(free & (p > 0), (hi - x) / p, np.inf))
            j = int(np.argmin(dist))
            alpha = min(max(float(dist[j]), 0.0), 1.0)
            x = x + alpha * p
            x[j] = lo[j] if p[j] < 0 else hi[j]
            d = b - A @ x
            W[j] = np.sign(p[j])
    return x, max_iter, False


def allocate_many(
    B,
    lower,
    upper,
    V,
    *,
    weights=None,
    u_pref=None,
    gamma: float = 1e10,
    max_iter: int = 100,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
):
    """WLS allocation of every row of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    live = pb.span > 0
    span = np.where(live, pb.span, 1.0)
    w = 1.0 / span if weights is None else option_vector(weights, pb.m, "weights", positive=True)
    ud = option_vector(u_pref, pb.m, "u_pref", default=0.0)
    S = pb.axis_scale
    # scaled inputs x = u / span: A = [√γ S⁻¹ B D; W_u D]
    Bx = pb.B * span / S[:, None]
    Wx = np.diag(w * span)
    A = np.vstack([np.sqrt(gamma) * Bx, Wx])
    lo, hi = pb.lower / span, pb.upper / span
    x0 = np.clip(np.zeros(pb.m), lo, hi)

    def solve(v):
        b = np.r_[np.sqrt(gamma) * v / S, w * ud]
        x, it, ok = wls_active_set(A, b, lo, hi, x0, max_iter=max_iter)
        return x * span, it, None if ok else NOT_CONVERGED

    return solve_each(pb, solve, rtol_u=rtol_u, rtol_v=rtol_v)


def allocate(B, lower, upper, v, **options):
    """Allocate one command by active-set weighted least squares.

    Parameters
    ----------
    weights : array_like (m,), optional
        Effort weights ``w`` (default ``1/(upper - lower)``).
    u_pref : array_like (m,), optional
        Desired input ``u_d`` (default 0, the trim).
    gamma : float
        Weight of the command error relative to the effort.
    max_iter : int
        Active-set iterations before ``"not_converged"``.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
