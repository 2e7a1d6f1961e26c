"""Nonlinear trim allocation (sizing paper, eq 48), solved exactly.

    min_δ ‖Bl δ + Bnl |δ| − u‖² + λ ‖δ‖²   s.t.  δ_min ≤ δ ≤ δ_max

The problem is non-smooth only through |δ| of the effectors that have even
terms and whose range straddles zero. For a fixed sign pattern s of those
(|δ_i| = s_i δ_i, with δ_i confined to the matching half of its range) it is a
convex box-constrained linear least-squares problem; enumerating the 2^k sign
patterns (k ≤ 5 surfaces here) and keeping the best gives the global optimum.
Branch and bound over the signs (module ``sign_search``, the default) finds the
same optimum while solving far fewer patterns; the enumeration stays as the
reference (``sign_search='enumerate'``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability.authority import check_problem
from ftsizing.controllability.least_squares import bvls
from ftsizing.controllability.sign_search import (
    ATOL,
    RTOL,
    Relaxation,
    Signs,
    branch_scores,
    even_columns,
    relaxed_qp,
    rounded_signs,
    search,
)
from ftsizing.io.checks import as_vector
from ftsizing.io.errors import InputError
from ftsizing.model.failures import FailureCase
from ftsizing.model.load import as_vehicle
from ftsizing.model.vehicle import Vehicle

__all__ = ["TrimResult", "trim", "trim_case", "trim_multistart"]

#: Default weight of the energy term: small against the allocation objective (eq 47).
LAMBDA = 1e-6
#: More even-term effectors than this would make the enumeration too long.
MAX_SIGN_EFFECTORS = 16


@dataclass(frozen=True)
class TrimResult:
    """Result of :func:`trim`.

    Attributes
    ----------
    delta : ndarray, shape (m,)
        Trimmed inputs, SI.
    residual : float
        ‖Bl δ + Bnl |δ| − u‖ (the equilibrium error).
    objective : float
        The value of eq 48 at ``delta``.
    patterns : int
        Sign patterns solved (exact convex solves).
    nodes : int
        Relaxations solved by the branch and bound (0 for the enumeration).
    """

    delta: np.ndarray
    residual: float
    objective: float
    patterns: int
    nodes: int = 0


def sign_patterns(Bnl, lower, upper):
    """Yield (signs, lo, hi) for every sign pattern of the straddling even-term columns."""
    cols = even_columns(Bnl, lower, upper)
    if cols.size > MAX_SIGN_EFFECTORS:
        raise InputError(
            f"{cols.size} effectors with even terms straddle zero; at most "
            f"{MAX_SIGN_EFFECTORS} can be enumerated",
            field="Bnl",
        )
    base = np.sign(np.where(upper > 0, upper, lower))  # fixed sign of the others (|δ| = ±δ)
    for combo in itertools.product((1.0, -1.0), repeat=cols.size):
        s = base.copy()
        lo, hi = lower.copy(), upper.copy()
        s[cols] = combo
        pos = cols[np.array(combo) > 0]
        neg = cols[np.array(combo) < 0]
        lo[pos] = 0.0
        hi[neg] = 0.0
        yield s, lo, hi


def _objective(Bl, Bnl, u, lam, delta):
    r = Bl @ delta + Bnl @ np.abs(delta) - u
    return float(r @ r + lam * delta @ delta), float(np.linalg.norm(r))


def trim(
    Bl: ArrayLike,
    Bnl: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    u: ArrayLike,
    *,
    lam: float = LAMBDA,
    sign_search: str = "auto",
) -> TrimResult:
    """Solve eq 48 exactly over the sign patterns of the even-term inputs.

    Parameters
    ----------
    Bl, Bnl : array_like, shape (n, m)
        Linear and even-term effectiveness.
    lower, upper : array_like, shape (m,)
        Input limits (SI).
    u : array_like, shape (n,)
        Effort to produce (u0' for a failure case).
    lam : float
        Energy weight λ ≥ 0 (eq 47: λ close to zero favours the allocation).
    sign_search : {'auto', 'bnb', 'enumerate'}
        How the sign patterns are searched: branch and bound (``'auto'``, ``'bnb'``:
        module ``sign_search``, same optimum to its tolerance, far fewer patterns)
        or enumeration of all 2^k (``'enumerate'``, the reference).

    Returns
    -------
    TrimResult
        The inputs δ of the best pattern, its solver result and objective.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 48 (the regularised allocation with the even terms).

    Examples
    --------
    >>> import ftsizing as fts
    >>> B, zero = [[1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [0.0, 0.0]]
    >>> fts.trim(B, zero, [-1, -1], [1, 1], [0.5, 0.2]).delta.round(3).tolist()
    [0.5, 0.2]
    """
    Bl, Bnl, lower, upper, u = check_problem(Bl, Bnl, lower, upper, u)
    if not np.isfinite(lam) or lam < 0:
        raise InputError(f"expected lam >= 0, got {lam}", field="lam")
    if _use_bnb(sign_search):
        return trim_bnb(Bl, Bnl, lower, upper, u, lam)
    best, count = None, 0
    for s, lo, hi in sign_patterns(Bnl, lower, upper):
        obj, res, delta = _solve_pattern(Bl, Bnl, u, lam, s, lo, hi)
        count += 1
        if best is None or obj < best[0] - 1e-15:
            best = (obj, res, delta)
    obj, res, delta = best
    return TrimResult(delta, res, obj, count)


# -------------------------------------------- sign search hooks (module sign_search)
#: ``sign_search`` of :func:`trim`: branch and bound (exact to ``sign_search.RTOL``) or the
#: reference enumeration of all 2^k patterns. 'auto' is branch and bound.
SIGN_SEARCH = ("auto", "bnb", "enumerate")


def _use_bnb(sign_search) -> bool:
    if sign_search not in SIGN_SEARCH:
        raise InputError(
            f"expected one of {', '.join(SIGN_SEARCH)}, got {sign_search!r}", field="sign_search"
        )
    return sign_search != "enumerate"


def _solve_pattern(Bl, Bnl, u, lam, s, lo, hi):
    """One sign pattern's convex box-constrained least squares: (objective, residual, δ)."""
    m = Bl.shape[1]
    M = np.vstack([Bl + Bnl * s, np.sqrt(lam) * np.eye(m)])
    free = hi > lo
    delta = lo.copy()
    if free.any():
        fixed = M[:, ~free] @ lo[~free]
        delta[free] = bvls(M[:, free], np.concatenate([u, np.zeros(m)]) - fixed, lo[free], hi[free])
    obj, res = _objective(Bl, Bnl, u, lam, delta)
    return obj, res, delta


def trim_multistart(
    Bl, Bnl, lower, upper, u, *, lam: float = LAMBDA, starts: int = 20, seed: int = 0
) -> TrimResult:
    """Baseline: eq 48 with SLSQP from random starts (the paper's kind of method)."""
    from scipy.optimize import minimize  # here: its import costs every command's start-up

    Bl, Bnl, lower, upper, u = check_problem(Bl, Bnl, lower, upper, u)
    rng = np.random.default_rng(seed)
    best = None
    for _ in range(starts):
        x0 = rng.uniform(lower, upper)
        sol = minimize(
            lambda d: _objective(Bl, Bnl, u, lam, d)[0],
            x0,
            method="SLSQP",
            bounds=list(zip(lower, upper)),
            options={"ftol": 1e-14, "maxiter": 500},
        )
        delta = np.clip(sol.x, lower, upper)
        obj, res = _objective(Bl, Bnl, u, lam, delta)
        if best is None or obj < best[0]:
            best = (obj, res, delta)
    return TrimResult(best[2], best[1], best[0], starts)


def _trim_live(fs, lam: float, sign_search: str) -> TrimResult:
    """Eq 48 for the live effectors of a failed system, however few are left.

    :func:`trim` takes n − 1 columns or more (its checks are the authority indices').
    Fewer live effectors (a quadrotor with two rotors lost) still have a trim, the
    least-squares effort they can give: zero columns with limits [0, 1] pad them to
    n − 1; they produce no effort, so the live effectors' optimum is unchanged, and
    their inputs are dropped.
    """
    n, m = fs.Bl.shape
    pad = n - 1 - m
    if pad <= 0:
        return trim(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, lam=lam, sign_search=sign_search)
    zeros = np.zeros((n, pad))
    sol = trim(
        np.hstack([fs.Bl, zeros]),
        np.hstack([fs.Bnl, zeros]),
        np.concatenate([fs.lower, np.zeros(pad)]),
        np.concatenate([fs.upper, np.ones(pad)]),
        fs.u0,
        lam=lam,
        sign_search=sign_search,
    )
    return TrimResult(sol.delta[:m], sol.residual, sol.objective, sol.patterns, sol.nodes)


def trim_case(
    vehicle: Vehicle | str,
    case: FailureCase | str,
    *,
    lam: float = LAMBDA,
    K: ArrayLike | None = None,
    sign_search: str = "auto",
) -> TrimResult:
    """Trimmed inputs δ0' of ``vehicle`` under the concrete failure ``case``.

    The live effectors (effectiveness H, sizing factors K) hold u0' (eq 16); the
    locked ones sit at their lock position and the lost ones at zero, so the
    returned δ0' is the full input vector that eq 18 needs.

    Parameters
    ----------
    vehicle : Vehicle or str
        A vehicle or a bundled model's name.
    case : FailureCase or str
        A concrete failure case (no symbolic lock bound).
    lam : float
        Energy weight λ of eq 47 (:func:`trim`).
    K : array_like, shape (m,), optional
        Sizing factors (default: 1).
    sign_search : {'auto', 'bnb', 'enumerate'}
        As in :func:`trim`.

    Returns
    -------
    TrimResult
        ``delta`` over all m effectors (locked at their positions, lost at zero).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 48 on the failure-revised model of eq 14-16.

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> trim = fts.trim_case(veh, "tau2:loss")
    >>> trim.residual < 1e-5
    True
    """
    vehicle = as_vehicle(vehicle)
    case = FailureCase.parse(case).check(vehicle)
    if K is not None:
        K = as_vector(K, vehicle.m, "K")
    fs = case.failed_system(vehicle, K)
    sol = _trim_live(fs, lam, sign_search)
    delta = case.locked_inputs(vehicle)
    delta[fs.live] = sol.delta
    return TrimResult(delta, sol.residual, sol.objective, sol.patterns, sol.nodes)


# ------------------------------------------------ branch and bound (sign_search)
def trim_bnb(Bl, Bnl, lower, upper, u, lam, *, rtol=RTOL, atol=ATOL) -> TrimResult:
    """Eq 48 by branch and bound over the signs (checked inputs, see ``trim.trim``)."""
    sg = Signs(Bnl, lower, upper)
    m = Bl.shape[1]

    def leaf(signs):
        obj, res, delta = _solve_pattern(Bl, Bnl, u, lam, *sg.pattern(signs))
        return obj, (res, delta)

    def relax(fix):
        s, lo, hi = sg.pattern(fix)
        F = np.flatnonzero(fix == 0)
        cF = sg.cols[F]
        f = F.size
        G = np.hstack([Bl + Bnl * s, Bnl[:, cF]])
        wt = np.full(m + f, lam)
        wt[cF] = wt[m:] = lam / 2  # energy λ(δ² + e²)/2 on the free columns (module doc)
        H = 2 * (G.T @ G + np.diag(wt))
        q = -2 * G.T @ u
        A, rlo, rhi = sg.envelope_rows(F, m + f, m, cF)
        emax = np.maximum(-lower[cF], upper[cF])
        x = relaxed_qp(
            H, q, A, np.concatenate([lo, np.zeros(f), rlo]), np.concatenate([hi, emax, rhi]), prox=lam == 0
        )
        if x is None:
            return None
        r = G @ x - u
        return Relaxation(
            float(r @ r + wt @ (x * x)), rounded_signs(fix, F, x[cF]), branch_scores(sg, F, x[cF], x[m:])
        )

    res = search(sg.k, relax, leaf, rtol=rtol, atol=atol)
    resid, delta = res.solution
    return TrimResult(delta, resid, res.value, res.leaves, res.nodes)
