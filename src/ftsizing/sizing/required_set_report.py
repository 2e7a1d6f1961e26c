"""Per sized case: λ of the required set and each axis's margin in physical units.

For a sizing under the ``required_set`` index, every sized failure case is read
back on its resized vehicle: λ (and its bracket), the binding axes, and per axis
and side the attainable increment about u0 against the set's extent, in N or N·m
(:func:`ftsizing.controllability.indices.required_set.axis_margins`). The document
is ``required_set.json`` of ``ftsizing size`` (schema
:data:`ftsizing.io.output_schemas.REQUIRED_SET_JSON`), its rows ``required_set.csv``,
its console lines :func:`format_required_set`, its figure
:func:`ftsizing.plots.required_set.save_required_set` and its report section.
"""

from __future__ import annotations

from ftsizing.controllability.indices import get_index
from ftsizing.controllability.indices.required_set import (
    axis_margins,
    required_set_index,
    study_required_set,
)
from ftsizing.io.output_schemas import REQUIRED_SET_CSV
from ftsizing.io.results import csv_text

__all__ = ["format_required_set", "required_set_csv", "required_set_report"]


def _studies(result) -> list[tuple[str | None, object]]:
    """(condition name or None, SizingStudy) of a sizing at one or several conditions."""
    per = getattr(result, "per_condition", None)
    return [(None, result)] if per is None else list(per.items())


def _case_row(condition, case, r, vehicle, required) -> dict:
    fs = r.failure.failed_system(vehicle)
    K = r.K[fs.live]
    args = (fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
    lam = required_set_index(*args, required)
    return {
        "condition": condition,
        "case": case.number,
        "alpha": case.alpha,
        "failure": str(r.failure),
        "status": r.status,
        "lambda": lam.value,
        "lambda_upper": lam.upper_bound,
        "met": bool(lam.value >= case.alpha * (1 - 1e-6)),
        "binding_axes": list(lam.binding_axes),
        "margins": [m.as_dict() for m in axis_margins(*args, required)],
    }


def required_set_report(study, result) -> dict | None:
    """The per-case λ and margins of a sizing under an index of a required set; None otherwise.

    Parameters
    ----------
    study : Scenario
        The scenario (its ``required_set:`` section and vehicles).
    result : SizingStudy or ConditionSizingStudy
        What :func:`ftsizing.size` returned.

    Returns
    -------
    dict or None
        ``{"scenario", "sets": {condition: set}, "cases": [row, ...]}``.
    """
    if getattr(get_index(result.index), "support", None) is None:  # not an index of a required set
        return None
    sets, rows = {}, []
    for condition, st in _studies(result):
        name = st.vehicle
        veh = (
            study.sizing_vehicle()
            if condition is None
            else study.vehicle_at(name, _condition(study, condition))
        )
        required = study_required_set(study, veh, condition)
        sets[condition or "-"] = required.as_dict()
        for case in st.cases:
            for r in case.results:
                if r.ok:
                    rows.append(_case_row(condition, case, r, veh, required))
    return {"scenario": study.name, "sets": sets, "cases": rows}


def _condition(study, name):
    return next(c for c in study.conditions if c.name == name)


def format_required_set(doc: dict) -> str:
    """Console lines: per case λ, its binding axes and the tightest axis in physical units."""
    lines = ["required set: lambda per sized case (>= alpha: met), binding axes, tightest axis margin"]
    for row in doc["cases"]:
        tight = min(row["margins"], key=lambda m: m["available"] / m["required"])
        where = f"{row['condition']}: " if row["condition"] else ""
        lines.append(
            f"  {where}case {row['case']} {row['failure']}: lambda {row['lambda']:.4f} "
            f"({'met' if row['met'] else 'NOT MET'}), binding {' '.join(row['binding_axes']) or '-'}; "
            f"{tight['axis']}{tight['side']} {tight['available']:.4g} of {tight['required']:.4g} "
            f"{tight['unit']} required"
        )
    return "\n".join(lines)


def required_set_csv(doc: dict) -> str:
    """One row per (case, axis, side): required and attainable increments, their margin."""
    rows = []
    for row in doc["cases"]:
        for m in row["margins"]:
            rows.append(
                {
                    **{k: row[k] for k in ("condition", "case", "alpha", "failure", "lambda", "met")},
                    "binding": " ".join(row["binding_axes"]),
                    **m,
                }
            )
    return csv_text(REQUIRED_SET_CSV, rows)
