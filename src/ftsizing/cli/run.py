"""``ftsizing run [SCENARIO]``: the whole study of the sizing paper in one command.

1. **assessment** of the scenarios the ``outputs: {assessment: [...]}`` section
   lists (default: the scenario itself) — Tables 3 and 4 for ``paper_case_study``;
2. **sizing** of every requirement case of the ``sizing:`` section — Table 5,
   K_max per case (:func:`ftsizing.size`);
3. the **MDAO loop** of Fig. 2 (:class:`~ftsizing.mdao.FaultTolerantSizing`)
   to convergence, for the case the ``mdao:`` section names.

The loop's outcome is ``mdao.fault_tolerance`` in ``summary.json``: ``met`` (every
(condition, failure) pair sized), ``partial`` (some cannot be, they are listed and do
not drive K_max) or ``unmet`` (none can: the design is not fault tolerant; the
command then exits with status 3 after writing everything, 0 with ``--allow-unmet``).

Prints a short summary and writes a fresh run directory (``--out DIR``, new or
empty unless ``--force``; default ``ftsizing-runs/run-<scenario>-<time>``):

``summary.json``                headline numbers of the three steps, timings
``assessment-<scenario>.json/.csv``  one per assessed scenario
``sizing.json``, ``sizing-kmax.csv``, ``sizing-scenarios.csv``
``mdao.json``, ``mdao-cases.csv``, ``mdao-history.csv``
``n2.html``                     the N2 diagram of the loop (``om.n2``)
``figures/``                    K_max (Fig. 4 kind), convergence, single pass vs converged (PNG, SVG)

An uncontrollable case or a requirement not met is loud: the summary counts and
names the uncontrollable cases of the assessments (``summary.json``'s verdicts) and
of the sizing's screening (``sizing.json``'s ``screened``), the sizing scenarios left
out of K_max (``sizing.unmet: {count, cases}``) and the loop's cases it could not
size (``mdao.cases_sized``, ``mdao.cases_not_met``) or its failure to converge; the
command then exits with status 3 once every file is written (``--allow-unmet``: 0;
:mod:`ftsizing.cli.status`).
"""

from __future__ import annotations

import time
from pathlib import Path

from ftsizing.cli.status import (
    Outcome,
    add_allow_unmet,
    loop_outcome,
    sizing_outcome,
    unmet_outcome,
    verdicts_outcome,
)
from ftsizing.io.rundir import add_out_arguments, fresh_run_directory, safe_name

__all__ = ["add_parser", "run_study"]

DEFAULT_SCENARIO = "paper_case_study"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "run",
        help="assessment, sizing and the MDAO loop of a scenario (the main job)",
        description="Assess the failure cases, size the effectors for every requirement case and "
        "run the fault-tolerant sizing loop (sizing paper Fig. 2) to convergence; print "
        "a summary and write tables, figures and the N2 diagram to a run directory.",
    )
    p.add_argument(
        "scenario",
        nargs="?",
        default=DEFAULT_SCENARIO,
        help=f"bundled scenario name or path (default {DEFAULT_SCENARIO})",
    )
    add_out_arguments(p)
    p.add_argument("--no-figures", action="store_true", help="skip the figures and the N2 diagram")
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar (none either when stderr is not a terminal)"
    )
    add_allow_unmet(p)
    p.set_defaults(func=_run)


def _assessment_scenarios(study) -> list[str]:
    """The scenarios whose assessment ``run`` adds (``outputs.assessment``), else this one."""
    return study.outputs.assessment or [study.source]


def verdict_table(table) -> list[dict]:
    """Rows of Table 3/4 kind: one per failure label, a verdict per vehicle (all variants);
    null for a vehicle the label was not assessed on (every vehicle is a key of every row)."""
    groups: dict = {}
    vehicles = list(table.meta.get("vehicles") or [])
    for row in table:
        key = row.get("label") or row["group"]
        groups.setdefault(key, {}).setdefault(row["vehicle"], []).append(bool(row["controllable"]))
        if row["vehicle"] not in vehicles:
            vehicles.append(row["vehicle"])
    return [
        {"failures": k, **{v: (all(per[v]) if v in per else None) for v in vehicles}}
        for k, per in groups.items()
    ]


