"""Benchmark: one design point of the constraint form, warm, with its derivatives.

Builds ``FaultTolerantDesign`` (paper_case_study: 66 failure cases, the exact
index of each with its active-facet gradient, MTOW closed by the mass boxes),
changes the design point (so that no cache answers) and times ``run_model`` +
``compute_totals`` of MTOW and the KS aggregate with respect to the three design
variables of the shipped trade. Target: ≤ 0.3 s. Baseline: the same
totals by finite differences of the whole model (``approx_totals``, forward,
one model run per design variable).

Run: python benchmarks/bench_constraints.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import openmdao.api as om

from ftsizing.mdao import load_setup
from ftsizing.mdao.boxes.constraints import KS, MARGIN
from ftsizing.mdao.drivers.optimisation import optimisation_section
from ftsizing.mdao.groups.fault_tolerant_design import FaultTolerantDesign
from ftsizing.mdao.variables import MTOW

TARGET_S = 0.3
#: The shipped trade's design variables (paper_case_study's mdao.optimisation).
DESIGN_VARIABLES = [d.name for d in optimisation_section(load_setup("paper_case_study")).design_variables]


def problem(su, fd: bool):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("design", FaultTolerantDesign(setup=su, reference="input"), promotes=["*"])
    if fd:
        prob.model.approx_totals(method="fd", step=1e-6)
    prob.setup()
    prob.run_model()
    return prob


def point_time(prob, repeat: int) -> tuple[float, float]:
    """Median (wall, CPU) time of run_model + compute_totals at fresh design points."""
    x0 = {k: float(prob.get_val(k)[0]) for k in DESIGN_VARIABLES}
    wall, cpu = [], []
    for i in range(repeat):
        for k, v in x0.items():
            prob.set_val(k, v * (1 + 1e-3 * (i + 1)))
        t0, c0 = time.perf_counter(), time.process_time()
        prob.run_model()
        prob.compute_totals(of=[MTOW, KS, MARGIN], wrt=DESIGN_VARIABLES)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return float(np.median(wall)), float(np.median(cpu))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    su = load_setup("paper_case_study")
    (t_an, c_an) = point_time(problem(su, fd=False), args.repeat)
    (t_fd, c_fd) = point_time(problem(su, fd=True), args.repeat)
    print(
        f"constraint form, one design point ({su.p} failure cases), run + analytic totals: "
        f"wall {t_an:.3f} s, CPU {c_an:.3f} s (target {TARGET_S} s: wall {t_an / TARGET_S:.2f}x, "
        f"CPU {c_an / TARGET_S:.2f}x the target; CPU time is what an unloaded core would take)"
    )
    print(
        f"baseline, run + finite-difference totals: wall {t_fd:.3f} s, CPU {c_fd:.3f} s; "
        f"analytic is {t_fd / t_an:.1f}x faster (wall), {c_fd / c_an:.1f}x (CPU)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
