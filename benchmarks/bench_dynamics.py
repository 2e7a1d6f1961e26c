"""Closed-loop benchmark: N failure scenarios in one batch, against solve_ivp, in one run.

The scenarios are GUAM-style random failures (``ftsizing.dynamics.campaign``) of the
sizing paper's hybrid (``hybrid_fw_vtol``), each ``--duration`` seconds with a 5 ms
step, the pseudoinverse allocator and a 0.1 s detection latency. The batched
fixed-step RK4 runs all N at once; the reference is the same loop with every step
integrated by ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10), one scenario at a
time as one would without a batch, timed on ``--reference`` of the scenarios and
scaled to N (said in the output). The largest state difference between the two on
those scenarios is printed too.

The batch keeps no time history (``keep_histories=False``): its metrics and verdicts are
accumulated as it runs. The state difference is taken on the reference scenarios, rerun
with their histories.

Run: python benchmarks/bench_dynamics.py [--scenarios N] [--duration S] [--reference K]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import ftsizing as fts
from ftsizing.dynamics import linear_plant, simulate_many
from ftsizing.dynamics.campaign import random_failures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", type=int, default=3000)
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--reference", type=int, default=20, help="scenarios integrated by solve_ivp")
    parser.add_argument("--allocator", default="pseudoinverse")
    args = parser.parse_args()

    vehicle = fts.load_vehicle("hybrid_fw_vtol")
    plant = linear_plant(vehicle)
    failures = random_failures(vehicle, args.scenarios, seed=0, duration=args.duration)
    options = {"latency": 0.1, "duration": args.duration, "allocator": args.allocator, "plant": plant}

    t0 = time.perf_counter()
    runs = simulate_many(vehicle, failures, keep_histories=False, **options)
    t_rk4 = time.perf_counter() - t0
    passed = sum(r.verdict.passed for r in runs)

    k = min(args.reference, args.scenarios)
    t0 = time.perf_counter()
    ref = [simulate_many(vehicle, [f], method="solve_ivp", **options)[0] for f in failures[:k]]
    t_ref = (time.perf_counter() - t0) * args.scenarios / k
    kept = simulate_many(vehicle, failures[:k], **options)
    diff = max(float(np.max(np.abs(a.states - b.states))) for a, b in zip(kept, ref))
    scale = max(float(np.max(np.abs(b.states))) for b in ref)

    print(f"{args.scenarios} scenarios x {args.duration:g} s, {vehicle.name}, {args.allocator}")
    print(f"  batched RK4        {t_rk4:8.2f} s   ({passed} pass the dynamic verdict)")
    print(f"  solve_ivp per step {t_ref:8.2f} s   (one by one, timed on {k}, scaled to {args.scenarios})")
    print(f"  ratio              {t_ref / t_rk4:8.1f} x")
    print(f"  largest state difference on the {k}: {diff:.2e} (peak state {scale:.3g})")


if __name__ == "__main__":
    main()
