"""The compiled pass behind :func:`ftsizing.controllability.exact_index.exact_index`.

Branch zonotopes of eq 33's attainable set (H-representations from merged
generators), ray exits, the exact local test of membership in the closure of the
complement, and the nearest-first enumeration of at most n facet hyperplanes. The
method and its proof are in the docstring of :mod:`~ftsizing.controllability.exact_index`.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

from ftsizing.controllability.branch_search import (  # noqa: E402
    OFF_PLANE_RTOL,
    branch_distance_bound,
    branch_slack,
    branches_by_slack,
    flat_burier,
    near_facets,
    unburied_hyperplanes,
)

#: relative (to the generator scale) tolerance of facet activity and membership
FACET_TOL = 1e-10
#: generators whose directions differ by less than this (sine) are merged
PARALLEL_TOL = 1e-10
#: relative tolerance under which an (n-1)-subset is rank deficient
RANK_TOL = 1e-9

#: Status of :func:`exact_index_kernel`: u0 inside the attainable set, outside it, or
#: no branch zonotope is full-dimensional (the set has no interior).
INSIDE, OUTSIDE, EMPTY = 0, 1, 2

__all__ = [
    "EMPTY",
    "FACET_TOL",
    "INSIDE",
    "OUTSIDE",
    "PARALLEL_TOL",
    "RANK_TOL",
    "branch_zonotopes",
    "exact_index_kernel",
]


# ---------------------------------------------------------------- compiled core
@numba.njit(cache=True)
def _eliminate(M, x, k, tol):
    """Forward Gaussian elimination with partial pivoting of ``M[:k, :k]`` and ``x``, in place.

    Returns ``(det M, ok)``; ``ok`` is False, and det 0, at the first pivot below
    ``tol`` in magnitude (or exactly zero), where ``M`` and ``x`` are left part-reduced.
    """
    det = 1.0
    for c in range(k):
        piv = c
        best = abs(M[c, c])
        for i in range(c + 1, k):
            if abs(M[i, c]) > best:
                best = abs(M[i, c])
                piv = i
        if best < tol or best == 0.0:
            return 0.0, False
        if piv != c:
            for q in range(k):
                t = M[c, q]
                M[c, q] = M[piv, q]
                M[piv, q] = t
            t = x[c]
            x[c] = x[piv]
            x[piv] = t
            det = -det
        det *= M[c, c]
        for i in range(c + 1, k):
            f = M[i, c] / M[c, c]
            for q in range(c, k):
                M[i, q] -= f * M[c, q]
            x[i] -= f * x[c]
    return det, True


@numba.njit(cache=True)
def generalised_cross_into(G, sub, n, out):
    """Generalised cross product of the columns G[sub[0..n-2]] (rows of G), into ``out``.

    The compiled form of :func:`ftsizing.controllability.geometry.generalised_cross`,
    with its sign convention: out_j = (-1)^(j+n-1) det(M without row j), so that
    det([M | x]) = x · out (M the n × (n-1) matrix of the columns). Written out for
    n ≤ 4, by Gaussian elimination above.
    """
    if n == 2:
        a = G[sub[0]]
        out[0] = -a[1]
        out[1] = a[0]
        return
    if n == 3:
        a = G[sub[0]]
        b = G[sub[1]]
        out[0] = a[1] * b[2] - a[2] * b[1]
        out[1] = a[2] * b[0] - a[0] * b[2]
        out[2] = a[0] * b[1] - a[1] * b[0]
        return
    if n == 4:
        a = G[sub[0]]
        b = G[sub[1]]
        c = G[sub[2]]
        m01 = a[0] * b[1] - a[1] * b[0]
        m02 = a[0] * b[2] - a[2] * b[0]
        m03 = a[0] * b[3] - a[3] * b[0]
        m12 = a[1] * b[2] - a[2] * b[1]
        m13 = a[1] * b[3] - a[3] * b[1]
        m23 = a[2] * b[3] - a[3] * b[2]
        d123 = c[3] * m12 - c[2] * m13 + c[1] * m23
        d023 = c[3] * m02 - c[2] * m03 + c[0] * m23
        d013 = c[3] * m01 - c[1] * m03 + c[0] * m13
        d012 = c[2] * m01 - c[1] * m02 + c[0] * m12
        out[0] = -d123
        out[1] = d023
        out[2] = -d013
        out[3] = d012
        return
    k = n - 1
    M = np.empty((k, k))
    scratch = np.zeros(k)
    for r in range(n):
        rr = 0
        for i in range(n):
            if i == r:
                continue
            for c in range(k):
                M[rr, c] = G[sub[c], i]
            rr += 1
        det, _ = _eliminate(M, scratch, k, 0.0)
        out[r] = det * (1.0 if (r + n - 1) % 2 == 0 else -1.0)


@numba.njit(cache=True)
def branch_zonotopes(Bl, Bnl, lower, upper):
    """Branch zonotopes of eq 33's set: merged generators, centres and H-representations.

    Each straddling column with even terms splits into its δ ≥ 0 and δ ≤ 0 halves;
    every choice of halves (a branch) is a zonotope, and the attainable set is
    their union.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness, ``u = Bl δ + Bnl |δ|`` (eq 40).
    lower, upper : ndarray, shape (m,)
        Input limits.

    Returns
    -------
    tuple
        (vcols, GM, CM, KM, gmap, gsign, XI, H, FS, NF, full, scale, half, mid, arm).
        ``arm[b, j]`` is the vector a with column j's point a·δ on branch b,
        ``mid``/``half`` the centre and half-width of δ's interval on that branch.
    """
    n, m = Bl.shape
    vc = np.empty(m, np.int64)
    s = 0
    for j in range(m):
        nl = 0.0
        for i in range(n):
            nl += Bnl[i, j] * Bnl[i, j]
        if nl > 0.0 and lower[j] < 0.0 < upper[j]:
            vc[s] = j
            s += 1
    vcols = vc[:s].copy()
    nb = 1 << s
    arm = np.zeros((nb, m, n))
    mid = np.zeros((nb, m))
    half = np.zeros((nb, m))
    scale = 0.0
    for b in range(nb):
        v = 0
        for j in range(m):
            isv = v < s and vcols[v] == j
            if isv:
                plus = (b >> v) & 1
                v += 1
                sg = 1.0 if plus else -1.0
                lo = 0.0 if plus else lower[j]
                hi = upper[j] if plus else 0.0
            else:
                lo = lower[j]
                hi = upper[j]
                sg = 1.0 if lo >= 0.0 else -1.0
            for i in range(n):
                arm[b, j, i] = Bl[i, j] + sg * Bnl[i, j]
            mid[b, j] = 0.5 * (lo + hi)
            half[b, j] = 0.5 * (hi - lo)
    for j in range(m):  # generator scale: longest column path
        best = 0.0
        for b in range(nb):
            g = 0.0
            for i in range(n):
                g += arm[b, j, i] ** 2
            best = max(best, np.sqrt(g) * 2.0 * half[b, j])
        scale += best
    scale = max(scale, 1e-300)
    tiny = 1e-14 * scale

    GM = np.zeros((nb, m, n))
    CM = np.zeros((nb, n))
    KM = np.zeros(nb, np.int64)
    gmap = -np.ones((nb, m), np.int64)
    gsign = np.zeros((nb, m))
    for b in range(nb):
        k = 0
        for j in range(m):
            g = np.empty(n)
            gn = 0.0
            for i in range(n):
                CM[b, i] += arm[b, j, i] * mid[b, j]
                g[i] = arm[b, j, i] * half[b, j]
                gn += g[i] * g[i]
            gn = np.sqrt(gn)
            if gn <= tiny:
                continue
            found = -1
            sgn = 1.0
            for q in range(k):
                qn = 0.0
                dot = 0.0
                for i in range(n):
                    qn += GM[b, q, i] ** 2
                    dot += GM[b, q, i] * g[i]
                qn = np.sqrt(qn)
                # sine of the angle: residual of g off q, relative to |g|
                res = 0.0
                for i in range(n):
                    r = g[i] - dot / (qn * qn) * GM[b, q, i]
                    res += r * r
                if np.sqrt(res) <= PARALLEL_TOL * gn:
                    found = q
                    sgn = 1.0 if dot >= 0 else -1.0
                    break
            if found < 0:
                for i in range(n):
                    GM[b, k, i] = g[i]
                gmap[b, j] = k
                gsign[b, j] = 1.0
                k += 1
            else:
                for i in range(n):
                    GM[b, found, i] += sgn * g[i]
                gmap[b, j] = found
                gsign[b, j] = sgn
        KM[b] = k

    # facets of every branch, from the (n-1)-subsets of its merged generators
    kmax = 0
    for b in range(nb):
        kmax = max(kmax, KM[b])
    p = 1
    for t in range(n - 1):  # C(kmax, n-1)
        p = p * (kmax - t) // (t + 1)
    p = max(p, 1)
    XI = np.zeros((nb, 2 * p, n))
    H = np.zeros((nb, 2 * p))
    FS = -np.ones((nb, 2 * p, n - 1), np.int64)
    NF = np.zeros(nb, np.int64)
    full = np.zeros(nb, np.bool_)
    xi = np.empty(n)
    sub = np.empty(n - 1, np.int64)
    for b in range(nb):
        k = KM[b]
        if k < n - 1 or n < 2:
            continue
        for t in range(n - 1):
            sub[t] = t
        f = 0
        while True:
            generalised_cross_into(GM[b], sub, n, xi)
            nx = 0.0
            had = 1.0
            for i in range(n):
                nx += xi[i] * xi[i]
            for t in range(n - 1):
                g2 = 0.0
                for i in range(n):
                    g2 += GM[b, sub[t], i] ** 2
                had *= np.sqrt(g2)
            nx = np.sqrt(nx)
            if nx > RANK_TOL * had and nx > 0.0:
                w = 0.0
                hc = 0.0
                for i in range(n):
                    xi[i] /= nx
                    hc += xi[i] * CM[b, i]
                for q in range(k):
                    insub = False
                    for t in range(n - 1):
                        if sub[t] == q:
                            insub = True
                    if insub:
                        continue
                    d = 0.0
                    for i in range(n):
                        d += xi[i] * GM[b, q, i]
                    w += abs(d)
                if w > FACET_TOL * scale:
                    full[b] = True
                for i in range(n):
                    XI[b, f, i] = xi[i]
                    XI[b, f + 1, i] = -xi[i]
                H[b, f] = hc + w
                H[b, f + 1] = -hc + w
                for t in range(n - 1):
                    FS[b, f, t] = sub[t]
                    FS[b, f + 1, t] = sub[t]
                f += 2
            # next combination
            t = n - 2
            while t >= 0 and sub[t] == k - (n - 1) + t:
                t -= 1
            if t < 0:
                break
            sub[t] += 1
            for q in range(t + 1, n - 1):
                sub[q] = sub[q - 1] + 1
        NF[b] = f
    return vcols, GM, CM, KM, gmap, gsign, XI, H, FS, NF, full, scale, half, mid, arm


@numba.njit(cache=True)
def _ray_exit(XI, H, NF, full, u0, d, n, tol):
    """First exit distance of the ray u0 + t d (|d| = 1) from the union of the full branches."""
    nb = NF.shape[0]
    lo = np.empty(nb)
    hi = np.empty(nb)
    for b in range(nb):
        lo[b] = -np.inf
        hi[b] = np.inf
        if not full[b]:
            lo[b] = np.inf
            continue
        for f in range(NF[b]):
            e = H[b, f]
            a = 0.0
            for i in range(n):
                e -= XI[b, f, i] * u0[i]
                a += XI[b, f, i] * d[i]
            if a > 1e-15:
                hi[b] = min(hi[b], e / a)
            elif a < -1e-15:
                lo[b] = max(lo[b], e / a)
            elif e < -tol:
                lo[b] = np.inf
    cur = 0.0
    moved = True
    while moved:
        moved = False
        for b in range(nb):
            if lo[b] <= cur + tol and hi[b] > cur + tol and lo[b] <= hi[b]:
                cur = hi[b]
                moved = True
    return cur


@numba.njit(cache=True)
def _solve_small(A, rhs, k):
    """Solve the k×k system A x = rhs (Gaussian elimination, pivoting); None-safe: returns ok flag."""
    M = A[:k, :k].copy()
    x = rhs[:k].copy()
    _, ok = _eliminate(M, x, k, 1e-13)
    if not ok:
        return x, False
    for c in range(k - 1, -1, -1):
        t = x[c]
        for q in range(c + 1, k):
            t -= M[c, q] * x[q]
        x[c] = t / M[c, c]
    return x, True


@numba.njit(cache=True)
def _covered_fail(nrm, owner, q, tb, nt, c, margin):
    """True when direction c leaves every branch's tangent cone (some active ξ·c > margin)."""
    for t in range(nt):
        ok = False
        for k in range(q):
            if owner[k, t]:
                d = 0.0
                for i in range(nrm.shape[1]):
                    d += nrm[k, i] * c[i]
                if d > margin:
                    ok = True
                    break
        if not ok:
            return False
    return True


