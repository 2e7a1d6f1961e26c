"""Box-constrained least squares that reach their optimum (``controllability.least_squares``)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import lsq_linear

import ftsizing as fts
from ftsizing.controllability.least_squares import bvls
from ftsizing.controllability.trim import trim_multistart


def _case_358():
    """The random trim problem on which SciPy's BVLS stopped on its default budget."""
    rng = np.random.default_rng(358)
    n, m = 4, 6
    Bl = rng.normal(size=(n, m))
    Bnl = np.where(rng.random((n, m)) < 0.4, rng.normal(size=(n, m)), 0.0)
    lower, upper = -rng.uniform(0.2, 1, m), rng.uniform(0.2, 1, m)
    u = rng.normal(size=n) * 2
    return Bl, Bnl, lower, upper, u


def _kkt_violation(A, b, x, lower, upper):
    """Largest violation of the box-constrained optimality conditions at x."""
    g = A.T @ (A @ x - b)
    at_lower, at_upper = np.isclose(x, lower), np.isclose(x, upper)
    free = ~(at_lower | at_upper)
    return max(
        np.abs(g[free]).max(initial=0.0),
        (-g[at_lower]).max(initial=0.0),  # at a lower bound the gradient points inward (g >= 0)
        g[at_upper].max(initial=0.0),
    )


def test_the_trim_that_scipy_bvls_left_unfinished():
    Bl, Bnl, lower, upper, u = _case_358()
    exact = fts.trim(Bl, Bnl, lower, upper, u, sign_search="enumerate")
    base = trim_multistart(Bl, Bnl, lower, upper, u, starts=8, seed=358)
    assert exact.objective <= base.objective + 1e-9
    assert fts.trim(Bl, Bnl, lower, upper, u).objective == pytest.approx(exact.objective, abs=1e-12)


def test_scipy_bvls_default_budget_is_what_failed():
    """The planted failure: SciPy's own default stops early here (status 0), bvls does not."""
    Bl, Bnl, lower, upper, u = _case_358()
    s = np.array([1.0, 1.0, 1.0, -1.0, -1.0, 1.0])
    lo, hi = lower.copy(), upper.copy()
    lo[[1, 2, 5]] = 0.0
    M = np.vstack([Bl + Bnl * s, 1e-3 * np.eye(6)])
    y = np.concatenate([u, np.zeros(6)])
    plain = lsq_linear(M, y, bounds=(lo, hi), method="bvls", tol=1e-12)
    assert plain.status == 0 and _kkt_violation(M, y, plain.x, lo, hi) > 1e-3
    assert _kkt_violation(M, y, bvls(M, y, lo, hi), lo, hi) < 1e-9


@pytest.mark.parametrize("seed", range(40))
def test_bvls_meets_the_optimality_conditions(seed):
    rng = np.random.default_rng(seed)
    r, m = rng.integers(2, 9), rng.integers(2, 9)
    A, b = rng.normal(size=(r, m)), rng.normal(size=r) * 3
    lower = -rng.uniform(0, 1, m)
    upper = lower + rng.uniform(0, 2, m)
    x = bvls(A, b, lower, upper)
    assert np.all(x >= lower - 1e-12) and np.all(x <= upper + 1e-12)
    assert _kkt_violation(A, b, x, lower, upper) < 1e-8 * max(1.0, np.abs(A.T @ b).max())
