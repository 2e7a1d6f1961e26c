r"""The T/W ratios and surface area ratios that would make every constrained case hold.

For each effector family f (sizing paper §VII.A: a rotor family's max thrust is
(T/W)_f · MTOW · g / n_f, a surface's area r_f · S_parent, and effectiveness is
proportional to both, eq 34-37), the smallest factor k_f ≥ 1 such that scaling the
family's live, resizable columns by k_f (the others at K = 1) gives every
constrained failure case j an exact index ρ_j(k_f) ≥ α ρ_ref; the required ratio
is k_f times the current one (``data:fault_tolerance:required_ratio:<family>``).

Why bisection is exact here: a column whose range holds 0 sweeps a set that is
star-shaped about 0, so scaling it up only enlarges the attainable set
(:func:`ftsizing.max_exact_index`, its proof), and ρ_j(k) is non-decreasing in k.
The failed effectors and the partners of failed surfaces are not resized, as in
the sizing allocation (eq 50); the failed surface keeps its size, so for a
surface family the answer is the one-family analogue of K_max, not a guarantee
for growing the whole family (its locked member would grow too). k_f is searched
in [1, k_cap]; a family that cannot make a case hold within k_cap reports
k_cap · ratio and ``data:fault_tolerance:required_ratio_met:<family>`` = 0.

Cost: ≈ 30 exact-index evaluations per case and family, so this box reports after
an optimisation (like the rank check), it is not meant for the optimiser's loop.
Outputs are piecewise smooth in the inputs but no partials are declared.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.controllability.exact_index import exact_index
from ftsizing.mdao._base import ScenarioOptions, for_case
from ftsizing.mdao.disciplines.margins import reference_index_gradient, screened_cases
from ftsizing.mdao.variables import family_desc
from ftsizing.sizing.scale_search import smallest_passing_scale

__all__ = ["RequiredRatios", "required_factor"]

PREFIX = "data:fault_tolerance:required_ratio"


def _index(vehicle, case, K) -> float:
    vehicle = for_case(vehicle, case)
    fs = case.failed_system(vehicle, K)
    return exact_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0).lower_bound


def required_factor(vehicle, cases, columns, required, *, k_cap, rtol=1e-6):
    """Smallest k in [1, k_cap] holding ρ_j ≥ ``required`` for every case, and whether met.

    Bisection (:func:`ftsizing.sizing.scale_search.smallest_passing_scale` without a
    grid: ρ_j is non-decreasing in k, module docstring) on the margin
    min_j ρ_j(k) − ``required``, which stops at the first failing case.
    """

    def margin(k):
        worst = np.inf
        for case in cases:
            K = np.ones(vehicle.m)
            free = np.zeros(vehicle.m, bool)
            free[list(columns)] = True
            free &= ~case.frozen(vehicle) & case.live(vehicle)
            K[free] = k
            m = _index(vehicle, case, K) - required
            if m < 0.0:
                return m
            worst = min(worst, m)
        return worst

    return smallest_passing_scale(margin, 1.0, k_cap, rtol=rtol)


class RequiredRatios(ScenarioOptions, om.ExplicitComponent):
    """Per family: the ratio (T/W or area ratio) that makes every constrained case hold."""

    def setup(self):
        su = self.su
        self.add_vehicle_inputs()
        rho0 = reference_index_gradient(su.vehicle, su.reference_columns).value
        self._C = screened_cases(su, su.vehicle, rho0)
        self.add_input(
            "data:fault_tolerance:reference",
            val=rho0,
            units=None,
            desc="reference exact authority index rho_ref",
        )
        for f in su.layout.families:
            self.add_input(
                f.ratio_name, val=su.design[f.ratio_name], units=None, desc=family_desc(f, "ratio")
            )
            self.add_output(
                f"{PREFIX}:{f.name}",
                val=su.design[f.ratio_name],
                units=None,
                desc=f"{f.name}: ratio at which every constrained case holds",
            )
            self.add_output(
                f"{PREFIX}_met:{f.name}",
                val=1.0,
                units=None,
                desc="1 if that ratio is within k_cap times the current one, else 0",
            )

    def compute(self, inputs, outputs):
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        required = su.alpha * float(inputs["data:fault_tolerance:reference"][0])
        cases = [c for c, keep in zip(su.cases, self._C) if keep]
        for f in su.layout.families:
            k, met = required_factor(veh, cases, f.columns, required, k_cap=su.k_cap)
            outputs[f"{PREFIX}:{f.name}"] = k * inputs[f.ratio_name][0]
            outputs[f"{PREFIX}_met:{f.name}"] = 1.0 if met else 0.0
