"""Branch and bound over the signs for trim (eq 48) and the sizing allocation (eq 52).

The search is :func:`ftsizing.controllability.sign_search.search`; trim's relaxation is
:func:`ftsizing.controllability.trim.trim_bnb`, the sizing one is here.

A node fixes the signs of some of the k straddling even-term surfaces (their
|δ_i| = s_i δ_i, δ_i on the matching half of its range, as in
``trim.sign_patterns``) and leaves the others free. For a free surface the
even effort B_nl,i |δ_i| is written B_nl,i e_i with a new variable e_i held in
the convex envelope of the graph of |·| on the surface's box (``sign_search``):

    e_i ≥ δ_i,   e_i ≥ −δ_i,   e_i ≤ a_i δ_i + b_i.

Energy term. On the graph e_i = |δ_i| one has δ_i² = e_i², so the energy
λ δ_i² of a free surface is written λ (δ_i² + e_i²)/2: the same value at every
point of the original problem, convex, and at least λ δ_i² on the relaxation
(e_i ≥ |δ_i|). The relaxation therefore stays a lower bound, is a little
tighter, and its Hessian is positive definite for λ > 0 (no proximal
iterations needed; λ = 0 falls back to DAQP's proximal mode).

Trim: variables [δ, e_F]; objective ‖(B_l + B_nl S) δ + B_nl,F e_F − u‖² + energy;
bounds of the node, then the 3 rows per free surface. The leaf (every sign
fixed) is ``controllability.trim._solve_pattern``, the very solve of the enumeration.

Sizing (weighted eq 52) in x = [w, k_R, e_F], w = K δ. The bounds
k_i l_i ≤ w_i ≤ k_i u_i are linear (``sizing.exact._pattern_constraints``). The
envelope of |w_i| over that K-dependent box is linear in (w_i, k_i) too:

    Claim. For k_i > 0 and l_i < 0 < u_i, the chord of |·| over
    [k_i l_i, k_i u_i] is e = a_i w + b_i k_i with the a_i, b_i of [l_i, u_i].
    Proof. Its slope is (k_i u_i − (−k_i l_i)) / (k_i u_i − k_i l_i)
    = (u_i + l_i)/(u_i − l_i) = a_i, and at w = k_i u_i it must equal k_i u_i:
    intercept k_i u_i (1 − a_i) = k_i · (−2 u_i l_i)/(u_i − l_i) = b_i k_i. ∎

So the three rows e_i ≥ w_i, e_i ≥ −w_i, e_i − a_i w_i − b_i k_i ≤ 0 hold at every
(w_i, k_i, |w_i|) with k_i l_i ≤ w_i ≤ k_i u_i (|·| lies below its chord), and for
every k_i they cut the graph's convex hull on that slice exactly: a valid, tight
linear relaxation (for a frozen k_i = 1 the row is e_i − a_i w_i ≤ b_i). The
authority rows G K ≥ g of the cut pool involve K only and are kept as they are.
The relaxations carry only a working set of the pool's rows (thousands for 20
effectors, most never binding): a QP with fewer rows is a weaker relaxation and
still a lower bound; rows violated at its point join the working set (kept for
the later nodes) and the QP is solved again, so the bound returned is that of
the full pool. The working set starts with the rows violated at K = 1 (the
frozen factors' value and the sizing term's target): any subset is valid, and
these are the ones the first relaxation, pulled towards K = 1 by ε‖K − I‖²,
would otherwise violate and re-solve for (on paper_case_study, every re-solve).
The leaf is ``sizing.exact.solve_pattern`` with the whole pool, and the cut
loop is the enumeration's:
the search gives the optimum against the pool (a relaxation of eq 51); it is
checked exactly, and a violated degenerate direction is added as a cut and the
search repeated. Only the weighted mode is searched this way; the lexicographic
mode keeps the enumeration.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.sign_search import (
    ATOL,
    RTOL,
    Relaxation,
    Signs,
    branch_scores,
    relaxed_qp,
    rounded_signs,
    search,
)
from ftsizing.sizing.cut_pool import (
    MAX_ROUNDS,
    authority_infeasibility,
    infeasible_reason,
    initial_pool,
    system_memo,
    violated_cuts,
)
from ftsizing.sizing.exact import QP_FLAGS, constraint_system, solve_pattern

__all__ = ["solve_exact_bnb"]


# --------------------------------------------------------------------- sizing
def _signs(b) -> Signs:
    """The search's :class:`Signs` of ``b``, kept per system (``cut_pool.system_memo``)."""

    def build():
        arrays = [np.array(a) for a in (b.Bnl, b.lower, b.upper)]  # owned, read-only copies
        for a in arrays:
            a.setflags(write=False)
        return Signs(*arrays)

    return system_memo("signs", (b.Bnl, b.lower, b.upper), build)


