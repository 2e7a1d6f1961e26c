"""Controllability rank tests: Popov-Belevitch-Hautus with its margin, and Kalman's (eq 32).

The sizing paper requires, besides the authority index, a full-rank
controllability matrix of the failed vehicle at its revised trim (eq 17-18, 32).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.io.checks import as_matrix
from ftsizing.io.errors import InputError

__all__ = ["RankTest", "ctrb", "kalman_rank", "pbh_rank"]


@dataclass(frozen=True)
class RankTest:
    """Result of :func:`pbh_rank`.

    Attributes
    ----------
    full : bool
        (A, B) controllable: rank [A − λI, B] = n_x at every eigenvalue λ of A.
    margin : float
        min over λ of σ_min([A − λI, B]) / ‖[A B]‖₂ — the distance to losing rank,
        relative; ``full`` is ``margin > tol``.
    rank : int
        The smallest numerical rank of [A − λI, B] over the eigenvalues.
    eigenvalue : complex
        The eigenvalue at which the margin is attained.
    """

    full: bool
    margin: float
    rank: int
    eigenvalue: complex


def pbh_rank(A: ArrayLike, B: ArrayLike, *, tol: float = 1e-8) -> RankTest:
    """Popov-Belevitch-Hautus controllability test with its margin.

    Kalman's matrix [B AB ... A^{n-1}B] is badly conditioned for the 9-state
    cruise model (σ_min/σ_max ≈ 1e-12), so rank is decided here, at every
    eigenvalue of A, on [A − λI, B]. ``tol`` is relative to ‖[A B]‖₂.

    Parameters
    ----------
    A : array_like, shape (N, N)
        State matrix (9 states u v w p q r φ θ ψ for a vehicle).
    B : array_like, shape (N, m)
        Input matrix (eq 18's failure-revised one under failures).
    tol : float
        Relative tolerance on the smallest singular value of [A − λI, B].

    Returns
    -------
    RankTest
        Whether the rank is full at every eigenvalue, and the margin.

    References
    ----------
    Hautus, M. L. J., "Controllability and observability conditions of linear autonomous systems", 1969;
    Pollet et al. 2023, the sizing paper, eq 32 (full rank of the controllability matrix).

    Examples
    --------
    >>> import ftsizing as fts
    >>> A = [[0.0, 1.0], [0.0, 0.0]]  # a double integrator
    >>> test = fts.pbh_rank(A, [[0.0], [1.0]])
    >>> test.full, test.rank
    (True, 2)
    """
    A = as_matrix(A, "A")
    nx = A.shape[0]
    if A.shape != (nx, nx):
        raise InputError(f"expected a square state matrix, got {A.shape}", field="A")
    B = as_matrix(B, "B") if np.size(B) else np.zeros((nx, 0))
    if B.shape[0] != nx:
        raise InputError(f"expected {nx} rows like A, got {B.shape}", field="B")
    norm = max(np.linalg.norm(np.hstack([A, B]), 2), 1e-300)
    lams = np.linalg.eigvals(A)
    if lams.size == 0:
        return RankTest(True, float(np.inf), nx, 0j)
    M = np.empty((lams.size, nx, nx + B.shape[1]), dtype=np.result_type(lams, A, B))
    M[:, :, :nx] = A - lams[:, None, None] * np.eye(nx)  # [A − λI, B] at every eigenvalue at once
    M[:, :, nx:] = B
    s = np.linalg.svd(M, compute_uv=False) / norm  # (eigenvalues, min(nx, nx + m))
    smin = s[:, nx - 1] if s.shape[1] >= nx else np.zeros(lams.size)
    k = int(np.argmin(smin))  # the first of equal minima, as the loop over eigenvalues took
    rank = int(np.sum(s[k] > tol))
    return RankTest(bool(smin[k] > tol), float(smin[k]), rank, complex(lams[k]))


def ctrb(A, B) -> np.ndarray:
    """Kalman controllability matrix [B, AB, ..., A^{n-1}B] (matrix powers, not element-wise)."""
    A = as_matrix(A, "A")
    if A.shape[0] != A.shape[1]:
        raise InputError(f"expected a square state matrix, got {A.shape}", field="A")
    B = as_matrix(np.reshape(B, (A.shape[0], -1)) if np.size(B) % A.shape[0] == 0 else B, "B")
    if B.shape[0] != A.shape[0]:
        raise InputError(f"expected {A.shape[0]} rows like A, got {B.shape}", field="B")
    blocks = [B]
    for _ in range(A.shape[0] - 1):
        blocks.append(A @ blocks[-1])
    return np.hstack(blocks)


def kalman_rank(A, B, *, tol: float | None = None) -> tuple[int, float]:
    """Numerical rank of the Kalman matrix and its σ_min/σ_max (for cross-checks)."""
    C = ctrb(A, B)
    s = np.linalg.svd(C, compute_uv=False)
    tol = s[0] * max(C.shape) * np.finfo(float).eps if tol is None else tol * s[0]
    return int(np.sum(s > tol)), float(s[min(len(s), np.shape(A)[0]) - 1] / s[0])
