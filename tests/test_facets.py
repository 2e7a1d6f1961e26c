"""Facet geometry: generalised cross products and the exact circle minimum."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ftsizing.controllability.facets import _circle_min_arcs, circle_min, generalised_cross, sphere_min


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_generalised_cross_is_orthogonal_with_volume_norm(n):
    rng = np.random.default_rng(n)
    M = rng.normal(size=(50, n, n - 1))
    xi = generalised_cross(M)
    np.testing.assert_allclose(np.einsum("pn,pnk->pk", xi, M), 0.0, atol=1e-10)
    gram = np.einsum("pnk,pnl->pkl", M, M)  # |ξ|² = det(MᵀM), the squared (n-1)-volume
    np.testing.assert_allclose((xi**2).sum(axis=1), np.linalg.det(gram), rtol=1e-9)


def _sampled(T, w, samples=200_000):
    t = np.linspace(0.0, np.pi, samples, endpoint=False)
    Z = np.stack([np.cos(t), np.sin(t)])
    return np.array([(w[i][:, None] * np.abs(T[i].T @ Z)).sum(axis=0).min() for i in range(len(T))])


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), c_scale=st.floats(0.0, 5.0))
def test_circle_min_shortcut_and_arcs_agree_and_are_exact(seed, c_scale):
    """Positive minima take the breakpoint shortcut, others the arcs; both are exact."""
    rng = np.random.default_rng(seed)
    q, J = 8, 7
    T = rng.normal(size=(q, 2, J))
    T[:, :, -1] *= c_scale  # the concave term |cᵀz| with weight −1
    w = np.hstack([rng.uniform(0.0, 1.0, (q, J - 1)), -np.ones((q, 1))])
    w[:, 0] = 0.0  # masked terms (a subset's own columns) have weight 0
    fast, z = circle_min(T, w)
    slow, _ = _circle_min_arcs(T, w)
    np.testing.assert_allclose(fast, slow, atol=1e-12)
    at_z = (w * np.abs(np.einsum("qkj,qk->qj", T, z))).sum(axis=1)
    np.testing.assert_allclose(at_z, fast, atol=1e-12)  # the minimiser attains it
    sampled = _sampled(T, w)
    assert np.all(sampled >= fast - 1e-12)
    assert np.all(sampled - fast <= 1e-3)


def test_sphere_min_in_three_dimensions_against_sampling():
    rng = np.random.default_rng(0)
    N = np.linalg.qr(rng.normal(size=(5, 3)))[0]
    A = rng.normal(size=(5, 6))
    w = np.r_[rng.uniform(0.2, 1.0, 5), -1.0]
    val, z = sphere_min(N, A, w)
    P = rng.normal(size=(3, 400_000))
    P /= np.linalg.norm(P, axis=0)
    sampled = (w[:, None] * np.abs(A.T @ (N @ P))).sum(axis=0).min()
    assert abs(np.linalg.norm(z) - 1.0) < 1e-12
    assert val <= sampled + 1e-12 and sampled - val < 5e-2