def run_study(
    scenario, out: Path, *, figures: bool = True, force: bool = False, progress: bool = False
) -> dict:
    """Run the three steps and write the run directory; returns the summary document.

    ``scenario`` is a name, a path or a loaded :class:`~ftsizing.model.scenario.Scenario`.
    ``progress``: a bar on stderr, one tick per step (assessment, sizing, MDAO, figures),
    drawn only when stderr is a terminal.

    The sizing figures are drawn in two forked processes while the MDAO loop runs
    (:mod:`ftsizing.plots.parallel`; serially where forking is not safe), so
    ``times_s["figures"]`` runs from the end of the sizing to the last figure and
    overlaps ``times_s["mdao"]``.
    """
    from ftsizing.controllability.assessment import run_assessment
    from ftsizing.mdao import run_mdao
    from ftsizing.model.scenario import Scenario, load_scenario
    from ftsizing.sizing.conditions import size

    study = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    study.require("run")
    from ftsizing.model.plausibility import plausibility_warnings

    warnings = [w for v in study.vehicles.values() for w in plausibility_warnings(v)]
    times, summary = {}, {"scenario": study.name, "source": study.source, "warnings": warnings}
    bar = _Steps(progress, 4 if figures else 3)
    bar.start("assessment")
    t0 = time.perf_counter()
    assessed = []
    for name in _assessment_scenarios(study):
        sub = study if name == study.source else load_scenario(name)
        table = run_assessment(sub)
        table.to_json(out / f"assessment-{safe_name(sub.name)}.json", force=force)
        table.to_csv(out / f"assessment-{safe_name(sub.name)}.csv", force=force)
        assessed.append(
            {
                "scenario": sub.name,
                "rho_ref": table.meta["rho_ref"],
                "vehicles": list(table.meta["vehicles"]),
                "verdicts": verdict_table(table),
            }
        )
    times["assessment"] = time.perf_counter() - t0
    summary["assessment"] = assessed

    bar.start("sizing")
    t0 = time.perf_counter()
    sizing = size(study)
    sizing.warnings = warnings
    sizing.to_json(out / "sizing.json", force=force)
    sizing.kmax_table().to_csv(out / "sizing-kmax.csv", force=force)
    sizing.to_csv(out / "sizing-scenarios.csv", force=force)
    times["sizing"] = time.perf_counter() - t0
    summary["sizing"] = {**_sizing_summary(sizing.to_dict()), "unmet": sizing.unmet}
    if figures:  # drawn in forked processes while the loop runs (ftsizing.plots.parallel)
        t_figures = time.perf_counter()
        drawing = _start_sizing_figures(sizing, out / "figures")

    bar.start("MDAO loop")
    t0 = time.perf_counter()
    result = run_mdao(study, n2=out / "n2.html" if figures else None)
    result.to_json(out / "mdao.json", force=force)
    result.cases.to_csv(out / "mdao-cases.csv", force=force)
    _history_table(result).to_csv(out / "mdao-history.csv", force=force)
    times["mdao"] = time.perf_counter() - t0
    summary["mdao"] = {**result.summary(), **_mdao_sized(result.cases)}

    if figures:
        bar.start("figures")
        _finish_figures(drawing, result, out / "figures")
        times["figures"] = time.perf_counter() - t_figures  # overlaps the MDAO loop's time
    bar.close()
    summary["times_s"] = times
    from ftsizing.io.results import json_text, write_new

    write_new(out / "summary.json", json_text(summary), force=force)
    return summary


