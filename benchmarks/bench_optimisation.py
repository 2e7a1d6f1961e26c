"""Benchmark: the shipped trade solved by SLSQP with analytic derivatives against COBYLA.

The problem is ``fault_tolerant_design_optim.yaml`` built in Python
(:func:`ftsizing.mdao.drivers.optimisation.design_problem`, from paper_case_study's
``mdao.optimisation:`` section): minimise MTOW over the
lift-rotor arm, the VTOL thrust-to-weight ratio and the fin area, subject to
KS(exact-index margins) ≥ 0, MTOW closed by ftsizing's mass boxes. Both drivers
start from the scenario's initial design; the script prints per driver the
model evaluations, gradient evaluations, wall time, the optimum and its
constraint, then the ratios COBYLA / SLSQP (baseline: COBYLA, derivative-free).

Run: python benchmarks/bench_optimisation.py [--maxiter 200]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ftsizing.mdao import load_setup
from ftsizing.mdao.boxes.constraints import KS, TOLERATED
from ftsizing.mdao.drivers.optimisation import design_problem, optimisation_section
from ftsizing.mdao.variables import MTOW


def run(optimizer: str, maxiter: int) -> dict:
    su = load_setup("paper_case_study")
    prob = design_problem(su, optimizer, maxiter=maxiter)
    comp = prob.model.design.constraints.margins
    counts = {"partials": 0}
    original = comp.compute_partials

    def counted(inputs, partials):
        counts["partials"] += 1
        return original(inputs, partials)

    comp.compute_partials = counted
    prob.run_model()  # warm: numba kernels and the screening at set-up are not timed
    evals0 = comp.iter_count
    t0 = time.perf_counter()
    prob.run_driver()
    wall = time.perf_counter() - t0
    return {
        "optimizer": optimizer,
        "evaluations": comp.iter_count - evals0,
        "gradients": counts["partials"],
        "wall_s": wall,
        "x": {d.name: float(prob.get_val(d.name)[0]) for d in optimisation_section(su).design_variables},
        "MTOW": float(prob.get_val(MTOW)[0]),
        "KS": float(prob.get_val(KS).ravel()[0]),
        "tolerated": int(prob.get_val(TOLERATED)[0]),
        "success": bool(prob.driver.result.success) if prob.driver.result is not None else None,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maxiter", type=int, default=200)
    args = ap.parse_args(argv)
    rows = [run("SLSQP", args.maxiter), run("COBYLA", args.maxiter)]
    for r in rows:
        xs = ", ".join(f"{k.split(':')[-2]}:{k.split(':')[-1]}={v:.4f}" for k, v in r["x"].items())
        print(
            f"{r['optimizer']:7s} evaluations {r['evaluations']:4d}  gradients {r['gradients']:3d}  "
            f"wall {r['wall_s']:7.1f} s  MTOW {r['MTOW']:.5f} kg  KS {r['KS']:+.2e}  "
            f"tolerated {r['tolerated']}  success {r['success']}\n        {xs}"
        )
    s, c = rows
    print(
        f"COBYLA / SLSQP: evaluations x{c['evaluations'] / max(s['evaluations'], 1):.1f}, "
        f"wall time x{c['wall_s'] / s['wall_s']:.1f}, "
        f"MTOW difference {c['MTOW'] - s['MTOW']:+.2e} kg, "
        f"largest design-variable difference "
        f"{max(abs(c['x'][k] - s['x'][k]) for k in s['x']):.2e}"
    )
    for dv in optimisation_section(load_setup("paper_case_study")).design_variables:
        name, lo, hi = dv.name, dv.lower, dv.upper
        v = s["x"][name]
        where = "at a bound" if min(v - lo, hi - v) <= 1e-6 * (hi - lo) else "interior"
        print(f"SLSQP optimum {name} = {v:.4f} in [{lo}, {hi}]: {where}")
    return 0 if np.isfinite(s["MTOW"]) else 1


if __name__ == "__main__":
    raise SystemExit(main())
