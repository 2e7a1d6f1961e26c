r"""Whether a box lies in a union of convex polytopes, by subtracting the polytopes one at a time.

The certificate behind the required-set index's lower bound on eq 33's nonlinear set
(:mod:`ftsizing.controllability.indices.required_set`): is the box
:math:`P = u_0 + \lambda R` inside :math:`A = \bigcup_\beta Z_\beta`, each branch
zonotope given by its facets :math:`\xi_f^\top x \le d_f`?

Method
------
A piece Q (a polytope, H-representation and vertices) is *covered* by a branch Z when
every vertex satisfies every facet of Z. Otherwise take the branch that Q violates on
the fewest facets, f_1 ... f_k, and subtract it exactly:

.. math::

    Q \setminus Z = \bigcup_{i=1}^{k} Q \cap \{\xi_{f_i}^\top x \ge d_{f_i}\}
    \cap \bigcap_{j<i} \{\xi_{f_j}^\top x \le d_{f_j}\}

(the facets Q does not violate hold on all of Q). Each new piece lies outside Z, which is
never tried on it again, so the recursion is at most as deep as there are branches. A
piece that no remaining branch can cover holds a point outside A: its Chebyshev centre is
returned as the witness. Unlike splitting R into boxes, the cuts follow the branches'
facets, so two branches that only share a face (the two arms of one even-term column
at δ = 0) cover the box up to that face exactly, and the bound closes.

Tolerances: a facet holds within ``tol``; a piece whose inscribed ball has a radius
below ``drop`` is dropped as covered (the certificate holds to that width). Each
piece costs one LP (its Chebyshev centre, scipy's HiGHS) and one vertex enumeration
(qhull's half-space intersection, in n ≤ 6 dimensions).
"""

from __future__ import annotations

import numpy as np

__all__ = ["COVER_BUDGET", "box_in_union"]

#: Pieces examined before :func:`box_in_union` gives up (about 1 ms each).
COVER_BUDGET = 4000


def _chebyshev(A: np.ndarray, b: np.ndarray) -> tuple[np.ndarray | None, float]:
    """Centre and radius of the largest ball in {x : A x ≤ b} (None, 0 when empty)."""
    from scipy.optimize import linprog  # imported when a union is certified, not with the index

    n = A.shape[1]
    cost = np.zeros(n + 1)
    cost[-1] = -1.0
    rows = np.hstack([A, np.linalg.norm(A, axis=1)[:, None]])
    res = linprog(cost, A_ub=rows, b_ub=b, bounds=[(None, None)] * n + [(0, None)], method="highs")
    if res.status != 0:
        return None, 0.0
    return res.x[:n], float(res.x[-1])


def _box(lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """H-representation and vertices of the box [lower, upper]."""
    n = lower.size
    A = np.vstack([np.eye(n), -np.eye(n)])
    b = np.concatenate([upper, -lower])
    corners = np.array(np.meshgrid(*[[0, 1]] * n, indexing="ij")).reshape(n, -1).T.astype(bool)
    return A, b, np.where(corners, upper, lower)


def _least_violated(V, branches, out, tol):
    """(branch, its violated facets) of the remaining branch the piece's vertices violate least.

    (-1, None) when some branch covers the piece; (None, None) when none can. ``out`` is
    updated with the branches the piece lies wholly outside of.
    """
    best, facets = None, None
    for k, br in enumerate(branches):
        if out[k]:
            continue
        s = V @ br.normals.T - br.offsets  # (vertices, facets)
        worst = s.max(axis=0)
        if np.all(worst <= tol):
            return -1, None
        if np.any(s.min(axis=0) >= -tol):  # beyond one facet everywhere: outside this branch
            out[k] = True
            continue
        bad = np.flatnonzero(worst > tol)
        if facets is None or bad.size < facets.size:
            best, facets = k, bad
    return best, facets


def box_in_union(lower, upper, branches, tol: float, drop: float, budget: int = COVER_BUDGET):
    """Whether the box [lower, upper] lies in the union of ``branches`` (module docstring).

    Parameters
    ----------
    lower, upper : ndarray (n,)
        The box's corners.
    branches : sequence
        Convex polytopes with unit outward ``normals`` (F, n) and ``offsets`` (F,):
        ξ_f·x ≤ d_f (``required_set.branch_halfspaces``). Best ordered by how much of
        the box each holds (the first is tried first on ties).
    tol : float
        Absolute tolerance on each facet's inequality.
    drop : float
        Pieces with an inscribed ball of smaller radius count as covered.
    budget : int
        Pieces examined before giving up.

    Returns
    -------
    True, ndarray or None
        True: covered (certified); an ndarray (n,): a point of the box outside every
        branch (by more than ``tol``); None: undecided within ``budget`` pieces.
    """
    from scipy.spatial import HalfspaceIntersection, QhullError  # only when a union is certified

    A0, b0, V0 = _box(np.asarray(lower, float), np.asarray(upper, float))
    stack = [(A0, b0, V0, np.zeros(len(branches), bool))]
    seen = 0
    while stack:
        A, b, V, out = stack.pop()
        seen += 1
        if seen > budget:
            return None
        out = out.copy()
        k, facets = _least_violated(V, branches, out, tol)
        if k == -1:
            continue
        if k is None:
            centre, _ = _chebyshev(A, b)
            return centre if centre is not None else V.mean(axis=0)
        out[k] = True
        br = branches[k]
        inside_A, inside_b = [], []
        for f in facets:
            Ak = np.vstack([A, -br.normals[f][None], *inside_A])
            bk = np.concatenate([b, [-br.offsets[f] - tol], *inside_b])
            inside_A.append(br.normals[f][None])
            inside_b.append([br.offsets[f]])
            centre, radius = _chebyshev(Ak, bk)
            if centre is None or radius <= drop:
                continue
            try:
                Vk = HalfspaceIntersection(np.hstack([Ak, -bk[:, None]]), centre).intersections
            except QhullError:
                return None
            stack.append((Ak, bk, Vk, out))
    return True
