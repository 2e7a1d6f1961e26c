"""``ftsizing run [SCENARIO]``: the whole study of the sizing paper in one command.

1. **assessment** of the scenarios the ``outputs: {assessment: [...]}`` section
   lists (default: the scenario itself) — Tables 3 and 4 for ``paper_case_study``;
2. **sizing** of every requirement case of the ``sizing:`` section — Table 5,
   K_max per case (:func:`ftsizing.size`);
3. the **MDAO loop** of Fig. 2 (:class:`~ftsizing.mdao.FaultTolerantSizing`)
   to convergence, for the case the ``mdao:`` section names.

Prints a short summary and writes a fresh run directory (``--out DIR``, new or
empty unless ``--force``; default ``ftsizing-runs/run-<scenario>-<time>``):

``summary.json``                headline numbers of the three steps, timings
``assessment-<scenario>.json/.csv``  one per assessed scenario
``sizing.json``, ``sizing-kmax.csv``, ``sizing-scenarios.csv``
``mdao.json``, ``mdao-cases.csv``, ``mdao-history.csv``
``n2.html``                     the N2 diagram of the loop (``om.n2``)
``figures/``                    K_max (Fig. 4 kind), convergence, single pass vs converged (PNG, SVG)
"""

from __future__ import annotations

import json
import time
from pathlib import Path

from ftsizing.io.rundir import add_out_arguments, fresh_run_directory

__all__ = ["add_parser", "run_study"]

DEFAULT_SCENARIO = "paper_case_study"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "run", help="assessment, sizing and the MDAO loop of a scenario (the main job)",
        description="Assess the failure cases, size the effectors for every requirement case and "
                    "run the fault-tolerant sizing loop (sizing paper Fig. 2) to convergence; print "
                    "a summary and write tables, figures and the N2 diagram to a run directory.")
    p.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO,
                   help=f"bundled scenario name or path (default {DEFAULT_SCENARIO})")
    add_out_arguments(p)
    p.add_argument("--no-figures", action="store_true", help="skip the figures and the N2 diagram")
    p.add_argument("--quiet", action="store_true", help="no progress bar (none either when stderr "
                                                        "is not a terminal)")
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
    return [{"failures": k, **{v: (all(per[v]) if v in per else None) for v in vehicles}}
            for k, per in groups.items()]


def run_study(scenario, out: Path, *, figures: bool = True, force: bool = False,
              progress: bool = False) -> dict:
    """Run the three steps and write the run directory; returns the summary document.

    ``scenario`` is a name, a path or a loaded :class:`~ftsizing.model.scenario.Scenario`.
    ``progress``: a bar on stderr, one tick per step (assessment, sizing, MDAO, figures),
    drawn only when stderr is a terminal.
    """
    from ftsizing.controllability.assessment import run_assessment
    from ftsizing.mdao import run_mdao
    from ftsizing.model.scenario import Scenario, load_scenario
    from ftsizing.sizing.study import size

    study = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    study.require("run")
    times, summary = {}, {"scenario": study.name, "source": study.source}
    bar = _Steps(progress, 4 if figures else 3)
    bar.start("assessment")
    t0 = time.perf_counter()
    assessed = []
    for name in _assessment_scenarios(study):
        sub = study if name == study.source else load_scenario(name)
        table = run_assessment(sub)
        table.to_json(out / f"assessment-{sub.name}.json", force=force)
        table.to_csv(out / f"assessment-{sub.name}.csv", force=force)
        assessed.append({"scenario": sub.name, "rho_ref": table.meta["rho_ref"],
                         "vehicles": list(table.meta["vehicles"]), "verdicts": verdict_table(table)})
    times["assessment"] = time.perf_counter() - t0
    summary["assessment"] = assessed

    bar.start("sizing")
    t0 = time.perf_counter()
    sizing = size(study)
    sizing.to_json(out / "sizing.json", force=force)
    sizing.kmax_table().to_csv(out / "sizing-kmax.csv", force=force)
    sizing.to_csv(out / "sizing-scenarios.csv", force=force)
    times["sizing"] = time.perf_counter() - t0
    summary["sizing"] = {"rho_ref": sizing.rho_ref, "cases": [
        {"case": c.number, "alpha": c.alpha, "label": c.label or None, "kmax": c.kmax,
         "kmax_driver": c.kmax_driver, "not_met": [str(r.failure) for r in c.not_met]}
        for c in sizing.cases]}

    bar.start("MDAO loop")
    t0 = time.perf_counter()
    result = run_mdao(study, n2=out / "n2.html" if figures else None)
    result.to_json(out / "mdao.json", force=force)
    result.cases.to_csv(out / "mdao-cases.csv", force=force)
    _history_table(result).to_csv(out / "mdao-history.csv", force=force)
    times["mdao"] = time.perf_counter() - t0
    summary["mdao"] = result.summary()

    if figures:
        bar.start("figures")
        t0 = time.perf_counter()
        _figures(sizing, result, out / "figures")
        times["figures"] = time.perf_counter() - t0
    bar.close()
    summary["times_s"] = times
    from ftsizing.io.results import to_jsonable, write_new

    write_new(out / "summary.json", json.dumps(to_jsonable(summary), indent=2, ensure_ascii=False)
              + "\n", force=force)
    return summary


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


