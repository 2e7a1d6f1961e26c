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

The geometry that depends on neither u0 nor the sizing factors (W, F and the
degenerate subsets' minima) is :mod:`~ftsizing.controllability.facet_geometry`; the
maximum over sizing factors is :mod:`~ftsizing.controllability.max_xacai`; the rank
tests are :mod:`~ftsizing.controllability.rank`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability import _numba_cache
from ftsizing.controllability.facet_geometry import (
    FacetGeometry,
    degenerate_distances,
    facet_geometry,
    generator_scale,
)
from ftsizing.controllability.facets import RANK_TOL, subsets
from ftsizing.controllability.geometry import leibniz_tables
from ftsizing.io.checks import as_matrix, as_vector
from ftsizing.io.errors import InputError

__all__ = [
    "AuthorityIndex",
    "acai",
    "balanced_problem",
    "check_problem",
    "index_from_geometry",
    "kernel_tables",
    "xacai",
    "xacai_compiled",
    "xacai_streamed",
]

#: Relative tolerance (to the largest generator) under which an index is reported as 0.
ZERO_TOL = 1e-9


# ------------------------------------------------------------------ validation
def check_problem(Bl, Bnl, lower, upper, u0, *, values: bool = True):
    """The problem of eq 43 as float arrays of matching shapes, or an :class:`InputError`.

    Parameters
    ----------
    Bl : array_like, shape (n, m)
        Linear effectiveness; n ≥ 2 axes and m ≥ n - 1 effectors.
    Bnl : array_like, shape (n, m), or None
        Even-term effectiveness (None: zeros).
    lower, upper : array_like, shape (m,)
        Input limits, lower ≤ upper.
    u0 : array_like, shape (n,)
        The effort to hold.
    values : bool, optional
        False leaves the finiteness and limit-order checks to the caller (the
        compiled kernel does them).

    Returns
    -------
    tuple of ndarray
        (Bl, Bnl, lower, upper, u0).
    """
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
    environment, then cached); for more axes from the streamed facet pass
    (:func:`xacai_streamed`, :mod:`ftsizing.controllability.facet_stream`), which holds
    one distance per subset. The array code of this module computes the same
    distances, subset by subset, to 1e-10 of the generator scale
    (tests/test_xacai_kernel.py, tests/test_facet_stream.py); it answers for null spaces
    of dimension ≥ 3 that may bind, and gives ``max_xacai`` and sizing their
    K-independent geometry.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 38-43 (the XACAI), then eq 31 (the minimum over the
    subsets); Du et al. 2015 for the ACAI it extends (eq 23-31).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> ref = veh.without(["tau1", "tau2", "tau3", "tau4"])  # the paper's reference effectors
    >>> round(fts.xacai(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value, 3)  # Table 5's rho_ref
    1.765
    """
    if degenerate not in ("min", "skip"):
        raise InputError(f"expected 'min' or 'skip', got {degenerate!r}", field="degenerate")
    problem = check_problem(Bl, Bnl, lower, upper, u0, values=False)
    balanced, s = balanced_problem(*problem)
    if problem[0].shape[0] <= 5:
        index = xacai_compiled(*balanced, skip=degenerate == "skip", scale=s)
        if index is not None:
            return index
    check_problem(*problem)  # names a NaN, an inf or reversed limits as the user wrote them
    if problem[0].shape[0] > 5:
        index = xacai_streamed(*balanced, degenerate=degenerate, scale=s)
        if index is not None:
            return index
    index = _xacai_arrays(*balanced, degenerate=degenerate)
    return replace(index, value=index.value * s, distances=index.distances * s)


def balanced_problem(Bl, Bnl, lower, upper, u0):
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

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness.
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.

    Returns
    -------
    problem : tuple of ndarray
        The balanced (Bl, Bnl, lower, upper, u0).
    s : float
        The effort scale, a power of two.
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


def xacai_compiled(Bl, Bnl, lower, upper, u0, *, skip: bool, scale: float = 1.0) -> AuthorityIndex | None:
    """:func:`xacai` by the compiled pass of :mod:`ftsizing.controllability.kernel` (n ≤ 5).

    None when the kernel hands back: a non-finite value or reversed limits (the
    caller's checks name them), or a null space of dimension ≥ 3. The index and
    distances are multiplied by ``scale`` (the effort scale of :func:`balanced_problem`).

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness, n ≤ 5.
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.
    skip : bool
        Drop the degenerate subsets (``degenerate='skip'`` of :func:`xacai`).
    scale : float, optional
        Multiplies the index and the distances.

    Returns
    -------
    AuthorityIndex or None
    """
    kernel = _compiled_xacai()
    n, m = Bl.shape
    S, R, coef, comp = kernel_tables(n, m)
    status, value, k, full_rank, d, regular = kernel.xacai_kernel(
        *map(np.ascontiguousarray, (Bl, Bnl, lower, upper, u0)), S, R, coef, comp, skip, RANK_TOL, ZERO_TOL
    )
    if status != kernel.OK:
        return None
    return AuthorityIndex(value * scale, tuple(S[k].tolist()), d * scale, S, ~regular, full_rank)


_kernel = None


@lru_cache(maxsize=32)
def kernel_tables(n: int, m: int):
    """The (n-1)-subsets and the Leibniz tables (component as an index) the kernel reads.

    Returns (S, R, coef, comp), shared (cached, read-only) by every caller of
    :func:`~ftsizing.controllability.kernel.xacai_kernel`.

    No tables (None) for n = 4: the kernel's written-out n = 4 pass, compiled without
    the general-n code (see :mod:`ftsizing.controllability.kernel`).
    """
    S = subsets(m, n - 1)[0]
    if n == 4:
        return S, None, None, None
    R, coef, onehot = leibniz_tables(n)
    return S, R, coef, np.argmax(onehot, axis=1)


def xacai_streamed(
    Bl, Bnl, lower, upper, u0, *, degenerate: str, scale: float = 1.0
) -> AuthorityIndex | None:
    """:func:`xacai` by the streamed facet pass of :mod:`ftsizing.controllability.facet_stream` (any n).

    Memory is one distance and one flag per subset, never the (p, m) tables of the
    array code. Degenerate subsets are left out where
    :func:`~ftsizing.controllability.facet_stream.degenerate_cannot_bind` proves they
    cannot set the index (always with ``degenerate='skip'``; with ``'min'`` when there
    are no even terms and u0 is inside); their distances are then NaN. Otherwise
    None: the caller uses the array code, which minimises over their null spaces.

    Parameters
    ----------
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness (checked, finite).
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.
    degenerate : {'min', 'skip'}
        As in :func:`xacai`.
    scale : float, optional
        Multiplies the index and the distances.

    Returns
    -------
    AuthorityIndex or None
    """
    from ftsizing.controllability.facet_stream import (
        degenerate_cannot_bind,
        facet_distances,
        lexicographic_subsets,
    )

    n, m = Bl.shape
    d, regular, full_rank = facet_distances(Bl, Bnl, lower, upper, u0, rank_tol=RANK_TOL)
    if degenerate == "min" and not degenerate_cannot_bind(Bnl, d, regular, full_rank):
        return None
    S = lexicographic_subsets(m, n - 1)
    if not full_rank or not regular.any():
        k = int(np.nanargmin(np.abs(d))) if regular.any() else 0
        return AuthorityIndex(0.0, tuple(S[k].tolist()), d * scale, S, ~regular, full_rank)
    value, k = _signed_index(d, generator_scale(Bl, Bnl, lower, upper))
    return AuthorityIndex(value * scale, tuple(S[k].tolist()), d * scale, S, ~regular, True)


def _xacai_arrays(Bl, Bnl, lower, upper, u0, *, degenerate: str = "min") -> AuthorityIndex:
    """:func:`xacai` by the array code (:func:`facet_geometry`): the kernel's reference and fallback."""
    geo = facet_geometry(Bl, Bnl, lower, upper)
    return index_from_geometry(geo, Bl, Bnl, lower, upper, u0, np.ones(Bl.shape[1]), degenerate)


def index_from_geometry(
    geo: FacetGeometry, Bl, Bnl, lower, upper, u0, K, degenerate: str = "min"
) -> AuthorityIndex:
    """The XACAI at sizing factors K from the problem's facet geometry (eq 43, Du's sign rule).

    d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0| on the regular subsets, the sphere minimum on
    the degenerate ones (``degenerate='min'``); 0 when the effectiveness has rank < n.

    Parameters
    ----------
    geo : FacetGeometry
        :func:`~ftsizing.controllability.facet_geometry.facet_geometry` of (Bl, Bnl, lower, upper).
    Bl, Bnl : ndarray, shape (n, m)
        Linear and even-term effectiveness (unsized).
    lower, upper : ndarray, shape (m,)
        Input limits.
    u0 : ndarray, shape (n,)
        The effort to hold.
    K : ndarray, shape (m,)
        Sizing factors.
    degenerate : {'min', 'skip'}
        As in :func:`xacai`.

    Returns
    -------
    AuthorityIndex
    """
    p = geo.subsets.shape[0]
    d = np.full(p, np.nan)
    d[geo.regular] = geo.W @ K - np.abs(geo.F @ K - geo.xi @ u0)
    if degenerate == "min" and (~geo.regular).any():
        d[~geo.regular] = degenerate_distances(geo, Bl, Bnl, u0, K)[0]
    if not geo.full_rank or np.all(np.isnan(d)):
        k = int(np.nanargmin(np.abs(d))) if not np.all(np.isnan(d)) else 0
        return AuthorityIndex(
            0.0, tuple(int(i) for i in geo.subsets[k]), d, geo.subsets, ~geo.regular, geo.full_rank
        )
    value, k = _signed_index(d, generator_scale(Bl * K, Bnl * K, lower, upper))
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

    Examples
    --------
    >>> import ftsizing as fts
    >>> B = [[1.0, 0.0], [0.0, 1.0]]  # two effectors, two axes
    >>> fts.acai(B, [-1, -1], [1, 1], [0.5, 0.0]).value  # u0 half-way to the X face
    0.5
    """
    B = as_matrix(B, "B")
    return xacai(B, np.zeros_like(B), lower, upper, u0, degenerate=degenerate)
