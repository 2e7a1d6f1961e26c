"""The streamed sizing (facets selected, all checked at each solution) against the full facet pool.

Above ``STREAM_MIN_SUBSETS`` facet subsets the sizing holds only the facets that can
bind: the tightest at K = 1 and those found short of the requirement at a solution.
On the 18-fan Lilium-class vehicle (6 188 subsets per single loss, below the
threshold) both paths run by moving the threshold, and give the same K_max.
"""

from __future__ import annotations

import numpy as np
import pytest

import ftsizing as fts
import ftsizing.sizing.cut_pool as cut_pool
import ftsizing.sizing.problem as problem
from conftest import scenario_with


@pytest.fixture(scope="module")
def lilium_18(tmp_path_factory):
    folder = tmp_path_factory.mktemp("scenario")
    failures = ["none", "cr2:loss", "wr4:loss", "wr6:loss", "wl1:loss"]
    sizing = {"cases": [{"alpha": 0.25}]}
    return scenario_with(folder, "lilium_class_18_hover", failures=failures, sizing=sizing)


def _size(study, monkeypatch, threshold, batch=cut_pool.STREAM_BATCH):
    with monkeypatch.context() as mp:
        mp.setattr(cut_pool, "STREAM_MIN_SUBSETS", threshold)
        mp.setattr(cut_pool, "STREAM_BATCH", batch)
        return fts.size(study).cases[0]


@pytest.mark.parametrize("batch", [2_000, 1])
def test_streamed_sizing_gives_the_kmax_of_the_full_pool(lilium_18, monkeypatch, batch):
    full = _size(lilium_18, monkeypatch, 10**12)
    streamed = _size(lilium_18, monkeypatch, 0, batch)
    assert [r.status for r in streamed.results] == [r.status for r in full.results]
    assert any(r.K.max() > 1.01 for r in full.results)  # something is resized
    for a, b in zip(full.results, streamed.results):
        np.testing.assert_allclose(b.K, a.K, rtol=1e-9, atol=1e-12)
        assert b.authority >= b.required * (1 - 1e-9)
    assert streamed.kmax_driver == full.kmax_driver
    for name, k in full.kmax.items():
        assert streamed.kmax[name] == pytest.approx(k, rel=1e-9)


def _loosest_first(tightest):
    """A start from the 50 loosest facets at K = 1 (the binding ones left out), then as usual."""

    def pick(d, regular, chosen):
        if len(chosen):
            return tightest(d, regular, chosen)
        return np.sort(np.argsort(np.where(regular, -d, np.inf))[:50]).astype(np.int64)

    return pick


def test_the_rounds_add_the_facets_found_short_at_the_solution(lilium_18, monkeypatch):
    """Started from the loosest facets, the first solution leaves the binding ones short
    (planted: K from that round alone misses the requirement); the rounds add them and
    end at the full pool's K."""
    from ftsizing.controllability.facet_stream import facet_distances
    from ftsizing.sizing.cut_pool import selected_geometry
    from ftsizing.sizing.sign_bnb import solve_exact_bnb

    veh = lilium_18.sizing_vehicle()
    ref = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0, degenerate="skip").value
    kw = {"alpha": 0.25, "rho_ref": ref, "degenerate": "skip"}
    full = fts.size_case(veh, "cr2:loss", **kw)
    monkeypatch.setattr(cut_pool, "tightest_facets", _loosest_first(cut_pool.tightest_facets))
    b = problem.bind(veh, "cr2:loss", **kw, geometry=False)
    d, regular, full_rank = facet_distances(b.Bl, b.Bnl, b.lower, b.upper, b.u, rank_tol=cut_pool.RANK_TOL)
    first = cut_pool.tightest_facets(d, regular, np.zeros(0, np.int64))
    geo = selected_geometry(b.Bl, b.Bnl, b.lower, b.upper, first, full_rank)
    sol, *_ = solve_exact_bnb(problem.replace(b, geo=geo), "weighted", problem.LAMBDA, problem.EPSILON, 1e-9)
    one_round = fts.xacai(b.Bl * sol.K, b.Bnl * sol.K, b.lower, b.upper, b.u, degenerate="skip").value
    assert one_round < b.required * (1 - 1e-3)
    monkeypatch.setattr(cut_pool, "STREAM_MIN_SUBSETS", 0)
    r = fts.size_case(veh, "cr2:loss", **kw)
    assert r.ok and r.authority >= r.required * (1 - 1e-9)
    np.testing.assert_allclose(r.K, full.K, rtol=1e-9, atol=1e-12)
