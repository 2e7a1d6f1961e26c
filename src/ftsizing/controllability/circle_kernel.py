"""Compiled :func:`~ftsizing.controllability.facets.circle_min` with its minimiser, batched.

``max_xacai``'s cutting planes and the sizing allocation's exact check need, at
every sizing factor K they try, the distance of each degenerate subset with a 2-D
null space and the direction that attains it
(:func:`~ftsizing.controllability.facet_geometry.degenerate_distances`): a few subsets
of a dozen terms each, hundreds of times per design point. The array form spends
its time in numpy's per-call overhead on such small arrays; this is the same
computation in loops:

* the breakpoints z_j ⊥ T_j of the terms with w_j > 0, evaluated; their least
  value, when positive, is the minimum (the shortcut of ``facets.circle_min``);
* else every breakpoint, every arc midpoint and every arc's −g/|g|, in that order,
  the first least value kept (numpy's ``argmin`` over the same candidates).

The values agree with the array form to rounding (tests/test_circle_kernel.py); a
minimiser may differ where two candidates tie. The array form stays the reference
and serves :func:`~ftsizing.controllability.facets.sphere_min`.

Compiled on first use (``cache=True``, see :mod:`~ftsizing.controllability._numba_cache`),
or by :func:`compile_kernel` while the XACAI kernel compiles in the background
(:mod:`~ftsizing.controllability.precompile`).
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

__all__ = ["circle_min_batch", "compile_kernel"]


@numba.njit(cache=True)
def _h(T, q, w, J, z0, z1):
    """h(z) = Σ_j w_j |T_jᵀz| of problem ``q`` at the unit vector (z0, z1)."""
    s = 0.0
    for j in range(J):
        s += abs(T[q, 0, j] * z0 + T[q, 1, j] * z1) * w[q, j]
    return s


@numba.njit(cache=True)
def _midpoint(ang, j, J):
    """The unit vector at the middle of arc j, between sorted breakpoint angles j and j + 1."""
    mid = 0.5 * (ang[j] + (ang[j + 1] if j + 1 < J else ang[0] + np.pi))
    return math.cos(mid), math.sin(mid)


@numba.njit(cache=True)
def _arcs(T, q, w, J, ang, value, z):
    """Every breakpoint, arc midpoint and arc minimiser of problem ``q`` (``ang``: scratch)."""
    for j in range(J):  # breakpoint angles in [0, π), sorted (insertion sort: J is small)
        a = math.atan2(T[q, 0, j], -T[q, 1, j]) % np.pi
        i = j
        while i > 0 and ang[i - 1] > a:
            ang[i] = ang[i - 1]
            i -= 1
        ang[i] = a
    best, b0, b1 = np.inf, 0.0, 0.0
    for j in range(J):
        c, s = math.cos(ang[j]), math.sin(ang[j])
        v = _h(T, q, w, J, c, s)
        if v < best:
            best, b0, b1 = v, c, s
    for j in range(J):
        c, s = _midpoint(ang, j, J)
        v = _h(T, q, w, J, c, s)
        if v < best:
            best, b0, b1 = v, c, s
    for j in range(J):
        zm0, zm1 = _midpoint(ang, j, J)
        g0 = g1 = 0.0
        for i in range(J):
            x = T[q, 0, i] * zm0 + T[q, 1, i] * zm1  # np.sign(x): ±1, or x itself for 0 and NaN
            sg = w[q, i] * (1.0 if x > 0 else (-1.0 if x < 0 else x))
            g0 += T[q, 0, i] * sg
            g1 += T[q, 1, i] * sg
        gn = math.sqrt(g0 * g0 + g1 * g1)
        c, s = (-g0 / gn, -g1 / gn) if gn > 0 else (zm0, zm1)
        v = _h(T, q, w, J, c, s)
        if v < best:
            best, b0, b1 = v, c, s
    value[q], z[q, 0], z[q, 1] = best, b0, b1


@numba.njit(cache=True)
def _circle_min_batch(T, w, value, z, ang):
    Q, J = w.shape
    for q in range(Q):
        best, b0, b1 = np.inf, 0.0, 0.0
        for j in range(J):
            r = math.sqrt(T[q, 0, j] ** 2 + T[q, 1, j] ** 2)
            if w[q, j] > 0 and r > 0:
                z0, z1 = -T[q, 1, j] / r, T[q, 0, j] / r
                v = _h(T, q, w, J, z0, z1)
                if v < best:
                    best, b0, b1 = v, z0, z1
        if best > 0 and best < np.inf:
            value[q], z[q, 0], z[q, 1] = best, b0, b1
        else:
            _arcs(T, q, w, J, ang, value, z)


def circle_min_batch(T: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """min over the unit circle of h(z) = Σ_j w_j |T_jᵀz| for each of q problems, with a minimiser.

    Parameters
    ----------
    T : ndarray (q, 2, J)
    w : ndarray (q, J)

    Returns
    -------
    value : ndarray (q,)
    z : ndarray (q, 2)
    """
    T = np.ascontiguousarray(T, dtype=float)
    w = np.ascontiguousarray(w, dtype=float)
    value, z = np.empty(w.shape[0]), np.empty((w.shape[0], 2))
    _circle_min_batch(T, w, value, z, np.empty(w.shape[1]))
    return value, z


def compile_kernel() -> None:
    """Compile (or load from numba's cache) the kernel on a small problem: the call path of use."""
    circle_min_batch(np.array([[[1.0, 0.0], [0.0, 1.0]]]), np.array([[1.0, -1.0]]))
