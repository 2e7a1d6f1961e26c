"""Zonotope algebra behind :mod:`ftsizing.allocation.attainable` (private).

A centred zonotope ``{G ξ : ξ ∈ [-½, ½]^m}`` in its own affine-hull coordinates:
zero generators dropped and parallel ones merged, facets from the (r-1)-subsets
by batched generalised cross products
(:func:`ftsizing.controllability.geometry.generalised_cross`), vertices by sign vectors (recursing only
into facets with coplanar generators), ray–boundary intersection and Durham's
facet inputs. :class:`ftsizing.allocation.attainable.Zonotope` is the public face.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ftsizing.controllability.geometry import column_subsets, generalised_cross

__all__ = ["MAX_VERTEX_ROWS", "TOL", "Core", "hull_basis", "sum_abs_det"]

#: relative tolerance for zero / parallel generators and facet membership
TOL = 1e-10

#: Largest number of candidate sign vectors (facets × 2^(r-1)) a vertex enumeration builds:
#: 2 million rows of k signs is about 0.4 GB at k = 24. Above it :meth:`Core.vertex_signs`
#: refuses (a six-axis set of 24 effectors has 2.7 million); volume, facets, containment and
#: ray intersection need no vertices.
MAX_VERTEX_ROWS = 2_000_000


def _unique_rows(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique rows of a boolean or sign matrix and the index of each one's first row.

    Rows are packed into integers when they fit (fast), else compared whole.
    """
    M = np.asarray(M)
    if M.shape[1] <= 62:
        bits = (
            (M > 0).astype(np.int64) + 2 * (M < 0).astype(np.int64) if M.dtype != bool else M.astype(np.int64)
        )
        base = 3 if M.dtype != bool else 2
        if base ** M.shape[1] < 2**62:
            keys = bits @ (base ** np.arange(M.shape[1], dtype=np.int64))
            _, first = np.unique(keys, return_index=True)
            return M[first], first
    _, first = np.unique(M, axis=0, return_index=True)
    return M[first], first


@dataclass(frozen=True)
class _Reduction:
    """Zero generators dropped, parallel ones merged.

    Column i of the original generators is parallel to ``G[:, index[i]]`` with
    sign ``orient[i]``; the merged column is the signed sum of its group.
    """

    G: np.ndarray  # (n, k) merged generators
    index: np.ndarray  # (m,) merged column of each original column, -1 if zero
    orient: np.ndarray  # (m,) +1/-1 relative to the merged generator, 0 if zero


def _reduce(G: np.ndarray, tol: float) -> _Reduction:
    norms = np.linalg.norm(G, axis=0)
    top = norms.max(initial=0.0)
    live = norms > tol * top if top > 0 else np.zeros(G.shape[1], dtype=bool)
    idx = np.flatnonzero(live)
    index = np.full(G.shape[1], -1)
    orient = np.zeros(G.shape[1])
    if idx.size == 0:
        return _Reduction(np.zeros((G.shape[0], 0)), index, orient)
    U = G[:, idx] / norms[idx]
    C = U.T @ U
    rep = np.argmax(np.abs(C) > 1.0 - tol, axis=1)  # first parallel column (itself at worst)
    groups, inverse = np.unique(rep, return_inverse=True)
    sgn = np.sign(C[np.arange(idx.size), rep])
    merged = np.zeros((G.shape[0], groups.size))
    np.add.at(merged.T, inverse, (G[:, idx] * sgn).T)
    index[idx] = inverse
    orient[idx] = sgn
    return _Reduction(merged, index, orient)


def hull_basis(G: np.ndarray, tol: float) -> np.ndarray:
    """Orthonormal basis (n, r) of the column space of ``G``."""
    if G.shape[1] == 0:
        return np.zeros((G.shape[0], 0))
    U, s, _ = np.linalg.svd(G, full_matrices=False)
    r = int(np.sum(s > tol * s[0])) if s.size and s[0] > 0 else 0
    return U[:, :r]


