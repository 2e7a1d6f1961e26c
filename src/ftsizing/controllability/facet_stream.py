r"""The facet distances of eq 43 streamed over every (n-1)-subset, for many effectors.

A vehicle with m effectors on n axes has C(m, n-1) facet pairs: 376 992 for a
36-fan eVTOL on six axes. The array code of :mod:`~ftsizing.controllability.facet_geometry`
stores the normals and two (p, m) tables for all of them (about 1 GB there);
this pass keeps nothing per subset but its distance and whether it is regular.

Normals by nested minors
------------------------
The subsets are visited in lexicographic order, so consecutive subsets share a
prefix. For the columns c_0..c_L of a prefix, the minors of every (L+1)-row set R
follow from those of the shorter prefix by Laplace expansion along the last column,

.. math::

    \det M_{R,\,0..L} = \sum_{t=0}^{L} (-1)^{t+L}\, c_L[R_t]\, \det M_{R\setminus R_t,\,0..L-1},

and the generalised cross product of the n-1 columns is
:math:`\xi_j = (-1)^{j+n-1}\det M_{\{0..n-1\}\setminus j}` (the convention of
:func:`ftsizing.controllability.geometry.generalised_cross`: det([M | x]) = x·ξ).
A new subset recomputes only the levels from the first column that changed:
n(n-1) products per subset on average instead of the n·(n-1)! of the
permutation expansion.

Per regular subset the distance is eq 43,
d = Σ_{j∉S} ½(|ξᵀbl_j|Δ_j + |ξᵀbnl_j|Δnl_j) − |ξᵀ(F_c − u0)|, the formula of
:func:`ftsizing.controllability.kernel.xacai_kernel`. Degenerate subsets (columns
spanning fewer than n-1 dimensions) are only flagged: the callers either prove
them unable to bind (:func:`degenerate_cannot_bind`) or hand the problem to the
array code.

References
----------
.. [1] F. Pollet et al., "Controllability assessment and fault-tolerant sizing of
   UAVs under effector failures", 2023 (the sizing paper), eq 38-43.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

__all__ = [
    "degenerate_cannot_bind",
    "facet_distances",
    "lexicographic_subsets",
    "minor_tables",
    "unrank_subsets",
]


@lru_cache(maxsize=16)
def minor_tables(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Laplace-expansion tables of the nested minors of an (n, n-1) matrix.

    Level L holds the minors of the first L+1 columns on every (L+1)-row set R
    (lexicographic). Entry (L, r, t) of the tables gives, for the t-th row of R,
    the row index, the position of R without that row in level L-1, and the
    sign (-1)^(t+L).

    Parameters
    ----------
    n : int
        Number of axes (rows), n ≥ 2.

    Returns
    -------
    rows, sub : ndarray of int64, shape (n-1, R_max, n-1)
    sign : ndarray, shape (n-1, R_max, n-1)
    count : ndarray of int64, shape (n-1,)
        Row sets per level, C(n, L+1).
    final : ndarray of int64, shape (n,)
        Position in the last level of the row set without row j.
    """
    k = n - 1
    levels = [list(combinations(range(n), L + 1)) for L in range(k)]
    width = max(len(lv) for lv in levels)
    rows = np.zeros((k, width, k), np.int64)
    sub = np.zeros((k, width, k), np.int64)
    sign = np.zeros((k, width, k))
    count = np.array([len(lv) for lv in levels], np.int64)
    for L in range(k):
        where = {} if L == 0 else {R: i for i, R in enumerate(levels[L - 1])}
        for r, R in enumerate(levels[L]):
            for t, row in enumerate(R):
                rows[L, r, t] = row
                sign[L, r, t] = -1.0 if (t + L) % 2 else 1.0
                if L:
                    sub[L, r, t] = where[R[:t] + R[t + 1 :]]
    last = {R: i for i, R in enumerate(levels[k - 1])}
    final = np.array([last[tuple(i for i in range(n) if i != j)] for j in range(n)], np.int64)
    for a in (rows, sub, sign, count, final):
        a.setflags(write=False)
    return rows, sub, sign, count, final


@numba.njit(cache=True)
def _prefix_minors(Ct, sub_cols, start, k, rows, sub, sign, count, M):
    """Levels ``start``..k-1 of the nested minors of the columns ``sub_cols`` (rows of Ct), into M."""
    for L in range(start, k):
        c = sub_cols[L]
        for r in range(count[L]):
            if L == 0:
                M[0, r] = Ct[c, rows[0, r, 0]]
                continue
            acc = 0.0
            for t in range(L + 1):
                acc += sign[L, r, t] * Ct[c, rows[L, r, t]] * M[L - 1, sub[L, r, t]]
            M[L, r] = acc


