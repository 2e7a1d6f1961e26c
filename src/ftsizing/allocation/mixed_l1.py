"""Mixed L1 optimisation (Bodson 2002): least absolute error, then least absolute effort.

.. math::

    \\min_u\\ \\|S^{-1}(B u - v)\\|_1 + ε\\,\\|W (u - u_p)\\|_1 \\quad\\text{s.t.}\\quad l ≤ u ≤ h

as the linear programme with error slacks ``e⁺, e⁻ ≥ 0`` and effort slacks
``u⁺, u⁻ ≥ 0`` (``u = u_p + u⁺ - u⁻``):

.. math::

    \\min\\ \\mathbf 1^\\top S^{-1}(e^+ + e^-) + ε\\, w^\\top (u^+ + u^-) \\quad\\text{s.t.}\\quad
    B (u^+ - u^-) - e^+ + e^- = v - B u_p,\\quad
    0 ≤ u^+ ≤ (h - u_p)^+,\\ 0 ≤ u^- ≤ (u_p - l)^+

``S = diag(s)`` (Φ's half-widths per axis) and ``w_j = 1/(h_j - l_j)`` by
default make both terms dimensionless. An L1 penalty is exact: for ``ε`` below
a threshold (the LP's dual bound) an attainable command is reproduced exactly,
so ``ε`` small gives the paper's "error first, then effort". An effector whose
scaled effect is below ``ε`` is not worth its effort, so ``ε`` must stay below
the weakest useful effector (default 1e-6: at hover the LPC's surfaces are
about 1e-5 of Φ per unit of range).
``u_p`` must lie within the limits (default 0, the trim). Only the row bounds
change from command to command: one HiGHS model, warm-started, serves all.

References
----------
Bodson, M., "Evaluation of optimization methods for control allocation",
JGCD 25(4), 2002, §III.B (the allocation paper's [9]); Luenberger and Ye,
*Linear and Nonlinear Programming*, 3rd ed., Springer 2008 (the paper's [10]).
"""

from __future__ import annotations

import numpy as np

from ftsizing.allocation._common import (
    NOT_CONVERGED,
    RTOL_U,
    RTOL_V,
    SOLVER_ERROR,
    option_vector,
    prepare,
    single,
    solve_each,
)
from ftsizing.allocation._highs import INF, HighsLP
from ftsizing.io.errors import InputError

__all__ = ["allocate", "allocate_many"]

LINEAR = False


def allocate_many(
    B,
    lower,
    upper,
    V,
    *,
    weights=None,
    u_pref=None,
    eps: float = 1e-6,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
):
    """Mixed-L1 allocation of every row of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    n, m = pb.n, pb.m
    up = option_vector(u_pref, m, "u_pref", default=0.0)
    if np.any(up < pb.lower) or np.any(up > pb.upper):
        if u_pref is not None:
            raise InputError("preferred input outside the limits", field="u_pref")
        up = np.clip(up, pb.lower, pb.upper)  # trim outside the limits: nearest admissible
    w = (
        1.0 / np.maximum(pb.span, 1e-300)
        if weights is None
        else option_vector(weights, m, "weights", positive=True)
    )
    S = pb.axis_scale
    cost = np.r_[eps * w, eps * w, np.ones(2 * n)]
    A = np.c_[pb.B / S[:, None], -pb.B / S[:, None], -np.eye(n), np.eye(n)]
    col_lo = np.zeros(2 * m + 2 * n)
    col_hi = np.r_[np.maximum(pb.upper - up, 0), np.maximum(up - pb.lower, 0), np.full(2 * n, INF)]
    rhs0 = (pb.V[0] - pb.B @ up) / S if len(pb.V) else np.zeros(n)
    lp = HighsLP(cost, A, rhs0, rhs0, col_lo, col_hi)
    rows = np.arange(n)

    def solve(v):
        rhs = (v - pb.B @ up) / S
        lp.set_row_bounds(rows, rhs, rhs)
        x, st, it = lp.solve()
        if x is None:
            return up, it, NOT_CONVERGED if st == "not_converged" else SOLVER_ERROR
        return np.clip(up + x[:m] - x[m : 2 * m], pb.lower, pb.upper), it, None  # HiGHS' primal tol

    return solve_each(pb, solve, rtol_u=rtol_u, rtol_v=rtol_v)


def allocate(B, lower, upper, v, **options):
    """Allocate one command by mixed-L1 optimisation.

    Parameters
    ----------
    weights : array_like (m,), optional
        Effort weights ``w`` (default ``1/(upper - lower)``).
    u_pref : array_like (m,), optional
        Preferred input within the limits (default 0, the trim).
    eps : float
        Weight of the effort term relative to the (scaled) error term.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