class _Relaxations:
    """``relax(fix)`` of the weighted eq 52 against ``pool``, over a working set of its rows.

    Variables x = [w (ml), k_R (nr), e_F (f)]; the node's rows are those of
    :func:`~ftsizing.sizing.exact.constraint_system` (δ bounds as rows in (w, k),
    the working set of the authority rows) and the 3 envelope rows per free sign
    (module docstring). ``seed``: start the working set with the rows violated at
    K = 1 (else empty); either way rows violated at a node's point are added and
    the node solved again, so the bound is that of the whole pool.
    """

    def __init__(self, b, sg: Signs, pool, lam, eps, stats, *, seed=True):
        self.b, self.sg, self.lam, self.eps, self.stats = b, sg, lam, eps, stats
        ml = b.lower.size
        R = b.resize.nonzero()[0]
        self.ml, self.nx = ml, ml + R.size
        self.kcol = np.full(ml, -1)  # column of k_c in x, -1 where frozen
        self.kcol[R] = ml + np.arange(R.size)
        over = pool.over(b.resize)
        self.G_R, self.rhs = over.G, over.rhs
        self.row_tol = 1e-9 * np.maximum(1.0, np.abs(self.rhs))
        self.work = self.violated(np.ones(R.size)) if seed else np.zeros(self.rhs.size, dtype=bool)

    def violated(self, k_R):
        """The pool rows (over k_R) violated at k_R, beyond the row tolerance."""
        return self.G_R @ k_R < self.rhs - self.row_tol

    def __call__(self, fix):
        while True:
            rel, k_R = self.solve(fix, self.work)
            if rel is None:
                return None
            bad = ~self.work & self.violated(k_R)
            if not bad.any():
                return rel
            self.work[bad] = True

    def system(self, fix, rows):
        """The node's QP: H, q, A, lo, hi (½xᵀHx + qᵀx, lo ≤ [x; Ax] ≤ hi), G, weights, free signs.

        ``rows``: boolean mask of the authority rows over k_R to include.
        """
        b, sg, ml, nx, lam, eps = self.b, self.sg, self.ml, self.nx, self.lam, self.eps
        s, lo_s, hi_s = sg.pattern(fix)
        F = (fix == 0).nonzero()[0]
        cF = sg.cols[F]
        f = F.size
        A, lo, hi, r0 = constraint_system(b, lo_s, hi_s, self.G_R[rows], self.rhs[rows], n_e=f, n_extra=3 * f)
        hi3 = sg.envelope_into(A[r0:], F, nx, cF, self.kcol[cF])
        e0 = nx + f + r0  # bounds of the envelope rows: e ∓ w ≥ 0, chord ≤ hi3
        lo[e0 : e0 + 2 * f], hi[e0 : e0 + 2 * f] = 0.0, np.inf
        lo[e0 + 2 * f :], hi[e0 + 2 * f :] = -np.inf, hi3
        G = np.zeros((b.u.size, nx + f))
        G[:, :ml] = b.Bl + b.Bnl * s
        G[:, nx:] = b.Bnl[:, cF]
        wt = np.zeros(nx + f)
        wt[:ml] = lam
        wt[cF] = wt[nx:] = lam / 2  # energy λ(w² + e²)/2 on the free columns (module doc)
        wt[ml:nx] = eps
        H = 2 * (G.T @ G + np.diag(wt))
        q = -2 * G.T @ b.u
        q[ml:nx] -= 2 * eps
        return H, q, A, lo, hi, G, wt, F

    def solve(self, fix, rows):
        """One QP of the node with the authority rows ``rows``: (Relaxation, k_R) or (None, None)."""
        b, ml, nx, eps = self.b, self.ml, self.nx, self.eps
        H, q, A, lo, hi, G, wt, F = self.system(fix, rows)
        self.stats["qp_solves"] += 1
        x = relaxed_qp(H, q, A, lo, hi, prox=False)
        if x is None:
            return None, None
        r = G @ x - b.u
        kk = x[ml:nx] - 1
        value = r @ r + wt[:ml] @ (x[:ml] ** 2) + wt[nx:] @ (x[nx:] ** 2) + eps * kk @ kk
        xF = x[self.sg.cols[F]]
        return Relaxation(float(value), rounded_signs(fix, F, xF), branch_scores(self.sg, F, xF, x[nx:])), x[
            ml:nx
        ]


def _search_pool(b, pool, lam, eps, stats, flags, rtol, atol):
    """The weighted eq 52 against the cut pool ``pool``, by branch and bound."""
    sg = _signs(b)

    def leaf(signs):
        sol, flag, count = solve_pattern(b, sg.pattern(signs), pool, "weighted", lam, eps)
        stats["qp_solves"] += count
        stats["patterns"] += 1
        if sol is None:
            flags.add(flag)
            return None
        return sol.objective(lam, eps), sol

    return search(sg.k, _Relaxations(b, sg, pool, lam, eps, stats), leaf, rtol=rtol, atol=atol)


def solve_exact_bnb(b, mode, lam, eps, tol, *, rtol=RTOL, atol=ATOL):
    """``sizing.exact.solve_exact`` (weighted mode) with the patterns searched by branch and bound.

    Same returns: ``(solution or None, status, reason, stats)``.
    """
    if mode != "weighted":
        raise ValueError("branch and bound covers the weighted mode only")
    pool = initial_pool(b)
    stats = {"patterns": 0, "qp_solves": 0, "cuts": 0}
    why = authority_infeasibility(b, pool, tol)
    if why:
        return None, "infeasible", why, stats
    for _ in range(MAX_ROUNDS):
        flags: set = set()
        res = _search_pool(b, pool, lam, eps, stats, flags, rtol, atol)
        if res.solution is None:
            bad = {f for f in flags if f != -1}
            if bad:
                return None, "failed", "QP solver: " + ", ".join(QP_FLAGS.get(f, str(f)) for f in bad), stats
            return None, "infeasible", infeasible_reason(b), stats
        cut = violated_cuts(b, res.solution.K, tol)
        if cut is None:
            return res.solution, "optimal", "", stats
        pool.add(*cut, b.required)
        stats["cuts"] = pool.cuts
    return None, "failed", f"cutting planes did not converge in {MAX_ROUNDS} rounds", stats
