"""Cases that leave the same problem share one solve per MDAO pass: the shared answers equal
the ones solved case by case, bit for bit, and sharing does happen on the paper's case."""

import numpy as np
import pytest

from ftsizing.mdao import load_setup
from ftsizing.mdao.boxes.failure_rank import case_rank
from ftsizing.mdao.boxes.sizing_allocation import size_cases
from ftsizing.mdao.boxes.xacai import case_indices, reference_index
from ftsizing.sizing import problem


@pytest.fixture(scope="module")
def su():
    return load_setup("paper_case_study")


def test_shared_xacai_answers_equal_case_by_case(su):
    memo = {}
    kw = dict(k_cap=su.k_cap, degenerate=su.degenerate)
    for case in su.cases:
        assert case_indices(su.vehicle, case, memo=memo, **kw) == case_indices(su.vehicle, case, **kw)
    assert 0 < len(memo) < len(su.cases)  # some cases share a failed system


def test_shared_sizing_results_equal_case_by_case(su, monkeypatch):
    rho = reference_index(su, su.vehicle)
    sizable = [
        case_indices(su.vehicle, c, k_cap=su.k_cap, degenerate=su.degenerate)[1] >= su.alpha_min * rho
        for c in su.cases
    ]
    solves = []
    solver = problem.solve_exact_bnb
    monkeypatch.setattr(problem, "solve_exact_bnb", lambda *a, **k: solves.append(1) or solver(*a, **k))
    kw = dict(alpha=su.alpha, sizing_options=su.sizing_options)
    shared = size_cases(su.vehicle, su.cases, rho, sizable, share=True, **kw)
    n_shared = len(solves)
    alone = size_cases(su.vehicle, su.cases, rho, sizable, **kw)
    assert 0 < n_shared < len(solves) - n_shared == sum(r is not None for r in alone)
    for case, a, b in zip(su.cases, shared, alone):
        if b is None:
            assert a is None
            continue
        assert a.failure == case == b.failure
        assert (a.status, a.reason, a.residual, a.xacai, a.authority, a.objective, a.active) == (
            b.status,
            b.reason,
            b.residual,
            b.xacai,
            b.authority,
            b.objective,
            b.active,
        )
        np.testing.assert_array_equal(a.K, b.K)
        np.testing.assert_array_equal(a.delta0, b.delta0)


def test_shared_rank_tests_equal_case_by_case(su):
    memo = {}
    K = np.ones(su.layout.m)
    for case in su.cases:
        assert case_rank(su.vehicle, case, K, None, tol=su.rank_tol, memo=memo) == case_rank(
            su.vehicle, case, K, None, tol=su.rank_tol
        )
    assert 0 < len(memo) < len(su.cases)
