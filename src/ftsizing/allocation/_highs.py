"""A persistent HiGHS model for many LPs that differ in a few numbers.

Building a model costs more than solving these small LPs; re-solving after a
change of row bounds or a few coefficients reuses the previous basis (warm
start). Used by the LP allocators.
"""

from __future__ import annotations

import highspy
import numpy as np

from ftsizing.controllability.lp import new_highs as _new_highs

__all__ = ["INF", "HighsLP"]

INF = highspy.kHighsInf


class HighsLP:
    """``min cᵀx s.t. row_lo ≤ A x ≤ row_hi, col_lo ≤ x ≤ col_hi`` (dense A)."""

    def __init__(self, c, A, row_lo, row_hi, col_lo, col_hi, *, time_limit: float = 10.0):
        h = _new_highs()
        h.setOptionValue("time_limit", float(time_limit))
        nv = len(c)
        h.addVars(nv, np.asarray(col_lo, float), np.asarray(col_hi, float))
        h.changeColsCost(nv, np.arange(nv, dtype=np.int32), np.asarray(c, float))
        A = np.asarray(A, float)
        for i in range(A.shape[0]):
            idx = np.flatnonzero(A[i]).astype(np.int32)
            h.addRow(float(row_lo[i]), float(row_hi[i]), len(idx), idx, A[i, idx])
        self.h = h
        self.nrows = A.shape[0]
        self.nv = nv

    def set_row_bounds(self, rows, lo, hi) -> None:
        rows = np.asarray(rows, dtype=np.int32)
        self.h.changeRowsBounds(len(rows), rows, np.asarray(lo, float), np.asarray(hi, float))

    def set_coeffs(self, rows, col: int, values) -> None:
        for r, val in zip(rows, values):
            self.h.changeCoeff(int(r), int(col), float(val))

    def solve(self) -> tuple[np.ndarray | None, str, int]:
        """Solution (or None), status and iterations.

        Status is 'optimal', 'infeasible', 'not_converged' or 'error'.
        """
        self.h.run()
        st = self.h.getModelStatus()
        info = self.h.getInfo()
        it = int(getattr(info, "simplex_iteration_count", 0))
        if st == highspy.HighsModelStatus.kOptimal:
            return np.array(self.h.getSolution().col_value), "optimal", it
        if st == highspy.HighsModelStatus.kInfeasible:
            return None, "infeasible", it
        if st in (highspy.HighsModelStatus.kTimeLimit, highspy.HighsModelStatus.kIterationLimit):
            return None, "not_converged", it
        return None, "error", it
