r"""Geometry of column subsets shared by the authority indices and the attainable set.

The facets of a zonotope ``{B δ : δ in a box}`` in Rⁿ lie on the hyperplanes
spanned by (n-1)-subsets of its columns (Du et al. 2015, eq 23-26; the sizing
paper's eq 40-43; the allocation paper's attainable set Φ). Both the
controllability indices (:mod:`ftsizing.controllability.facets`, the compiled
exact index) and the allocation's zonotope
(:mod:`ftsizing.allocation.attainable`) build those normals here.

Sign convention of the generalised cross product
    For M (n, n-1) with columns m_1 … m_{n-1},

    .. math:: \mathrm{cross}(M)_j = (-1)^{j+n-1} \det M_{\hat j}
              \qquad (j = 0, \dots, n-1,\ 0\text{-based}),

    M_ĵ being M without row j. This is the Laplace (cofactor) expansion of
    det([M | x]) along its last column, so that

    .. math:: \det([M \,|\, x]) = x \cdot \mathrm{cross}(M)
              \quad \text{for every } x \in \mathbb{R}^n:

    cross(M) is orthogonal to every column of M (det([M | m_i]) = 0) and its
    norm is the (n-1)-volume the columns span (zero when they are dependent).
    n = 2: cross([a]) = (−a₁, a₀); n = 3: cross([a b]) = a × b.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

import numpy as np

__all__ = ["column_subsets", "generalised_cross", "leibniz_tables"]

#: Up to this n the minors are expanded by permutations; above it, batched LU.
LEIBNIZ_MAX_N = 5


@lru_cache(maxsize=256)
def column_subsets(m: int, k: int) -> np.ndarray:
    """All k-subsets of ``range(m)``, lexicographic, as a read-only int array.

    Parameters
    ----------
    m : int
        Number of columns.
    k : int
        Subset size (n-1 for the facets of a set in Rⁿ).

    Returns
    -------
    ndarray of intp, shape (C(m, k), k)
        One subset per row; a single empty row when k = 0.
    """
    flat = np.fromiter(itertools.chain.from_iterable(itertools.combinations(range(m), k)), dtype=np.intp)
    out = flat.reshape(-1, k) if k else np.zeros((1, 0), dtype=np.intp)
    out.setflags(write=False)
    return out


@lru_cache(maxsize=8)
def leibniz_tables(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Index tables expanding every (n-1)-minor of an (n, n-1) matrix by permutations.

    .. math:: \mathrm{cross}(M)_j = \sum_{\sigma} (-1)^{j+n-1}\,\mathrm{sgn}(\sigma)
              \prod_{c=0}^{n-2} M_{r_j(\sigma(c)),\,c}

    with r_j the rows of M other than j (Leibniz's formula for det M_ĵ, the sign of
    this module's convention).

    Parameters
    ----------
    n : int
        Dimension (n ≥ 2).

    Returns
    -------
    R : ndarray of intp, shape (T, n-1)
        Row taken in each column for term t.
    coef : ndarray, shape (T,)
        sgn(σ) (-1)^{j+n-1} of term t.
    onehot : ndarray, shape (T, n)
        Which component j term t adds to.
    """
    k = n - 1
    R, coef, comp = [], [], []
    for j in range(n):
        rows = [r for r in range(n) if r != j]
        for perm in itertools.permutations(range(k)):
            inversions = sum(perm[a] > perm[b] for a in range(k) for b in range(a + 1, k))
            R.append([rows[perm[c]] for c in range(k)])
            coef.append((-1.0) ** (inversions + j + n - 1))
            comp.append(j)
    onehot = np.zeros((len(comp), n))
    onehot[np.arange(len(comp)), comp] = 1.0
    return np.array(R, dtype=np.intp), np.array(coef), onehot


def generalised_cross(M: np.ndarray) -> np.ndarray:
    r"""Generalised cross product of the n-1 columns of each (n, n-1) matrix in ``M``.

    .. math:: \mathrm{cross}(M)_j = (-1)^{j+n-1} \det M_{\hat j},
              \qquad \det([M \,|\, x]) = x \cdot \mathrm{cross}(M)

    (the module's sign convention). Up to n = 5 the minors are expanded (Leibniz,
    :func:`leibniz_tables`) into one product of gathered entries per permutation,
    far faster than batched LU on many tiny matrices; above, batched LU.

    Parameters
    ----------
    M : array_like, shape (..., n, n-1)
        Batched over the leading axes.

    Returns
    -------
    ndarray, shape (..., n)
        Orthogonal to every column, with norm the (n-1)-volume they span; ones
        for n = 1 (det of the empty matrix).
    """
    M = np.asarray(M, dtype=float)
    *lead, n, k = M.shape
    if n == 1:
        return np.ones((*lead, 1))
    flat = M.reshape(-1, n, k)
    if n > LEIBNIZ_MAX_N:
        rows = np.array([[r for r in range(n) if r != j] for j in range(n)], dtype=np.intp)
        out = np.linalg.det(flat[:, rows, :]) * (-1.0) ** (np.arange(n) + n - 1)
    else:
        R, coef, onehot = leibniz_tables(n)
        terms = flat[:, R[:, 0], 0]
        for c in range(1, k):
            terms = terms * flat[:, R[:, c], c]
        out = (terms * coef) @ onehot
    return out.reshape(*lead, n)
