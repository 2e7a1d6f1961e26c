"""The largest XACAI that resizing can reach: max over 1 ≤ K ≤ k_cap of XACAI(Bl K, Bnl K).

The sizing paper screens the failure cases "with non-restrictive effectiveness
values" (§VI): a case is sized only if some sizing factors within the caps make
it controllable. Scaling a column does not move the facet normals, so every facet
distance is concave piecewise linear in K and the maximum is a linear programme
(:func:`max_xacai`), with cutting planes for the degenerate subsets, unless the
row that binds at K = k_cap proves the caps optimal (:func:`_optimal_at_cap`).
The geometry (normals, per-column parts) is :mod:`~ftsizing.controllability.authority`'s.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability.authority import ZERO_TOL, balanced_problem, check_problem, index_from_geometry
from ftsizing.controllability.facet_geometry import (
    degenerate_distances,
    direction_rows,
    facet_geometry,
    generator_scale,
)
from ftsizing.controllability.lp import INF, solve_lp
from ftsizing.io.checks import as_vector
from ftsizing.io.errors import InputError

__all__ = ["MaxAuthority", "max_xacai"]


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


def max_xacai(
    Bl: ArrayLike,
    Bnl: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    u0: ArrayLike,
    *,
    k_cap: float | ArrayLike = 3.0,
    frozen: ArrayLike | None = None,
    degenerate: str = "min",
    tol: float = 1e-9,
    max_iter: int = 100,
) -> MaxAuthority:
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
    Bl, Bnl : array_like, shape (n, m)
        Linear and even-term effectiveness, ``u = Bl δ + Bnl |δ|`` (eq 40).
    lower, upper : array_like, shape (m,)
        Input limits.
    u0 : array_like, shape (n,)
        The effort to hold (u0' under failures).
    k_cap : float or array_like, shape (m,)
        Upper bound on each sizing factor.
    frozen : array_like of bool, shape (m,), optional
        Effectors held at K = 1 (failed ones, partners of a failed surface).
    degenerate : {'min', 'skip'}
        Rank-deficient subsets, as in :func:`~ftsizing.controllability.authority.xacai`.
    tol : float
        Largest violation of a degenerate subset's cut accepted, relative to the generator scale.
    max_iter : int
        Largest number of LP solves of the cutting-plane loop.

    Returns
    -------
    MaxAuthority
        The largest XACAI, the maximising K and the LP iterations used.

    References
    ----------
    Pollet et al. 2023, the sizing paper: the verdict of Tables 3 and 4 (the largest XACAI, eq 43,
    reachable with the sizing factors of eq 49-50 within K_cap).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> ref = veh.without(["tau1", "tau2", "tau3", "tau4"])
    >>> best = fts.max_xacai(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0, k_cap=2.0)
    >>> round(best.value, 3), best.status
    (2.36, 'optimal')
    """
    Bl, Bnl, lower, upper, u0 = check_problem(Bl, Bnl, lower, upper, u0)
    problem, s = _balanced_if_extreme(Bl, Bnl, lower, upper, u0)
    best = _max_xacai(*problem, k_cap=k_cap, frozen=frozen, degenerate=degenerate, tol=tol, max_iter=max_iter)
    return best if s == 1.0 else replace(best, value=best.value * s)


#: Efforts within [2^-10, 2^20] go to the LP as given (digit for digit as ever); others are
#: balanced first: the LP solver's tolerances are absolute (1e-7) and it takes |bounds| >= 1e20
#: as infinite, so efforts of 1e-19 or 1e100 would come back as 0 or NaN.
_ORDINARY = (2.0**-10, 2.0**20)


