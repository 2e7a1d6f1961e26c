"""The allocation paper's evaluation framework: coverage, control effort, timing.

For an effectiveness ``B`` with limits (increments about trim), Φ is the
attainable set (:class:`~ftsizing.allocation.attainable.Zonotope`) and Π the set of
commands an allocator reproduces within the limits (its ``success``,
:mod:`ftsizing.allocation`). The metrics (Asper & Woolsey 2025, §4.3-4.5):

coverage ``vol(Π) / vol(Φ)``, two ways
    ``method="paper"``: Φ's vertices are commanded; those reproduced are kept;
    if any vertex fails, ``candidates`` commands uniformly distributed in Φ
    (rejection sampling) are commanded too; Π is the hull of the kept
    commands. (The hull assumes Π convex, and a finite sample underestimates it.)

    ``method="exact"``: for a linear allocator ``u = P v`` the exact volume of
    ``{v : l ≤ P v ≤ h}`` (:class:`~ftsizing.allocation.attainable.LinearReproducedSet`).
    Otherwise radial sampling of Π taken star-shaped about the trim: along
    ``directions`` uniform unit vectors d of Φ's hull, Φ's radius ``R(d)`` by
    ray intersection and Π's radius ``ρ(d)`` by bisection on the allocator's
    success along ``[0, R(d)] d``; then, Φ and Π being star-shaped,
    ``vol Π / vol Φ = E[ρ^r] / E[R^r]`` (r = dim Φ), estimated by the ratio of
    sample means with the delta-method standard error
    ``se = sd(ρ^r - c R^r) / (√N · mean(R^r))``.
control effort
    Over ``samples`` commands uniform in Φ, for each command the allocator
    reproduces: ``|Δu_j| / (Δu_max,j - Δu_min,j)`` averaged over the live
    effectors (``effort``), and the paper's normalised mean
    ``(mean Δu_j - Δu_min,j) / (Δu_max,j - Δu_min,j)`` averaged over them
    (``effort_paper``).
computation time
    Mean and median wall time of single ``allocate`` calls, and the per-command
    time of one ``allocate_many`` call.

A flat Φ (rank B < n: the LPC's lateral set at cruise is 2-D) is measured on
its own affine hull: coverage is an area ratio there and the row says
``degenerate``. :func:`evaluate_allocators` runs a scenario's speed sweep.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial import ConvexHull, QhullError

from ftsizing.allocation import Allocator, get_allocator
from ftsizing.allocation.attainable import (
    LinearReproducedSet,
    Zonotope,
    binary_exponent,
    check_box,
    scaled_generators,
)
from ftsizing.io.errors import InputError

__all__ = [
    "CoverageResult",
    "control_effort",
    "coverage",
    "coverage_details",
    "sample_uniform",
    "solve_times",
]

#: reproduction tolerance of the evaluation, relative to Φ's half-width per axis
RTOL_V = 1e-5
METHODS = ("paper", "exact")


@dataclass(frozen=True)
class CoverageResult:
    """A coverage estimate.

    Attributes
    ----------
    fraction : float
        ``vol(Π) / vol(Φ)`` (on Φ's affine hull when it is flat); NaN if Φ is a point.
    method : str
        ``'paper'``, ``'exact'`` (linear allocator) or ``'radial'``.
    stderr : float
        Standard error of ``fraction`` (0 when exact, NaN for the paper's method).
    dim : int
        Dimension of Φ's affine hull.
    degenerate : bool
        Φ is flat (dim < n): ``fraction`` is a ratio of dim-dimensional volumes.
    phi_measure, pi_measure : float
        The two volumes (dim-dimensional).
    commands, reproduced : int
        Commands tried and reproduced (paper's method: vertices and candidates).
    vertices_reproduced : float
        Fraction of Φ's vertices reproduced (paper's method).
    """

    fraction: float
    method: str
    stderr: float
    dim: int
    degenerate: bool
    phi_measure: float
    pi_measure: float
    commands: int = 0
    reproduced: int = 0
    vertices_reproduced: float = float("nan")
    info: dict = field(default_factory=dict)


def _allocator(allocator) -> Allocator:
    return get_allocator(allocator)


def sample_uniform(Z: Zonotope, count: int, rng: np.random.Generator, *, max_rounds: int = 200) -> np.ndarray:
    """``count`` commands uniformly distributed in Φ (rejection from its bounding box on the hull)."""
    core = Z._core
    if Z.dim == 0 or count <= 0:
        return np.tile(Z.center, (max(count, 0), 1))
    half = 0.5 * np.abs(core.H).sum(axis=1)
    f = core.facets
    out, have = [], 0
    for _ in range(max_rounds):
        Y = rng.uniform(-half, half, size=(max(2 * (count - have), 256), Z.dim))
        Y = Y[np.all(Y @ f["normals"].T <= f["offsets"], axis=1)]
        out.append(Y[: count - have])
        have += len(out[-1])
        if have >= count:
            break
    else:
        raise RuntimeError(f"rejection sampling kept {have} of {count} points")
    return Z.center + np.vstack(out) @ core.Q.T


def _hull_measure(Z: Zonotope, points: np.ndarray) -> float:
    """dim-dimensional volume of the hull of ``points`` in Φ's affine hull."""
    if len(points) <= Z.dim or Z.dim == 0:
        return 0.0
    Y = (points - Z.center) @ Z._core.Q
    if Z.dim == 1:
        return float(Y.max() - Y.min())
    try:
        return float(ConvexHull(Y).volume)
    except QhullError:  # all points on a lower-dimensional set
        return 0.0


def _paper(Z, alloc, options, rtol_v, candidates, rng) -> CoverageResult:
    V = Z.vertices
    res = alloc.allocate_many(Z.B, Z.lower, Z.upper, V, rtol_v=rtol_v, **options)
    kept = [V[res.success]]
    tried = len(V)
    if not res.success.all() and candidates > 0:
        C = sample_uniform(Z, candidates, rng)
        rc = alloc.allocate_many(Z.B, Z.lower, Z.upper, C, rtol_v=rtol_v, **options)
        kept.append(C[rc.success])
        tried += len(C)
    kept = np.vstack(kept)
    pi = _hull_measure(Z, kept)
    return CoverageResult(
        pi / Z.measure,
        "paper",
        float("nan"),
        Z.dim,
        not Z.is_full_dimensional,
        Z.measure,
        pi,
        tried,
        len(kept),
        float(res.success.mean()),
    )


def _exact_linear(Z, alloc, options) -> CoverageResult:
    P = alloc.matrix(Z.B, Z.lower, Z.upper, **options)
    L = LinearReproducedSet(Z.B, Z.lower, Z.upper, P)
    pi = L.measure if L.dim == Z.dim else 0.0
    return CoverageResult(pi / Z.measure, "exact", 0.0, Z.dim, not Z.is_full_dimensional, Z.measure, pi)


def _radial(Z, alloc, options, rtol_v, directions, steps, rng) -> CoverageResult:
    if not Z.contains(np.zeros(Z.n)) or Z.distance_to_boundary(np.zeros(Z.n)) <= 0:
        return CoverageResult(
            float("nan"),
            "radial",
            float("nan"),
            Z.dim,
            not Z.is_full_dimensional,
            Z.measure,
            float("nan"),
            info={"reason": "trim is not inside Φ: Π is not star-shaped about it"},
        )
    D = rng.normal(size=(directions, Z.dim))
    D = (D / np.linalg.norm(D, axis=1, keepdims=True)) @ Z._core.Q.T
    R = Z.ray_intersection(D)
    ok = alloc.allocate_many(Z.B, Z.lower, Z.upper, R[:, None] * D, rtol_v=rtol_v, **options).success
    lo = np.where(ok, 1.0, 0.0)  # reproduced fraction of the radius (lower bracket)
    hi = np.ones(directions)
    todo = np.flatnonzero(~ok)
    for _ in range(steps if todo.size else 0):
        mid = 0.5 * (lo[todo] + hi[todo])
        s = alloc.allocate_many(
            Z.B, Z.lower, Z.upper, (mid * R[todo])[:, None] * D[todo], rtol_v=rtol_v, **options
        ).success
        lo[todo] = np.where(s, mid, lo[todo])
        hi[todo] = np.where(s, hi[todo], mid)
    rho = 0.5 * (lo + hi) * R
    rho[ok] = R[ok]
    y, x = rho**Z.dim, R**Z.dim
    frac = float(y.mean() / x.mean())
    se = float(np.std(y - frac * x, ddof=1) / (np.sqrt(directions) * x.mean()))
    return CoverageResult(
        frac,
        "radial",
        se,
        Z.dim,
        not Z.is_full_dimensional,
        Z.measure,
        frac * Z.measure,
        directions,
        int(ok.sum()),
        info={"bisection_steps": steps},
    )


def _ordinary_scale(B, lower, upper):
    """B and the limits each divided by a power of two when beyond the ordinary range.

    The coverage vol(Π)/vol(Φ) does not change when B or the limits are scaled (Φ
    and Π scale together), and powers of two scale exactly: the fraction is the one
    of the given problem, for any finite inputs. Within the ordinary range nothing
    is scaled.
    """
    _, e = scaled_generators(B, lower, upper)
    if e == 0:
        return B, lower, upper
    eB, eL = binary_exponent(B), binary_exponent(0.5 * upper - 0.5 * lower)
    return np.ldexp(B, -eB), np.ldexp(lower, -eL), np.ldexp(upper, -eL)


def coverage_details(
    B,
    lower,
    upper,
    allocator,
    method: str = "paper",
    *,
    options=None,
    rtol_v: float = RTOL_V,
    candidates: int = 2000,
    directions: int = 500,
    bisection_steps: int = 12,
    seed: int | None = 0,
) -> CoverageResult:
    """Coverage of Φ by ``allocator`` with its details; see :func:`coverage`."""
    if method not in METHODS:
        raise InputError(
            f"unknown coverage method {method!r}; expected one of {', '.join(METHODS)}", field="method"
        )
    B, lower, upper = _ordinary_scale(*check_box(B, lower, upper))
    alloc = _allocator(allocator)
    options = dict(options or {})
    Z = Zonotope(B, lower, upper)
    if Z.dim == 0:
        return CoverageResult(float("nan"), method, float("nan"), 0, True, 0.0, 0.0)
    rng = np.random.default_rng(seed)
    if method == "paper":
        return _paper(Z, alloc, options, rtol_v, candidates, rng)
    if alloc.linear:
        return _exact_linear(Z, alloc, options)
    return _radial(Z, alloc, options, rtol_v, directions, bisection_steps, rng)


def coverage(
    B: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    allocator: str | Allocator,
    method: str = "paper",
    **kwargs: Any,
) -> float:
    """Fraction ``vol(Π) / vol(Φ)`` of the attainable set an allocator reproduces.

    Parameters
    ----------
    B : array_like (n, m)
        Effectiveness (any n, m).
    lower, upper : array_like (m,)
        Input limits (increments about trim).
    allocator : str or Allocator
        A registered allocator name (``ftsizing.allocation.available_allocators()``).
    method : {'paper', 'exact'}
        The paper's vertex-and-candidates hull, or the exact/radial estimate (module docstring).
    options : dict, optional
        Allocator options (weights, eps, ...).
    rtol_v : float
        Reproduction tolerance relative to Φ's half-width per axis (default 1e-5).
    candidates, directions, bisection_steps, seed
        Sample sizes and seed of the paper's and the radial method.

    Returns
    -------
    float
        On Φ's affine hull when Φ is flat; NaN when Φ is a point.

    References
    ----------
    Asper & Woolsey 2025, the allocation paper, section 5 (the share of the AFMS an allocator
    reproduces).

    Examples
    --------
    >>> import ftsizing as fts
    >>> B = [[1.0, 1.0, 0.0], [0.0, 1.0, 1.0]]
    >>> round(fts.coverage(B, [-1, -1, -1], [1, 1, 1], "pseudoinverse", method="exact"), 3)
    0.75
    """
    return coverage_details(B, lower, upper, allocator, method, **kwargs).fraction


def control_effort(
    B, lower, upper, allocator, commands, *, options=None, live=None, rtol_v: float = RTOL_V
) -> dict:
    """Normalised control effort over the ``commands`` the allocator reproduces.

    Returns ``effort`` (mean over commands and live effectors of
    ``|Δu_j| / range_j``), ``effort_paper`` (mean over live effectors of
    ``(mean Δu_j - Δu_min,j) / range_j``), per-effector ``effort_by_effector``
    and the number of commands used. ``live`` (m,) masks the effectors counted
    (default: non-zero column and range).
    """
    B, lower, upper = check_box(B, lower, upper)
    alloc = _allocator(allocator)
    span = upper - lower
    mask = (span > 0) & np.any(B != 0, axis=0) if live is None else np.asarray(live, bool)
    res = alloc.allocate_many(B, lower, upper, commands, rtol_v=rtol_v, **dict(options or {}))
    U = res.U[res.success]
    if len(U) == 0 or not mask.any():
        nan = float("nan")
        return {
            "effort": nan,
            "effort_paper": nan,
            "effort_by_effector": [nan] * len(span),
            "effort_commands": len(U),
        }
    safe = np.where(span > 0, span, 1.0)
    per = np.where(mask, np.abs(U).mean(axis=0) / safe, np.nan)
    paper = np.where(mask, (U.mean(axis=0) - lower) / safe, np.nan)
    return {
        "effort": float(np.nanmean(per)),
        "effort_paper": float(np.nanmean(paper)),
        "effort_by_effector": per.tolist(),
        "effort_commands": len(U),
    }


def solve_times(B, lower, upper, allocator, commands, *, options=None, solves: int = 50) -> dict:
    """Wall time per solve: single ``allocate`` calls (mean, median) and batched per command."""
    alloc = _allocator(allocator)
    options = dict(options or {})
    C = np.asarray(commands, dtype=float)
    single = []
    for v in C[:solves]:
        t0 = time.perf_counter()
        alloc.allocate(B, lower, upper, v, **options)
        single.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    alloc.allocate_many(B, lower, upper, C, **options)
    batch = (time.perf_counter() - t0) / max(len(C), 1)
    single = np.array(single) if single else np.array([np.nan])
    return {
        "time_mean_s": float(single.mean()),
        "time_median_s": float(np.median(single)),
        "time_batch_s": float(batch),
        "time_solves": len(C[:solves]),
    }