@numba.njit(cache=True)
def _distance(Lt, Nt, half, half_nl, c, has_nl, inS, xi, norm):
    """Eq 43 along the normal ``xi`` (norm ``norm``) off the subset ``inS``, and max |ξᵀb_j|/|ξ|."""
    m, n = Lt.shape
    acc = cx = seen = 0.0
    for j in range(m):
        if inS[j]:
            continue
        a = 0.0
        for i in range(n):
            a += xi[i] * Lt[j, i]
        if has_nl:
            b = 0.0
            for i in range(n):
                b += xi[i] * Nt[j, i]
            acc += abs(a) * half[j] + abs(b) * half_nl[j]
            seen = max(seen, abs(a + b))
        else:
            acc += abs(a) * half[j]
            seen = max(seen, abs(a))
    for i in range(n):
        cx += xi[i] * c[i]
    return (acc - abs(cx)) / norm, seen / norm


@numba.njit(cache=True)
def _block(parts, has_nl, rank_tol, tables, c0, start_at, d, regular):
    """The subsets whose first column is c0 (from position ``start_at``): distances and flags.

    Returns the largest regular |ξᵀb_j|/|ξ| seen, for the rank test.
    """
    Lt, Nt, Ct, half, half_nl, c, colsq = parts
    rows, sub, sign, count, final = tables
    m, n = Lt.shape
    k = n - 1
    M = np.zeros((k, rows.shape[1]))
    cols = np.empty(k, np.int64)
    for t in range(k):
        cols[t] = c0 + t
    inS = np.zeros(m, np.bool_)
    xi = np.empty(n)
    start, s, seen_max = 0, start_at, 0.0
    while True:
        _prefix_minors(Ct, cols, start, k, rows, sub, sign, count, M)
        hadamard = 1.0
        for t in range(k):
            inS[cols[t]] = True
            hadamard *= colsq[cols[t]]
        norm = 0.0
        for j in range(n):
            v = M[k - 1, final[j]]
            xi[j] = v if (j + n - 1) % 2 == 0 else -v
            norm += v * v
        norm = np.sqrt(norm)
        if norm > rank_tol * max(np.sqrt(hadamard), 2.2250738585072014e-308):
            regular[s] = True
            d[s], seen = _distance(Lt, Nt, half, half_nl, c, has_nl, inS, xi, norm)
            seen_max = max(seen_max, seen)
        else:
            regular[s] = False
            d[s] = np.nan
        for t in range(k):
            inS[cols[t]] = False
        s += 1
        t = k - 1  # next combination; the minors are kept up to the first column that changes
        while t >= 0 and cols[t] == m - k + t:
            t -= 1
        if t <= 0:  # the first column would change: the block is done
            return seen_max
        cols[t] += 1
        for q in range(t + 1, k):
            cols[q] = cols[q - 1] + 1
        start = t


@numba.njit(cache=True)
def _stream(parts, has_nl, rank_tol, tables, offset, d, regular):
    """Every block of :func:`_block` in turn (problems too small to share out)."""
    seen = 0.0
    for c0 in range(offset.shape[0] - 1):
        b = _block(parts, has_nl, rank_tol, tables, c0, offset[c0], d, regular)
        seen = max(seen, b)
    return seen


@numba.njit(cache=True, parallel=True)
def _stream_parallel(parts, has_nl, rank_tol, tables, offset, d, regular):
    """The blocks of :func:`_block` shared out over the cores (one per first column)."""
    blocks = offset.shape[0] - 1
    seen = np.zeros(blocks)
    for c0 in numba.prange(blocks):
        seen[c0] = _block(parts, has_nl, rank_tol, tables, c0, offset[c0], d, regular)
    return seen.max()


#: Subsets above which the pass is shared out over the cores: below it, starting the
#: threads (and waiting for the slowest on a loaded machine) costs more than it saves.
PARALLEL_MIN_SUBSETS = 100_000


