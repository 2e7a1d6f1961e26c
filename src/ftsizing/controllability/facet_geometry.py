"""The facet geometry of the XACAI (sizing paper §IV.C): everything but u0 and K.

The distance from u0 to the facet pair with normal ξ_k of the attainable set of
``u = Bl δ + Bnl |δ|`` (eq 40), for sizing factors K, is (eq 43)

    d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0|,

with the normals ξ_k taken from the linearised matrix ``Bl + Bnl`` (eq 38-39).
W and F depend on neither u0 nor K: :func:`facet_geometry` computes them once
per problem, and :mod:`~ftsizing.controllability.authority` (the index),
:mod:`~ftsizing.controllability.max_xacai` (its maximum over K) and the sizing
allocation reuse them. Degenerate subsets (columns spanning fewer than n-1
dimensions) have no single normal: :func:`degenerate_distances` minimises their
distance over the unit sphere of their null space.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.facets import (
    RANK_TOL,
    SubsetGeometry,
    sphere_min,
    subset_geometry,
)

__all__ = [
    "FacetGeometry",
    "abs_range",
    "degenerate_distances",
    "direction_rows",
    "facet_geometry",
    "generator_scale",
]


def abs_range(lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Range of |δ| for δ ∈ [lower, upper] (the even inputs of the sizing paper's eq 43).

    Parameters
    ----------
    lower, upper : ndarray, shape (m,)
        Input limits, lower ≤ upper.

    Returns
    -------
    lo, hi : ndarray, shape (m,)
        |δ|_min (0 where the range straddles 0, else the smaller magnitude) and |δ|_max.
    """
    straddle = (lower <= 0) & (upper >= 0)
    lo = np.where(straddle, 0.0, np.minimum(np.abs(lower), np.abs(upper)))
    hi = np.maximum(np.abs(lower), np.abs(upper))
    return lo, hi


@dataclass(frozen=True)
class FacetGeometry:
    """Everything about the index that depends on neither u0 nor the sizing factors.

    For the regular subsets, ``W`` (p_reg, m) holds the per-column half-widths
    ½(|ξᵀbl|Δ + |ξᵀbnl|Δ_nl), zero on the subset's own columns (eq 43), and ``F``
    (p_reg, m) the per-column parts of ξᵀF_c, so that for sizing factors K
    d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0|.

    Attributes
    ----------
    sub : SubsetGeometry
        The (n-1)-subsets of the linearised matrix Bl + Bnl (eq 38) and their normals.
    W, F : ndarray, shape (p_reg, m)
        Per-column half-widths and centre projections of the regular subsets.
    half : ndarray, shape (2m,)
        ½Δ, then ½Δ_nl.
    centre : ndarray, shape (2m,)
        Centres of δ, then of |δ|.
    full_rank : bool
        Whether the linearised effectiveness spans all n axes.
    """

    sub: SubsetGeometry
    W: np.ndarray
    F: np.ndarray
    half: np.ndarray  # (2m,) ½Δ then ½Δ_nl
    centre: np.ndarray  # (2m,) centres of δ then of |δ|
    full_rank: bool

    @property
    def subsets(self):
        return self.sub.S

    @property
    def regular(self):
        return self.sub.regular

    @property
    def xi(self):
        return self.sub.xi


_GEOMETRIES: OrderedDict = OrderedDict()
_GEOMETRY_CACHE = 256


def facet_geometry(Bl, Bnl, lower, upper) -> FacetGeometry:
    """The K- and u0-independent geometry, kept for the last few problems (exact reuse).

    The MDAO loop asks for the same failed system twice per pass (max XACAI and
    the sizing allocation); the key is the arrays' bytes, so only identical inputs
    share a result, whose arrays are read-only.

    Parameters
    ----------
    Bl, Bnl : array_like, shape (n, m)
        Linear and even-term effectiveness, ``u = Bl δ + Bnl |δ|`` (eq 40).
    lower, upper : array_like, shape (m,)
        Input limits.

    Returns
    -------
    FacetGeometry
    """
    Bl, Bnl, lower, upper = (np.ascontiguousarray(a, dtype=float) for a in (Bl, Bnl, lower, upper))
    key = (Bl.shape, Bl.tobytes(), Bnl.tobytes(), lower.tobytes(), upper.tobytes())
    geo = _GEOMETRIES.get(key)
    if geo is None:
        geo = _build_geometry(Bl, Bnl, lower, upper)
        _GEOMETRIES[key] = geo
        if len(_GEOMETRIES) > _GEOMETRY_CACHE:
            _GEOMETRIES.popitem(last=False)
    else:
        _GEOMETRIES.move_to_end(key)
    return geo


def _readonly(a):
    if isinstance(a, np.ndarray):
        a.setflags(write=False)
    return a


