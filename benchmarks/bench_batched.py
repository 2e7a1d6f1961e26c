"""The batched XACAI of a study's failure cases against one ``xacai`` call per case.

``paper_sizing``'s 66 concrete cases (hybrid FW-VTOL, m = 10 effectors, n = 4 axes:
single and double surface locks, an aileron lock with a rotor loss) are evaluated

* batched: :func:`ftsizing.controllability.batched.xacai_cases`, the healthy facets
  once (:mod:`ftsizing.controllability.shared_facets`), then per case the sums over
  its live columns and the distance minimum;
* per call (the baseline): :func:`ftsizing.xacai` on each case's failed system, the
  path ``assess`` took case by case before.

Printed: µs per index of each (CPU time of the process, least of several repeats:
the machine is shared), their ratio, the batched cost split into its fixed part
(the shared geometry, once per vehicle) and its per-case part, with
``degenerate='skip'`` beside it (no circle minima), and whether every value,
binding subset and rank flag is the per-call one to the last bit.

Run: python benchmarks/bench_batched.py
"""

from __future__ import annotations

import os
import time

import numpy as np

import ftsizing as fts
from ftsizing.controllability.batched import vehicle_cases, xacai_cases
from ftsizing.model.failures import FailureCase

TARGET_US = 2.0


def cpu_time(fn, calls: int, repeat: int = 7) -> float:
    """Least CPU time (s) per call of ``fn()``, over ``repeat`` runs of ``calls`` calls."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(calls):
            fn()
        best = min(best, (time.process_time() - t0) / calls)
    return best


def paper_sizing_cases():
    """The vehicle, its concrete cases, and their diagonals H and efforts u0'."""
    study = fts.load_scenario("paper_sizing")
    vehicle = next(iter(study.vehicles.values()))
    cases = [c for e in study.entries for c in FailureCase.parse(e.case).check(vehicle).variants(vehicle)]
    return vehicle, cases, *vehicle_cases(vehicle, cases)


def batched_xacai() -> dict:
    """Time and compare the two paths; print one line each and return the numbers (µs per index)."""
    vehicle, cases, H, U0 = paper_sizing_cases()
    model = (vehicle.Bl, vehicle.Bnl, vehicle.lower, vehicle.upper)
    systems = [c.failed_system(vehicle) for c in cases]
    batch = xacai_cases(*model, H, U0)  # compiled, or loaded from the cache
    ref = [fts.xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0) for fs in systems]
    same = (
        np.array_equal(batch.values, [r.value for r in ref])
        and all(
            b == tuple(np.flatnonzero(fs.live)[list(r.binding)].tolist())
            for b, r, fs in zip(batch.binding, ref, systems)
        )
        and np.array_equal(batch.full_rank, [r.full_rank for r in ref])
    )
    c = len(cases)
    t_batch = cpu_time(lambda: xacai_cases(*model, H, U0), calls=50) / c

    def per_call():
        for fs in systems:
            fts.xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)

    t_call = cpu_time(per_call, calls=5) / c
    H10, U10 = np.tile(H, (10, 1)), np.tile(U0, (10, 1))
    t_ten = cpu_time(lambda: xacai_cases(*model, H10, U10), calls=10)
    marginal = (t_ten - t_batch * c) / (9 * c)
    t_skip = cpu_time(lambda: xacai_cases(*model, H, U0, degenerate="skip"), calls=50) / c
    load = os.getloadavg()[0]
    print(
        f"batched XACAI, paper_sizing ({c} cases, m=10, n=4), load {load:.1f}: "
        f"{t_batch * 1e6:.2f} us per index "
        f"against {t_call * 1e6:.2f} us per xacai call ({t_call / t_batch:.1f}x); target <= {TARGET_US:g} us "
        f"{'OK' if t_batch * 1e6 <= TARGET_US else 'MISSED'}; values identical: {same}"
    )
    print(
        f"  split: {(t_batch * c - marginal * c) * 1e6:.0f} us once per vehicle (shared facets, call), "
        f"{marginal * 1e6:.2f} us per case; degenerate='skip' (no circle minima) "
        f"{t_skip * 1e6:.2f} us per index"
    )
    return {"batched": t_batch * 1e6, "per_call": t_call * 1e6, "per_case": marginal * 1e6, "same": same}


if __name__ == "__main__":
    batched_xacai()
