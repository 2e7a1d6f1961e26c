"""Controllability assessment of failure cases and the verdict rule.

A failure case is **controllable** when

1. the failure-revised linear model is controllable: rank [A' − λI, B Bf' H] is
   full at every eigenvalue of A' (PBH, eq 17-18 for A'), and
2. the largest XACAI reachable by resizing the live effectors within
   ``1 ≤ K ≤ k_cap`` (failed effectors and the partner of a failed surface not
   resized) is at least ``alpha_min · rho_ref`` (eq 51 with the weakest α).

``index`` names the verdict's index in the registry
(:data:`ftsizing.controllability.indices.INDICES`; any index with a maximum over
K). ``index="exact"`` puts the exact index of eq 33's nonlinear set
(:func:`~ftsizing.controllability.exact_index.exact_index`) in place of the XACAI
in 2., both as sized and in the maximum over K. That maximum is at K = k_cap on
every resizable effector: scaling a column whose range contains 0 only enlarges
its V (or segment), so the attainable set, and the index, are non-decreasing in
K (proof in :func:`~ftsizing.controllability.exact_index.max_exact_index`, which
raises InputError for a resizable effector whose range excludes 0). ρ_ref is then
the exact index of the reference set. The XACAI is reported beside it either way.

With ``k_cap = 1`` and no ρ_ref this is the classical condition of Table 1:
full rank and XACAI > 0. A case with locks at symbolic bounds (``lock@limits``)
is assessed at every bound and the worst variant is reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ftsizing.controllability.authority import xacai
from ftsizing.controllability.indices import (
    DEFAULT_INDEX,
    IndexDefinition,
    get_index,
    negative_reference,
    requiring,
    study_required_set,
)
from ftsizing.controllability.indices import reference_index as reference_of
from ftsizing.controllability.max_xacai import max_xacai
from ftsizing.controllability.rank import pbh_rank
from ftsizing.controllability.trim import trim_case
from ftsizing.io.checks import as_float
from ftsizing.io.output_schemas import ASSESSMENT_CSV
from ftsizing.io.results import ResultTable
from ftsizing.io.writers import effector_si_units
from ftsizing.model.failures import FailureCase, failure_state_matrix
from ftsizing.model.load import as_vehicle
from ftsizing.model.vehicle import Vehicle

if TYPE_CHECKING:
    from ftsizing.model.scenario import Scenario

__all__ = [
    "BATCH_MIN_CASES",
    "Assessment",
    "assess",
    "case_authorities",
    "check_assess_index",
    "condition_reference",
    "driving_row",
    "failure_state_matrix",
    "negative_reference",
    "reference_index",
    "reference_xacai",
    "run_assessment",
    "study_authorities",
]

#: The index always computed and reported beside the verdict's (the sizing paper's XACAI).
REPORTED = get_index(DEFAULT_INDEX)


def check_assess_index(index, *, source=None, field="index") -> str:
    """``index`` if it names a registered index with a maximum over K (a verdict's), else InputError."""
    return verdict_index(index, source=source, field=field).name


def verdict_index(index, *, source=None, field="index") -> IndexDefinition:
    """The registry's record of a verdict index (one with a maximum over K), else InputError."""
    return get_index(index, needs=("maximum",), purpose="a verdict", source=source, field=field)


def study_index(study, index=None) -> IndexDefinition:
    """The verdict index of a study: ``index``, else its ``requirement.index`` (file and field in errors)."""
    if index is not None:
        return verdict_index(index)
    name = getattr(study, "index", DEFAULT_INDEX)
    return verdict_index(name, source=getattr(study, "source", None), field="requirement.index")


def index_fields(index) -> tuple[str, str]:
    """The result fields holding a verdict index as sized and its maximum over K.

    An index with result fields of its own (``result_field``: ``xacai``, ``exact``)
    uses them (``exact``, ``max_exact``); any other the generic ``index_value``
    and ``max_index``.
    """
    field = get_index(index).result_field
    return (field, f"max_{field}") if field else ("index_value", "max_index")


@dataclass(frozen=True)
class Assessment:
    """Result of :func:`assess` for one (concrete) failure case.

    Attributes
    ----------
    vehicle : str
    failure : FailureCase
        The concrete case (the worst variant of a symbolic one).
    xacai : float
        As sized (K = 1), at u0'.
    binding : tuple of str
        Effectors of the subset that sets ``xacai``.
    max_xacai : float
        Largest XACAI within 1 ≤ K ≤ k_cap.
    K_authority : dict
        Sizing factors that reach ``max_xacai`` (``max_exact`` with ``index='exact'``: the caps).
    required : float
        alpha_min · rho_ref (0 when no ρ_ref: then XACAI must be > 0).
    rank, rank_full, rank_margin :
        PBH test on (A', B Bf' H).
    delta0 : dict
        Trimmed inputs δ0' (SI) used for A'.
    trim_residual : float
        ‖u(δ0') − u0'‖ of the trim.
    controllable : bool
        The verdict.
    variants : int
        Concrete cases behind a symbolic one.
    max_status : str
        Status of the LP behind ``max_xacai`` (``optimal``, ``rank deficient``, or its failure).
    index : str
        The index of the verdict, a registered name (``'xacai'``, ``'exact'``...).
    exact, exact_lower, exact_upper : float or None
        With ``index='exact'``: the exact index as sized and its certified bracket.
    max_exact : float or None
        With ``index='exact'``: the exact index at K = k_cap (its maximum over K).
    index_value, max_index : float or None
        With an index that has no result fields of its own (a registered index
        other than xacai and exact): its value as sized and its maximum over K.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 32 and 43 and the verdict of Tables 3 and 4.

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> res = fts.assess(veh, "tau2:loss")
    >>> type(res).__name__, res.controllable, res.rank_full
    ('Assessment', True, True)
    """

    vehicle: str
    failure: FailureCase
    xacai: float
    binding: tuple[str, ...]
    max_xacai: float
    K_authority: dict
    required: float
    rank: int
    rank_full: bool
    rank_margin: float
    delta0: dict
    trim_residual: float
    controllable: bool
    variants: int = 1
    max_status: str = "optimal"
    index: str = "xacai"
    exact: float | None = None
    exact_lower: float | None = None
    exact_upper: float | None = None
    max_exact: float | None = None
    index_value: float | None = None
    max_index: float | None = None

    @property
    def authority(self) -> float:
        """The verdict index as sized (XACAI, exact...)."""
        return getattr(self, index_fields(self.index)[0])

    @property
    def max_authority(self) -> float:
        """The verdict index's maximum over 1 ≤ K ≤ k_cap."""
        return getattr(self, index_fields(self.index)[1])

    @property
    def binding_face(self) -> tuple[str, ...]:
        """Alias of ``binding``: the subset whose face is nearest u0'."""
        return self.binding

    @property
    def authority_ok(self) -> bool:
        best = self.max_authority
        return best > 0 if self.required <= 0 else best >= self.required

    def _generic_fields(self) -> dict:
        """``index_value`` and ``max_index`` when the verdict index has no fields of its own."""
        if self.index_value is None:
            return {}
        return {"index_value": self.index_value, "max_index": self.max_index}

    def row(self) -> dict:
        """A JSON-ready row (the CLI's table and ``--json`` rows).

        Returns
        -------
        dict
        """
        return {
            "vehicle": self.vehicle,
            "failure": str(self.failure),
            "xacai": self.xacai,
            "max_xacai": self.max_xacai,
            "required": self.required,
            "binding": list(self.binding),
            "rank": self.rank,
            "rank_full": self.rank_full,
            "rank_margin": self.rank_margin,
            "controllable": self.controllable,
            "K_authority": self.K_authority,
            "delta0": self.delta0,
            "trim_residual": self.trim_residual,
            "variants": self.variants,
            "max_xacai_status": self.max_status,
            "index": self.index,
            "exact": self.exact,
            "exact_lower": self.exact_lower,
            "exact_upper": self.exact_upper,
            "max_exact": self.max_exact,
            **self._generic_fields(),
        }


#: Variants whose max index is within this (relative) of the least tie on it (:func:`_worst_variant`).
VARIANT_TIE = 1e-9


def _worst_variant(results: list[Assessment]) -> Assessment:
    """The worst of a symbolic case's variants: not controllable first, then the least max index.

    Max indices within :data:`VARIANT_TIE` of the least count as equal and the
    least as-sized index decides: mirror variants (a surface locked at +25° and
    −25° on a symmetric aircraft) reach the same max index up to rounding, which
    must not pick the variant. The first variant wins a full tie.
    """
    pool = [a for a in results if a.controllable == min(r.controllable for r in results)]
    least = min(a.max_authority for a in pool)
    tied = [a for a in pool if a.max_authority <= least + VARIANT_TIE * max(1.0, abs(least))]
    return min(tied or pool, key=lambda a: a.authority)


def _verdict_fields(rec: IndexDefinition, fs, frozen, *, k_cap, degenerate) -> tuple[dict, float]:
    """The verdict index's result fields (as sized, bracket, maximum, K) and the value judged.

    For an index other than the reported XACAI (:func:`_assess_concrete`): its value
    as sized, its certified bracket when it has one, its maximum over K and the
    sizing factors reaching it; the verdict compares the maximum's certified value.
    """
    model = (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
    now = rec.evaluate(*model, degenerate=degenerate)
    top = rec.maximum(*model, k_cap=k_cap, frozen=frozen, degenerate=degenerate)
    value, best = index_fields(rec)
    K = dict(zip(fs.names, top.K.tolist()))
    extra = {"index": rec.name, value: now.value, best: top.value, "K_authority": K}
    if rec.has("bounds") and rec.result_field:
        extra[f"{value}_lower"], extra[f"{value}_upper"] = now.lower_bound, now.upper_bound
    return extra, top.certified


def _assess_concrete(
    vehicle, case, *, k_cap, required, degenerate, rank_tol, index=DEFAULT_INDEX, authority=None
) -> Assessment:
    """One concrete case; ``authority`` its (XACAI, binding names) when batched (:func:`case_authorities`)."""
    fs = case.failed_system(vehicle)
    if fs.Bl.shape[1] < vehicle.n - 1:
        return _too_few_effectors(vehicle, case, fs, required=required, rank_tol=rank_tol, index=index)
    if authority is None:
        idx = xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate=degenerate)
        authority = (idx.value, tuple(fs.names[i] for i in idx.binding))
    best = max_xacai(
        fs.Bl,
        fs.Bnl,
        fs.lower,
        fs.upper,
        fs.u0,
        k_cap=k_cap,
        frozen=case.frozen(vehicle)[fs.live],
        degenerate=degenerate,
    )

    tr = trim_case(vehicle, case)
    A_prime = failure_state_matrix(vehicle, case, tr.delta)
    rank = pbh_rank(A_prime, vehicle.B @ fs.Bf_full, tol=rank_tol)
    names = fs.names

    # an LP that did not solve (status in the row) can prove nothing: -inf, not controllable
    reached = best.value if np.isfinite(best.value) else -np.inf
    rec = verdict_index(index)
    extra, verdict_value = {}, reached
    if rec is not REPORTED:  # the verdict's own index beside the XACAI (its certified maximum)
        frozen = case.frozen(vehicle)[fs.live]
        extra, verdict_value = _verdict_fields(rec, fs, frozen, k_cap=k_cap, degenerate=degenerate)
    ok = verdict_value > 0 if required <= 0 else verdict_value >= required
    return Assessment(
        **{"K_authority": dict(zip(names, best.K.tolist())), **extra},
        vehicle=vehicle.name,
        failure=case,
        xacai=authority[0],
        binding=authority[1],
        max_xacai=reached,
        max_status=best.status,
        required=required,
        rank=rank.rank,
        rank_full=rank.full,
        rank_margin=rank.margin,
        delta0=dict(zip(vehicle.names, tr.delta.tolist())),
        trim_residual=tr.residual,
        controllable=bool(rank.full and ok),
    )


#: Fewest cases :func:`case_authorities` gives the batched pass. It saves about 13 µs a case
#: against one ``xacai`` call (docs/performance.md) but its compiled code costs about
#: 0.1 s to load from numba's cache in each new process, and 15 s of CPU to compile once
#: per environment: it pays for itself from some 8000 cases of one vehicle in a process.
BATCH_MIN_CASES = 8000


def case_authorities(vehicle: Vehicle, cases, *, degenerate: str = "min") -> dict:
    """The XACAI of concrete failure cases of ``vehicle``: one batched pass over its healthy columns.

    From :data:`BATCH_MIN_CASES` cases on, the batched pass
    (:func:`~ftsizing.controllability.batched.xacai_of_cases`); below, one
    :func:`~ftsizing.controllability.authority.xacai` call per case. The numbers are
    the same either way, to the last bit.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle as sized.
    cases : iterable of FailureCase
        Concrete cases (checked against ``vehicle``); those leaving fewer than
        n − 1 effectors are left out (their index is 0 by definition).
    degenerate : {'min', 'skip'}
        Rank-deficient subsets (:func:`~ftsizing.controllability.authority.xacai`).

    Returns
    -------
    dict
        Case → (XACAI, names of the binding effectors), as
        :func:`~ftsizing.controllability.authority.xacai` gives them on
        ``case.failed_system(vehicle)``.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 13-16 (the failed system) and eq 38-43 (XACAI).

    Examples
    --------
    >>> import ftsizing as fts
    >>> from ftsizing.controllability.assessment import case_authorities
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> case = fts.FailureCase.parse("rho1:lock@+25deg, tau2:loss").check(veh)
    >>> value, binding = case_authorities(veh, [case])[case]
    >>> round(value, 3), binding
    (1.898, ('eta1', 'eta2', 'tau_p'))
    """
    keep = [c for c in dict.fromkeys(cases) if int(c.live(vehicle).sum()) >= vehicle.n - 1]
    names = vehicle.names
    if len(keep) < BATCH_MIN_CASES:
        out = {}
        for c in keep:
            fs = c.failed_system(vehicle)
            idx = xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate=degenerate)
            out[c] = (idx.value, tuple(fs.names[i] for i in idx.binding))
        return out
    from ftsizing.controllability.batched import xacai_of_cases  # numba on first use

    batch = xacai_of_cases(vehicle, keep, degenerate=degenerate)
    return {
        c: (float(batch.values[q]), tuple(names[j] for j in batch.binding[q])) for q, c in enumerate(keep)
    }


