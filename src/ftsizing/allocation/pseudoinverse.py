"""Moore–Penrose pseudo-inverse allocation.

.. math::

    u = B^{+} v, \\qquad B^{+} = B^\\top (B B^\\top)^{-1}\\ \\text{(full row rank)}

the minimum-norm ``min ||u||₂ s.t. B u = v`` (least squares in ``B u ≈ v`` when
B is rank deficient). It ignores the limits: a command is reproduced only where
``B⁺ v`` happens to lie within them, and the returned ``u`` is not clipped
unless ``clip=True`` (then the command is no longer reproduced). The set it
reproduces is the polytope ``{v : l ≤ B⁺ v ≤ h}``
(:class:`ftsizing.allocation.attainable.LinearReproducedSet`).

Inputs are in the units of the columns of ``B`` (SI: rad/s for rotors, rad for
surfaces), so the minimum norm, and with it the coverage, depends on them.

References
----------
Barata, J. C. A. and Hussein, M. S., "The Moore–Penrose pseudoinverse: a
tutorial review of the theory", Braz. J. Phys. 42, 2012 (the allocation paper's
[6]); Durham, Bordignon and Beck, *Aircraft Control Allocation*, Wiley 2017, ch. 5.
"""

from __future__ import annotations

import numpy as np

from ftsizing.allocation._common import RTOL_U, RTOL_V, classify, prepare, single

__all__ = ["allocate", "allocate_many", "matrix"]

LINEAR = True


def matrix(B, lower=None, upper=None, *, rcond: float = 1e-12) -> np.ndarray:
    """The allocator matrix ``P = B⁺`` (m, n); the limits are not used."""
    return np.linalg.pinv(np.asarray(B, dtype=float), rcond=rcond)


def allocate_many(
    B,
    lower,
    upper,
    V,
    *,
    rcond: float = 1e-12,
    clip: bool = False,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
):
    """``U = V B⁺ᵀ`` for the rows of ``V``; see :func:`allocate`."""
    pb = prepare(B, lower, upper, V, batch=True)
    U = pb.V @ matrix(pb.B, rcond=rcond).T
    if clip:
        U = np.clip(U, pb.lower, pb.upper)
    return classify(pb, U, rtol_u=rtol_u, rtol_v=rtol_v)


def allocate(B, lower, upper, v, **options):
    """Allocate one command ``v`` by ``u = B⁺ v``.

    Parameters
    ----------
    B : array_like (n, m)
    lower, upper : array_like (m,)
    v : array_like (n,)
    rcond : float
        Cut-off for small singular values of ``B``.
    clip : bool
        Saturate ``u`` to the limits (default False: return ``B⁺ v`` as is).

    Returns
    -------
    AllocationResult
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