def _balanced_if_extreme(Bl, Bnl, lower, upper, u0):
    """The problem as given with scale 1 in the ordinary range, else :func:`balanced_problem`'s.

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
    return balanced_problem(Bl, Bnl, lower, upper, u0)


def _max_xacai(Bl, Bnl, lower, upper, u0, *, k_cap, frozen, degenerate, tol, max_iter):
    """:func:`max_xacai` of a checked problem (the LP and its cutting planes)."""
    m = Bl.shape[1]
    k_cap = as_vector(k_cap, m, "k_cap")
    if np.any(k_cap < 1):
        raise InputError("sizing-factor caps must be >= 1", field="k_cap")
    frozen = np.zeros(m, bool) if frozen is None else np.asarray(frozen, dtype=bool)
    if frozen.shape != (m,):
        raise InputError(f"expected shape ({m},), got {frozen.shape}", field="frozen")
    if Bl.shape[0] > STREAM_MIN_AXES:
        best = _max_xacai_streamed(Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate)
        if best is not None:
            return best
    geo = facet_geometry(Bl, Bnl, lower, upper)
    if not geo.full_rank:
        return MaxAuthority(0.0, np.ones(m), 0, "rank deficient")

    scale = generator_scale(Bl * k_cap, Bnl * k_cap, lower, upper)
    use_deg = degenerate == "min" and (~geo.regular).any()
    at_cap = np.where(frozen, 1.0, k_cap)
    t_cap = _optimal_at_cap(geo, Bl, Bnl, u0, at_cap, frozen | (k_cap == 1), use_deg, scale)
    if t_cap is not None:
        return MaxAuthority(t_cap, at_cap, 0, "optimal")
    return _max_xacai_lp(
        geo, Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate, use_deg, scale, tol, max_iter
    )


def _max_xacai_lp(geo, Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate, use_deg, scale, tol, max_iter):
    """The LP in (K, t) with cutting planes for the degenerate subsets (:func:`max_xacai`)."""
    m = Bl.shape[1]
    blocks, rhs = [], []

    def add(W, F, c):  # t - a·K <= b for each row t <= a·K + b of _facet_rows
        a, b = _facet_rows(W, F, c)
        rows = np.empty((a.shape[0], m + 1))
        rows[:, :m], rows[:, m] = -a, 1.0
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
            vals, dirs = degenerate_distances(geo, Bl, Bnl, u0, K)
            violated = np.flatnonzero(vals < t - tol * scale)
        if not use_deg or violated.size == 0:
            return MaxAuthority(
                _reported(t, geo, Bl, Bnl, lower, upper, u0, K, degenerate, scale), K, it, "optimal"
            )
        for j in violated:
            W, F = direction_rows(geo, Bl, Bnl, dirs[j], comp[j])
            add(W, F, dirs[j] @ u0)
    return MaxAuthority(float(t), K, max_iter, "cutting planes did not converge")


def _facet_rows(W, F, c):
    """Rows (a, b) of t ≤ a·K + b for facet pairs d(K) = W·K − |F·K − c|: both signs, interleaved.

    d(K) is the smaller of (W − F)·K + c and (W + F)·K − c, so t ≤ d(K) is the two rows.
    """
    W, F, c = np.atleast_2d(W), np.atleast_2d(F), np.atleast_1d(c)
    a = np.empty((2 * W.shape[0], W.shape[1]))
    a[0::2], a[1::2] = W - F, W + F
    b = np.empty(2 * c.size)
    b[0::2], b[1::2] = c, -c
    return a, b


#: Rows within this (relative to the generator scale) of the minimum at K = k_cap may certify it.
_CAP_TOL = 1e-12

#: Above this many axes the maximum is first tried on the streamed facet pass
#: (:mod:`~ftsizing.controllability.facet_stream`): C(m, n-1) facet pairs are too many
#: to hold in the array code's (p, m) tables (1 GB at n = 6, m = 36).
STREAM_MIN_AXES = 5

#: Tied subsets tried for a certifying row, nearest first, 64 at a time.
_CAP_CANDIDATES = 4096


def _max_xacai_streamed(Bl, Bnl, lower, upper, u0, k_cap, frozen, degenerate) -> MaxAuthority | None:
    """:func:`max_xacai` certified at K = k_cap from the streamed distances, or None.

    The distances at the caps come from one streamed pass
    (:func:`~ftsizing.controllability.facet_stream.facet_distances`); only the regular
    subsets within ``_CAP_TOL`` of the least, t, get their rows of the LP built
    (:func:`_subset_rows`). The certificate is :func:`_optimal_at_cap`'s: a tied row
    whose coefficients are ≥ 0 on every resizable column bounds the index by t on
    the whole box; a coefficient below 0 by rounding (W − F of a rotor with
    range [0, T] is 0 up to 1e-17) is accepted when all it could add on the box,
    Σ max(0, −a_j)(k_cap_j − 1), is within ``_CAP_TOL`` of the generator scale.
    Degenerate subsets must provably not bind
    (:func:`~ftsizing.controllability.facet_stream.degenerate_cannot_bind`). None when a
    step does not hold (t ≤ 0, no certifying row, a degenerate subset that may
    bind): the caller then solves the LP on the whole geometry.
    """
    from ftsizing.controllability.facet_stream import degenerate_cannot_bind, facet_distances
    from ftsizing.controllability.facets import RANK_TOL

    m = Bl.shape[1]
    at_cap = np.where(frozen, 1.0, k_cap)
    d, regular, full_rank = facet_distances(Bl * at_cap, Bnl * at_cap, lower, upper, u0, rank_tol=RANK_TOL)
    if not full_rank:
        return MaxAuthority(0.0, np.ones(m), 0, "rank deficient")
    if not regular.any() or (degenerate == "min" and not degenerate_cannot_bind(Bnl, d, regular, True)):
        return None
    scale = generator_scale(Bl * k_cap, Bnl * k_cap, lower, upper)
    t = float(np.nanmin(d))
    if not t > ZERO_TOL * scale:
        return None
    near = np.flatnonzero(regular & (d <= t + 2 * _CAP_TOL * scale))
    near = near[np.argsort(d[near], kind="stable")][:_CAP_CANDIDATES]  # coplanar effectors tie by thousands
    free = ~(frozen | (k_cap == 1))
    t_rows = None
    for chunk in np.array_split(near, max(1, -(-near.size // 64))):
        A, b = _subset_rows(Bl, Bnl, lower, upper, u0, chunk)
        values = A @ at_cap + b
        t_rows = float(values.min()) if t_rows is None else t_rows  # the first chunk holds the least
        tied = values <= t_rows + _CAP_TOL * scale
        if t_rows <= ZERO_TOL * scale:
            return None
        if _certifies(A[tied], free, at_cap, scale):
            return MaxAuthority(t_rows, at_cap, 0, "optimal")
    return None


def _subset_rows(Bl, Bnl, lower, upper, u0, which):
    """Rows (a, b) of t ≤ a·K + b (:func:`_facet_rows`) of the regular subsets ``which`` only.

    The same normals, W and F as :func:`~ftsizing.controllability.facet_geometry.facet_geometry`
    builds for every subset (eq 43), for the few subsets given by their
    lexicographic positions.
    """
    from ftsizing.controllability.facet_geometry import abs_range
    from ftsizing.controllability.facet_stream import unrank_subsets
    from ftsizing.controllability.geometry import generalised_cross

    n, m = Bl.shape
    S = unrank_subsets(m, n - 1, which)
    Blin = Bl + Bnl
    xi = generalised_cross(np.swapaxes(Blin.T[S], 1, 2))
    xi = xi / np.linalg.norm(xi, axis=1)[:, None]
    comp = np.ones((len(which), m))
    comp[np.arange(len(which))[:, None], S] = 0.0
    alo, ahi = abs_range(lower, upper)
    half = 0.5 * np.concatenate([upper - lower, ahi - alo])
    centre = 0.5 * np.concatenate([lower + upper, alo + ahi])
    X = xi @ np.hstack([Bl, Bnl])
    W = (np.abs(X) * half).reshape(-1, 2, m).sum(axis=1) * comp
    F = (X * centre).reshape(-1, 2, m).sum(axis=1)
    return _facet_rows(W, F, xi @ u0)


def _optimal_at_cap(geo, Bl, Bnl, u0, K, fixed, use_deg, scale):
    """min_k d_k(K) at K = k_cap when a linear bound proves it the maximum over K, else None.

    Every facet row r of the LP bounds the index from above everywhere:
    XACAI(K') ≤ ℓ_r(K') = a_r·K' + b_r for all K' (a regular subset's d is the
    smaller of its two rows; a degenerate one's is at most its rows along any fixed
    direction of its null-space sphere, here the minimiser at K). If the row that
    attains t = min_r ℓ_r(K) at K = k_cap has a_r ≥ 0 on every column that is not
    ``fixed`` (frozen, or capped at 1; to rounding, :func:`_certifies`), then
    ℓ_r(K') ≤ ℓ_r(k_cap) = t on the box:
    t is the maximum, reached at K = k_cap, with no LP. Any row within
    ``_CAP_TOL`` × the generator scale of t serves (ties between mirror facets), so
    t is the maximum to that tolerance, 1000 times tighter than the LP's cuts
    (``tol``). Only positive t (reported as it is, no sign rule) is returned.
    """
    A, b = _facet_rows(geo.W, geo.F, geo.xi @ u0)
    if use_deg:
        _, dirs = degenerate_distances(geo, Bl, Bnl, u0, K)
        W, F = direction_rows(geo, Bl, Bnl, dirs, geo.sub.complement[~geo.regular])
        Ad, bd = _facet_rows(W, F, dirs @ u0)
        A, b = np.vstack([A, Ad]), np.concatenate([b, bd])
    if A.shape[0] == 0:
        return None
    values = A @ K + b
    if not np.all(np.isfinite(values)):
        return None
    t = float(values.min())
    if t <= ZERO_TOL * scale:
        return None
    tied = values <= t + _CAP_TOL * scale  # a row within this of t bounds the maximum as well
    return t if _certifies(A[tied], ~fixed, K, scale) else None


def _certifies(A, free, at_cap, scale) -> bool:
    """Whether one of the rows t ≤ a·K + b (``A``: their a) cannot grow on the box 1 ≤ K ≤ k_cap.

    A row's coefficients ≥ 0 on every resizable (``free``) column mean that its value
    at K = k_cap is its largest. A coefficient below 0 by rounding (W − F of a rotor
    with range [0, T] is 0 up to 1e-16) is accepted when all that the row could still
    gain on the box, Σ max(0, −a_j)(k_cap_j − 1), is within ``_CAP_TOL`` × the
    generator ``scale``: the certificate is then tight to that tolerance.

    Parameters
    ----------
    A : ndarray, shape (r, m)
        Coefficients of the tied rows.
    free : ndarray of bool, shape (m,)
        The columns the box lets grow (not frozen, cap above 1).
    at_cap : ndarray, shape (m,)
        The sizing factors at the caps.
    scale : float
        The generator scale at the caps.

    Returns
    -------
    bool
    """
    gain = np.maximum(-A[:, free], 0.0) @ (at_cap[free] - 1.0)
    return bool(np.any(gain <= _CAP_TOL * scale))


def _reported(t, geo, Bl, Bnl, lower, upper, u0, K, degenerate, scale) -> float:
    """The LP optimum min_k d_k(K*) as the index reports it (Du's sign rule when < 0)."""
    if t >= 0:
        return 0.0 if t <= ZERO_TOL * scale else float(t)
    return index_from_geometry(geo, Bl, Bnl, lower, upper, u0, K, degenerate).value
