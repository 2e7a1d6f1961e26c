"""The seven allocators: formulations, statuses, limits, and the two forms of direct allocation."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog, lsq_linear

from ftsizing import Zonotope
from ftsizing.allocation import ALLOCATORS, available_allocators, get_allocator
from ftsizing.io.errors import InputError

NAMES = available_allocators()


def _problem(seed, n=3, m=8):
    rng = np.random.default_rng(seed)
    B = rng.normal(size=(n, m))
    lo, hi = -rng.uniform(0.2, 1.0, m), rng.uniform(0.2, 1.0, m)
    return rng, B, lo, hi


def _commands(rng, Z, k, scale):
    D = rng.normal(size=(k, Z.n))
    return D * (Z.ray_intersection(D) * scale)[:, None]


def test_registry():
    assert NAMES == [
        "pseudoinverse",
        "weighted_pseudoinverse",
        "redistributed_pseudoinverse",
        "sign_preserving",
        "direct_allocation",
        "mixed_l1",
        "wls_active_set",
    ]
    assert get_allocator("mixed_l1") is ALLOCATORS["mixed_l1"]
    assert [n for n in NAMES if get_allocator(n).linear] == ["pseudoinverse", "weighted_pseudoinverse"]
    with pytest.raises(InputError, match="unknown allocator"):
        get_allocator("magic")
    with pytest.raises(InputError, match="not a linear allocator"):
        get_allocator("mixed_l1").matrix(np.eye(2), -np.ones(2), np.ones(2))


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    n=st.sampled_from([2, 3, 4]),
    extra=st.integers(1, 7),
    scale=st.floats(0.05, 1.6),
)
def test_success_implies_within_limits_and_reproduced(seed, n, extra, scale):
    rng, B, lo, hi = _problem(seed, n, n + extra)
    Z = Zonotope(B, lo, hi)
    V = _commands(rng, Z, 12, scale)
    for name in NAMES:
        res = get_allocator(name).allocate_many(B, lo, hi, V)
        ok = res.success
        assert np.all((res.U[ok] >= lo - 1e-7 * (hi - lo)) & (res.U[ok] <= hi + 1e-7 * (hi - lo)))
        assert np.allclose(res.U[ok] @ B.T, V[ok], atol=1e-6 * Z.scale.max())
        assert set(res.status[~ok]) <= {"limits_violated", "saturated", "not_converged", "solver_error"}
        if scale > 1.0 + 1e-9:  # outside Φ: nobody may claim success
            assert not ok.any()


@pytest.mark.parametrize("name", ["sign_preserving", "direct_allocation", "mixed_l1", "wls_active_set"])
def test_optimising_allocators_reproduce_all_of_phi(name):
    rng, B, lo, hi = _problem(3, 3, 10)
    Z = Zonotope(B, lo, hi)
    V = np.vstack([Z.vertices, _commands(rng, Z, 200, rng.uniform(0, 0.999, 200))])
    res = get_allocator(name).allocate_many(B, lo, hi, V, rtol_v=1e-5)
    assert res.success.all(), dict(zip(*np.unique(res.status.astype(str), return_counts=True)))


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(4, 14))
def test_geometric_direct_allocation_equals_lp(seed, m):
    rng, B, lo, hi = _problem(seed, 3, m)
    V = rng.normal(size=(15, 3)) * rng.uniform(0.1, 3.0, (15, 1)) * np.abs(B).sum(axis=1).max() / 3
    da = get_allocator("direct_allocation")
    geo = da.allocate_many(B, lo, hi, V, method="geometric")
    lp = da.allocate_many(B, lo, hi, V, method="lp")
    ref = da.allocate_many(B, lo, hi, V, method="linprog")
    assert np.allclose(geo.info["scale"], lp.info["scale"], rtol=1e-7)
    assert np.allclose(geo.info["scale"], ref.info["scale"], rtol=1e-7)
    assert np.array_equal(geo.success, lp.success)
    assert np.allclose(geo.achieved, lp.achieved, atol=1e-7 * np.abs(V).max())
    # general position: the boundary input is unique, so the inputs agree too
    assert np.allclose(geo.U, lp.U, atol=1e-6 * (hi - lo).max())


def test_direct_allocation_geometric_in_6d_and_flat():
    rng, B, lo, hi = _problem(8, 6, 11)
    V = rng.normal(size=(40, 6))
    da = get_allocator("direct_allocation")
    g, l = da.allocate_many(B, lo, hi, V), da.allocate_many(B, lo, hi, V, method="lp")
    assert np.allclose(g.info["scale"], l.info["scale"], rtol=1e-7)
    Bf = np.r_[B[:2], [B[0] + B[1]]]  # rank 2 in R^3
    Vf = rng.normal(size=(20, 2)) @ Bf[:2] @ np.linalg.pinv(Bf[:2]) @ np.eye(2, 3)
    Vf = np.c_[Vf[:, :2], Vf[:, 0] + Vf[:, 1]] * 2.0
    g, l = da.allocate_many(Bf, lo, hi, Vf), da.allocate_many(Bf, lo, hi, Vf, method="lp")
    assert np.allclose(g.info["scale"], l.info["scale"], rtol=1e-6)
    off = da.allocate(Bf, lo, hi, [1.0, 0.0, 0.0])  # leaves the plane: not attainable
    assert not off.success and off.info["scale"] == pytest.approx(0.0, abs=1e-9)


def test_direct_allocation_preserves_direction_when_saturated():
    rng, B, lo, hi = _problem(4)
    Z = Zonotope(B, lo, hi)
    v = _commands(rng, Z, 1, 2.0)[0]
    r = get_allocator("direct_allocation").allocate(B, lo, hi, v)
    assert r.status == "saturated" and r.info["scale"] == pytest.approx(0.5, rel=1e-9)
    assert np.allclose(r.achieved, 0.5 * v)


def test_pseudoinverses_are_minimum_norm_and_ignore_limits():
    rng, B, lo, hi = _problem(5)
    v = rng.normal(size=3)
    r = get_allocator("pseudoinverse").allocate(B, lo, hi, 50 * v)
    assert np.allclose(r.u, np.linalg.lstsq(B, 50 * v, rcond=None)[0])
    assert r.status == "limits_violated" and not r.success
    w = rng.uniform(0.5, 2.0, 8)
    rw = get_allocator("weighted_pseudoinverse").allocate(B, lo, hi, v, weights=w)
    # min ||W u|| s.t. B u = v, by the KKT system
    K = np.block([[np.diag(2 * w**2), B.T], [B, np.zeros((3, 3))]])
    assert np.allclose(rw.u, np.linalg.solve(K, np.r_[np.zeros(8), v])[:8])
    clipped = get_allocator("pseudoinverse").allocate(B, lo, hi, 50 * v, clip=True)
    assert clipped.status == "saturated" and np.all((clipped.u >= lo) & (clipped.u <= hi))


def test_redistributed_pseudoinverse_always_within_limits():
    rng, B, lo, hi = _problem(6)
    Z = Zonotope(B, lo, hi)
    V = _commands(rng, Z, 300, 1.3)
    res = get_allocator("redistributed_pseudoinverse").allocate_many(B, lo, hi, V)
    assert np.all((res.U >= lo - 1e-12) & (res.U <= hi + 1e-12))
    assert np.all(res.iterations <= 9)
    small = get_allocator("redistributed_pseudoinverse").allocate(B, lo, hi, V[0] * 1e-3)
    assert np.allclose(small.u, np.linalg.pinv(B) @ (V[0] * 1e-3))  # nothing saturates


def test_sign_preserving_keeps_signs_and_magnitudes():
    rng, B, lo, hi = _problem(7)
    Z = Zonotope(B, lo, hi)
    V = _commands(rng, Z, 100, 1.8)
    res = get_allocator("sign_preserving").allocate_many(B, lo, hi, V)
    A = res.achieved
    tol = 1e-6 * Z.scale
    assert np.all(A * np.sign(V) >= -tol)
    assert np.all(np.abs(A) <= np.abs(V) + tol)
    assert not res.success.any() and set(res.status) == {"saturated"}


def test_mixed_l1_minimises_the_absolute_error():
    rng, B, lo, hi = _problem(9)
    Z = Zonotope(B, lo, hi)
    S = Z.scale
    for v in _commands(rng, Z, 5, 1.5):
        r = get_allocator("mixed_l1").allocate(B, lo, hi, v, eps=1e-9)
        m, n = 8, 3  # min Σ|e_i|/s_i over e = B u - v, u in the box
        A = np.c_[B / S[:, None], -np.eye(n), np.eye(n)]
        ref = linprog(
            np.r_[np.zeros(m), np.ones(2 * n)],
            A_eq=A,
            b_eq=v / S,
            bounds=[*zip(lo, hi), *[(0, None)] * (2 * n)],
            method="highs",
        )
        assert np.sum(np.abs(r.achieved - v) / S) == pytest.approx(ref.fun, rel=1e-6, abs=1e-9)


def test_wls_active_set_matches_bounded_least_squares():
    rng, B, lo, hi = _problem(10)
    Z = Zonotope(B, lo, hi)
    S, span = Z.scale, hi - lo
    gamma = 1e4
    for v in _commands(rng, Z, 6, 1.4):
        r = get_allocator("wls_active_set").allocate(B, lo, hi, v, gamma=gamma)
        A = np.vstack([np.sqrt(gamma) * B / S[:, None], np.diag(1 / span)])
        b = np.r_[np.sqrt(gamma) * v / S, np.zeros(8)]
        ref = lsq_linear(A, b, bounds=(lo, hi), method="bvls", tol=1e-14)
        assert np.allclose(r.u, ref.x, atol=1e-8)


def test_trim_outside_limits_is_a_status():
    B = np.eye(2)
    r = get_allocator("direct_allocation").allocate(B, [0.1, -1], [1, 1], [0.5, 0])
    assert r.status == "trim_outside_limits" and not r.success


def test_zero_range_effector_is_not_used():
    rng, B, lo, hi = _problem(12)
    lo[2] = hi[2] = 0.0  # parked
    v = 0.2 * _commands(rng, Zonotope(B, lo, hi), 1, 1.0)[0]
    for name in NAMES:
        r = get_allocator(name).allocate(B, lo, hi, v)
        if r.success:
            assert r.u[2] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((np.ones((3, 4)), -np.ones(4), np.ones(4), np.ones(2)), "length 3"),
        ((np.ones((3, 4)), -np.ones(3), np.ones(4), np.ones(3)), "expected 4 limits"),
        ((np.ones((3, 4)), np.ones(4), -np.ones(4), np.ones(3)), "reversed limits"),
        ((np.ones((3, 4)), -np.ones(4), np.ones(4), [1.0, np.nan, 0.0]), "NaN"),
        ((np.full((3, 4), np.nan), -np.ones(4), np.ones(4), np.ones(3)), "NaN"),
    ],
)
def test_bad_input(name, args, match):
    with pytest.raises(InputError, match=match):
        get_allocator(name).allocate(*args)


def test_bad_options():
    B, lo, hi = np.eye(2), -np.ones(2), np.ones(2)
    with pytest.raises(InputError, match="positive"):
        get_allocator("weighted_pseudoinverse").allocate(B, lo, hi, [0, 0], weights=[1, -1])
    with pytest.raises(InputError, match="unknown method"):
        get_allocator("direct_allocation").allocate(B, lo, hi, [0, 0], method="simplex")
    with pytest.raises(InputError, match="allocate_many"):
        get_allocator("pseudoinverse").allocate(B, lo, hi, [[0, 0], [1, 1]])