@numba.njit(cache=True)
def _in_closure_of_complement(XI, H, NF, full, p, u0, n, tol, maxq):
    """Exact test p ∈ closure(A^c): see the module docstring. Returns (verdict, exact)."""
    nb = NF.shape[0]
    tb = np.empty(nb, np.int64)
    nt = 0
    for b in range(nb):
        if not full[b]:
            continue
        s = branch_slack(XI, H, NF, b, p, n)
        if s < -tol:
            return False, True
        if s <= tol:
            tb[nt] = b
            nt += 1
    if nt == 0:
        return True, True
    # distinct active normals and which branches own them
    nrm = np.empty((maxq, n))
    owner = np.zeros((maxq, nt), np.bool_)
    q = 0
    exact = True
    for t in range(nt):
        b = tb[t]
        for f in range(NF[b]):
            d = -H[b, f]
            for i in range(n):
                d += XI[b, f, i] * p[i]
            if abs(d) > tol:
                continue
            found = -1
            for k in range(q):
                dot = 0.0
                for i in range(n):
                    dot += nrm[k, i] * XI[b, f, i]
                if dot > 1.0 - 1e-13:
                    found = k
                    break
            if found < 0:
                if q == maxq:
                    exact = False
                    continue
                for i in range(n):
                    nrm[q, i] = XI[b, f, i]
                found = q
                q += 1
            owner[found, t] = True
    c = p - u0
    cn = np.sqrt(np.sum(c * c))
    if cn > 0 and _covered_fail(nrm, owner, q, tb, nt, c, 1e-9 * cn):
        return True, exact
    # every least-norm point of {σ_J ν_J c = 1}, |J| ≤ n
    idx = np.empty(n, np.int64)
    G = np.empty((n, n))
    ones = np.ones(n)
    for k in range(1, min(n, q) + 1):
        for t in range(k):
            idx[t] = t
        while True:
            for sig in range(1 << k):
                for a in range(k):
                    sa = 1.0 if (sig >> a) & 1 else -1.0
                    for bb in range(k):
                        sb = 1.0 if (sig >> bb) & 1 else -1.0
                        d = 0.0
                        for i in range(n):
                            d += nrm[idx[a], i] * nrm[idx[bb], i]
                        G[a, bb] = sa * sb * d
                y, ok = _solve_small(G, ones, k)
                if not ok:
                    break  # dependent normals: the same for every sign pattern
                for i in range(n):
                    c[i] = 0.0
                for a in range(k):
                    sa = 1.0 if (sig >> a) & 1 else -1.0
                    for i in range(n):
                        c[i] += y[a] * sa * nrm[idx[a], i]
                if _covered_fail(nrm, owner, q, tb, nt, c, 0.5):
                    return True, exact
            t = k - 1
            while t >= 0 and idx[t] == q - k + t:
                t -= 1
            if t < 0:
                break
            idx[t] += 1
            for a in range(t + 1, k):
                idx[a] = idx[a - 1] + 1
    return False, exact


