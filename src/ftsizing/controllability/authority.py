"""Control authority: ACAI (Du et al. 2015) and XACAI (sizing paper §IV.C).

The available control authority index of Du et al. is the signed radius of the
largest ball about the nominal effort ``u0`` inside (or outside) the attainable
set Ω = {B f : f_min ≤ f ≤ f_max} (eq 23). Ω is a zonotope; its boundary is made
of hyperplane segments parallel to (n-1)-subsets of B's columns, and the
distance from ``u0`` to the pair of segments with normal ξ_k is (eq 30)

    d_k = ½ |ξ_kᵀ B₂,k| Δ_k − |ξ_kᵀ (F_c − u0)|.

The extended index (XACAI, eq 43) splits the effectiveness into linear and even
("drag", |δ|) parts, ``u = Bl δ + Bnl |δ|`` (eq 40), takes the normals from the
linearised matrix ``Bl + Bnl`` (eq 38-39) and measures each part with its own
range: δ ∈ [δ_min, δ_max] and |δ| ∈ [|δ|_min, |δ|_max].

Conventions that reproduce the sizing paper (README.md lists them too):

* subsets whose columns do not span n-1 dimensions (parallel ailerons, twin
  elevators) are kept: their normal is any unit vector of a null space of
  dimension ≥ 2, and d is taken as its minimum over that sphere (exact);
* Du's sign rule: if any d_k < 0 the index is −min |d_k|;
* an effectiveness matrix of rank < n has no interior: the index is 0.

Its maximum over sizing factors is :mod:`~ftsizing.controllability.max_xacai`; the rank
tests are :mod:`~ftsizing.controllability.rank`.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability import _numba_cache
from ftsizing.controllability.facets import (
    RANK_TOL,
    SubsetGeometry,
    sphere_min,
    subset_geometry,
    subsets,
)
from ftsizing.controllability.geometry import leibniz_tables
from ftsizing.io.checks import as_matrix, as_vector
from ftsizing.io.errors import InputError

__all__ = ["AuthorityIndex", "acai", "xacai"]

#: Relative tolerance (to the largest generator) under which an index is reported as 0.
ZERO_TOL = 1e-9


# ------------------------------------------------------------------ validation
def _check_problem(Bl, Bnl, lower, upper, u0, *, values: bool = True):
    """The problem as float arrays of matching shapes; ``values=False`` leaves the
    finiteness and limit-order checks to the caller (the compiled kernel does them)."""
    Bl = as_matrix(Bl, "Bl", finite=values)
    n, m = Bl.shape
    Bnl = np.zeros_like(Bl) if Bnl is None else as_matrix(Bnl, "Bnl", finite=values)
    if Bnl.shape != Bl.shape:
        raise InputError(f"expected shape {Bl.shape} like Bl, got {Bnl.shape}", field="Bnl")
    lower = as_vector(lower, m, "lower", finite=values)
    upper = as_vector(upper, m, "upper", finite=values)
    bad = np.flatnonzero(lower > upper) if values else ()
    if len(bad):
        i = bad[0]
        raise InputError(
            f"reversed limits for column {i}: lower {lower[i]:g} > upper {upper[i]:g}", field="lower/upper"
        )
    u0 = as_vector(u0, n, "u0", finite=values)
    if n < 2 or m < n - 1:
        raise InputError(f"need n >= 2 axes and m >= n - 1 effectors, got n={n}, m={m}", field="B")
    return Bl, Bnl, lower, upper, u0


def abs_range(lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Range of |δ| for δ ∈ [lower, upper] (the even inputs of eq 43)."""
    straddle = (lower <= 0) & (upper >= 0)
    lo = np.where(straddle, 0.0, np.minimum(np.abs(lower), np.abs(upper)))
    hi = np.maximum(np.abs(lower), np.abs(upper))
    return lo, hi


# ---------------------------------------------------------------- geometry core
@dataclass(frozen=True)
class _Geometry:
    """Everything about the index that depends on neither u0 nor the sizing factors.

    For the regular subsets, ``W`` (p_reg, m) holds the per-column half-widths
    ½(|ξᵀbl|Δ + |ξᵀbnl|Δ_nl), zero on the subset's own columns (eq 43), and ``F``
    (p_reg, m) the per-column parts of ξᵀF_c, so that for sizing factors K
    d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0|.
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


def _geometry(Bl, Bnl, lower, upper) -> _Geometry:
    """The K- and u0-independent geometry, kept for the last few problems (exact reuse).

    The MDAO loop asks for the same failed system twice per pass (max XACAI and
    the sizing allocation); the key is the arrays' bytes, so only identical inputs
    share a result, whose arrays are read-only.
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