def too_few_effectors_reason(live: int, n: int) -> str:
    """Why a case with ``live < n − 1`` effectors has no authority (the verdict's reason)."""
    return (
        f"{live} effectors left, fewer than the n - 1 = {n - 1} that span a facet: "
        "the attainable set has no interior (index 0)"
    )


def _too_few_effectors(vehicle, case, fs, *, required, rank_tol, index) -> Assessment:
    """The answer for a case that leaves fewer than n − 1 effectors: uncontrollable, index 0.

    With m' < n − 1 live columns the attainable set Φ' = B' Ω' lies in a subspace of
    dimension m' < n, so u0' is never interior: every authority index (ACAI,
    XACAI, exact) is 0 at any K (eq 23-31), below any requirement. The rank test
    is still reported, on A' at the trim of the live effectors.
    """
    tr = trim_case(vehicle, case)  # the live effectors' least-squares trim
    rank = pbh_rank(failure_state_matrix(vehicle, case, tr.delta), vehicle.B @ fs.Bf_full, tol=rank_tol)
    rec = verdict_index(index)
    zero = {}
    if rec is not REPORTED:  # the verdict's own index fields, 0 like every index here
        value, best = index_fields(rec)
        zero = {value: 0.0, best: 0.0}
        if rec.has("bounds") and rec.result_field:
            zero[f"{value}_lower"] = zero[f"{value}_upper"] = 0.0
    return Assessment(
        **zero,
        vehicle=vehicle.name,
        failure=case,
        xacai=0.0,
        binding=(),
        max_xacai=0.0,
        K_authority={name: 1.0 for name in fs.names},
        required=required,
        rank=rank.rank,
        rank_full=rank.full,
        rank_margin=rank.margin,
        delta0=dict(zip(vehicle.names, tr.delta.tolist())),
        trim_residual=tr.residual,
        controllable=False,
        max_status=too_few_effectors_reason(fs.Bl.shape[1], vehicle.n),
        index=index,
    )