@numba.njit(cache=True)
def _search(XI, H, NF, full, u0, n, hb, hf, U, L, rtol, tol, mode, target, maxq, buriers, start, idx):
    """Depth-first enumeration of ≤ n facet hyperplanes (hb, hf) sorted by |e|.

    mode 0: nearest point of closure(A^c) (μ ≥ 0, membership of the closure);
    mode 1: nearest point of branch ``target`` (μ ≤ 0, p in the branch).
    In mode 0 a node whose flat, within the bound of u0, lies inside one of the
    branches ``buriers`` (:func:`~ftsizing.controllability.branch_search.flat_burier`,
    reading the facets ``start``, ``idx`` of :func:`~ftsizing.controllability.branch_search.near_facets`)
    is settled with its sub-tree: no point there is accepted, so the search returns
    what it would without the test.
    Returns (best distance, best point, best set (k entries), μ, k, nodes, exact).
    """
    N = hb.shape[0]
    e = np.empty(N)
    for a in range(N):
        b, f = hb[a], hf[a]
        v = H[b, f]
        for i in range(n):
            v -= XI[b, f, i] * u0[i]
        e[a] = v
    Q = np.zeros((n, n))
    R = np.zeros((n, n))
    P = np.zeros((n + 1, n))
    D2 = np.zeros(n + 1)
    beta = np.zeros(n)
    sel = np.zeros(n, np.int64)
    nxt = np.zeros(n, np.int64)
    for i in range(n):
        P[0, i] = u0[i]
    best = U
    bestp = np.zeros(n)
    bestset = -np.ones(n, np.int64)
    bestmu = np.zeros(n)
    bestk = 0
    nodes = 0
    exact = True
    xi = np.empty(n)
    last = -1
    margin = 2.0 * tol
    eps = OFF_PLANE_RTOL * U + tol
    level = 0
    nxt[0] = 0
    while level >= 0:
        thr = best * (1.0 - rtol)
        a = nxt[level]
        if a >= N or abs(e[a]) >= thr:
            level -= 1
            if level >= 0:
                nxt[level] = sel[level] + 1
            continue
        nxt[level] = a + 1
        b, f = hb[a], hf[a]
        for i in range(n):
            xi[i] = XI[b, f, i]
        # Gram-Schmidt against the chosen normals
        for t in range(level):
            d = 0.0
            for i in range(n):
                d += xi[i] * Q[t, i]
            R[t, level] = d
        v2 = 0.0
        vq = np.empty(n)
        for i in range(n):
            r = xi[i]
            for t in range(level):
                r -= R[t, level] * Q[t, i]
            vq[i] = r
            v2 += r * r
        nv = np.sqrt(v2)
        if nv < 1e-9:
            continue
        res = H[b, f]
        for i in range(n):
            res -= xi[i] * P[level, i]
        bt = res / nv
        d2 = D2[level] + bt * bt
        if d2 >= thr * thr:
            continue
        nodes += 1
        R[level, level] = nv
        for i in range(n):
            Q[level, i] = vq[i] / nv
            P[level + 1, i] = P[level, i] + bt * Q[level, i]
        beta[level] = bt
        D2[level + 1] = d2
        sel[level] = a
        k = level + 1
        dist = np.sqrt(d2)
        if mode == 0 and k < n and buriers.shape[0] > 0:
            g = flat_burier(
                XI, H, start, idx, buriers, last, -1, Q, k, P[k], np.sqrt(thr * thr - d2), eps, n, margin
            )
            if g >= 0:
                last = g
                continue
        # candidate: multipliers R μ = β
        cand = True
        if mode == 0 and dist < L:
            cand = False
        if cand:
            mu = np.zeros(k)
            for t in range(k - 1, -1, -1):
                s = beta[t]
                for q2 in range(t + 1, k):
                    s -= R[t, q2] * mu[q2]
                mu[t] = s / R[t, t]
            lim = 1e-12 * (dist + tol)
            for t in range(k):
                if (mode == 0 and mu[t] < -lim) or (mode == 1 and mu[t] > lim):
                    cand = False
            if cand:
                pt = P[k]
                if mode == 0:
                    ok, ex = _in_closure_of_complement(XI, H, NF, full, pt, u0, n, tol, maxq)
                    if not ex:
                        exact = False
                else:
                    ok = branch_slack(XI, H, NF, target, pt, n) <= tol
                if ok:
                    best = dist
                    for i in range(n):
                        bestp[i] = pt[i]
                    for t in range(n):
                        bestset[t] = sel[t] if t < k else -1
                        bestmu[t] = mu[t] if t < k else 0.0
                    bestk = k
        if k < n:
            level += 1
            nxt[level] = a + 1
    return best, bestp, bestset, bestmu, bestk, nodes, exact