def _build_geometry(Bl, Bnl, lower, upper) -> _Geometry:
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
    return _Geometry(sub, W, F, half, centre, full_rank)


def direction_rows(geo, Bl, Bnl, Z, comp):
    """(W, F) of facet pairs with unit normals Z (rows), own columns excluded by ``comp``.

    d(K) = W·K − |F·K − Zᵀu0| is then the distance of eq 43 along Z for sizing factors K.
    """
    m = Bl.shape[1]
    W = (np.abs(Z @ Bl) * geo.half[:m] + np.abs(Z @ Bnl) * geo.half[m:]) * comp
    F = (Z @ Bl) * geo.centre[:m] + (Z @ Bnl) * geo.centre[m:]
    return W, F


def _degenerate_distances(geo, Bl, Bnl, u0, K):
    """d of each degenerate subset (its minimum over the null-space sphere) and the minimiser.

    h(ξ) = Σ_{i∉S} K_i (½Δ_i |bl_iᵀξ| + ½Δnl_i |bnl_iᵀξ|) − |(F_c(K) − u0)ᵀξ|.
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


# ------------------------------------------------------------------ the indices
@dataclass(frozen=True)
class AuthorityIndex:
    """Result of :func:`acai` / :func:`xacai`.

    Attributes
    ----------
    value : float
        The index (Du's sign rule; 0 within ``ZERO_TOL``).
    binding : tuple of int
        Columns of the subset that sets it.
    distances : ndarray
        d_k of every (n-1)-subset, in ``subsets`` order (NaN for skipped ones).
    subsets : ndarray
        All (n-1)-subsets, shape (p, n-1).
    degenerate : ndarray of bool
        Which subsets are rank deficient.
    full_rank : bool
        Whether the linearised effectiveness spans all n axes.
    """

    value: float
    binding: tuple[int, ...]
    distances: np.ndarray
    subsets: np.ndarray
    degenerate: np.ndarray
    full_rank: bool

    def __float__(self) -> float:
        return self.value


def _signed_index(d: np.ndarray, scale: float) -> tuple[float, int]:
    """Du's sign rule over the distances ``d`` (NaN entries ignored)."""
    if np.nanmin(d) >= 0:
        k = int(np.nanargmin(d))
        value = float(d[k])
    else:
        k = int(np.nanargmin(np.abs(d)))
        value = -float(abs(d[k]))
    if abs(value) <= ZERO_TOL * scale:
        value = 0.0
    return value, k


def _generator_scale(Bl, Bnl, lower, upper) -> float:
    alo, ahi = abs_range(lower, upper)
    lengths = np.linalg.norm(Bl, axis=0) * (upper - lower) + np.linalg.norm(Bnl, axis=0) * (ahi - alo)
    return float(max(lengths.max(initial=0.0), 1e-300))


def xacai(
    Bl: ArrayLike,
    Bnl: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    u0: ArrayLike,
    *,
    degenerate: str = "min",
) -> AuthorityIndex:
    """Extended available control authority index (sizing paper, eq 38-43).

    Parameters
    ----------
    Bl, Bnl : array_like, shape (n, m)
        Linear and even-term effectiveness, ``u = Bl δ + Bnl |δ|`` (eq 40).
    lower, upper : array_like, shape (m,)
        Input limits.
    u0 : array_like, shape (n,)
        The effort to hold (eq 16's u0' under failures).
    degenerate : {'min', 'skip'}
        ``'min'`` (default) keeps subsets whose columns span fewer than n-1
        dimensions and takes their d as the minimum over the unit sphere of their
        null space. This is what the sizing paper's numbers need: on its
        fixed-wing reference the binding subset is {ρ1, ρ2, τp} (parallel
        ailerons), and skipping degenerate subsets gives 2.44 instead of the
        paper's 1.76. ``'skip'`` drops them: that is the true distance to the
        boundary of the zonotope of ``[Bl Bnl]`` only when the regular subsets
        already cover every facet normal.

        Either way the index is **discontinuous where columns become parallel**.
        On the sizing paper's reference set (the hybrid without its VTOL rotors),
        multiplying ρ2's even N derivative by (1 + ε) gives (computed in
        tests/test_exact_index.py)::

            ε                      0         1e-9      1e-8 ... 1e-1
            xacai (min)            1.765339  1.765339  2.207761
            xacai (skip)           2.436700  2.436700  2.436700
            exact_index            1.883802  1.883802  1.883802

        :func:`ftsizing.controllability.exact_index.exact_index`, the radius of the
        largest ball in eq 33's true attainable set (the union of the branch
        zonotopes), does not jump, and is what a gradient-based optimiser should
        constrain: XACAI is 6 % under it at exact symmetry and 17 % over it (the
        unsafe side) for any asymmetry from 1e-8 on. XACAI stays as the paper
        defines it, for reproducing the paper.

    Returns
    -------
    AuthorityIndex

    Notes
    -----
    For n ≤ 5 axes the index comes from one compiled pass over the subsets
    (:mod:`ftsizing.controllability.kernel`, numba; compiled on the first call in a fresh
    environment, then cached). The array code of this module computes the same
    distances, subset by subset, to 1e-10 of the generator scale
    (tests/test_xacai_kernel.py); it answers for more axes and for null spaces of
    dimension ≥ 3, and gives ``max_xacai`` and sizing their K-independent geometry.
    """
    if degenerate not in ("min", "skip"):
        raise InputError(f"expected 'min' or 'skip', got {degenerate!r}", field="degenerate")
    problem = _check_problem(Bl, Bnl, lower, upper, u0, values=False)
    balanced, s = _balanced(*problem)
    if problem[0].shape[0] <= 5:
        index = _xacai_compiled(*balanced, skip=degenerate == "skip", scale=s)
        if index is not None:
            return index
    _check_problem(*problem)  # names a NaN, an inf or reversed limits as the user wrote them
    index = _xacai_arrays(*balanced, degenerate=degenerate)
    return replace(index, value=index.value * s, distances=index.distances * s)


def _balanced(Bl, Bnl, lower, upper, u0):
    """The problem scaled by powers of two to numbers of order one, and the effort scale s.

    Column j is divided by b_j ≈ its largest derivative and its limits multiplied by
    b_j (its efforts B_j δ_j are unchanged); then the limits and u0 are divided by s ≈
    the largest effort, so that every effort is divided by s. Powers of two scale
    floating-point numbers exactly, so s times the index of the balanced problem is
    the index of the given one, digit for digit, while the generalised cross
    products of n - 1 columns neither overflow nor underflow for any finite input:
    the index is scale-invariant over the whole floating-point range. (Compiled:
    :func:`ftsizing.controllability.kernel.balance`; 0, inf and NaN scale by 1 and are
    left to the checks.)
    """
    *balanced, s = _compiled().balance(*map(np.ascontiguousarray, (Bl, Bnl, lower, upper, u0)))
    return tuple(balanced), float(s)


def _compiled():
    """The compiled kernels' module: numba is imported on first use, not with the package."""
    global _kernel
    if _kernel is None:
        from ftsizing.controllability import kernel as _kernel
    return _kernel


def _compiled_xacai():
    """:func:`_compiled`, once a compile of ``xacai_kernel`` started in the background is done.

    :mod:`ftsizing.controllability.precompile` may compile ``xacai_kernel`` in a forked
    process (``balance``, small, is left to this one, which compiles it meanwhile);
    waiting for it means loading the kernel from the cache it wrote instead of
    compiling it a second time. Before waiting, this process compiles the circle
    kernel that ``max_xacai`` uses next (:mod:`~ftsizing.controllability.circle_kernel`).
    Nothing to wait for: returns at once.
    """
    if _numba_cache.background_compile_pending():
        from ftsizing.controllability.circle_kernel import compile_kernel

        compile_kernel()
    _numba_cache.wait_for_background_compile()
    return _compiled()


def _xacai_compiled(Bl, Bnl, lower, upper, u0, *, skip: bool, scale: float = 1.0) -> AuthorityIndex | None:
    """:func:`xacai` by the compiled pass of :mod:`ftsizing.controllability.kernel` (n ≤ 5).

    None when the kernel hands back: a non-finite value or reversed limits (the
    caller's checks name them), or a null space of dimension ≥ 3. The index and
    distances are multiplied by ``scale`` (the effort scale of :func:`_balanced`).
    """
    kernel = _compiled_xacai()
    n, m = Bl.shape
    S, R, coef, comp = _kernel_tables(n, m)
    status, value, k, full_rank, d, regular = kernel.xacai_kernel(
        *map(np.ascontiguousarray, (Bl, Bnl, lower, upper, u0)), S, R, coef, comp, skip, RANK_TOL, ZERO_TOL
    )
    if status != kernel.OK:
        return None
    return AuthorityIndex(value * scale, tuple(S[k].tolist()), d * scale, S, ~regular, full_rank)


_kernel = None


@lru_cache(maxsize=32)
def _kernel_tables(n: int, m: int):
    """The (n-1)-subsets and the Leibniz tables (component as an index) the kernel reads.

    No tables (None) for n = 4: the kernel's written-out n = 4 pass, compiled without
    the general-n code (see :mod:`ftsizing.controllability.kernel`).
    """
    S = subsets(m, n - 1)[0]
    if n == 4:
        return S, None, None, None
    R, coef, onehot = leibniz_tables(n)
    return S, R, coef, np.argmax(onehot, axis=1)


def _xacai_arrays(Bl, Bnl, lower, upper, u0, *, degenerate: str = "min") -> AuthorityIndex:
    """:func:`xacai` by the array code (:func:`_geometry`): the kernel's reference and fallback."""
    geo = _geometry(Bl, Bnl, lower, upper)
    return _index_from_geometry(geo, Bl, Bnl, lower, upper, u0, np.ones(Bl.shape[1]), degenerate)


def _index_from_geometry(geo, Bl, Bnl, lower, upper, u0, K, degenerate="min") -> AuthorityIndex:
    p = geo.subsets.shape[0]
    d = np.full(p, np.nan)
    d[geo.regular] = geo.W @ K - np.abs(geo.F @ K - geo.xi @ u0)
    if degenerate == "min" and (~geo.regular).any():
        d[~geo.regular] = _degenerate_distances(geo, Bl, Bnl, u0, K)[0]
    if not geo.full_rank or np.all(np.isnan(d)):
        k = int(np.nanargmin(np.abs(d))) if not np.all(np.isnan(d)) else 0
        return AuthorityIndex(
            0.0, tuple(int(i) for i in geo.subsets[k]), d, geo.subsets, ~geo.regular, geo.full_rank
        )
    value, k = _signed_index(d, _generator_scale(Bl * K, Bnl * K, lower, upper))
    return AuthorityIndex(value, tuple(int(i) for i in geo.subsets[k]), d, geo.subsets, ~geo.regular, True)


def acai(
    B: ArrayLike, lower: ArrayLike, upper: ArrayLike, u0: ArrayLike, *, degenerate: str = "min"
) -> AuthorityIndex:
    """Available control authority index of Du et al. (2015), eq 23-31.

    The XACAI with no even terms (``Bnl = 0``): the signed distance from u0 to the
    boundary of the zonotope ``{B δ : lower ≤ δ ≤ upper}``, negative when u0 is outside.

    Parameters
    ----------
    B : array_like, shape (n, m)
        Effectiveness (any n ≥ 2, m ≥ n - 1).
    lower, upper : array_like, shape (m,)
        Input limits.
    u0 : array_like, shape (n,)
        The effort to hold.
    degenerate : {'min', 'skip'}
        Rank-deficient (n-1)-subsets kept with their exact minimum, or dropped; see
        :func:`xacai`.

    Returns
    -------
    AuthorityIndex

    References
    ----------
    .. [1] G.-X. Du, Q. Quan, B. Yang, K.-Y. Cai, "Controllability analysis for
       multirotor helicopter rotor degradation and failure", Journal of Guidance,
       Control, and Dynamics 38(5), 978-985, 2015. https://doi.org/10.2514/1.G000731
    """
    B = as_matrix(B, "B")
    return xacai(B, np.zeros_like(B), lower, upper, u0, degenerate=degenerate)
