"""Best-first branch and bound over the signs of the even-term (|δ|) inputs.

Trim (eq 48) and the sizing allocation (eq 52) are non-convex only through
|δ_i| of the k surfaces with even terms whose range straddles zero. Fixing the
sign of all k makes each a convex QP (one "pattern"); enumerating the 2^k
patterns is exact but exponential. This module searches the same patterns by
branch and bound, with problem-specific callables:

``relax(fix)``
    ``fix`` is an int8 array of length k: +1 / −1 fixes a sign, 0 leaves it
    free. Returns a :class:`Relaxation` — a lower bound on the objective of
    every pattern that agrees with ``fix``, the relaxed point's signs and a
    branching score per free sign — or ``None`` when the relaxation is
    infeasible (then so is every pattern below it). It may raise
    :class:`RelaxationFailed` when its solver did not finish: the node then
    inherits its parent's bound and is branched without pruning, so a solver
    failure costs time, never exactness.
``leaf(signs)``
    The exact convex problem of one full pattern (the very solve the
    enumeration does): ``(value, solution)`` or ``None`` if infeasible.

The relaxation used by both callers (``controllability.trim``, ``sizing.sign_bnb``) replaces
each free e_i = |δ_i| by its convex envelope on the box l_i ≤ δ_i ≤ u_i (l_i < 0 < u_i):

    e_i ≥ δ_i,   e_i ≥ −δ_i,   e_i ≤ a_i δ_i + b_i,
    a_i = (u_i + l_i) / (u_i − l_i),   b_i = −2 u_i l_i / (u_i − l_i) > 0

(the last is the secant through (l_i, −l_i) and (u_i, u_i), see :func:`secant`).
Every (δ, |δ|) with δ in the box satisfies the three (|·| is convex, so it lies
below its chord), so the relaxed feasible set contains that of every pattern
below the node and its convex QP optimum is a valid lower bound. A fixed sign
s_i sets e_i = s_i δ_i and halves the box, which is exactly the pattern QP.

Algorithm (best first):

1. Solve the root relaxation and push it.
2. Pop the open node of least bound. Stop when that bound is within the
   tolerance of the incumbent (all other open nodes are no better).
3. At the root only: round the relaxed point to a full pattern (the signs of its
   δ) and solve that leaf, the first incumbent (each pattern is solved once, a
   cache keeps them). Stop if the root's bound is within the tolerance of it.
   Later incumbents are the leaves the search reaches: rounding every popped
   node as well found the optimum early but paid an exact solve per node after
   it (on the hardest s = 16 sizing of ``benchmarks/bench_signs.py`` most leaf
   solves came after the optimum was found, and the search took over twice as long;
   docs/performance.md).
4. Branch on the free sign with the largest score (``sizing.sign_bnb`` uses the
   relaxation violation ‖B_nl,i‖·(e_i − |δ_i|), the effort the relaxed point
   gets for free from surface i; a surface whose e_i = |δ_i| is already exact
   and branching on it would not move the bound; the chord gap
   a_i δ_i + b_i − |δ_i| would branch on such surfaces too). Solve both
   children and keep a child only if its bound is below the incumbent minus
   the tolerance. A child with
   every sign fixed is a leaf and is solved exactly.

Exactness. Let J_inc be the incumbent's value (it only decreases) and
τ = max(atol, rtol·|J_inc|). A node is discarded only when (a) its relaxation
is infeasible, so every pattern below it is, or (b) its bound β ≥ J_inc − τ,
so every pattern below it has J ≥ β ≥ J_inc − τ ≥ J_final − τ. Hence the
returned J_bb satisfies J_bb ≤ J_enum + τ, J_enum the best pattern of full
enumeration; and J_bb ≥ J_enum since it is the value of one of the patterns,
solved by the very leaf solve the enumeration uses:

    J_enum ≤ J_bb ≤ J_enum + max(ATOL, RTOL·|J_bb|),  RTOL = 1e-12, ATOL = 1e-15.

When the optimal pattern is better than every pattern with a different
solution by more than τ, the same pattern and hence the same δ (and K) are
returned. Within τ the two may pick different optima: the enumeration's
choice between mirror-image optima of a symmetric aircraft (values equal to
round-off) is itself decided by round-off. Among the leaves it solved, the
search keeps the least value, then the least index in the enumeration's
``itertools.product((1, -1), repeat=k)`` order. RTOL = 1e-12 is far above the
round-off of the bounds (≈1e-15 relative: the objective is quadratic and
stationary at the QP solution) and below the 1e-9 relative agreement asked of
two exact solves; a looser RTOL = 1e-9 prunes no more in the benchmark.
All of this holds up to the accuracy of the convex solves themselves
(active-set solutions: round-off), which the enumeration has as well.

Cost. The worst case is still 2^k leaves; in practice the envelope is tight
wherever a surface is far from zero at the optimum, and only surfaces near
zero with a useful even term are branched (benchmarks/bench_signs.py).
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass

import daqp
import numpy as np

__all__ = [
    "ATOL",
    "RTOL",
    "Relaxation",
    "RelaxationFailed",
    "SearchResult",
    "Signs",
    "branch_scores",
    "even_columns",
    "qp",
    "relaxed_qp",
    "rounded_signs",
    "search",
    "secant",
    "tolerance",
]

#: Relative pruning tolerance: a node is discarded when its bound ≥ J_inc − max(ATOL, RTOL·|J_inc|).
RTOL = 1e-12
#: Absolute pruning tolerance (same units as the objective).
ATOL = 1e-15


def tolerance(value: float, rtol: float = RTOL, atol: float = ATOL) -> float:
    """The pruning tolerance τ at incumbent value ``value`` (module docstring, Exactness)."""
    return max(atol, rtol * abs(value))


def secant(lower, upper):
    """Slope a and intercept b of the chord of |δ| over [lower, upper] (lower < 0 < upper).

    e = a δ + b passes through (lower, −lower) and (upper, upper):
    a = (u + l)/(u − l), b = −2 u l/(u − l) ≥ 0. On [K l, K u] (K > 0) the chord is
    e = a w + b K with the same a and b, which is what makes the sizing relaxation
    linear in (w, K) (modules ``sizing.sign_bnb`` and ``controllability.trim``).
    """
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        span = upper - lower
        a, b = (upper + lower) / span, -2.0 * upper * lower / span
    if np.all(np.isfinite(a)) and np.all(np.isfinite(b)):
        return a, b
    half = 0.5 * upper - 0.5 * lower  # limits near the largest float: the same chord, in halves
    return (0.5 * upper + 0.5 * lower) / half, -(upper / half) * lower


@dataclass(frozen=True)
class Relaxation:
    """One node's convex relaxation: a lower bound, the relaxed point's signs, branching scores.

    Attributes
    ----------
    bound : float
        Lower bound on the objective of every pattern that agrees with the node.
    signs : ndarray of ±1, shape (k,)
        The relaxed point's signs (the node's fixed signs where fixed; +1 for δ = 0).
    score : ndarray, shape (k,)
        Branching score of each free sign (ignored where fixed).
    """

    bound: float
    signs: np.ndarray
    score: np.ndarray


class RelaxationFailed(RuntimeError):
    """The relaxation's solver did not finish: no bound for this node."""


