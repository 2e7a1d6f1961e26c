r"""Analytic gradient of XACAI (sizing paper, eq 43) from its binding facet pair.

For a regular binding subset S (its n−1 columns of the linearised matrix
B = B_l + B_nl span n−1 dimensions, eq 38), with unit normal ξ ⊥ b_j (j ∈ S),
the distance of eq 43 is

.. math::

    d = \sum_{i\notin S}\big(\tfrac12\Delta_i|\xi^\top b_{l,i}|
        + \tfrac12\Delta^{nl}_i|\xi^\top b_{nl,i}|\big)
        - |\xi^\top(F_c - u_0)|,\qquad F_c = B_l c + B_{nl} c^{nl},

Δ, c (Δ^nl, c^nl) the widths and centres of the δ (|δ|) ranges. With
s = sign(ξᵀ(F_c − u0)) and g = ∂d/∂ξ = Σ_{i∉S} ½Δ_i sgn(ξᵀb_l,i) b_l,i + ½Δ^nl_i
sgn(ξᵀb_nl,i) b_nl,i − s (F_c − u0), the normal moves with its own columns only:
ξᵀ b_j = 0 and ξᵀξ = 1 give dξ = −A (AᵀA)⁻¹ (dAᵀ ξ), A = B[:, S], hence

.. math::

    \frac{\partial d}{\partial b_{l,j}} = \frac{\partial d}{\partial b_{nl,j}}
        \mathrel{+}= -y_j\,\xi,\quad y = (A^\top A)^{-1}A^\top g \quad (j\in S),

beside the direct terms ½Δ_i sgn(ξᵀb_l,i) ξ [i ∉ S] − s c_i ξ (and with nl),
∂d/∂u0 = s ξ, and the limits through Δ, c and the |δ| range. Du's sign rule
(a negative index is −min |d_k|) multiplies the gradient by the sign it applies.

Where it is not defined: a degenerate binding subset (parallel columns, the
minimum over a null-space sphere; this is where XACAI is discontinuous, e.g. the
symmetric ailerons, see :func:`ftsizing.xacai`), a value reported as 0, or a
range of |δ| whose end is a tie (symmetric limits: ∂/∂ limits is a kink). The
gradient is then NaN (the tie: the one-sided value of the larger end, upper first).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.authority import xacai
from ftsizing.controllability.exact_index import ExactIndexGradient

__all__ = ["XACAIGradient", "xacai_gradient"]


@dataclass(frozen=True)
class XACAIGradient(ExactIndexGradient):
    """∂XACAI/∂(Bl, Bnl, lower, upper, u0); NaN where XACAI is not differentiable
    (``regular`` false), the fields of :class:`~ftsizing.controllability.exact_index.ExactIndexGradient`."""

    regular: bool = True


def _nan(value, n, m):
    return XACAIGradient(
        value,
        np.full((n, m), np.nan),
        np.full((n, m), np.nan),
        np.full(m, np.nan),
        np.full(m, np.nan),
        np.full(n, np.nan),
        False,
    )


def abs_range_partials(lower, upper):
    """|δ| range ends (lo, hi) and d(lo, hi)/d(lower, upper), per column."""
    straddle = (lower <= 0) & (upper >= 0)
    up_big = np.abs(upper) >= np.abs(lower)
    hi = np.where(up_big, np.abs(upper), np.abs(lower))
    dhi_dup = np.where(up_big, np.sign(upper), 0.0)
    dhi_dlo = np.where(up_big, 0.0, np.sign(lower))
    lo = np.where(straddle, 0.0, np.where(up_big, np.abs(lower), np.abs(upper)))
    dlo_dup = np.where(straddle | up_big, 0.0, np.sign(upper))
    dlo_dlo = np.where(straddle | ~up_big, 0.0, np.sign(lower))
    return lo, hi, (dlo_dlo, dlo_dup), (dhi_dlo, dhi_dup)


def xacai_gradient(Bl, Bnl, lower, upper, u0, *, index=None) -> XACAIGradient:
    """Analytic gradient of :func:`ftsizing.xacai` (``degenerate='min'``) at a regular binding subset.

    Parameters are those of :func:`ftsizing.xacai`; ``index`` an already computed result.
    """
    Bl, Bnl = np.asarray(Bl, float), np.asarray(Bnl, float)
    lower, upper, u0 = (np.asarray(a, float).reshape(-1) for a in (lower, upper, u0))
    n, m = Bl.shape
    r = xacai(Bl, Bnl, lower, upper, u0) if index is None else index
    S = list(r.binding)
    if r.value == 0.0 or len(S) != n - 1:
        return _nan(r.value, n, m)
    A = (Bl + Bnl)[:, S]
    U, sv, _ = np.linalg.svd(A, full_matrices=True)
    if sv[-1] <= 1e-9 * max(sv[0], 1e-300):
        return _nan(r.value, n, m)  # degenerate subset: XACAI is discontinuous there
    xi = U[:, -1]
    alo, ahi, dalo, dahi = abs_range_partials(lower, upper)
    half, c = 0.5 * (upper - lower), 0.5 * (upper + lower)
    half_nl, c_nl = 0.5 * (ahi - alo), 0.5 * (ahi + alo)
    out = np.ones(m, bool)
    out[S] = False
    pl, pnl = xi @ Bl, xi @ Bnl
    e = Bl @ c + Bnl @ c_nl - u0
    s = np.sign(xi @ e) or 1.0
    sl, snl = np.sign(pl) * out, np.sign(pnl) * out
    g = Bl @ (half * sl) + Bnl @ (half_nl * snl) - s * e
    y = np.linalg.solve(A.T @ A, A.T @ g)
    gBl = np.outer(xi, half * sl - s * c)
    gBnl = np.outer(xi, half_nl * snl - s * c_nl)
    gBl[:, S] -= np.outer(xi, y)
    gBnl[:, S] -= np.outer(xi, y)
    # limits: half = (up − lo)/2, c = (up + lo)/2, and the |δ| range
    w_half, w_c = np.abs(pl) * out, -s * pl
    w_half_nl, w_c_nl = np.abs(pnl) * out, -s * pnl
    d_ahi = 0.5 * (w_half_nl + w_c_nl)
    d_alo = 0.5 * (-w_half_nl + w_c_nl)
    gup = 0.5 * (w_half + w_c) + d_ahi * dahi[1] + d_alo * dalo[1]
    glo = 0.5 * (-w_half + w_c) + d_ahi * dahi[0] + d_alo * dalo[0]
    gu0 = s * xi
    d_k = float(g @ xi)  # the subset's d (eq 43)
    if abs(abs(d_k) - abs(r.value)) > 1e-8 * max(1.0, abs(r.value)):
        return _nan(r.value, n, m)
    sign = 1.0 if r.value > 0 else -float(np.sign(d_k))  # Du's rule: −|d_k|
    return XACAIGradient(r.value, sign * gBl, sign * gBnl, sign * glo, sign * gup, sign * gu0, True)
