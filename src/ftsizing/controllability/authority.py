"""Control authority: ACAI (Du et al. 2015), XACAI (sizing paper §IV.C), rank test.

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

Conventions that reproduce the sizing paper (see DESIGN.md):

* subsets whose columns do not span n-1 dimensions (parallel ailerons, twin
  elevators) are kept: their normal is any unit vector of a null space of
  dimension ≥ 2, and d is taken as its minimum over that sphere (exact);
* Du's sign rule: if any d_k < 0 the index is −min |d_k|;
* an effectiveness matrix of rank < n has no interior: the index is 0.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from ftsizing.controllability import _numba_cache
from ftsizing.controllability._lp import INF, solve_lp
from ftsizing.controllability.facets import (
    RANK_TOL,
    SubsetGeometry,
    _leibniz,
    sphere_min,
    subset_geometry,
    subsets,
)
from ftsizing.io.checks import as_matrix, as_vector
from ftsizing.io.errors import InputError

__all__ = [
    "AuthorityIndex",
    "MaxAuthority",
    "RankTest",
    "acai",
    "ctrb",
    "kalman_rank",
    "max_xacai",
    "pbh_rank",
    "xacai",
]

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
        raise InputError(f"reversed limits for column {i}: lower {lower[i]:g} > upper {upper[i]:g}",
                         field="lower/upper")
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
    A[:, :m], A[:, m:2 * m] = Bl, Bnl
    KK = np.concatenate([K, K])
    A[:, 2 * m] = A[:, :2 * m] @ (KK * geo.centre) - u0  # c = F_c(K) - u0
    comp = sub.complement[~sub.regular]  # (q, m)
    w = np.empty((comp.shape[0], 2 * m + 1))
    w[:, :m], w[:, m:2 * m], w[:, 2 * m] = comp * (K * geo.half[:m]), comp * (K * geo.half[m:]), -1.0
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
    lengths = (np.linalg.norm(Bl, axis=0) * (upper - lower)
               + np.linalg.norm(Bnl, axis=0) * (ahi - alo))
    return float(max(lengths.max(initial=0.0), 1e-300))


def xacai(Bl, Bnl, lower, upper, u0, *, degenerate: str = "min") -> AuthorityIndex:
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


def _xacai_compiled(Bl, Bnl, lower, upper, u0, *, skip: bool, scale: float = 1.0
                    ) -> AuthorityIndex | None:
    """:func:`xacai` by the compiled pass of :mod:`ftsizing.controllability.kernel` (n ≤ 5).

    None when the kernel hands back: a non-finite value or reversed limits (the
    caller's checks name them), or a null space of dimension ≥ 3. The index and
    distances are multiplied by ``scale`` (the effort scale of :func:`_balanced`).
    """
    kernel = _compiled_xacai()
    n, m = Bl.shape
    S, R, coef, comp = _kernel_tables(n, m)
    status, value, k, full_rank, d, regular = kernel.xacai_kernel(
        *map(np.ascontiguousarray, (Bl, Bnl, lower, upper, u0)), S, R, coef, comp, skip,
        RANK_TOL, ZERO_TOL)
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
    R, coef, onehot = _leibniz(n)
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
        return AuthorityIndex(0.0, tuple(int(i) for i in geo.subsets[k]), d, geo.subsets,
                              ~geo.regular, geo.full_rank)
    value, k = _signed_index(d, _generator_scale(Bl * K, Bnl * K, lower, upper))
    return AuthorityIndex(value, tuple(int(i) for i in geo.subsets[k]), d, geo.subsets,
                          ~geo.regular, True)


def acai(B, lower, upper, u0, *, degenerate: str = "min") -> AuthorityIndex:
    """Available control authority index of Du et al. (2015), eq 23-31.

    The XACAI with no even terms; see :func:`xacai` for the parameters.
    """
    B = as_matrix(B, "B")
    return xacai(B, np.zeros_like(B), lower, upper, u0, degenerate=degenerate)


# ------------------------------------------------------- best index over sizing
@dataclass(frozen=True)
class MaxAuthority:
    """Result of :func:`max_xacai`.

    Attributes
    ----------
    value : float
        max over K of min_k d_k(K); equals the largest reachable XACAI when ≥ 0.
    K : ndarray
        A maximiser (sizing factors).
    iterations : int
        LP solves (cutting planes for degenerate subsets).
    status : str
        ``'optimal'`` or the LP's failure message.
    """

    value: float
    K: np.ndarray
    iterations: int
    status: str


def max_xacai(Bl, Bnl, lower, upper, u0, *, k_cap=3.0, frozen=None, degenerate: str = "min",
              tol: float = 1e-9, max_iter: int = 100) -> MaxAuthority:
    """Largest XACAI reachable by resizing: max over 1 ≤ K ≤ k_cap of XACAI(Bl K, Bnl K).

    Scaling a column does not change its span, so the facet normals ξ_k do not
    depend on K and each d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0| is concave piecewise
    linear: the maximum of t subject to t ≤ d_k(K) is a linear programme in
    (K, t), two inequalities per subset. A degenerate subset is a semi-infinite
    family over its null-space sphere: its worst direction at the current K is
    added as a cut and the LP solved again until no cut is violated by more than
    ``tol`` (relative to the generator scale).

    Where the row binding at K = k_cap cannot grow with any K (all its free
    coefficients ≥ 0) K = k_cap is optimal and no LP is solved (``iterations``
    0; :func:`_optimal_at_cap`).

    Parameters
    ----------
    k_cap : float or array_like, shape (m,)
        Upper bound on each sizing factor.
    frozen : array_like of bool, shape (m,), optional
        Effectors held at K = 1 (failed ones, partners of a failed surface).
    """
    Bl, Bnl, lower, upper, u0 = _check_problem(Bl, Bnl, lower, upper, u0)
    problem, s = _balanced_if_extreme(Bl, Bnl, lower, upper, u0)
    best = _max_xacai(*problem, k_cap=k_cap, frozen=frozen, degenerate=degenerate, tol=tol,
                      max_iter=max_iter)
    return best if s == 1.0 else replace(best, value=best.value * s)


#: Efforts within [2^-10, 2^20] go to the LP as given (digit for digit as ever); others are
#: balanced first: the LP solver's tolerances are absolute (1e-7) and it takes |bounds| >= 1e20
#: as infinite, so efforts of 1e-19 or 1e100 would come back as 0 or NaN.
_ORDINARY = (2.0**-10, 2.0**20)


def _balanced_if_extreme(Bl, Bnl, lower, upper, u0):
    """The problem as given with scale 1 in the ordinary range, else :func:`_balanced`'s.

    The index is homogeneous: XACAI(Bl/b, Bnl/b, b lower/s, b upper/s, u0/s) =
    XACAI(Bl, Bnl, lower, upper, u0)/s column by column, and scaling a column does
    not change the sizing factor K that multiplies it, so max over K scales too.
    The sizes tested are the efforts: each column's largest |B_ij| max(|lower_j|,
    |upper_j|), and |u0|.
    """
    with np.errstate(all="ignore"):
        col = np.maximum(np.abs(Bl).max(axis=0, initial=0.0), np.abs(Bnl).max(axis=0, initial=0.0))
        eff = col * np.maximum(np.abs(lower), np.abs(upper))
        sizes = np.concatenate([eff, np.abs(u0)])
    sizes = sizes[sizes > 0]
    lo, hi = _ORDINARY
    if sizes.size == 0 or (np.all(np.isfinite(sizes)) and sizes.max() >= lo and sizes.max() <= hi):
        return (Bl, Bnl, lower, upper, u0), 1.0
    return _balanced(Bl, Bnl, lower, upper, u0)


def _max_xacai(Bl, Bnl, lower, upper, u0, *, k_cap, frozen, degenerate, tol, max_iter):
    """:func:`max_xacai` of a checked problem (the LP and its cutting planes)."""
    m = Bl.shape[1]
    k_cap = as_vector(k_cap, m, "k_cap")
    if np.any(k_cap < 1):
        raise InputError("sizing-factor caps must be >= 1", field="k_cap")
    frozen = np.zeros(m, bool) if frozen is None else np.asarray(frozen, dtype=bool)
    if frozen.shape != (m,):
        raise InputError(f"expected shape ({m},), got {frozen.shape}", field="frozen")
    geo = _geometry(Bl, Bnl, lower, upper)
    if not geo.full_rank:
        return MaxAuthority(0.0, np.ones(m), 0, "rank deficient")

    scale = _generator_scale(Bl * k_cap, Bnl * k_cap, lower, upper)
    use_deg = degenerate == "min" and (~geo.regular).any()
    at_cap = np.where(frozen, 1.0, k_cap)
    t_cap = _optimal_at_cap(geo, Bl, Bnl, u0, at_cap, frozen | (k_cap == 1), use_deg, scale)
    if t_cap is not None:
        return MaxAuthority(t_cap, at_cap, 0, "optimal")
    return _max_xacai_lp(geo, Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate, use_deg,
                         scale, tol, max_iter)


def _max_xacai_lp(geo, Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate, use_deg, scale,
                  tol, max_iter):
    """The LP in (K, t) with cutting planes for the degenerate subsets (:func:`max_xacai`)."""
    m = Bl.shape[1]
    blocks, rhs = [], []

    def add(W, F, c):  # t <= W·K - s (F·K - c) for s = ±1, rows interleaved (+1, -1) per normal
        W, F, c = np.atleast_2d(W), np.atleast_2d(F), np.atleast_1d(c)
        rows = np.empty((2 * W.shape[0], m + 1))
        rows[0::2, :m], rows[1::2, :m] = -(W - F), -(W + F)
        rows[:, m] = 1.0
        b = np.empty(2 * c.size)
        b[0::2], b[1::2] = c, -c
        blocks.append(rows)
        rhs.append(b)

    if geo.W.shape[0]:
        add(geo.W, geo.F, geo.xi @ u0)
    lo = np.ones(m + 1)
    hi = np.where(frozen, 1.0, k_cap)
    lo[m], hi = -INF, np.append(hi, INF)
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    comp = geo.sub.complement[~geo.regular]
    for it in range(1, max_iter + 1):
        if blocks:
            x, status = solve_lp(cost, np.vstack(blocks), np.concatenate(rhs), lo, hi)
        else:  # no regular subsets yet: bound t by the generator scale until cuts arrive
            x, status = solve_lp(cost, np.zeros((0, m + 1)), np.zeros(0), lo, np.append(hi[:m], scale))
        if x is None:
            return MaxAuthority(np.nan, np.ones(m), it, status)
        K, t = x[:m], x[-1]
        if use_deg:
            vals, dirs = _degenerate_distances(geo, Bl, Bnl, u0, K)
            violated = np.flatnonzero(vals < t - tol * scale)
        if not use_deg or violated.size == 0:
            return MaxAuthority(_reported(t, geo, Bl, Bnl, lower, upper, u0, K, degenerate, scale),
                                K, it, "optimal")
        for j in violated:
            W, F = direction_rows(geo, Bl, Bnl, dirs[j], comp[j])
            add(W, F, dirs[j] @ u0)
    return MaxAuthority(float(t), K, max_iter, "cutting planes did not converge")


#: Rows within this (relative to the generator scale) of the minimum at K = k_cap may certify it.
_CAP_TOL = 1e-12


def _optimal_at_cap(geo, Bl, Bnl, u0, K, fixed, use_deg, scale):
    """min_k d_k(K) at K = k_cap when a linear bound proves it the maximum over K, else None.

    Every facet row r of the LP bounds the index from above everywhere:
    XACAI(K') ≤ ℓ_r(K') = a_r·K' + b_r for all K' (a regular subset's d is the
    smaller of its two rows; a degenerate one's is at most its rows along any fixed
    direction of its null-space sphere, here the minimiser at K). If the row that
    attains t = min_r ℓ_r(K) at K = k_cap has a_r ≥ 0 on every column that is not
    ``fixed`` (frozen, or capped at 1), then ℓ_r(K') ≤ ℓ_r(k_cap) = t on the box:
    t is the maximum, reached at K = k_cap, with no LP. Any row within
    ``_CAP_TOL`` × the generator scale of t serves (ties between mirror facets), so
    t is the maximum to that tolerance, 1000 times tighter than the LP's cuts
    (``tol``). Only positive t (reported as it is, no sign rule) is returned.
    """
    c = geo.xi @ u0
    A = [geo.W - geo.F, geo.W + geo.F]
    b = [c, -c]
    if use_deg:
        _, dirs = _degenerate_distances(geo, Bl, Bnl, u0, K)
        W, F = direction_rows(geo, Bl, Bnl, dirs, geo.sub.complement[~geo.regular])
        cd = dirs @ u0
        A += [W - F, W + F]
        b += [cd, -cd]
    A, b = np.vstack(A), np.concatenate(b)
    if A.shape[0] == 0:
        return None
    values = A @ K + b
    if not np.all(np.isfinite(values)):
        return None
    t = float(values.min())
    if t <= ZERO_TOL * scale:
        return None
    tied = values <= t + _CAP_TOL * scale  # a row within this of t bounds the maximum as well
    if not np.any(np.all(A[np.ix_(tied, ~fixed)] >= 0, axis=1)):
        return None
    return t


def _reported(t, geo, Bl, Bnl, lower, upper, u0, K, degenerate, scale) -> float:
    """The LP optimum min_k d_k(K*) as the index reports it (Du's sign rule when < 0)."""
    if t >= 0:
        return 0.0 if t <= ZERO_TOL * scale else float(t)
    return _index_from_geometry(geo, Bl, Bnl, lower, upper, u0, K, degenerate).value


# -------------------------------------------------------------- rank tests
@dataclass(frozen=True)
class RankTest:
    """Result of :func:`pbh_rank`.

    Attributes
    ----------
    full : bool
        (A, B) controllable: rank [A − λI, B] = n_x at every eigenvalue λ of A.
    margin : float
        min over λ of σ_min([A − λI, B]) / ‖[A B]‖₂ — the distance to losing rank,
        relative; ``full`` is ``margin > tol``.
    rank : int
        The smallest numerical rank of [A − λI, B] over the eigenvalues.
    eigenvalue : complex
        The eigenvalue at which the margin is attained.
    """

    full: bool
    margin: float
    rank: int
    eigenvalue: complex


def pbh_rank(A, B, *, tol: float = 1e-8) -> RankTest:
    """Popov-Belevitch-Hautus controllability test with its margin.

    Kalman's matrix [B AB ... A^{n-1}B] is badly conditioned for the 9-state
    cruise model (σ_min/σ_max ≈ 1e-12), so rank is decided here, at every
    eigenvalue of A, on [A − λI, B]. ``tol`` is relative to ‖[A B]‖₂.
    """
    A = as_matrix(A, "A")
    nx = A.shape[0]
    if A.shape != (nx, nx):
        raise InputError(f"expected a square state matrix, got {A.shape}", field="A")
    B = as_matrix(B, "B") if np.size(B) else np.zeros((nx, 0))
    if B.shape[0] != nx:
        raise InputError(f"expected {nx} rows like A, got {B.shape}", field="B")
    norm = max(np.linalg.norm(np.hstack([A, B]), 2), 1e-300)
    lams = np.linalg.eigvals(A)
    if lams.size == 0:
        return RankTest(True, float(np.inf), nx, 0j)
    M = np.empty((lams.size, nx, nx + B.shape[1]), dtype=np.result_type(lams, A, B))
    M[:, :, :nx] = A - lams[:, None, None] * np.eye(nx)  # [A − λI, B] at every eigenvalue at once
    M[:, :, nx:] = B
    s = np.linalg.svd(M, compute_uv=False) / norm  # (eigenvalues, min(nx, nx + m))
    smin = s[:, nx - 1] if s.shape[1] >= nx else np.zeros(lams.size)
    k = int(np.argmin(smin))  # the first of equal minima, as the loop over eigenvalues took
    rank = int(np.sum(s[k] > tol))
    return RankTest(bool(smin[k] > tol), float(smin[k]), rank, complex(lams[k]))


def ctrb(A, B) -> np.ndarray:
    """Kalman controllability matrix [B, AB, ..., A^{n-1}B] (matrix powers, not element-wise)."""
    A = as_matrix(A, "A")
    if A.shape[0] != A.shape[1]:
        raise InputError(f"expected a square state matrix, got {A.shape}", field="A")
    B = as_matrix(np.reshape(B, (A.shape[0], -1)) if np.size(B) % A.shape[0] == 0 else B, "B")
    if B.shape[0] != A.shape[0]:
        raise InputError(f"expected {A.shape[0]} rows like A, got {B.shape}", field="B")
    blocks = [B]
    for _ in range(A.shape[0] - 1):
        blocks.append(A @ blocks[-1])
    return np.hstack(blocks)


def kalman_rank(A, B, *, tol: float | None = None) -> tuple[int, float]:
    """Numerical rank of the Kalman matrix and its σ_min/σ_max (for cross-checks)."""
    C = ctrb(A, B)
    s = np.linalg.svd(C, compute_uv=False)
    tol = s[0] * max(C.shape) * np.finfo(float).eps if tol is None else tol * s[0]
    return int(np.sum(s > tol)), float(s[min(len(s), np.shape(A)[0]) - 1] / s[0])
