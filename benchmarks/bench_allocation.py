"""Allocation benchmarks: ratios against the baselines they name, in one run.

1. Geometric direct allocation on 10⁴ commands (m = 14, n = 3), facets included,
   against one ``scipy.optimize.linprog(method="highs")`` call per command (the
   LP form of direct allocation). linprog is timed on a subset and its
   per-command time extrapolated to the 10⁴ commands (said in the output).
   Target ≥ 500×.
2. The 6-D attainable set for m = 14: facets and exact volume. Target < 50 ms.
3. The full ``paper_lpc_envelope`` evaluation (28 speeds × 7 allocators × 2 axis
   sets × nominal + 2 faults) on 2 worker processes. Target < 5 min.

Run: python benchmarks/bench_allocation.py [--skip-envelope] [--linprog-subset N]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ftsizing.allocation import direct_allocation
from ftsizing.allocation.attainable import Zonotope


def _best(fn, repeat: int) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_direct_allocation(n_commands: int, subset: int) -> None:
    rng = np.random.default_rng(0)
    B = rng.normal(size=(3, 14))
    lo, hi = -rng.uniform(0.2, 1.0, 14), rng.uniform(0.2, 1.0, 14)
    V = rng.normal(size=(n_commands, 3)) * np.abs(B).sum(axis=1) / 3

    def geometric():
        direct_allocation._zonotope.cache_clear()  # facets computed inside the timing
        return direct_allocation.allocate_many(B, lo, hi, V, method="geometric")

    t_geo = _best(geometric, 3)
    t0 = time.perf_counter()
    ref = direct_allocation.allocate_many(B, lo, hi, V[:subset], method="linprog")
    t_lp = (time.perf_counter() - t0) / subset
    t0 = time.perf_counter()
    direct_allocation.allocate_many(B, lo, hi, V[:subset], method="lp")
    t_highs = (time.perf_counter() - t0) / subset
    geo = geometric()
    agree = np.allclose(geo.info["scale"][:subset], ref.info["scale"], rtol=1e-7)
    ratio = t_lp * n_commands / t_geo
    print(f"[1] direct allocation, m=14 n=3, {n_commands} commands")
    print(
        f"    geometric (vectorised, facets included): {t_geo * 1e3:8.1f} ms "
        f"({t_geo / n_commands * 1e6:.2f} us/command)"
    )
    print(
        f"    scipy linprog per command (timed on {subset}, extrapolated): "
        f"{t_lp * n_commands:8.2f} s ({t_lp * 1e6:.0f} us/command)"
    )
    print(
        f"    persistent HiGHS model, warm-started (timed on {subset}):   "
        f"{t_highs * n_commands:8.2f} s ({t_highs * 1e6:.0f} us/command)"
    )
    print(
        f"    ratio linprog / geometric = {ratio:,.0f}x (target >= 500x) "
        f"{'OK' if ratio >= 500 else 'MISSED'}; scales agree on the subset: {agree}"
    )


def bench_6d() -> None:
    rng = np.random.default_rng(1)
    B = rng.normal(size=(6, 14))
    lo, hi = -rng.uniform(0.2, 1.0, 14), rng.uniform(0.2, 1.0, 14)

    def build():
        Z = Zonotope(B, lo, hi)
        return Z.facets, Z.volume

    t = _best(build, 7)
    (A, _), vol = build()
    print(
        f"[2] 6-D attainable set, m=14: {len(A)} facets + exact volume ({vol:.4g}) in "
        f"{t * 1e3:.1f} ms (best of 7; target < 50 ms) {'OK' if t < 0.05 else 'MISSED'}"
    )


def bench_envelope(workers: int) -> None:
    from ftsizing import evaluate_allocators
    from ftsizing.allocation.study import load_evaluation

    cfg = load_evaluation("paper_lpc_envelope")
    t0 = time.perf_counter()
    table = evaluate_allocators(cfg, workers=workers)
    t = time.perf_counter() - t0
    print(
        f"[3] paper_lpc_envelope: {len(cfg.speeds)} speeds x {len(cfg.allocators)} allocators x "
        f"{len(cfg.axes)} axis sets x {len(cfg.cases)} cases = {len(table)} rows in {t:.1f} s "
        f"on {workers} workers (target < 300 s) {'OK' if t < 300 else 'MISSED'}"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--commands", type=int, default=10_000)
    p.add_argument("--linprog-subset", type=int, default=300)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--skip-envelope", action="store_true")
    a = p.parse_args()
    bench_direct_allocation(a.commands, a.linprog_subset)
    bench_6d()
    if not a.skip_envelope:
        bench_envelope(a.workers)


if __name__ == "__main__":
    main()
