"""Zonotope geometry against Qhull, and the linear allocator's reproduced set."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

from ftsizing import Zonotope
from ftsizing.allocation.attainable import LinearReproducedSet, afms, generalized_cross
from ftsizing.io.errors import InputError


def _box_image(B, lo, hi):
    corners = np.array(list(itertools.product(*zip(lo, hi))))
    return corners @ B.T


def _random_problem(rng, n, m):
    B = rng.normal(size=(n, m))
    return B, -rng.uniform(0.1, 1.0, m), rng.uniform(0.1, 1.0, m)


def _facets_match(A, b, hull, tol=1e-7):
    """Every Qhull facet (possibly triangulated) is one of ours, and vice versa."""
    ours = np.c_[A, -b] / np.abs(b).max()
    theirs = hull.equations / np.abs(hull.equations[:, -1]).max()
    used = set()
    for e in theirs:
        d = np.abs(ours - e).max(axis=1)
        k = int(np.argmin(d))
        if d[k] > tol:
            return False
        used.add(k)
    return len(used) == len(ours)


@pytest.mark.parametrize(
    ("n", "m", "seed"),
    [(3, 4, 0), (3, 9, 1), (3, 14, 2), (6, 7, 3), (6, 10, 4), pytest.param(6, 12, 5, marks=pytest.mark.slow)],
)
def test_volume_facets_vertices_match_qhull(n, m, seed):
    rng = np.random.default_rng(seed)
    B, lo, hi = _random_problem(rng, n, m)
    Z = Zonotope(B, lo, hi)
    hull = ConvexHull(_box_image(B, lo, hi))
    assert Z.volume == pytest.approx(hull.volume, rel=1e-9)
    A, b = Z.facets
    assert np.allclose(np.linalg.norm(A, axis=1), 1.0)
    assert _facets_match(A, b, hull)
    expect = np.sort(hull.points[hull.vertices], axis=0)
    assert np.allclose(np.sort(Z.vertices, axis=0), expect)
    # general position: the zonotope counts (Zaslavsky) hold
    assert len(A) == 2 * len(list(itertools.combinations(range(m), n - 1)))
    assert len(Z.vertices) == 2 * sum(len(list(itertools.combinations(range(m - 1), i))) for i in range(n))


@pytest.mark.slow
def test_volume_m14_6d_against_qhull():
    rng = np.random.default_rng(7)
    B, lo, hi = _random_problem(rng, 6, 14)
    Z = Zonotope(B, lo, hi)
    # Qhull on the 16384 corners is slow in 6-D: hull of the exact vertices instead
    hull = ConvexHull(Z.vertices)
    assert Z.volume == pytest.approx(hull.volume, rel=1e-9)
    assert len(hull.vertices) == len(Z.vertices)
    assert np.all(
        Z.contains(_box_image(B[:, :10], lo[:10], hi[:10]) + B[:, 10:] @ (0.5 * (lo[10:] + hi[10:])))
    )


def test_parallel_zero_and_coplanar_generators():
    rng = np.random.default_rng(11)
    B = rng.normal(size=(3, 6))
    B = np.c_[B, -2.0 * B[:, 0], np.zeros(3), 0.3 * B[:, 4] + 0.5 * B[:, 5]]
    B[:, 3] = 0.7 * B[:, 4] - 0.2 * B[:, 5]  # columns 3, 4, 5, 8 coplanar
    lo, hi = -rng.uniform(0.1, 1, 9), rng.uniform(0.1, 1, 9)
    Z = Zonotope(B, lo, hi)
    hull = ConvexHull(_box_image(B, lo, hi), qhull_options="Qt")
    assert Z.volume == pytest.approx(hull.volume, rel=1e-9)
    A, b = Z.facets
    assert _facets_match(A, b, hull)
    assert np.allclose(np.sort(Z.vertices, 0), np.sort(hull.points[hull.vertices], 0))
    assert np.allclose(Z.vertex_inputs @ B.T, Z.vertices)
    assert np.all((Z.vertex_inputs >= lo - 1e-12) & (Z.vertex_inputs <= hi + 1e-12))


def test_flat_set_has_zero_volume_and_an_area():
    rng = np.random.default_rng(5)
    B2 = rng.normal(size=(2, 5))
    B = np.r_[B2, [B2[0] - 3 * B2[1]]]  # rank 2 in R^3
    lo, hi = -np.ones(5), np.ones(5)
    Z = Zonotope(B, lo, hi)
    assert Z.dim == 2 and Z.volume == 0.0
    Q = np.linalg.svd(B)[0][:, :2]
    area = ConvexHull(_box_image(B, lo, hi) @ Q).volume
    assert Z.measure == pytest.approx(area, rel=1e-9)
    E, e = Z.equalities
    assert E.shape == (1, 3) and np.allclose(Z.vertices @ E.T, e)
    assert Z.contains(Z.vertices).all()
    off = Z.center + 0.1 * E[0]
    assert not Z.contains(off)
    assert Z.ray_intersection(E[0]) == 0.0  # leaves the affine hull


def test_contains_distance_and_rays():
    rng = np.random.default_rng(2)
    B, lo, hi = _random_problem(rng, 3, 8)
    Z = Zonotope(B, lo, hi)
    D = rng.normal(size=(400, 3))
    t = Z.ray_intersection(D)
    P = t[:, None] * D
    assert np.allclose(Z.distance_to_boundary(P), 0.0, atol=1e-8 * Z.scale.max())
    assert Z.contains(0.999 * P).all() and not Z.contains(1.001 * P).any()
    inside = 0.5 * P
    d_in = Z.distance_to_boundary(inside)
    assert np.all(d_in > 0)
    out = 1.5 * P[:5]
    d_out = Z.distance_to_boundary(out)
    assert np.all(d_out < 0)
    # exterior distance is the distance to the nearest point of Φ: no closer boundary point
    for p, d in zip(out, d_out):
        near = np.linalg.norm(P - p, axis=1).min()
        assert -d <= near + 1e-9
    # boundary inputs realise the boundary points within limits
    t2, U = Z.boundary_inputs(D)
    assert np.allclose(t2, t)
    assert np.allclose(U @ B.T, P, atol=1e-9 * Z.scale.max())
    assert np.all((U >= lo - 1e-12) & (U <= hi + 1e-12))


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 4), st.integers(0, 6), st.integers(0, 2**31 - 1))
def test_volume_equals_hull_property(n, extra, seed):
    rng = np.random.default_rng(seed)
    m = n + extra
    B, lo, hi = _random_problem(rng, n, m)
    Z = Zonotope(B, lo, hi)
    assert Z.volume == pytest.approx(ConvexHull(_box_image(B, lo, hi)).volume, rel=1e-8)
    assert Z.contains(Z.center)


def test_generalized_cross_is_orthogonal_with_det_norm():
    rng = np.random.default_rng(0)
    M = rng.normal(size=(50, 5, 4))
    c = generalized_cross(M)
    assert np.allclose(np.einsum("kij,ki->kj", M, c), 0.0)
    x = rng.normal(size=(50, 5))
    assert np.allclose(np.linalg.det(np.concatenate([M, x[:, :, None]], axis=2)), np.einsum("ki,ki->k", c, x))


def test_linear_reproduced_set_exact_volume():
    rng = np.random.default_rng(4)
    B, lo, hi = _random_problem(rng, 3, 7)
    P = np.linalg.pinv(B)
    L = LinearReproducedSet(B, lo, hi, P)
    # Π = B(box ∩ range Bᵀ): Monte Carlo check of its volume within Φ
    Z = Zonotope(B, lo, hi)
    from ftsizing.allocation.evaluation import sample_uniform

    S = sample_uniform(Z, 40000, rng)
    frac = L.contains(S).mean()
    assert L.volume / Z.volume == pytest.approx(frac, abs=4 * np.sqrt(frac * (1 - frac) / 40000))
    assert np.all(L.contains(L.vertices, atol=1e-7))
    assert L.dim == 3 and 0 < L.volume < Z.volume


def test_afms_axis_sets():
    rng = np.random.default_rng(1)
    B6 = rng.normal(size=(6, 9))
    lo, hi = -np.ones(9), np.ones(9)
    assert np.allclose(afms(B6, lo, hi, "longitudinal").B, B6[[0, 2, 4]])
    assert np.allclose(afms(B6, lo, hi, "lateral").B, B6[[1, 3, 5]])
    assert afms(B6, lo, hi, "full").n == 6
    with pytest.raises(InputError, match="axis set"):
        afms(B6, lo, hi, "sideways")


@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((np.ones((3, 4)), np.zeros(3), np.ones(4)), "expected 4 limits"),
        ((np.ones((3, 4)), np.ones(4), np.zeros(4)), "reversed limits"),
        ((np.array([[1.0, np.nan]]), np.zeros(2), np.ones(2)), "NaN"),
        ((np.ones(4), np.zeros(4), np.ones(4)), "2-D"),
        ((np.ones((2, 2)), [0, np.inf], [1, 1]), "finite"),
    ],
)
def test_bad_input(args, match):
    with pytest.raises(InputError, match=match):
        Zonotope(*args)


def test_bad_points():
    Z = Zonotope(np.eye(3), -np.ones(3), np.ones(3))
    with pytest.raises(InputError, match="length 3"):
        Z.contains([1.0, 2.0])
    with pytest.raises(InputError, match="not in the attainable set"):
        Z.ray_intersection([1.0, 0, 0], origin=[5.0, 0, 0])