class Core:
    """Centred zonotope ``{G ξ : ξ ∈ [-½, ½]^m}`` in its own affine-hull coordinates.

    ``Q`` (n, r) is an orthonormal basis of the hull, ``H = Qᵀ G_red`` the merged
    generators in hull coordinates (r, k), full row rank r.
    """

    def __init__(self, G: np.ndarray, tol: float = TOL):
        self.tol = tol
        self.red = _reduce(G, tol)
        self.Q = hull_basis(self.red.G, tol)
        self.r = self.Q.shape[1]
        self.H = self.Q.T @ self.red.G

    @cached_property
    def facets(self) -> dict:
        """Normals (F, r), offsets (F,), member mask (F, k), non-member signs (F, k)."""
        r, k = self.H.shape
        if r == 0:
            z = np.zeros((0, 0))
            return {
                "normals": z,
                "offsets": np.zeros(0),
                "members": np.zeros((0, k), bool),
                "signs": np.zeros((0, k)),
            }
        if r == 1:
            N = np.array([[1.0]])
        else:
            S = column_subsets(k, r - 1)
            cols = np.moveaxis(self.H[:, S], 1, 0)  # (C, r, r-1)
            N = generalised_cross(cols)
            size = np.linalg.norm(N, axis=1)
            span = np.prod(np.linalg.norm(cols, axis=1), axis=1)
            ok = size > self.tol * span
            N = N[ok] / size[ok, None]
        P = N @ self.H
        members = np.abs(P) <= self.tol * np.linalg.norm(self.H, axis=0)
        if r > 1:  # one hyperplane per member set: coplanar generators give repeats
            _, first = _unique_rows(members)
            N, P, members = N[first], P[first], members[first]
        signs = np.where(members, 0.0, np.sign(P))
        h = 0.5 * np.sum(np.where(members, 0.0, np.abs(P)), axis=1)
        return {
            "normals": np.vstack([N, -N]),
            "offsets": np.concatenate([h, h]),
            "members": np.vstack([members, members]),
            "signs": np.vstack([signs, -signs]),
        }

    @cached_property
    def _solvers(self) -> dict:
        """Per facet: member columns and pseudo-inverse, for facets with r-1 members."""
        f = self.facets
        r = self.r
        count = f["members"].sum(axis=1)
        general = count == r - 1
        mem = np.zeros((len(count), max(r - 1, 0)), dtype=np.intp)
        pinv = np.zeros((len(count), max(r - 1, 0), r))
        if r > 1 and general.any():
            cols = np.nonzero(f["members"][general])[1]
            mem[general] = cols.reshape(-1, r - 1)
            pinv[general] = np.linalg.pinv(np.moveaxis(self.H[:, mem[general]], 1, 0))
        return {"general": general, "mem": mem, "pinv": pinv}

    # -- geometry in hull coordinates -----------------------------------------
    def measure(self) -> float:
        """r-dimensional volume: Σ |det H_S| over r-subsets (0 for r = 0)."""
        r = self.H.shape[0]
        if r == 0:
            return 0.0
        return float(sum_abs_det(self.H, r))

    def vertex_signs(self) -> np.ndarray:
        """Sign vectors (V, k) of the vertices over the merged generators."""
        r, k = self.H.shape
        if r == 0:
            return np.zeros((1, k), dtype=np.int8)
        if r == 1:
            s = np.sign(self.H[0])
            return np.array([s, -s], dtype=np.int8)
        f = self.facets
        sv = self._solvers
        out = []
        g = sv["general"]
        rows = int(g.sum()) * 2 ** (r - 1)
        if rows > MAX_VERTEX_ROWS:
            from ftsizing.io.errors import InputError

            raise InputError(
                f"the vertices of a zonotope of {k} generators in {r} dimensions take {rows:,} "
                f"candidate sign vectors ({rows * k * 8 / 1e9:.1f} GB), above the limit of "
                f"{MAX_VERTEX_ROWS:,}; its volume, facets, containment and ray intersections "
                "need no vertices",
                field="B",
            )
        if g.any():
            combos = np.array(list(itertools.product((-1.0, 1.0), repeat=r - 1)))
            base = np.repeat(f["signs"][g][:, None, :], len(combos), axis=1)
            rows = np.arange(base.shape[0])[:, None, None]
            cidx = np.arange(len(combos))[None, :, None]
            base[rows, cidx, sv["mem"][g][:, None, :]] = combos[None, :, :]
            out.append(base.reshape(-1, k))
        for i in np.flatnonzero(~g):  # facets with coplanar generators: recurse
            mem = np.flatnonzero(f["members"][i])
            sub = Core(_plane_basis(f["normals"][i]).T @ self.H[:, mem], self.tol)
            subs = _unmerge_signs(sub, sub.vertex_signs())
            block = np.repeat(f["signs"][i][None, :], len(subs), axis=0)
            block[:, mem] = subs
            out.append(block)
        return _unique_rows(np.vstack(out).astype(np.int8))[0]

    def ray(self, y0: np.ndarray, D: np.ndarray, chunk: int = 512) -> tuple[np.ndarray, np.ndarray]:
        """Scale ``t`` and facet index of ``y0 + t d`` on the boundary, per row of D.

        ``t = min_{k: a_k·d > 0} s_k / (a_k·d)`` with slacks ``s_k = b_k - a_k·y0``;
        for an interior origin (all ``s_k > 0``) that is ``1 / max_k (a_k / s_k)·d``,
        one matrix product and an argmax.
        """
        f = self.facets
        slack = f["offsets"] - f["normals"] @ y0
        t = np.full(len(D), np.inf)
        k = np.zeros(len(D), dtype=np.intp)
        if len(slack) and slack.min() > 1e-12 * max(float(slack.max()), 1e-300):
            M = f["normals"] / slack[:, None]
            for a in range(0, len(D), chunk):
                S = D[a : a + chunk] @ M.T
                kk = np.argmax(S, axis=1)
                top = S[np.arange(len(S)), kk]
                k[a : a + chunk] = kk
                with np.errstate(divide="ignore"):
                    t[a : a + chunk] = np.where(top > 0, 1.0 / top, np.inf)
            return t, k
        for a in range(0, len(D), chunk):  # origin on the boundary
            ND = D[a : a + chunk] @ f["normals"].T
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = np.where(ND > 0, slack / ND, np.inf)
            k[a : a + chunk] = np.argmin(ratio, axis=1)
            t[a : a + chunk] = ratio[np.arange(len(ratio)), k[a : a + chunk]]
        return t, k

    def boundary_xi(self, k: np.ndarray, Y: np.ndarray) -> np.ndarray:
        """Merged coefficients ξ (N, k) of boundary points ``Y`` on facets ``k``."""
        f = self.facets
        sv = self._solvers
        xi = 0.5 * f["signs"][k]
        rhs = Y - xi @ self.H.T
        g = sv["general"][k]
        if self.r > 1 and g.any():
            rows = np.flatnonzero(g)
            sol = np.einsum("nij,nj->ni", sv["pinv"][k[rows]], rhs[rows])
            xi[rows[:, None], sv["mem"][k[rows]]] = sol
        for i in np.unique(k[~g]) if self.r > 1 else ():
            rows = np.flatnonzero(k == i)
            mem = np.flatnonzero(f["members"][i])
            basis = _plane_basis(f["normals"][i])
            xi[rows[:, None], mem] = _centred_allocate(basis.T @ self.H[:, mem], rhs[rows] @ basis, self.tol)
        return np.clip(xi, -0.5, 0.5)

    def unmerge(self, xi_red: np.ndarray, fill: np.ndarray) -> np.ndarray:
        """Coefficients of the original columns; zero columns take ``fill``."""
        idx, orient = self.red.index, self.red.orient
        if xi_red.shape[1] == 0:
            return np.tile(fill, (len(xi_red), 1))
        return np.where(idx >= 0, xi_red[:, np.maximum(idx, 0)] * orient, fill)