def facet_distances(Bl, Bnl, lower, upper, u0, *, rank_tol: float):
    """d_k of eq 43 for every (n-1)-subset, streamed (module docstring), degenerate ones NaN.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness (checked, finite), m ≥ n - 1.
    lower, upper : ndarray, shape (m,)
        Input limits, lower ≤ upper.
    u0 : ndarray, shape (n,)
        The effort to hold.
    rank_tol : float
        A subset is regular when ‖ξ‖ > rank_tol × Π‖b_j‖ (the test of
        :func:`ftsizing.controllability.facets.subset_geometry`).

    Returns
    -------
    d : ndarray, shape (C(m, n-1),)
        Distances in lexicographic subset order, NaN for the degenerate subsets.
    regular : ndarray of bool
    full_rank : bool
        Whether Bl + Bnl spans all n axes (some regular normal sees some column).
    """
    n, m = Bl.shape
    rows, sub, sign, count, final = minor_tables(n)
    Lt, Nt = np.ascontiguousarray(Bl.T), np.ascontiguousarray(Bnl.T)
    Ct = Lt + Nt  # eq 38: the normals of the linearised matrix
    ahi = np.maximum(np.abs(lower), np.abs(upper))
    alo = np.where((lower <= 0) & (upper >= 0), 0.0, np.minimum(np.abs(lower), np.abs(upper)))
    half, half_nl = 0.5 * (upper - lower), 0.5 * (ahi - alo)
    c = Bl @ (0.5 * (lower + upper)) + Bnl @ (0.5 * (alo + ahi)) - u0
    colsq = (Ct * Ct).sum(axis=1)
    p = _count(m, n - 1)
    d, regular = np.empty(p), np.empty(p, np.bool_)
    has_nl = bool(np.any(Bnl != 0))
    k = n - 1
    offset = np.cumsum([0] + [_count(m - c0 - 1, k - 1) for c0 in range(m - k + 1)]).astype(np.int64)
    tables = (rows, sub, sign, count, final)
    parts = (Lt, Nt, Ct, half, half_nl, c, colsq)
    run = _stream_parallel if p >= PARALLEL_MIN_SUBSETS else _stream
    lin_max = run(parts, has_nl, float(rank_tol), tables, offset, d, regular)
    bmax = max(float(np.abs(Ct).max(initial=0.0)), 1e-300)
    return d, regular, bool(lin_max > rank_tol * bmax)


def _count(m: int, k: int) -> int:
    from math import comb

    return comb(m, k)


def degenerate_cannot_bind(Bnl, d, regular, full_rank: bool) -> bool:
    """Whether the degenerate subsets provably leave the index to the regular ones.

    With no even terms (Bnl = 0) the set is the zonotope Z of Bl. For any unit ξ,
    d(ξ) of eq 43 is the distance from u0 to the nearer of Z's two supporting
    hyperplanes of normal ±ξ, which is at least the radius r of the largest ball
    about u0 in Z when u0 is inside; and r is the least regular d, since every facet
    of Z is spanned by n - 1 independent generators. So when the least regular d is
    ≥ 0 on a full-rank Z, no degenerate subset's minimum over its null-space sphere
    is below it, and the index is the least regular d.

    Parameters
    ----------
    Bnl : ndarray, shape (n, m)
    d, regular : ndarray
        :func:`facet_distances`' distances and regularity.
    full_rank : bool

    Returns
    -------
    bool
    """
    if regular.all():
        return True
    return bool(full_rank and not np.any(Bnl) and regular.any() and np.nanmin(d[regular]) >= 0)


def unrank_subsets(m: int, k: int, positions) -> np.ndarray:
    """The k-subsets of range(m) at the given positions of the lexicographic order.

    Parameters
    ----------
    m, k : int
    positions : array_like of int
        Positions in ``itertools.combinations(range(m), k)`` order.

    Returns
    -------
    ndarray of intp, shape (len(positions), k)
    """
    from math import comb

    table = np.array([[comb(a, b) for b in range(k + 1)] for a in range(m + 1)], np.int64)
    positions = np.ascontiguousarray(positions, dtype=np.int64).reshape(-1)
    out = np.empty((positions.size, k), np.intp)
    _unrank(m, k, positions, table, out)
    return out


@numba.njit(cache=True)
def _unrank(m, k, positions, table, out):
    for row in range(positions.shape[0]):
        pos, c = positions[row], 0
        for t in range(k):
            while table[m - c - 1, k - t - 1] <= pos:  # subsets with c at place t come first
                pos -= table[m - c - 1, k - t - 1]
                c += 1
            out[row, t] = c
            c += 1


@numba.njit(cache=True)
def _fill_subsets(m, k, out):
    cols = np.arange(k)
    s = 0
    while True:
        for t in range(k):
            out[s, t] = cols[t]
        s += 1
        t = k - 1
        while t >= 0 and cols[t] == m - k + t:
            t -= 1
        if t < 0:
            return
        cols[t] += 1
        for q in range(t + 1, k):
            cols[q] = cols[q - 1] + 1


@lru_cache(maxsize=4)
def lexicographic_subsets(m: int, k: int) -> np.ndarray:
    """All k-subsets of range(m) in lexicographic order (compiled; read-only), k ≥ 1.

    The same array as :func:`ftsizing.controllability.geometry.column_subsets`, built
    without a Python object per subset.
    """
    out = np.empty((_count(m, k), k), np.intp)
    _fill_subsets(m, k, out)
    out.setflags(write=False)
    return out
