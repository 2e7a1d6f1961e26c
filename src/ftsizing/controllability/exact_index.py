r"""Exact control authority index of the effort model ``u = Bl δ + Bnl |δ|`` (sizing paper, eq 33).

The attainable set
------------------
With eq 33's efforts, column j contributes the set
:math:`P_j = \{B_{l,j}\,\delta + B_{nl,j}\,|\delta| : \delta\in[\ell_j, \upsilon_j]\}`.
When :math:`B_{nl,j} \ne 0` and :math:`\ell_j < 0 < \upsilon_j` ("V column") it is a V,
two segments from 0,

.. math::

    P_j = \{\delta\,(B_{l,j} - B_{nl,j}) : \delta\in[\ell_j, 0]\}
          \;\cup\; \{\delta\,(B_{l,j} + B_{nl,j}) : \delta\in[0, \upsilon_j]\},

otherwise a single segment (``δ (Bl ± Bnl)`` with the sign of the range). The
attainable set :math:`A = \sum_j P_j` is therefore the union of the
:math:`2^s` branch zonotopes :math:`Z_\beta` (one arm of every V column), and

.. math::

    \rho(u_0) = \begin{cases} \operatorname{dist}(u_0, \overline{A^c}) & u_0 \in A \\
                             -\operatorname{dist}(u_0, A) = -\min_\beta \operatorname{dist}(u_0, Z_\beta)
                             & u_0 \notin A \end{cases}

is the signed radius of the largest ball about :math:`u_0` inside A (Du et al.
2015, eq 23 of the sizing paper, with the true set in place of its
linearisation); 0 when A has empty interior.

Algorithm and proof sketch (u0 inside)
--------------------------------------
Each :math:`Z_\beta` is written in H-representation, :math:`Z_\beta = \{x:
\xi_k^\top x \le h_k\}`, from the (n-1)-subsets of its generators after merging
parallel generators (two parallel ailerons become one generator with the
summed extent, which removes the degenerate subsets of eq 25). Because
:math:`A^c=\bigcap_\beta\bigcup_k\{\xi_k^\top x > h_k\}`, the closure of the
complement is the union, over choices κ of one facet per branch whose open
halfspaces meet, of the polyhedra :math:`P_\kappa = \bigcap_\beta \{\xi_{\kappa_\beta}^\top
x\ge h_{\kappa_\beta}\}`. The nearest point :math:`p^*` of :math:`\overline{A^c}` is the
nearest point of some :math:`P_\kappa`, so by the KKT conditions and Carathéodory

.. math::

    p^* = u_0 + \sum_{i\in I}\mu_i\,\xi_i,\qquad \mu_i > 0,\quad \xi_i^\top p^* = h_i,
    \quad |I|\le n,\ \{\xi_i\}_{i\in I}\ \text{independent},

i.e. :math:`p^*` is the projection of :math:`u_0` onto the intersection of at most n facet
hyperplanes (one may take facets of branches whose closed facet holds
:math:`p^*`: a branch missing :math:`p^*` can be given a strictly separating facet
instead). Conversely every candidate point that lies in :math:`\overline{A^c}` bounds
:math:`\rho` from above. Hence

.. math::

    \rho = \min\{\,|p_I - u_0| : I \text{ as above},\ p_I\in\overline{A^c}\,\},

an exact finite characterisation. The search is a depth-first enumeration of
the hyperplane sets I in order of distance, pruned by

* the flat distance :math:`|p_I-u_0|`, which only grows as hyperplanes are
  added, against the best upper bound U (rays cast from u0 give the first U);
* the lower bound :math:`L=\max_\beta \mathrm{ACAI}(Z_\beta)`: a candidate nearer than L lies in
  the interior of the branch that holds the ball B(u0, L);
* :math:`\mu \ge 0`.

Membership :math:`p\in\overline{A^c}` is decided locally and exactly: near p, A is p
plus the union of the tangent cones :math:`T_\gamma` of the branches whose boundary holds p
(a branch with p in its interior rejects p at once), so p is in the closure
of the complement iff some direction c leaves every :math:`T_\gamma`, i.e. for every such
γ some active facet has :math:`\xi^\top c > 0`. If such c exists, an open cell of the
arrangement of the active normals works, and the least-norm point of
:math:`\{c : \sigma_k\xi_k^\top c \ge 1\}` is the least-norm solution of at most n of these
equalities: the test enumerates those (after trying c = p − u0).

With ``rtol > 0`` nodes farther than :math:`U(1-\text{rtol})` are pruned, so the result is
certified to :math:`[\max(L, U(1-\text{rtol})), U]`; ``rtol = 0`` gives the exact value
(up to the facet tolerance ``1e-10`` of the generator scale).

u0 outside A: the distance to each branch zonotope is found by the same
enumeration over that branch's facets (the nearest point of a polytope is the
projection onto at most n of its facet hyperplanes with non-positive
multipliers and lies in the polytope); branches of empty interior use a
bounded least-squares solve.

Continuity
----------
The index is 1-Lipschitz in u0 (a signed distance to the boundary of a closed
set). For the model data, column j's set is the image of δ ↦ B_{l,j} δ + B_{nl,j}|δ|,
and two models are uniformly within

.. math::

    \eta = \sum_j \max(|\ell_j|,|\upsilon_j|)\,(\|\Delta B_{l,j}\|+\|\Delta B_{nl,j}\|)
          + \sum_j (\|B_{l,j}\|+\|B_{nl,j}\|)\max(|\Delta\ell_j|,|\Delta\upsilon_j|)

of each other (same δ, or the nearest clipped δ), hence within Hausdorff
distance η (:func:`lipschitz_bound`). That bounds the change of −dist(u0, A)
(u0 outside) and, for a convex attainable set, of the radius, by η. For a
union of branches it also needs the complement to have no sharp cracks (two
binding facets of different branches with nearly opposite normals would
amplify η); the branch zonotopes of eq 33 share their common faces, and the
property tests of tests/test_exact_index.py check |Δρ| ≤ η on random models,
on the hexacopter and on the hybrid's perturbation table, where XACAI jumps.

References: sizing paper (Pollet et al. 2023) eq 23-43; Du, Zhang, Quan and
Cai, "Controllability analysis for multirotor helicopter rotor degradation and
failure", JGCD 38(5), 2015 (ACAI).
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass, field

import numba
import numpy as np

from ftsizing.io.errors import InputError

__all__ = ["ActiveFacet", "ExactIndex", "ExactIndexGradient", "branch_sets", "exact_index",
           "exact_index_gradient",
           "hull_distance", "lipschitz_bound"]

#: relative (to the generator scale) tolerance of facet activity and membership
FACET_TOL = 1e-10
#: generators whose directions differ by less than this (sine) are merged
PARALLEL_TOL = 1e-10
#: relative tolerance under which an (n-1)-subset is rank deficient
RANK_TOL = 1e-9

_INSIDE, _OUTSIDE, _EMPTY = 0, 1, 2


# ---------------------------------------------------------------- compiled core
@numba.njit(cache=True)
def _gcross(G, sub, n, out):
    """Generalised cross product of the columns G[sub[0..n-2]] (rows of G), into ``out``."""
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
    for r in range(n):
        rr = 0
        for i in range(n):
            if i == r:
                continue
            for c in range(k):
                M[rr, c] = G[sub[c], i]
            rr += 1
        # determinant by Gaussian elimination with partial pivoting
        det = 1.0
        for c in range(k):
            piv = c
            best = abs(M[c, c])
            for i in range(c + 1, k):
                if abs(M[i, c]) > best:
                    best = abs(M[i, c])
                    piv = i
            if best == 0.0:
                det = 0.0
                break
            if piv != c:
                for q in range(k):
                    t = M[c, q]
                    M[c, q] = M[piv, q]
                    M[piv, q] = t
                det = -det
            det *= M[c, c]
            for i in range(c + 1, k):
                f = M[i, c] / M[c, c]
                for q in range(c + 1, k):
                    M[i, q] -= f * M[c, q]
        out[r] = det * (1.0 if (r + n - 1) % 2 == 0 else -1.0)


@numba.njit(cache=True)
def _build(Bl, Bnl, lower, upper):
    """Branch zonotopes: merged generators, centres and H-representations.

    Returns (vcols, GM, CM, KM, gmap, gsign, XI, H, FS, NF, full, scale, half, mid, arm).
    ``arm[b, j]`` is the vector a with column j's point a·δ on branch b, ``mid``/``half``
    the centre and half-width of δ's interval on that branch.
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
            _gcross(GM[b], sub, n, xi)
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
def _slack(XI, H, NF, b, p, n):
    """max_f ξ_f·p − h_f of branch b (≤ 0 inside)."""
    s = -np.inf
    for f in range(NF[b]):
        d = -H[b, f]
        for i in range(n):
            d += XI[b, f, i] * p[i]
        if d > s:
            s = d
    return s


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
    for c in range(k):
        piv = c
        best = abs(M[c, c])
        for i in range(c + 1, k):
            if abs(M[i, c]) > best:
                best = abs(M[i, c])
                piv = i
        if best < 1e-13:
            return x, False
        if piv != c:
            for q in range(k):
                t = M[c, q]
                M[c, q] = M[piv, q]
                M[piv, q] = t
            t = x[c]
            x[c] = x[piv]
            x[piv] = t
        for i in range(c + 1, k):
            f = M[i, c] / M[c, c]
            for q in range(c, k):
                M[i, q] -= f * M[c, q]
            x[i] -= f * x[c]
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
        s = _slack(XI, H, NF, b, p, n)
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
def _search(XI, H, NF, full, u0, n, hb, hf, U, L, rtol, tol, mode, target, maxq):
    """Depth-first enumeration of ≤ n facet hyperplanes (hb, hf) sorted by |e|.

    mode 0: nearest point of closure(A^c) (μ ≥ 0, membership of the closure);
    mode 1: nearest point of branch ``target`` (μ ≤ 0, p in the branch).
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
                    ok = _slack(XI, H, NF, target, pt, n) <= tol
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
def _exact_kernel(Bl, Bnl, lower, upper, u0, rtol, maxq):
    built = _build(Bl, Bnl, lower, upper)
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
            s = _slack(XI, H, NF, b, u0, n)
            if -s > L:
                L = -s
                Lb = b
    out_p = np.zeros(n)
    out_set = -np.ones((n, 2), np.int64)
    out_mu = np.zeros(n)
    if not anyfull:
        return _EMPTY, 0.0, 0.0, 0.0, out_p, out_set, out_mu, 0, 0, True, -1, L, built
    if L < -tol:  # outside every full-dimensional branch
        best = np.inf
        bestb = -1
        bk = 0
        nodes = 0
        for b in range(nb):
            if not full[b]:
                continue
            U = 0.0
            for i in range(n):
                U += (CM[b, i] - u0[i]) ** 2
            U = np.sqrt(U) * (1 + 1e-12) + tol
            U = min(U, best)
            hb, hf = _pool(XI, H, NF, full, u0, n, U, tol, b)
            d, p, st, mu, k, nd, _ = _search(XI, H, NF, full, u0, n, hb, hf, U, 0.0, 0.0, tol, 1, b,
                                              maxq)
            nodes += nd
            if k > 0 and d < best:
                best = d
                bestb = b
                bk = k
                out_p[:] = p
                for t in range(n):
                    out_set[t, 0] = hb[st[t]] if t < k else -1
                    out_set[t, 1] = hf[st[t]] if t < k else -1
                    out_mu[t] = mu[t]
        return _OUTSIDE, -best, -best, -best, out_p, out_set, out_mu, bk, nodes, True, bestb, L, built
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
    best, p, st, mu, k, nodes, exact = _search(XI, H, NF, full, u0, n, hb, hf, U, L, rtol, tol, 0, -1,
                                               maxq)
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
    return _INSIDE, best, lower_b, best, out_p, out_set, out_mu, k, nodes, exact, Lb, Lraw, built


# ------------------------------------------------------------------- public API
@dataclass(frozen=True)
class ActiveFacet:
    """One facet hyperplane through the binding point.

    Attributes
    ----------
    branch : tuple of int
        The branch zonotope it bounds: +1 / -1 (arm δ ≥ 0 / δ ≤ 0) per V column.
    normal, offset : ndarray, float
        The hyperplane ``normal · x = offset`` (outward unit normal of that branch).
    columns : tuple of int
        Effector columns spanning it (parallel columns merged into one generator
        are all listed).
    mu : float
        KKT multiplier: ``point - u0 = Σ mu_i normal_i``.
    efforts : ndarray (m,)
        δ* on that branch with ``Bl δ* + Bnl |δ*| = point`` (the facet's preimage,
        what the gradient formulas use).
    """

    branch: tuple[int, ...]
    normal: np.ndarray
    offset: float
    columns: tuple[int, ...]
    mu: float
    efforts: np.ndarray


@dataclass(frozen=True)
class ExactIndex:
    """Result of :func:`exact_index`.

    Attributes
    ----------
    value : float
        Signed radius of the largest ball about u0 inside A (minus the distance to
        A when u0 is outside; 0 when A has empty interior).
    lower_bound, upper_bound : float
        Certified bracket, ``upper - lower ≤ rtol · |value|`` (equal when exact).
    inside : bool
        Whether u0 lies in A.
    point : ndarray (n,)
        The binding point: nearest point of the complement's closure (inside) or of A.
    direction : ndarray (n,)
        Unit vector from u0 towards ``point`` (zeros when value is 0).
    branch : tuple of int or None
        Branch of the first active facet (+1/-1 per V column).
    v_columns : tuple of int
        The V columns (even term and a range that straddles 0).
    facets : tuple of ActiveFacet
        The ≤ n hyperplanes whose intersection's projection is ``point``.
    branch_acai : float
        Largest index of a single branch zonotope (the lower-bound sanity check).
    n_branches : int
        2 ** len(v_columns).
    nodes : int
        Hyperplane sets visited by the search.
    exact : bool
        False only if a local membership test met more active normals than it stores.
    """

    value: float
    lower_bound: float
    upper_bound: float
    inside: bool
    point: np.ndarray
    direction: np.ndarray
    branch: tuple[int, ...] | None
    v_columns: tuple[int, ...]
    facets: tuple[ActiveFacet, ...] = field(repr=False)
    branch_acai: float = float("nan")
    n_branches: int = 1
    nodes: int = 0
    exact: bool = True

    def __float__(self) -> float:
        return self.value

    @property
    def grad_u0(self) -> np.ndarray:
        """∂value/∂u0 = −direction for u0 inside, +direction outside (1-Lipschitz)."""
        return -self.direction if self.inside else self.direction


def _check(Bl, Bnl, lower, upper, u0):
    Bl = np.ascontiguousarray(np.asarray(Bl, dtype=float))
    if Bl.ndim != 2:
        raise InputError(f"expected a 2-D matrix, got shape {Bl.shape}", field="Bl")
    n, m = Bl.shape
    Bnl = np.zeros_like(Bl) if Bnl is None else np.ascontiguousarray(np.asarray(Bnl, dtype=float))
    if Bnl.shape != Bl.shape:
        raise InputError(f"expected shape {Bl.shape} like Bl, got {Bnl.shape}", field="Bnl")
    lower = np.ascontiguousarray(np.asarray(lower, dtype=float).reshape(-1))
    upper = np.ascontiguousarray(np.asarray(upper, dtype=float).reshape(-1))
    u0 = np.ascontiguousarray(np.asarray(u0, dtype=float).reshape(-1))
    for name, v, size in (("lower", lower, m), ("upper", upper, m), ("u0", u0, n)):
        if v.shape != (size,):
            raise InputError(f"expected {size} values, got {v.shape[0]}", field=name)
    for name, v in (("Bl", Bl), ("Bnl", Bnl), ("lower", lower), ("upper", upper), ("u0", u0)):
        if not np.all(np.isfinite(v)):
            raise InputError("non-finite value", field=name)
    if np.any(lower > upper):
        i = int(np.flatnonzero(lower > upper)[0])
        raise InputError(f"reversed limits for column {i}: lower {lower[i]:g} > upper {upper[i]:g}",
                         field="lower/upper")
    if n < 2 or m < 1:
        raise InputError(f"need n >= 2 axes and m >= 1 effectors, got n={n}, m={m}", field="B")
    if 2 ** int(np.sum((np.abs(Bnl).sum(axis=0) > 0) & (lower < 0) & (upper > 0))) > 4096:
        raise InputError("more than 12 V columns (4096 branch zonotopes)", field="Bnl")
    return Bl, Bnl, lower, upper, u0


_Built = namedtuple("_Built", "vcols GM CM KM gmap gsign XI H FS NF full scale half mid arm")


def _pattern(b: int, s: int) -> tuple[int, ...]:
    return tuple(1 if (b >> v) & 1 else -1 for v in range(s))


def _flat_distance(arm, mid, half, u0) -> float:
    """Distance from u0 to the zonotope {Σ_j arm_j δ_j : |δ_j − mid_j| ≤ half_j} (BVLS)."""
    from scipy.optimize import lsq_linear

    A = arm.T
    res = lsq_linear(A, u0, bounds=(mid - half, mid + half + 1e-300), method="bvls")
    return float(np.linalg.norm(A @ res.x - u0))


def exact_index(Bl, Bnl, lower, upper, u0, *, rtol: float = 1e-6, max_normals: int = 64) -> ExactIndex:
    """Exact (or certified to ``rtol``) authority index of ``u = Bl δ + Bnl |δ|``.

    Parameters
    ----------
    Bl, Bnl : array_like (n, m)
        Linear and even-term effectiveness (eq 33, 40); ``Bnl`` may be None.
    lower, upper : array_like (m,)
        Input limits, ``lower ≤ upper``.
    u0 : array_like (n,)
        The effort to hold.
    rtol : float
        Relative gap allowed between the bounds (0: exact enumeration).
    max_normals : int
        Capacity of the local membership test (distinct active normals at a point).

    Returns
    -------
    ExactIndex

    Notes
    -----
    See the module docstring for the algorithm and its proof. The first call in
    a fresh environment compiles the kernel (numba, cached on disk).
    """
    Bl, Bnl, lower, upper, u0 = _check(Bl, Bnl, lower, upper, u0)
    if not rtol >= 0:
        raise InputError(f"expected rtol >= 0, got {rtol}", field="rtol")
    n = Bl.shape[0]
    status, value, lo, hi, p, st, mu, k, nodes, exact, bref, acai_max, built = _exact_kernel(
        Bl, Bnl, lower, upper, u0, float(rtol), int(max_normals))
    built = _Built(*built)
    vcols, full, scale = built.vcols, built.full, built.scale
    half, mid, arm = built.half, built.mid, built.arm
    s = len(vcols)
    if status == _EMPTY:
        return ExactIndex(0.0, 0.0, 0.0, False, u0.copy(), np.zeros(n), None, tuple(vcols.tolist()), (),
                          0.0, 1 << s, 0, True)
    if status == _OUTSIDE:
        dist = -value
        for b in np.flatnonzero(~full):  # branches of empty interior
            db = _flat_distance(arm[b], mid[b], half[b], u0)
            if db < dist:
                dist, k = db, 0
                p = None
        if dist <= FACET_TOL * scale:
            dist, k = 0.0, 0
        value = lo = hi = -dist
        if p is None:
            p = u0.copy()
    facets = tuple(_facet(built, int(st[t, 0]), int(st[t, 1]), float(mu[t]), p, s) for t in range(k))
    r = abs(value)
    direction = (p - u0) / r if r > 0 else np.zeros(n)
    return ExactIndex(float(value), float(lo), float(hi), status == _INSIDE, np.array(p), direction,
                      facets[0].branch if facets else (_pattern(int(bref), s) if bref >= 0 else None),
                      tuple(int(j) for j in vcols), facets,
                      float(acai_max), 1 << s, int(nodes), bool(exact))


def _facet(built, b, f, mu, p, s) -> ActiveFacet:
    GM, CM, KM, gmap, gsign, XI, H = built.GM, built.CM, built.KM, built.gmap, built.gsign, built.XI, built.H
    half, mid = built.half, built.mid
    xi = XI[b, f]
    G = GM[b, :KM[b]]
    proj = G @ xi
    inplane = np.abs(proj) <= 1e-12 * np.linalg.norm(G, axis=1) + 1e-300
    t = np.sign(proj)
    rest = p - CM[b] - t[~inplane] @ G[~inplane]
    if inplane.any():
        sol = np.linalg.lstsq(G[inplane].T, rest, rcond=None)[0]
        t[inplane] = np.clip(sol, -1.0, 1.0)
    m = gmap.shape[1]
    delta = mid[b].copy()
    for j in range(m):
        if gmap[b, j] >= 0:
            delta[j] += t[gmap[b, j]] * gsign[b, j] * half[b, j]
    cols = tuple(int(j) for j in range(m) if gmap[b, j] >= 0 and inplane[gmap[b, j]])
    return ActiveFacet(_pattern(b, s), xi.copy(), float(H[b, f]), cols, mu, delta)


def branch_sets(Bl, Bnl, lower, upper) -> list[tuple[tuple[int, ...], np.ndarray, np.ndarray, np.ndarray]]:
    """The branch zonotopes of A as ``(pattern, arms (n, m), lo (m,), hi (m,))``.

    Branch ``pattern`` is {Σ_j arms[:, j] δ_j : lo_j ≤ δ_j ≤ hi_j}; its union over
    the patterns is the attainable set of ``Bl δ + Bnl |δ|``.
    """
    Bl, Bnl, lower, upper, _ = _check(Bl, Bnl, lower, upper, np.zeros(np.shape(Bl)[0]))
    b = _Built(*_build(Bl, Bnl, lower, upper))
    s = len(b.vcols)
    return [(_pattern(k, s), b.arm[k].T.copy(), b.mid[k] - b.half[k], b.mid[k] + b.half[k])
            for k in range(1 << s)]


def hull_distance(Bl, Bnl, lower, upper, u0) -> float:
    """Signed distance from u0 to the boundary of conv(A), the sum of the triangles / segments.

    An upper bound on :func:`exact_index` (A ⊂ conv A). The facet normals of a
    Minkowski sum of polytopes are orthogonal to n-1 independent edges of the
    summands, so every (n-1)-subset of the edge directions (both arms of each
    V and the edge between their ends) is tried; the support function is the
    sum of the summands' (max over their vertices).
    """
    Bl, Bnl, lower, upper, u0 = _check(Bl, Bnl, lower, upper, u0)
    n, m = Bl.shape
    verts, edges = [], []
    for j in range(m):
        pts = [Bl[:, j] * d + Bnl[:, j] * abs(d) for d in (lower[j], upper[j])]
        if lower[j] < 0 < upper[j]:
            pts.append(np.zeros(n))
        P = np.array(pts)
        verts.append(P)
        for a in range(len(P)):
            for c in range(a + 1, len(P)):
                e = P[c] - P[a]
                if np.linalg.norm(e) > 0:
                    edges.append(e)
    E = np.array(edges)
    from itertools import combinations

    best = np.inf
    for S in combinations(range(len(E)), n - 1):
        M = E[list(S)]
        _, sv, vt = np.linalg.svd(M, full_matrices=True)
        if sv[-1] <= 1e-12 * sv[0] and len(sv) == n - 1:
            continue
        xi = vt[-1]
        for x in (xi, -xi):
            h = sum(float(np.max(P @ x)) for P in verts)
            best = min(best, h - float(x @ u0))
    return float(best)


def lipschitz_bound(Bl, Bnl, lower, upper, u0, Bl2, Bnl2, lower2, upper2, u02) -> float:
    """η of the module docstring: the uniform distance between two effort models' maps, plus |Δu0|.

    The bound |Δρ| ≤ η is proved for u0 outside A and for convex A, and tested
    for the union (see the module docstring, "Continuity").
    """
    a = [np.asarray(x, float) for x in (Bl, Bnl, lower, upper, u0)]
    b = [np.asarray(x, float) for x in (Bl2, Bnl2, lower2, upper2, u02)]
    ext = np.maximum(np.maximum(np.abs(a[2]), np.abs(a[3])), np.maximum(np.abs(b[2]), np.abs(b[3])))
    dB = np.linalg.norm(a[0] - b[0], axis=0) + np.linalg.norm(a[1] - b[1], axis=0)
    norms = np.maximum(np.linalg.norm(a[0], axis=0) + np.linalg.norm(a[1], axis=0),
                       np.linalg.norm(b[0], axis=0) + np.linalg.norm(b[1], axis=0))
    dl = np.maximum(np.abs(a[2] - b[2]), np.abs(a[3] - b[3]))
    return float(np.sum(ext * dB) + np.sum(norms * dl) + np.linalg.norm(a[4] - b[4]))


@dataclass(frozen=True)
class ExactIndexGradient:
    """Derivatives of :func:`exact_index`'s value (where it is differentiable).

    Attributes
    ----------
    value : float
    Bl, Bnl : ndarray (n, m)
    lower, upper : ndarray (m,)
    u0 : ndarray (n,)
    """

    value: float
    Bl: np.ndarray
    Bnl: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    u0: np.ndarray


def exact_index_gradient(Bl, Bnl, lower, upper, u0, *, index: ExactIndex | None = None) -> ExactIndexGradient:
    r"""Analytic gradient of the exact index from its active facets.

    With the binding point :math:`p = u_0 + \sum_i \mu_i \xi_i` the projection of u0
    onto the active facet hyperplanes :math:`\xi_i^\top x = h_i`, the value function
    of :math:`\min \tfrac12|x-u_0|^2` s.t. those equalities has (envelope theorem)
    :math:`d(\tfrac12\rho^2) = \sum_i \mu_i (dh_i - d\xi_i^\top p)`. Writing p on
    facet i as the image of the branch's efforts δ*_i and using
    :math:`\xi_i^\top g = 0` for the facet's own generators, this is
    :math:`\sum_i \mu_i\,\xi_i^\top (dB_l\,\delta^*_i + dB_{nl}|\delta^*_i| + a_i\,d\delta^*_i)`,
    the last term through the limits (δ* at a bound moves with it). Hence, with
    ρ the signed value (the same formula holds outside, where μ ≤ 0),

    .. math::

        \partial\rho/\partial B_{l} = \tfrac1\rho\sum_i \mu_i\,\xi_i\,\delta^{*\top}_i,\quad
        \partial\rho/\partial B_{nl} = \tfrac1\rho\sum_i \mu_i\,\xi_i\,|\delta^*_i|^\top,\quad
        \partial\rho/\partial u_0 = -(p-u_0)/\rho.

    Where two candidate sets tie (symmetry, exactly parallel effectors) the
    index is not differentiable and this is the derivative along the binding set
    found. NaN when the value is 0.
    """
    Bl, Bnl, lower, upper, u0 = _check(Bl, Bnl, lower, upper, u0)
    r = exact_index(Bl, Bnl, lower, upper, u0, rtol=0.0) if index is None else index
    n, m = Bl.shape
    if r.value == 0.0 or not r.facets:
        nan = np.full((n, m), np.nan)
        return ExactIndexGradient(r.value, nan, nan.copy(), np.full(m, np.nan), np.full(m, np.nan),
                                  np.full(n, np.nan))
    b = _Built(*_build(Bl, Bnl, lower, upper))
    s = len(b.vcols)
    gBl = np.zeros((n, m))
    gBnl = np.zeros((n, m))
    glo = np.zeros(m)
    ghi = np.zeros(m)
    for fa in r.facets:
        k = sum((1 << v) for v in range(s) if fa.branch[v] > 0)
        d = fa.efforts
        w = fa.mu * fa.normal
        gBl += np.outer(w, d)
        gBnl += np.outer(w, np.abs(d))
        lo = b.mid[k] - b.half[k]
        hi = b.mid[k] + b.half[k]
        # δ = lo + τ (hi - lo), τ fixed: ∂δ/∂hi = τ, ∂δ/∂lo = 1 - τ; branch ends at 0 do not move
        with np.errstate(invalid="ignore", divide="ignore"):
            tau = np.where(hi > lo, (d - lo) / np.where(hi > lo, hi - lo, 1.0), 0.5)
        proj = b.arm[k] @ w  # (m,) a_j · μ ξ
        isv = np.zeros(m, bool)
        isv[b.vcols] = True
        plus = np.zeros(m, bool)
        for v, j in enumerate(b.vcols):
            plus[j] = fa.branch[v] > 0
        ghi += np.where(~isv | plus, tau * proj, 0.0)
        glo += np.where(~isv | ~plus, (1 - tau) * proj, 0.0)
    rho = r.value
    return ExactIndexGradient(rho, gBl / rho, gBnl / rho, glo / rho, ghi / rho, -(r.point - u0) / rho)
