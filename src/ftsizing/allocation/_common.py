"""What every allocator shares: input checks, result objects, the success test.

An allocator solves ``B u ≈ v`` for ``u`` within ``lower ≤ u ≤ upper`` (the
allocation paper's eq 2-3, increments about trim). Whatever its formulation,
its answer is judged the same way here:

* ``success`` ⟺ ``u`` within the limits (to ``rtol_u`` of each range) **and**
  ``B u`` reproduces ``v`` on every axis to ``rtol_v`` of the attainable set's
  half-width on that axis, ``s_i = ½ Σ_j |B_ij| (upper_j - lower_j)``;
* ``status`` says why not: ``"limits_violated"`` (e.g. a pseudo-inverse that
  ignores saturation), ``"saturated"`` (within limits, command not reproduced:
  outside the attainable set or outside what this allocator reaches),
  ``"not_converged"``, ``"solver_error"``, ``"trim_outside_limits"``.

An infeasible or non-converged solve is therefore a status, never a silent
answer.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ftsizing.allocation.attainable import as_points, check_box
from ftsizing.io.errors import InputError

__all__ = ["RTOL_U", "RTOL_V", "AllocationBatch", "AllocationResult", "classify", "prepare"]

#: default tolerance on the limits, relative to each effector's range
RTOL_U = 1e-7
#: default tolerance on the reproduced command, relative to Φ's half-width per axis
RTOL_V = 1e-6

REPRODUCED = "reproduced"
SATURATED = "saturated"
LIMITS_VIOLATED = "limits_violated"
NOT_CONVERGED = "not_converged"
SOLVER_ERROR = "solver_error"
TRIM_OUTSIDE = "trim_outside_limits"


@dataclass(frozen=True)
class AllocationResult:
    """One allocation.

    Attributes
    ----------
    u : ndarray (m,)
        Input increments returned by the allocator.
    status : str
        ``"reproduced"`` on success, else the reason (module docstring).
    success : bool
        ``u`` within the limits and ``B u`` equal to ``v`` within tolerance.
    achieved : ndarray (n,)
        ``B u``.
    error : float
        ``max_i |B u - v|_i / s_i``, the command error relative to Φ's size.
    violation : float
        Largest limit violation relative to the effector's range (0 if none).
    iterations : int
        Solver iterations (0 for closed-form allocators).
    info : dict
        Allocator-specific extras (e.g. direct allocation's scale ``a``).
    """

    u: np.ndarray
    status: str
    success: bool
    achieved: np.ndarray
    error: float
    violation: float
    iterations: int = 0
    info: dict = field(default_factory=dict)


@dataclass(frozen=True)
class AllocationBatch:
    """Many allocations of one problem: the fields of :class:`AllocationResult`, stacked."""

    U: np.ndarray
    status: np.ndarray
    success: np.ndarray
    achieved: np.ndarray
    error: np.ndarray
    violation: np.ndarray
    iterations: np.ndarray
    info: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.U)

    def __getitem__(self, i: int) -> AllocationResult:
        info = {k: v[i] for k, v in self.info.items() if np.ndim(v) and len(v) == len(self)}
        return AllocationResult(
            self.U[i],
            str(self.status[i]),
            bool(self.success[i]),
            self.achieved[i],
            float(self.error[i]),
            float(self.violation[i]),
            int(self.iterations[i]),
            info,
        )


@dataclass(frozen=True)
class Problem:
    """A validated allocation problem: B, limits, commands and tolerance scales."""

    B: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    V: np.ndarray
    single: bool

    @property
    def n(self) -> int:
        return self.B.shape[0]

    @property
    def m(self) -> int:
        return self.B.shape[1]

    @property
    def span(self) -> np.ndarray:
        return self.upper - self.lower

    @property
    def axis_scale(self) -> np.ndarray:
        """``s_i = ½ Σ_j |B_ij| (upper_j - lower_j)``, floored for empty axes."""
        s = 0.5 * np.abs(self.B) @ self.span
        return np.maximum(s, 1e-12 * max(float(s.max(initial=0.0)), 1e-300))

    @property
    def trim_inside(self) -> bool:
        """Whether ``u = 0`` (trim) is within the limits."""
        return bool(np.all(self.lower <= 0) and np.all(self.upper >= 0))


def prepare(B, lower, upper, v, *, batch: bool = False) -> Problem:
    """Validate ``(B, lower, upper, v)``; ``v`` is one command (n,) or rows (N, n)."""
    B, lower, upper = check_box(B, lower, upper)
    V, single = as_points(v, B.shape[0], "V" if batch else "v")
    if not batch and not single:
        raise InputError(
            f"expected one command of length {B.shape[0]}; use allocate_many for {V.shape[0]} commands",
            field="v",
        )
    return Problem(B, lower, upper, V, single)


def option_vector(value, m: int, name: str, *, positive: bool = False, default=None) -> np.ndarray:
    """A per-effector option (weights, preferred inputs) as a checked (m,) array."""
    if value is None:
        return np.full(m, default, dtype=float) if default is not None else None
    arr = np.array(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(m, float(arr))
    if arr.shape != (m,):
        raise InputError(f"expected a scalar or {m} values, got shape {np.shape(value)}", field=name)
    if not np.all(np.isfinite(arr)):
        bad = np.flatnonzero(~np.isfinite(arr))
        raise InputError(
            f"expected {m} finite values, got {arr[bad[0]]} at position {bad[0]} ({bad.size} non-finite)",
            field=name,
        )
    if positive and np.any(arr <= 0):
        raise InputError(f"expected positive values, got {arr}", field=name)
    return arr


def classify(
    pb: Problem,
    U: np.ndarray,
    solver_status=None,
    *,
    rtol_u: float = RTOL_U,
    rtol_v: float = RTOL_V,
    iterations=None,
    info: dict | None = None,
) -> AllocationBatch:
    """Judge allocator outputs ``U`` (N, m): the common success test.

    ``solver_status`` (N,) may carry a solver's own failure (``not_converged``,
    ``solver_error``, ...) which takes precedence; ``None`` entries mean the
    solver finished.
    """
    U = np.asarray(U, dtype=float).reshape(len(pb.V), pb.m)
    achieved = U @ pb.B.T
    error = np.max(np.abs(achieved - pb.V) / pb.axis_scale, axis=1)
    over = np.maximum(U - pb.upper, 0) + np.maximum(pb.lower - U, 0)
    ref = max(float(pb.span.max(initial=0.0)), 1.0)  # fixed inputs: relative to the widest range
    viol = over / np.where(pb.span > 0, pb.span, ref)
    violation = np.max(viol, axis=1, initial=0.0)
    finite = np.all(np.isfinite(U), axis=1)
    status = np.where(
        ~finite,
        SOLVER_ERROR,
        np.where(violation > rtol_u, LIMITS_VIOLATED, np.where(error > rtol_v, SATURATED, REPRODUCED)),
    ).astype(object)
    if solver_status is not None:
        s = np.asarray(solver_status, dtype=object)
        status = np.where(s == None, status, s)  # noqa: E711  (element-wise)
    success = status == REPRODUCED
    it = np.zeros(len(U), dtype=int) if iterations is None else np.asarray(iterations, dtype=int)
    return AllocationBatch(U, status, success, achieved, error, violation, it, dict(info or {}))


def solve_each(pb: Problem, solve, *, rtol_u: float = RTOL_U, rtol_v: float = RTOL_V) -> AllocationBatch:
    """Allocate the rows of ``pb.V`` one by one and judge them with :func:`classify`.

    ``solve(v)`` returns ``(u, iterations, status)``, ``status`` None when the
    solver finished (else its own failure, which takes precedence).
    """
    U = np.zeros((len(pb.V), pb.m))
    its = np.zeros(len(pb.V), dtype=int)
    status = np.full(len(pb.V), None, dtype=object)
    for i, v in enumerate(pb.V):
        U[i], its[i], status[i] = solve(v)
    return classify(pb, U, status, rtol_u=rtol_u, rtol_v=rtol_v, iterations=its)


def single(batch: AllocationBatch) -> AllocationResult:
    """The only result of a one-command batch."""
    return batch[0]


def trim_outside(pb: Problem) -> AllocationBatch:
    """All commands failed because trim (u = 0) is outside the limits."""
    U = np.clip(np.zeros((len(pb.V), pb.m)), pb.lower, pb.upper)
    return classify(pb, U, np.full(len(pb.V), TRIM_OUTSIDE, dtype=object))
