"""The authority requirement of the sizing allocation (eq 51) as rows G K ≥ g, and its cuts.

Over the live sizing factors K: two rows per regular facet
(d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0'| ≥ αρ_ref, eq 43) and two per fixed breakpoint
direction of each 2-D degenerate subset (exact for a positive requirement),
extended by cuts from the exact degenerate check
(``facet_geometry.degenerate_distances``) when something is still violated. For an
index that measures a required set R every row asks R's support α h_R(∓ξ) on its side
instead of the ball's α ρ_ref (:func:`required_levels`), the degenerate cuts included.
:mod:`~ftsizing.sizing.exact` (every sign pattern) and
:mod:`~ftsizing.sizing.sign_bnb` (branch and bound) solve against this pool and
share its certification loop: the best solution is checked exactly, cut if
needed, and returned when it passes (at most :data:`MAX_ROUNDS` rounds).

The rows are built from ``b.auth`` when the bound carries one (the exact index's
sizing, :mod:`ftsizing.sizing.problem`: one branch zonotope of the nonlinear set,
a linear model of its own), else from the sized model itself.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field, replace

import numpy as np

from ftsizing.controllability.facet_geometry import (
    FacetGeometry,
    abs_range,
    degenerate_distances,
    direction_rows,
)
from ftsizing.controllability.facet_stream import facet_distances, unrank_subsets
from ftsizing.controllability.facets import RANK_TOL, SubsetGeometry
from ftsizing.controllability.geometry import generalised_cross
from ftsizing.controllability.max_xacai import max_xacai

__all__ = [
    "MAX_ROUNDS",
    "STREAM_BATCH",
    "STREAM_MIN_SUBSETS",
    "CutPool",
    "ResizableRows",
    "authority_infeasibility",
    "first_unique_rows",
    "infeasible_reason",
    "initial_pool",
    "required_levels",
    "selected_geometry",
    "solve_streamed",
    "streams_facets",
    "system_memo",
    "tightest_facets",
    "violated_cuts",
]

#: Rounds of the cutting-plane loop (solve, check exactly, cut) before giving up.
MAX_ROUNDS = 200


def _geom(b):
    """The bound whose model the authority rows are built on (``b.auth`` or ``b``)."""
    auth = getattr(b, "auth", None)
    return b if auth is None else auth


#: Per-system constants kept for the last few failed systems (exact reuse, keyed on bytes).
_SYSTEMS: OrderedDict = OrderedDict()
#: A pass of the MDAO loop sizes about 15 distinct live systems, two kinds of entry each
#: (initial pool, signs): 64 keeps one pass's, not a whole loop's.
_SYSTEM_CACHE = 64


def system_memo(kind, arrays, build, *options):
    """``build()`` for these exact arrays and options, reused while among the last few asked.

    The key is the arrays' shapes, dtypes and bytes, so only identical inputs share a
    result (as ``facet_geometry.facet_geometry``); results are read-only by convention. ``build``
    must depend on nothing but the arrays, the options and functions of them (such as
    a bound's ``geo``, which is ``facet_geometry`` of its Bl, Bnl, lower, upper).

    Parameters
    ----------
    kind : str
        What is built (``"pool"``, ``"signs"``): part of the key.
    arrays : sequence of ndarray
        The arrays the result depends on.
    build : callable
        Builds the result, without arguments.
    *options
        Hashable options the result depends on too.

    Returns
    -------
    object
        ``build()``'s result, computed or reused.
    """
    key = (kind, options, *((a.shape, a.dtype.str, np.ascontiguousarray(a).tobytes()) for a in arrays))
    hit = _SYSTEMS.get(key)
    if hit is None:
        hit = _SYSTEMS[key] = build()
        if len(_SYSTEMS) > _SYSTEM_CACHE:
            _SYSTEMS.popitem(last=False)
    else:
        _SYSTEMS.move_to_end(key)
    return hit


def first_unique_rows(keys: np.ndarray) -> np.ndarray:
    """Index of the first occurrence of each distinct row, rows in lexicographic order.

    The ``return_index`` of ``np.unique(keys, axis=0)`` (a stable lexicographic sort,
    then the first row of each run of equal rows), without its structured-dtype detour.

    Parameters
    ----------
    keys : ndarray, shape (rows, columns)
        The rows to deduplicate.

    Returns
    -------
    ndarray of intp
        Indices into ``keys``, one per distinct row.
    """
    if keys.shape[0] == 0:
        return np.zeros(0, dtype=np.intp)
    order = np.lexsort(keys.T[::-1])  # last key primary: lexicographic by column 0 first
    ks = keys[order]
    new = np.empty(len(ks), dtype=bool)
    new[0] = True
    np.any(ks[1:] != ks[:-1], axis=1, out=new[1:])
    return order[new]


def _breakpoint_directions(b):
    """Fixed directions at which a 2-D degenerate subset's minimum can lie (problem docstring, 3.)."""
    sub = b.geo.sub
    if b.degenerate != "min" or sub.deg2.size == 0:
        return np.zeros((0, b.u.size)), np.zeros(0, dtype=int)
    T = np.einsum("qnk,nj->qkj", sub.N2, np.hstack([b.Bl, b.Bnl]))  # (q, 2, 2m)
    norm = np.linalg.norm(T, axis=1)
    q, j = np.nonzero(norm > 1e-12 * max(norm.max(initial=0.0), 1e-300))
    zeta = np.stack([-T[q, 1, j], T[q, 0, j]], axis=1) / norm[q, j, None]
    Z = np.einsum("qnk,qk->qn", sub.N2[q], zeta)
    Z = Z * np.where(Z[np.arange(len(Z)), np.argmax(np.abs(Z), axis=1)] < 0, -1.0, 1.0)[:, None]
    keys = np.column_stack([sub.deg2[q], np.round(Z, 12)])
    first = first_unique_rows(keys)
    return Z[first], sub.deg2[q][first]


@dataclass
class CutPool:
    """Rows G K ≥ g of the authority requirement, over the live sizing factors.

    Two rows per facet pair, d(K) = W·K − |F·K − c| ≥ r written as
    (W − F)·K ≥ r − c and (W + F)·K ≥ r + c (eq 43 with the requirement r = α ρ_ref).

    Attributes
    ----------
    G : ndarray, shape (rows, live factors)
        Row coefficients.
    g : ndarray, shape (rows,)
        Right-hand sides.
    cuts : int
        Facet pairs added as cuts.
    version : int
        Bumped at every change of the rows (a solution solved against an older
        version is stale).
    """

    G: np.ndarray
    g: np.ndarray
    cuts: int = 0
    version: int = 0
    _over: tuple = field(default=(), repr=False, compare=False)
    #: (G, {mask bytes: split}) shared by the pools built on the same read-only G
    _splits: tuple = field(default=(), repr=False, compare=False)

    def add(self, W, F, c, r):
        """Add the two rows of each facet pair for the requirement r (a cut): (W ∓ F)·K ≥ r ∓ c.

        Parameters
        ----------
        W, F : ndarray, shape (q, live factors)
            The pairs' half-widths and centre projections (:func:`violated_cuts`).
        c : ndarray, shape (q,) or (q, 2)
            Their normals' projections of u0'; or, per pair, the offsets (c₋, c₊) of
            rows (W − F)·K ≥ r − c₋ and (W + F)·K ≥ r + c₊ (a set index's levels
            folded in, :func:`violated_cuts`).
        r : float
            The requirement α ρ_ref.
        """
        c = np.asarray(c, dtype=float)
        c_lo, c_hi = (c, c) if c.ndim == 1 else (c[:, 0], c[:, 1])
        self.G = np.vstack([self.G, W - F, W + F])
        self.g = np.concatenate([self.g, r - c_lo, r + c_hi])
        self.cuts += len(c)
        self.version += 1

    def over(self, resize) -> ResizableRows:
        """The rows split by whether they involve a resizable factor (:class:`ResizableRows`).

        Kept until the pool or the mask changes; the g-independent part is shared with
        the other pools on the same (read-only) G.

        Parameters
        ----------
        resize : ndarray of bool, shape (live factors,)
            Which sizing factors may be resized (the others are held at 1).

        Returns
        -------
        ResizableRows
        """
        key = (self.version, self.G.shape, resize.tobytes())
        if self._over and self._over[0] == key:
            return self._over[1]
        if self._splits and self._splits[0] is self.G:
            split = self._splits[1].get(key[2])
            if split is None:
                split = self._splits[1][key[2]] = _split(self.G, resize)
        else:
            split = _split(self.G, resize)
        rows, G_R, involved, frozen_sum = split
        out = ResizableRows(rows, G_R, self.g[rows] - frozen_sum[rows], involved, frozen_sum)
        self._over = (key, out)
        return out


def _split(G, resize):
    """(rows, G over k_R, involved mask, Σ_frozen G) of :meth:`CutPool.over`, read-only."""
    R = resize.nonzero()[0]
    involved = np.any(G[:, R] != 0, axis=1)
    rows = involved.nonzero()[0]
    out = rows, G[rows][:, R], involved, G[:, ~resize].sum(axis=1)
    for a in out:
        a.setflags(write=False)
    return out


@dataclass(frozen=True)
class ResizableRows:
    """A pool's rows over the resizable factors k_R, the frozen ones at 1.

    Row i of G K ≥ g reads G_R,i · k_R ≥ g_i − Σ_{j frozen} G_ij.

    Attributes
    ----------
    rows : ndarray of int
        The rows with a resizable factor (``involved``), in pool order.
    G : ndarray (len(rows), n_R)
        Their coefficients on k_R.
    rhs : ndarray (len(rows),)
        g_i − Σ_{j frozen} G_ij on those rows.
    involved : ndarray of bool (pool rows,)
    frozen_sum : ndarray (pool rows,)
        Σ_{j frozen} G_ij of every row (the row's value when no factor is resizable).
    """

    rows: np.ndarray
    G: np.ndarray
    rhs: np.ndarray
    involved: np.ndarray
    frozen_sum: np.ndarray


def _static_rows(b):
    """The K- and u0-independent part of the initial pool, kept per system.

    ``(G, Z, splits)``: the rows G (regular facets, then breakpoint directions), the
    directions Z (their right-hand sides need Zᵀu0') and a store for
    :meth:`CutPool.over`'s splits of G.
    """
    geo = b.geo

    def build():
        G = np.vstack([geo.W - geo.F, geo.W + geo.F])
        Z, deg = _breakpoint_directions(b)
        if len(Z):
            comp = geo.sub.complement[~geo.regular][deg]
            W, F = direction_rows(geo, b.Bl, b.Bnl, Z, comp)
            G = np.vstack([G, W - F, W + F])
        G.setflags(write=False)
        return G, Z, {}

    # the breakpoint function is part of the key (tests replace it); the subsets too, as a
    # streamed sizing holds a selection of them (:func:`selected_geometry`)
    arrays = (b.Bl, b.Bnl, b.lower, b.upper, geo.sub.S)
    return system_memo("pool", arrays, build, b.degenerate, _breakpoint_directions)


def selected_geometry(Bl, Bnl, lower, upper, positions, full_rank: bool) -> FacetGeometry:
    """The facet geometry of a selection of regular (n-1)-subsets only, for a streamed sizing.

    As :func:`~ftsizing.controllability.facet_geometry.facet_geometry` (eq 43's
    d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0| per facet pair), restricted to the subsets at
    ``positions`` in lexicographic order (:mod:`ftsizing.controllability.facet_stream`).
    The pool built on it is a relaxation of the full one: the streamed sizing adds the
    facets it finds violated at the solution and solves again.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness of the sized model.
    lower, upper : ndarray, shape (m,)
        Input limits.
    positions : ndarray of int
        Lexicographic positions of regular subsets (the streamed pass's ``regular``).
    full_rank : bool
        Whether Bl + Bnl spans all n axes (the streamed pass's verdict).

    Returns
    -------
    FacetGeometry
        No degenerate subset: every selected one is regular.
    """
    n, m = Bl.shape
    S = unrank_subsets(m, n - 1, np.asarray(positions, dtype=np.int64))
    comp = np.ones((len(S), m))
    comp[np.arange(len(S))[:, None], S] = 0.0
    cols = np.swapaxes((Bl + Bnl).T[S], 1, 2)  # eq 38: normals of the linearised matrix
    xi = generalised_cross(cols)
    xi /= np.linalg.norm(xi, axis=1)[:, None]
    sub = SubsetGeometry(
        S, np.ones(len(S), bool), xi, comp, np.zeros((0, n, 2)), np.zeros(0, dtype=np.intp), []
    )
    alo, ahi = abs_range(lower, upper)
    half = 0.5 * np.concatenate([upper - lower, ahi - alo])
    centre = 0.5 * np.concatenate([lower + upper, alo + ahi])
    X = xi @ np.hstack([Bl, Bnl])
    W = (np.abs(X) * half).reshape(-1, 2, m).sum(axis=1) * comp
    F = (X * centre).reshape(-1, 2, m).sum(axis=1)
    return FacetGeometry(sub, W, F, half, centre, bool(full_rank))


def initial_pool(b) -> CutPool:
    """The pool before any cut: the regular facets' rows and those of the breakpoint directions.

    Parameters
    ----------
    b : bound case
        The case bound by :func:`ftsizing.sizing.problem.bind` (``b.auth`` used when set).

    Returns
    -------
    CutPool
    """
    b = _geom(b)
    G, Z, splits = _static_rows(b)
    c = b.geo.xi @ b.u
    lo, hi = required_levels(b, b.geo.xi)
    if not len(Z):
        return CutPool(G, np.concatenate([lo - c, hi + c]), _splits=(G, splits))
    cz = Z @ b.u
    zlo, zhi = required_levels(b, Z)
    return CutPool(G, np.concatenate([lo - c, hi + c, zlo - cz, zhi + cz]), version=1, _splits=(G, splits))


def required_levels(b, directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The requirement on the −ξ and +ξ sides of each facet pair (rows ξ of ``directions``).

    A ball index asks α ρ_ref on both. An index that measures a required set R (its
    record has ``support``) asks α h_R(∓ξ): u0 + αR inside the set is
    ξᵀu0 + α h_R(ξ) ≤ h_Z(ξ) on every facet normal, linear in K as eq 43's rows are.
    """
    support = getattr(b.record, "support", None)
    r = np.full(len(directions), b.required)
    if support is None or not len(directions):
        return r, r
    return r * support(-directions), r * support(directions)


def violated_cuts(b, K_live: np.ndarray, tol: float):
    """Exact degenerate-subset check at K: rows of the violated worst directions, or None.

    A ball index asks d ≥ α ρ_ref of each degenerate subset's least distance
    (``facet_geometry.degenerate_distances``). A set index asks, as its facet rows do,
    ξᵀu0' + α h_R(ξ) ≤ h_Z(ξ) on both sides of every direction of the subset's null
    space (:func:`_set_violations`), and its cuts carry those levels.

    Parameters
    ----------
    b : bound case
        As for :func:`initial_pool`.
    K_live : ndarray
        Sizing factors of the live columns.
    tol : float
        Absolute tolerance on the requirement.

    Returns
    -------
    tuple or None
        (W, F, c) of the violated directions, for :meth:`CutPool.add` (``c`` with
        two columns for a set index); None when none is.
    """
    b = _geom(b)
    if b.degenerate != "min" or b.geo.regular.all():
        return None
    vals, dirs = degenerate_distances(b.geo, b.Bl, b.Bnl, b.u, K_live)
    if getattr(b.record, "support", None) is not None:
        return _set_violations(b, K_live, tol, dirs)
    bad = np.flatnonzero(vals < b.required - tol)
    if bad.size == 0:
        return None
    comp = b.geo.sub.complement[~b.geo.regular][bad]
    W, F = direction_rows(b.geo, b.Bl, b.Bnl, dirs[bad], comp)
    return W, F, dirs[bad] @ b.u


def _circle_directions(b) -> tuple[np.ndarray, np.ndarray]:
    """Per 2-D degenerate subset, its breakpoint directions and the midpoints between them.

    On the null-space circle, h_Z(ξ) − ξᵀu0' is linear between consecutive directions
    where some t_jᵀζ = 0 (t_j a column's projection, :func:`_breakpoint_directions`) and
    −α h_R(ξ) is concave and positively homogeneous (R convex): so is each side's margin
    on an arc, which is then ≥ 0 on the whole arc if it is at both ends and the arc is
    shorter than π. Breakpoints modulo π (the two rows cover ±ξ) with their midpoints
    make every arc shorter than π/2: the check there is exact.

    Returns
    -------
    Z : ndarray (k, n)
        Unit directions.
    owner : ndarray of int (k,)
        Their subset, as a position among the degenerate subsets.
    """
    sub = b.geo.sub
    T = np.einsum("qnk,nj->qkj", sub.N2, np.hstack([b.Bl, b.Bnl]))  # (q2, 2, 2m)
    Z, owner = [], []
    for i in range(len(sub.deg2)):
        t = T[i][:, np.linalg.norm(T[i], axis=0) > 1e-12 * max(np.abs(T[i]).max(initial=0.0), 1e-300)]
        theta = np.sort(np.mod(np.arctan2(-t[0], t[1]), np.pi)) if t.size else np.zeros(1)
        gaps = np.diff(np.append(theta, theta[0] + np.pi))
        angles = np.concatenate([theta, theta + 0.5 * gaps])
        Z.append(sub.N2[i] @ np.vstack([np.cos(angles), np.sin(angles)]))
        owner.append(np.full(angles.size, sub.deg2[i]))
    if not Z:
        return np.zeros((0, b.u.size)), np.zeros(0, dtype=int)
    return np.hstack(Z).T, np.concatenate(owner)


def _set_violations(b, K_live, tol, dirs):
    """:func:`violated_cuts` for a set index: the worst direction per degenerate subset, by margin.

    Directions tried: :func:`_circle_directions` on the 2-D null spaces (exact) and, on
    every subset, the least-distance direction of ``degenerate_distances`` (the only one
    on null spaces of three dimensions or more). The margins of the two sides are
    (W − F)·K + ξᵀu0' − α h_R(−ξ) and (W + F)·K − ξᵀu0' − α h_R(ξ), the rows of
    :func:`required_levels` minus their levels.
    """
    Zc, owner = _circle_directions(b)
    Z = np.vstack([Zc, dirs])
    owner = np.concatenate([owner, np.arange(len(dirs))])
    comp = b.geo.sub.complement[~b.geo.regular][owner]
    W, F = direction_rows(b.geo, b.Bl, b.Bnl, Z, comp)
    c = Z @ b.u
    lo, hi = required_levels(b, Z)
    margin = np.minimum((W - F) @ K_live - (lo - c), (W + F) @ K_live - (hi + c))
    worst = np.full(len(dirs), np.inf)
    np.minimum.at(worst, owner, margin)
    pick = np.flatnonzero((margin <= worst[owner]) & (margin < -tol))
    pick = pick[np.unique(owner[pick], return_index=True)[1]]  # one direction per subset
    if pick.size == 0:
        return None
    r = b.required
    offsets = np.column_stack([c[pick] + r - lo[pick], c[pick] + hi[pick] - r])
    return W[pick], F[pick], offsets


def authority_infeasibility(b, pool: CutPool, tol: float) -> str | None:
    """A reason when the requirement cannot be met whatever the sizing, else None.

    Parameters
    ----------
    b : bound case
        As for :func:`initial_pool`.
    pool : CutPool
        Its rows.
    tol : float
        Absolute tolerance on the requirement.

    Returns
    -------
    str or None
        Rank below n, or a facet short of the requirement with no resizable effector.
    """
    b = _geom(b)
    if not b.geo.full_rank:
        return (
            f"the live effectors span fewer than {b.u.size} axes: the index is 0 for every K "
            f"(required {b.required:.4g})"
        )
    over = pool.over(b.resize)
    value = over.frozen_sum
    bad = (~over.involved & (value < pool.g - tol)).nonzero()[0]
    if bad.size:
        return (
            f"a facet's distance falls short of the requirement {b.required:.4g} by "
            f"{(pool.g - value)[bad].max():.4g} and none of its effectors may be resized"
        )
    return None


def infeasible_reason(b) -> str:
    """Why no sizing within the caps meets the requirement: the largest reachable index.

    Parameters
    ----------
    b : bound case
        As for :func:`initial_pool`.

    Returns
    -------
    str
        The message, with :func:`~ftsizing.controllability.max_xacai.max_xacai` within the caps.
    """
    b = _geom(b)
    cap = np.where(np.isfinite(b.caps), b.caps, 1e3)
    best = max_xacai(b.Bl, b.Bnl, b.lower, b.upper, b.u, k_cap=cap, frozen=~b.resize, degenerate=b.degenerate)
    within = "within the caps" if np.all(np.isfinite(b.caps)) else "even with K up to 1000 where uncapped"
    return (
        f"no sizing factors {within} reach {b.index.upper()} >= {b.required:.4g}: the largest "
        f"reachable is {best.value:.4g}"
    )


#: Facet subsets C(m, n-1) from which the sizing streams its facets (:func:`solve_streamed`)
#: instead of holding all of them: 377 000 pairs (a 36-fan vehicle on six axes) take
#: about 0.5 GB of rows each time a case is bound.
STREAM_MIN_SUBSETS = 20_000
#: Facets a streamed sizing starts from (the tightest at K = 1) and adds per round.
STREAM_BATCH = 2_000


def streams_facets(b) -> bool:
    """Whether the sizing streams the facets of ``b`` (:func:`solve_streamed`).

    Only from :data:`STREAM_MIN_SUBSETS` subsets, for an index sized on the facet rows
    of its own model (``sizing_models`` None), and when the degenerate subsets do not
    enter (``degenerate='skip'``) or the model has none; otherwise
    :func:`~ftsizing.sizing.problem.size_case` builds the full geometry.

    Parameters
    ----------
    b : bound case
        As bound by :func:`ftsizing.sizing.problem.bind`.

    Returns
    -------
    bool
    """
    n, ml = b.Bl.shape
    if b.record.sizing_models is not None or ml < n or math.comb(ml, n - 1) < STREAM_MIN_SUBSETS:
        return False
    if b.degenerate == "skip":
        return True
    _, regular, _ = facet_distances(b.Bl, b.Bnl, b.lower, b.upper, b.u, rank_tol=RANK_TOL)
    return bool(regular.all())


def solve_streamed(b, solve, mode, lam, eps, tol):
    """Eq 52 against a growing selection of the facets, all of them checked at each solution.

    The facet pairs' distances d_k(K) are streamed over every (n-1)-subset
    (:func:`~ftsizing.controllability.facet_stream.facet_distances`, nothing kept per
    subset but d_k); the pool holds the :data:`STREAM_BATCH` tightest at K = 1, the
    problem is solved on them (a relaxation: fewer rows), and the regular facets found
    below the requirement at its K, with the tightest others, join the selection before
    solving again. The first solution that meets every facet is the optimum of the
    full problem (it is feasible there and optimal on a relaxation); an infeasible
    relaxation proves the full problem infeasible.

    Parameters
    ----------
    b : bound case
        As bound by :func:`ftsizing.sizing.problem.bind`, ``geo`` not needed.
    solve : callable
        ``solve(b, mode, lam, eps, tol)`` (:func:`~ftsizing.sizing.exact.solve_exact` or
        :func:`~ftsizing.sizing.sign_bnb.solve_exact_bnb`).
    mode : str
    lam, eps : float
        As :func:`~ftsizing.sizing.problem.size_case`.
    tol : float
        Absolute tolerance on the requirement.

    Returns
    -------
    tuple
        ``(solution, status, reason, stats)`` as ``solve``'s, the stats summed over rounds.
    """
    d, regular, full_rank = facet_distances(b.Bl, b.Bnl, b.lower, b.upper, b.u, rank_tol=RANK_TOL)
    chosen = tightest_facets(d, regular, np.zeros(0, np.int64))
    total = {"patterns": 0, "qp_solves": 0, "cuts": 0}
    for _ in range(MAX_ROUNDS):
        geo = selected_geometry(b.Bl, b.Bnl, b.lower, b.upper, chosen, full_rank)
        sol, status, reason, stats = solve(replace(b, geo=geo), mode, lam, eps, tol)
        total = {k: total[k] + stats.get(k, 0) for k in total}
        if sol is None:
            return sol, status, reason, total
        d, _, _ = facet_distances(b.Bl * sol.K, b.Bnl * sol.K, b.lower, b.upper, b.u, rank_tol=RANK_TOL)
        short = np.flatnonzero(regular & (d < b.required - tol))
        short = short[~np.isin(short, chosen)]
        if short.size == 0:
            return sol, status, reason, total
        chosen = np.union1d(chosen, np.concatenate([short, tightest_facets(d, regular, chosen)]))
    return None, "failed", f"facet selection did not converge in {MAX_ROUNDS} rounds", total


def tightest_facets(d, regular, chosen) -> np.ndarray:
    """Positions of the :data:`STREAM_BATCH` regular facets of least distance not in ``chosen``.

    Parameters
    ----------
    d : ndarray
        Facet distances in lexicographic subset order (NaN where degenerate).
    regular : ndarray of bool
        Which subsets are regular.
    chosen : ndarray of int
        Positions already selected.

    Returns
    -------
    ndarray of int64
        Sorted positions.
    """
    score = np.where(regular, d, np.inf)
    score[chosen] = np.inf
    k = min(STREAM_BATCH, int(np.isfinite(score).sum()))
    if k == 0:
        return np.zeros(0, np.int64)
    return np.sort(np.argpartition(score, k - 1)[:k]).astype(np.int64)