def _history_table(result):
    from ftsizing.io.output_schemas import MDAO_HISTORY_CSV
    from ftsizing.io.results import ResultTable

    rows = [{"iteration": i, "residual": res, "MTOW_kg": h["MTOW"], "kmax": h["K_max"]}
            for i, (res, h) in enumerate(zip(result.residuals, result.history), start=1)]
    return ResultTable(rows, {"scenario": result.setup.study.name}, csv_columns=MDAO_HISTORY_CSV,
                       effectors=list(result.setup.vehicle.names))


def _figures(sizing, result, folder: Path):
    from ftsizing.plots import mdao as pm
    from ftsizing.plots.sizing import save_all

    save_all(sizing, folder / "sizing")
    pm.save(pm.convergence(result), folder, "convergence")
    pm.save(pm.kmax_passes(result), folder, "kmax_single_pass_vs_converged")


def _print_summary(summary: dict, out: Path) -> None:
    from ftsizing.io.results import format_k

    for a in summary["assessment"]:
        rows = a["verdicts"]
        vehicles = [k for k in rows[0] if k != "failures"] if rows else []
        print(f"assessment {a['scenario']}: rho_ref = {a['rho_ref']:.4f}" if a["rho_ref"] is not None
              else f"assessment {a['scenario']}")
        width = max(len(r["failures"]) for r in rows) if rows else 8
        print("  " + "failures".ljust(width) + "".join(f"  {v:>26s}" for v in vehicles))
        for r in rows:
            cells = "".join(f"  {_yes(r.get(v)):>26s}" for v in vehicles)
            print("  " + r["failures"].ljust(width) + cells)
    s = summary["sizing"]
    print(f"sizing (Table 5 cases), rho_ref = {s['rho_ref']:.4f}:")
    for c in s["cases"]:
        ks = " ".join(f"{n}={format_k(k)}" for n, k in c["kmax"].items())
        print(f"  case {c['case']} (alpha {c['alpha']:g}): K_max {ks}"
              + (f"; not met: {len(c['not_met'])}" if c["not_met"] else ""))
    m = summary["mdao"]
    res = m["residuals"]
    print(f"MDAO loop (alpha {m['alpha']:g}): {'converged' if m['converged'] else 'NOT converged'} in "
          f"{m['iterations']} NonlinearBlockGS iterations, residual {res[0]:.3g} -> {res[-1]:.3g}")
    print(f"  MTOW: single pass {m['first_pass']['MTOW_kg']:.4f} kg -> converged {m['MTOW_kg']:.4f} kg")
    ks = " ".join(f"{n}={format_k(k)}" for n, k in m["kmax"].items())
    print(f"  K_max: {ks}")
    t = summary["times_s"]
    print("time: " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items()))


def _yes(value) -> str:
    return "-" if value is None else ("controllable" if value else "uncontrollable")


def _run(args) -> int:
    from ftsizing.model.scenario import load_scenario

    study = load_scenario(args.scenario)  # a bad scenario fails before any folder exists
    study.require("run")
    out = fresh_run_directory(args.out, f"run-{Path(args.scenario).stem}", force=args.force)
    from ftsizing.cli.finish import finish_line, finish_run_directory

    started, t0 = time.time(), time.perf_counter()
    summary = run_study(study, out, figures=not args.no_figures, force=args.force,
                        progress=not args.quiet)
    summary["times_s"]["total"] = time.perf_counter() - t0
    report = finish_run_directory(out, "run", study, summary["times_s"], started, getattr(args, "argv", None))
    _print_summary(summary, out)
    print(finish_line(out, report))
    return 0
