"""Sign-preserving quadratic-programming allocation (Simmons & Hodel 2004).

Each axis of the achieved command keeps the sign of the commanded one and does
not exceed it in magnitude, ``0 ≤ (B u)_i / v_i ≤ 1`` — i.e. the box
``min(0, v_i) ≤ (B u)_i ≤ max(0, v_i)`` (``(B u)_i = 0`` where ``v_i = 0``) —
and within that the command error is least, then the effort:

.. math::

    \\min_u\\ \\|S^{-1}(B u - v)\\|_2^2 + ε \\|W (u - u_p)\\|_2^2 \\quad \\text{s.t.}\\quad
    l ≤ u ≤ h, \\quad \\min(0, v) ≤ B u ≤ \\max(0, v)

with ``S = diag(s)`` Φ's half-widths per axis and ``W = diag(w)``, by default
``w_j = 1/(h_j - l_j)`` (normalised inputs). The problem is solved
lexicographically: first the exact reproduction ``B u = v`` with least effort
(an equality-constrained QP; the sign constraints hold trivially), and only if
that is infeasible — ``v`` outside Φ — the sign-constrained least-squares QP
above with ``ε`` small (1e-9). Both are strictly convex QPs, solved by DAQP, a dual
active-set solver for small dense QPs (Arnström, Bemporad and Axehill 2022).
Variables are scaled to ``x = u / (h - l)`` and commands to ``S⁻¹ v``; the
solution is clipped to the limits (DAQP's primal tolerance is 1e-6 in x).

References
----------
Simmons, A. T. and Hodel, A. S., "Control allocation for the X-33 using
existing and novel quadratic programming techniques", Proc. ACC 2004,
pp. 1701-1706 (the allocation paper's [11]); Arnström, D., Bemporad, A. and
Axehill, D., "A dual active-set solver for embedded quadratic programming
using recursive LDLᵀ updates", IEEE TAC 67(8), 2022.
"""

from __future__ import annotations

import daqp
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

__all__ = ["allocate", "allocate_many"]

LINEAR = False
_OPTIMAL, _INFEASIBLE = 1, -1
_EQ = 5


class _Scaled:
    """The problem in scaled variables: live effectors only, x = u / span, S⁻¹ v."""

    def __init__(self, pb, weights, u_pref, eps):
        self.pb = pb
        self.live = pb.span > 0
        self.u_fixed = np.where(self.live, 0.0, pb.lower)
        span = pb.span[self.live]
        self.span = span
        S = pb.axis_scale
        Bt = pb.B[:, self.live] * span / S[:, None]
        self.rows = np.flatnonzero(np.abs(Bt).max(axis=1, initial=0.0) > 0)
        self.Bt = np.ascontiguousarray(Bt[self.rows])
        self.zero_rows = np.setdiff1d(np.arange(pb.n), self.rows)
        w = (
            1.0 / np.maximum(pb.span, 1e-300)
            if weights is None
            else option_vector(weights, pb.m, "weights", positive=True)
        )
        self.w2 = (w[self.live] * span) ** 2
        up = option_vector(u_pref, pb.m, "u_pref", default=0.0)
        self.xp = up[self.live] / span
        self.lo = pb.lower[self.live] / span
        self.hi = pb.upper[self.live] / span
        self.S = S
        self.offset = pb.B @ self.u_fixed
        k = self.Bt.shape[1]
        self.H_eq = np.ascontiguousarray(np.diag(self.w2))
        self.f_eq = -self.w2 * self.xp
        self.H_ls = np.ascontiguousarray(self.Bt.T @ self.Bt + eps * np.diag(self.w2))
        self.eps = eps
        self.sense_eq = np.r_[np.zeros(k), np.full(len(self.rows), _EQ)].astype(np.int32)

    def solve(self, v, settings):
        vt_all = (v - self.offset) / self.S
        vt = vt_all[self.rows]
        x, it, status = None, 0, None
        if not np.any(np.abs(vt_all[self.zero_rows]) > 0):
            x, _, flag, info = daqp.solve(
                self.H_eq,
                self.f_eq,
                self.Bt,
                np.r_[self.hi, vt],
                np.r_[self.lo, vt],
                self.sense_eq,
                **settings,
            )
            it = info["iterations"]
            if flag != _OPTIMAL:
                x = None
        if x is None:
            f = -self.Bt.T @ vt - self.eps * self.w2 * self.xp
            sense = np.r_[np.zeros(len(self.lo)), np.where(vt == 0, _EQ, 0)].astype(np.int32)
            x, _, flag, info = daqp.solve(
                self.H_ls,
                f,
                self.Bt,
                np.r_[self.hi, np.maximum(vt, 0)],
                np.r_[self.lo, np.minimum(vt, 0)],
                sense,
                **settings,
            )
            it += info["iterations"]
            if flag != _OPTIMAL:
                status = NOT_CONVERGED if flag in (-2, -4) else SOLVER_ERROR
        u = self.u_fixed.copy()
        u[self.live] = np.clip(np.asarray(x), self.lo, self.hi) * self.span  # DAQP's primal tol
        return u, it, status


def allocate_many(
    B,
    lower,
    upper,
    V,
    *,
    weights=None,
    u_pref=None,
    eps: float = 1e-9,
    iter_limit: int = 1000,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
):
    """Sign-preserving allocation of every row of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    sc = _Scaled(pb, weights, u_pref, eps)
    settings = {"iter_limit": iter_limit}
    return solve_each(pb, lambda v: sc.solve(v, settings), rtol_u=rtol_u, rtol_v=rtol_v)


def allocate(B, lower, upper, v, **options):
    """Allocate one command by the sign-preserving QP.

    Parameters
    ----------
    weights : array_like (m,), optional
        Effort weights ``w`` (default ``1/(upper - lower)``).
    u_pref : array_like (m,), optional
        Preferred input (default 0, the trim).
    eps : float
        Effort weight of the least-squares stage, in scaled units.
    iter_limit : int
        DAQP's iteration limit; reaching it is ``"not_converged"``.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
