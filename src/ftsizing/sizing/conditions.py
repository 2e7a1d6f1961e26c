"""Fault-tolerant sizing over flight conditions: K_max over conditions × failure cases.

A scenario with ``conditions:`` (or ``condition_table:``) is sized at every
condition (:func:`size_conditions`): at each one the vehicle is taken there
(:meth:`~ftsizing.model.scenario.Scenario.vehicle_at`), ρ_ref is the nominal
index of the reference vehicle at that condition (``reference_at``: the failed
vehicle must keep α of the authority the intact one has *there*), every failure
entry is screened and sized as by :func:`ftsizing.sizing.study.size`. Then

.. math:: K_{max,i}(α) = \\max_{c \\in conditions} \\max_{s \\in scenarios(c)} k_i(c, s)

(eq 53 over both), with the driving (condition, failure) pair of each effector.
:func:`size` is the entry point of ``ftsizing size`` and of ``ftsizing.size``:
without conditions it is :func:`ftsizing.sizing.study.size`, unchanged.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ftsizing.controllability.assessment import condition_reference
from ftsizing.controllability.indices import DEFAULT_INDEX
from ftsizing.io.output_schemas import KMAX_BY_CONDITION_CSV, KMAX_CSV, SCENARIOS_CSV
from ftsizing.io.results import ResultTable, csv_text, format_k, json_text, text_out, to_jsonable
from ftsizing.sizing.study import KMAX_TIE, SizingStudy, sizing_spec
from ftsizing.sizing.study import size as size_one

if TYPE_CHECKING:
    from ftsizing.model.scenario import Scenario

__all__ = ["ConditionSizingStudy", "condition_kmax", "size", "size_conditions"]


def size(
    study: Scenario,
    *,
    cases: int | Sequence[int] | None = None,
    progress: bool = False,
    index: str | None = None,
) -> SizingStudy | ConditionSizingStudy:
    """Size a study: over its conditions when it has some (:func:`size_conditions`), else as always.

    Parameters
    ----------
    study : Scenario
        A loaded scenario with a ``sizing:`` section.
    cases : int or sequence of int, optional
        Case numbers to run, 1-based as in Table 5 (default: all).
    progress : bool
        Show a tqdm progress bar.
    index : {'xacai', 'acai', 'exact'}, optional
        Overrides the section's primary index.

    Returns
    -------
    SizingStudy or ConditionSizingStudy

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 52 per failure and requirement case, and eq 53 (K_max);
    Table 5.

    Examples
    --------
    >>> import ftsizing as fts
    >>> study = fts.size(fts.load_scenario("paper_sizing"))
    >>> len(study.cases), round(study.cases[0].kmax["tau1"], 3)  # Table 5, alpha = 1
    (4, 1.881)
    """
    if getattr(study, "conditions", ()):
        return size_conditions(study, cases=cases, progress=progress, index=index)
    return size_one(study, cases=cases, progress=progress, index=index)


def size_conditions(
    study, *, cases=None, progress: bool = False, index: str | None = None
) -> ConditionSizingStudy:
    """Size every failure entry at every condition of ``study`` (module docstring)."""
    sizing_spec(study)
    name = study.sizing_vehicle().name
    per = {}
    for c in study.conditions:
        condition_reference(study, c, DEFAULT_INDEX)  # a reference without authority there: InputError
        veh = study.vehicle_at(name, c)
        per[c.name] = size_one(
            study,
            cases=cases,
            progress=progress,
            index=index,
            vehicle=veh,
            reference=study.reference_at(c),
            label=c.name,
        )
    return ConditionSizingStudy(study.name, name, tuple(study.conditions), per)


def condition_kmax(per: dict, number: int, index: str, names) -> tuple[dict, dict]:
    """K_max over conditions (eq 53) and the (condition, failure) pair that attains it.

    A tie (within :data:`~ftsizing.sizing.study.KMAX_TIE`) goes to the first
    condition, then the first scenario; the pair is None where K_max = 1.
    """
    best = {n: None for n in names}
    pair = {n: None for n in names}
    for cname, st in per.items():
        case = st.case(number, index)
        for n in names:
            k = case.kmax[n]
            if k is None or (best[n] is not None and k <= best[n] + KMAX_TIE):
                continue
            best[n] = k
            pair[n] = (cname, case.kmax_driver[n])
    drivers = {
        n: (
            {"condition": pair[n][0], "failure": pair[n][1]}
            if best[n] is not None and best[n] > 1 + KMAX_TIE and pair[n][1]
            else None
        )
        for n in names
    }
    return best, drivers


@dataclass
class ConditionSizingStudy:
    """Result of :func:`size_conditions`: one :class:`SizingStudy` per condition, and K_max over all.

    Attributes
    ----------
    scenario, vehicle : str
    conditions : tuple of Condition
    per_condition : dict of str to SizingStudy
        By condition name, in the scenario's order.
    """

    scenario: str
    vehicle: str
    conditions: tuple
    per_condition: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)  # plausibility warnings (the CLI fills them)

    @property
    def unmet(self) -> dict:
        """The (condition, scenario) pairs whose requirement could not be met.

        As :attr:`SizingStudy.unmet <ftsizing.sizing.study.SizingStudy.unmet>`, one entry
        per (condition, index, case) with a ``condition`` key, failures written
        ``failure @ condition``.
        """
        cases = [
            {**u, "condition": c, "failures": [f"{f} @ {c}" for f in u["failures"]]}
            for c, st in self.per_condition.items()
            for u in st.unmet["cases"]
        ]
        return {"count": sum(u["count"] for u in cases), "cases": cases}

    @property
    def _first(self) -> SizingStudy:
        return next(iter(self.per_condition.values()))

    @property
    def names(self) -> tuple[str, ...]:
        return self._first.names

    @property
    def effector_labels(self) -> tuple[str, ...]:
        return self._first.effector_labels

    @property
    def index(self) -> str:
        return self._first.index

    def case_keys(self) -> list[tuple[str, int, float, str]]:
        """(index, case number, alpha, label) of every case, primary index first."""
        return [(c.index, c.number, c.alpha, c.label) for c in self._first._all_cases()]

    def kmax(self, number: int, index: str | None = None) -> tuple[dict, dict]:
        """K_max per effector over conditions × failures, and each one's driving pair."""
        return condition_kmax(self.per_condition, number, index or self.index, self.names)

    def kmax_by_condition(self, number: int, index: str | None = None) -> dict:
        """Condition name -> K_max per effector at that condition alone."""
        return {c: st.case(number, index).kmax for c, st in self.per_condition.items()}

    # -- tables ---------------------------------------------------------------
    def kmax_table(self) -> ResultTable:
        """One row per (index, case, effector): K_max over all conditions and its driving pair."""
        rows = []
        for ix, number, alpha, _ in self.case_keys():
            km, drv = self.kmax(number, ix)
            not_met = sum(len(st.case(number, ix).not_met) for st in self.per_condition.values())
            for n in self.names:
                d = drv[n]
                rows.append(
                    {
                        "index": ix,
                        "case": number,
                        "alpha": alpha,
                        "effector": n,
                        "kmax": km[n],
                        "condition": d["condition"] if d else None,
                        "driver": d["failure"] if d else None,
                        "not_met": not_met,
                    }
                )
        cols = [
            ("index", "index", "{}"),
            ("case", "case", "{}"),
            ("alpha", "alpha", "{:g}"),
            ("effector", "effector", "{}"),
            ("kmax", "K_max", "{:.4f}"),
            ("condition", "driving condition", "{}"),
            ("driver", "driving failure", "{}"),
            ("not_met", "not met", "{}"),
        ]
        return ResultTable(
            rows,
            {"scenario": self.scenario, "conditions": [c.name for c in self.conditions]},
            cols,
            csv_columns=KMAX_CSV,
        )

    def kmax_speed_rows(self) -> list[dict]:
        """K_max per condition (one row per condition, index and case): K_max against speed."""
        rows = []
        for ix, number, alpha, _ in self.case_keys():
            for c in self.conditions:
                st = self.per_condition[c.name]
                case = st.case(number, ix)
                rows.append(
                    {
                        "index": ix,
                        "case": number,
                        "alpha": alpha,
                        "condition": c.name,
                        "speed_m_s": c.speed,
                        "rho_ref": case.rho_ref,
                        "sized": len(case.results),
                        "not_met": len(case.not_met),
                        **{f"K_{n}": case.kmax[n] for n in self.names},
                    }
                )
        return rows

    def scenario_rows(self) -> list[dict]:
        """Every (condition, index, case, scenario) row, with a ``condition`` column first."""
        return [{"condition": c, **row} for c, st in self.per_condition.items() for row in st.scenario_rows()]

    def to_dict(self) -> dict:
        cases = []
        for ix, number, alpha, label in self.case_keys():
            km, drv = self.kmax(number, ix)
            per = [(c, st.case(number, ix)) for c, st in self.per_condition.items()]
            cases.append(
                {
                    "case": number,
                    "alpha": alpha,
                    "label": label,
                    "index": ix,
                    "kmax": km,
                    "kmax_driver": {n: d["failure"] if d else None for n, d in drv.items()},
                    "kmax_condition": {n: d["condition"] if d else None for n, d in drv.items()},
                    "scenarios": [
                        {**r.row(), "failure": f"{r.failure} @ {c}", "condition": c}
                        for c, case in per
                        for r in case.results
                    ],
                    "not_met": [f"{r.failure} @ {c}" for c, case in per for r in case.not_met],
                }
            )
        first = self._first
        return to_jsonable(
            {
                "unmet": self.unmet,
                "warnings": list(self.warnings),
                "scenario": self.scenario,
                "vehicle": self.vehicle,
                "index": self.index,
                "effectors": list(self.names),
                "labels": list(self.effector_labels),
                "rho_ref": None,
                "options": first.options,
                "conditions": [
                    {
                        "name": c.name,
                        "speed_m_s": c.speed,
                        "air_density_kg_m3": c.air_density,
                        "axes": None if c.axes is None else list(c.axes),
                    }
                    for c in self.conditions
                ],
                "rho_ref_by_condition": {c: st.rho_ref for c, st in self.per_condition.items()},
                "enumerated": sum(len(st.screened) for st in self.per_condition.values()),
                "controllable": sum(len(st.controllable) for st in self.per_condition.values()),
                "screened": [
                    {"condition": c, **s} for c, st in self.per_condition.items() for s in st.screened
                ],
                "cases": cases,
                "kmax_by_condition": self.kmax_speed_rows(),
            }
        )

    def to_json(self, path: str | Path | None = None, *, force: bool = False) -> str:
        return text_out(json_text(self.to_dict()), path, force=force)

    def to_csv(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """``scenarios.csv``: :meth:`scenario_rows` in the columns of ``SCENARIOS_CSV``."""
        first = self._first
        return text_out(
            csv_text(
                SCENARIOS_CSV,
                self.scenario_rows(),
                effectors=first.names,
                effector_units=first.effector_units,
            ),
            path,
            force=force,
        )

    def kmax_by_condition_csv(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """``kmax_by_condition.csv``: :meth:`kmax_speed_rows`, one K_<effector> column each."""
        rows = [
            {
                **{k: v for k, v in r.items() if not k.startswith("K_")},
                "K": {n: r[f"K_{n}"] for n in self.names},
            }
            for r in self.kmax_speed_rows()
        ]
        return text_out(csv_text(KMAX_BY_CONDITION_CSV, rows, effectors=self.names), path, force=force)

    def format(self) -> str:
        """K_max over conditions per case, its driving pairs, then K_max per condition."""
        lines = []
        for ix, number, alpha, _ in self.case_keys():
            km, drv = self.kmax(number, ix)
            lines.append(
                f"{ix.upper()} case {number} (alpha {alpha:g}), K_max over "
                f"{len(self.conditions)} conditions" + "".join(f"  {n}={format_k(km[n])}" for n in self.names)
            )
            for n in self.names:
                if drv[n]:
                    lines.append(f"    {n:6s} driven by {drv[n]['failure']} at {drv[n]['condition']}")
            for c, st in self.per_condition.items():
                case = st.case(number, ix)
                grown = [
                    f"{n}={format_k(case.kmax[n])}"
                    for n in self.names
                    if case.kmax[n] is not None and case.kmax[n] > 1 + KMAX_TIE
                ]
                miss = f"; not met: {', '.join(str(r.failure) for r in case.not_met)}" if case.not_met else ""
                sized = len(case.results) - len(case.not_met)
                lines.append(
                    f"    at {c:8s} rho_ref {case.rho_ref:.4g}, {len(case.results)} controllable, "
                    f"{sized} sized: {' '.join(grown) or 'nothing resized'}{miss}"
                )
        return "\n".join(lines)

    def speeds(self) -> np.ndarray:
        return np.array([c.speed for c in self.conditions])
