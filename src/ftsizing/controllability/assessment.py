"""Controllability assessment of failure cases and the verdict rule.

A failure case is **controllable** when

1. the failure-revised linear model is controllable: rank [A' − λI, B Bf' H] is
   full at every eigenvalue of A' (PBH, eq 17-18 for A'), and
2. the largest XACAI reachable by resizing the live effectors within
   ``1 ≤ K ≤ k_cap`` (failed effectors and the partner of a failed surface not
   resized) is at least ``alpha_min · rho_ref`` (eq 51 with the weakest α).

With ``k_cap = 1`` and no ρ_ref this is the classical condition of Table 1:
full rank and XACAI > 0. A case with locks at symbolic bounds (``lock@limits``)
is assessed at every bound and the worst variant is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.authority import max_xacai, pbh_rank, xacai
from ftsizing.controllability.trim import trim_case
from ftsizing.io.checks import as_float
from ftsizing.io.errors import InputError
from ftsizing.io.results import ResultTable
from ftsizing.model.failures import FailureCase, failure_state_matrix
from ftsizing.model.load import as_vehicle
from ftsizing.model.vehicle import Vehicle

__all__ = ["Assessment", "assess", "failure_state_matrix", "reference_xacai", "run_assessment"]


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
        Sizing factors that reach ``max_xacai``.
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

    @property
    def binding_face(self) -> tuple[str, ...]:
        """Alias of ``binding`` (DESIGN.md's name): the subset whose face is nearest u0'."""
        return self.binding

    @property
    def authority_ok(self) -> bool:
        return self.max_xacai > 0 if self.required <= 0 else self.max_xacai >= self.required

    def row(self) -> dict:
        """A JSON-ready row (the CLI's table and ``--json`` rows)."""
        return {
            "vehicle": self.vehicle, "failure": str(self.failure), "xacai": self.xacai,
            "max_xacai": self.max_xacai, "required": self.required, "binding": list(self.binding),
            "rank": self.rank, "rank_full": self.rank_full, "rank_margin": self.rank_margin,
            "controllable": self.controllable, "K_authority": self.K_authority,
            "delta0": self.delta0, "trim_residual": self.trim_residual, "variants": self.variants,
            "max_xacai_status": self.max_status,
        }


def _assess_concrete(vehicle, case, *, k_cap, required, degenerate, rank_tol) -> Assessment:
    fs = case.failed_system(vehicle)
    if fs.Bl.shape[1] < vehicle.n - 1:
        raise InputError(f"{case}: {fs.Bl.shape[1]} effectors left, fewer than the n - 1 = "
                         f"{vehicle.n - 1} an authority index needs", field="failure")
    idx = xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate=degenerate)
    best = max_xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, k_cap=k_cap,
                     frozen=case.frozen(vehicle)[fs.live], degenerate=degenerate)

    tr = trim_case(vehicle, case)
    A_prime = failure_state_matrix(vehicle, case, tr.delta)
    rank = pbh_rank(A_prime, vehicle.B @ fs.Bf_full, tol=rank_tol)
    names = fs.names

    # an LP that did not solve (status in the row) can prove nothing: -inf, not controllable
    reached = best.value if np.isfinite(best.value) else -np.inf
    ok = reached > 0 if required <= 0 else reached >= required
    return Assessment(
        vehicle=vehicle.name, failure=case, xacai=idx.value,
        binding=tuple(names[i] for i in idx.binding), max_xacai=reached, max_status=best.status,
        K_authority=dict(zip(names, best.K.tolist())), required=required, rank=rank.rank,
        rank_full=rank.full, rank_margin=rank.margin, delta0=dict(zip(vehicle.names, tr.delta.tolist())),
        trim_residual=tr.residual, controllable=bool(rank.full and ok))


def assess(vehicle: Vehicle, case: FailureCase | str, *, k_cap: float = 1.0, alpha_min: float = 0.0,
           rho_ref: float | None = None, degenerate: str = "min", rank_tol: float = 1e-8) -> Assessment:
    """Assess one failure case of ``vehicle``.

    Parameters
    ----------
    case : FailureCase or str
        e.g. ``"rho1:lock@+25deg, tau2:loss"``; symbolic bounds give the worst variant.
    k_cap : float
        Largest sizing factor the verdict may use (1: as sized).
    alpha_min, rho_ref : float
        The verdict needs max XACAI ≥ alpha_min · rho_ref; without ρ_ref, > 0.
    """
    vehicle = as_vehicle(vehicle)
    case = FailureCase.parse(case).check(vehicle)
    k_cap = as_float(k_cap, "k_cap", low=1.0)
    alpha_min = as_float(alpha_min, "alpha_min", low=0.0)
    required = 0.0 if rho_ref is None else alpha_min * as_float(rho_ref, "rho_ref", low=0.0)
    results = [_assess_concrete(vehicle, c, k_cap=k_cap, required=required, degenerate=degenerate,
                                rank_tol=rank_tol) for c in case.variants(vehicle)]
    worst = min(results, key=lambda a: (a.controllable, a.max_xacai, a.xacai))
    if len(results) > 1:
        worst = Assessment(**{**worst.__dict__, "variants": len(results)})
    return worst


def reference_xacai(study) -> float:
    """ρ_ref of a study: the nominal XACAI of its reference vehicle, or the given value."""
    veh = study.reference_vehicle()
    if veh is None:
        return float(study.reference["value"])
    return xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0, degenerate=study.degenerate).value


ASSESSMENT_COLUMNS = [
    ("vehicle", "vehicle", "{}"), ("failure", "failure case", "{}"), ("xacai", "XACAI", "{:+.3f}"),
    ("max_xacai", "max XACAI (K<=cap)", "{:+.3f}"), ("binding", "binding subset", "{}"),
    ("rank_margin", "rank margin", "{:.1e}"), ("controllable", "controllable", "{}"),
]


def run_assessment(study, *, progress: bool = False) -> ResultTable:
    """Assess every failure entry of a study; rows in scenario order."""
    rho_ref = reference_xacai(study) if study.reference else None
    entries = study.entries
    if progress:
        from tqdm import tqdm

        entries = tqdm(entries, desc="assess", unit="case", leave=False)
    rows = []
    for e in entries:
        a = assess(study.vehicles[e.vehicle], e.case, k_cap=study.k_cap, alpha_min=study.alpha_min,
                   rho_ref=rho_ref, degenerate=study.degenerate, rank_tol=study.rank_tol)
        row = a.row()
        row["vehicle"] = e.vehicle
        row["group"] = str(e.case)
        if e.label:
            row["label"] = e.label
        rows.append(row)
    names = list(study.vehicles)
    meta = {"scenario": study.name, "vehicle": names[0] if len(names) == 1 else names,
            "vehicles": names, "rho_ref": rho_ref, "k_cap": study.k_cap,
            "alpha_min": study.alpha_min, "required": None if rho_ref is None else study.alpha_min * rho_ref}
    return ResultTable(rows, meta, ASSESSMENT_COLUMNS)