def assess(
    vehicle: Vehicle,
    case: FailureCase | str,
    *,
    k_cap: float = 1.0,
    alpha_min: float = 0.0,
    rho_ref: float | None = None,
    degenerate: str = "min",
    rank_tol: float = 1e-8,
    index: str = DEFAULT_INDEX,
    authorities: dict | None = None,
) -> Assessment:
    """Assess one failure case of ``vehicle``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle as sized (K = 1).
    case : FailureCase or str
        e.g. ``"rho1:lock@+25deg, tau2:loss"``; symbolic bounds give the worst variant.
    k_cap : float
        Largest sizing factor the verdict may use (1: as sized).
    alpha_min, rho_ref : float
        The verdict needs max XACAI ≥ alpha_min · rho_ref; without ρ_ref, > 0.
    index : str
        The index of the verdict: a registered index with a maximum over K
        (:data:`ftsizing.INDICES`; ``'xacai'`` or ``'exact'`` built in; an
        unknown name or one without a maximum raises InputError listing the
        usable ones). ``'exact'``: the exact index of the nonlinear
        set (module docstring); its maximum over K is the index at K = k_cap, and
        the verdict compares its certified lower bound with the requirement, so
        ``rho_ref`` must be the exact index of the reference too
        (:func:`reference_index`).
    degenerate : {'min', 'skip'}
        Rank-deficient subsets of the XACAI (:func:`~ftsizing.controllability.authority.xacai`).
    rank_tol : float
        Relative tolerance of the PBH rank test (:func:`~ftsizing.controllability.rank.pbh_rank`).
    authorities : dict, optional
        The XACAI of the case's concrete variants, from :func:`case_authorities`
        (a study computes them for all its cases in one pass); by default the
        variants' are computed here, in one pass.

    Returns
    -------
    Assessment
        The as-sized index, its maximum within the caps, the binding subset, the rank
        test and the verdict (of the worst variant for a symbolic lock).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 43 (XACAI), eq 32 (rank test) and the verdict of Tables 3
    and 4: rank full and the largest XACAI with 1 <= K <= K_cap at least alpha_min * rho_ref (eq 51).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> res = fts.assess(veh, "rho1:lock@+25deg, tau2:loss", k_cap=3, alpha_min=0.25, rho_ref=1.765)
    >>> res.controllable, round(res.xacai, 3), res.binding
    (True, 1.898, ('eta1', 'eta2', 'tau_p'))
    """
    vehicle = as_vehicle(vehicle)
    case = FailureCase.parse(case).check(vehicle)
    k_cap = as_float(k_cap, "k_cap", low=1.0)
    alpha_min = as_float(alpha_min, "alpha_min", low=0.0)
    required = 0.0 if rho_ref is None else alpha_min * as_float(rho_ref, "rho_ref", low=0.0)
    index = check_assess_index(index)
    return _assess_variants(
        vehicle,
        case.variants(vehicle),
        k_cap=k_cap,
        required=required,
        degenerate=degenerate,
        rank_tol=rank_tol,
        index=index,
        authorities=authorities,
    )


