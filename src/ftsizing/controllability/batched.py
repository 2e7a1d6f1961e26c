"""The XACAI of many failure cases of one vehicle in one compiled pass.

The failure cases of a study share the healthy vehicle's columns: case c keeps
the columns with H_jj > 0, scaled by H_jj (eq 14), and holds its own effort u0'
(eq 16). :func:`xacai_cases` takes the healthy (Bl, Bnl, limits) once, the
diagonals H and the efforts of every case, and evaluates all of them in compiled
code:

* losses and locks (H of 0 and 1), at n = 4 axes: the healthy subsets' facet
  geometry once, then per case only what its failure changes
  (:mod:`ftsizing.controllability.shared_facets`);
* partial losses (0 < H_jj < 1 scales a column, so its normals are its own): per
  case the live columns gathered, balanced
  (:func:`ftsizing.controllability.kernel.balance`) and run through
  :func:`ftsizing.controllability.kernel.xacai_kernel`.

Either way the operations are those of :func:`ftsizing.controllability.authority.xacai`
on that case's failed system, in the same order, so the values are the same to
the last bit (tests/test_batched.py, tests/test_batched_precomputed.py).

A case the kernel hands back (a null space of dimension ≥ 3, n ≠ 4 axes, a
non-finite value) is answered by :func:`~ftsizing.controllability.authority.xacai`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ftsizing.controllability._numba_cache import ensure_cache_dir

ensure_cache_dir()  # before numba reads its configuration

import numba  # noqa: E402

from ftsizing.controllability.authority import ZERO_TOL, kernel_tables, xacai  # noqa: E402
from ftsizing.controllability.facets import RANK_TOL  # noqa: E402
from ftsizing.controllability.kernel import OK, balance, xacai_kernel  # noqa: E402
from ftsizing.controllability.shared_facets import NOT_SHARED, xacai_shared  # noqa: E402

__all__ = ["CaseIndices", "vehicle_cases", "xacai_cases", "xacai_of_cases"]


@dataclass(frozen=True)
class CaseIndices:
    """Result of :func:`xacai_cases`.

    Attributes
    ----------
    values : ndarray, shape (c,)
        XACAI of each case (Du's sign rule; 0 within the zero tolerance).
    binding : list of tuple of int
        Per case, the binding subset as columns of the **healthy** vehicle.
    full_rank : ndarray of bool, shape (c,)
    """

    values: np.ndarray
    binding: list
    full_rank: np.ndarray


@numba.njit(cache=True)
def _cases_pass(Bl, Bnl, lower, upper, H, U0, cases, mc, S, skip, rank_tol, zero_tol, status, value, k, full):
    """The XACAI of every case in ``cases`` (all with S's number of live columns), into the outputs."""
    n, m = Bl.shape
    for q in range(cases.shape[0]):
        c = cases[q]
        Blc, Bnlc = np.empty((n, mc)), np.empty((n, mc))
        lo, hi = np.empty(mc), np.empty(mc)
        col = 0
        for j in range(m):
            if H[c, j] > 0:
                for i in range(n):
                    Blc[i, col] = Bl[i, j] * H[c, j]
                    Bnlc[i, col] = Bnl[i, j] * H[c, j]
                lo[col], hi[col] = lower[j], upper[j]
                col += 1
        b0, b1, b2, b3, b4, s = balance(Blc, Bnlc, lo, hi, U0[c])
        st, v, kb, fr, _, _ = xacai_kernel(b0, b1, b2, b3, b4, S, None, None, None, skip, rank_tol, zero_tol)
        status[c], value[c], k[c], full[c] = st, v * s, kb, fr


def xacai_cases(Bl, Bnl, lower, upper, H, U0, *, degenerate: str = "min") -> CaseIndices:
    """XACAI (eq 38-43) of many failure cases of one vehicle, in one compiled pass.

    Parameters
    ----------
    Bl, Bnl : array_like, shape (n, m)
        The healthy vehicle's linear and even-term effectiveness.
    lower, upper : array_like, shape (m,)
        Its input limits.
    H : array_like, shape (c, m)
        Per case the diagonal of eq 14: 0 for a lost or locked effector, the
        remaining fraction for a partial loss, 1 for a healthy one.
    U0 : array_like, shape (c, n)
        Per case the effort to hold, u0' (eq 16).
    degenerate : {'min', 'skip'}
        As in :func:`~ftsizing.controllability.authority.xacai`.

    Returns
    -------
    CaseIndices
        Equal, case by case, to ``xacai(Bl[:, live] * h, Bnl[:, live] * h, lower[live],
        upper[live], u0')``.

    Notes
    -----
    Cases whose H holds only 0 and 1 (losses and locks) share the healthy facets
    (:func:`~ftsizing.controllability.shared_facets.xacai_shared`): per case
    only the sums over its live columns and the distance minimum are computed.
    Cases with a partial loss (0 < H_jj < 1) scale their columns, so their facet
    normals are their own: each runs the whole kernel.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 13-16 (the failed system), eq 38-43 (the XACAI).
    """
    Bl, Bnl = (np.ascontiguousarray(a, dtype=float) for a in (Bl, Bnl))
    lower, upper = (np.ascontiguousarray(a, dtype=float) for a in (lower, upper))
    H, U0 = np.ascontiguousarray(H, dtype=float), np.ascontiguousarray(U0, dtype=float)
    n = Bl.shape[0]
    c = H.shape[0]
    skip = degenerate == "skip"
    if n == 4:
        opts = {"skip": skip, "rank_tol": RANK_TOL, "zero_tol": ZERO_TOL}
        status, values, k, full = xacai_shared(Bl, Bnl, lower, upper, H, U0, **opts)
    else:
        status, values = np.full(c, NOT_SHARED, np.int64), np.zeros(c)
        k, full = np.zeros(c, np.int64), np.zeros(c, np.bool_)
    shared = status != NOT_SHARED
    rest = not shared.all()
    if rest and n == 4 and bool(np.all(np.isfinite(Bl)) and np.all(np.isfinite(Bnl))):
        counts = (H > 0).sum(axis=1)
        for mc in np.unique(counts[~shared]):
            if mc < n - 1:
                continue
            S = kernel_tables(n, int(mc))[0]
            cases = np.flatnonzero((counts == mc) & ~shared)
            args = (S, skip, RANK_TOL, ZERO_TOL, status, values, k, full)
            _cases_pass(Bl, Bnl, lower, upper, H, U0, cases, int(mc), *args)
    if not rest and not status.any():  # all shared and OK (0): the binding subsets are healthy rows
        rows = _subset_tuples(n, Bl.shape[1])
        return CaseIndices(values, [rows[q] for q in k.tolist()], full)
    binding: list = [None] * c
    for q in np.flatnonzero(shared).tolist():
        binding[q] = _subset_tuples(n, Bl.shape[1])[k[q]]
    for q in np.flatnonzero(~shared | (status != OK)).tolist():
        live = np.flatnonzero(H[q] > 0)
        if status[q] == OK:
            binding[q] = tuple(live[kernel_tables(n, live.size)[0][k[q]]].tolist())
            continue
        h = H[q, live]
        idx = xacai(Bl[:, live] * h, Bnl[:, live] * h, lower[live], upper[live], U0[q], degenerate=degenerate)
        values[q], full[q] = idx.value, idx.full_rank
        binding[q] = tuple(live[list(idx.binding)].tolist())
    return CaseIndices(values, binding, full)


@lru_cache(maxsize=32)
def _subset_tuples(n: int, m: int) -> tuple:
    """The rows of ``kernel_tables(n, m)[0]`` as tuples: a case's binding subset by its row."""
    return tuple(map(tuple, kernel_tables(n, m)[0].tolist()))


def vehicle_cases(vehicle, cases) -> tuple[np.ndarray, np.ndarray]:
    """The diagonals H (eq 13) and the efforts u0' (eq 16) of concrete failure cases of ``vehicle``.

    Parameters
    ----------
    vehicle : Vehicle
    cases : sequence of FailureCase
        Concrete cases (no lock at a symbolic bound).

    Returns
    -------
    H : ndarray, shape (c, m)
    U0 : ndarray, shape (c, n)
    """
    H = np.array([case.H(vehicle) for case in cases]).reshape(len(cases), vehicle.m)
    U0 = np.array([case.u0_prime(vehicle) for case in cases]).reshape(len(cases), vehicle.n)
    return H, U0


def xacai_of_cases(vehicle, cases, *, degenerate: str = "min") -> CaseIndices:
    """:func:`xacai_cases` of concrete failure cases of ``vehicle`` (its healthy columns once).

    Parameters
    ----------
    vehicle : Vehicle
    cases : sequence of FailureCase
        Concrete cases.
    degenerate : {'min', 'skip'}

    Returns
    -------
    CaseIndices
        Case by case, :func:`~ftsizing.controllability.authority.xacai` of
        ``case.failed_system(vehicle)``; bindings as columns of the vehicle.
    """
    H, U0 = vehicle_cases(vehicle, cases)
    return xacai_cases(vehicle.Bl, vehicle.Bnl, vehicle.lower, vehicle.upper, H, U0, degenerate=degenerate)
