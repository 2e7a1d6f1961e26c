r"""The constraint form: fault tolerance of the current design (K = 1) for an optimiser.

The paper's loop (:class:`~ftsizing.mdao.groups.sizing_loop.FaultTolerantSizing`) resizes the
effectors until every failure case holds; this box instead reports how far the
**current** design (K = 1) is from holding them, as smooth constraints:

* ``data:fault_tolerance:index`` (p,): the exact authority index ρ_j of every
  failure case (the radius of the largest ball about u0' in eq 33's true
  attainable set, :mod:`ftsizing.mdao.disciplines.margins`, why not XACAI);
* ``data:fault_tolerance:margin`` (p,): m_j = ρ_j − α ρ_ref (eq 51; ≥ 0 holds);
* ``data:fault_tolerance:margin:ks``: the Kreisselmeier–Steinhauser lower bound
  of the smallest relative margin over the constrained cases (Kreisselmeier and
  Steinhauser, "Systematic control design by optimizing a vector performance
  index", IFAC 1979; Martins and Poon 2005, eq 4),

  .. math::

      \mathrm{KS} = r_{\min} - \frac1k\ln\sum_{j\in C} e^{-k(r_j - r_{\min})},\qquad
      r_j = m_j/\rho_\mathrm{ref},

  with r_min − ln|C|/k ≤ KS ≤ r_min (so KS ≥ 0 ⟹ every m_j ≥ 0); k is the
  option ``ks_weight`` (default 100: at most ln|C|/100 ≈ 0.04 ρ_ref conservative);
* ``data:fault_tolerance:tolerated``: the number of cases with m_j ≥ 0 (all p);
  ``:constrained`` (p,): 1 for the cases in C, else 0.

C is fixed once, when the box is set up: the cases the scenario's screening
admits at its initial design (max exact index within 1 ≤ K ≤ k_cap ≥ α_min ρ_ref,
:func:`~ftsizing.mdao.disciplines.margins.screened_cases`), or all cases (option ``cases``).
ρ_ref is the nominal exact index of the reference effectors of the current
design (option ``reference='design'``, the paper's §VII.C) or an input
(``reference='input'``: a fixed requirement, the initial design's value by default).

Units: ρ_j, m_j and ρ_ref are distances in the effort space of the vehicle's
authority axes (N on X/Y/Z, N·m on L/M/N mixed, as in eq 23), so they carry no
single unit; KS is relative (fraction of ρ_ref), the count a number.

Derivatives: analytic, from the active facets of the exact index
(:func:`~ftsizing.controllability.exact_index.exact_index_gradient`) carried
back to B_l, B_nl, limits and u0 (:mod:`ftsizing.mdao.disciplines.margins`). The count and
the mask are piecewise constant (no partials). Inputs are only B_l, B_nl,
limits and u0, so the box works after any effectiveness component.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.disciplines.margins import case_index_gradient, reference_index_gradient, screened_cases
from ftsizing.mdao.variables import BL, BNL, LOWER, U0, UPPER

__all__ = [
    "CONSTRAINED",
    "INDEX",
    "KS",
    "MARGIN",
    "REFERENCE",
    "TOLERATED",
    "FaultToleranceConstraints",
    "ks_min",
]

INDEX = "data:fault_tolerance:index"
MARGIN = "data:fault_tolerance:margin"
KS = "data:fault_tolerance:margin:ks"
TOLERATED = "data:fault_tolerance:tolerated"
CONSTRAINED = "data:fault_tolerance:constrained"
REFERENCE = "data:fault_tolerance:reference"
_WRT = (BL, BNL, LOWER, UPPER, U0)
_FIELDS = {BL: "Bl", BNL: "Bnl", LOWER: "lower", UPPER: "upper", U0: "u0"}


def ks_min(r, k: float):
    """KS lower bound of min(r) with weight k, and its gradient (softmin weights, sum 1)."""
    r = np.asarray(r, dtype=float)
    rmin = r.min()
    e = np.exp(-k * (r - rmin))
    s = e.sum()
    return float(rmin - np.log(s) / k), e / s


class FaultToleranceConstraints(ScenarioOptions, om.ExplicitComponent):
    """Per-case margins ρ_j − α ρ_ref of the current design, their KS aggregate and count.

    Options
    -------
    scenario : str
    ks_weight : float
        k of the KS aggregate (default 100).
    cases : {'screened', 'all'}
        The constrained set C (see the module docstring).
    reference : {'design', 'input'}
        ρ_ref computed from the current design, or an input.
    """

    def initialize(self):
        self._declare_scenario_options()
        self.options.declare(
            "ks_weight",
            default=100.0,
            types=(int, float),
            lower=1e-6,
            desc="KS aggregation weight k (larger: closer to the minimum)",
        )
        self.options.declare("cases", default="screened", values=("screened", "all"))
        self.options.declare("reference", default="design", values=("design", "input"))

    def setup(self):
        su = self.su
        p = su.p
        self.add_vehicle_inputs()
        rho0 = reference_index_gradient(su.vehicle, su.reference_columns).value
        if self.options["cases"] == "all":
            self._C = np.ones(p, dtype=bool)
        else:
            self._C = screened_cases(su, su.vehicle, rho0)
        desc = "reference exact authority index rho_ref (nominal, reference effectors)"
        if self.options["reference"] == "input":
            self.add_input(REFERENCE, val=rho0, desc=desc)
        else:
            self.add_output(REFERENCE, val=rho0, desc=desc)
        self.add_output(INDEX, val=np.zeros(p), desc="exact authority index per failure case, K = 1")
        self.add_output(MARGIN, val=np.zeros(p), desc="index - alpha rho_ref per failure case (>= 0 holds)")
        self.add_output(
            KS,
            val=0.0,
            desc="KS lower bound of the smallest relative margin over the "
            f"constrained cases (k = {self.options['ks_weight']:g})",
        )
        self.add_output(TOLERATED, val=0.0, desc="number of failure cases whose margin is >= 0")
        self.add_output(
            CONSTRAINED,
            val=self._C.astype(float),
            desc="1 for the failure cases the constraints cover, else 0",
        )
        self._cache = (None, None)

    def setup_partials(self):
        self.declare_partials([INDEX, MARGIN, KS], list(_WRT))
        if self.options["reference"] == "design":
            self.declare_partials(REFERENCE, list(_WRT))
        else:
            self.declare_partials([MARGIN, KS], REFERENCE)

    # ------------------------------------------------------------------ numerics
    def _evaluate(self, inputs):
        key = b"".join(np.ascontiguousarray(inputs[n]).tobytes() for n in _WRT)
        if self.options["reference"] == "input":
            key += np.ascontiguousarray(inputs[REFERENCE]).tobytes()
        if self._cache[0] == key:
            return self._cache[1]
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        grads = [case_index_gradient(veh, case) for case in su.cases]
        ref = (
            reference_index_gradient(veh, su.reference_columns)
            if self.options["reference"] == "design"
            else None
        )
        rho = ref.value if ref is not None else float(inputs[REFERENCE][0])
        self._cache = (key, (grads, ref, rho))
        return self._cache[1]

    def compute(self, inputs, outputs):
        grads, _, rho = self._evaluate(inputs)
        index = np.array([g.value for g in grads])
        margin = index - self.su.alpha * rho
        if self.options["reference"] == "design":
            outputs[REFERENCE] = rho
        outputs[INDEX] = index
        outputs[MARGIN] = margin
        outputs[KS] = ks_min(margin[self._C] / rho, self.options["ks_weight"])[0]
        outputs[TOLERATED] = float(np.sum(margin >= 0.0))

    def compute_partials(self, inputs, partials):
        grads, ref, rho = self._evaluate(inputs)
        alpha = self.su.alpha
        index = np.array([g.value for g in grads])
        margin = index - alpha * rho
        _, w = ks_min(margin[self._C] / rho, self.options["ks_weight"])
        wfull = np.zeros(len(grads))
        wfull[self._C] = w
        idx_C = index[self._C]
        for name in _WRT:
            f = _FIELDS[name]
            J = np.array([getattr(g, f).ravel() for g in grads])  # (p, size)
            dref = getattr(ref, f).ravel() if ref is not None else np.zeros(J.shape[1])
            partials[INDEX, name] = J
            partials[MARGIN, name] = J - alpha * dref[None, :]
            # KS(r), r_j = ρ_j/ρ_ref − α: dr_j = dρ_j/ρ_ref − ρ_j dρ_ref/ρ_ref²
            partials[KS, name] = (wfull @ J) / rho - (w @ idx_C) * dref / rho**2
            if ref is not None:
                partials[REFERENCE, name] = dref
        if ref is None:
            partials[MARGIN, REFERENCE] = np.full((len(grads), 1), -alpha)
            partials[KS, REFERENCE] = -(w @ idx_C) / rho**2
