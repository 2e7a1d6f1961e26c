r"""The constraint form: fault tolerance of the current design (K = 1) for an optimiser.

The paper's loop (:class:`~ftsizing.mdao.groups.sizing_loop.FaultTolerantSizing`) resizes the
effectors until every failure case holds; this box instead reports how far the
**current** design (K = 1) is from holding them, as smooth constraints:

* ``data:fault_tolerance:index`` (p,): the exact authority index ρ_j of every
  failure case (the radius of the largest ball about u0' in eq 33's true
  attainable set, :mod:`ftsizing.mdao.disciplines.margins`, why not XACAI);
* ``data:fault_tolerance:margin`` (p,): m_j = ρ_j − α ρ_ref (eq 51; ≥ 0 holds);
* ``data:fault_tolerance:margin:relative`` (|C|,): r_j = m_j/ρ_ref over the
  constrained cases C;
* ``data:fault_tolerance:margin:ks``: the Kreisselmeier–Steinhauser lower bound
  of the smallest relative margin (Kreisselmeier and Steinhauser, "Systematic
  control design by optimizing a vector performance index", IFAC 1979; Martins
  and Poon 2005, eq 4), OpenMDAO's ``om.KSComp`` with ``minimum=True``,

  .. math::
      \mathrm{KS} = r_{\min} - \frac1k\ln\sum_{j\in C} e^{-k(r_j - r_{\min})},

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
back to B_l, B_nl, limits and u0 (:mod:`ftsizing.mdao.disciplines.margins`); KS's
are ``om.KSComp``'s. The count and the mask are piecewise constant (no partials). Inputs are only B_l, B_nl,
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
    "RELATIVE",
    "TOLERATED",
    "FaultToleranceConstraints",
    "FaultToleranceMargins",
    "constrained_cases",
]

INDEX = "data:fault_tolerance:index"
MARGIN = "data:fault_tolerance:margin"
RELATIVE = "data:fault_tolerance:margin:relative"
KS = "data:fault_tolerance:margin:ks"
TOLERATED = "data:fault_tolerance:tolerated"
CONSTRAINED = "data:fault_tolerance:constrained"
REFERENCE = "data:fault_tolerance:reference"
_WRT = (BL, BNL, LOWER, UPPER, U0)
_FIELDS = {BL: "Bl", BNL: "Bnl", LOWER: "lower", UPPER: "upper", U0: "u0"}


def _declare_case_options(options) -> None:
    options.declare(
        "cases",
        default="screened",
        values=("screened", "all"),
        desc="the constrained failure cases: those the screening admits at the initial design, or all",
    )
    options.declare(
        "reference",
        default="design",
        values=("design", "input"),
        desc="rho_ref from the current design's reference effectors, or an input",
    )


def constrained_cases(su, cases: str = "screened") -> np.ndarray:
    """The constrained set C as a mask over the set-up's failure cases.

    ``'all'``: every case; ``'screened'``: the cases the scenario's screening
    admits at the initial design (:func:`~ftsizing.mdao.disciplines.margins.screened_cases`
    with the initial design's ρ_ref).
    """
    if cases == "all":
        return np.ones(su.p, dtype=bool)
    rho0 = reference_index_gradient(su.vehicle, su.reference_columns).value
    return screened_cases(su, su.vehicle, rho0)


class FaultToleranceMargins(ScenarioOptions, om.ExplicitComponent):
    """Per-case margins ρ_j − α ρ_ref of the current design, relative over C, and their count.

    Options
    -------
    scenario : str
    cases : {'screened', 'all'}
        The constrained set C (see the module docstring).
    reference : {'design', 'input'}
        ρ_ref computed from the current design, or an input.

    ``constrained`` (constructor keyword, like ``setup``): the mask C when the
    caller has it already (:class:`FaultToleranceConstraints`); by default it is
    computed from ``cases``.
    """

    def __init__(self, constrained=None, **kwargs):
        super().__init__(**kwargs)
        self._given_C = None if constrained is None else np.asarray(constrained, dtype=bool)

    def initialize(self):
        self._declare_scenario_options()
        _declare_case_options(self.options)

    def setup(self):
        su = self.su
        p = su.p
        self.add_vehicle_inputs()
        rho0 = reference_index_gradient(su.vehicle, su.reference_columns).value
        self._C = self._given_C if self._given_C is not None else constrained_cases(su, self.options["cases"])
        desc = "reference exact authority index rho_ref (nominal, reference effectors)"
        if self.options["reference"] == "input":
            self.add_input(REFERENCE, val=rho0, units=None, desc=desc)
        else:
            self.add_output(REFERENCE, val=rho0, units=None, desc=desc)
        self.add_output(
            INDEX, val=np.zeros(p), units=None, desc="exact authority index per failure case, K = 1"
        )
        self.add_output(
            MARGIN, val=np.zeros(p), units=None, desc="index - alpha rho_ref per failure case (>= 0 holds)"
        )
        self.add_output(
            RELATIVE,
            val=np.zeros(int(self._C.sum())),
            units=None,
            desc="margin / rho_ref of the constrained failure cases",
        )
        self.add_output(TOLERATED, val=0.0, units=None, desc="number of failure cases whose margin is >= 0")
        self.add_output(
            CONSTRAINED,
            val=self._C.astype(float),
            units=None,
            desc="1 for the failure cases the constraints cover, else 0",
        )
        self._cache = (None, None)

    def setup_partials(self):
        self.declare_partials([INDEX, MARGIN, RELATIVE], list(_WRT))
        if self.options["reference"] == "design":
            self.declare_partials(REFERENCE, list(_WRT))
        else:
            self.declare_partials([MARGIN, RELATIVE], REFERENCE)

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
        outputs[RELATIVE] = margin[self._C] / rho
        outputs[TOLERATED] = float(np.sum(margin >= 0.0))

    def compute_partials(self, inputs, partials):
        grads, ref, rho = self._evaluate(inputs)
        alpha = self.su.alpha
        idx_C = np.array([g.value for g in grads])[self._C]
        for name in _WRT:
            f = _FIELDS[name]
            J = np.array([getattr(g, f).ravel() for g in grads])  # (p, size)
            dref = getattr(ref, f).ravel() if ref is not None else np.zeros(J.shape[1])
            partials[INDEX, name] = J
            partials[MARGIN, name] = J - alpha * dref[None, :]
            # r_j = ρ_j/ρ_ref − α: dr_j = dρ_j/ρ_ref − ρ_j dρ_ref/ρ_ref²
            partials[RELATIVE, name] = J[self._C] / rho - np.outer(idx_C, dref) / rho**2
            if ref is not None:
                partials[REFERENCE, name] = dref
        if ref is None:
            partials[MARGIN, REFERENCE] = np.full((len(grads), 1), -alpha)
            partials[RELATIVE, REFERENCE] = (-idx_C / rho**2)[:, None]


class FaultToleranceConstraints(ScenarioOptions, om.Group):
    """The margins of :class:`FaultToleranceMargins` and their KS aggregate (``om.KSComp``).

    Options
    -------
    scenario : str
    ks_weight : float
        k of the KS aggregate (default 100), ``om.KSComp``'s ``rho``.
    cases, reference :
        Options of :class:`FaultToleranceMargins`.
    """

    def initialize(self):
        self._declare_scenario_options()
        _declare_case_options(self.options)
        self.options.declare(
            "ks_weight",
            default=100.0,
            types=(int, float),
            lower=1e-6,
            desc="KS aggregation weight k (larger: closer to the minimum)",
        )

    def setup(self):
        C = constrained_cases(self.su, self.options["cases"])
        self.add_subsystem(
            "margins",
            FaultToleranceMargins(
                setup=self.su, constrained=C, cases=self.options["cases"], reference=self.options["reference"]
            ),
            promotes=["*"],
        )
        self.add_subsystem(
            "ks",
            om.KSComp(width=int(C.sum()), minimum=True, rho=float(self.options["ks_weight"]), units=None),
            promotes_inputs=[("g", RELATIVE)],
            promotes_outputs=[("KS", KS)],
        )
