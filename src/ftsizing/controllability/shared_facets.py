"""The facets a vehicle's failure cases share, computed once, and the XACAI of each case from them.

A loss or a lock (H_jj = 0, eq 13-14) removes column j and leaves the others as
they are. The (n-1)-subsets of a case are then exactly the healthy subsets
without a failed column, in the same lexicographic order, and the balanced
columns (:func:`ftsizing.controllability.kernel.balance`, a power of two per
column) are the healthy ones. So what :func:`~ftsizing.controllability.kernel.xacai_kernel`
computes per subset from the columns alone is the same in every case:

* the normal ξ_S and its norm, whether S is regular (eq 38 on Blin = Bl + Bnl);
* per column j ∉ S, |ξ_Sᵀbl_j| and |ξ_Sᵀbnl_j|, and |ξ_Sᵀ(bl_j + bnl_j)| for the rank test;
* for a degenerate S, the orthonormal basis of its null space and the columns'
  coordinates in it.

:func:`xacai_shared` computes them once per vehicle, in one compiled call with
every case. Per case what is left is what the failure changes: the effort scale
2^e (limits and u0 of eq 16 divided by it), the centre term F_c − u0', and per
surviving subset the sum of its live columns' terms
Σ_{j∉S, live} ½(|ξᵀbl_j| Δ_j + |ξᵀbnl_j| Δnl_j) (eq 43), added in the kernel's
order (a failed column adds +0.0), then the minimum with Du's sign rule. The terms
of a given effort scale are tabulated once for all the cases that have it, and the
sums of a given set of failed columns once for the cases that share it (a column's
loss and its locks differ only in u0'), with the case's regular subsets gathered
side by side, so that a case's distances and their minimum are one pass over
contiguous rows; ties go to the first subset, as in the kernel's loop. Every
floating-point operation of the index is the
kernel's, on the same operands and in the same order, so the index is the
per-call one to the last bit (tests/test_batched_precomputed.py).

A degenerate subset's distance is a minimum over the unit circle of its null
space (:func:`~ftsizing.controllability.kernel.circle_minimum`, O(J²) in its J
terms), at most h at any of its column breakpoints z_a ⊥ T_a,

    h(z_a) = (Σ_{live b} w_b |T_a × T_b| − |T_a × T_c|) / ‖T_a‖,

and equal to the least of those when it is > 0 (the kernel's shortcut). The
healthy sums Σ_b w_b |T_a × T_b| are tabulated once, the failed columns' terms
subtracted once per set of failed columns, the centre's added per case. When that estimate, in
magnitude, exceeds the least |d| found by :data:`PRUNE_MARGIN` of the terms' size,
the subset's |d| does too: it can set neither the minimum nor Du's least |d| and
is left out. Otherwise its circle minimum is computed as the kernel does.

n = 4 axes only (the kernel's written-out pass); the caller runs the whole
kernel for other n and for partial losses.
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

from ftsizing.controllability.kernel import (  # noqa: E402
    ARRAY_PATH,
    BAD_INPUT,
    OK,
    balance,
    circle_minimum,
    column_exponents,
    null_basis_4,
    subset_normal,
)

__all__ = ["MAX_PAIR_TERMS", "NOT_SHARED", "PRUNE_MARGIN", "xacai_shared"]

#: Relative margin (to the size of a degenerate subset's terms) by which its estimated
#: least breakpoint value must exceed the least |d| so far, in magnitude, before the
#: subset is left out (the estimate's rounding is some 1e-16 of that size).
PRUNE_MARGIN = 1e-9

#: Largest p (2(m - n + 1))² of a vehicle whose cases share its facets: the pairwise
#: terms of its degenerate subsets, if all were degenerate, in 32 MB. Larger vehicles
#: (m ≥ 25 effectors at n = 4) run the whole kernel per case.
MAX_PAIR_TERMS = 4_000_000

NOT_SHARED = -1  # status of a case this pass leaves to the caller (partial loss, few columns)
REGULAR, CIRCLE, LOW_RANK = 0, 1, 2  # subset kinds: regular, 2-D null space, rank < 2 (the array code's)


@numba.njit(cache=True)
def _subset_geometry(Lt, Nt, Ct, S, rank_tol):
    """Per subset: its complement, ξ, ‖ξ‖, kind, the |ξᵀb| terms; per degenerate one its circle's terms.

    A degenerate subset's terms are the coordinates (T_x, T_y) of each column's two
    parts in the orthonormal basis of its null space, 2t + part for the t-th column
    off S, and their pairwise |T_a × T_b|.
    """
    m, n = Lt.shape
    p, k = S.shape
    r = m - k
    cols = np.empty((p, r), np.int64)
    xi, norm, kind = np.zeros((p, n)), np.zeros(p), np.zeros(p, np.int64)
    AL, AN, E = np.zeros((p, r)), np.zeros((p, r)), np.zeros((p, r))
    circle = np.full(p, -1, np.int64)
    pos = np.full((p, m), -1, np.int64)  # where column j sits in subset s's complement (-1: in s)
    colsq = np.zeros(m)
    for j in range(m):
        for i in range(n):
            colsq[j] += Ct[j, i] ** 2
    inS = np.zeros(m, np.bool_)
    x, mm, Q = np.empty(n), np.empty(6), np.empty((n, n))
    basis = np.empty((p, n, 2))  # the null space of degenerate subset s in basis[circle[s]]
    nc = 0
    for s in range(p):
        hadamard, frob = 1.0, 0.0
        for col in range(k):
            j = S[s, col]
            inS[j] = True
            hadamard *= colsq[j]
            frob += colsq[j]
        t = 0
        for j in range(m):
            if not inS[j]:
                cols[s, t], pos[s, j] = j, t
                t += 1
        for col in range(k):
            inS[S[s, col]] = False
        subset_normal(Ct, S, s, n, k, None, None, None, x)
        nrm = 0.0
        for i in range(n):
            nrm += x[i] ** 2
        nrm = math.sqrt(nrm)
        for i in range(n):
            xi[s, i] = x[i]
        norm[s] = nrm
        if nrm > rank_tol * max(math.sqrt(hadamard), 2.2250738585072014e-308):
            for t in range(r):
                j = cols[s, t]
                a = b = 0.0
                for i in range(n):
                    a += x[i] * Lt[j, i]
                    b += x[i] * Nt[j, i]
                AL[s, t], AN[s, t], E[s, t] = abs(a), abs(b), abs(a + b)
            continue
        norm[s] = 1.0  # not a facet: its d over ξ is never used
        if null_basis_4(Ct, S, s, rank_tol * max(frob, 1e-300), Q, mm, x) < 2:
            kind[s] = LOW_RANK
        else:
            kind[s] = CIRCLE
            circle[s] = nc
            for i in range(n):
                basis[nc, i, 0], basis[nc, i, 1] = Q[i, 2], Q[i, 3]
            nc += 1
    Qn, TQ, X = basis[:nc].copy(), np.zeros((nc, 2 * r, 2)), np.zeros((nc, 2 * r, 2 * r))
    for s in range(p):
        ci = circle[s]
        if ci < 0:
            continue
        for t in range(r):
            j = cols[s, t]
            for part in range(2):
                t0 = t1 = 0.0  # the kernel's _null_terms, operation for operation
                for i in range(n):
                    v = Lt[j, i] if part == 0 else Nt[j, i]
                    t0 += Qn[ci, i, 0] * v
                    t1 += Qn[ci, i, 1] * v
                TQ[ci, 2 * t + part, 0], TQ[ci, 2 * t + part, 1] = t0, t1
        for a in range(2 * r):
            for b in range(a):
                X[ci, a, b] = X[ci, b, a] = abs(TQ[ci, b, 0] * TQ[ci, a, 1] - TQ[ci, b, 1] * TQ[ci, a, 0])
    holders = np.empty((m, p * k // max(m, 1)), np.int64)  # the subsets that hold column j
    count = np.zeros(m, np.int64)
    for s in range(p):
        for col in range(k):
            j = S[s, col]
            holders[j, count[j]] = s
            count[j] += 1
    irregular = np.flatnonzero(kind != REGULAR)
    return (
        cols,
        xi,
        norm,
        kind,
        AL,
        AN,
        E,
        circle,
        Qn,
        TQ,
        X,
        pos,
        xi.T.copy(),
        holders,
        irregular,
    )


@numba.njit(cache=True)
def _scaled_terms(Lt, Nt, lower, upper, eb, es, geometry):
    """The terms of one effort scale 2^es: per column its ranges, centre and scale, per subset its terms.

    Regular subsets: T_S,j = |ξᵀbl_j| Δ_j/2 + |ξᵀbnl_j| Δnl_j/2 (eq 43). Degenerate
    ones: each term's weight w_a, its length ‖T_a‖, its healthy breakpoint sum
    Σ_b w_b |T_a × T_b|, 1/‖T_a‖ (1 for T_a = 0) and the sum Σ_a w_a ‖T_a‖ (the
    bound's size).
    """
    cols, _, _, kind, AL, AN, _, circle, _, TQ, X, _, _, _, _ = geometry
    m, n = Lt.shape
    p, r = cols.shape
    nc = TQ.shape[0]
    half, half_nl, sc = np.empty(m), np.empty(m), np.empty(m)
    centre = np.empty((m, n))
    for j in range(m):
        lo, hi = math.ldexp(lower[j], eb[j] - es), math.ldexp(upper[j], eb[j] - es)
        ahi = max(abs(lo), abs(hi))
        alo = 0.0 if lo <= 0 <= hi else min(abs(lo), abs(hi))
        half[j], half_nl[j] = 0.5 * (hi - lo), 0.5 * (ahi - alo)
        nl = nnl = 0.0
        for i in range(n):
            centre[j, i] = Lt[j, i] * 0.5 * (lo + hi) + Nt[j, i] * 0.5 * (alo + ahi)
            nl += Lt[j, i] ** 2
            nnl += Nt[j, i] ** 2
        sc[j] = math.sqrt(nl) * 2 * half[j] + math.sqrt(nnl) * 2 * half_nl[j]
    T = np.zeros((p, r))
    w, length, bp, size = np.zeros((nc, 2 * r)), np.zeros((nc, 2 * r)), np.zeros((nc, 2 * r)), np.zeros(nc)
    inv_len = np.ones((nc, 2 * r))
    for s in range(p):
        ci = circle[s]
        if kind[s] == REGULAR:
            for t in range(r):
                j = cols[s, t]
                T[s, t] = AL[s, t] * half[j] + AN[s, t] * half_nl[j]
        elif ci >= 0:
            for t in range(r):
                w[ci, 2 * t], w[ci, 2 * t + 1] = half[cols[s, t]], half_nl[cols[s, t]]
            for a in range(2 * r):
                length[ci, a] = math.hypot(TQ[ci, a, 0], TQ[ci, a, 1])
                if length[ci, a] > 0:
                    inv_len[ci, a] = 1.0 / length[ci, a]
                size[ci] += w[ci, a] * length[ci, a]
                for b in range(2 * r):
                    bp[ci, a] += w[ci, b] * X[ci, a, b]
    return half, half_nl, sc, centre, T, w, length, bp, size, inv_len


@numba.njit(cache=True, inline="always")
def _breakpoint_sums(s, ci, gone, nd, pos, w, length, bp, X, V):
    """Per term a of degenerate subset ``s``, Σ_{live b} w_b |T_a × T_b| of a set of failed columns.

    The healthy sum less the failed columns' terms (``gone[:nd]``, at ``pos`` in the
    subset's complement), in ``V[ci, a]``; inf where a is no breakpoint of the
    case (w_a = 0, T_a = 0 or a failed column's term). A
    subtraction, not the kernel's sum, which is why it only decides which subsets
    to compute. It depends on the failed columns alone, so the cases that share
    them share it.
    """
    for a in range(w.shape[1]):
        V[ci, a] = np.inf
        if w[ci, a] <= 0 or length[ci, a] <= 0:
            continue
        v = bp[ci, a]
        failed_column = False
        for q in range(nd):
            t = pos[s, gone[q]]
            failed_column = failed_column or a // 2 == t
            v -= w[ci, 2 * t] * X[ci, a, 2 * t] + w[ci, 2 * t + 1] * X[ci, a, 2 * t + 1]
        if not failed_column:
            V[ci, a] = v


@numba.njit(cache=True, inline="always")
def _breakpoint_minimum(ci, t0, t1, TQ, inv_len, V):
    """Approximately min_a h(z_a) over the case's column breakpoints z_a ⊥ T_a (w_a > 0, T_a ≠ 0).

    h(z_a) = (Σ_{live b} w_b |T_a × T_b| − |T_a × T_c|) / ‖T_a‖, the sums from
    :func:`_breakpoint_sums`. inf when there is no such breakpoint.
    """
    best = np.inf
    for a in range(V.shape[1]):  # no branch: V is inf off the breakpoints
        best = min(best, (V[ci, a] - abs(TQ[ci, a, 0] * t1 - TQ[ci, a, 1] * t0)) * inv_len[ci, a])
    return best


@numba.njit(cache=True, inline="always")
def _failed_columns_terms(live, gone, nd, S, geometry, terms, skip, cmax, rank_tol, pattern):
    """What a set of failed columns alone decides, shared by the cases that have it.

    The case's regular subsets in order (``okidx``), each with the sum of its live
    columns' terms (eq 43) in the kernel's order, its normal and norm, gathered side
    by side; its live degenerate subsets with their breakpoint sums; the generator
    scale, and the rank test (rank(Blin) = n iff some regular normal sees some live
    column). Returns (kind, regular subsets, degenerate subsets, full rank, scale),
    kind 0 for no live degenerate subset (or ``skip``), 1 for 2-D null spaces and
    :data:`LOW_RANK` for one of lower rank.
    """
    cols, _, norm, kind, _, _, E, circle, _, _, X, pos, xiT, holders, irregular = geometry
    _, _, sc, _, T, w, length, bp, _, _ = terms
    ok, lv, V, okidx, acc_c, xi_c, norm_c, live_circles = pattern
    p, k = S.shape
    r, n = cols.shape[1], xiT.shape[0]
    for j in range(live.shape[0]):
        lv[j] = 1.0 if live[j] else 0.0
    for s in range(p):
        ok[s] = kind[s] == REGULAR
    for q in range(nd):  # the subsets of a failed column are not the case's
        for h in range(holders.shape[1]):
            ok[holders[gone[q], h]] = False
    nok = 0
    for s in range(p):
        if ok[s]:
            acc = 0.0  # term by term in the kernel's order
            for t in range(r):
                acc += T[s, t] * lv[cols[s, t]]  # a failed column adds +0.0: the live sum, bit for bit
            okidx[nok], acc_c[nok], norm_c[nok] = s, acc, norm[s]
            for i in range(n):
                xi_c[nok, i] = xiT[i, s]
            nok += 1
    nlc = 0
    for h in range(irregular.shape[0]):
        s = irregular[h]
        alive = 1.0
        for col in range(k):
            alive *= lv[S[s, col]]
        if alive != 0.0 and not skip:
            if kind[s] == LOW_RANK:
                return LOW_RANK, nok, 0, False, 1e-300
            live_circles[nlc] = s
            _breakpoint_sums(s, circle[s], gone, nd, pos, w, length, bp, X, V)
            nlc += 1
    scale, bmax = 1e-300, 1e-300
    for j in range(live.shape[0]):
        if live[j]:
            bmax, scale = max(bmax, cmax[j]), max(scale, sc[j])
    full_rank = False
    for h in range(nok):
        s = okidx[h]
        seen = 0.0
        for t in range(r):
            if live[cols[s, t]]:
                seen = max(seen, E[s, t])
        if seen / norm[s] > rank_tol * bmax:
            full_rank = True
            break
    return (1 if nlc else 0), nok, nlc, full_rank, scale


@numba.njit(cache=True, inline="always")
def _case_index(live, u0, es, geometry, terms, shared, zero_tol, work, pattern):
    """XACAI of one case from the shared geometry: (status, value, healthy subset, full rank).

    ``pattern`` holds what its failed columns decide and ``shared`` that function's
    return (:func:`_failed_columns_terms`). The regular subsets' distances
    d = (Σ terms − |ξᵀ(F_c − u0')|)/‖ξ‖ and their least d and |d| in one pass; then
    the degenerate subsets whose |d| may be below that least |d|: the kernel's d of
    a degenerate subset is its circle minimum, ≤ h at every breakpoint and equal to
    the least breakpoint value when that is > 0 (the shortcut of
    :func:`~ftsizing.controllability.kernel.circle_minimum`). So when that value,
    estimated, exceeds the least |d| so far in magnitude (by :data:`PRUNE_MARGIN` of
    the terms' size), the subset's |d| does too, and it can set neither the minimum
    nor Du's least |d| (a negative one is matched by a regular facet's negative d:
    u0' outside the attainable set is outside one of its facets). Ties go to the first subset, as in the
    kernel's loop, so the index, its subset and its rank flag are the kernel's.
    """
    cols, _, _, _, _, _, _, circle, Qn, TQ, _, _, _, _, _ = geometry
    half, half_nl, _, centre, _, _, _, _, size, inv_len = terms
    _, _, V, okidx, acc_c, xi_c, norm_c, live_circles = pattern
    kind, nok, nlc, full_rank, scale = shared
    m, n = centre.shape
    r = cols.shape[1]
    scratch, c = work
    s_eff = math.ldexp(1.0, es)
    for i in range(n):
        c[i] = -(u0[i] / s_eff)  # the kernel's -u0 of the balanced problem
        if not math.isfinite(c[i]):
            return BAD_INPUT, 0.0, 0, False
    for j in range(m):
        if live[j]:
            for i in range(n):
                c[i] += centre[j, i]
    if kind == LOW_RANK:
        return ARRAY_PATH, 0.0, 0, False

    kb, dmin, ka, amin = 0, np.inf, 0, np.inf  # Du's sign rule, as the kernel's last loop
    for h in range(nok):
        cx = 0.0
        for i in range(n):
            cx += xi_c[h, i] * c[i]
        d = (acc_c[h] - abs(cx)) / norm_c[h]  # the kernel's d, for a regular subset
        if d < dmin:
            dmin, kb = d, okidx[h]
        if abs(d) < amin:
            amin, ka = abs(d), okidx[h]

    Tx, Ty, wt, ang, Hs = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4]
    for h in range(nlc):
        s = live_circles[h]
        ci = circle[s]
        t0 = t1 = 0.0
        for i in range(n):
            t0 += Qn[ci, i, 0] * c[i]
            t1 += Qn[ci, i, 1] * c[i]
        est = _breakpoint_minimum(ci, t0, t1, TQ, inv_len, V)
        if est < np.inf and abs(est) - PRUNE_MARGIN * (size[ci] + math.hypot(t0, t1)) > amin:
            continue
        J = 0
        for t in range(r):
            j = cols[s, t]
            if live[j]:
                Tx[J], Ty[J], wt[J] = TQ[ci, 2 * t, 0], TQ[ci, 2 * t, 1], half[j]
                Tx[J + 1], Ty[J + 1], wt[J + 1] = TQ[ci, 2 * t + 1, 0], TQ[ci, 2 * t + 1, 1], half_nl[j]
                J += 2
        Tx[J], Ty[J], wt[J] = t0, t1, -1.0
        d = circle_minimum(Tx, Ty, wt, J + 1, ang, Hs)
        if d < dmin or (d == dmin and s < kb):
            dmin, kb = d, s
        if abs(d) < amin or (abs(d) == amin and s < ka):
            amin, ka = abs(d), s

    if not full_rank or dmin == np.inf:
        return OK, 0.0, ka, full_rank
    value = dmin if dmin >= 0 else -amin
    kb = kb if dmin >= 0 else ka
    if abs(value) <= zero_tol * scale:
        value = 0.0
    return OK, value * s_eff, kb, True


@numba.njit(cache=True, inline="always")
def _same_columns(a, b):
    """Whether two cases have the same live columns."""
    for j in range(a.shape[0]):
        if a[j] != b[j]:
            return False
    return True


@numba.njit(cache=True)
def _effort_exponent(live, el, has_limit):
    """The e of the effort scale 2^e that ``kernel.balance`` finds for the live columns."""
    top, any_limit = 0, False
    for j in range(live.shape[0]):
        if live[j] and has_limit[j]:
            top = el[j] if not any_limit else max(top, el[j])
            any_limit = True
    return min(top, 1023) if any_limit else 0


@numba.njit(cache=True)
def _shared_cases(Bl, Bnl, lower, upper, H, k):
    """Which cases this pass answers: the vehicle finite with ordered limits, H_jj in {0, 1}, ≥ k live."""
    n, m = Bl.shape
    c = H.shape[0]
    ok = np.zeros(c, np.bool_)
    for j in range(m):
        if not (math.isfinite(lower[j]) and math.isfinite(upper[j]) and lower[j] <= upper[j]):
            return ok
        for i in range(n):
            if not (math.isfinite(Bl[i, j]) and math.isfinite(Bnl[i, j])):
                return ok
    for q in range(c):
        count, binary = 0, True
        for j in range(m):
            binary = binary and (H[q, j] == 0.0 or H[q, j] == 1.0)
            count += H[q, j] == 1.0
        ok[q] = binary and count >= k
    return ok


# The helpers marked inline="always" are compiled into this pass, with its IEEE division
# (no zero check to stop the loops vectorising): no call per case and subset.
@numba.njit(cache=True, error_model="numpy")
def _shared_pass(Bl, Bnl, lower, upper, H, U0, S, skip, rank_tol, zero_tol):
    """The healthy geometry once, each effort scale's terms once, then every shared case's index."""
    n, m = Bl.shape
    c = H.shape[0]
    status, value = np.full(c, NOT_SHARED, np.int64), np.zeros(c)
    k, full = np.zeros(c, np.int64), np.zeros(c, np.bool_)
    shared = _shared_cases(Bl, Bnl, lower, upper, H, S.shape[1])
    if not shared.any():
        return status, value, k, full
    B2, N2 = balance(Bl, Bnl, lower, upper, np.zeros(n))[:2]
    Lt, Nt, Ct = np.empty((m, n)), np.empty((m, n)), np.empty((m, n))
    cmax = np.zeros(m)
    for j in range(m):
        for i in range(n):
            Lt[j, i], Nt[j, i] = B2[i, j], N2[i, j]
            Ct[j, i] = B2[i, j] + N2[i, j]  # eq 38: the facet normals come from Blin = Bl + Bnl
            cmax[j] = max(cmax[j], abs(Ct[j, i]))
    eb, el, has_limit = column_exponents(Bl, Bnl, lower, upper)
    geometry = _subset_geometry(Lt, Nt, Ct, S, rank_tol)
    es = np.empty(c, np.int64)
    live = np.empty((c, m), np.bool_)
    gone, nd = np.empty((c, m), np.int64), np.zeros(c, np.int64)  # each case's failed columns
    for q in range(c):
        for j in range(m):
            live[q, j] = H[q, j] == 1.0
            if not live[q, j]:
                gone[q, nd[q]] = j
                nd[q] += 1
        es[q] = _effort_exponent(live[q], el, has_limit)
    p, r = S.shape[0], m - S.shape[1]
    nc = geometry[9].shape[0]
    work = (np.empty((5, 2 * r + 1)), np.empty(n))
    pattern = (
        np.empty(p, np.bool_),
        np.empty(m),
        np.empty((nc, 2 * r)),
        np.empty(p, np.int64),
        np.empty(p),
        np.empty((p, n)),
        np.empty(p),
        np.empty(p, np.int64),
    )
    key = np.zeros(c, np.int64)  # the live columns as bits: a sort key (equal rows are checked)
    for q in range(c):
        for j in range(min(m, 62)):
            key[q] |= np.int64(live[q, j]) << j
    done = ~shared
    for q0 in range(c):
        if done[q0]:
            continue
        terms = _scaled_terms(Lt, Nt, lower, upper, eb, es[q0], geometry)
        group = np.flatnonzero(~done & (es == es[q0]))
        done[group] = True
        group = group[np.argsort(key[group], kind="mergesort")]
        last = -1  # the case whose failed columns ``pattern`` holds
        shared_terms = (0, 0, 0, False, 1e-300)
        for q in group:
            if last < 0 or not _same_columns(live[q], live[last]):
                shared_terms = _failed_columns_terms(
                    live[q], gone[q], nd[q], S, geometry, terms, skip, cmax, rank_tol, pattern
                )
                last = q
            status[q], value[q], k[q], full[q] = _case_index(
                live[q], U0[q], es[q], geometry, terms, shared_terms, zero_tol, work, pattern
            )
    return status, value, k, full


def xacai_shared(Bl, Bnl, lower, upper, H, U0, *, skip: bool, rank_tol: float, zero_tol: float):
    """The XACAI of a vehicle's loss and lock cases from the facets of its healthy columns (n = 4).

    Parameters
    ----------
    Bl, Bnl : array_like, shape (4, m)
        The healthy linear and even-term effectiveness.
    lower, upper : array_like, shape (m,)
        Input limits.
    H : array_like, shape (c, m)
        Per case the diagonal of eq 13-14. Cases with only 0 (a loss or a lock) and
        1, and at least 3 live columns, are answered here, provided the vehicle's
        values are finite, its limits in order and its size within
        :data:`MAX_PAIR_TERMS`; the others get :data:`NOT_SHARED`.
    U0 : array_like, shape (c, 4)
        Per case, the effort to hold u0' (eq 16).
    skip : bool
        Drop the degenerate subsets (``degenerate='skip'`` of
        :func:`~ftsizing.controllability.authority.xacai`).
    rank_tol, zero_tol : float
        ``facets.RANK_TOL`` and ``authority.ZERO_TOL``.

    Returns
    -------
    status : ndarray of int
        Per case :data:`~ftsizing.controllability.kernel.OK`, :data:`NOT_SHARED`, or
        the kernel's hand-back (:data:`~ftsizing.controllability.kernel.BAD_INPUT`: a
        non-finite u0'; :data:`~ftsizing.controllability.kernel.ARRAY_PATH`: a null
        space of dimension ≥ 3), which the caller's per-call path answers.
    value : ndarray
        The XACAI (Du's sign rule, 0 within ``zero_tol``), per case.
    k : ndarray of int
        The binding subset, a row of the healthy ``kernel_tables(4, m)[0]``.
    full_rank : ndarray of bool

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 13-16 (the failed system) and 38-43 (the XACAI).
    """
    from ftsizing.controllability.authority import kernel_tables

    Bl, Bnl, lower, upper, H, U0 = (
        np.ascontiguousarray(a, dtype=float) for a in (Bl, Bnl, lower, upper, H, U0)
    )
    n, m = Bl.shape
    S = kernel_tables(n, m)[0]
    if n != 4 or S.shape[0] * (2 * (m - n + 1)) ** 2 > MAX_PAIR_TERMS:
        c = H.shape[0]
        return np.full(c, NOT_SHARED, np.int64), np.zeros(c), np.zeros(c, np.int64), np.zeros(c, np.bool_)
    return _shared_pass(Bl, Bnl, lower, upper, H, U0, S, skip, rank_tol, zero_tol)