#: Statuses of the loop's sizing allocation that count as sized (mdao/sizing_allocation.py).
_SIZED = ("optimal", "unbalanced")


def _mdao_sized(cases) -> dict:
    """How many of the loop's failure cases were sized, and the controllable ones that were not.

    ``cases_not_met``: the potentially controllable cases whose sizing failed
    (infeasible within the caps, solver failure); K_max is taken over the others.
    """
    sized = [r for r in cases if r["status"] in _SIZED]
    not_met = [r["failure"] for r in cases if r["status"] not in _SIZED and r.get("potentially_controllable")]
    return {"cases_total": len(cases), "cases_sized": len(sized), "cases_not_met": not_met}


def run_outcome(summary: dict, sizing: dict | None = None) -> Outcome:
    """What ``run`` answered short of every requirement (:class:`~ftsizing.cli.status.Outcome`).

    The uncontrollable verdicts of its assessments, the cases its sizing screened out
    as uncontrollable (``sizing``: the ``sizing.json`` document; counted unless the
    scenario itself was among the assessments, which named them already), the sizing
    scenarios not met, and the loop's shortfalls: a case it could not size, no case
    sized, no convergence (its MTOW and K_max are then not a fault-tolerant design).
    """
    assessed = summary.get("assessment", [])
    outcome = verdicts_outcome(assessed)
    if sizing is not None:
        own = summary.get("scenario") in {a["scenario"] for a in assessed}
        outcome += sizing_outcome(sizing, screening=not own)
    else:
        outcome += unmet_outcome(summary["sizing"]["unmet"])
    return outcome + loop_outcome(summary["mdao"])


def run_status(summary: dict, allow_unmet: bool, sizing: dict | None = None) -> int:
    """The exit status of ``run``: 3 when :func:`run_outcome` falls short (0 with ``allow_unmet``)."""
    return run_outcome(summary, sizing).status(allow_unmet)


class _Steps:
    """A tqdm bar over the steps of ``run`` (nothing when ``enabled`` is false)."""

    def __init__(self, enabled: bool, total: int):
        self.bar = None
        if enabled:
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc="run", unit="step", leave=False, disable=None)
        self.started = False

    def start(self, name: str) -> None:
        if self.bar is None:
            return
        if self.started:
            self.bar.update(1)
        self.started = True
        self.bar.set_postfix_str(name)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.update(1)
            self.bar.close()


def _sizing_summary(doc: dict) -> dict:
    """ρ_ref (one, or per condition) and K_max of every primary-index case of the sizing JSON."""
    cases = [
        {
            "case": c["case"],
            "alpha": c["alpha"],
            "label": c["label"] or None,
            "kmax": c["kmax"],
            "kmax_driver": c["kmax_driver"],
            "kmax_condition": c.get("kmax_condition"),
            "not_met": c["not_met"],
        }
        for c in doc["cases"]
        if c["index"] == doc["index"]
    ]
    return {
        "rho_ref": doc["rho_ref"],
        "rho_ref_by_condition": doc.get("rho_ref_by_condition"),
        "cases": cases,
    }


def _history_table(result):
    from ftsizing.io.output_schemas import MDAO_HISTORY_CSV
    from ftsizing.io.results import ResultTable

    rows = [
        {"iteration": i, "residual": res, "MTOW_kg": h["MTOW"], "kmax": h["K_max"]}
        for i, (res, h) in enumerate(zip(result.residuals, result.history), start=1)
    ]
    return ResultTable(
        rows,
        {"scenario": result.setup.study.name},
        csv_columns=MDAO_HISTORY_CSV,
        effectors=list(result.setup.vehicle.names),
    )