def _assess_variants(vehicle, variants, *, authorities=None, **options) -> Assessment:
    """The worst of a case's concrete variants; their XACAI from ``authorities``, else batched here."""
    if authorities is None:
        authorities = case_authorities(vehicle, variants, degenerate=options["degenerate"])
    results = [_assess_concrete(vehicle, c, authority=authorities.get(c), **options) for c in variants]
    worst = _worst_variant(results)
    if len(results) > 1:
        worst = Assessment(**{**worst.__dict__, "variants": len(results)})
    return worst


def reference_xacai(study) -> float:
    """ρ_ref of a study: the nominal XACAI of its reference vehicle, or the given value."""
    return reference_index(study, DEFAULT_INDEX)


def reference_index(study, index: str | None = None) -> float:
    """ρ_ref of a study under ``index`` (default: the scenario's ``requirement.index``).

    The nominal index of its reference vehicle, or the given ``reference.value``
    (taken as of the study's own index); a negative nominal index is refused
    (:func:`ftsizing.controllability.indices.reference_index`, the one function).
    """
    rec = study_index(study, index)
    return reference_of(
        study.reference_vehicle(),
        None,
        rec.name,
        degenerate=study.degenerate,
        value=(study.reference or {}).get("value"),
        refuse="negative",
        source=study.source,
    )


