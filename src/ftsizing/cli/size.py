"""``ftsizing size``: fault-tolerant sizing of a scenario (sizing paper §VII.C).

Writes into a fresh run directory (``--out DIR``, which must not exist or be
empty unless ``--force``; by default ``ftsizing-runs/size-<scenario>-<time>``):

``kmax.csv``        K_max per (index, case, effector) with its driving scenario
``scenarios.csv``   every scenario's K, δ0' (SI), XACAI, objective, status
``sizing.json``     the whole study (``{"scenario", "rho_ref", "cases": [...]}``)
``figures/``        K_max bars (Fig. 4), ACAI vs XACAI (Fig. 5), K heat maps; PNG + SVG

With ``--k-dyn``, also the time-aware sizing factor beside K_max
(:mod:`ftsizing.dynamics.transient_sizing`, docs/dynamics_studies.md): every sized
failure flown in closed loop, K_dyn the static sizing stretched along its own direction
(1 + c (K_max − 1)) until every transient stays within its bounds:

``kdyn.csv``        K_max and K_dyn per (case, effector), c*, met, monotone
``kdyn.json``       the same per case with the failures still failing and the loop's settings

With ``conditions:`` (or ``condition_table:``) in the scenario, ``kmax.csv`` gives
K_max over conditions × failures with the driving condition and failure,
``scenarios.csv`` has a ``condition`` column, ``kmax_by_condition.csv`` gives K_max
at each condition (against speed), ``conditions/<name>/`` holds each condition's
own ``sizing.json``, ``kmax.csv`` and ``scenarios.csv``, and ``figures/`` the K_max
bars over all conditions and K_max against condition per case.

``--json`` / ``--csv`` also write the JSON document / the scenario table to the
given files, refusing to replace an existing file without ``--force``.

An uncontrollable failure case or a requirement that cannot be met is loud: the
summary counts and names the cases the screening found uncontrollable (not sized)
and the scenarios left out of K_max, ``sizing.json`` holds ``screened`` (each
case's verdict) and ``unmet: {count, cases}``, ``kmax.csv`` a ``not_met`` column,
and the command exits with status 3 once every file is written (``--allow-unmet``:
status 0; :mod:`ftsizing.cli.status`).
"""

from __future__ import annotations

import time

from ftsizing.cli.finish import finish_line, finish_run_directory, warn_implausible
from ftsizing.cli.preflight import preflight, preflight_outputs
from ftsizing.cli.status import EXIT_UNMET, add_allow_unmet, sizing_outcome
from ftsizing.io.errors import InputError
from ftsizing.io.rundir import add_out_arguments, fresh_run_directory

__all__ = ["EXIT_UNMET", "add_allow_unmet", "add_parser", "cli_cases", "unmet_lines"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "size",
        help="fault-tolerant sizing factors K and K_max of a scenario",
        description="Size the effectors of SCENARIO for every failure the assessment finds "
        "controllable and every requirement case of its sizing: section (eq 52), "
        "aggregate K_max with its driving scenarios (eq 53), write tables and figures.",
    )
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    p.add_argument(
        "--case",
        type=int,
        metavar="N",
        action="append",
        help="requirement case to run, 1-based as in Table 5 (repeatable; default all)",
    )
    p.add_argument(
        "--index",
        metavar="INDEX",
        help="override the section's index: a registered index (xacai, acai, exact: the "
        "exact index of the nonlinear set; screening then uses it too)",
    )
    add_out_arguments(p, files=True)
    p.add_argument("--json", metavar="FILE", help="also write the study as JSON to FILE")
    p.add_argument("--csv", metavar="FILE", help="also write the per-scenario table as CSV to FILE")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument(
        "--k-dyn",
        action="store_true",
        help="also K_dyn beside K_max: every sized failure flown in closed loop "
        "(kdyn.csv, kdyn.json; one flight condition only)",
    )
    add_allow_unmet(p)
    p.set_defaults(func=_size)


def cli_cases(cases: list[int] | None, study) -> list[int] | None:
    """The ``--case`` numbers, checked against the scenario's sizing section (each once)."""
    if cases is None:
        return None
    n = len(study.sizing.cases)
    for c in cases:
        if not 1 <= c <= n:
            raise InputError(
                f"unknown case {c}; the sizing section of {study.source} has cases 1..{n}", field="--case"
            )
        if cases.count(c) > 1:
            raise InputError(f"case {c} given twice; give each case once", field="--case")
    return cases


def cli_index(index: str | None) -> str | None:
    """The ``--index`` option, checked against the registry before any work."""
    from ftsizing.controllability.indices import get_index

    return None if index is None else get_index(index, field="--index").name


def unmet_lines(unmet: dict) -> list[str]:
    """The summary lines of ``SizingStudy.unmet``: nothing when every requirement is met."""
    if not unmet["count"]:
        return []
    lines = [
        f"REQUIREMENT NOT MET for {unmet['count']} scenario(s) in {len(unmet['cases'])} "
        "case(s); they are left out of K_max:"
    ]
    for c in unmet["cases"]:
        names = "; ".join(c["failures"][:5]) + ("; ..." if c["count"] > 5 else "")
        lines.append(
            f"  {c['index'].upper()} case {c['case']} (alpha {c['alpha']:g}): {c['count']} not met: {names}"
        )
    return lines


