"""``ftsizing evaluate``: the allocation paper's evaluation of a scenario.

Writes into a fresh run directory (``ftsizing-runs/evaluate-<scenario>-<time>`` unless ``--out``
names one; an existing non-empty directory needs ``--force``): ``results.json``,
``results.csv``, ``summary.txt`` and ``figures/``. ``--json``/``--csv`` write
extra copies, never over an existing file without ``--force``.

The evaluation measures allocators; it sets no requirement, so a finished
evaluation exits 0 (:mod:`ftsizing.cli.status`).
"""

from __future__ import annotations

import time

from ftsizing.cli.options import add_quiet_argument
from ftsizing.cli.preflight import preflight, preflight_outputs
from ftsizing.io.errors import InputError
from ftsizing.io.rundir import add_out_arguments, fresh_run_directory

__all__ = ["add_parser", "evaluate_command"]


def add_parser(sub) -> None:
    """Register ``evaluate`` on the ``ftsizing`` sub-command parser."""
    p = sub.add_parser(
        "evaluate",
        help="evaluate control allocators over a flight envelope",
        description="Coverage of the attainable force and moment set, control "
        "effort and time per solve of each allocator of SCENARIO, "
        "over its speeds, nominal and with its faults.",
    )
    p.add_argument("scenario", help="bundled scenario name (e.g. paper_lpc_envelope) or a YAML path")
    add_out_arguments(p, files=True)
    p.add_argument("--json", metavar="FILE", help="also write the rows as JSON here")
    p.add_argument("--csv", metavar="FILE", help="also write the rows as CSV here")
    p.add_argument("--workers", type=int, metavar="N", help="processes (default: the scenario's)")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    add_quiet_argument(p, old=("--no-progress",))
    p.set_defaults(func=evaluate_command)


def evaluate_command(args) -> int:
    """Run the evaluation of ``args.scenario``; see the module docstring."""
    from ftsizing.allocation.study import evaluate_allocators, load_evaluation, summarize
    from ftsizing.io.results import write_new

    if args.workers is not None and args.workers < 1:
        raise InputError(f"expected a positive number of workers, got {args.workers}", field="--workers")
    from ftsizing.controllability.indices.scenario import load_scenario

    study = load_scenario(args.scenario)
    preflight(study, "evaluate")
    cfg = load_evaluation(study)
    preflight_outputs(args.out, args.force, args.json, args.csv)  # refuse before the run, not after it
    started, t0 = time.time(), time.perf_counter()
    table = evaluate_allocators(cfg, progress=not args.quiet, workers=args.workers)
    elapsed = time.perf_counter() - t0
    summary = summarize(table)
    head = (
        f"scenario {cfg.name}: {len(cfg.speeds)} speeds x {len(cfg.cases)} cases x "
        f"{len(cfg.axes)} axis sets x {len(cfg.allocators)} allocators = {len(table)} rows "
        f"in {elapsed:.1f} s (limits {table.meta.get('limits')}, rtol_v {table.meta['rtol_v']:g})"
    )
    text = head + "\n" + summary.format() + "\n"
    print(text, end="")
    out = fresh_run_directory(args.out, f"evaluate-{cfg.name}", force=args.force)
    force = True  # the run directory is ours (fresh, or --force)
    table.to_json(out / "results.json", force=force)
    table.to_csv(out / "results.csv", force=force)
    write_new(out / "summary.txt", text, force=force)
    if args.json:
        table.to_json(args.json, force=args.force)
    if args.csv:
        table.to_csv(args.csv, force=args.force)
    if not args.no_figures:
        from ftsizing.plots.evaluation import save_evaluation_figures

        figs = cfg.settings.figures
        H = dict(cfg.cases).get(figs.hull_case) if figs.hull_case else None  # checked on load
        effort_cases = None  # every case of the table (nominal and each fault set)
        save_evaluation_figures(
            table,
            cfg.vehicle,
            out / "figures",
            speeds=figs.speeds_m_s,
            hull_case=figs.hull_case,
            hull_H=H,
            formats=figs.formats,
            effort_cases=effort_cases,
        )
    from ftsizing.cli.finish import finish_line, finish_run_directory

    times = {"evaluation": elapsed, "total": time.perf_counter() - t0}
    report = finish_run_directory(out, "evaluate", cfg, times, started, getattr(args, "argv", None))
    print(finish_line(out, report))
    return 0
