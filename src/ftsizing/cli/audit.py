"""``ftsizing audit``: the authority-index audit of a scenario's ``audit:`` section.

The audit compares two indices on cases other scenarios define; it sets no
requirement of its own, so a finished audit exits 0 whatever its verdicts
(:mod:`ftsizing.cli.status`); ``assess`` and ``size`` on those scenarios give theirs.
"""

from __future__ import annotations

from ftsizing.cli.preflight import preflight, preflight_outputs
from ftsizing.io.rundir import add_out_arguments, complete_run, fresh_run_directory

__all__ = ["add_parser"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "audit",
        help="XACAI against the exact index: verdicts, rho_ref, K_max",
        description="Assess every failure case of the scenarios of SCENARIO's audit: section under "
        "each index (XACAI, exact), size its sizing: scenario under each, and write "
        "assessment.csv/json, kmax.csv, audit.json and audit.md into a run directory.",
    )
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    add_out_arguments(p)
    p.set_defaults(func=_audit)


def _audit(args) -> int:
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.sizing.audit import audit_index

    preflight_outputs(args.out, args.force)
    study = load_scenario(args.scenario)
    preflight(study, "audit")
    result = audit_index(study, progress=True)
    folder = fresh_run_directory(args.out, f"audit-{study.name}", force=args.force)
    result.write(folder, force=args.force, command=f"ftsizing audit {args.scenario}")
    complete_run(folder)
    print(result.table().format())
    print(f"verdicts that change: {len(result.changed)} of {len(result.rows)}")
    if result.kmax:
        print(result.kmax_table().format())
    print(f"results in {folder}")
    return 0
