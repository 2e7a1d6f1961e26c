"""ACAI / XACAI / rank test: properties and cross-checks against slow obvious methods."""

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import ftsizing as fts
from ftsizing.controllability.facet_geometry import abs_range
from ftsizing.controllability.rank import ctrb, kalman_rank

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import xacai_per_subset_loop

TOL = 1e-9


def _random_problem(seed, n=4, m=7, even=True):
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    Bnl = np.where(rng.random((n, m)) < 0.3, rng.normal(size=(n, m)), 0.0) if even else np.zeros((n, m))
    Bl = np.where(Bnl != 0, 0.0, Bl)
    lower = -rng.uniform(0.2, 1.0, m)
    upper = rng.uniform(0.2, 1.0, m)
    return Bl, Bnl, lower, upper


seeds = st.integers(min_value=0, max_value=2**31 - 1)


@settings(max_examples=40, deadline=None)
@given(seed=seeds, n=st.integers(2, 4), extra=st.integers(1, 4))
def test_acai_is_distance_to_zonotope_boundary(seed, n, extra):
    """Inside Ω, ACAI = min over Qhull's facets of (offset − normal·u0); offsets from an LP."""
    m = n + extra
    B, _, lower, upper = _random_problem(seed, n, m, even=False)
    rng = np.random.default_rng(seed + 1)
    f0 = rng.uniform(lower * 0.5, upper * 0.5)
    u0 = B @ f0
    corners = np.array(np.meshgrid(*[[lo, hi] for lo, hi in zip(lower, upper)])).reshape(m, -1)
    hull = ConvexHull((B @ corners).T)
    normals, offsets = hull.equations[:, :-1], -hull.equations[:, -1]
    for xi, off in zip(normals[:5], offsets[:5]):  # support function by LP over the box
        lp = linprog(-(xi @ B), bounds=list(zip(lower, upper)), method="highs")
        assert -lp.fun == pytest.approx(off, abs=1e-7)
    distance = np.min(offsets - normals @ u0)
    assert fts.acai(B, lower, upper, u0).value == pytest.approx(distance, abs=1e-7)


@settings(max_examples=25, deadline=None)
@given(seed=seeds)
def test_xacai_matches_per_subset_loop(seed):
    Bl, Bnl, lower, upper = _random_problem(seed)
    u0 = Bl @ np.random.default_rng(seed).uniform(lower, upper) * 0.3
    fast = fts.xacai(Bl, Bnl, lower, upper, u0).value
    assert fast == pytest.approx(xacai_per_subset_loop(Bl, Bnl, lower, upper, u0), abs=1e-9)


