"""The generalised cross product's one sign convention, in numpy and compiled, and the
facets of the authority index and of the attainable set built from it."""

import itertools

import numpy as np
import pytest

from ftsizing.allocation.attainable import Zonotope
from ftsizing.controllability.exact_kernel import generalised_cross_into
from ftsizing.controllability.facets import subset_geometry, subsets
from ftsizing.controllability.geometry import column_subsets, generalised_cross, leibniz_tables
from ftsizing.controllability.kernel import _cross

DIMS = [2, 3, 4, 5, 6]


def _det_with_last(M, x):
    return np.linalg.det(np.concatenate([M, x[..., None]], axis=-1))


@pytest.mark.parametrize("n", DIMS)
def test_det_of_m_and_x_is_x_dot_cross(n):
    """det([M | x]) = x · cross(M): the cofactor expansion along the last column."""
    rng = np.random.default_rng(n)
    M, x = rng.normal(size=(40, n, n - 1)), rng.normal(size=(40, n))
    c = generalised_cross(M)
    np.testing.assert_allclose(np.einsum("pi,pi->p", c, x), _det_with_last(M, x), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("n", [2, 4, 6])
def test_the_det_check_catches_the_opposite_sign(n):
    """The other expansion, det([x | M]) = x · c', differs by (−1)^(n−1): caught for even n."""
    rng = np.random.default_rng(10 + n)
    M, x = rng.normal(size=(40, n, n - 1)), rng.normal(size=(40, n))
    opposite = -generalised_cross(M)
    assert not np.allclose(np.einsum("pi,pi->p", opposite, x), _det_with_last(M, x))


def test_low_dimensions_by_hand():
    a0, a1 = 0.3, -1.7
    np.testing.assert_array_equal(generalised_cross(np.array([[[a0], [a1]]])), [[-a1, a0]])
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(2, 3))
    np.testing.assert_allclose(generalised_cross(np.stack([a, b], axis=1)), np.cross(a, b), rtol=1e-15)
    np.testing.assert_array_equal(generalised_cross(np.zeros((2, 1, 0))), np.ones((2, 1)))


@pytest.mark.parametrize("n", DIMS)
def test_cross_is_orthogonal_with_volume_norm_and_batched(n):
    rng = np.random.default_rng(20 + n)
    M = rng.normal(size=(3, 7, n, n - 1))
    c = generalised_cross(M)
    assert c.shape == (3, 7, n)
    np.testing.assert_allclose(np.einsum("abn,abnk->abk", c, M), 0.0, atol=1e-10)
    gram = np.einsum("abnk,abnl->abkl", M, M)
    np.testing.assert_allclose((c**2).sum(axis=-1), np.linalg.det(gram), rtol=1e-9)


@pytest.mark.parametrize("n", [3, 4, 5])
def test_leibniz_tables_expand_the_minors_with_the_convention(n):
    """Each component's terms: the rows other than j, sign sgn(σ)·(−1)^(j+n−1)."""
    R, coef, onehot = leibniz_tables(n)
    rng = np.random.default_rng(30 + n)
    M = rng.normal(size=(n, n - 1))
    by_tables = (np.prod(M[R, np.arange(n - 1)], axis=1) * coef) @ onehot
    by_minors = [(-1.0) ** (j + n - 1) * np.linalg.det(np.delete(M, j, axis=0)) for j in range(n)]
    np.testing.assert_allclose(by_tables, by_minors, rtol=1e-12)


@pytest.mark.parametrize("n", DIMS)
def test_compiled_exact_index_helper_equals_numpy(n):
    rng = np.random.default_rng(40 + n)
    m = n + 2
    G = rng.normal(size=(m, n))  # columns as rows, as the kernel stores them
    out = np.empty(n)
    for sub in itertools.combinations(range(m), n - 1):
        generalised_cross_into(G, np.array(sub, dtype=np.int64), n, out)
        expected = generalised_cross(G[list(sub)].T[None])[0]
        np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("n", DIMS)
def test_compiled_xacai_helper_equals_numpy(n):
    """The XACAI kernel's cross product: written out for n = 4, the tables otherwise."""
    rng = np.random.default_rng(50 + n)
    m = n + 2
    Ct = rng.normal(size=(m, n))
    S = column_subsets(m, n - 1)
    if n == 4:
        R = coef = comp = None
    else:
        R, coef, onehot = leibniz_tables(n)
        comp = np.argmax(onehot, axis=1)
    xi = np.empty(n)
    for s in range(S.shape[0]):
        _cross(Ct, S, s, n, n - 1, R, coef, comp, xi)
        np.testing.assert_allclose(xi, generalised_cross(Ct[S[s]].T[None])[0], rtol=1e-12, atol=1e-14)


def test_column_subsets_are_lexicographic_read_only_and_shared():
    S = column_subsets(5, 3)
    np.testing.assert_array_equal(S, list(itertools.combinations(range(5), 3)))
    assert not S.flags.writeable
    assert column_subsets(4, 0).shape == (1, 0)
    S2, comp = subsets(5, 3)
    assert S2 is S
    np.testing.assert_array_equal(comp.sum(axis=1), 2.0)


def _offsets(B, lower, upper, xi):
    """h = ξ·centre + ½ Σ_j |ξ·g_j| over all columns (the subset's own give 0)."""
    G = B * (upper - lower)
    return xi @ (B @ (0.5 * (lower + upper))) + 0.5 * np.abs(xi @ G).sum(axis=1)


@pytest.mark.parametrize(("n", "m"), [(2, 4), (3, 5), (4, 6), (5, 7)])
def test_facets_of_the_index_and_of_the_attainable_set_agree(n, m):
    """Same hyperplanes: the index's subset normals ±ξ and the zonotope's facets."""
    rng = np.random.default_rng(60 + n)
    B = rng.normal(size=(n, m))
    lower, upper = -rng.uniform(0.5, 1.0, m), rng.uniform(0.5, 2.0, m)
    geo = subset_geometry(B)
    assert geo.regular.all()
    xi = np.vstack([geo.xi, -geo.xi])
    mine = np.column_stack([xi, _offsets(B, lower, upper, xi)])
    A, b = Zonotope(B, lower, upper).facets
    theirs = np.column_stack([A, b])
    assert len(mine) == len(theirs) == 2 * len(geo.S)
    mine, theirs = mine[np.lexsort(np.round(mine, 8).T)], theirs[np.lexsort(np.round(theirs, 8).T)]
    np.testing.assert_allclose(mine, theirs, atol=1e-10)
