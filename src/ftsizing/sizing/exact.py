"""Exact solver of the sizing allocation (eq 52): authority rows, cuts, one QP per sign pattern.

Used by :func:`ftsizing.sizing.problem.size_case`, which binds the case (a ``_Bound``:
live columns ``Bl``, ``Bnl``, limits, u0', resizable mask, caps, requirement
α ρ_ref and the index geometry) and documents the method. Here:

* the authority requirement as rows G K ≥ g over the live sizing factors, and
  its cuts (:mod:`~ftsizing.sizing.cut_pool`);
* per sign pattern of the live surfaces with even terms, the convex QP in
  x = [w, k] (w = K δ), weighted (eq 52) or lexicographic, solved by DAQP;
* the certification loop: patterns solved against the pool are lower bounds;
  the best one is re-solved if its pool is stale, checked exactly, cut if
  needed, and returned when it passes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.sign_search import qp
from ftsizing.controllability.trim import sign_patterns
from ftsizing.sizing.cut_pool import (
    MAX_ROUNDS,
    CutPool,
    authority_infeasibility,
    infeasible_reason,
    initial_pool,
    violated_cuts,
)

__all__ = ["QP_FLAGS", "best_pattern", "constraint_system", "solve_exact", "solve_pattern"]


# ----------------------------------------------------------------- pattern QP
@dataclass
class _Sol:
    """Solution of one sign pattern: w, live K, the eq 52 terms, the pool version used."""

    w: np.ndarray
    K: np.ndarray
    alloc: float
    energy: float
    sizing: float
    stamp: int

    def objective(self, lam, eps) -> float:
        return self.alloc + lam * self.energy + eps * self.sizing


def _pattern_constraints(b, lo_s, hi_s, pool: CutPool):
    """Bounds and rows over x = [w (ml), k_R]: lo ≤ [x; A x] ≤ hi.

    Resizable i: k_i lo_s,i ≤ w_i ≤ k_i hi_s,i (rows; a zero limit is a simple
    bound), 1 ≤ k_i ≤ cap_i; frozen i: lo_s,i ≤ w_i ≤ hi_s,i; then the pool's
    authority rows G K ≥ g with the frozen factors at 1.
    """
    over = pool.over(b.resize)
    A, lo, hi, _ = constraint_system(b, lo_s, hi_s, over.G, over.rhs)
    return A, lo, hi


def constraint_system(b, lo_s, hi_s, G_R, rhs, n_e=0, n_extra=0):
    """:func:`_pattern_constraints` over x = [w, k_R, e (n_e)] with authority rows (G_R, rhs).

    The bounds of w = Kδ (:mod:`~ftsizing.sizing.problem`, 1.), k_i δ_min,i ≤ w_i ≤ k_i δ_max,i on the
    pattern's half-ranges, as rows: w_i − hi_s,i k_i ≤ 0 for the resizable i with
    hi_s,i ≠ 0, then w_i − lo_s,i k_i ≥ 0 for those with lo_s,i ≠ 0; then the
    authority rows G_R k_R ≥ rhs; then ``n_extra`` rows left to the caller (zero,
    bounds unset), from row ``r0``. The e columns have zero coefficients and
    0 ≤ e ≤ ∞.

    Parameters
    ----------
    b : bound case
        The case bound by :func:`ftsizing.sizing.problem.bind`.
    lo_s, hi_s : ndarray, shape (live effectors,)
        The sign pattern's half-ranges of δ.
    G_R, rhs : ndarray
        Authority rows over k_R and their right-hand sides (:meth:`CutPool.over`).
    n_e : int, optional
        Extra columns e.
    n_extra : int, optional
        Extra rows left to the caller.

    Returns
    -------
    A : ndarray
        The rows.
    lo, hi : ndarray
        Bounds over [x; A x].
    r0 : int
        The first of the caller's rows.
    """
    ml = b.lower.size
    R = b.resize.nonzero()[0]
    nr = R.size
    nx = ml + nr
    hi_R, lo_R = hi_s[R], lo_s[R]
    jh, jl = hi_R.nonzero()[0], lo_R.nonzero()[0]
    nh, nl, na = jh.size, jl.size, rhs.size
    r0 = nh + nl + na
    A = np.zeros((r0 + n_extra, nx + n_e))
    ch, cl = R[jh], R[jl]
    ih, il = np.arange(nh), np.arange(nh, nh + nl)
    A[ih, ch] = 1.0
    A[ih, ml + jh] = -hi_R[jh]
    A[il, cl] = 1.0
    A[il, ml + jl] = -lo_R[jl]
    A[nh + nl : r0, ml:nx] = G_R
    nv = nx + n_e
    lo, hi = np.empty(nv + r0 + n_extra), np.empty(nv + r0 + n_extra)
    # w: the frozen ones in their (pattern) range; a resizable one is bounded by its rows,
    # or by 0 where its limit is 0
    lo[:ml], hi[:ml] = lo_s, hi_s
    lo[R], hi[R] = 0.0, 0.0
    lo[cl], hi[ch] = -np.inf, np.inf
    lo[ml:nx], hi[ml:nx] = 1.0, b.caps[R]
    lo[nx:nv], hi[nx:nv] = 0.0, np.inf
    k = nv
    lo[k : k + nh], hi[k : k + nh] = -np.inf, 0.0
    k += nh
    lo[k : k + nl], hi[k : k + nl] = 0.0, np.inf
    k += nl
    lo[k : k + na], hi[k : k + na] = rhs, np.inf
    return A, lo, hi, r0


def _terms(b, w, K):
    r = b.Bl @ w + b.Bnl @ np.abs(w) - b.u
    return float(r @ r), float(w @ w), float((K - 1) @ (K - 1))


def _unpack(b, x):
    ml = b.lower.size
    K = np.ones(ml)
    K[b.resize] = x[ml:]
    return x[:ml], K


def _weighted(b, M, cons, lam, eps):
    A, lo, hi = cons
    ml, nr = b.lower.size, int(b.resize.sum())
    H = np.zeros((ml + nr, ml + nr))
    H[:ml, :ml] = 2 * (M.T @ M + lam * np.eye(ml))
    k = np.arange(ml, ml + nr)
    H[k, k] = 2 * eps
    f = np.empty(ml + nr)
    f[:ml], f[ml:] = -2 * M.T @ b.u, -2 * eps
    x, flag = qp(H, f, A, lo, hi)
    return (x, flag), 1


def _lexicographic(b, M, cons, lo_s, hi_s):
    """Allocation, then sizing, then energy; each stage keeps the optimal effort v* = M w."""
    A, lo, hi = cons
    ml, nr = b.lower.size, int(b.resize.sum())
    n = b.u.size
    H = np.zeros((ml + nr, ml + nr))
    H[:ml, :ml] = 2 * M.T @ M
    x, flag = qp(H, np.concatenate([-2 * M.T @ b.u, np.zeros(nr)]), A, lo, hi, prox=True)
    if flag < 1:
        return (x, flag), 1
    v = M @ x[:ml]
    tv = 1e-9 * max(1.0, float(np.abs(b.u).max()))
    A2 = np.vstack([A, np.hstack([M, np.zeros((n, nr))])])
    lo2, hi2 = np.concatenate([lo, v - tv]), np.concatenate([hi, v + tv])
    H2 = np.zeros_like(H)
    H2[ml:, ml:] = 2 * np.eye(nr)
    x2, flag = qp(H2, np.concatenate([np.zeros(ml), -2 * np.ones(nr)]), A2, lo2, hi2, prox=True)
    if flag < 1:
        return (x2, flag), 2
    _, K = _unpack(b, x2)
    w, flag = qp(
        2 * np.eye(ml),
        np.zeros(ml),
        M,
        np.concatenate([lo_s * K, v - 2 * tv]),
        np.concatenate([hi_s * K, v + 2 * tv]),
    )
    return (np.concatenate([w, K[b.resize]]), flag), 3


def solve_pattern(b, pattern, pool, mode, lam, eps):
    """One sign pattern's convex QP(s) of eq 52 against the pool's authority rows.

    Parameters
    ----------
    b : bound case
        The case bound by :func:`ftsizing.sizing.problem.bind`.
    pattern : tuple
        (s, lo_s, hi_s): the signs of the even terms and the matching half-ranges
        (:func:`~ftsizing.controllability.trim.sign_patterns`).
    pool : CutPool
        The authority rows.
    mode : {'weighted', 'lexicographic'}
        One QP of eq 52's weighted sum, or allocation, then sizing, then energy.
    lam, eps : float
        Weights of the energy and sizing terms (weighted mode).

    Returns
    -------
    solution : _Sol or None
        w, K, the three terms and the pool version solved against; None when DAQP fails.
    flag : int
        DAQP's exit flag (below 1: :data:`QP_FLAGS`).
    count : int
        QPs solved.
    """
    s, lo_s, hi_s = pattern
    M = b.Bl + b.Bnl * s
    cons = _pattern_constraints(b, lo_s, hi_s, pool)
    if mode == "weighted":
        (x, flag), count = _weighted(b, M, cons, lam, eps)
    else:
        (x, flag), count = _lexicographic(b, M, cons, lo_s, hi_s)
    if flag < 1:
        return None, flag, count
    w, K = _unpack(b, x)
    K = K.clip(1.0, b.caps)
    w = w.clip(lo_s * K, hi_s * K)
    return _Sol(w, K, *_terms(b, w, K), pool.version), flag, count


def best_pattern(sols, mode, lam, eps):
    """Index of the best pattern (weighted J, or allocation → sizing → energy).

    Parameters
    ----------
    sols : list of _Sol or None
        One per sign pattern (None: not solved or infeasible).
    mode : {'weighted', 'lexicographic'}
        How solutions are ranked.
    lam, eps : float
        Weights of the weighted objective.

    Returns
    -------
    int or None
        The first best index (ties within 1e-9 relative in lexicographic mode), None if none.
    """
    idx = [i for i, s in enumerate(sols) if s is not None]
    if not idx:
        return None
    if mode == "weighted":
        return min(idx, key=lambda i: (sols[i].objective(lam, eps), i))
    for attr in ("alloc", "sizing", "energy"):
        low = min(getattr(sols[i], attr) for i in idx)
        idx = [i for i in idx if getattr(sols[i], attr) <= low + 1e-12 + 1e-9 * abs(low)]
    return idx[0]


#: DAQP's exit flags below 1, as the failure messages name them.
QP_FLAGS = {
    -1: "infeasible",
    -2: "cycling",
    -3: "unbounded",
    -4: "iteration limit",
    -5: "non-convex",
    -6: "overdetermined initial active set",
}


def solve_exact(b, mode, lam, eps, tol):
    """Certified global optimum of eq 52 over every sign pattern (:mod:`~ftsizing.sizing.problem`, 4.).

    :func:`ftsizing.sizing.sign_bnb.solve_exact_bnb` finds the same optimum by branch
    and bound; this enumeration is its reference.

    Parameters
    ----------
    b : bound case
        The case bound by :func:`ftsizing.sizing.problem.bind`.
    mode : {'weighted', 'lexicographic'}
        How eq 52's terms are combined (:func:`solve_pattern`).
    lam, eps : float
        Weights of the energy and sizing terms.
    tol : float
        Absolute tolerance on the authority requirement.

    Returns
    -------
    tuple
        ``(solution or None, status, reason, stats)``: status ``'optimal'``,
        ``'infeasible'`` or ``'failed'``, stats the patterns, QPs and cuts counted.
    """
    pool = initial_pool(b)
    patterns = list(sign_patterns(b.Bnl, b.lower, b.upper))
    stats = {"patterns": len(patterns), "qp_solves": 0, "cuts": 0}
    why = authority_infeasibility(b, pool, tol)
    if why:
        return None, "infeasible", why, stats
    sols, flags = [None] * len(patterns), [None] * len(patterns)
    for i, p in enumerate(patterns):
        sols[i], flags[i], c = solve_pattern(b, p, pool, mode, lam, eps)
        stats["qp_solves"] += c
    for _ in range(MAX_ROUNDS):
        i = best_pattern(sols, mode, lam, eps)
        if i is None:
            bad = {f for f in flags if f != -1}
            if bad:
                return None, "failed", "QP solver: " + ", ".join(QP_FLAGS.get(f, str(f)) for f in bad), stats
            return None, "infeasible", infeasible_reason(b), stats
        if sols[i].stamp < pool.version:
            sols[i], flags[i], c = solve_pattern(b, patterns[i], pool, mode, lam, eps)
            stats["qp_solves"] += c
            continue
        cut = violated_cuts(b, sols[i].K, tol)
        if cut is None:
            return sols[i], "optimal", "", stats
        pool.add(*cut, b.required)
        stats["cuts"] = pool.cuts
    return None, "failed", f"cutting planes did not converge in {MAX_ROUNDS} rounds", stats
