"""Fault-tolerant sizing of a study: every controllable failure × every requirement case.

A scenario's ``sizing:`` section (typed in :mod:`ftsizing.model.sections`) lists
the requirement cases of the sizing paper's Table 5 and the options of eq 52::

    sizing:
      cases:                       # numbered from 1, as in Table 5
        - {alpha: 1.0, label: control authority fully preserved}
        - {alpha: 0.75}
        - 0.5                      # a bare number is an alpha
      k_cap: null                  # number, {effector: cap} or null (no cap, eq 50)
      frozen: []                   # never resized (besides failed effectors + partners)
      lam: 1.0e-6                  # λ, ε of eq 52 (λ ≪ ε ≪ 1)
      eps: 1.0e-3
      mode: weighted               # or lexicographic
      index: xacai                 # authority index of eq 51 (ftsizing.INDICES): xacai, acai, exact
      compare: [acai]              # further indices run on the same scenarios (Fig. 5)
      vehicle: hybrid_fw_vtol      # which of the study's vehicles (default: the first)

:func:`size` screens the study's failure entries with the assessment (each
concrete lock variant on its own: ``lock@limits`` gives both signs), sizes every
controllable one for every case and aggregates K_max (eq 53) with the scenario
that drives each entry.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ftsizing.controllability.assessment import assess_in_study, case_authorities
from ftsizing.controllability.indices import (
    DEFAULT_INDEX,
    get_index,
    reference_index,
    requiring,
    study_required_set,
)
from ftsizing.io.errors import InputError
from ftsizing.io.output_schemas import KMAX_CSV, SCENARIOS_CSV
from ftsizing.io.results import ResultTable, csv_text, format_k, json_text, text_out, to_jsonable
from ftsizing.io.writers import effector_si_units
from ftsizing.model.sections import SizingSpec
from ftsizing.sizing.problem import SizingResult, size_case

__all__ = ["SizingCase", "SizingSpec", "SizingStudy", "check_references", "size", "sizing_spec"]

#: Two sizing factors closer than this are a tie for the K_max driver (first scenario wins).
KMAX_TIE = 1e-9


def sizing_spec(study) -> SizingSpec:
    """The study's ``sizing:`` section (typed and checked when the scenario loaded)."""
    study.require("size")
    return study.sizing


# --------------------------------------------------------------- results
@dataclass
class SizingCase:
    """One requirement case (α) of a study, for one authority index.

    Attributes
    ----------
    number : int
        Case number (1-based, Table 5's numbering).
    alpha, label, index, rho_ref, required :
        The requirement α ρ_ref on ``index``.
    results : list of SizingResult
        One per controllable failure scenario, in scenario order.
    kmax : dict
        K_max per effector (eq 53) over the scenarios that met the requirement.
    kmax_driver : dict
        The scenario (canonical failure string) giving each K_max; None where
        K_max = 1 (nothing is oversized).
    """

    number: int
    alpha: float
    label: str
    index: str
    rho_ref: float
    results: list[SizingResult]
    kmax: dict = field(default_factory=dict)
    kmax_driver: dict = field(default_factory=dict)

    @property
    def required(self) -> float:
        return self.alpha * self.rho_ref

    @property
    def not_met(self) -> list[SizingResult]:
        """Scenarios whose requirement could not be met (infeasible or failed)."""
        return [r for r in self.results if not r.ok]

    def to_dict(self) -> dict:
        """The case as written in ``sizing.json`` (``kmax``, ``kmax_driver``: every file's names)."""
        return {
            "case": self.number,
            "alpha": self.alpha,
            "label": self.label or None,
            "index": self.index,
            "rho_ref": self.rho_ref,
            "required": self.required,
            "scenarios": [r.row() for r in self.results],
            "kmax": self.kmax,
            "kmax_driver": self.kmax_driver,
            "not_met": [str(r.failure) for r in self.not_met],
        }


