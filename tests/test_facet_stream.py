"""The streamed facet pass (many effectors) against the array code and the enumeration it replaces."""

from math import comb

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability import authority, exact_index, max_xacai
from ftsizing.controllability.authority import _xacai_arrays, xacai_streamed
from ftsizing.controllability.facet_geometry import generator_scale
from ftsizing.controllability.facet_stream import (
    degenerate_cannot_bind,
    facet_distances,
    lexicographic_subsets,
    unrank_subsets,
)
from ftsizing.controllability.geometry import column_subsets

REL = 1e-10  # relative to the generator scale: the nested minors sum the terms in another order


def _problem(seed, n, m, *, even=False, rotors=False, parallel=0, spread=0.1):
    """Random (Bl, Bnl, limits, u0); ``rotors``: limits [0, T] and no even terms."""
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    Bnl = rng.normal(size=(n, m)) * 0.3 if even else np.zeros((n, m))
    for j in range(parallel):  # twin effectors: parallel columns make degenerate subsets
        size = rng.uniform(0.5, 2.0)
        Bl[:, j + 1], Bnl[:, j + 1] = size * Bl[:, j], size * Bnl[:, j]
    lower = np.zeros(m) if rotors else -rng.uniform(0.0, 1.0, m)
    upper = rng.uniform(0.5, 1.5, m)
    u0 = Bl @ (0.5 * (lower + upper)) + rng.normal(size=n) * spread
    return Bl, Bnl, lower, upper, u0


def test_subset_orders_agree():
    assert np.array_equal(lexicographic_subsets(11, 5), column_subsets(11, 5))
    S = column_subsets(12, 4)
    assert np.array_equal(unrank_subsets(12, 4, np.arange(len(S))), S)


@pytest.mark.parametrize("n, m", [(6, 9), (6, 12), (7, 10), (8, 11)])
@pytest.mark.parametrize("seed", range(4))
def test_streamed_distances_equal_the_array_code(n, m, seed):
    problem = _problem(seed, n, m, even=seed % 2 == 1, parallel=seed % 3)
    d, regular, full = facet_distances(*problem, rank_tol=1e-9)
    ref = _xacai_arrays(*problem, degenerate="skip")
    scale = generator_scale(*problem[:4])
    np.testing.assert_array_equal(~regular, ref.degenerate)
    np.testing.assert_allclose(d[regular], ref.distances[regular], rtol=0, atol=REL * scale)
    assert full == ref.full_rank


@pytest.mark.parametrize("seed", range(6))
def test_streamed_xacai_equals_the_array_code(seed):
    """n = 6 goes through the streamed pass; 'skip' always, 'min' where the bound holds."""
    problem = _problem(seed, 6, 11, even=seed % 2 == 1, parallel=1 if seed % 2 else 2, spread=0.3)
    for degenerate in ("skip", "min"):
        got = fts.xacai(*problem, degenerate=degenerate)
        ref = _xacai_arrays(*problem, degenerate=degenerate)
        assert got.value == pytest.approx(ref.value, abs=REL * generator_scale(*problem[:4]))


def test_degenerate_bound_holds_without_even_terms_inside():
    """Rotor-only, u0 inside: the least regular distance is the index even with degenerate subsets."""
    problem = _problem(5, 6, 12, rotors=True, parallel=3, spread=0.01)
    d, regular, full = facet_distances(*problem, rank_tol=1e-9)
    assert (~regular).any() and degenerate_cannot_bind(problem[1], d, regular, full)
    ref = _xacai_arrays(*problem, degenerate="min")
    assert ref.value > 0
    assert np.nanmin(ref.distances[ref.degenerate]) >= ref.value - 1e-12
    assert xacai_streamed(*problem, degenerate="min").value == pytest.approx(ref.value, rel=1e-12)


def test_degenerate_bound_refuses_even_terms_and_outside():
    """Planted violations: the bound is not claimed with even terms or with u0 outside."""
    Bl, Bnl, lower, upper, u0 = _problem(6, 6, 10, even=True, parallel=2)
    d, regular, full = facet_distances(Bl, Bnl, lower, upper, u0, rank_tol=1e-9)
    assert (~regular).any() and not degenerate_cannot_bind(Bnl, d, regular, full)
    assert xacai_streamed(Bl, Bnl, lower, upper, u0, degenerate="min") is None
    Bl, Bnl, lower, upper, u0 = _problem(6, 6, 10, rotors=True, parallel=2)
    far = u0 + 100 * np.abs(Bl).sum(axis=1)
    d, regular, full = facet_distances(Bl, Bnl, lower, upper, far, rank_tol=1e-9)
    assert not degenerate_cannot_bind(Bnl, d, regular, full)


def _max_by_lp(monkeypatch, *args, **kwargs):
    """max_xacai by the array code's path (the streamed certificate switched off)."""
    with monkeypatch.context() as mp:
        mp.setattr(max_xacai, "STREAM_MIN_AXES", 99)
        return max_xacai.max_xacai(*args, **kwargs)


@pytest.mark.parametrize("seed", range(6))
def test_streamed_max_over_k_equals_the_lp(monkeypatch, seed):
    """Rotors [0, T]: the certificate at the caps holds; the same value and K as the LP path."""
    problem = _problem(seed, 6, 10, rotors=True, parallel=seed % 2, spread=0.05)
    frozen = np.zeros(10, bool)
    frozen[seed % 10] = True
    got = fts.max_xacai(*problem, k_cap=2.5, frozen=frozen)
    ref = _max_by_lp(monkeypatch, *problem, k_cap=2.5, frozen=frozen)
    assert got.iterations == 0 and got.status == "optimal"
    assert got.value == pytest.approx(ref.value, rel=1e-12)
    assert np.array_equal(got.K, np.where(frozen, 1.0, 2.5))


