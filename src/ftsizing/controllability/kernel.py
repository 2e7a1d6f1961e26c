"""Compiled XACAI (eq 38-43): every (n-1)-subset in one fused pass.

:func:`ftsizing.controllability.authority.xacai` calls :func:`xacai_kernel` for n ≤ 5. It
computes the same index as the array code of :mod:`ftsizing.controllability.facets` and
:mod:`ftsizing.controllability.authority`, which stays: that code is the reference the tests
compare against, the fallback for the rare cases below, and the geometry that
``max_xacai`` and sizing reuse over many sizing factors K. Here nothing is
gathered or stored per subset, so one index of the hybrid (m = 10, n = 4: 120
subsets, 16 of them degenerate) costs a small fraction of the array code's time
(docs/performance.md).

Per subset S (columns of Blin = Bl + Bnl, eq 38):

* the normal ξ_S is the generalised cross product of its columns (written out
  through 2×2 minors for n = 4, else the Leibniz tables of
  :func:`ftsizing.controllability.geometry.leibniz_tables`); S is regular when ‖ξ_S‖ > RANK_TOL ×
  (Hadamard bound), as in :func:`ftsizing.controllability.facets.subset_geometry`;
* regular: d_S = Σ_{j∉S} ½(|ξᵀbl_j| Δ_j + |ξᵀbnl_j| Δnl_j) − |ξᵀ(F_c − u0)| (eq 43);
* degenerate: an orthonormal basis of the null space of S (for n = 4 from cross
  products of its two most independent columns, else pivoted Gram-Schmidt done
  twice), and for a 2-D null space the exact minimum of d over its unit circle:
  the breakpoint shortcut and, where that is not conclusive, every breakpoint
  and arc minimiser (see :func:`ftsizing.controllability.facets.circle_min`).

Arrays are indexed element by element inside the loops, never sliced: every
view would cost a new array's reference counting.

**Compilation cost.** A fresh environment compiles these functions on their first
call (``cache=True``: once per cache directory, see
:mod:`~ftsizing.controllability._numba_cache`), and that compilation is most of a
first ``ftsizing run``; its cost grows with the code numba types and lowers. So
the kernel is written in scalar loops and ``math`` functions rather than numpy's
array functions (``np.full``, ``np.all(np.isfinite(...))``, ``.T.copy()``, each
an implementation numba compiles too), the helpers are ordinary calls that LLVM
inlines (numba's own ``inline="always"`` types every body again at each call
site), and the n = 4 pass is compiled on its own: :func:`xacai_kernel` is called
with ``R = coef = comp = None`` for n = 4, numba prunes the ``R is None`` branches
on the argument's type, and the general-n code (Leibniz tables, Gram-Schmidt) is
compiled only when a vehicle with n ≠ 4 axes needs it. The floating-point
operations are the ones of the array form (``math.sqrt`` and ``np.sqrt`` lower to
the same instruction), so the index is the same to the last bit
(tests/test_xacai_kernel.py compares it with the array code).

A null space of dimension ≥ 3 returns :data:`ARRAY_PATH` so the caller uses the
array code, whose :func:`~ftsizing.controllability.facets.sphere_min` handles any dimension.
Non-finite values or reversed limits return :data:`BAD_INPUT`; the caller's
checks then name the field.
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

__all__ = [
    "ARRAY_PATH",
    "BAD_INPUT",
    "OK",
    "balance",
    "circle_minimum",
    "column_exponents",
    "compile_last_helpers",
    "null_basis_4",
    "null_space_terms",
    "subset_normal",
    "xacai_kernel",
]

OK, BAD_INPUT, ARRAY_PATH = 0, 1, 2

#: For each row i of a 4-row matrix, the row pairs (01 02 03 12 13 23) that contain it.
_PAIRS_WITH = ((0, 1, 2), (0, 3, 4), (1, 3, 5), (2, 4, 5))


@numba.njit(cache=True)
def _h(Tx, Ty, w, J, z0, z1):
    """h(z) = Σ_j w_j |T_jᵀz| at the unit vector (z0, z1)."""
    s = 0.0
    for j in range(J):
        s += w[j] * abs(Tx[j] * z0 + Ty[j] * z1)
    return s


@numba.njit(cache=True)
def _circle_min(Tx, Ty, w, J, ang, H):
    """Exact min over the unit circle of h (see facets.circle_min); ``ang``, ``H`` are scratch.

    At the breakpoint z_j ⊥ T_j, |T_iᵀz_j| = |T_i × T_j| / |T_j|: the 2-D cross
    products are antisymmetric, so each pair is computed once.
    """
    for j in range(J):
        H[j] = 0.0
    for j in range(J):
        for i in range(j):
            a = abs(Tx[i] * Ty[j] - Ty[i] * Tx[j])
            H[j] += w[i] * a
            H[i] += w[j] * a
    best = np.inf
    for j in range(J):  # breakpoints of the convex terms: conclusive when the least is > 0
        r = math.sqrt(Tx[j] * Tx[j] + Ty[j] * Ty[j])
        if w[j] > 0 and r > 0:
            best = min(best, H[j] / r)
    if best > 0 and best < np.inf:
        return best
    for j in range(J):  # every breakpoint, arc midpoint and arc minimiser
        a = math.atan2(Tx[j], -Ty[j]) % np.pi
        i = j
        while i > 0 and ang[i - 1] > a:  # insertion sort: J is small
            ang[i] = ang[i - 1]
            i -= 1
        ang[i] = a
    best = np.inf
    for j in range(J):
        a = ang[j]
        b = ang[j + 1] if j + 1 < J else ang[0] + np.pi
        best = min(best, _h(Tx, Ty, w, J, math.cos(a), math.sin(a)))
        zm0, zm1 = math.cos(0.5 * (a + b)), math.sin(0.5 * (a + b))
        best = min(best, _h(Tx, Ty, w, J, zm0, zm1))
        g0 = g1 = 0.0
        for i in range(J):
            x = Tx[i] * zm0 + Ty[i] * zm1  # np.sign(x): ±1, or x itself for 0 and NaN
            s = w[i] * (1.0 if x > 0 else (-1.0 if x < 0 else x))
            g0 += s * Tx[i]
            g1 += s * Ty[i]
        gn = math.sqrt(g0 * g0 + g1 * g1)
        if gn > 0:
            best = min(best, _h(Tx, Ty, w, J, -g0 / gn, -g1 / gn))
    return best


@numba.njit(cache=True)
def _null_basis(Ct, S, s, n, k, tol, Q, V):
    """Orthonormal basis of the span of subset ``s``, then of its complement, in Q's columns.

    Pivoted modified Gram-Schmidt with re-orthogonalisation: the subset's columns
    first (stopping when the largest residual is ≤ ``tol``), then the coordinate
    vectors, so Q[:, rank:] spans the null space. Returns the rank. V (n, n) is
    scratch.
    """
    for col in range(k):
        for i in range(n):
            V[i, col] = Ct[S[s, col], i]
    rank = _orthonormalise(V, k, n, tol, Q, 0)
    for col in range(n):
        for i in range(n):
            V[i, col] = 1.0 if i == col else 0.0
    _orthonormalise(V, n, n, 0.0, Q, rank)
    return rank


@numba.njit(cache=True)
def _orthonormalise(V, ncols, n, tol, Q, filled):
    """Append to Q (``filled`` columns so far) a pivoted Gram-Schmidt basis of V[:, :ncols].

    Stops when Q is full or the largest residual is ≤ ``tol``; returns the number added.
    """
    for _ in range(2):  # twice is enough (Kahan-Parlett)
        for c in range(filled):
            _project_out(Q, c, V, ncols, n)
    added = 0
    while filled + added < n:
        best, jb = -1.0, 0
        for j in range(ncols):
            r = 0.0
            for i in range(n):
                r += V[i, j] ** 2
            if r > best:
                best, jb = r, j
        best = math.sqrt(best)
        if best <= tol:
            break
        q = filled + added
        for i in range(n):
            Q[i, q] = V[i, jb] / best
        for _ in range(2):
            _project_out(Q, q, V, ncols, n)
        added += 1
    return added


@numba.njit(cache=True)
def _project_out(Q, c, V, ncols, n):
    """V[:, :ncols] -= Q[:, c] Q[:, c]ᵀ V[:, :ncols]."""
    for j in range(ncols):
        dot = 0.0
        for i in range(n):
            dot += Q[i, c] * V[i, j]
        for i in range(n):
            V[i, j] -= dot * Q[i, c]


@numba.njit(cache=True)
def _minors(Ct, a, b, mm):
    """The six 2×2 minors of columns a, b (rows of Ct), row pairs 01 02 03 12 13 23, into mm."""
    mm[0] = Ct[a, 0] * Ct[b, 1] - Ct[a, 1] * Ct[b, 0]
    mm[1] = Ct[a, 0] * Ct[b, 2] - Ct[a, 2] * Ct[b, 0]
    mm[2] = Ct[a, 0] * Ct[b, 3] - Ct[a, 3] * Ct[b, 0]
    mm[3] = Ct[a, 1] * Ct[b, 2] - Ct[a, 2] * Ct[b, 1]
    mm[4] = Ct[a, 1] * Ct[b, 3] - Ct[a, 3] * Ct[b, 1]
    mm[5] = Ct[a, 2] * Ct[b, 3] - Ct[a, 3] * Ct[b, 2]


@numba.njit(cache=True)
def _cross4(mm, c0, c1, c2, c3, xi):
    """4-D cross product of (a, b, c) from the minors ``mm`` of (a, b).

    xi_j = (-1)^(j+3) det(without row j), so that det([a b c | x]) = x · xi (the sign
    convention of :func:`ftsizing.controllability.geometry.generalised_cross`).
    """
    xi[0] = -(c3 * mm[3] - c2 * mm[4] + c1 * mm[5])
    xi[1] = c3 * mm[1] - c2 * mm[2] + c0 * mm[5]
    xi[2] = -(c3 * mm[0] - c1 * mm[2] + c0 * mm[4])
    xi[3] = c2 * mm[0] - c1 * mm[1] + c0 * mm[3]


@numba.njit(cache=True)
def _cross(Ct, S, s, n, k, R, coef, comp, xi):
    """Generalised cross product of the columns of subset ``s`` (rows of Ct) into xi.

    Component j is (-1)^(j+n-1) det(M without row j), so that det([M | x]) = x · xi (the
    convention of :func:`ftsizing.controllability.geometry.generalised_cross`); n = 4
    (``R is None``) is written out
    through the 2×2 minors of the first two columns (scalars: no scratch array on
    this hot path), other n use the Leibniz tables R, coef, comp.
    """
    if R is None:
        a, b, c = S[s, 0], S[s, 1], S[s, 2]
        m01 = Ct[a, 0] * Ct[b, 1] - Ct[a, 1] * Ct[b, 0]
        m02 = Ct[a, 0] * Ct[b, 2] - Ct[a, 2] * Ct[b, 0]
        m03 = Ct[a, 0] * Ct[b, 3] - Ct[a, 3] * Ct[b, 0]
        m12 = Ct[a, 1] * Ct[b, 2] - Ct[a, 2] * Ct[b, 1]
        m13 = Ct[a, 1] * Ct[b, 3] - Ct[a, 3] * Ct[b, 1]
        m23 = Ct[a, 2] * Ct[b, 3] - Ct[a, 3] * Ct[b, 2]
        xi[0] = -(Ct[c, 3] * m12 - Ct[c, 2] * m13 + Ct[c, 1] * m23)
        xi[1] = Ct[c, 3] * m02 - Ct[c, 2] * m03 + Ct[c, 0] * m23
        xi[2] = -(Ct[c, 3] * m01 - Ct[c, 1] * m03 + Ct[c, 0] * m13)
        xi[3] = Ct[c, 2] * m01 - Ct[c, 1] * m02 + Ct[c, 0] * m12
        return
    for i in range(n):
        xi[i] = 0.0
    for t in range(R.shape[0]):
        prod = coef[t]
        for col in range(k):
            prod *= Ct[S[s, col], R[t, col]]
        xi[comp[t]] += prod


@numba.njit(cache=True)
def _null_basis4(Ct, S, s, tol, Q, mm, xi):
    """n = 4, rank-2 subset: Q[:, 2:4] = an orthonormal basis of its null space; returns the rank.

    With p, q the pair of the subset's columns of largest wedge |p∧q|, the
    null space is spanned by the cross products (p, q, e_i): z1 is the longest of
    them, z2 = (p, q, z1), both normalised. Rank < 2 (|p∧q| ≤ ``tol``) returns 1.
    """
    best, pa, pb = -1.0, 0, 0
    for a, b in ((0, 1), (0, 2), (1, 2)):
        _minors(Ct, S[s, a], S[s, b], mm)
        r = 0.0
        for i in range(6):
            r += mm[i] * mm[i]
        if r > best:
            best, pa, pb = r, a, b
    if math.sqrt(best) <= tol:
        return 1
    _minors(Ct, S[s, pa], S[s, pb], mm)
    best, ib = -1.0, 0
    for i in range(4):  # (p, q, e_i) has the three minors off row i
        r = 0.0
        for j in range(6):
            r += 0.0 if j in _PAIRS_WITH[i] else mm[j] * mm[j]
        if r > best:
            best, ib = r, i
    _cross4(
        mm,
        1.0 if ib == 0 else 0.0,
        1.0 if ib == 1 else 0.0,
        1.0 if ib == 2 else 0.0,
        1.0 if ib == 3 else 0.0,
        xi,
    )
    r = math.sqrt(best)
    for i in range(4):
        Q[i, 2] = xi[i] / r
    _cross4(mm, Q[0, 2], Q[1, 2], Q[2, 2], Q[3, 2], xi)
    r = math.sqrt(xi[0] ** 2 + xi[1] ** 2 + xi[2] ** 2 + xi[3] ** 2)
    for i in range(4):
        Q[i, 3] = xi[i] / r
    return 2


@numba.njit(cache=True)
def _null_terms(Lt, Nt, c, half, half_nl, inS, Q, q1, q2, Tx, Ty, w):
    """Terms of h on the null space (Q[:, q1], Q[:, q2]): both parts of each column off S, then c."""
    m, n = Lt.shape
    J = 0
    for j in range(m + 1):
        if j < m and inS[j]:
            continue
        for part in range(2 if j < m else 1):
            t0 = t1 = 0.0
            for i in range(n):
                v = c[i] if j == m else (Lt[j, i] if part == 0 else Nt[j, i])
                t0 += Q[i, q1] * v
                t1 += Q[i, q2] * v
            Tx[J], Ty[J] = t0, t1
            w[J] = -1.0 if j == m else (half[j] if part == 0 else half_nl[j])
            J += 1
    return J


@numba.njit(cache=True)
def _finite_problem(Bl, Bnl, lower, upper, u0):
    """Every value finite and lower ≤ upper (loops: no temporary arrays to compile)."""
    n, m = Bl.shape
    for j in range(m):
        if not (math.isfinite(lower[j]) and math.isfinite(upper[j]) and lower[j] <= upper[j]):
            return False
        for i in range(n):
            if not (math.isfinite(Bl[i, j]) and math.isfinite(Bnl[i, j])):
                return False
    for i in range(n):
        if not math.isfinite(u0[i]):
            return False
    return True


@numba.njit(cache=True)
def xacai_kernel(Bl, Bnl, lower, upper, u0, S, R, coef, comp, skip, rank_tol, zero_tol):
    """XACAI of (Bl, Bnl) over [lower, upper] about u0, Du's sign rule.

    Parameters
    ----------
    Bl, Bnl : ndarray (n, m)
    lower, upper : ndarray (m,)
    u0 : ndarray (n,)
    S : ndarray of intp (p, n-1)
        The (n-1)-subsets, lexicographic.
    R, coef, comp : ndarray or None
        Leibniz tables of the generalised cross product: rows per term, sign,
        component (the argmax of ``geometry.leibniz_tables``'s one-hot). None for n = 4
        (and only then): the written-out n = 4 pass, compiled on its own.
    skip : bool
        Drop degenerate subsets (NaN) instead of minimising over their null space.
    rank_tol, zero_tol : float
        Relative tolerances of ``facets.RANK_TOL`` and ``authority.ZERO_TOL``.

    Returns
    -------
    status : int
        :data:`OK`, :data:`BAD_INPUT` or :data:`ARRAY_PATH`.
    value : float
    k : int
        Binding subset.
    full_rank : bool
    d : ndarray (p,)
    regular : ndarray of bool (p,)
    """
    n, m = Bl.shape
    p, k = S.shape
    d = np.empty(p)
    regular = np.empty(p, dtype=np.bool_)
    for s in range(p):
        d[s] = np.nan
        regular[s] = False
    if not _finite_problem(Bl, Bnl, lower, upper, u0):
        return BAD_INPUT, 0.0, 0, False, d, regular

    # rows = effectors; ranges of δ and |δ| (eq 43); F_c − u0; the generator scale
    Lt, Nt, Ct = np.empty((m, n)), np.empty((m, n)), np.empty((m, n))
    for j in range(m):
        for i in range(n):
            Lt[j, i], Nt[j, i] = Bl[i, j], Bnl[i, j]
            Ct[j, i] = Bl[i, j] + Bnl[i, j]  # eq 38: the facet normals come from Blin = Bl + Bnl
    half, half_nl = np.empty(m), np.empty(m)
    c = np.empty(n)
    for i in range(n):
        c[i] = -u0[i]
    scale, bmax = 1e-300, 1e-300
    for j in range(m):
        lo, hi = lower[j], upper[j]
        ahi = max(abs(lo), abs(hi))
        alo = 0.0 if lo <= 0 <= hi else min(abs(lo), abs(hi))
        half[j], half_nl[j] = 0.5 * (hi - lo), 0.5 * (ahi - alo)
        nl = nnl = 0.0
        for i in range(n):
            c[i] += Lt[j, i] * 0.5 * (lo + hi) + Nt[j, i] * 0.5 * (alo + ahi)
            bmax = max(bmax, abs(Ct[j, i]))
            nl += Lt[j, i] ** 2
            nnl += Nt[j, i] ** 2
        scale = max(scale, math.sqrt(nl) * 2 * half[j] + math.sqrt(nnl) * 2 * half_nl[j])

    xi, mm = np.empty(n), np.empty(6)
    Q, V = np.empty((n, n)), np.empty((n, n))
    inS = np.empty(m, dtype=np.bool_)
    for j in range(m):
        inS[j] = False
    scratch = np.empty((5, 2 * m + 1))
    Tx, Ty, w, ang, H = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4]
    colsq = np.empty(m)
    for j in range(m):
        colsq[j] = 0.0
        for i in range(n):
            colsq[j] += Ct[j, i] ** 2
    lin_max = 0.0
    for s in range(p):
        hadamard, frob = 1.0, 0.0
        for col in range(k):
            j = S[s, col]
            inS[j] = True
            hadamard *= colsq[j]
            frob += colsq[j]
        _cross(Ct, S, s, n, k, R, coef, comp, xi)
        norm = 0.0
        for i in range(n):
            norm += xi[i] ** 2
        norm = math.sqrt(norm)
        if norm > rank_tol * max(math.sqrt(hadamard), 2.2250738585072014e-308):
            regular[s] = True
            acc = cx = seen = 0.0  # unnormalised: one division per subset
            for j in range(m):
                if not inS[j]:
                    a = b = 0.0
                    for i in range(n):
                        a += xi[i] * Lt[j, i]
                        b += xi[i] * Nt[j, i]
                    acc += abs(a) * half[j] + abs(b) * half_nl[j]
                    seen = max(seen, abs(a + b))
            for i in range(n):
                cx += xi[i] * c[i]
            d[s] = (acc - abs(cx)) / norm
            lin_max = max(lin_max, seen / norm)
        elif not skip:
            if R is None:
                rank = _null_basis4(Ct, S, s, rank_tol * max(frob, 1e-300), Q, mm, xi)
            else:
                rank = _null_basis(Ct, S, s, n, k, rank_tol * max(math.sqrt(frob), 1e-300), Q, V)
            if n - rank > 2:
                return ARRAY_PATH, 0.0, 0, False, d, regular
            if n - rank == 2:
                J = _null_terms(Lt, Nt, c, half, half_nl, inS, Q, rank, rank + 1, Tx, Ty, w)
                d[s] = _circle_min(Tx, Ty, w, J, ang, H)
            else:  # rank n-1 near the tolerance: h at the one null direction
                J = _null_terms(Lt, Nt, c, half, half_nl, inS, Q, rank, rank, Tx, Ty, w)
                d[s] = _h(Tx, Ty, w, J, 1.0, 0.0)
        for col in range(k):
            inS[S[s, col]] = False

    # Du's sign rule; rank(Blin) = n iff some regular normal sees some column
    full_rank = lin_max > rank_tol * bmax
    kb, dmin, amin, ka = 0, np.inf, np.inf, 0
    for s in range(p):
        if math.isnan(d[s]):
            continue
        if d[s] < dmin:
            dmin, kb = d[s], s
        if abs(d[s]) < amin:
            amin, ka = abs(d[s]), s
    if not full_rank or dmin == np.inf:
        return OK, 0.0, ka, full_rank, d, regular
    value = dmin if dmin >= 0 else -amin
    kb = kb if dmin >= 0 else ka
    if abs(value) <= zero_tol * scale:
        value = 0.0
    return OK, value, kb, True, d, regular


@numba.njit(cache=True)
def _pow2(x):
    """The power of two 2^e with x = m 2^e, 0.5 <= m < 1, for positive finite x; else 1."""
    if x > 0.0 and x < np.inf:
        e = math.frexp(x)[1]
        return math.ldexp(1.0, min(e, 1023))  # 2^1024 is not a float: x >= 2^1023 takes 2^1023
    return 1.0


@numba.njit(cache=True)
def _exponent(x):
    """e with x = m 2^e, 0.5 <= m < 1, for positive finite x; else 0 (``_pow2(x) = 2^e``)."""
    if x > 0.0 and x < np.inf:
        return math.frexp(x)[1]
    return 0


@numba.njit(cache=True)
def balance(Bl, Bnl, lower, upper, u0):
    """The problem scaled by powers of two, and the effort scale s (``authority.balanced_problem``).

    Column j is divided by b_j = 2^e_j and its limits multiplied by it, then the limits
    and u0 are divided by s = 2^e_s: the limits in one step, ``ldexp(limit, e_j - e_s)``,
    so that limits near the largest float (±1e308) do not overflow on the way (the same
    numbers as two steps wherever those do not overflow).

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness.
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.

    Returns
    -------
    tuple
        (Bl, Bnl, lower, upper, u0) balanced, and s.
    """
    n, m = Bl.shape
    Bl2, Bnl2 = np.empty((n, m)), np.empty((n, m))
    lo2, hi2 = np.empty(m), np.empty(m)
    eb = np.empty(m, np.int64)
    top, any_limit = 0, False
    for j in range(m):
        c = 0.0
        for i in range(n):
            c = max(c, abs(Bl[i, j]), abs(Bnl[i, j]))
        b = _pow2(c)
        eb[j] = _exponent(c)
        for i in range(n):
            Bl2[i, j] = Bl[i, j] / b
            Bnl2[i, j] = Bnl[i, j] / b
        lim = max(abs(lower[j]), abs(upper[j]))
        if lim > 0.0 and lim < np.inf:
            e = _exponent(lim) + eb[j]
            top = e if not any_limit else max(top, e)
            any_limit = True
    es = min(top, 1023) if any_limit else 0  # 2^1024 is not a float
    for j in range(m):
        lo2[j] = math.ldexp(lower[j], eb[j] - es)
        hi2[j] = math.ldexp(upper[j], eb[j] - es)
    s = math.ldexp(1.0, es)
    u2 = np.empty(n)
    for i in range(n):
        u2[i] = u0[i] / s
    return Bl2, Bnl2, lo2, hi2, u2, s


@numba.njit(cache=True)
def column_exponents(Bl, Bnl, lower, upper):
    """The binary exponents :func:`balance` scales by, column by column.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness.
    lower, upper : ndarray, shape (m,)
        Input limits.

    Returns
    -------
    eb : ndarray of int64, shape (m,)
        e_j with b_j = 2^e_j the column's scale (its largest derivative, as in :func:`balance`).
    el : ndarray of int64, shape (m,)
        The exponent of the column's largest finite nonzero limit plus e_j; the effort
        scale of a set of columns is 2^min(max el_j, 1023) over those with ``has_limit``.
    has_limit : ndarray of bool, shape (m,)
        Whether the column has a finite nonzero limit.
    """
    n, m = Bl.shape
    eb, el = np.empty(m, np.int64), np.empty(m, np.int64)
    has_limit = np.empty(m, np.bool_)
    for j in range(m):
        c = 0.0
        for i in range(n):
            c = max(c, abs(Bl[i, j]), abs(Bnl[i, j]))
        eb[j] = _exponent(c)
        lim = max(abs(lower[j]), abs(upper[j]))
        has_limit[j] = lim > 0.0 and lim < np.inf
        el[j] = _exponent(lim) + eb[j] if has_limit[j] else 0
    return eb, el, has_limit


#: The n = 4 pieces of :func:`xacai_kernel` that :mod:`~ftsizing.controllability.batched`
#: assembles case by case: the same compiled functions, so the same numbers.
subset_normal = _cross
null_basis_4 = _null_basis4
null_space_terms = _null_terms
circle_minimum = _circle_min


def compile_last_helpers() -> None:
    """Compile (or load) the helpers :func:`xacai_kernel` calls last, with the types it passes them.

    Typing ``xacai_kernel`` compiles each helper it calls when it reaches the call, in
    the order of the code: ``_finite_problem``, ``_cross``, ``_null_basis4`` (or
    ``_null_basis``), then ``_null_terms`` and ``_circle_min`` (with ``_h``), about a
    quarter of the whole compile; :mod:`~ftsizing.controllability.precompile` has
    these last two compiled beside a forked compile of the rest. The argument types
    are those of the kernel's own arrays (C-contiguous float64 rows of one scratch
    array, a bool mask, int64 counts); tests/test_precompile.py checks that the
    kernel then adds no signature of its own. Called on a tiny dummy problem.

    Returns
    -------
    None
        The helpers are compiled, or loaded from numba's cache.
    """

    m, n = 3, 4
    scratch = np.zeros((5, 2 * m + 1))
    terms = _null_terms(
        np.zeros((m, n)),
        np.zeros((m, n)),
        np.zeros(n),
        np.zeros(m),
        np.zeros(m),
        np.zeros(m, dtype=np.bool_),
        np.zeros((n, n)),
        2,
        3,
        scratch[0],
        scratch[1],
        scratch[2],
    )
    _circle_min(scratch[0], scratch[1], scratch[2], terms, scratch[3], scratch[4])
