"""Benchmarks of the controllability core (the assessment).

Prints, measured in this one run:

1. ``xacai`` on the hybrid (m = 10, n = 4) against the baseline named
   ``xacai_per_subset_loop`` (benchmarks/baselines.py: one scipy ``null_space``
   per subset in a Python loop, the way the sizing paper's script does it; its
   degenerate subsets sampled on 2000 points of their null-space circle). Target:
   ≥ 200× faster. ``xacai`` runs the compiled pass (controllability/kernel.py); the array
   code it is tested against (authority._xacai_arrays) is timed beside it.
2. Every failure case of Tables 3 and 4 (scenarios paper_loss_of_effectiveness
   and paper_lock_in_place), verdicts included. Target: < 1 s on 2 cores.

Run: python benchmarks/bench_authority.py
"""

from __future__ import annotations

import time

import ftsizing as fts
from baselines import xacai_per_subset_loop
from ftsizing.controllability.authority import _xacai_arrays
from timing import median_time


def bench_xacai() -> None:
    v = fts.load_vehicle("hybrid_fw_vtol")
    args = (v.Bl, v.Bnl, v.lower, v.upper, v.u0)
    fts.xacai(*args)  # compiles the kernel, or loads it from numba's cache
    fast = median_time(lambda: fts.xacai(*args), 2000)
    arrays = median_time(lambda: _xacai_arrays(*args), 200)
    slow = median_time(lambda: xacai_per_subset_loop(*args, samples=2000), 20)
    ratio = slow / fast
    print(
        f"xacai hybrid (m=10, n=4): {fast * 1e6:.1f} us; baseline xacai_per_subset_loop "
        f"{slow * 1e3:.2f} ms; ratio {ratio:.0f}x (target >= 200x) "
        f"{'OK' if ratio >= 200 else 'MISSED'}"
    )
    print(
        f"  array code (the kernel's reference): {arrays * 1e6:.0f} us, ratio to baseline "
        f"{slow / arrays:.0f}x"
    )


def bench_tables() -> None:
    studies = [fts.load_scenario(s) for s in ("paper_loss_of_effectiveness", "paper_lock_in_place")]
    fts.run_assessment(studies[0])  # warm-up (imports, caches)
    t0 = time.perf_counter()
    n = sum(len(fts.run_assessment(s)) for s in studies)
    dt = time.perf_counter() - t0
    print(
        f"Tables 3+4: {n} failure cases assessed (verdicts included) in {dt:.3f} s; "
        f"ratio to the 1 s target {dt / 1.0:.2f} {'OK' if dt < 1.0 else 'MISSED'}"
    )


if __name__ == "__main__":
    bench_xacai()
    bench_tables()