def kmax(results: list[SizingResult], names) -> tuple[dict, dict]:
    """K_max = max over scenarios of k_i (eq 53) and the scenario that attains it."""
    good = [r for r in results if r.ok]
    if not good:
        return {n: None for n in names}, {n: None for n in names}
    K = np.array([r.K for r in good])
    top = K.max(axis=0)
    first = np.argmax(K >= top - KMAX_TIE, axis=0)
    drivers = {
        n: (str(good[j].failure) if top[i] > 1 + KMAX_TIE else None)
        for i, (n, j) in enumerate(zip(names, first))
    }
    return dict(zip(names, top.tolist())), drivers


@dataclass
class SizingStudy:
    """Result of :func:`size`: screening, per-case sizing, K_max, comparisons.

    Attributes
    ----------
    scenario, vehicle : str
    names : tuple of str
        Effector names.
    rho_ref : float
        Reference index of the primary ``index``.
    index : str
    cases : list of SizingCase
        The primary index's cases.
    comparison : dict
        index -> list of SizingCase for the ``compare`` indices (same scenarios).
    screened : list of dict
        Every concrete failure enumerated: failure, controllable, max XACAI, rank.
    options : dict
        λ, ε, mode, caps, frozen.
    """

    scenario: str
    vehicle: str
    names: tuple[str, ...]
    rho_ref: float
    index: str
    cases: list[SizingCase]
    comparison: dict
    screened: list[dict]
    options: dict
    labels: tuple[str, ...] = ()
    warnings: list = field(default_factory=list)  # plausibility warnings (the CLI fills them)
    effector_units: dict = field(default_factory=dict)

    @property
    def effector_labels(self) -> tuple[str, ...]:
        """Display labels of the effectors (the model's, e.g. ρ1, τp), else their names."""
        return tuple(self.labels) if len(self.labels) == len(self.names) else tuple(self.names)

    @property
    def controllable(self) -> list[str]:
        return [s["failure"] for s in self.screened if s["controllable"]]

    def case(self, number: int, index: str | None = None) -> SizingCase:
        """The case with ``number`` (1-based) of ``index`` (default: the primary one)."""
        pool = self.cases if index in (None, self.index) else self.comparison.get(index, [])
        for c in pool:
            if c.number == number:
                return c
        raise InputError(f"no case {number} for index {index or self.index!r}", field="case")

    @property
    def unmet(self) -> dict:
        """The scenarios whose requirement could not be met, over every index and case.

        ``{"count": N, "cases": [{"index", "case", "alpha", "count", "failures"}, ...]}``,
        one entry per (index, case) with at least one; ``count`` 0 and ``cases`` []
        when every requirement is met.
        """
        cases = [
            {
                "index": c.index,
                "case": c.number,
                "alpha": c.alpha,
                "count": len(c.not_met),
                "failures": [str(r.failure) for r in c.not_met],
            }
            for c in self._all_cases()
            if c.not_met
        ]
        return {"count": sum(c["count"] for c in cases), "cases": cases}

    def to_dict(self) -> dict:
        return to_jsonable(
            {
                "unmet": self.unmet,
                "warnings": list(self.warnings),
                "scenario": self.scenario,
                "vehicle": self.vehicle,
                "index": self.index,
                "effectors": list(self.names),
                "labels": list(self.effector_labels),
                "effector_units": {n: self.effector_units.get(n, "1") for n in self.names},
                "rho_ref": self.rho_ref,
                "options": self.options,
                "enumerated": len(self.screened),
                "controllable": len(self.controllable),
                "screened": self.screened,
                "cases": [c.to_dict() for c in self.cases],
                "comparison": {
                    k: {"rho_ref": v[0].rho_ref if v else None, "cases": [c.to_dict() for c in v]}
                    for k, v in self.comparison.items()
                },
            }
        )

    def to_json(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """The JSON document (``{"scenario", "rho_ref", "cases": [...]}``); written when ``path``."""
        return text_out(json_text(self.to_dict()), path, force=force)

    def scenario_rows(self) -> list[dict]:
        """One flat row per (index, case, scenario): K_<name>, delta0_<name> (SI) columns."""
        rows = []
        for c in self._all_cases():
            for r in c.results:
                row = {
                    "index": c.index,
                    "case": c.number,
                    "alpha": c.alpha,
                    "failure": str(r.failure),
                    "status": r.status,
                    "xacai": r.xacai,
                    "authority": r.authority,
                    "required": r.required,
                    "objective": r.objective,
                    "residual": r.residual,
                    "solve_time_s": r.solve_time,
                    "reason": r.reason,
                    "K": r.K_dict,
                    "delta0": r.delta0_dict,
                }
                rows.append(row)
        return rows

    def to_csv(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """``scenarios.csv`` of :meth:`scenario_rows` (columns: ``SCENARIOS_CSV``, one K_<name> and
        delta0_<name>_<unit> per effector); written when ``path`` (never over a file without force)."""
        return text_out(
            csv_text(
                SCENARIOS_CSV, self.scenario_rows(), effectors=self.names, effector_units=self.effector_units
            ),
            path,
            force=force,
        )

    def kmax_table(self) -> ResultTable:
        """K_max with its driving scenario, one row per (index, case, effector)."""
        rows = [
            {
                "index": c.index,
                "case": c.number,
                "alpha": c.alpha,
                "effector": n,
                "kmax": c.kmax[n],
                "driver": c.kmax_driver[n],
                "not_met": len(c.not_met),
            }
            for c in self._all_cases()
            for n in self.names
        ]
        cols = [
            ("index", "index", "{}"),
            ("case", "case", "{}"),
            ("alpha", "alpha", "{:g}"),
            ("effector", "effector", "{}"),
            ("kmax", "K_max", "{:.4f}"),
            ("driver", "driving scenario", "{}"),
            ("not_met", "not met", "{}"),
        ]  # scenarios of the case left out of K_max
        return ResultTable(
            rows, {"scenario": self.scenario, "rho_ref": self.rho_ref}, cols, csv_columns=KMAX_CSV
        )

    def format(self) -> str:
        """K_max per effector (columns) and case (rows), then the drivers."""
        lines = []
        for c in self._all_cases():
            head = f"{c.index.upper()} case {c.number} (alpha {c.alpha:g}, required {c.required:.4f})"
            lines.append(head + "".join(f"  {n}={format_k(c.kmax[n])}" for n in self.names))
            for n in self.names:
                if c.kmax_driver[n]:
                    lines.append(f"    {n:6s} driven by {c.kmax_driver[n]}")
            for r in c.not_met:
                lines.append(f"    requirement not met: {r.failure} ({r.status}: {r.reason})")
        out = [s["failure"] for s in self.screened if not s["controllable"]]
        if out:
            lines.append(
                f"not sized, uncontrollable within the screening's k_cap ({len(out)} of "
                f"{len(self.screened)}; verdicts, not part of K_max): "
                + "; ".join(out[:8])
                + ("; ..." if len(out) > 8 else "")
            )
        return "\n".join(lines)

    def _all_cases(self):
        yield from self.cases
        for v in self.comparison.values():
            yield from v


# --------------------------------------------------------------- running
def _reference(study, index: str, degenerate: str, veh=None) -> float:
    """ρ_ref of the sizing under ``index``: the reference vehicle's nominal index (> 0), or
    the scenario's value, which is the XACAI (another index needs the vehicle)."""
    return reference_index(
        study.reference_vehicle() if veh is None else veh,
        None,
        index,
        degenerate=degenerate,
        value=(study.reference or {}).get("value"),
        value_index=DEFAULT_INDEX,
        refuse="nonpositive",
        source=study.source,
    )


def _indices(study, spec, index) -> list[str]:
    """The primary index (``index`` or the section's) then the compared ones, each registered."""
    if index is not None:
        primary = get_index(index).name
    else:
        primary = get_index(spec.index, source=study.source, field="sizing.index").name
    compare = [get_index(i, source=study.source, field="sizing.compare").name for i in spec.compare]
    return [primary, *[i for i in dict.fromkeys(compare) if i != primary]]


def screening_index(primary: str) -> str:
    """The index the scenarios to size are screened on: the primary index when a verdict
    can be taken on it (it has a maximum over K), else the XACAI."""
    return primary if get_index(primary).has("maximum") else DEFAULT_INDEX


def check_references(study, index: str | None = None) -> None:
    """Refuse, before any work, a ρ_ref that :func:`size` would refuse (InputError).

    ρ_ref of every index the sizing uses (the screening's XACAI, the primary
    ``index`` or the section's, the compared ones), at every condition of the
    scenario: negative, zero, or a value where a vehicle is needed.
    """
    from ftsizing.controllability.assessment import condition_reference

    spec = sizing_spec(study)
    indices = dict.fromkeys([DEFAULT_INDEX, index or spec.index, *spec.compare])
    if not getattr(study, "conditions", ()):
        for ix in indices:
            _reference(study, ix, study.degenerate)
        return
    for c in study.conditions:
        condition_reference(study, c, DEFAULT_INDEX)
        for ix in indices:
            _reference(study, ix, study.degenerate, study.reference_at(c))


def _screen(study, vehicle, name, rho_ref, index=DEFAULT_INDEX):
    """Concrete failure cases of the study's entries for ``name``, each assessed on ``index``.

    Their XACAI comes from one batched pass over the vehicle's healthy columns
    (:func:`~ftsizing.controllability.assessment.case_authorities`).
    """
    seen, cases = set(), []
    for entry in study.entries_for(name):
        for case in entry.case.variants(vehicle):
            if str(case) not in seen:
                seen.add(str(case))
                cases.append(case)
    authorities = case_authorities(vehicle, cases, degenerate=study.degenerate)
    options = {"rho_ref": rho_ref, "index": index, "authorities": authorities}
    return [(case, assess_in_study(study, vehicle, case, **options)) for case in cases]


def _case_numbers(spec, cases, source) -> list[int]:
    n = len(spec.cases)
    if cases is None:
        return list(range(1, n + 1))
    numbers = [cases] if isinstance(cases, (int, np.integer)) else list(cases)
    for c in numbers:
        if isinstance(c, bool) or not isinstance(c, (int, np.integer)) or not 1 <= c <= n:
            raise InputError(
                f"unknown case {c!r}; the sizing section has cases 1..{n}", source=source, field="case"
            )
    if len(set(numbers)) < len(numbers):
        raise InputError(
            f"case {next(c for c in numbers if numbers.count(c) > 1)} given twice; each case is sized once",
            field="case",
        )
    return [int(c) for c in numbers]


def size(
    study,
    *,
    cases=None,
    progress: bool = False,
    index: str | None = None,
    vehicle=None,
    reference=None,
    label: str | None = None,
) -> SizingStudy:
    """Fault-tolerant sizing of a study (sizing paper §VII.C, eq 52-53), at one condition.

    Parameters
    ----------
    study : Scenario
        A loaded scenario with a ``sizing:`` section (see the module docstring).
    cases : int or sequence of int, optional
        Case numbers to run, 1-based as in Table 5 (default: all).
    progress : bool
        Show a tqdm progress bar over (case, scenario).
    index : str, optional
        Overrides the section's primary index (a registered name, :data:`ftsizing.INDICES`).
    vehicle, reference : Vehicle, optional
        The sized vehicle and the reference vehicle at one flight condition
        (:meth:`~ftsizing.model.scenario.Scenario.vehicle_at`, ``reference_at``);
        default: the scenario's own. A scenario with ``conditions:`` needs them:
        :func:`ftsizing.sizing.conditions.size` sizes every condition.
    label : str, optional
        Added to the progress bar's text (the condition's name).

    Returns
    -------
    SizingStudy

    Notes
    -----
    The scenarios sized are the concrete failure cases the assessment finds
    controllable (rank full and max XACAI within ``requirement.k_cap`` ≥
    ``alpha_min`` ρ_ref), with ρ_ref the XACAI of ``reference`` — or, when the
    primary index has a maximum over K (``'exact'``), that index's verdict with
    ρ_ref that index of ``reference`` (the compared indices size the same
    scenarios; :func:`screening_index`). A case whose
    requirement α ρ_ref is higher than the screening's can be infeasible within
    ``sizing.k_cap`` for some of them: those are listed in ``SizingCase.not_met``
    and left out of K_max, never silently.
    """
    spec = sizing_spec(study)
    if vehicle is None and getattr(study, "conditions", ()):
        raise InputError(
            "the scenario has conditions: size them all with ftsizing.size "
            "(ftsizing.sizing.conditions.size), or give vehicle= at one of them",
            source=study.source,
            field="conditions",
        )
    veh = study.sizing_vehicle() if vehicle is None else vehicle
    with requiring(study_required_set(study, veh, label)):  # the required_set index reads it
        return _size_at(
            study, spec, veh, cases=cases, progress=progress, index=index, reference=reference, label=label
        )


def _size_at(study, spec, veh, *, cases, progress, index, reference, label) -> SizingStudy:
    """:func:`size` of ``veh`` (the sizing vehicle at one condition), its required set in force."""
    name = study.sizing_vehicle().name
    numbers = _case_numbers(spec, cases, study.source)
    indices = _indices(study, spec, index)
    primary = indices[0]
    refs: dict = {}

    def ref(ix):  # each index's ρ_ref once; the XACAI's always (its checks come first)
        if ix not in refs:
            refs[ix] = _reference(study, ix, study.degenerate, reference)
        return refs[ix]

    ref(DEFAULT_INDEX)
    screen_index = screening_index(primary)
    screened = _screen(study, veh, name, ref(screen_index), screen_index)
    live = [c for c, a in screened if a.controllable]
    runs = [(ix, n, c) for ix in indices for n in numbers for c in live]
    if progress:
        from tqdm import tqdm

        desc = f"size {study.name}" + (f" at {label}" if label else "")
        runs = tqdm(runs, desc=desc, unit="case", leave=False, disable=None)
    refs = {ix: ref(ix) for ix in indices}
    opts = {
        "lam": spec.lam,
        "eps": spec.eps,
        "mode": spec.mode,
        "k_caps": spec.k_cap,
        "degenerate": study.degenerate,
    }
    results: dict = {}
    for ix, n, c in runs:
        alpha = spec.cases[n - 1].alpha
        frozen = case_frozen(veh, c, spec.frozen)
        results.setdefault((ix, n), []).append(
            size_case(veh, c, alpha=alpha, rho_ref=refs[ix], frozen=frozen, index=ix, **opts)
        )
    per_index = {}
    for ix in indices:
        per_index[ix] = []
        for n in numbers:
            res = results.get((ix, n), [])
            km, drv = kmax(res, veh.names)
            per_index[ix].append(
                SizingCase(n, spec.cases[n - 1].alpha, spec.cases[n - 1].label, ix, refs[ix], res, km, drv)
            )
    return SizingStudy(
        scenario=study.name,
        vehicle=name,
        names=veh.names,
        labels=veh.labels,
        rho_ref=refs[primary],
        index=primary,
        effector_units=effector_si_units(veh),
        cases=per_index[primary],
        comparison={ix: per_index[ix] for ix in indices[1:]},
        screened=[
            {
                "failure": str(c),
                "controllable": a.controllable,
                "max_xacai": a.max_xacai,
                "xacai": a.xacai,
                "rank_full": a.rank_full,
                "exact": a.exact,
                "max_exact": a.max_exact,
            }
            for c, a in screened
        ],
        options={
            **opts,
            "frozen": list(spec.frozen),
            "screening": {"k_cap": study.k_cap, "alpha_min": study.alpha_min, "index": screen_index},
        },
    )


def case_frozen(vehicle, case, extra) -> np.ndarray:
    """Effectors held at k = 1: failed ones, partners of failed surfaces, and ``extra`` names."""
    mask = case.frozen(vehicle)
    for n in extra:
        mask[vehicle.index(n)] = True
    return mask
