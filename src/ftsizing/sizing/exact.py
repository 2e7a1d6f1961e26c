"""Exact solver of the sizing allocation (eq 52): authority rows, cuts, one QP per sign pattern.

Used by :func:`ftsizing.sizing.problem.size_case`, which binds the case (a ``_Bound``:
live columns ``Bl``, ``Bnl``, limits, u0', resizable mask, caps, requirement
α ρ_ref and the index geometry) and documents the method. Here:

* the authority requirement as rows G K ≥ g over the live sizing factors: two
  per regular facet (d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0'| ≥ αρ_ref) and two per
  fixed breakpoint direction of each 2-D degenerate subset (exact for a positive
  requirement), extended by cuts from the exact degenerate check
  (``facet_geometry.degenerate_distances``) when something is still violated;
* per sign pattern of the live surfaces with even terms, the convex QP in
  x = [w, k] (w = K δ), weighted (eq 52) or lexicographic, solved by DAQP;
* the certification loop: patterns solved against the pool are lower bounds;
  the best one is re-solved if its pool is stale, checked exactly, cut if
  needed, and returned when it passes.

The authority rows are built from ``b.auth`` when the bound carries one (the
exact index's sizing, :mod:`ftsizing.sizing.problem`: one branch zonotope of the
nonlinear set, a linear model of its own), else from the sized model itself.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from ftsizing.controllability.facet_geometry import degenerate_distances, direction_rows
from ftsizing.controllability.max_xacai import max_xacai
from ftsizing.controllability.sign_search import qp
from ftsizing.controllability.trim import sign_patterns

__all__ = ["solve_exact"]

_MAX_ROUNDS = 200


# ------------------------------------------------------- authority constraints
def _geom(b):
    """The bound whose model the authority rows are built on (``b.auth`` or ``b``)."""
    auth = getattr(b, "auth", None)
    return b if auth is None else auth


#: Per-system constants kept for the last few failed systems (exact reuse, keyed on bytes).
_SYSTEMS: OrderedDict = OrderedDict()
#: A pass of the MDAO loop sizes about 15 distinct live systems, two kinds of entry each
#: (initial pool, signs): 64 keeps one pass's, not a whole loop's.
_SYSTEM_CACHE = 64


def system_memo(kind, arrays, build, *options):
    """``build()`` for these exact arrays and options, reused while among the last few asked.

    The key is the arrays' shapes, dtypes and bytes, so only identical inputs share a
    result (as ``facet_geometry.facet_geometry``); results are read-only by convention. ``build``
    must depend on nothing but the arrays, the options and functions of them (such as
    a bound's ``geo``, which is ``facet_geometry`` of its Bl, Bnl, lower, upper).
    """
    key = (kind, options, *((a.shape, a.dtype.str, np.ascontiguousarray(a).tobytes()) for a in arrays))
    hit = _SYSTEMS.get(key)
    if hit is None:
        hit = _SYSTEMS[key] = build()
        if len(_SYSTEMS) > _SYSTEM_CACHE:
            _SYSTEMS.popitem(last=False)
    else:
        _SYSTEMS.move_to_end(key)
    return hit


def first_unique_rows(keys: np.ndarray) -> np.ndarray:
    """Index of the first occurrence of each distinct row, rows in lexicographic order.

    The ``return_index`` of ``np.unique(keys, axis=0)`` (a stable lexicographic sort,
    then the first row of each run of equal rows), without its structured-dtype detour.
    """
    if keys.shape[0] == 0:
        return np.zeros(0, dtype=np.intp)
    order = np.lexsort(keys.T[::-1])  # last key primary: lexicographic by column 0 first
    ks = keys[order]
    new = np.empty(len(ks), dtype=bool)
    new[0] = True
    np.any(ks[1:] != ks[:-1], axis=1, out=new[1:])
    return order[new]


def _breakpoint_directions(b):
    """Fixed directions at which a 2-D degenerate subset's minimum can lie (module doc, 3.)."""
    sub = b.geo.sub
    if b.degenerate != "min" or sub.deg2.size == 0:
        return np.zeros((0, b.u.size)), np.zeros(0, dtype=int)
    T = np.einsum("qnk,nj->qkj", sub.N2, np.hstack([b.Bl, b.Bnl]))  # (q, 2, 2m)
    norm = np.linalg.norm(T, axis=1)
    q, j = np.nonzero(norm > 1e-12 * max(norm.max(initial=0.0), 1e-300))
    zeta = np.stack([-T[q, 1, j], T[q, 0, j]], axis=1) / norm[q, j, None]
    Z = np.einsum("qnk,qk->qn", sub.N2[q], zeta)
    Z = Z * np.where(Z[np.arange(len(Z)), np.argmax(np.abs(Z), axis=1)] < 0, -1.0, 1.0)[:, None]
    keys = np.column_stack([sub.deg2[q], np.round(Z, 12)])
    first = first_unique_rows(keys)
    return Z[first], sub.deg2[q][first]


@dataclass
class _Pool:
    """Rows G K ≥ g of the authority requirement, over the live sizing factors."""

    G: np.ndarray
    g: np.ndarray
    cuts: int = 0
    version: int = 0
    _over: tuple = field(default=(), repr=False, compare=False)
    #: (G, {mask bytes: split}) shared by the pools built on the same read-only G
    _splits: tuple = field(default=(), repr=False, compare=False)

    def add(self, W, F, c, r):
        self.G = np.vstack([self.G, W - F, W + F])
        self.g = np.concatenate([self.g, r - c, r + c])
        self.cuts += len(c)
        self.version += 1

    def over(self, resize) -> _Resizable:
        """The rows split by whether they involve a resizable factor (:class:`_Resizable`).

        Kept until the pool or the mask changes; the g-independent part is shared with
        the other pools on the same (read-only) G.
        """
        key = (self.version, self.G.shape, resize.tobytes())
        if self._over and self._over[0] == key:
            return self._over[1]
        if self._splits and self._splits[0] is self.G:
            split = self._splits[1].get(key[2])
            if split is None:
                split = self._splits[1][key[2]] = _split(self.G, resize)
        else:
            split = _split(self.G, resize)
        rows, G_R, involved, frozen_sum = split
        out = _Resizable(rows, G_R, self.g[rows] - frozen_sum[rows], involved, frozen_sum)
        self._over = (key, out)
        return out


def _split(G, resize):
    """(rows, G over k_R, involved mask, Σ_frozen G) of :meth:`_Pool.over`, read-only."""
    R = resize.nonzero()[0]
    involved = np.any(G[:, R] != 0, axis=1)
    rows = involved.nonzero()[0]
    out = rows, G[rows][:, R], involved, G[:, ~resize].sum(axis=1)
    for a in out:
        a.setflags(write=False)
    return out


@dataclass(frozen=True)
class _Resizable:
    """A pool's rows over the resizable factors k_R, the frozen ones at 1.

    Row i of G K ≥ g reads G_R,i · k_R ≥ g_i − Σ_{j frozen} G_ij.

    Attributes
    ----------
    rows : ndarray of int
        The rows with a resizable factor (``involved``), in pool order.
    G : ndarray (len(rows), n_R)
        Their coefficients on k_R.
    rhs : ndarray (len(rows),)
        g_i − Σ_{j frozen} G_ij on those rows.
    involved : ndarray of bool (pool rows,)
    frozen_sum : ndarray (pool rows,)
        Σ_{j frozen} G_ij of every row (the row's value when no factor is resizable).
    """

    rows: np.ndarray
    G: np.ndarray
    rhs: np.ndarray
    involved: np.ndarray
    frozen_sum: np.ndarray


def _static_rows(b):
    """The K- and u0-independent part of the initial pool, kept per system.

    ``(G, Z, splits)``: the rows G (regular facets, then breakpoint directions), the
    directions Z (their right-hand sides need Zᵀu0') and a store for
    :meth:`_Pool.over`'s splits of G.
    """
    geo = b.geo

    def build():
        G = np.vstack([geo.W - geo.F, geo.W + geo.F])
        Z, deg = _breakpoint_directions(b)
        if len(Z):
            comp = geo.sub.complement[~geo.regular][deg]
            W, F = direction_rows(geo, b.Bl, b.Bnl, Z, comp)
            G = np.vstack([G, W - F, W + F])
        G.setflags(write=False)
        return G, Z, {}

    # the breakpoint function is part of the key (tests replace it)
    return system_memo("pool", (b.Bl, b.Bnl, b.lower, b.upper), build, b.degenerate, _breakpoint_directions)


def _initial_pool(b) -> _Pool:
    """The regular facets' rows and those of the breakpoint directions (module doc, 3.)."""
    b = _geom(b)
    r = b.required
    G, Z, splits = _static_rows(b)
    c = b.geo.xi @ b.u
    if not len(Z):
        return _Pool(G, np.concatenate([r - c, r + c]), _splits=(G, splits))
    cz = Z @ b.u
    return _Pool(G, np.concatenate([r - c, r + c, r - cz, r + cz]), version=1, _splits=(G, splits))


def _violated_cuts(b, K_live: np.ndarray, tol: float):
    """Exact degenerate-subset check at K: rows of the violated worst directions, or None."""
    b = _geom(b)
    if b.degenerate != "min" or b.geo.regular.all():
        return None
    vals, dirs = degenerate_distances(b.geo, b.Bl, b.Bnl, b.u, K_live)
    bad = np.flatnonzero(vals < b.required - tol)
    if bad.size == 0:
        return None
    comp = b.geo.sub.complement[~b.geo.regular][bad]
    W, F = direction_rows(b.geo, b.Bl, b.Bnl, dirs[bad], comp)
    return W, F, dirs[bad] @ b.u


def _authority_infeasibility(b, pool: _Pool, tol: float) -> str | None:
    """A reason when the requirement cannot be met whatever the sizing, else None."""
    b = _geom(b)
    if not b.geo.full_rank:
        return (
            f"the live effectors span fewer than {b.u.size} axes: the index is 0 for every K "
            f"(required {b.required:.4g})"
        )
    over = pool.over(b.resize)
    value = over.frozen_sum
    bad = (~over.involved & (value < pool.g - tol)).nonzero()[0]
    if bad.size:
        return (
            f"a facet's distance falls short of the requirement {b.required:.4g} by "
            f"{(pool.g - value)[bad].max():.4g} and none of its effectors may be resized"
        )
    return None


def _infeasible_reason(b) -> str:
    b = _geom(b)
    cap = np.where(np.isfinite(b.caps), b.caps, 1e3)
    best = max_xacai(b.Bl, b.Bnl, b.lower, b.upper, b.u, k_cap=cap, frozen=~b.resize, degenerate=b.degenerate)
    within = "within the caps" if np.all(np.isfinite(b.caps)) else "even with K up to 1000 where uncapped"
    return (
        f"no sizing factors {within} reach {b.index.upper()} >= {b.required:.4g}: the largest "
        f"reachable is {best.value:.4g}"
    )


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


def _pattern_constraints(b, lo_s, hi_s, pool: _Pool):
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

    The bounds of w = Kδ (module doc, 1.), k_i δ_min,i ≤ w_i ≤ k_i δ_max,i on the
    pattern's half-ranges, as rows: w_i − hi_s,i k_i ≤ 0 for the resizable i with
    hi_s,i ≠ 0, then w_i − lo_s,i k_i ≥ 0 for those with lo_s,i ≠ 0; then the
    authority rows G_R k_R ≥ rhs; then ``n_extra`` rows left to the caller (zero,
    bounds unset), from row ``r0``. The e columns have zero coefficients and
    0 ≤ e ≤ ∞. Returns ``A, lo, hi, r0`` (lo, hi over [x; A x]).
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


def _solve_pattern(b, pattern, pool, mode, lam, eps):
    """One sign pattern's convex QP(s); returns (_Sol or None, exitflag, QPs solved)."""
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


def _best(sols, mode, lam, eps):
    """Index of the best pattern (weighted J, or allocation → sizing → energy)."""
    idx = [i for i, s in enumerate(sols) if s is not None]
    if not idx:
        return None
    if mode == "weighted":
        return min(idx, key=lambda i: (sols[i].objective(lam, eps), i))
    for attr in ("alloc", "sizing", "energy"):
        low = min(getattr(sols[i], attr) for i in idx)
        idx = [i for i in idx if getattr(sols[i], attr) <= low + 1e-12 + 1e-9 * abs(low)]
    return idx[0]


_FLAGS = {
    -1: "infeasible",
    -2: "cycling",
    -3: "unbounded",
    -4: "iteration limit",
    -5: "non-convex",
    -6: "overdetermined initial active set",
}


def solve_exact(b, mode, lam, eps, tol):
    """Certified global optimum of eq 52 over every sign pattern (module docstring, 4.).

    Returns ``(solution or None, status, reason, stats)``; ``tol`` is absolute.
    :func:`ftsizing.sizing.sign_bnb.solve_exact_bnb` finds the same optimum by branch
    and bound; this enumeration is its reference.
    """
    pool = _initial_pool(b)
    patterns = list(sign_patterns(b.Bnl, b.lower, b.upper))
    stats = {"patterns": len(patterns), "qp_solves": 0, "cuts": 0}
    why = _authority_infeasibility(b, pool, tol)
    if why:
        return None, "infeasible", why, stats
    sols, flags = [None] * len(patterns), [None] * len(patterns)
    for i, p in enumerate(patterns):
        sols[i], flags[i], c = _solve_pattern(b, p, pool, mode, lam, eps)
        stats["qp_solves"] += c
    for _ in range(_MAX_ROUNDS):
        i = _best(sols, mode, lam, eps)
        if i is None:
            bad = {f for f in flags if f != -1}
            if bad:
                return None, "failed", "QP solver: " + ", ".join(_FLAGS.get(f, str(f)) for f in bad), stats
            return None, "infeasible", _infeasible_reason(b), stats
        if sols[i].stamp < pool.version:
            sols[i], flags[i], c = _solve_pattern(b, patterns[i], pool, mode, lam, eps)
            stats["qp_solves"] += c
            continue
        cut = _violated_cuts(b, sols[i].K, tol)
        if cut is None:
            return sols[i], "optimal", "", stats
        pool.add(*cut, b.required)
        stats["cuts"] = pool.cuts
    return None, "failed", f"cutting planes did not converge in {_MAX_ROUNDS} rounds", stats
