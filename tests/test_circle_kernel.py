"""The compiled circle minimum (circle_kernel) against the array form (facets.circle_min)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ftsizing.controllability.circle_kernel import circle_min_batch
from ftsizing.controllability.facets import circle_min


def _h(T, w, z):
    return (w * np.abs(np.einsum("qkj,qk->qj", T, z))).sum(axis=1)


def _problems(seed, c_scale, q=12, J=9):
    """Random circles: weight-0 (own) and all-zero terms, a concave |cᵀz| term of weight −1."""
    rng = np.random.default_rng(seed)
    T = rng.normal(size=(q, 2, J))
    T[:, :, -1] *= c_scale
    T[: q // 3, :, 1] = 0.0  # an even column absent on these axes
    T[q // 2 :, :, 2] = 0.4 * T[q // 2 :, :, 3]  # parallel terms: coinciding breakpoints
    w = np.hstack([rng.uniform(0.0, 1.0, (q, J - 1)), -np.ones((q, 1))])
    w[:, 0] = 0.0
    return T, w


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), c_scale=st.floats(0.0, 5.0))
def test_compiled_circle_min_equals_the_array_form(seed, c_scale):
    T, w = _problems(seed, c_scale)
    ref, _ = circle_min(T, w)
    got, z = circle_min_batch(T, w)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np.hypot(z[:, 0], z[:, 1]), 1.0, rtol=1e-14)
    np.testing.assert_allclose(_h(T, w, z), got, rtol=1e-12, atol=1e-12)  # z attains it


def test_both_paths_are_taken():
    """Positive minima end at the breakpoint shortcut, the others go through the arcs."""
    T, w = _problems(1, 4.0, q=200)
    ref, _ = circle_min(T, w)
    got, _ = circle_min_batch(T, w)
    assert (ref > 0).sum() >= 20 and (ref <= 0).sum() >= 20
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)


def test_empty_batch():
    value, z = circle_min_batch(np.zeros((0, 2, 5)), np.zeros((0, 5)))
    assert value.shape == (0,) and z.shape == (0, 2)