ASSESSMENT_COLUMNS = [
    ("vehicle", "vehicle", "{}"),
    ("failure", "failure case", "{}"),
    ("xacai", "XACAI", "{:+.3f}"),
    ("max_xacai", "max XACAI (K<=cap)", "{:+.3f}"),
    ("binding", "binding subset", "{}"),
    ("rank_margin", "rank margin", "{:.1e}"),
    ("controllable", "controllable", "{}"),
]


def assessment_columns(index) -> list:
    """The table's columns under a verdict index: the XACAI's, with the index's own beside them."""
    rec = get_index(index)
    if rec is REPORTED:
        return ASSESSMENT_COLUMNS
    value, best = index_fields(rec)
    own = [(value, rec.name, "{:+.4f}"), (best, f"max {rec.name} ({rec.maximum_at})", "{:+.4f}")]
    return [*ASSESSMENT_COLUMNS[:4], *own, *ASSESSMENT_COLUMNS[4:]]


#: The columns under the exact index's verdict.
ASSESSMENT_COLUMNS_EXACT = assessment_columns("exact")


def run_assessment(study: Scenario, *, progress: bool = False, index: str | None = None) -> ResultTable:
    """Assess every failure entry of a study; rows in scenario order.

    Parameters
    ----------
    study : Scenario
        A loaded scenario (:func:`~ftsizing.model.scenario.load_scenario`).
    progress : bool
        Show a tqdm progress bar over the entries.
    index : str, optional
        Overrides the scenario's ``requirement.index``: a registered index with a
        maximum over K (``'xacai'``, ``'exact'``...).

    Returns
    -------
    ResultTable
        One row per (entry, vehicle[, condition]), with ρ_ref and the requirement in its metadata.

    References
    ----------
    Pollet et al. 2023, the sizing paper, Tables 3 and 4 (``paper_loss_of_effectiveness``,
    ``paper_lock_in_place``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> table = fts.run_assessment(fts.load_scenario("paper_lock_in_place"))
    >>> len(table.rows), sorted(table.rows[0])[:3]
    (30, ['K_authority', 'binding', 'controllable'])
    """
    index = study_index(study, index).name
    if getattr(study, "conditions", ()):
        return _run_conditions(study, index, progress)
    rho_ref = reference_index(study, index) if study.reference else None
    entries = study.entries
    if progress:
        from tqdm import tqdm

        entries = tqdm(entries, desc="assess", unit="case", leave=False, disable=None)
    authorities = study_authorities(study)
    rows = [
        _entry_row(study, e, study.vehicles[e.vehicle], rho_ref, index, authorities=authorities)
        for e in entries
    ]
    names = list(study.vehicles)
    units = _effector_units(study)
    meta = {
        "scenario": study.name,
        "vehicles": names,
        "effector_units": units,
        "rho_ref": rho_ref,
        "k_cap": study.k_cap,
        "index": index,
        "alpha_min": study.alpha_min,
        "required": None if rho_ref is None else study.alpha_min * rho_ref,
    }
    return ResultTable(
        rows,
        meta,
        assessment_columns(index),
        csv_columns=ASSESSMENT_CSV,
        effectors=list(units),
        effector_units=units,
    )


