"""Trim allocation (eq 48): exact sign enumeration vs multi-start SLSQP."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ftsizing as fts
from ftsizing.controllability.assessment import failure_state_matrix
from ftsizing.controllability.trim import trim_multistart


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_enumeration_never_worse_than_multistart(seed):
    rng = np.random.default_rng(seed)
    n, m = 4, 6
    Bl = rng.normal(size=(n, m))
    Bnl = np.where(rng.random((n, m)) < 0.4, rng.normal(size=(n, m)), 0.0)
    lower, upper = -rng.uniform(0.2, 1, m), rng.uniform(0.2, 1, m)
    u = rng.normal(size=n) * 2
    exact = fts.trim(Bl, Bnl, lower, upper, u)
    base = trim_multistart(Bl, Bnl, lower, upper, u, starts=8, seed=seed)
    assert exact.objective <= base.objective + 1e-9
    assert np.all(exact.delta >= lower - 1e-12) and np.all(exact.delta <= upper + 1e-12)


def test_nominal_cruise_trim(hybrid):
    t = fts.trim_case(hybrid, fts.FailureCase())
    assert t.residual < 1e-6
    # the pusher alone balances drag: τp = D / Ẋτp
    assert t.delta[hybrid.index("tau_p")] == pytest.approx(hybrid.u0[0] / 6.73, rel=1e-4)


def test_locked_and_lost_inputs_in_delta0(hybrid):
    case = fts.FailureCase.parse("rho1:lock@+25deg, tau2:loss")
    t = fts.trim_case(hybrid, case)
    assert t.delta[hybrid.index("rho1")] == pytest.approx(np.radians(25))
    assert t.delta[hybrid.index("tau2")] == 0.0
    assert t.residual < 1e-6


def test_failure_state_matrix_only_changes_first_column(hybrid):
    case = fts.FailureCase.parse("eta1:lock@+25deg")
    t = fts.trim_case(hybrid, case)
    A1 = failure_state_matrix(hybrid, case, t.delta)
    assert np.array_equal(A1[:, 1:], hybrid.A[:, 1:])
    effort = hybrid.effort(t.delta, full=True)
    np.testing.assert_allclose(A1[:, 0] - hybrid.A[:, 0], 2 / 19.0 * hybrid.B @ effort)
