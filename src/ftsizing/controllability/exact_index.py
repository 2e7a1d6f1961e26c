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

Computation
-----------
Each branch zonotope is written in H-representation from the (n-1)-subsets of its
generators (parallel generators merged, which removes eq 25's degenerate subsets). The
nearest point of the closure of A's complement is the projection of u0 onto the
intersection of at most n facet hyperplanes, so a depth-first enumeration of those
hyperplane sets, pruned by the best upper bound U (rays cast from u0 give the first)
and the lower bound :math:`L = \max_\beta \mathrm{ACAI}(Z_\beta)`, finds ρ exactly;
membership of a candidate point in the closure of the complement is decided locally
from the tangent cones of the branches whose boundary holds it. For u0 outside A the
same enumeration runs over each branch's facets.

Most of the 2^s branches are settled by bounds before that search
(:mod:`~ftsizing.controllability.branch_search`): a facet hyperplane, or the flat of a
search node, whose points within U of u0 lie inside another branch holds no point of
the closure of the complement and is left out with its sub-tree; for u0 outside,
branches are searched in increasing order of a lower bound on their distance until it
passes the best distance found. The search returns the same point from the same
facets as with every branch searched (``prune=False``, the reference), at any ``rtol``;
at n = 4, m = 10 with s = 3 V columns it takes milliseconds where the full search
takes most of a second.

With ``rtol > 0`` the result is certified to :math:`[\max(L, U(1-\text{rtol})), U]`;
``rtol = 0`` gives the exact value (up to the facet tolerance ``1e-10`` of the
generator scale). The index is 1-Lipschitz in u0, and two models whose data differ by
:func:`lipschitz_bound`'s η give indices within η of each other
(tests/test_exact_index.py checks |Δρ| ≤ η where XACAI jumps).

The derivation, the proof that the enumeration is exact, the proof that the maximum
over the sizing factors is at the caps (:func:`max_exact_index`) and the continuity
argument are in docs/theory/exact_index.md.

References
----------
.. [1] F. Pollet et al., "Controllability assessment and fault-tolerant sizing of
   UAVs under effector failures", 2023 (the sizing paper), eq 23-43.
.. [2] G.-X. Du, Q. Quan, B. Yang, K.-Y. Cai, "Controllability analysis for
   multirotor helicopter rotor degradation and failure", Journal of Guidance,
   Control, and Dynamics 38(5), 978-985, 2015 (ACAI). https://doi.org/10.2514/1.G000731
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass, field
from math import comb

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability.exact_kernel import (
    EMPTY,
    FACET_TOL,
    INSIDE,
    OUTSIDE,
    RANK_TOL,
    branch_zonotopes,
    exact_index_kernel,
)
from ftsizing.io.errors import InputError

__all__ = [
    "ActiveFacet",
    "ExactIndex",
    "ExactIndexGradient",
    "MaxExactIndex",
    "branch_sets",
    "exact_index",
    "exact_index_gradient",
    "hull_distance",
    "lipschitz_bound",
    "max_exact_index",
    "zonotope_index",
]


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
    searched : int
        Branches evaluated: whose facets entered the search (or, u0 outside, whose
        distance was computed); the other ``n_branches - searched`` were settled by a
        bound (:mod:`~ftsizing.controllability.branch_search`).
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
    searched: int = 1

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
        raise InputError(
            f"reversed limits for column {i}: lower {lower[i]:g} > upper {upper[i]:g}", field="lower/upper"
        )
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
    from ftsizing.controllability.least_squares import bvls

    A = arm.T
    x = bvls(A, u0, mid - half, mid + half + 1e-300, tol=1e-10)
    return float(np.linalg.norm(A @ x - u0))


def exact_index(
    Bl: ArrayLike,
    Bnl: ArrayLike | None,
    lower: ArrayLike,
    upper: ArrayLike,
    u0: ArrayLike,
    *,
    rtol: float = 1e-6,
    max_normals: int = 64,
    prune: bool = True,
) -> ExactIndex:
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
    prune : bool
        Settle branches by a bound before the facet search (the default; the same
        result); False gives every branch's facets to the search, the slow reference.

    Returns
    -------
    ExactIndex

    Notes
    -----
    See the module docstring for the algorithm and its proof. The first call in
    a fresh environment compiles the kernel (numba, cached on disk).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 33 and 40 (the effort model) and eq 23 (the index as a
    distance to the boundary); the derivation is the site's Theory page on the exact index.

    Examples
    --------
    >>> import ftsizing as fts
    >>> B = [[1.0, 0.0], [0.0, 1.0]]
    >>> r = fts.exact_index(B, None, [-1, -1], [1, 1], [0.5, 0.0])
    >>> r.value, r.exact
    (0.5, True)
    """
    Bl, Bnl, lower, upper, u0 = _check(Bl, Bnl, lower, upper, u0)
    if not rtol >= 0:
        raise InputError(f"expected rtol >= 0, got {rtol}", field="rtol")
    if not _v_columns(Bnl, lower, upper).any() and comb(Bl.shape[1], Bl.shape[0] - 1) >= ZONOTOPE_MIN_SUBSETS:
        inside = zonotope_index(Bl, Bnl, lower, upper, u0)
        if inside is not None:
            return inside
    n = Bl.shape[0]
    status, value, lo, hi, p, st, mu, k, nodes, exact, bref, acai_max, built, searched = exact_index_kernel(
        Bl, Bnl, lower, upper, u0, float(rtol), int(max_normals), bool(prune)
    )
    built = _Built(*built)
    vcols, full, scale = built.vcols, built.full, built.scale
    half, mid, arm = built.half, built.mid, built.arm
    s = len(vcols)
    if status == EMPTY:
        return ExactIndex(
            0.0,
            0.0,
            0.0,
            False,
            u0.copy(),
            np.zeros(n),
            None,
            tuple(vcols.tolist()),
            (),
            0.0,
            1 << s,
            0,
            True,
            0,
        )
    if status == OUTSIDE:
        dist = -value
        searched += int(np.count_nonzero(~full))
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
    if status == INSIDE and k == 0 and value > 0:  # the first ray's exit binds
        facets = _ray_facets(built, p, u0, float(value), s)
    r = abs(value)
    direction = (p - u0) / r if r > 0 else np.zeros(n)
    return ExactIndex(
        float(value),
        float(lo),
        float(hi),
        status == INSIDE,
        np.array(p),
        direction,
        facets[0].branch if facets else (_pattern(int(bref), s) if bref >= 0 else None),
        tuple(int(j) for j in vcols),
        facets,
        float(acai_max),
        1 << s,
        int(nodes),
        bool(exact),
        int(searched),
    )


#: From this many (n-1)-subsets a set with no V column takes :func:`zonotope_index` (the
#: ACAI's cost); below it the enumeration answers in a millisecond or less, and the
#: bundled vehicles (n = 4, at most a few hundred subsets) keep its values to the last
#: bit, ties between mirror effectors included.
ZONOTOPE_MIN_SUBSETS = 2000


def _v_columns(Bnl, lower, upper) -> np.ndarray:
    """The V columns: an even term and a range that straddles 0 (two arms, eq 33)."""
    return (np.abs(Bnl).sum(axis=0) > 0) & (lower < 0) & (upper > 0)


def zonotope_index(Bl, Bnl, lower, upper, u0) -> ExactIndex | None:
    """:func:`exact_index` of a set with no V column, for u0 inside: the ACAI of one zonotope.

    With no column both even and straddling 0, every column is one segment
    δ (Bl ± Bnl) (the sign of its range), and A is the zonotope Z of those arms.
    Inside Z the largest ball's radius is the distance to the nearest facet
    hyperplane, and every facet is spanned by n - 1 independent arms, so it is the
    least regular facet distance of eq 30 (degenerate subsets cannot be nearer:
    :func:`~ftsizing.controllability.facet_stream.degenerate_cannot_bind`): one
    streamed facet pass, the cost of the ACAI. The binding point is u0's projection
    on that hyperplane (it lies in the facet), and its preimage the arms' efforts.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Checked effectiveness with no V column.
    lower, upper : ndarray, shape (m,)
    u0 : ndarray, shape (n,)

    Returns
    -------
    ExactIndex or None
        None when u0 is not inside Z by more than the facet tolerance (or Z is
        flat): the enumeration of :func:`exact_index` then answers.
    """
    from ftsizing.controllability.facet_stream import facet_distances, unrank_subsets
    from ftsizing.controllability.geometry import generalised_cross

    n, m = Bl.shape
    if m < n - 1:
        return None
    arm = Bl + np.where(lower >= 0, 1.0, -1.0) * Bnl
    d, regular, full = facet_distances(arm, np.zeros_like(arm), lower, upper, u0, rank_tol=RANK_TOL)
    lengths = np.linalg.norm(arm, axis=0) * (upper - lower)
    tol = FACET_TOL * max(float(lengths.sum()), 1e-300)
    if not full or not regular.any() or not np.nanmin(d) > tol:
        return None
    k = int(np.nanargmin(d))
    r = float(d[k])
    S = unrank_subsets(m, n - 1, [k])[0]
    xi = generalised_cross(arm[:, S])
    xi /= np.linalg.norm(xi)
    if xi @ (u0 - arm @ (0.5 * (lower + upper))) < 0:  # the nearer of the facet pair
        xi = -xi
    point = u0 + r * xi
    proj = xi @ arm
    inplane = np.abs(proj) <= 1e-12 * np.linalg.norm(arm, axis=0) + 1e-300
    delta = np.where(proj > 0, upper, lower)
    if inplane.any():
        from ftsizing.controllability.least_squares import bvls

        rest = point - arm[:, ~inplane] @ delta[~inplane]
        lo, hi = lower[inplane], upper[inplane]
        delta[inplane] = np.clip(bvls(arm[:, inplane], rest, lo, hi + 1e-300, tol=1e-14), lo, hi)
    facet = ActiveFacet((), xi, float(xi @ point), tuple(np.flatnonzero(inplane).tolist()), r, delta)
    return ExactIndex(r, r, r, True, point, xi.copy(), (), (), (facet,), r, 1, 0, True)


@dataclass(frozen=True)
class MaxExactIndex:
    """Result of :func:`max_exact_index`.

    Attributes
    ----------
    value : float
        max over 1 ≤ K ≤ k_cap of the exact index (the index at ``K``).
    K : ndarray (m,)
        The maximiser: k_cap for every resizable effector, 1 for the frozen ones.
    index : ExactIndex
        :func:`exact_index` of the resized model (its bracket certifies ``value``).
    status : str
        ``'optimal'`` (``'rank deficient'`` when the resized set has no interior).
    """

    value: float
    K: np.ndarray
    index: ExactIndex
    status: str = "optimal"


def max_exact_index(
    Bl: ArrayLike,
    Bnl: ArrayLike | None,
    lower: ArrayLike,
    upper: ArrayLike,
    u0: ArrayLike,
    *,
    k_cap: float | ArrayLike = 3.0,
    frozen: ArrayLike | None = None,
    rtol: float = 1e-6,
) -> MaxExactIndex:
    r"""Largest exact index reachable by resizing: max over 1 ≤ K ≤ k_cap of ρ(Bl K, Bnl K).

    Every column whose range holds 0 makes the attainable set grow with its sizing
    factor (the column's set is star-shaped about 0), so the maximum over the box
    1 ≤ K ≤ k_cap is at K = k_cap on every resizable column and one
    :func:`exact_index` call gives it, with its bracket (proof in
    docs/theory/exact_index.md).

    Surfaces (ranges about 0) and rotors with ``lower = 0`` satisfy the condition.
    A resizable column whose range excludes 0 (``lower > 0`` or ``upper < 0``,
    e.g. a rotor with an idle thrust) moves away from 0 when scaled, the set is no
    longer nested and the maximum need not sit at the caps: that raises
    :class:`~ftsizing.io.errors.InputError` (field ``frozen``: freeze it) rather
    than return a value that is not proved.

    Parameters
    ----------
    Bl, Bnl : array_like (n, m)
        Linear and even-term effectiveness (eq 33, 40); ``Bnl`` may be None.
    lower, upper : array_like (m,)
        Input limits, ``lower ≤ upper``.
    u0 : array_like (n,)
        The effort to hold.
    k_cap : float or array_like (m,)
        Finite upper bounds on the sizing factors (≥ 1).
    frozen : array_like of bool (m,), optional
        Columns held at K = 1 (failed effectors, partners of a failed surface).
    rtol : float
        Relative gap allowed between the bounds of the index at the caps (:func:`exact_index`).

    Returns
    -------
    MaxExactIndex
        The index at the caps with its bracket, and the maximiser K.

    Raises
    ------
    InputError
        A resizable column whose range excludes 0 (field ``frozen``).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 49-51 with the exact index of eq 33 in place of the XACAI.

    Examples
    --------
    >>> import ftsizing as fts
    >>> B = [[1.0, 0.0], [0.0, 1.0]]
    >>> best = fts.max_exact_index(B, None, [-1, -1], [1, 1], [0.5, 0.0], k_cap=2.0)
    >>> best.value, best.K.tolist()  # the maximum is at the caps
    (1.5, [2.0, 2.0])
    """
    Bl, Bnl, lower, upper, u0 = _check(Bl, Bnl, lower, upper, u0)
    m = Bl.shape[1]
    try:
        cap = np.broadcast_to(np.asarray(k_cap, dtype=float), (m,)).copy()
    except (TypeError, ValueError):
        raise InputError(f"expected a number or {m} numbers, got {k_cap!r}", field="k_cap") from None
    if not np.all(np.isfinite(cap)) or np.any(cap < 1):
        raise InputError(f"sizing-factor caps must be finite and >= 1, got {cap.tolist()}", field="k_cap")
    frozen = np.zeros(m, bool) if frozen is None else np.asarray(frozen, dtype=bool)
    if frozen.shape != (m,):
        raise InputError(f"expected shape ({m},), got {frozen.shape}", field="frozen")
    K = np.where(frozen, 1.0, cap)
    active = (K > 1) & ((np.abs(Bl).sum(axis=0) + np.abs(Bnl).sum(axis=0)) > 0)
    bad = np.flatnonzero(active & ((lower > 0) | (upper < 0)))
    if bad.size:
        j = int(bad[0])
        raise InputError(
            f"column {j} is resizable but its range [{lower[j]:g}, {upper[j]:g}] "
            "excludes 0: the exact index is not monotone in its sizing factor "
            "(freeze it)",
            field="frozen",
        )
    r = exact_index(Bl * K, Bnl * K, lower, upper, u0, rtol=rtol)
    status = "rank deficient" if r.value == 0.0 and not r.inside else "optimal"
    return MaxExactIndex(r.value, K, r, status)


def _ray_facets(built, p, u0, value, s) -> tuple[ActiveFacet, ...]:
    """The facet hyperplane through ``p`` whose normal is the ray's direction, if any.

    When no hyperplane set nearer than the first upper bound exists, the binding point
    is the exit point of a ray cast from u0. If the ray runs along the outward normal
    of a facet holding that point, the point is u0's projection onto that facet
    (``p - u0 = value · ξ``, multiplier μ = value) and it is the active set; otherwise
    (a ray along an axis exiting through an edge) no facet is returned.
    """
    XI, H, NF = built.XI, built.H, built.NF
    direction = (p - u0) / value
    tol = 1e-9
    for b in range(NF.shape[0]):
        if not built.full[b]:
            continue
        for f in range(NF[b]):
            xi = XI[b, f]
            if (
                abs(float(xi @ p) - H[b, f]) <= tol * max(1.0, abs(H[b, f]))
                and np.linalg.norm(xi - direction) <= tol
            ):
                return (_facet(built, b, f, value, p, s),)
    return ()


def _facet(built, b, f, mu, p, s) -> ActiveFacet:
    GM, CM, KM, gmap, gsign, XI, H = built.GM, built.CM, built.KM, built.gmap, built.gsign, built.XI, built.H
    half, mid = built.half, built.mid
    xi = XI[b, f]
    G = GM[b, : KM[b]]
    proj = G @ xi
    inplane = np.abs(proj) <= 1e-12 * np.linalg.norm(G, axis=1) + 1e-300
    t = np.sign(proj)
    rest = p - CM[b] - t[~inplane] @ G[~inplane]
    if inplane.any():
        sol = np.linalg.lstsq(G[inplane].T, rest, rcond=None)[0]
        if np.abs(sol).max() > 1.0 + 1e-12:
            # dependent in-plane generators (more than n−1 of them span the facet, e.g. four
            # rotors of a hexacopter after a loss): the least-norm preimage may leave the
            # box while another one, inside, exists since p lies in the facet
            from ftsizing.controllability.least_squares import bvls

            sol = bvls(G[inplane].T, rest, -1.0, 1.0, tol=1e-14)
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
    b = _Built(*branch_zonotopes(Bl, Bnl, lower, upper))
    s = len(b.vcols)
    return [
        (_pattern(k, s), b.arm[k].T.copy(), b.mid[k] - b.half[k], b.mid[k] + b.half[k]) for k in range(1 << s)
    ]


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
    norms = np.maximum(
        np.linalg.norm(a[0], axis=0) + np.linalg.norm(a[1], axis=0),
        np.linalg.norm(b[0], axis=0) + np.linalg.norm(b[1], axis=0),
    )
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
        return ExactIndexGradient(
            r.value, nan, nan.copy(), np.full(m, np.nan), np.full(m, np.nan), np.full(n, np.nan)
        )
    b = _Built(*branch_zonotopes(Bl, Bnl, lower, upper))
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
