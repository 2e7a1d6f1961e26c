"""Direct allocation (Durham 1993): the largest admissible command along ``v``.

.. math::

    \\max_{a, u}\\ a \\quad\\text{s.t.}\\quad B u = a v,\\quad l ≤ u ≤ h, \\quad a ≥ 0;
    \\qquad u^\\star = u / a \\ \\text{if}\\ a ≥ 1,\\ \\text{else}\\ u

The ray from the trim (``v = 0``, which must be in Φ: ``l ≤ 0 ≤ h``) along
``v`` leaves Φ at ``a v``. If ``a ≥ 1`` the command is attainable and the
boundary solution scaled by ``1/a`` reproduces it; otherwise the direction is
kept and the magnitude saturated (status ``"saturated"``). Two implementations
give the same answer:

``method="geometric"`` (default)
    Durham's facet form on Φ's zonotope: the facet hit first along the ray is
    the minimiser of ``b_k / (a_k · v)`` over facets with ``a_k · v > 0``; on it
    the effectors not spanning the facet sit at the limit the normal selects and
    the r-1 spanning ones are solved (:meth:`ftsizing.allocation.attainable.Zonotope.boundary_inputs`).
    Vectorised over all commands; rank-deficient B works in Φ's affine hull.
    Φ's facets are computed once per (B, limits) and cached.
``method="lp"``
    The LP above through HiGHS (one persistent model, warm-started per
    command), as Bodson (2002) writes direct allocation as a linear programme.
``method="linprog"``
    The same LP through ``scipy.optimize.linprog(method="highs")`` per command
    (the baseline of the benchmark).

References
----------
Durham, W. C., "Constrained control allocation", JGCD 16(4), 1993, and
"... three-moment problem", JGCD 17(2), 1994; Bodson, M., "Evaluation of
optimization methods for control allocation", JGCD 25(4), 2002, §III.A
(the allocation paper's [1, 2, 9]).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.optimize import linprog

from ftsizing.allocation._common import (
    NOT_CONVERGED,
    RTOL_U,
    RTOL_V,
    SOLVER_ERROR,
    classify,
    prepare,
    single,
    trim_outside,
)
from ftsizing.allocation._highs import INF, HighsLP
from ftsizing.allocation.attainable import Zonotope
from ftsizing.io.errors import InputError

__all__ = ["allocate", "allocate_many"]

LINEAR = False
METHODS = ("geometric", "lp", "linprog")


def _scale_back(U: np.ndarray, a: np.ndarray) -> np.ndarray:
    """u / a where the command is attainable (a ≥ 1), u elsewhere."""
    factor = np.where(np.isfinite(a) & (a >= 1.0), 1.0 / np.where(a > 0, a, 1.0), 1.0)
    return U * factor[:, None]


@lru_cache(maxsize=64)
def _zonotope(key: bytes, n: int, m: int) -> Zonotope:
    """Φ of a problem, cached: its facets depend only on B and the limits."""
    arr = np.frombuffer(key, dtype=float)
    return Zonotope(arr[: n * m].reshape(n, m), arr[n * m : n * m + m], arr[n * m + m :])


def _geometric(pb) -> tuple[np.ndarray, np.ndarray]:
    key = np.concatenate([pb.B.ravel(), pb.lower, pb.upper]).tobytes()
    Z = _zonotope(key, pb.n, pb.m)
    a, Ub = Z.boundary_inputs(pb.V)
    a = np.where(np.linalg.norm(pb.V, axis=1) == 0, np.inf, a)
    return _scale_back(Ub, a), a


def _lp(pb, solver: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    n, m = pb.n, pb.m
    c = np.r_[np.zeros(m), -1.0]
    U = np.zeros((len(pb.V), m))
    a = np.zeros(len(pb.V))
    status = np.full(len(pb.V), None, dtype=object)
    its = np.zeros(len(pb.V), dtype=int)
    S = pb.axis_scale  # scale rows: B u - a v = 0 row by row
    Bs = pb.B / S[:, None]
    lp = None
    for i, v in enumerate(pb.V):
        if not np.any(v):
            a[i] = np.inf
            continue
        vs = v / S
        if solver == "linprog":
            res = linprog(
                c,
                A_eq=np.c_[Bs, -vs],
                b_eq=np.zeros(n),
                bounds=[*zip(pb.lower, pb.upper), (0, None)],
                method="highs",
            )
            x, st, it = (res.x if res.status == 0 else None), res.status, int(res.nit)
            st = "optimal" if st == 0 else ("not_converged" if st == 1 else "error")
        else:
            if lp is None:
                lp = HighsLP(
                    c, np.c_[Bs, -vs], np.zeros(n), np.zeros(n), np.r_[pb.lower, 0.0], np.r_[pb.upper, INF]
                )
            else:
                lp.set_coeffs(range(n), m, -vs)
            x, st, it = lp.solve()
        its[i] = it
        if x is None:
            status[i] = NOT_CONVERGED if st == "not_converged" else SOLVER_ERROR
            continue
        U[i], a[i] = x[:m], x[m]
    return _scale_back(U, a), a, status, its


def allocate_many(
    B, lower, upper, V, *, method: str = "geometric", rtol_u: float = RTOL_U, rtol_v: float = RTOL_V
):
    """Direct allocation of every row of ``V``; see :func:`allocate`.

    ``info["scale"]`` holds ``a`` per command (``inf`` for a zero command).
    """
    if method not in METHODS:
        raise InputError(f"unknown method {method!r}; expected one of {', '.join(METHODS)}", field="method")
    pb = prepare(B, lower, upper, V, batch=True)
    if not pb.trim_inside:
        return trim_outside(pb)
    if method == "geometric":
        U, a = _geometric(pb)
        return classify(pb, U, rtol_u=rtol_u, rtol_v=rtol_v, info={"scale": a})
    U, a, status, its = _lp(pb, method)
    return classify(pb, U, status, rtol_u=rtol_u, rtol_v=rtol_v, iterations=its, info={"scale": a})


def allocate(B, lower, upper, v, **options):
    """Allocate one command by direct allocation.

    Parameters
    ----------
    method : {'geometric', 'lp', 'linprog'}
        Facet (ray–zonotope) form, HiGHS LP, or scipy's linprog LP.

    Returns
    -------
    AllocationResult
        ``info["scale"]`` is ``a``: the command is attainable iff ``a ≥ 1``.
    """
    pb = prepare(B, lower, upper, v)
    return single(allocate_many(pb.B, pb.lower, pb.upper, pb.V, **options))