@pytest.mark.parametrize("seed", range(6))
def test_degenerate_exact_min_vs_sampled(hybrid, seed):
    """Every degenerate subset's exact minimum against dense sampling of its null-space circle."""
    v = hybrid
    rng = np.random.default_rng(seed)
    u0 = v.u0 + rng.normal(scale=1.0, size=4)
    K = rng.uniform(1, 2, v.m)
    exact = fts.xacai(v.Bl * K, v.Bnl * K, v.lower, v.upper, u0)
    sampled = xacai_per_subset_loop(v.Bl * K, v.Bnl * K, v.lower, v.upper, u0, samples=40000, distances=True)
    deg = exact.degenerate
    assert deg.sum() == 16  # {ρ1, ρ2} or {η1, η2} with one more column
    # Sampling can only overestimate a minimum, by at most h's Lipschitz constant on the
    # circle times the largest distance to a sample (half the angular step).
    alo, ahi = abs_range(v.lower, v.upper)
    Fc = v.Bl @ (K * (v.lower + v.upper) / 2) + v.Bnl @ (K * (alo + ahi) / 2)
    lipschitz = (
        0.5
        * K
        * ((v.upper - v.lower) * np.linalg.norm(v.Bl, axis=0) + (ahi - alo) * np.linalg.norm(v.Bnl, axis=0))
    ).sum() + np.linalg.norm(Fc - u0)
    gap = sampled[deg] - exact.distances[deg]
    assert np.all(gap >= -1e-12)
    assert np.all(gap <= lipschitz * np.pi / 40000 / 2 + 1e-12)
    np.testing.assert_allclose(sampled[~deg], exact.distances[~deg], atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(seed=seeds)
def test_xacai_without_even_terms_is_acai(seed):
    Bl, _, lower, upper = _random_problem(seed, even=False)
    u0 = np.random.default_rng(seed).normal(size=4)
    a = fts.acai(Bl, lower, upper, u0).value
    x = fts.xacai(Bl, np.zeros_like(Bl), lower, upper, u0).value
    assert a == x
    assert a == pytest.approx(xacai_per_subset_loop(Bl, 0 * Bl, lower, upper, u0), abs=1e-9)


@settings(max_examples=30, deadline=None)
@given(seed=seeds)
def test_invariant_under_effector_permutation(seed):
    Bl, Bnl, lower, upper = _random_problem(seed)
    u0 = np.random.default_rng(seed).normal(size=4) * 0.5
    perm = np.random.default_rng(seed + 7).permutation(Bl.shape[1])
    a = fts.xacai(Bl, Bnl, lower, upper, u0).value
    b = fts.xacai(Bl[:, perm], Bnl[:, perm], lower[perm], upper[perm], u0).value
    assert b == pytest.approx(a, abs=1e-10)


@settings(max_examples=30, deadline=None)
@given(seed=seeds, c=st.floats(0.1, 10.0))
def test_one_homogeneous_in_B_and_in_limits(seed, c):
    Bl, Bnl, lower, upper = _random_problem(seed)
    u0 = np.random.default_rng(seed).normal(size=4) * 0.5
    a = fts.xacai(Bl, Bnl, lower, upper, u0).value
    assert fts.xacai(c * Bl, c * Bnl, lower, upper, c * u0).value == pytest.approx(c * a, abs=1e-9 * c)
    assert fts.xacai(Bl, Bnl, c * lower, c * upper, c * u0).value == pytest.approx(c * a, abs=1e-9 * c)


def test_rank_deficient_effectiveness_gives_zero():
    B = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0]])
    assert fts.acai(B, -np.ones(3), np.ones(3), np.zeros(2)).value == 0.0


def test_sign_rule_outside():
    # u0 outside Ω: the index is −min |d_k| (Du et al.)
    B = np.eye(2)
    r = fts.acai(B, np.zeros(2), np.ones(2), np.array([2.0, 0.5]))
    assert r.value == pytest.approx(-0.5)


@settings(max_examples=40, deadline=None)
@given(seed=seeds, inputs=st.integers(1, 2), uncontrollable=st.booleans())
def test_pbh_agrees_with_kalman(seed, inputs, uncontrollable):
    rng = np.random.default_rng(seed)
    nx = 4
    A = rng.normal(size=(nx, nx))
    B = rng.normal(size=(nx, inputs))
    if uncontrollable:  # put B in an A-invariant subspace of dimension < nx
        T = np.linalg.qr(rng.normal(size=(nx, nx)))[0]
        A = (
            T
            @ np.block(
                [
                    [rng.normal(size=(2, 2)), rng.normal(size=(2, 2))],
                    [np.zeros((2, 2)), rng.normal(size=(2, 2))],
                ]
            )
            @ T.T
        )
        B = T @ np.vstack([rng.normal(size=(2, inputs)), np.zeros((2, inputs))])
    s = np.linalg.svd(ctrb(A, B), compute_uv=False)
    if not uncontrollable and s[-1] / s[0] < 1e-6:
        return  # not well conditioned enough for the Kalman side to be trusted
    kal, _ = kalman_rank(A, B, tol=1e-8)
    assert fts.pbh_rank(A, B).full == (kal == nx) == (not uncontrollable)