@dataclass
class SearchResult:
    """Result of :func:`search`.

    ``value`` is +inf and ``solution`` None when no pattern is feasible. ``nodes``
    counts relaxations solved, ``leaves`` exact pattern solves, ``failed`` the
    relaxations whose solver did not finish.
    """

    value: float
    signs: np.ndarray | None
    solution: object
    nodes: int = 0
    leaves: int = 0
    failed: int = 0


_FAILED = object()  # a node whose relaxation did not finish


def _index(signs: np.ndarray) -> int:
    """Position of a pattern in ``itertools.product((1, -1), repeat=k)`` order."""
    idx = 0
    for s in signs:
        idx = 2 * idx + (1 if s < 0 else 0)
    return idx


def search(k: int, relax, leaf, *, rtol: float = RTOL, atol: float = ATOL) -> SearchResult:
    """Best pattern of k signs by branch and bound (module docstring).

    Parameters
    ----------
    k : int
        Number of signs.
    relax : callable(fix) -> Relaxation | None
        Node relaxation (``fix``: int8 array, 0 = free); may raise RelaxationFailed.
    leaf : callable(signs) -> (value, solution) | None
        Exact solve of one full pattern (``signs``: float array of ±1).
    rtol, atol : float
        Pruning tolerance, :func:`tolerance`.
    """
    out = SearchResult(np.inf, None, None)
    best_key = (np.inf, -1)  # (value, pattern index) of the incumbent
    cache: set = set()

    def try_leaf(signs):
        nonlocal best_key
        signs = np.where(np.asarray(signs) < 0, -1.0, 1.0)
        key = signs.astype(np.int8).tobytes()
        if key in cache:
            return
        cache.add(key)
        res = leaf(signs)
        out.leaves += 1
        if res is None:
            return
        cand = (float(res[0]), _index(signs))
        if cand < best_key:
            best_key = cand
            out.value, out.signs, out.solution = cand[0], signs, res[1]

    def solve(fix):
        out.nodes += 1
        try:
            return relax(fix)
        except RelaxationFailed:
            out.failed += 1
            return _FAILED

    def open_(bound):
        """Could the node hold a pattern better than the incumbent by more than τ?"""
        return not np.isfinite(out.value) or bound < out.value - tolerance(out.value, rtol, atol)

    if k == 0:
        try_leaf(np.zeros(0))
        return out
    heap, counter = [], itertools.count()
    root_fix = np.zeros(k, dtype=np.int8)
    root = solve(root_fix)
    if root is None:
        return out
    heapq.heappush(
        heap,
        (
            -np.inf if root is _FAILED else root.bound,
            next(counter),
            root_fix,
            None if root is _FAILED else root,
        ),
    )
    while heap:
        bound, _, fix, rel = heapq.heappop(heap)
        if not open_(bound):
            break  # best first: every open node is at least this bound
        if rel is not None and fix is root_fix:  # the root's rounding: the first incumbent
            try_leaf(rel.signs)
            if not open_(bound):
                break
        free = (fix == 0).nonzero()[0]
        if rel is None:  # no bound (solver failure): branch in order
            j, first = free[0], 1
        else:
            j = free[int(np.argmax(rel.score[free]))]
            first = 1 if rel.signs[j] >= 0 else -1
        for sg in (first, -first):
            child = fix.copy()
            child[j] = sg
            if free.size == 1:
                try_leaf(child)
                continue
            r = solve(child)
            if r is None:
                continue
            if r is _FAILED:
                heapq.heappush(heap, (bound, next(counter), child, None))
            elif open_(r.bound):
                heapq.heappush(heap, (r.bound, next(counter), child, r))
    return out


