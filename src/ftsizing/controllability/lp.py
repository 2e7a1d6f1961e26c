"""Small dense LPs solved by HiGHS directly (highspy), without scipy's ``linprog`` wrapper.

For the LPs of :func:`ftsizing.max_xacai` (a dozen variables, about a hundred
rows, hundreds of solves per design point) ``linprog``'s option checking and
model translation cost about four times the solve itself. One silent HiGHS
instance per process is kept and its model replaced at every call; each LP is
solved from scratch (no basis carried over), as ``linprog`` does, so the
optimum vertex is the one ``linprog(method="highs")`` returns.
"""

from __future__ import annotations

import os
import sys

import highspy
import numpy as np

__all__ = ["INF", "new_highs", "solve_lp"]

INF = highspy.kHighsInf

_BANNER_SHOWN = False
_SHARED = None


def new_highs() -> highspy.Highs:
    """A silent HiGHS instance.

    The library prints its banner on stdout when the first instance of a
    process is made, whatever the options; that first construction runs with
    file descriptor 1 pointed at /dev/null so that CLI output stays clean.

    Returns
    -------
    highspy.Highs
        A new instance with ``output_flag`` off.
    """
    global _BANNER_SHOWN
    if _BANNER_SHOWN:
        h = highspy.Highs()
    else:
        sys.stdout.flush()
        saved = os.dup(1)
        try:
            with open(os.devnull, "w") as null:
                os.dup2(null.fileno(), 1)
                h = highspy.Highs()
        finally:
            os.dup2(saved, 1)
            os.close(saved)
        _BANNER_SHOWN = True
    h.setOptionValue("output_flag", False)
    return h


def solve_lp(c, A_ub, b_ub, col_lo, col_hi) -> tuple[np.ndarray | None, str]:
    """``min cᵀx s.t. A_ub x ≤ b_ub, col_lo ≤ x ≤ col_hi`` (dense; ±inf for free bounds).

    One shared, silent HiGHS instance whose model is replaced at each call.

    Parameters
    ----------
    c : ndarray, shape (k,)
        Cost vector.
    A_ub : ndarray, shape (r, k)
        Inequality rows.
    b_ub : ndarray, shape (r,)
        Their upper bounds.
    col_lo, col_hi : ndarray, shape (k,)
        Bounds of the variables.

    Returns
    -------
    x : ndarray or None
        The solution, None unless optimal.
    status : str
        ``'optimal'`` or HiGHS's model status text.
    """
    global _SHARED
    if _SHARED is None:
        _SHARED = new_highs()
    h = _SHARED
    h.clearModel()
    c = np.asarray(c, float)
    nv = c.size
    h.addVars(nv, np.asarray(col_lo, float), np.asarray(col_hi, float))
    h.changeColsCost(nv, np.arange(nv, dtype=np.int32), c)
    A = np.asarray(A_ub, float).reshape(-1, nv)
    if A.shape[0]:
        mask = A != 0
        starts = np.concatenate([[0], np.cumsum(mask.sum(axis=1))[:-1]]).astype(np.int32)
        idx = np.nonzero(mask)[1].astype(np.int32)
        h.addRows(
            A.shape[0],
            np.full(A.shape[0], -INF),
            np.asarray(b_ub, float),
            int(mask.sum()),
            starts,
            idx,
            A[mask],
        )
    h.run()
    status = h.getModelStatus()
    if status == highspy.HighsModelStatus.kOptimal:
        return np.array(h.getSolution().col_value), "optimal"
    return None, h.modelStatusToString(status)