@numba.njit(cache=True)
def _pool(XI, H, NF, full, u0, n, U, tol, only):
    """Facet hyperplanes with |e| < U, duplicates (same ξ and h) removed, sorted by |e|.

    e = h − ξ·u0 is the signed distance from u0 to the hyperplane; duplicates have
    equal e, so after sorting by e only neighbours within ``tol`` are compared.
    """
    nb = NF.shape[0]
    tot = 0
    for b in range(nb):
        tot += NF[b]
    hb = np.empty(tot, np.int64)
    hf = np.empty(tot, np.int64)
    es = np.empty(tot)
    N = 0
    for b in range(nb):
        if not full[b] or (only >= 0 and b != only):
            continue
        for f in range(NF[b]):
            e = H[b, f]
            for i in range(n):
                e -= XI[b, f, i] * u0[i]
            if abs(e) >= U:
                continue
            hb[N] = b
            hf[N] = f
            es[N] = e
            N += 1
    order = np.argsort(es[:N])
    keep = np.empty(N, np.int64)
    K = 0
    for a in range(N):
        c = order[a]
        b, f = hb[c], hf[c]
        dup = False
        q = K - 1
        while q >= 0 and es[c] - es[keep[q]] <= 2.0 * tol:
            bb, ff = hb[keep[q]], hf[keep[q]]
            if abs(H[bb, ff] - H[b, f]) <= tol:
                dot = 0.0
                for i in range(n):
                    dot += XI[bb, ff, i] * XI[b, f, i]
                if dot > 1.0 - 1e-14:
                    dup = True
                    break
            q -= 1
        if not dup:
            keep[K] = c
            K += 1
    ea = np.empty(K)
    for a in range(K):
        ea[a] = abs(es[keep[a]])
    o2 = np.argsort(ea)
    hb2 = np.empty(K, np.int64)
    hf2 = np.empty(K, np.int64)
    for a in range(K):
        hb2[a] = hb[keep[o2[a]]]
        hf2[a] = hf[keep[o2[a]]]
    return hb2, hf2