@pytest.mark.parametrize("seed", range(4))
def test_streamed_max_falls_back_where_no_certificate(monkeypatch, seed):
    """Surfaces (ranges about 0) often need the LP: the streamed path hands over, same answer."""
    problem = _problem(seed, 6, 9, spread=0.2)
    got = fts.max_xacai(*problem, k_cap=2.0)
    ref = _max_by_lp(monkeypatch, *problem, k_cap=2.0)
    assert got.value == pytest.approx(ref.value, rel=1e-9, abs=1e-12)


def _exact_by_enumeration(*problem):
    original = exact_index.zonotope_index
    exact_index.zonotope_index = lambda *a: None
    try:
        return exact_index.exact_index(*problem, rtol=0.0)
    finally:
        exact_index.zonotope_index = original


@pytest.mark.parametrize("n, m", [(3, 6), (4, 9), (6, 10), (6, 14)])
@pytest.mark.parametrize("seed", range(4))
def test_exact_index_without_v_columns_is_the_acai(n, m, seed):
    """No V column: one facet pass; value, point and facet as the enumeration finds them.

    From ``ZONOTOPE_MIN_SUBSETS`` subsets (n = 6, m = 14: 2002) exact_index takes this
    path itself; below, the enumeration answers and zonotope_index is called here.
    """
    Bl, Bnl, lower, upper, u0 = _problem(seed, n, m, rotors=True, parallel=seed % 2, spread=0.05)
    if seed >= 2:  # even terms on columns that do not straddle 0: still one zonotope
        Bnl = np.random.default_rng(seed).normal(size=(n, m)) * 0.2
    large = comb(m, n - 1) >= exact_index.ZONOTOPE_MIN_SUBSETS
    got = (
        fts.exact_index(Bl, Bnl, lower, upper, u0)
        if large
        else exact_index.zonotope_index(Bl, Bnl, lower, upper, u0)
    )
    ref = _exact_by_enumeration(Bl, Bnl, lower, upper, u0)
    assert got.nodes == 0 and got.inside
    assert got.value == pytest.approx(ref.value, rel=1e-9)
    np.testing.assert_allclose(got.point, ref.point, atol=1e-9 * abs(ref.value))
    facet = got.facets[0]
    arm = Bl + np.sign(np.where(lower >= 0, 1.0, -1.0)) * Bnl
    np.testing.assert_allclose(arm @ facet.efforts, got.point, atol=1e-9)
    assert np.all(facet.efforts >= lower - 1e-12) and np.all(facet.efforts <= upper + 1e-12)


def test_exact_index_outside_keeps_the_enumeration(monkeypatch):
    """u0 outside the zonotope: the ACAI's sign rule is not a distance, the enumeration answers.

    A small vehicle with the one-pass gate opened (its threshold lowered to one subset), so
    that the enumeration outside stays quick; the answer equals the gate-closed one.
    """
    Bl, Bnl, lower, upper, u0 = _problem(1, 4, 8, rotors=True)
    far = u0 + 10 * np.abs(Bl).sum(axis=1)
    assert exact_index.zonotope_index(Bl, Bnl, lower, upper, far) is None
    closed = fts.exact_index(Bl, Bnl, lower, upper, far)
    monkeypatch.setattr(exact_index, "ZONOTOPE_MIN_SUBSETS", 1)
    got = fts.exact_index(Bl, Bnl, lower, upper, far)
    assert got.value < 0 and got.nodes > 0
    assert got.value == closed.value
    assert exact_index.zonotope_index(Bl, Bnl, lower, upper, u0) is not None  # inside: one pass


def test_lilium_class_verdicts_equal_the_array_path(monkeypatch):
    """The 18-fan variant, every single fan loss: the fast path gives the slow path's rows."""
    study = fts.load_scenario("lilium_class_18_hover")
    fast = fts.run_assessment(study)
    with monkeypatch.context() as mp:
        mp.setattr(max_xacai, "STREAM_MIN_AXES", 99)
        mp.setattr(authority, "xacai_streamed", lambda *a, **k: None)
        slow = fts.run_assessment(study)
    assert len(fast) == len(slow) == 19
    for a, b in zip(fast, slow):
        assert a["controllable"] == b["controllable"]
        assert a["xacai"] == pytest.approx(b["xacai"], rel=1e-9)
        assert a["max_xacai"] == pytest.approx(b["max_xacai"], rel=1e-9)
    assert {r["controllable"] for r in fast} == {True}


def test_vertex_enumeration_refuses_above_its_stated_size():
    """Six axes, 24 generators: the vertices are refused with the size; the volume needs none."""
    from ftsizing.allocation._zonotope import MAX_VERTEX_ROWS

    rng = np.random.default_rng(0)
    Z = fts.Zonotope(rng.normal(size=(6, 24)), np.zeros(24), np.ones(24))
    with pytest.raises(fts.InputError, match=f"{MAX_VERTEX_ROWS:,}"):
        _ = Z.vertices
    assert Z.volume > 0
    small = fts.Zonotope(rng.normal(size=(3, 6)), np.zeros(6), np.ones(6))
    assert small.vertices.shape == (2 * (1 + 5 + 10), 3)  # 2 Σ_{i<3} C(5, i) in general position
