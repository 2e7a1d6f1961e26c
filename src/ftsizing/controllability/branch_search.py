r"""Bounds that settle branch zonotopes of eq 33's attainable set before the facet search.

The exact index (:mod:`~ftsizing.controllability.exact_index`) works on the union
:math:`A = \bigcup_\beta Z_\beta` of the :math:`2^s` branch zonotopes, one per sign
pattern of the s V columns. Its search enumerates sets of at most n facet
hyperplanes, so its cost grows with the number of hyperplanes it is given, which is
:math:`2^s` times a branch's. The bounds below remove hyperplanes, search nodes and
branches that provably cannot change its answer.

u0 inside A: buried hyperplanes
-------------------------------
The search only accepts points of :math:`\overline{A^c}` nearer to u0 than its upper
bound U. A point p on the hyperplane :math:`\xi^\top x = h` with
:math:`|p - u_0| < U` lies in the disc

.. math::

    D = \{x : \xi^\top x = h,\ |x - q| \le r\},\qquad
    q = u_0 + (h - \xi^\top u_0)\,\xi,\quad r = \sqrt{U^2 - (h - \xi^\top u_0)^2}.

If D (thickened by ε across the plane) lies inside another branch,
:math:`\xi_g^\top q + r\,|\xi_g - (\xi_g^\top\xi)\,\xi| + \varepsilon\,|\xi_g^\top\xi|
< h_g` for every facet g of it (the support function of the thickened disc), every
such p is an interior point of A. The exact membership test rejects it at once, so the
hyperplane is in no point the search accepts: the hyperplane is *buried* and is
left out (:func:`unburied_hyperplanes`). The search then visits, in the same order
and with the same incumbent at every step, exactly the hyperplane sets of the full
search that avoid the buried ones, and returns the same point from the same facets
at any ``rtol``. A branch none of whose hyperplanes survives is settled by the bound.

Inside the search the same test runs on every node: the k hyperplanes chosen meet in
a flat, and its points within the current bound of u0 form a disc of dimension n − k
(:func:`flat_burier`); when one branch holds it, no point below the node is accepted
and the node's sub-tree is settled. The thickness ε (:data:`OFF_PLANE_RTOL` of U)
covers the rounding of the search's candidate points, which are computed from at
most n hyperplanes and lie on them only up to their conditioning.

Where the union's boundary near u0 is made of few branches' facets (the other
branches cover the rest of the ball B(u0, U)), the search sees only those.

u0 outside A: a lower bound per branch
--------------------------------------
:math:`\operatorname{dist}(u_0, A) = \min_\beta \operatorname{dist}(u_0, Z_\beta)`, and
for a polytope with unit outward normals
:math:`\operatorname{dist}(u_0, Z_\beta) \ge \max_g (\xi_g^\top u_0 - h_g)`, the largest
slack. Branches taken in increasing order of that bound
(:func:`branches_by_slack`) are searched until the bound exceeds the nearest
distance found: the others cannot be nearer. Each search starts from the distance to a point of
the branch (:func:`branch_distance_bound`) instead of its centre: a branch's
search returns its nearest point whatever bound above that distance it starts from.

References
----------
.. [1] F. Pollet et al., "Controllability assessment and fault-tolerant sizing of
   UAVs under effector failures", 2023 (the sizing paper), eq 33 (the effort
   model whose set is the union of branch zonotopes) and eq 23 (the index as a
   distance to the boundary).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

__all__ = [
    "branch_distance_bound",
    "branch_slack",
    "branch_slacks",
    "branches_by_slack",
    "flat_burier",
    "near_facets",
    "unburied_hyperplanes",
]

#: Coordinate-descent sweeps of :func:`branch_distance_bound`.
DESCENT_SWEEPS = 30

#: Thickness of the disc across its plane, relative to the bound U: a candidate point
#: of the search is computed by Gram-Schmidt from at most n hyperplanes and lies off
#: them by rounding amplified by their conditioning (the search admits sets whose
#: added normal keeps 1e-9 of its length, a loss of orthogonality of about 1e-7).
OFF_PLANE_RTOL = 1e-4


@numba.njit(cache=True)
def branch_slack(XI, H, NF, b, p, n):
    """Largest facet slack ``max_f ξ_f·p − h_f`` of branch b (≤ 0 inside).

    Minus the distance from p to the nearest facet hyperplane inside the branch
    (its ACAI at p, eq 30), a lower bound on the distance to the branch outside it.
    """
    s = -np.inf
    for f in range(NF[b]):
        d = -H[b, f]
        for i in range(n):
            d += XI[b, f, i] * p[i]
        if d > s:
            s = d
    return s


@numba.njit(cache=True)
def branch_slacks(XI, H, NF, full, u0, n):
    """:func:`branch_slack` of every branch at u0 (+inf for a flat branch).

    Parameters
    ----------
    XI, H, NF, full : ndarray
        Unit outward normals (nb, F, n), offsets (nb, F), facet counts (nb,) and
        full-dimension flags (nb,) of the branch zonotopes.
    u0 : ndarray, shape (n,)
    n : int

    Returns
    -------
    ndarray, shape (nb,)
    """
    nb = NF.shape[0]
    out = np.full(nb, np.inf)
    for b in range(nb):
        if full[b]:
            out[b] = branch_slack(XI, H, NF, b, u0, n)
    return out


@numba.njit(cache=True)
def branches_by_slack(XI, H, NF, full, u0, n):
    """Full branches in increasing order of their slack at u0 (deepest first), and the slacks.

    Returns
    -------
    order : ndarray of int
        Indices of the full-dimensional branches.
    slack : ndarray, shape (nb,)
        :func:`branch_slacks`.
    """
    slack = branch_slacks(XI, H, NF, full, u0, n)
    order = np.argsort(slack, kind="mergesort")  # stable: ties keep the branch order
    k = 0
    for a in range(order.shape[0]):
        if full[order[a]]:
            k += 1
    return order[:k].copy(), slack


@numba.njit(cache=True)
def near_facets(XI, H, NF, full, u0, n, U):
    """Facets of each full branch within ``U`` of u0 (or with u0 beyond them), nearest first.

    A point x within U of u0 has ξ·x ≤ ξ·u0 + U, so a facet with h − ξ·u0 > U
    holds every disc the bounds of this module test: only the others are read.

    Returns
    -------
    start : ndarray of int, shape (nb + 1,)
    idx : ndarray of int
        Branch g's facets are ``idx[start[g]:start[g + 1]]``, in increasing
        ``h - ξ·u0``.
    """
    nb = NF.shape[0]
    tot = 0
    for b in range(nb):
        tot += NF[b]
    idx = np.empty(tot, np.int64)
    start = np.zeros(nb + 1, np.int64)
    e = np.empty(NF.max() if nb > 0 else 0)
    k = 0
    for b in range(nb):
        start[b] = k
        if not full[b]:
            continue
        m = 0
        for f in range(NF[b]):
            v = H[b, f]
            for i in range(n):
                v -= XI[b, f, i] * u0[i]
            e[f] = v
        order = np.argsort(e[: NF[b]], kind="mergesort")
        for a in range(NF[b]):
            f = order[a]
            if e[f] > U:
                break
            idx[k + m] = f
            m += 1
        k += m
    start[nb] = k
    return start, idx[:k].copy()


@numba.njit(cache=True)
def unburied_hyperplanes(XI, H, NF, full, u0, n, hb, hf, U, tol, start, idx):
    """The hyperplanes (hb, hf) of the pool that no other branch buries within U of u0.

    A hyperplane is buried when its disc of points within U of u0 lies, with a
    margin of ``2 tol`` and a thickness of ``OFF_PLANE_RTOL·U + tol``, inside another
    full branch (see the module docstring): no point the search accepts lies on it.
    Branches are tried deepest first (:func:`branches_by_slack`), the last burier first.

    Parameters
    ----------
    XI, H, NF, full : ndarray
        The branch zonotopes' H-representations.
    u0 : ndarray, shape (n,)
    n : int
    hb, hf : ndarray of int
        Branch and facet of each pooled hyperplane, in the search's order.
    U : float
        The search's upper bound on the distance.
    tol : float
        The facet tolerance.
    start, idx : ndarray of int
        :func:`near_facets` within ``U`` plus the thickness and the margin.

    Returns
    -------
    hb, hf : ndarray of int
        The surviving hyperplanes, in their order.
    searched : int
        Branches with at least one surviving hyperplane.
    """
    order, _ = branches_by_slack(XI, H, NF, full, u0, n)
    N = hb.shape[0]
    keep = np.zeros(N, np.bool_)
    owns = np.zeros(NF.shape[0], np.bool_)
    eps = OFF_PLANE_RTOL * U + tol
    margin = 2.0 * tol
    q = np.empty(n)
    Q = np.empty((1, n))
    last = -1
    for a in range(N):
        b, f = hb[a], hf[a]
        e = H[b, f]
        for i in range(n):
            Q[0, i] = XI[b, f, i]
            e -= Q[0, i] * u0[i]
        for i in range(n):
            q[i] = u0[i] + e * Q[0, i]
        r = np.sqrt(max(U * U - e * e, 0.0))
        g = flat_burier(XI, H, start, idx, order, last, b, Q, 1, q, r, eps, n, margin)
        buried = g >= 0
        if buried:
            last = g
        if not buried:
            keep[a] = True
            owns[b] = True
    searched = 0
    for b in range(owns.shape[0]):
        if owns[b]:
            searched += 1
    return hb[keep].copy(), hf[keep].copy(), searched


@numba.njit(cache=True)
def flat_burier(XI, H, start, idx, order, last, skip, Q, k, c, r, eps, n, margin):
    """A branch holding the disc {c + v : v ⊥ Q[:k], |v| ≤ r} thickened by ``eps``, or -1.

    The disc is the part of the flat of k chosen hyperplanes (orthonormal normals
    ``Q[:k]``, ``c`` u0's projection on it) within the search's bound of u0; when a
    branch holds it with a margin, every point of the flat the search could accept
    is interior to A, and the whole sub-tree of the search is settled. The support
    of the disc in direction ξ is ``ξ·c + r |ξ_∥| + eps |ξ_⊥|`` (ξ_⊥ the part of ξ
    in the span of Q[:k]); only the branch's :func:`near_facets` can fail it.
    ``last`` (the previous burier, or -1) is tried first, branch ``skip`` not at all.
    """
    nt = order.shape[0]
    for t in range(-1, nt):
        g = last if t < 0 else order[t]
        if g < 0 or g == skip or (t >= 0 and g == last):
            continue
        held = True
        for a in range(start[g], start[g + 1]):
            f = idx[a]
            dc = 0.0
            nn = 0.0
            for i in range(n):
                dc += XI[g, f, i] * c[i]
                nn += XI[g, f, i] * XI[g, f, i]
            perp = 0.0
            for t2 in range(k):
                d = 0.0
                for i in range(n):
                    d += XI[g, f, i] * Q[t2, i]
                perp += d * d
            par = np.sqrt(max(nn - perp, 0.0))
            if dc + r * par + eps * np.sqrt(perp) >= H[g, f] - margin:
                held = False
                break
        if held:
            return g
    return -1


@numba.njit(cache=True)
def branch_distance_bound(GM, CM, KM, b, u0, n):
    """An upper bound on dist(u0, Z_b): the distance to a point of the branch.

    Coordinate descent on ``min |c + Σ_q t_q g_q − u0|²`` over ``t ∈ [−1, 1]^k``
    (the branch's merged generators g_q and centre c) from the vertex of largest
    support towards u0, for :data:`DESCENT_SWEEPS` sweeps; every iterate is a point
    of Z_b.
    """
    k = KM[b]
    r = np.empty(n)
    for i in range(n):
        r[i] = CM[b, i] - u0[i]
    t = np.zeros(k)
    for q in range(k):
        d = 0.0
        for i in range(n):
            d -= GM[b, q, i] * r[i]
        t[q] = 1.0 if d > 0 else -1.0
        for i in range(n):
            r[i] += t[q] * GM[b, q, i]
    for _ in range(DESCENT_SWEEPS):
        for q in range(k):
            gg = 0.0
            gr = 0.0
            for i in range(n):
                gg += GM[b, q, i] * GM[b, q, i]
                gr += GM[b, q, i] * r[i]
            if gg == 0.0:
                continue
            tn = min(1.0, max(-1.0, t[q] - gr / gg))
            for i in range(n):
                r[i] += (tn - t[q]) * GM[b, q, i]
            t[q] = tn
    d2 = 0.0
    for i in range(n):
        d2 += r[i] * r[i]
    return np.sqrt(d2)
