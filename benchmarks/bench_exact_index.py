"""Benchmark of the exact index (src/ftsizing/controllability/exact_index.py).

Prints, measured in this one run, the warm time per call of ``exact_index`` on
the full hybrid (m = 10, n = 4, 16 branch zonotopes; target ≤ 1 ms) and on its
reference set (no VTOL rotors), and the ratio against the slow obvious
implementation: cast rays from u0 in many random directions, step along each
in fine steps, test every point for membership of each branch zonotope (its
H-representation, ftsizing.allocation.attainable.Zonotope) and keep the smallest first
exit. That estimate is only an upper bound; the exact value is printed beside it.

Run: python benchmarks/bench_exact_index.py
"""

from __future__ import annotations

import time

import numpy as np

import ftsizing as fts
from baselines import ray_exits
from ftsizing.controllability.exact_index import exact_index
from timing import median_time


def slow_ray_casting(Bl, Bnl, lower, upper, u0, *, directions=400, step=1e-3, tmax=3.0, seed=0):
    """Smallest first exit over random rays (``baselines.ray_exits``)."""
    rng = np.random.default_rng(seed)
    D = rng.normal(size=(directions, len(u0)))
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    return float(ray_exits(Bl, Bnl, lower, upper, u0, D, step, tmax).min())


def main() -> None:
    hybrid = fts.load_vehicle("hybrid_fw_vtol")
    reference = hybrid.without(["tau1", "tau2", "tau3", "tau4"])
    for name, v in (("hybrid m=10 n=4 (16 branches)", hybrid), ("reference set m=6 n=4", reference)):
        args = (v.Bl, v.Bnl, v.lower, v.upper, v.u0)
        r = exact_index(*args, rtol=0)  # compiles the kernel, or loads it from numba's cache
        fast = median_time(lambda args=args: exact_index(*args, rtol=0), 2000)
        fast_rtol = median_time(lambda args=args: exact_index(*args), 2000)
        t0 = time.perf_counter()
        est = slow_ray_casting(*args)
        slow = time.perf_counter() - t0
        print(
            f"exact_index {name}: {fast * 1e3:.3f} ms/call warm (rtol=0), {fast_rtol * 1e3:.3f} ms "
            f"(rtol=1e-6); value {r.value:.6f} in [{r.lower_bound:.6f}, {r.upper_bound:.6f}], "
            f"{r.nodes} nodes"
        )
        print(
            f"  slow ray casting (400 rays, step 1e-3): {slow:.2f} s, estimate {est:.4f} (upper bound); "
            f"ratio {slow / fast:,.0f}x"
        )


if __name__ == "__main__":
    main()