def _effector_units(study) -> dict:
    """SI unit of every effector's input, over the study's vehicles."""
    units: dict = {}
    for v in study.vehicles.values():
        units.update(effector_si_units(v))
    return units


def study_authorities(study) -> dict:
    """The XACAI of every concrete case of a study's entries, one batched pass per vehicle.

    Parameters
    ----------
    study : Scenario
        A loaded scenario.

    Returns
    -------
    dict
        Vehicle key (as in ``study.vehicles``) → :func:`case_authorities` of its cases.
    """
    out = {}
    for key, vehicle in study.vehicles.items():
        cases = []
        for entry in study.entries:
            if entry.vehicle == key:
                cases += FailureCase.parse(entry.case).check(vehicle).variants(vehicle)
        out[key] = case_authorities(vehicle, cases, degenerate=study.degenerate)
    return out


def assess_in_study(study, vehicle: Vehicle, case, *, rho_ref, index: str, authorities=None) -> Assessment:
    """:func:`assess` of one case under a study's settings: K_cap, α_min, degenerate subsets, rank tolerance.

    The one place the study loops (:func:`run_assessment`, the sizing study) pass a
    scenario's settings to :func:`assess`; ``authorities`` as :func:`case_authorities` returns.
    """
    return assess(
        vehicle,
        case,
        k_cap=study.k_cap,
        alpha_min=study.alpha_min,
        rho_ref=rho_ref,
        degenerate=study.degenerate,
        rank_tol=study.rank_tol,
        index=index,
        authorities=authorities,
    )


