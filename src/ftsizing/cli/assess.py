"""``ftsizing assess``, ``ftsizing models`` and ``ftsizing scenarios``."""

from __future__ import annotations

from ftsizing.io.resources import bundled_names, find_resource, read_yaml

__all__ = ["add_parser", "add_required_set_margins", "format_required_set_margins"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "assess",
        help="controllability of every failure case of a scenario",
        description="Assess every failure case of SCENARIO: as-sized XACAI, the "
        "largest XACAI within the sizing-factor cap, binding subset, "
        "PBH rank margin and the verdict. Exit status 3 when a case is uncontrollable.",
    )
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    p.add_argument("--json", metavar="FILE", help="write the rows as JSON")
    p.add_argument("--csv", metavar="FILE", help="write the rows as CSV")
    p.add_argument("--force", action="store_true", help="overwrite existing output files")
    from ftsizing.cli.status import add_allow_unmet

    add_allow_unmet(p)
    p.add_argument(
        "--index",
        metavar="INDEX",
        help="verdict index, overriding requirement.index: a registered index with a maximum "
        "over K (xacai, the paper's; exact, the exact index of the nonlinear set)",
    )
    p.set_defaults(func=_assess)

    m = sub.add_parser("models", help="list the bundled vehicle models")
    m.set_defaults(func=lambda args: _list("models"))
    s = sub.add_parser("scenarios", help="list the bundled scenarios")
    s.set_defaults(func=lambda args: _list("scenarios"))


def _assess(args) -> int:
    from ftsizing.controllability.assessment import run_assessment, verdict_index
    from ftsizing.controllability.indices import get_index
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.io.rundir import check_new_files

    check_new_files(args.json, args.csv, force=args.force)
    if args.index is not None:
        verdict_index(args.index, field="--index")
    study = load_scenario(args.scenario)
    from ftsizing.cli.preflight import preflight

    preflight(study, "assess", index=args.index)
    from ftsizing.cli.finish import warn_implausible

    warnings = warn_implausible(study)
    table = run_assessment(study, progress=True, index=args.index)
    table.meta["warnings"] = warnings
    add_required_set_margins(study, table)
    if study.conditions:
        _summary_conditions(study, table)
    else:
        rho = table.meta["rho_ref"]
        name = get_index(table.meta["index"]).label
        print(
            f"scenario {study.name}: {len(table)} failure cases"
            + (
                f", rho_ref = {rho:.4f}, required max {name} >= {table.meta['required']:.4f} "
                f"(alpha_min {study.alpha_min:g}, K <= {study.k_cap:g})"
                if rho is not None
                else ""
            )
        )
        print(table.format())
        if rho is not None and any(r["max_xacai"] is not None and r["max_xacai"] > rho for r in table):
            from ftsizing.controllability.reasons import MAX_XACAI_NOTE

            print(MAX_XACAI_NOTE.replace("ρ_ref", "rho_ref"))
        _print_reasons(study, table)
        if rho is not None and rho <= 0:
            print(_zero_reference(study))
    if "required_sets" in table.meta:
        print(format_required_set_margins(table))
    written = []
    if args.json:
        table.to_json(args.json, force=args.force)
        written.append(args.json)
    if args.csv:
        table.to_csv(args.csv, force=args.force)
        written.append(args.csv)
    from ftsizing.cli.status import assessment_outcome

    outcome = assessment_outcome(table)
    for line in outcome.lines(args.allow_unmet):
        print(line)
    if written:
        print(f"done: wrote {' and '.join(written)}")
    return outcome.status(args.allow_unmet)


def add_required_set_margins(study, table) -> None:
    """Each row's per-axis margins in physical units, as assessed (K = 1), under a set index.

    For a verdict index that measures a required set (``required_set``), every row gets
    ``margins``: per axis and side, the largest increment about u0' along that axis
    alone that the failed vehicle attains, against the set's extent, in N or N·m
    (:func:`ftsizing.controllability.indices.required_set.axis_margins`); the table's
    meta gets ``required_sets``, the set per condition (``'-'``: the vehicle's own).
    Nothing changes under a ball index.

    Parameters
    ----------
    study : Scenario
        The assessed scenario (its ``required_set:`` section and vehicles).
    table : ResultTable
        What :func:`ftsizing.run_assessment` returned; changed in place.
    """
    from ftsizing.controllability.indices.required_set import axis_margins, is_set_index, study_required_set
    from ftsizing.model.failures import FailureCase

    if not is_set_index(table.meta["index"]):
        return
    sets = {}
    for row in table:
        vehicle = _vehicle_of(study, row)
        condition = row.get("condition")
        required = study_required_set(study, vehicle, condition)
        if required is None:
            continue
        sets[condition or "-"] = required.as_dict()
        fs = FailureCase.parse(row["failure"]).check(vehicle).failed_system(vehicle)
        margins = axis_margins(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, required)
        row["margins"] = [m.as_dict() for m in margins]
    table.meta["required_sets"] = sets


