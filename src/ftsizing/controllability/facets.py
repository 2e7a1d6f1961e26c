"""Facet geometry behind ACAI/XACAI: (n-1)-subsets, their normals, degenerate subsets.

For effectiveness columns b_1..b_m in Rⁿ, each (n-1)-subset S defines the normal
ξ_S of the hyperplane it spans (the generalised cross product of
:mod:`ftsizing.controllability.geometry`, so that det([B_S | x]) = x · ξ_S). Subsets whose
columns span fewer than n-1 dimensions ("degenerate": parallel ailerons, twin
elevators) have a null space N_S of dimension k ≥ 2 instead, and the sizing
paper's index needs, for each of them, the minimum over unit ξ ∈ N_S of

    h(ξ) = Σ_i w_i |a_iᵀξ| − |cᵀξ|,

a positively homogeneous, piecewise-linear function. This module computes that
minimum exactly, batched over all subsets with k = 2 (the common case).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ftsizing.controllability.geometry import column_subsets, generalised_cross
from ftsizing.io.errors import InputError

__all__ = ["SubsetGeometry", "generalised_cross", "subset_geometry", "subsets"]

#: Relative tolerance under which a subset's columns are taken as rank deficient.
RANK_TOL = 1e-9


@lru_cache(maxsize=64)
def subsets(m: int, k: int) -> tuple[np.ndarray, np.ndarray]:
    """All k-subsets of range(m) (lexicographic) and their complement masks.

    Returns ``(S, complement)``: ``S`` (p, k) column indices
    (:func:`~ftsizing.controllability.geometry.column_subsets`) and ``complement``
    (p, m), 1.0 off the subset. Pure index structures: read-only and cached.
    """
    S = column_subsets(m, k)
    comp = np.ones((S.shape[0], m))
    comp[np.arange(S.shape[0])[:, None], S] = 0.0
    comp.setflags(write=False)
    return S, comp


@dataclass(frozen=True)
class SubsetGeometry:
    """Normals of all (n-1)-subsets of the columns of a matrix.

    Attributes
    ----------
    S : ndarray (p, n-1)
        Subsets in lexicographic order.
    regular : ndarray of bool (p,)
        Subset spans n-1 dimensions.
    xi : ndarray (p_reg, n)
        Unit normals of the regular subsets.
    complement : ndarray (p, m)
        1.0 on the columns outside each subset.
    N2 : ndarray (q2, n, 2)
        Orthonormal null-space bases of the degenerate subsets with a 2-D null space.
    deg2 : ndarray of int (q2,)
        Their positions among the degenerate subsets.
    Nk : list of (int, ndarray)
        Position and basis of the other degenerate subsets (null spaces of 3 or
        more dimensions, or of one near the rank tolerance).
    """

    S: np.ndarray
    regular: np.ndarray
    xi: np.ndarray
    complement: np.ndarray
    N2: np.ndarray
    deg2: np.ndarray
    Nk: list

    @property
    def n_degenerate(self) -> int:
        return int((~self.regular).sum())


def subset_geometry(B: np.ndarray) -> SubsetGeometry:
    """Normals of every (n-1)-subset of B's columns, degenerate ones with their null spaces."""
    n, m = B.shape
    S, comp = subsets(m, n - 1)
    cols = np.swapaxes(B.T[S], 1, 2)  # (p, n, n-1)
    xi = generalised_cross(cols)
    norms = np.sqrt((xi * xi).sum(axis=1))
    scale = np.sqrt((cols * cols).sum(axis=1).prod(axis=1))  # Hadamard bound on the norm
    regular = norms > RANK_TOL * np.maximum(scale, np.finfo(float).tiny)
    xi = xi[regular] / norms[regular, None]

    N2 = np.zeros((0, n, 2))
    deg2 = np.zeros(0, dtype=np.intp)
    Nk = []
    if not regular.all():
        _, s, vh = np.linalg.svd(np.swapaxes(cols[~regular], 1, 2), full_matrices=True)
        top = np.maximum(s[:, :1], np.finfo(float).tiny)
        rank = np.sum(s > RANK_TOL * top, axis=1)
        null_dim = n - rank
        deg2 = np.flatnonzero(null_dim == 2)
        N2 = np.swapaxes(vh[deg2, n - 2 :, :], 1, 2)  # (q2, n, 2)
        # a subset the cross product calls degenerate but the SVD finds of rank n-1
        # (near the tolerance) keeps its one null vector: sphere_min with k = 1
        Nk = [(int(j), vh[j, rank[j] :, :].T) for j in np.flatnonzero(null_dim != 2)]
    return SubsetGeometry(S, regular, xi, comp, N2, deg2, Nk)


