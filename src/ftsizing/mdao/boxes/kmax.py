"""XDSM box "K_max": the largest sizing factor of every effector over the cases (eq 53).

    K_max = [max_j k_1,j, ..., max_j k_m,j]                         (eq 53-54)

over the (condition, failure case) pairs the sizing allocation solved
(``data:sizing:cases:solved``, per condition ``data:sizing:<c>:cases:solved``:
status ``optimal`` or ``unbalanced``), conditions × cases stacked condition by
condition. Ties go to the first pair in that order (the first case in scenario
order, as in :func:`ftsizing.size`). The pair that sets each k_i,max is reported
by its index in ``data:sizing:K_max_driver`` (condition c, case j: c·p + j in the
stacked order; ``NO_DRIVER`` = -1 where K_max = 1; a number, so that FAST-OAD's
XML round-trips it) and, once the loop has
converged (:class:`SizingOutcome`, outside the loop so that the loop's residual
norms are the paper loop's), as numbers: ``data:sizing:K_max_driving_condition``
and ``:K_max_driving_case`` (indices, -1 where K_max = 1).

Pairs that were not sized or whose requirement was not met cannot drive K_max:
no sizing within the caps makes them controllable. They are counted, never
hidden: ``data:sizing:unmet_cases`` and ``data:sizing:met_cases`` (also from
:class:`SizingOutcome`). When no pair
at all is met, K_max = 1 is **not** a fault-tolerant design: the effectors keep
their initial sizing because nothing can make them tolerant, and
``met_cases = 0`` says so (:class:`~ftsizing.mdao.drivers.run.MdaoResult` reports the
study as ``unmet`` and ``ftsizing run`` exits with status 3).

Non-smooth output: K_max is a maximum (its derivative jumps where the driving
pair changes). Partials are analytic where it is smooth: ∂k_i,max/∂k_i,j = 1 for
the driving pair j (0 elsewhere, and 0 when K_max = 1 holds at its floor); the
counts are piecewise constant (zero derivatives, not declared).

Local names: inputs ``K_<c>`` and ``solved_<c>`` of condition index ``c``;
outputs ``k_max`` and ``driver`` (:class:`KmaxComp`), ``driving_condition``,
``driving_case``, ``unmet``, ``met`` (:class:`SizingOutcomeComp`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.variables import DRIVER
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, LocalNames
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import (
    BY_EFFECTOR,
    DRIVING_CASE,
    DRIVING_CONDITION,
    K_CASES,
    K_MAX,
    MET,
    NO_DRIVER,
    SOLVED,
    UNMET,
    VERDICT_REF,
)

__all__ = ["KmaxAggregation", "KmaxComp", "SizingOutcome", "SizingOutcomeComp", "aggregate"]

#: Sizing factors closer than this tie; the first case in scenario order drives.
TIE = 1e-9


def aggregate(K_cases, solved, names):
    """K_max (eq 53), per effector the index and name of the row that drives it (-1, None: K_max = 1).

    With no solved row, K_max = 1 and no driver: the caller must report that nothing
    was sized (``solved`` all zero), as :class:`KmaxAggregation` does.
    """
    K = np.asarray(K_cases, dtype=float)
    ok = np.asarray(solved, dtype=float) > 0.5
    if not ok.any():
        return np.ones(K.shape[1]), [None] * K.shape[1], np.full(K.shape[1], -1)
    Kok = np.where(ok[:, None], K, -np.inf)
    kmax = np.maximum(Kok.max(axis=0), 1.0)
    first = np.argmax(Kok >= kmax - TIE, axis=0)
    driving = np.where(kmax > 1.0 + TIE, first, -1)
    drivers = [names[j] if j >= 0 else None for j in driving]
    return kmax, drivers, driving


class _StackedCases(LocalNames, om.ExplicitComponent):
    """Inputs: every condition's ``K_<c>`` (p, m) and ``solved_<c>`` (p,).

    Options: ``n_effectors`` (m), ``case_names`` (p), ``condition_names`` and
    ``keys`` (per condition, the key of its FAST-OAD names; ``(None,)`` for the
    one-point loop).
    """

    def initialize(self):
        self.options.declare("n_effectors", types=int, desc="number of effectors m")
        self.options.declare("case_names", types=(list, tuple), desc="names of the failure cases, in order")
        self.options.declare("condition_names", types=(list, tuple), desc="names of the flight conditions")
        self.options.declare(
            "keys",
            default=(None,),
            types=(list, tuple),
            desc="per condition, the key of its names (None: one point)",
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {
            "n_effectors": su.layout.m,
            "case_names": su.case_names,
            "condition_names": su.condition_names,
            "keys": su.keys,
        }

    def _case_names(self) -> dict:
        out = {}
        for c, key in enumerate(self.options["keys"]):
            out[f"K_{c}"] = point_name(K_CASES, key)
            out[f"solved_{c}"] = point_name(SOLVED, key)
        return out

    def _add_case_inputs(self):
        m, p = self.options["n_effectors"], len(self.options["case_names"])
        self._k = [f"K_{c}" for c in range(len(self.options["keys"]))]
        self._solved = [f"solved_{c}" for c in range(len(self.options["keys"]))]
        for k, solved in zip(self._k, self._solved):
            self.add_input(k, val=np.ones((p, m)), units=None, desc="sizing factors per case (eq 52)")
            self.add_input(
                solved, val=np.zeros(p), units=None, desc="1 where the case's sizing met its requirement"
            )

    def _pair_names(self) -> list[str]:
        cases, conditions = self.options["case_names"], self.options["condition_names"]
        if tuple(self.options["keys"]) == (None,):
            return list(cases)
        return [f"{case} @ {cond}" for cond in conditions for case in cases]

    def _aggregate(self, inputs):
        K = np.vstack([inputs[k] for k in self._k])
        solved = np.concatenate([inputs[s] for s in self._solved])
        return (*aggregate(K, solved, self._pair_names()), solved)


class KmaxComp(_StackedCases):
    """``k_max`` (m,) from every condition's ``K_<c>`` (p, m); the driving pair indices."""

    def fastoad_names(self, key=None):
        return {**self._case_names(), "k_max": K_MAX, "driver": DRIVER}

    def setup(self):
        self._add_case_inputs()
        m = self.options["n_effectors"]
        self.add_output(
            "k_max", val=np.ones(m), tags=[BY_EFFECTOR], units=None, desc="maximum sizing factors (eq 53)"
        )
        self.add_output(
            "driver",
            val=np.full(m, float(NO_DRIVER)),
            ref=VERDICT_REF,
            tags=[BY_EFFECTOR],
            units=None,
            desc="index of the case that sets each K_max (scenario order; -1: none)",
        )

    def setup_partials(self):
        m, p = self.options["n_effectors"], len(self.options["case_names"])
        # each condition's K is (p, m) row-major: entry (j, i) is column j*m + i
        rows = np.repeat(np.arange(m), p)
        cols = (np.arange(p)[None, :] * m + np.arange(m)[:, None]).ravel()
        self.declare_partials("k_max", self._k, rows=rows, cols=cols)

    def compute_partials(self, inputs, partials):
        """∂K_max/∂K of each condition: 1 at the driving pair of a live K_max (> 1)."""
        m, p = self.options["n_effectors"], len(self.options["case_names"])
        _, _, driving, _ = self._aggregate(inputs)
        for c, k in enumerate(self._k):
            J = np.zeros((m, p))
            here = (driving >= c * p) & (driving < (c + 1) * p)
            J[np.flatnonzero(here), driving[here] - c * p] = 1.0
            partials["k_max", k] = J.ravel()

    def compute(self, inputs, outputs):
        kmax, _, driving, _ = self._aggregate(inputs)
        outputs["k_max"] = kmax
        outputs["driver"] = np.where(driving >= 0, driving, NO_DRIVER).astype(float)