# ------------------------------------------------ node relaxations (trim, sizing)
#: DAQP settings of every QP over a sign pattern or a node (trim, sizing).
_DAQP = {"primal_tol": 1e-10, "iter_limit": 5000}
_DAQP_PROX = {**_DAQP, "eps_prox": 1e-4}


def even_columns(Bnl, lower, upper) -> np.ndarray:
    """Columns with even terms whose range straddles zero: the signs to search."""
    return np.flatnonzero((np.abs(Bnl).sum(axis=0) > 0) & (lower < 0) & (upper > 0))


class Signs:
    """The straddling even-term columns of a problem and the bounds of a node on them."""

    def __init__(self, Bnl, lower, upper):
        self.cols = even_columns(Bnl, lower, upper)
        self.base = np.sign(np.where(upper > 0, upper, lower))  # |δ| = ±δ of the others
        self.lower, self.upper = lower, upper
        self.a, self.b = secant(lower[self.cols], upper[self.cols])
        self.norm = np.linalg.norm(Bnl[:, self.cols], axis=0)

    @property
    def k(self) -> int:
        return int(self.cols.size)

    def pattern(self, fix):
        """(s, lo, hi) as ``trim.sign_patterns``; free columns: s = 0 and their whole range."""
        s, lo, hi = self.base.copy(), self.lower.copy(), self.upper.copy()
        s[self.cols] = fix
        lo[self.cols[fix > 0]] = 0.0
        hi[self.cols[fix < 0]] = 0.0
        return s, lo, hi

    def envelope_into(self, A, F, e0, x_cols, k_cols=None):
        """Write the 3 rows per free column (indices F into cols) into A's first 3f rows.

        Row j: e_j − δ_c ≥ 0; row f + j: e_j + δ_c ≥ 0; row 2f + j:
        e_j − a δ_c − b k_c ≤ 0 (resizable, k_cols[j] ≥ 0) or e_j − a δ_c ≤ b (K = 1).
        x_cols[j] is the column of δ_c (or w_c) for c = cols[F[j]], e0 + j that of e_j and
        k_cols[j] that of k_c (negative or None: frozen). ``A`` must be zero there
        (it may be a view of a larger matrix). Returns the upper bounds of the chord rows.
        """
        f = F.size
        j = np.arange(f)
        e = j + e0
        x = np.asarray(x_cols, dtype=np.intp)
        A[j, x] = -1.0
        A[j, e] = 1.0
        A[j + f, x] = 1.0
        A[j + f, e] = 1.0
        chord = j + 2 * f
        A[chord, x] = -self.a[F]
        A[chord, e] = 1.0
        hi3 = self.b[F]  # a copy (fancy indexing)
        if k_cols is not None:
            k = np.asarray(k_cols, dtype=np.intp)
            sized = k >= 0
            A[chord[sized], k[sized]] = -hi3[sized]
            hi3[sized] = 0.0
        return hi3

    def envelope_rows(self, F, n_x, e0, x_cols, k_cols=None):
        """The 3 rows per free column as a dense A (3f, n_x), lower, upper (:meth:`envelope_into`)."""
        f = F.size
        A = np.zeros((3 * f, n_x))
        hi3 = self.envelope_into(A, F, e0, x_cols, k_cols)
        lo = np.concatenate([np.zeros(2 * f), np.full(f, -np.inf)])
        hi = np.concatenate([np.full(2 * f, np.inf), hi3])
        return A, lo, hi


def qp(H, f, A, lo, hi, *, prox=False):
    """DAQP: min ½xᵀHx + fᵀx s.t. lo ≤ [x; Ax] ≤ hi. Returns (x, exitflag)."""
    x, _, flag, _ = daqp.solve(
        H, f, A, hi, lo, np.zeros(len(hi), dtype=np.intc), **(_DAQP_PROX if prox else _DAQP)
    )
    return np.asarray(x, dtype=float), int(flag)


def relaxed_qp(H, q, A, lo, hi, prox):
    """A node's QP: its solution, None if infeasible; RelaxationFailed on a solver failure."""
    x, flag = qp(H, q, A, lo, hi, prox=prox)
    if flag == -1:
        return None
    if flag < 1:
        raise RelaxationFailed(f"DAQP exit flag {flag}")
    return x


def branch_scores(sg: Signs, F, x_free, e):
    score = np.zeros(sg.k)
    score[F] = sg.norm[F] * np.maximum(e - np.abs(x_free), 0.0)
    return score


def rounded_signs(fix, F, x_free):
    signs = fix.astype(float)
    signs[F] = np.where(x_free < 0, -1.0, 1.0)
    return signs