def _entry_row(study, entry, vehicle, rho_ref, index, condition=None, authorities=None) -> dict:
    with requiring(study_required_set(study, vehicle, condition)):
        per_vehicle = None if authorities is None else authorities[entry.vehicle]
        a = assess_in_study(study, vehicle, entry.case, rho_ref=rho_ref, index=index, authorities=per_vehicle)
    row = a.row()
    row["vehicle"] = entry.vehicle
    row["group"] = str(entry.case)
    row["label"] = entry.label or None
    return row


def condition_reference(study, condition, index: str) -> float | None:
    """ρ_ref at ``condition``: the reference vehicle's nominal index there, or the given value.

    Raises InputError when the reference cannot hold the condition's u0 (ρ_ref ≤ 0:
    a fixed-wing reference in hover), since α ρ_ref would then ask for nothing.
    """
    if not study.reference:
        return None
    return reference_of(
        study.reference_at(condition),
        None,
        index,
        degenerate=study.degenerate,
        value=(study.reference or {}).get("value"),
        refuse="nonpositive",
        condition=condition.name,
        source=study.source,
    )


def driving_row(rows: list[dict]) -> dict | None:
    """The (condition, failure) row nearest failing: uncontrollable first, then least margin.

    The margin is the maximum index over K minus the requirement, relative to ρ_ref
    where there is one (conditions differ in ρ_ref by orders of magnitude).
    """

    def margin(r):
        best = r[index_fields(r.get("index", DEFAULT_INDEX))[1]]
        scale = r.get("rho_ref") or 1.0
        return (bool(r["controllable"]), (best - r["required"]) / scale)

    return min(rows, key=margin) if rows else None


def _run_conditions(study, index: str, progress: bool) -> ResultTable:
    """Every failure entry at every condition: rows condition by condition, scenario order."""
    runs = [(c, e) for c in study.conditions for e in study.entries]
    refs = {c.name: condition_reference(study, c, index) for c in study.conditions}
    if progress:
        from tqdm import tqdm

        runs = tqdm(runs, desc="assess", unit="case", leave=False, disable=None)
    rows = []
    for c, e in runs:
        row = _entry_row(study, e, study.vehicle_at(e.vehicle, c), refs[c.name], index, c.name)
        rows.append({"condition": c.name, "speed_m_s": c.speed, "rho_ref": refs[c.name], **row})
    names = list(study.vehicles)
    worst = driving_row(rows)
    units = _effector_units(study)
    meta = {
        "scenario": study.name,
        "vehicles": names,
        "effector_units": units,
        "conditions": [c.name for c in study.conditions],
        "speeds_m_s": [c.speed for c in study.conditions],
        "rho_ref": refs,
        "k_cap": study.k_cap,
        "index": index,
        "alpha_min": study.alpha_min,
        "required": {k: None if v is None else study.alpha_min * v for k, v in refs.items()},
        "driver": None if worst is None else {"condition": worst["condition"], "failure": worst["failure"]},
    }
    columns = assessment_columns(index)
    return ResultTable(
        rows,
        meta,
        [("condition", "condition", "{}"), *columns],
        csv_columns=ASSESSMENT_CSV,
        effectors=list(units),
        effector_units=units,
    )