def format_required_set_margins(table) -> str:
    """Console lines: per row, the tightest axis of the required set as assessed, physical units.

    Parameters
    ----------
    table : ResultTable
        An assessment with ``margins`` (:func:`add_required_set_margins`).

    Returns
    -------
    str
        One header line, then one line per row with margins.
    """
    lines = ["required set, as assessed (K = 1): the tightest axis and side per failure"]
    for row in table:
        if "margins" not in row:
            continue
        tight = min(row["margins"], key=lambda m: m["available"] / m["required"])
        where = f"{row['condition']}, " if row.get("condition") else ""
        lines.append(
            f"  {where}{row['failure']}: lambda {row['index_value']:.4f}; "
            f"{tight['axis']}{tight['side']} {tight['available']:.4g} of {tight['required']:.4g} "
            f"{tight['unit']} required (margin {tight['margin']:+.4g} {tight['unit']})"
        )
    return "\n".join(lines)


def _summary_conditions(study, table) -> None:
    """The table, then per condition ρ_ref and the uncontrollable cases, then the driving pair."""
    meta = table.meta
    print(
        f"scenario {study.name}: {len(study.entries)} failure cases x {len(study.conditions)} "
        f"conditions ({', '.join(meta['conditions'])}); alpha_min {study.alpha_min:g}, "
        f"K <= {study.k_cap:g}"
    )
    print(table.format())
    _print_reasons(study, table)
    for c in meta["conditions"]:
        rows = [r for r in table if r["condition"] == c]
        bad = [r["failure"] for r in rows if not r["controllable"]]
        rho = meta["rho_ref"][c]
        print(
            f"  {c}: "
            + (f"rho_ref = {rho:.4f}, " if rho is not None else "")
            + f"{len(rows) - len(bad)}/{len(rows)} controllable"
            + (f"; not: {'; '.join(bad)}" if bad else "")
        )
    drv = meta["driver"]
    if drv:
        print(f"driving (condition, failure): ({drv['condition']}, {drv['failure']})")


def _print_reasons(study, table) -> None:
    """One line per "no" of the table: the case and why it is not controllable."""
    rows = [r for r in table if not r["controllable"]]
    if not rows:
        return
    print("why not controllable:")
    for r in rows:
        where = f"{r['condition']}, " if r.get("condition") else ""
        print(f"  {where}{r['failure']}: {why_not(study, r)}")


#: Why an index is 0 when the efforts span every axis (the set is not flat).
_ON_BOUNDARY = "the effort to hold, u0', is on the boundary of what the effectors attain even resized"


def why_not(study, row) -> str:
    """Why an assessed case is not controllable (``uncontrollable_reason``), with its missing axis."""
    from ftsizing.controllability.assessment import index_fields
    from ftsizing.controllability.indices import DEFAULT_INDEX
    from ftsizing.controllability.reasons import uncontrollable_reason

    best = row.get(index_fields(row.get("index") or DEFAULT_INDEX)[1])
    flat = row.get("max_xacai_status") == "rank deficient" or (best is not None and best <= 0)
    gap = (_missing(study, row) or _ON_BOUNDARY) if flat else None
    states = _vehicle_of(study, row).A.shape[0]
    return uncontrollable_reason(row, missing=gap, states=states, rank_tol=study.rank_tol)


def _vehicle_of(study, row):
    """The row's vehicle at its condition (a scheduled vehicle has a model at a condition only)."""
    if row.get("condition"):
        return study.vehicle_at(row["vehicle"], _condition(study, row["condition"]))
    return study.vehicles[row["vehicle"]]


def _missing(study, row) -> str | None:
    """The axis the case's remaining effectors cannot act on (see ``missing_authority``)."""
    from ftsizing.controllability.reasons import missing_authority
    from ftsizing.model.failures import FailureCase

    vehicle = _vehicle_of(study, row)
    fs = FailureCase.parse(row["failure"]).failed_system(vehicle)
    return missing_authority(fs.Bl, fs.Bnl, vehicle.authority_axes)


def _condition(study, name: str):
    return next(c for c in study.conditions if c.name == name)


def _zero_reference(study) -> str:
    """Why ρ_ref is 0: the reference vehicle's missing axis, so that every verdict reads right."""
    from ftsizing.controllability.reasons import missing_authority

    ref = study.reference_vehicle()
    gap = missing_authority(ref.Bl, ref.Bnl, ref.authority_axes) if ref is not None else None
    why = gap or "its nominal effort u0 lies on the boundary of what the effectors attain"
    return (
        f"rho_ref = 0: the reference vehicle {ref.name if ref else ''} has no authority ({why}); "
        "an index is 0 without authority on every axis of authority_axes "
        f"({' '.join(ref.authority_axes) if ref else ''}): give an effector on that axis, or "
        "leave the axis out of authority_axes"
    )


def _list(kind: str) -> int:
    """One line per bundled model or scenario; a scenario also says which commands it supports."""
    from ftsizing.controllability.indices.scenario import load_scenario

    for name in bundled_names(kind):
        data = read_yaml(find_resource(name, kind))
        desc = data.get("description", "") if isinstance(data, dict) else ""
        print(f"{name:32s} {' '.join(str(desc).split())}")
        if kind == "scenarios":
            print(f"{'':32s} commands: {', '.join(load_scenario(name).commands)}")
    return 0