def _build_geometry(Bl, Bnl, lower, upper) -> FacetGeometry:
    m = Bl.shape[1]
    Blin = Bl + Bnl  # eq 38: the linearised matrix gives the facet normals
    sub = subset_geometry(Blin)
    alo, ahi = abs_range(lower, upper)
    half = 0.5 * np.concatenate([upper - lower, ahi - alo])
    centre = 0.5 * np.concatenate([lower + upper, alo + ahi])
    X = sub.xi @ np.hstack([Bl, Bnl])  # (p_reg, 2m) projections on the normals
    W = (np.abs(X) * half).reshape(-1, 2, m).sum(axis=1) * sub.complement[sub.regular]
    F = (X * centre).reshape(-1, 2, m).sum(axis=1)
    # rank(Blin) = n iff some regular normal is not orthogonal to every column
    # (rank n-1: all regular normals are ⊥ col(Blin); rank <= n-2: none is regular)
    lin = np.abs(sub.xi @ Blin)
    full_rank = bool(lin.size) and lin.max() > RANK_TOL * max(np.abs(Blin).max(), 1e-300)
    for a in (W, F, half, centre, *vars(sub).values()):
        _readonly(a)
    return FacetGeometry(sub, W, F, half, centre, full_rank)


def direction_rows(geo, Bl, Bnl, Z, comp):
    """(W, F) of facet pairs with unit normals Z (rows), own columns excluded by ``comp``.

    d(K) = W·K − |F·K − Zᵀu0| is then the distance of eq 43 along Z for sizing factors K.

    Parameters
    ----------
    geo : FacetGeometry
        The geometry of (Bl, Bnl, lower, upper) (:func:`facet_geometry`).
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness.
    Z : ndarray, shape (q, n)
        Unit normals, one a row.
    comp : ndarray, shape (q, m)
        1 on the columns off each normal's subset, 0 on its own.

    Returns
    -------
    W, F : ndarray, shape (q, m)
        Per-column half-widths and centre projections along each normal.
    """
    m = Bl.shape[1]
    W = (np.abs(Z @ Bl) * geo.half[:m] + np.abs(Z @ Bnl) * geo.half[m:]) * comp
    F = (Z @ Bl) * geo.centre[:m] + (Z @ Bnl) * geo.centre[m:]
    return W, F


def degenerate_distances(geo, Bl, Bnl, u0, K):
    """d of each degenerate subset (its minimum over the null-space sphere) and the minimiser.

    h(ξ) = Σ_{i∉S} K_i (½Δ_i |bl_iᵀξ| + ½Δnl_i |bnl_iᵀξ|) − |(F_c(K) − u0)ᵀξ|

    (eq 43 along ξ, minimised over the unit sphere of S's null space).

    Parameters
    ----------
    geo : FacetGeometry
        The geometry of (Bl, Bnl, lower, upper) (:func:`facet_geometry`).
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness.
    u0 : ndarray, shape (n,)
        The effort to hold.
    K : ndarray, shape (m,)
        Sizing factors.

    Returns
    -------
    vals : ndarray, shape (q,)
        The least distance of each degenerate subset, in ``~geo.regular`` order.
    dirs : ndarray, shape (q, n)
        The unit normal at which each is reached.
    """
    sub = geo.sub
    n, m = Bl.shape
    A = np.empty((n, 2 * m + 1))  # (n, 2m+1) terms: [Bl Bnl c]
    A[:, :m], A[:, m : 2 * m] = Bl, Bnl
    KK = np.concatenate([K, K])
    A[:, 2 * m] = A[:, : 2 * m] @ (KK * geo.centre) - u0  # c = F_c(K) - u0
    comp = sub.complement[~sub.regular]  # (q, m)
    w = np.empty((comp.shape[0], 2 * m + 1))
    w[:, :m], w[:, m : 2 * m], w[:, 2 * m] = comp * (K * geo.half[:m]), comp * (K * geo.half[m:]), -1.0
    vals = np.empty(comp.shape[0])
    dirs = np.empty((comp.shape[0], Bl.shape[0]))
    if sub.deg2.size:
        T = np.swapaxes(sub.N2, 1, 2) @ A  # (q2, 2, 2m+1)
        from ftsizing.controllability.circle_kernel import circle_min_batch  # numba: on first use

        v, z = circle_min_batch(T, w[sub.deg2])  # facets.circle_min, compiled
        vals[sub.deg2] = v
        dirs[sub.deg2] = (sub.N2 @ z[:, :, None])[:, :, 0]
    for j, N in sub.Nk:
        vals[j], dirs[j] = sphere_min(N, A, w[j])
    return vals, dirs


def generator_scale(Bl, Bnl, lower, upper) -> float:
    """The longest generator of the zonotope, ‖bl_j‖Δ_j + ‖bnl_j‖Δnl_j: the scale of its tolerances.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness (sizing factors already applied).
    lower, upper : ndarray, shape (m,)
        Input limits.

    Returns
    -------
    float
        The largest generator length, at least 1e-300.
    """
    alo, ahi = abs_range(lower, upper)
    lengths = np.linalg.norm(Bl, axis=0) * (upper - lower) + np.linalg.norm(Bnl, axis=0) * (ahi - alo)
    return float(max(lengths.max(initial=0.0), 1e-300))