def _unmerge_signs(core: Core, signs: np.ndarray) -> np.ndarray:
    return (signs[:, core.red.index] * core.red.orient).astype(np.int8)


def _plane_basis(normal: np.ndarray) -> np.ndarray:
    """Orthonormal basis (r, r-1) of the hyperplane orthogonal to ``normal``."""
    _, _, Vt = np.linalg.svd(normal[None, :])
    return Vt[1:].T


def _centred_allocate(G: np.ndarray, R: np.ndarray, tol: float) -> np.ndarray:
    """ξ ∈ [-½, ½]^k with G ξ = r for targets inside the centred zonotope of G."""
    core = Core(G, tol)
    Y = R @ core.Q
    t, k = core.ray(np.zeros(core.r), Y)
    finite = np.isfinite(t)
    xi = np.zeros((len(R), core.H.shape[1]))
    if finite.any():
        xb = core.boundary_xi(k[finite], Y[finite] * t[finite, None])
        xi[finite] = xb / np.maximum(t[finite], 1.0)[:, None]
    return core.unmerge(xi, np.zeros(G.shape[1]))


def sum_abs_det(G: np.ndarray, n: int, chunk: int = 100_000) -> float:
    S = column_subsets(G.shape[1], n)
    total = 0.0
    for a in range(0, len(S), chunk):
        total += float(np.abs(np.linalg.det(np.moveaxis(G[:, S[a : a + chunk]], 1, 0))).sum())
    return total