def _size(args) -> int:
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.sizing.conditions import size

    preflight_outputs(args.out, args.force, args.json, args.csv)  # fail before the run, not after it
    study = load_scenario(args.scenario)
    cases, index = cli_cases(args.case, study), cli_index(args.index)
    preflight(study, "size", index=index)
    if getattr(args, "k_dyn", False) and study.conditions:
        raise InputError(
            "K_dyn flies one vehicle; this scenario sizes over flight conditions",
            source=study.source,
            field="--k-dyn",
        )
    warnings = warn_implausible(study)
    started, t0 = time.time(), time.perf_counter()
    result = size(study, cases=cases, progress=True, index=index)
    result.warnings = warnings
    times = {"sizing": time.perf_counter() - t0}
    folder = fresh_run_directory(args.out, f"size-{study.name}", force=args.force)
    force = args.force
    _write_tables(result, folder, force)
    required = _write_required_set(study, result, folder, force, figures=not args.no_figures)
    if getattr(args, "k_dyn", False):
        t1 = time.perf_counter()
        kdyn_summary = _write_kdyn(result, folder, force)
        times["k_dyn"] = time.perf_counter() - t1
    if args.json:
        result.to_json(args.json, force=force)
    if args.csv:
        result.to_csv(args.csv, force=force)
    if not args.no_figures:
        t1 = time.perf_counter()
        _figures(result, folder / "figures")
        times["figures"] = time.perf_counter() - t1
    report = finish_run_directory(folder, "size", study, times, started, getattr(args, "argv", None))
    print(_headline(study, result))
    print(result.format())
    if required is not None:
        from ftsizing.sizing.required_set_report import format_required_set

        print(format_required_set(required))
    for line in unmet_lines(result.unmet):
        print(line)
    if getattr(args, "k_dyn", False):
        print(kdyn_summary)
    outcome = sizing_outcome(result.to_dict())
    for line in outcome.lines(args.allow_unmet, name_unmet=False):
        print(line)
    print(finish_line(folder, report))
    return outcome.status(args.allow_unmet)


def _write_kdyn(result, folder, force: bool) -> str:
    """kdyn.csv and kdyn.json of ``result``; the summary lines (one per case)."""
    from ftsizing.dynamics.studies import ClosedLoopSettings
    from ftsizing.dynamics.transient_sizing import kdyn_document, kdyn_rows, transient_sizing
    from ftsizing.io.output_schemas import KDYN_CSV
    from ftsizing.io.results import csv_text, json_text, text_out

    settings, c_cap = ClosedLoopSettings(), 3.0
    sizings = transient_sizing(result, settings, c_cap=c_cap)
    text_out(csv_text(KDYN_CSV, kdyn_rows(result, sizings)), folder / "kdyn.csv", force=force)
    text_out(json_text(kdyn_document(result, sizings, settings, c_cap)), folder / "kdyn.json", force=force)
    lines = ["K_dyn = 1 + c* (K_max - 1), transients within 30 deg and recovered within 2 s:"]
    for case, ts in zip(result.cases, sizings):
        scale = f"c* = {ts.scale:.3f}" if ts.met else f"not met up to c = {ts.scale:g}"
        worst = max(ts.K_dyn.values())
        lines.append(f"  case {case.number} (alpha {case.alpha:g}): {scale}, largest K_dyn {worst:.3f}")
    return "\n".join(lines)


def _write_tables(result, folder, force: bool) -> None:
    result.kmax_table().to_csv(folder / "kmax.csv", force=force)
    result.to_csv(folder / "scenarios.csv", force=force)
    result.to_json(folder / "sizing.json", force=force)
    per = getattr(result, "per_condition", None)
    if per is None:
        return
    result.kmax_by_condition_csv(folder / "kmax_by_condition.csv", force=force)
    for name, st in per.items():
        _write_tables(st, folder / "conditions" / name, force)


def _write_required_set(study, result, folder, force: bool, *, figures: bool) -> dict | None:
    """``required_set.json`` / ``.csv`` and their figure, for a sizing under the required_set index."""
    from ftsizing.io.results import json_text, text_out
    from ftsizing.sizing.required_set_report import required_set_csv, required_set_report

    doc = required_set_report(study, result)
    if doc is None:
        return None
    text_out(json_text(doc), folder / "required_set.json", force=force)
    text_out(required_set_csv(doc), folder / "required_set.csv", force=force)
    if figures:
        from ftsizing.plots.required_set import save_required_set

        save_required_set(doc, folder / "figures")
    return doc


def _figures(result, folder) -> None:
    if getattr(result, "per_condition", None) is not None:
        from ftsizing.plots.conditions import save_conditions

        save_conditions(result, folder)
    else:
        from ftsizing.plots.sizing import save_all

        save_all(result, folder)


def _headline(study, result) -> str:
    """The first line: cases enumerated, how many the screening found controllable (sized)."""
    per = getattr(result, "per_condition", None)
    studies = [result] if per is None else list(per.values())
    enumerated = sum(len(st.screened) for st in studies)
    sized = sum(len(st.controllable) for st in studies)
    counts = (
        f"{enumerated} failure scenarios enumerated, {sized} controllable (sized), "
        f"{enumerated - sized} uncontrollable (not sized)"
    )
    if per is None:
        return f"scenario {study.name}: {counts}; rho_ref = {result.rho_ref:.4f} ({result.index.upper()})"
    return (
        f"scenario {study.name}: {len(per)} conditions x failures: {counts}; rho_ref at each "
        f"condition ({result.index.upper()}, from the nominal vehicle there)"
    )
