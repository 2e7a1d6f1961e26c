"""``ftsizing assess``, ``ftsizing models`` and ``ftsizing scenarios``."""

from __future__ import annotations

from ftsizing.io.resources import bundled_names, find_resource, read_yaml

__all__ = ["add_parser"]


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
        help="verdict index, overriding requirement.index: xacai (the paper's) or exact "
        "(the exact index of the nonlinear set)",
    )
    p.set_defaults(func=_assess)

    m = sub.add_parser("models", help="list the bundled vehicle models")
    m.set_defaults(func=lambda args: _list("models"))
    s = sub.add_parser("scenarios", help="list the bundled scenarios")
    s.set_defaults(func=lambda args: _list("scenarios"))


def _assess(args) -> int:
    from ftsizing.controllability.assessment import run_assessment
    from ftsizing.io.rundir import check_new_files
    from ftsizing.model.scenario import load_scenario

    check_new_files(args.json, args.csv, force=args.force)
    if args.index is not None and args.index not in ("xacai", "exact"):
        from ftsizing.io.errors import InputError

        raise InputError(f"expected xacai or exact, got {args.index!r}", field="--index")
    study = load_scenario(args.scenario)
    from ftsizing.cli.preflight import preflight

    preflight(study, "assess", index=args.index)
    from ftsizing.cli.finish import warn_implausible

    warnings = warn_implausible(study)
    table = run_assessment(study, progress=True, index=args.index)
    table.meta["warnings"] = warnings
    if study.conditions:
        _summary_conditions(study, table)
    else:
        rho = table.meta["rho_ref"]
        name = "exact index" if table.meta["index"] == "exact" else "XACAI"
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


def _summary_conditions(study, table) -> None:
    """The table, then per condition ρ_ref and the uncontrollable cases, then the driving pair."""
    meta = table.meta
    print(
        f"scenario {study.name}: {len(study.entries)} failure cases x {len(study.conditions)} "
        f"conditions ({', '.join(meta['conditions'])}); alpha_min {study.alpha_min:g}, "
        f"K <= {study.k_cap:g}"
    )
    print(table.format())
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


def _list(kind: str) -> int:
    """One line per bundled model or scenario; a scenario also says which commands it supports."""
    from ftsizing.model.scenario import load_scenario

    for name in bundled_names(kind):
        data = read_yaml(find_resource(name, kind))
        desc = data.get("description", "") if isinstance(data, dict) else ""
        print(f"{name:32s} {' '.join(str(desc).split())}")
        if kind == "scenarios":
            print(f"{'':32s} commands: {', '.join(load_scenario(name).commands)}")
    return 0