def _start_sizing_figures(sizing, folder: Path) -> list:
    """Start drawing the sizing figures, in two forked processes where possible.

    The figures of :func:`ftsizing.plots.sizing.save_all` are dealt out in turn
    between the two (kmax and heat maps 2, 4 | heat maps 1, 3 for the four Table 5
    cases), so that both finish together; the figures over conditions are one job.
    """
    from functools import partial

    from ftsizing.plots.parallel import start_jobs

    if getattr(sizing, "per_condition", None) is not None:  # K_max over conditions x failures
        from ftsizing.plots.conditions import save_conditions

        return start_jobs([partial(save_conditions, sizing, folder / "sizing")])
    from ftsizing.plots.sizing import figure_builders, save_all

    names = list(figure_builders(sizing))
    return start_jobs(
        [partial(save_all, sizing, folder / "sizing", names=names[i::2]) for i in range(min(2, len(names)))]
    )


def _finish_figures(drawing: list, result, folder: Path) -> None:
    """The loop's figures, then wait for the sizing ones.

    The convergence figure is drawn in a forked process (the dearer one: a log axis)
    while this one draws single pass vs converged.
    """
    from functools import partial

    from ftsizing.plots import mdao as pm
    from ftsizing.plots.parallel import finish_jobs, start_jobs

    folder.mkdir(parents=True, exist_ok=True)
    drawing = start_jobs([partial(_save_figure, pm.convergence, result, folder, "convergence")]) + drawing
    _save_figure(pm.kmax_passes, result, folder, "kmax_single_pass_vs_converged")
    finish_jobs(drawing)


def _save_figure(build, result, folder: Path, stem: str) -> None:
    from ftsizing.plots import mdao as pm

    pm.save(build(result), folder, stem)


def _print_summary(summary: dict, out: Path, outcome: Outcome, allow_unmet: bool) -> None:
    from ftsizing.io.results import format_k

    for a in summary["assessment"]:
        rows = a["verdicts"]
        vehicles = [k for k in rows[0] if k != "failures"] if rows else []
        print(f"assessment {a['scenario']}" + _rho_ref_text(a["rho_ref"]))
        width = max(len(r["failures"]) for r in rows) if rows else 8
        print("  " + "failures".ljust(width) + "".join(f"  {v:>26s}" for v in vehicles))
        for r in rows:
            cells = "".join(f"  {_yes(r.get(v)):>26s}" for v in vehicles)
            print("  " + r["failures"].ljust(width) + cells)
    s = summary["sizing"]
    print("sizing (Table 5 cases)" + _rho_ref_text(s.get("rho_ref_by_condition") or s["rho_ref"]) + ":")
    for c in s["cases"]:
        ks = " ".join(f"{n}={format_k(k)}" for n, k in c["kmax"].items())
        print(
            f"  case {c['case']} (alpha {c['alpha']:g}): K_max {ks}"
            + (f"; not met: {len(c['not_met'])}" if c["not_met"] else "")
        )
    m = summary["mdao"]
    res = m["residuals"]
    print(
        f"MDAO loop (alpha {m['alpha']:g}): {'converged' if m['converged'] else 'NOT converged'} in "
        f"{m['iterations']} NonlinearBlockGS iterations, residual {res[0]:.3g} -> {res[-1]:.3g}"
    )
    print(f"  MTOW: single pass {m['first_pass']['MTOW_kg']:.4f} kg -> converged {m['MTOW_kg']:.4f} kg")
    ks = " ".join(f"{n}={format_k(k)}" for n, k in m["kmax"].items())
    print(f"  K_max: {ks}" if m["cases_sized"] else "  K_max: none (no case sized)")
    print(f"  failure cases sized by the loop: {m['cases_sized']} of {m['cases_total']}")
    if m["cases_total"] and not m["cases_sized"]:
        print("  NO CASE SIZED by the loop: its K_max and MTOW do not meet any requirement")
    if m["cases_not_met"]:
        print(
            f"  REQUIREMENT NOT MET in the loop for {len(m['cases_not_met'])} case(s): "
            + "; ".join(m["cases_not_met"][:5])
            + ("; ..." if len(m["cases_not_met"]) > 5 else "")
        )
    from ftsizing.cli.size import unmet_lines

    for line in [*_loop_outcome(m), *unmet_lines(s["unmet"])]:
        print(line)
    for line in outcome.lines(allow_unmet, name_unmet=False):
        print(line)
    t = summary["times_s"]
    print("time: " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items()))


