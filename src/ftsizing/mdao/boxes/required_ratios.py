r"""The T/W ratios and surface area ratios that would make every constrained case hold.

For each effector group f (sizing paper §VII.A: a rotor effector group's max thrust is
(T/W)_f · MTOW · g / n_f, a surface's area r_f · S_parent, and effectiveness is
proportional to both, eq 34-37), the smallest factor k_f ≥ 1 such that scaling the
effector group's live, resizable columns by k_f (the others at K = 1) gives every
constrained failure case j an exact index ρ_j(k_f) ≥ α ρ_ref; the required ratio
is k_f times the current one (``data:fault_tolerance:required_ratio:<group>``).

Why bisection is exact here: a column whose range holds 0 sweeps a set that is
star-shaped about 0, so scaling it up only enlarges the attainable set
(:func:`ftsizing.max_exact_index`, its proof), and ρ_j(k) is non-decreasing in k.
The failed effectors and the partners of failed surfaces are not resized, as in
the sizing allocation (eq 50); the failed surface keeps its size, so for a
surface effector group the answer is the one-group analogue of K_max, not a guarantee
for growing the whole effector group (its locked member would grow too). k_f is searched
in [1, k_cap]; an effector group that cannot make a case hold within k_cap reports
k_cap · ratio and ``data:fault_tolerance:required_ratio_met:<group>`` = 0.

Cost: ≈ 30 exact-index evaluations per case and effector group, so this box reports after
an optimisation (like the rank check), it is not meant for the optimiser's loop.
Outputs are piecewise smooth in the inputs but no partials are declared.

Local names: inputs ``Bl``, ``Bnl``, ``lower``, ``upper``, ``u0``, ``reference``,
``<f>:ratio``; outputs ``<f>:required_ratio`` and ``<f>:required_ratio_met``
(:meth:`RequiredRatiosComp.fastoad_names`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.exact_index import exact_index
from ftsizing.io.variables import REFERENCE
from ftsizing.io.variables import REQUIRED_RATIO as PREFIX
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, VehicleModelInputs, for_case
from ftsizing.mdao.disciplines.margins import reference_index_gradient, screened_cases
from ftsizing.mdao.variables import group_desc
from ftsizing.sizing.scale_search import smallest_passing_scale

__all__ = ["RequiredRatios", "RequiredRatiosComp", "required_factor"]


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


class RequiredRatiosComp(VehicleModelInputs, om.ExplicitComponent):
    """Per effector group: the ratio (T/W or area ratio) that makes every constrained case hold.

    Options
    -------
    vehicle, condition :
        As :class:`~ftsizing.mdao._base.VehicleModelInputs`.
    layout : Layout
        The effector groups.
    cases : tuple of FailureCase
        The constrained failure cases (the set-up's screened ones, :func:`from_setup`).
    alpha, k_cap : float
        Requirement α of eq 51 and the largest scale searched.
    reference : float
        Initial value of the input ``reference`` (ρ_ref).
    defaults : dict
        Initial values of the inputs by local name.
    """

    def initialize(self):
        self.declare_vehicle_options()
        self.options.declare(
            "layout", recordable=False, desc="effector groups (ftsizing.model.layout.Layout)"
        )
        self.options.declare("cases", recordable=False, desc="the constrained failure cases (FailureCase)")
        self.options.declare("alpha", default=1.0, types=float, desc="requirement alpha of eq 51")
        self.options.declare("k_cap", default=3.0, desc="largest scale of an effector group's ratio searched")
        self.options.declare(
            "reference", default=1.0, types=float, desc="initial rho_ref (the input's value)"
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        rho0 = reference_index_gradient(su.vehicle, su.reference_columns).value
        screened = screened_cases(su, su.vehicle, rho0)
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "layout": su.layout,
            "cases": tuple(case for case, keep in zip(su.cases, screened) if keep),
            "alpha": float(su.alpha),
            "k_cap": su.k_cap,
            "reference": float(rho0),
        }

    def fastoad_names(self, key=None):
        out = {**self.model_names(key), "reference": REFERENCE}
        for f in self.options["layout"].groups:
            out[f"{f.name}:ratio"] = f.ratio_name
            out[f"{f.name}:required_ratio"] = f"{PREFIX}:{f.name}"
            out[f"{f.name}:required_ratio_met"] = f"{PREFIX}_met:{f.name}"
        return out

    def setup(self):
        self.add_vehicle_inputs()
        self.add_input(
            "reference",
            val=self.options["reference"],
            units=None,
            desc="reference exact authority index rho_ref",
        )
        for f in self.options["layout"].groups:
            ratio = self.default(f"{f.name}:ratio", 1.0)
            self.add_input(f"{f.name}:ratio", val=ratio, units=None, desc=group_desc(f, "ratio"))
            self.add_output(
                f"{f.name}:required_ratio",
                val=ratio,
                units=None,
                desc=f"{f.name}: ratio at which every constrained case holds",
            )
            self.add_output(
                f"{f.name}:required_ratio_met",
                val=1.0,
                units=None,
                desc="1 if that ratio is within k_cap times the current one, else 0",
            )

    def compute(self, inputs, outputs):
        o = self.options
        veh = self.vehicle_from_inputs(inputs)
        required = o["alpha"] * float(inputs["reference"][0])
        for f in o["layout"].groups:
            k, met = required_factor(veh, o["cases"], f.columns, required, k_cap=o["k_cap"])
            outputs[f"{f.name}:required_ratio"] = k * inputs[f"{f.name}:ratio"][0]
            outputs[f"{f.name}:required_ratio_met"] = 1.0 if met else 0.0


class RequiredRatios(FastoadNames):
    """:class:`RequiredRatiosComp` under its FAST-OAD names, built from the scenario."""

    box_class = RequiredRatiosComp
