"""Box-constrained linear least squares that always reach their optimum.

    min_x ‖A x − b‖²   s.t.  lower ≤ x ≤ upper

SciPy's ``lsq_linear(method='bvls')`` (Stark and Parker's bounded-variable least
squares, exact in finitely many steps) stops by default after as many iterations as
there are variables, and then returns its current, not optimal, point with
``status == 0``. :func:`bvls` gives it a budget that a problem of this size does not
exhaust and, should it still stop early, finishes with the trust-region method from
BVLS's point, so that no caller ever receives a non-optimal point silently.

References
----------
.. [1] P. B. Stark and R. L. Parker, "Bounded-variable least-squares: an algorithm and
   applications", Computational Statistics 10(2), 129-141, 1995.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bvls"]


def bvls(A, b, lower, upper, *, tol: float = 1e-12) -> np.ndarray:
    """The minimiser of ‖A x − b‖² over the box [lower, upper] (BVLS, [1]_).

    Parameters
    ----------
    A : array_like, shape (r, m)
    b : array_like, shape (r,)
    lower, upper : array_like or float
        Bounds of x (broadcast to shape (m,)).
    tol : float
        Optimality tolerance of the methods.

    Returns
    -------
    numpy.ndarray, shape (m,)
        The optimum (BVLS's, or the trust-region method's when BVLS ran out of
        iterations: ``status == 0``).
    """
    from scipy.optimize import lsq_linear  # here: its import costs every command's start-up

    m = np.shape(A)[1]
    sol = lsq_linear(A, b, bounds=(lower, upper), method="bvls", tol=tol, max_iter=100 * max(m, 1))
    if sol.status != 0:
        return sol.x
    # BVLS stopped on its iteration budget: finish from its point with the trust-region method
    return lsq_linear(A, b, bounds=(lower, upper), method="trf", tol=tol, max_iter=1000 * max(m, 1)).x