def _rho_ref_text(rho_ref) -> str:
    """``, rho_ref = 1.7653`` (or one value per condition; nothing when there is none)."""
    if isinstance(rho_ref, dict):
        return ", rho_ref = " + ", ".join(f"{k} {v:.4f}" for k, v in rho_ref.items())
    return "" if rho_ref is None else f", rho_ref = {rho_ref:.4f}"


def _loop_outcome(m: dict) -> list[str]:
    """The lines that say which (condition, failure) drives K_max and what could not be sized."""
    lines = []
    conds = m.get("conditions", [])
    if len(conds) > 1 or (conds and conds[0]["name"] == "hover"):
        lines.append(
            "  conditions: "
            + ", ".join(f"{c['name']} ({c['speed_m_s']:g} m/s, axes {' '.join(c['axes'])})" for c in conds)
        )
    pairs = {}
    for name, pair in (m.get("driver_pairs") or {}).items():
        if pair is not None:
            pairs.setdefault(f"{pair['failure']} @ {pair['condition']}", []).append(name)
    if pairs:
        lines.append("  K_max driven by: " + "; ".join(f"{k} ({', '.join(v)})" for k, v in pairs.items()))
    if m["fault_tolerance"] == "unmet":
        lines.append(
            "  NOT FAULT TOLERANT: K_max = 1 is the initial sizing, not a result "
            "(mdao-cases.csv gives each pair's status)"
        )
    return lines


def _yes(value) -> str:
    return "-" if value is None else ("controllable" if value else "uncontrollable")


def start_kernel_compile(study, *, figures: bool = False) -> bool:
    """Compile the XACAI kernels in a forked process while this one sets up; whether it started.

    Only where the kernels are not cached yet (a fresh environment): the compile
    (seconds) then overlaps the imports of OpenMDAO and matplotlib and the set-up
    here, and the first kernel call loads them from the cache
    (:mod:`ftsizing.controllability.precompile`). With ``figures``, matplotlib is
    imported (and its font cache built) now, while the compile runs, rather than
    after the sizing.
    """
    from ftsizing.controllability.precompile import kernel_axes, start_background_compile

    started = start_background_compile(kernel_axes(study.vehicles.values()))
    if started and figures:
        import ftsizing.plots.mdao
        import ftsizing.plots.sizing  # noqa: F401
    return started


def _run(args) -> int:
    from ftsizing.controllability.indices.scenario import load_scenario

    study = load_scenario(args.scenario)  # a bad scenario fails before any folder exists
    from ftsizing.cli.preflight import preflight, preflight_outputs

    preflight_outputs(args.out, args.force)
    preflight(study, "run")  # everything run_study would refuse, before any folder exists
    from ftsizing.cli.finish import finish_line, finish_run_directory, warn_implausible

    warn_implausible(study)  # printed; run_study stores them in summary.json and sizing.json
    out = fresh_run_directory(args.out, f"run-{Path(args.scenario).stem}", force=args.force)
    start_kernel_compile(study, figures=not args.no_figures)  # once the input is known good

    started, t0 = time.time(), time.perf_counter()
    summary = run_study(study, out, figures=not args.no_figures, force=args.force, progress=not args.quiet)
    summary["times_s"]["total"] = time.perf_counter() - t0
    report = finish_run_directory(out, "run", study, summary["times_s"], started, getattr(args, "argv", None))
    import json

    outcome = run_outcome(summary, json.loads((out / "sizing.json").read_text(encoding="utf-8")))
    _print_summary(summary, out, outcome, args.allow_unmet)
    print(finish_line(out, report))
    return outcome.status(args.allow_unmet)
