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

With a continuous index of the loop other than the exact index (``index:
required_set``, :func:`constraint_index`) the same outputs hold that index: the
required-set index λ_j of each case about u0' with the condition's required set
(option ``required_set``), ρ_ref = 1 (the set states the requirement, no gradient)
and m_j = λ_j − α (λ_j ≥ α holds); its gradient is λ's active facet's
(:func:`~ftsizing.controllability.indices.required_set.required_set_gradient`).
A set that follows the mass (accelerations on X Y Z, thrust headroom) is taken at the
input ``mtow`` (the design's MTOW), with ∂λ_j/∂MTOW from the same facet
(:mod:`ftsizing.controllability.indices.required_set_partials`); the moments stay at
the model's inertia (the design computes none); a set in N and N·m reads no MTOW.
XACAI, discontinuous, is never a constraint: a loop on it constrains the exact index.

Units: ρ_j, m_j and ρ_ref are distances in the effort space of the vehicle's
authority axes (N on X/Y/Z, N·m on L/M/N mixed, as in eq 23), so they carry no
single unit; KS is relative (fraction of ρ_ref), the count a number.

Derivatives: analytic, from the active facets of the exact index
(:func:`~ftsizing.controllability.exact_index.exact_index_gradient`) carried
back to B_l, B_nl, limits and u0 (:mod:`ftsizing.mdao.disciplines.margins`); KS's
are ``om.KSComp``'s. The count and the mask are piecewise constant (no partials). Inputs are only B_l, B_nl,
limits and u0, so the box works after any effectiveness component.

Local names of :class:`FaultToleranceMarginsComp`: inputs ``Bl``, ``Bnl``,
``lower``, ``upper``, ``u0`` (``reference`` when it is an input, ``mtow`` when the
required set follows the mass); outputs
``reference``, ``index``, ``margin``, ``relative``, ``tolerated``, ``constrained``.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices import get_index, requiring
from ftsizing.io.variables import CONSTRAINED, INDEX, KS, MARGIN, REFERENCE, RELATIVE, TOLERATED
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import RequiredSetOption, ScenarioOptions, VehicleModelInputs, condition_required_set
from ftsizing.mdao.disciplines.margins import (
    IndexGradient,
    case_index_gradient,
    reference_index_gradient,
    screened_cases,
)

__all__ = [
    "CONSTRAINED",
    "INDEX",
    "KS",
    "MARGIN",
    "REFERENCE",
    "RELATIVE",
    "TOLERATED",
    "FaultToleranceConstraints",
    "FaultToleranceMarginsComp",
    "constrained_cases",
    "constraint_index",
    "reference_gradient",
]

#: The index of the constraint form when the loop's is not continuous (XACAI).
CONSTRAINT_INDEX = "exact"

_WRT = ("Bl", "Bnl", "lower", "upper", "u0")
_NAMES = {
    "reference": REFERENCE,
    "index": INDEX,
    "margin": MARGIN,
    "relative": RELATIVE,
    "tolerated": TOLERATED,
    "constrained": CONSTRAINED,
}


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


def constraint_index(su) -> str:
    """The index the constraint form measures: the loop's when continuous, else the exact index.

    Parameters
    ----------
    su : MdaoSetup
        The resolved set-up (its ``index``).

    Returns
    -------
    str
        A registered index with a gradient: ``su.index`` when the registry says it is
        continuous (``exact``, ``required_set``), else :data:`CONSTRAINT_INDEX`.
    """
    return su.index if get_index(su.index).continuous else CONSTRAINT_INDEX


def reference_gradient(vehicle, columns, index: str = CONSTRAINT_INDEX) -> IndexGradient:
    """ρ_ref of ``index`` on the effectors ``columns`` of ``vehicle`` and its gradient.

    A set index's ρ_ref is its record's constant (1: the set states the requirement),
    with zero gradient; any other index's is the nominal index of the columns
    (:func:`~ftsizing.mdao.disciplines.margins.reference_index_gradient`).

    Parameters
    ----------
    vehicle : Vehicle
    columns : ndarray of bool (m,)
        The reference effectors.
    index : str
        A registered index with a gradient.

    Returns
    -------
    IndexGradient
        On the full model (6, m).
    """
    fixed = getattr(get_index(index), "reference", None)
    if fixed is None:
        return reference_index_gradient(vehicle, columns, index=index)
    m = vehicle.m
    zero = np.zeros((6, m))
    return IndexGradient(float(fixed), zero, zero.copy(), np.zeros(m), np.zeros(m), np.zeros(6))


def constrained_cases(su, cases: str = "screened") -> np.ndarray:
    """The constrained set C as a mask over the set-up's failure cases.

    ``'all'``: every case; ``'screened'``: the cases the scenario's screening
    admits at the initial design (:func:`~ftsizing.mdao.disciplines.margins.screened_cases`
    with the initial design's ρ_ref), both on :func:`constraint_index`.
    """
    if cases == "all":
        return np.ones(su.p, dtype=bool)
    index = constraint_index(su)
    with requiring(condition_required_set(su, 0, index)):
        rho0 = reference_gradient(su.vehicle, su.reference_columns, index).value
        return screened_cases(su, su.vehicle, rho0, index=index)


class FaultToleranceMarginsComp(RequiredSetOption, VehicleModelInputs, om.ExplicitComponent):
    """Per-case margins ρ_j − α ρ_ref of the current design, relative over C, and their count.

    Options
    -------
    vehicle, condition :
        As :class:`~ftsizing.mdao._base.VehicleModelInputs`.
    cases : tuple of FailureCase
        The concrete failure cases.
    alpha : float
        Requirement α of eq 51.
    reference_columns : ndarray of bool or None
        The reference effectors (None: all).
    constrained : ndarray of bool or None
        The constrained set C over the cases (None: all; see the module docstring).
    reference : {'design', 'input'}
        ρ_ref computed from the current design, or an input.
    index : str
        The registered, continuous index measured (default ``'exact'``;
        :func:`constraint_index` from a set-up).
    required_set : RequiredSet or None
        The condition's required set, for a set index
        (:class:`~ftsizing.mdao._base.RequiredSetOption`).
    """

    def initialize(self):
        self.declare_vehicle_options()
        self.options.declare("cases", recordable=False, desc="concrete failure cases (FailureCase)")
        self.options.declare("alpha", default=1.0, types=float, desc="requirement alpha of eq 51")
        self.options.declare(
            "reference_columns",
            default=None,
            allow_none=True,
            recordable=False,
            desc="reference effectors (bool per effector); None: all",
        )
        self.options.declare(
            "constrained",
            default=None,
            allow_none=True,
            recordable=False,
            desc="the constrained failure cases (bool per case); None: all",
        )
        self.options.declare(
            "reference",
            default="design",
            values=("design", "input"),
            desc="rho_ref from the current design's reference effectors, or an input",
        )
        self.options.declare(
            "index", default=CONSTRAINT_INDEX, types=str, desc="the continuous index measured (registered)"
        )
        self.declare_required_set_option()
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        index = constraint_index(su)
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "cases": su.cases,
            "alpha": float(su.alpha),
            "reference_columns": su.reference_columns,
            "index": index,
            "required_set": condition_required_set(su, c, index),
        }

    def fastoad_names(self, key=None):
        return {**self.model_names(key), **self.required_set_names(), **_NAMES}

    @property
    def _columns(self):
        cols = self.options["reference_columns"]
        return np.ones(self.options["vehicle"].m, dtype=bool) if cols is None else cols

    def setup(self):
        p = len(self.options["cases"])
        self.add_vehicle_inputs()
        self.add_required_set_inputs()
        get_index(self.options["index"], needs=("gradient",), purpose="the constraint form")
        with self.requirement_in_force():
            rho0 = reference_gradient(self.options["vehicle"], self._columns, self.options["index"]).value
        C = self.options["constrained"]
        self._C = np.ones(p, dtype=bool) if C is None else np.asarray(C, dtype=bool)
        desc = "reference exact authority index rho_ref (nominal, reference effectors)"
        if self.options["reference"] == "input":
            self.add_input("reference", val=rho0, units=None, desc=desc)
        else:
            self.add_output("reference", val=rho0, units=None, desc=desc)
        self.add_output(
            "index", val=np.zeros(p), units=None, desc="exact authority index per failure case, K = 1"
        )
        self.add_output(
            "margin", val=np.zeros(p), units=None, desc="index - alpha rho_ref per failure case (>= 0 holds)"
        )
        self.add_output(
            "relative",
            val=np.zeros(int(self._C.sum())),
            units=None,
            desc="margin / rho_ref of the constrained failure cases",
        )
        self.add_output("tolerated", val=0.0, units=None, desc="number of failure cases whose margin is >= 0")
        self.add_output(
            "constrained",
            val=self._C.astype(float),
            units=None,
            desc="1 for the failure cases the constraints cover, else 0",
        )
        self._cache = (None, None)

    def setup_partials(self):
        self.declare_partials(["index", "margin", "relative"], list(_WRT))
        if self.options["reference"] == "design":
            self.declare_partials("reference", list(_WRT))
        else:
            self.declare_partials(["margin", "relative"], "reference")
        if self.set_follows_mtow:  # the set's extents scale with the mass
            self.declare_partials(["index", "margin", "relative"], "mtow")

    # ------------------------------------------------------------------ numerics
    def _evaluate(self, inputs):
        key = b"".join(np.ascontiguousarray(inputs[n]).tobytes() for n in _WRT)
        if self.options["reference"] == "input":
            key += np.ascontiguousarray(inputs["reference"]).tobytes()
        if self.set_follows_mtow:
            key += np.ascontiguousarray(inputs["mtow"]).tobytes()
        if self._cache[0] == key:
            return self._cache[1]
        veh = self.vehicle_from_inputs(inputs)
        index = self.options["index"]
        with self.requirement_in_force(inputs):
            grads = [case_index_gradient(veh, case, index=index) for case in self.options["cases"]]
            design = self.options["reference"] == "design"
            ref = reference_gradient(veh, self._columns, index) if design else None
        rho = ref.value if ref is not None else float(inputs["reference"][0])
        self._cache = (key, (grads, ref, rho))
        return self._cache[1]

    def compute(self, inputs, outputs):
        grads, _, rho = self._evaluate(inputs)
        index = np.array([g.value for g in grads])
        margin = index - self.options["alpha"] * rho
        if self.options["reference"] == "design":
            outputs["reference"] = rho
        outputs["index"] = index
        outputs["margin"] = margin
        outputs["relative"] = margin[self._C] / rho
        outputs["tolerated"] = float(np.sum(margin >= 0.0))

    def compute_partials(self, inputs, partials):
        grads, ref, rho = self._evaluate(inputs)
        alpha = self.options["alpha"]
        idx_C = np.array([g.value for g in grads])[self._C]
        for name in _WRT:
            J = np.array([getattr(g, name).ravel() for g in grads])  # (p, size)
            dref = getattr(ref, name).ravel() if ref is not None else np.zeros(J.shape[1])
            partials["index", name] = J
            partials["margin", name] = J - alpha * dref[None, :]
            # r_j = ρ_j/ρ_ref − α: dr_j = dρ_j/ρ_ref − ρ_j dρ_ref/ρ_ref²
            partials["relative", name] = J[self._C] / rho - np.outer(idx_C, dref) / rho**2
            if ref is not None:
                partials["reference", name] = dref
        if ref is None:
            partials["margin", "reference"] = np.full((len(grads), 1), -alpha)
            partials["relative", "reference"] = (-idx_C / rho**2)[:, None]
        if self.set_follows_mtow:  # ρ_ref of a set index is constant
            dm = self.required_set_mass_partials(self.vehicle_from_inputs(inputs), inputs)
            partials["index", "mtow"] = dm
            partials["margin", "mtow"] = dm
            partials["relative", "mtow"] = dm[self._C] / rho


class FaultToleranceConstraints(ScenarioOptions, om.Group):
    """The margins of :class:`FaultToleranceMarginsComp` and their KS aggregate (``om.KSComp``).

    Options
    -------
    scenario : str
    ks_weight : float
        k of the KS aggregate (default 100), ``om.KSComp``'s ``rho``.
    cases, reference :
        The constrained set C (``'screened'``, ``'all'``, :func:`constrained_cases`) and
        whether ρ_ref is computed or an input (:class:`FaultToleranceMarginsComp`).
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
        su = self.su
        C = constrained_cases(su, self.options["cases"])
        margins = FaultToleranceMarginsComp.from_setup(su, constrained=C, reference=self.options["reference"])
        self.add_subsystem("margins", margins, promotes=margins.promotes(su.keys[0]))
        self.add_subsystem(
            "ks",
            om.KSComp(width=int(C.sum()), minimum=True, rho=float(self.options["ks_weight"]), units=None),
            promotes_inputs=[("g", RELATIVE)],
            promotes_outputs=[("KS", KS)],
        )