# ------------------------------------------------------------ exact minimum of h
def circle_min(T: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """min over the unit circle of h(z) = Σ_j w_j |T_jᵀ z|, batched; exact.

    h is linear on each arc between consecutive breakpoints (directions where
    some T_jᵀz = 0), so its minimum is at a breakpoint or at the arc's −g/|g|,
    g the gradient on that arc; every candidate is evaluated, so the result is
    exact whatever the signs of w (the c term enters with w = −1).

    Shortcut, also exact: on an arc (≤ π long) between consecutive breakpoints of
    the terms with w_j > 0, h is the minimum of linear functions aᵀz (the terms
    with w_j < 0 are concave kinks). A linear function's minimum on such an arc
    is at an end unless the arc holds −a/|a|; then that minimum is −|a| ≤ 0 and
    an end also has aᵀz ≤ 0. So where the least value at those breakpoints is
    positive it is the minimum, and only the other rows need the arcs.

    Parameters
    ----------
    T : ndarray (q, 2, J)
        The projected terms.
    w : ndarray (q, J)
        Their weights.

    Returns
    -------
    value : ndarray (q,)
    z : ndarray (q, 2)
        A minimiser.
    """
    Tt = np.swapaxes(T, 1, 2)  # (q, J, 2)
    norm = np.sqrt(T[:, 0] ** 2 + T[:, 1] ** 2)  # (q, J)
    convex = (w > 0) & (norm > 0)
    Zb = np.stack([-T[:, 1], T[:, 0]], axis=1) / np.where(norm > 0, norm, 1.0)[:, None, :]
    vb = np.where(convex, (np.abs(Tt @ Zb) * w[:, :, None]).sum(axis=1), np.inf)  # (q, J)
    jb = np.argmin(vb, axis=1)
    idx = np.arange(T.shape[0])
    value, z = vb[idx, jb], Zb[idx, :, jb]
    rest = ~(value > 0) | ~np.isfinite(value)
    if rest.any():
        value[rest], z[rest] = _circle_min_arcs(T[rest], w[rest])
    return value, z


def _circle_min_arcs(T: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`circle_min` by every candidate: breakpoints, arc midpoints, arc minima."""
    ang = np.sort(np.mod(np.arctan2(T[:, 0], -T[:, 1]), np.pi), axis=1)  # (q, J)
    mids = 0.5 * (ang + np.concatenate([ang[:, 1:], ang[:, :1] + np.pi], axis=1))
    Zb = np.stack([np.cos(ang), np.sin(ang)], axis=1)  # (q, 2, J)
    Zm = np.stack([np.cos(mids), np.sin(mids)], axis=1)
    Tt = np.swapaxes(T, 1, 2)  # (q, J, 2)
    s = np.sign(Tt @ Zm)  # sign of each term on each arc, (q, J, J)
    g = T @ (w[:, :, None] * s)  # gradient on each arc, (q, 2, J)
    gn = np.sqrt(g[:, 0] ** 2 + g[:, 1] ** 2)[:, None, :]
    Zg = np.where(gn > 0, -g / np.where(gn > 0, gn, 1.0), Zm)
    Z = np.concatenate([Zb, Zm, Zg], axis=2)  # (q, 2, 3J)
    vals = (np.abs(Tt @ Z) * w[:, :, None]).sum(axis=1)
    best = np.argmin(vals, axis=1)
    idx = np.arange(T.shape[0])
    return vals[idx, best], Z[idx, :, best]


def sphere_min(N: np.ndarray, A: np.ndarray, w: np.ndarray) -> tuple[float, np.ndarray]:
    """min over unit ξ in span(N) of Σ_j w_j |A_jᵀ ξ|, exactly, any dimension k.

    On each cell of the arrangement {A_jᵀξ = 0} the function is linear, gᵀξ, so
    its minimum is −g/|g| when that lies in the cell, else on a boundary, which
    lies in a hyperplane: recurse there; circles are solved by :func:`circle_min`.
    Used for the rare degenerate subsets with null spaces of dimension ≥ 3.
    """
    k = N.shape[1]
    P = N.T @ A  # (k, J)
    if k == 1:
        return float(w @ np.abs(P[0])), N[:, 0]
    if k == 2:
        val, z = circle_min(P[None], w[None])
        return float(val[0]), N @ z[0]
    live = np.linalg.norm(P, axis=0) > 1e-14 * max(np.abs(P).max(initial=0.0), 1e-300)
    if live.sum() > 18:
        raise InputError(
            f"a degenerate subset with a {k}-D null space and {int(live.sum())} terms "
            "is too large for the exact minimum; use degenerate='skip'",
            field="B",
        )
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=int(live.sum()))))
    g = (signs * w[live]) @ P[:, live].T  # (2^J, k)
    gn = np.linalg.norm(g, axis=1)
    Z = (-g[gn > 0] / gn[gn > 0, None]).T
    vals = w @ np.abs(P.T @ Z) if Z.size else np.array([np.inf])
    j = int(np.argmin(vals))
    best_val, best_z = float(vals[j]), (N @ Z[:, j] if Z.size else N[:, 0])
    for t in P[:, live].T:
        sub = np.linalg.svd(t[None, :])[2][1:].T  # {z : tᵀz = 0} in subspace coordinates
        val, z = sphere_min(N @ sub, A, w)
        if val < best_val:
            best_val, best_z = val, z
    return best_val, best_z