class SizingOutcomeComp(_StackedCases):
    """After convergence: the driving (condition, case) of every K_max and the met/unmet counts."""

    def fastoad_names(self, key=None):
        return {
            **self._case_names(),
            "driving_condition": DRIVING_CONDITION,
            "driving_case": DRIVING_CASE,
            "unmet": UNMET,
            "met": MET,
        }

    def setup(self):
        self._add_case_inputs()
        m = self.options["n_effectors"]
        self.add_output(
            "driving_condition",
            val=-np.ones(m),
            tags=[BY_EFFECTOR],
            units=None,
            desc="index of the condition that sets each K_max (-1: K_max = 1)",
        )
        self.add_output(
            "driving_case",
            val=-np.ones(m),
            tags=[BY_EFFECTOR],
            units=None,
            desc="index of the failure case that sets each K_max (-1: K_max = 1)",
        )
        self.add_output(
            "unmet", val=0.0, units=None, desc="(condition, case) pairs whose requirement was not met"
        )
        self.add_output("met", val=0.0, units=None, desc="(condition, case) pairs sized to their requirement")

    def compute(self, inputs, outputs):
        p = len(self.options["case_names"])
        _, _, driving, solved = self._aggregate(inputs)
        outputs["driving_condition"] = np.where(driving >= 0, driving // p, -1)
        outputs["driving_case"] = np.where(driving >= 0, driving % p, -1)
        met = int(np.count_nonzero(solved > 0.5))
        outputs["met"] = met
        outputs["unmet"] = solved.size - met


class KmaxAggregation(FastoadNames):
    """:class:`KmaxComp` under its FAST-OAD names, built from the scenario."""

    box_class = KmaxComp


class SizingOutcome(FastoadNames):
    """:class:`SizingOutcomeComp` under its FAST-OAD names, built from the scenario."""

    box_class = SizingOutcomeComp
