"""Benchmarks of the fault-tolerant sizing (the sizing allocation of eq 52).

Prints, measured in this one run:

1. The exact sizing allocation (``ftsizing.sizing.size_case``: sign patterns ×
   DAQP QPs, certified) per scenario of ``paper_sizing`` × requirement case:
   median time. Target: ≤ 50 ms.
2. The whole ``paper_sizing`` study (``ftsizing.size``: screening of the 66
   scenarios, 48 controllable × 4 cases, XACAI and the ACAI comparison).
   Target: ≤ 15 s on 2 cores.
3. For every scenario and case, the baseline named ``size_case_multistart``
   (the paper's method: SLSQP over [δ, K] from ``--starts`` starts) against the
   exact method: time ratio (baseline / exact) and objective ratio
   (baseline / exact; ≥ 1 means the exact method is never worse).

Run: python benchmarks/bench_sizing.py [--starts 4] [--cases 1,2,3,4]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import ftsizing as fts
from ftsizing.sizing import size_case, size_case_multistart


def _scenarios(study, result):
    by_name = {str(r.failure): r.failure for r in result.cases[0].results}
    return [by_name[f] for f in result.controllable]


def bench_study(study):
    fts.size(study, cases=[4])  # warm-up (imports, caches)
    t0 = time.perf_counter()
    result = fts.size(study)
    dt = time.perf_counter() - t0
    n = sum(len(c.results) for c in result.cases) + sum(
        len(c.results) for v in result.comparison.values() for c in v
    )
    print(
        f"paper_sizing study: {len(result.screened)} scenarios screened, "
        f"{len(result.controllable)} controllable, {n} sizing allocations (XACAI + ACAI) in "
        f"{dt:.2f} s on {os.cpu_count()} cores; target <= 15 s {'OK' if dt <= 15 else 'MISSED'}"
    )
    return result


def bench_per_scenario(study, result, cases):
    veh, rho = study.vehicle, result.rho_ref
    alphas = {c.number: c.alpha for c in result.cases}
    times = []
    for number in cases:
        for failure in _scenarios(study, result):
            reps = []
            for _ in range(3):
                t0 = time.perf_counter()
                size_case(veh, failure, alpha=alphas[number], rho_ref=rho)
                reps.append(time.perf_counter() - t0)
            times.append(min(reps))
    med = statistics.median(times)
    print(
        f"exact sizing allocation: median {med * 1e3:.2f} ms per scenario over {len(times)} "
        f"(scenario, case) pairs, max {max(times) * 1e3:.2f} ms; target <= 50 ms "
        f"{'OK' if med <= 0.05 else 'MISSED'}"
    )


def bench_baseline(study, result, cases, starts):
    veh, rho = study.vehicle, result.rho_ref
    print(f"\nexact vs baseline size_case_multistart (SLSQP, {starts} starts), per scenario:")
    print(
        f"{'case':>4}  {'failure':40s} {'exact ms':>9} {'base ms':>9} {'t ratio':>8} "
        f"{'J exact':>11} {'J base':>11} {'J ratio':>8}"
    )
    worse, t_ratios, j_ratios = 0, [], []
    for c in result.cases:
        if c.number not in cases:
            continue
        for failure in _scenarios(study, result):
            ex = size_case(veh, failure, alpha=c.alpha, rho_ref=rho)
            base = size_case_multistart(veh, failure, alpha=c.alpha, rho_ref=rho, starts=starts)
            tr = base.solve_time / ex.solve_time
            jr = base.objective / ex.objective if base.ok else float("nan")
            worse += base.ok and ex.objective > base.objective * (1 + 1e-9) + 1e-15
            t_ratios.append(tr)
            if base.ok:
                j_ratios.append(jr)
            print(
                f"{c.number:>4}  {failure!s:40s} {ex.solve_time * 1e3:9.2f} "
                f"{base.solve_time * 1e3:9.1f} {tr:8.0f} {ex.objective:11.4e} "
                f"{base.objective:11.4e} {jr:8.5f}{'' if base.ok else '  (baseline ' + base.status + ')'}"
            )
    print(
        f"time ratio baseline/exact: median {statistics.median(t_ratios):.0f}x, "
        f"min {min(t_ratios):.0f}x; objective ratio baseline/exact: min {min(j_ratios):.9f}, "
        f"max {max(j_ratios):.6f}; exact worse than baseline in {worse} of {len(t_ratios)} "
        f"{'OK' if worse == 0 else 'MISSED'}"
    )


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--starts", type=int, default=4, help="baseline starts (default 4)")
    p.add_argument("--cases", default="1,2,3,4", help="cases for the per-scenario parts")
    args = p.parse_args(argv)
    cases = [int(c) for c in args.cases.split(",")]
    study = fts.load_scenario("paper_sizing")
    result = bench_study(study)
    bench_per_scenario(study, result, cases)
    bench_baseline(study, result, cases, args.starts)


if __name__ == "__main__":
    main()