@numba.njit(cache=True)
def exact_index_kernel(Bl, Bnl, lower, upper, u0, rtol, maxq, prune=True):
    """The exact index's compiled search (method and proof: :mod:`~ftsizing.controllability.exact_index`).

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness (eq 40).
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.
    rtol : float
        Relative gap allowed between the bounds (0: exact enumeration).
    maxq : int
        Capacity of the local membership test (distinct active normals at a point).
    prune : bool
        Settle branches by the bounds of :mod:`~ftsizing.controllability.branch_search`
        (the same answer); False searches every branch's facets (the reference).

    Returns
    -------
    tuple
        (status, value, lower bound, upper bound, binding point, facet set, multipliers,
        facets in the set, nodes, exact, branch, best branch ACAI, branches, searched):
        ``status`` is :data:`INSIDE`, :data:`OUTSIDE` or :data:`EMPTY`, ``branches``
        the tuple of :func:`branch_zonotopes`, ``searched`` the number of branches
        whose facets entered the search.
    """
    built = branch_zonotopes(Bl, Bnl, lower, upper)
    CM, XI, H, NF, full, scale = built[2], built[6], built[7], built[9], built[10], built[11]
    n = Bl.shape[0]
    nb = NF.shape[0]
    tol = FACET_TOL * scale
    # membership of u0 and lower bound: the best branch ACAI
    L = -np.inf
    Lb = -1
    anyfull = False
    for b in range(nb):
        if full[b]:
            anyfull = True
            s = branch_slack(XI, H, NF, b, u0, n)
            if -s > L:
                L = -s
                Lb = b
    out_p = np.zeros(n)
    out_set = -np.ones((n, 2), np.int64)
    out_mu = np.zeros(n)
    if not anyfull:
        return EMPTY, 0.0, 0.0, 0.0, out_p, out_set, out_mu, 0, 0, True, -1, L, built, 0
    if L < -tol:  # outside every full-dimensional branch
        best = np.inf
        bestb = -1
        bk = 0
        nodes = 0
        searched = 0
        none = np.empty(0, np.int64)
        if prune:  # nearest lower bound first; the rest once their bound passes the best
            order, slack = branches_by_slack(XI, H, NF, full, u0, n)
        else:
            order, slack = np.arange(nb), np.zeros(nb)
        for b in order:
            if not full[b]:
                continue
            if slack[b] > best + tol:  # dist(u0, Z_b) >= slack > best: neither nearer nor tied
                break
            searched += 1
            U = 0.0
            for i in range(n):
                U += (CM[b, i] - u0[i]) ** 2
            U = np.sqrt(U) * (1 + 1e-12) + tol
            if prune:  # a nearer point of the branch; margins keep the nearest point's facets in the pool
                U = min(U, branch_distance_bound(built[1], CM, built[3], b, u0, n) * (1 + 1e-6) + 4 * tol)
            # a branch before the best one (in branch order) wins an exact tie, as in the enumeration
            U = min(U, best * (1 + 1e-12) + tol if b < bestb else best)
            hb, hf = _pool(XI, H, NF, full, u0, n, U, tol, b)
            d, p, st, mu, k, nd, _ = _search(
                XI, H, NF, full, u0, n, hb, hf, U, 0.0, 0.0, tol, 1, b, maxq, none, none, none
            )
            nodes += nd
            if k > 0 and (d < best or (d == best and b < bestb)):
                best = d
                bestb = b
                bk = k
                out_p[:] = p
                for t in range(n):
                    out_set[t, 0] = hb[st[t]] if t < k else -1
                    out_set[t, 1] = hf[st[t]] if t < k else -1
                    out_mu[t] = mu[t]
        return (
            OUTSIDE,
            -best,
            -best,
            -best,
            out_p,
            out_set,
            out_mu,
            bk,
            nodes,
            True,
            bestb,
            L,
            built,
            searched,
        )
    Lraw = L
    L = max(L, 0.0)
    # first upper bound: rays along the ±axes and the nearest facet normals
    U = np.inf
    d = np.zeros(n)
    dray = np.zeros(n)
    for i in range(n):
        for sg in (-1.0, 1.0):
            d[:] = 0.0
            d[i] = sg
            t = _ray_exit(XI, H, NF, full, u0, d, n, tol)
            if t < U:
                U = t
                dray[:] = d
    # the nearest facet hyperplane of each full branch (u0 on its inner side)
    for b in range(nb):
        if not full[b]:
            continue
        emin = np.inf
        f = -1
        for g in range(NF[b]):
            e = H[b, g]
            for i in range(n):
                e -= XI[b, g, i] * u0[i]
            if 0 <= e < emin:
                emin = e
                f = g
        if f < 0:
            continue
        for i in range(n):
            d[i] = XI[b, f, i]
        t = _ray_exit(XI, H, NF, full, u0, d, n, tol)
        if t < U:
            U = t
            dray[:] = d
    Uray = U
    U = U * (1 + 1e-12) + tol  # the ray's exit point is in closure(A^c); keep it findable
    hb, hf = _pool(XI, H, NF, full, u0, n, U, tol, -1)
    if prune:
        start, idx = near_facets(XI, H, NF, full, u0, n, U * (1 + OFF_PLANE_RTOL) + 4 * tol)
        hb, hf, searched = unburied_hyperplanes(XI, H, NF, full, u0, n, hb, hf, U, tol, start, idx)
        buriers, _ = branches_by_slack(XI, H, NF, full, u0, n)
    else:
        searched = 0
        for b in range(nb):
            if full[b]:
                searched += 1
        buriers = start = idx = np.empty(0, np.int64)
    best, p, st, mu, k, nodes, exact = _search(
        XI, H, NF, full, u0, n, hb, hf, U, L, rtol, tol, 0, -1, maxq, buriers, start, idx
    )
    thr = best * (1.0 - rtol)  # every candidate nearer than this was examined
    if k == 0:  # nothing nearer than the ray's exit (within rtol): that point binds
        best = Uray
        for i in range(n):
            out_p[i] = u0[i] + Uray * dray[i]
    else:
        out_p[:] = p
        for t in range(n):
            out_set[t, 0] = hb[st[t]] if t < k else -1
            out_set[t, 1] = hf[st[t]] if t < k else -1
            out_mu[t] = mu[t]
    lower_b = min(max(L, thr), best)
    return INSIDE, best, lower_b, best, out_p, out_set, out_mu, k, nodes, exact, Lb, Lraw, built, searched