def test_cruise_model_kalman_is_ill_conditioned_pbh_is_not(hybrid):
    Bin = hybrid.B @ hybrid.Bf_full
    _, cond = kalman_rank(hybrid.A, Bin)
    assert cond < 1e-6
    assert fts.pbh_rank(hybrid.A, Bin).margin > 1e-4


def test_max_xacai_bounds_and_monotone(hybrid):
    v = hybrid
    base = fts.xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0).value
    r1 = fts.max_xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0, k_cap=1.0)
    r3 = fts.max_xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0, k_cap=3.0)
    assert r1.value == pytest.approx(base, abs=1e-9)
    assert r3.value >= r1.value
    # the LP's optimum is achieved: recompute XACAI at its K
    at = fts.xacai(v.Bl * r3.K, v.Bnl * r3.K, v.lower, v.upper, v.u0).value
    assert at == pytest.approx(r3.value, abs=1e-7)
    assert np.all((r3.K >= 1 - 1e-9) & (r3.K <= 3 + 1e-9))


def _lp_only(Bl, Bnl, lower, upper, u0, k_cap, frozen):
    """max_xacai by its LP and cutting planes, without the K = k_cap certificate."""
    from ftsizing.controllability import facet_geometry as fg
    from ftsizing.controllability import max_xacai as mx

    geo = fg.facet_geometry(Bl, Bnl, lower, upper)
    scale = fg.generator_scale(Bl * k_cap, Bnl * k_cap, lower, upper)
    k_cap = np.broadcast_to(np.asarray(k_cap, float), (Bl.shape[1],))
    return mx._max_xacai_lp(
        geo, Bl, Bnl, lower, upper, u0, k_cap, frozen, "min", (~geo.regular).any(), scale, 1e-9, 100
    )


def test_max_xacai_certificate_at_cap_against_lp():
    """Where K = k_cap is certified optimal (no LP), its value is the LP's to 1e-12."""
    certified = 0
    for seed in range(150):
        rng = np.random.default_rng(seed)
        n, m = int(rng.integers(3, 5)), int(rng.integers(5, 9))
        Bl, Bnl, lower, upper = _random_problem(seed, n, m)
        if seed % 3 == 0:  # two parallel columns: degenerate subsets and their cuts
            Bl[:, 1], Bnl[:, 1] = 0.7 * Bl[:, 0], 0.7 * Bnl[:, 0]
        u0 = 0.2 * rng.normal(size=n)
        frozen = rng.random(m) < 0.25
        k_cap = rng.uniform(1.0, 3.0, m) if seed % 2 else 2.0
        got = fts.max_xacai(Bl, Bnl, lower, upper, u0, k_cap=k_cap, frozen=frozen)
        ref = _lp_only(Bl, Bnl, lower, upper, u0, k_cap, frozen)
        assert got.value == pytest.approx(ref.value, rel=1e-12, abs=1e-12), seed
        if got.iterations == 0:
            certified += 1
            assert np.array_equal(got.K, np.where(frozen, 1.0, k_cap))
            assert got.value == pytest.approx(
                fts.xacai(Bl * got.K, Bnl * got.K, lower, upper, u0).value, rel=1e-12
            )
    assert 20 <= certified <= 140  # both paths are exercised


def test_max_xacai_against_random_search(hybrid):
    v = hybrid.without(["tau3"])
    u0 = fts.FailureCase.parse("rho1:lock@+25deg").u0_prime(hybrid)
    frozen = np.isin(v.names, ["rho1", "rho2"])
    lp = fts.max_xacai(v.Bl, v.Bnl, v.lower, v.upper, u0, k_cap=2.0, frozen=frozen).value
    rng = np.random.default_rng(3)
    for _ in range(200):
        K = np.where(frozen, 1.0, rng.uniform(1, 2, v.m))
        assert fts.xacai(v.Bl * K, v.Bnl * K, v.lower, v.upper, u0).value <= lp + 1e-9
