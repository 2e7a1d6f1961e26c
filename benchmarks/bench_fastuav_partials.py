"""Benchmark: the FAST-UAV multirotor block's analytic partials against the finite differences they replace.

Baseline: the same component with the partials it declared before (central finite
differences, relative step 1e-6, on arm length, takeoff thrust and torque, MTOW and α:
ten evaluations of the block per linearisation). Timed: ``run_linearize`` of a problem
holding the block alone, after ``run_model`` at the design (as an optimiser calls it),
median of ``--repeat`` calls, at FAST-UAV's DJI M600 MDO design with the M600's spins
(PNPNPN, no sizable loss) and with PPNNPN (four sizable losses: the implicit-function
step at k* runs too). No FAST-UAV needed.

Run: python benchmarks/bench_fastuav_partials.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import warnings

import openmdao.api as om

from ftsizing.plugin.fastuav import ALPHA, MultirotorHoverRotorLoss
from ftsizing.plugin.fastuav.names import ARMS_LENGTH, MTOW
from ftsizing.plugin.fastuav.names import LIFT_THRUST as THRUST_TO
from ftsizing.plugin.fastuav.names import LIFT_TORQUE as TORQUE_TO
from timing import median_time

#: FAST-UAV's M600 MDO design (problem_outputs_DJI_M600_mdo.xml, fastuav==0.2.0b0)
M600 = {
    ARMS_LENGTH: 0.4887291312330075,
    THRUST_TO: 49.65991654319369,
    TORQUE_TO: 1.2447073823389894,
    MTOW: 15.423052396301784,
}


class FiniteDifferenceBaseline(MultirotorHoverRotorLoss):
    """The block with its former partials: central FD on the continuous inputs."""

    def setup(self):
        super().setup()
        self._declared_partials_patterns.clear()
        self.declare_partials(
            "*",
            [ARMS_LENGTH, THRUST_TO, TORQUE_TO, MTOW, ALPHA],
            method="fd",
            step=1e-6,
            form="central",
            step_calc="rel_avg",
        )

    def compute_partials(self, inputs, partials):
        pass


def _problem(component, pattern):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("rl", component(spin_pattern=pattern), promotes=["*"])
    prob.setup()
    prob.set_val("data:geometry:arms:number", float(len(pattern)))
    prob.set_val("data:propulsion:multirotor:propeller:number", float(len(pattern)))
    for name, value in M600.items():
        prob.set_val(name, value)
    prob.run_model()
    return prob


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    print(f"{'spins':8s} {'compute':>10s} {'analytic':>10s} {'FD':>10s} {'FD/analytic':>12s}")
    for pattern in ("PNPNPN", "PPNNPN"):
        fast, slow = _problem(MultirotorHoverRotorLoss, pattern), _problem(FiniteDifferenceBaseline, pattern)

        def evaluate(prob=fast):
            prob.model.rl._last = None  # the block keeps its last evaluation for compute_partials
            prob.run_model()

        t_compute = median_time(evaluate, args.repeat)
        fast.run_model()
        t_analytic = median_time(fast.model.run_linearize, args.repeat)
        t_fd = median_time(slow.model.run_linearize, args.repeat)
        print(
            f"{pattern:8s} {t_compute * 1e3:8.2f}ms {t_analytic * 1e3:8.2f}ms {t_fd * 1e3:8.2f}ms "
            f"{t_fd / t_analytic:11.1f}x"
        )


if __name__ == "__main__":
    main()
