"""``ftsizing simulate``: a scenario's failures in time, in closed loop.

Runs the ``simulation:`` section of SCENARIO (:mod:`ftsizing.model.simulation_section`,
:mod:`ftsizing.dynamics.scenario_runs`) and writes into a fresh run directory
(``--out DIR``, which must not exist or be empty unless ``--force``; by default
``ftsizing-runs/simulate-<scenario>-<time>``):

``simulation.json``   every run's metrics and dynamic verdict, the campaign's summary
``runs.csv``          one row per failure run
``campaign.csv``      one row per campaign scenario (with a ``campaign:``)
``history-<n>.csv``   failure run n's time history, one row per step
``figures/``          per run the states and the effectors (commanded, actual, limits,
                      onset and detection); the campaign's pass fraction by type and effector

``--json`` / ``--csv`` also write ``simulation.json`` / ``runs.csv`` to the given files.
Under ``mpirun -n N`` the campaign's batches are shared out over the ranks (the same
results as a serial run); rank 0 writes. A run whose dynamic verdict is not passed is
loud: the summary says ``DYNAMIC VERDICT NOT MET`` and names it, and the command exits
with status 3 once every file is written (``--allow-unmet``: status 0).
"""

from __future__ import annotations

import math
import time

from ftsizing.cli.status import Outcome, add_allow_unmet
from ftsizing.io.rundir import add_out_arguments

__all__ = ["add_parser", "summary_lines"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="failures in time in closed loop: transients, recovery and the dynamic verdict",
        description="Simulate the simulation: section of SCENARIO: the vehicle's linear model "
        "with its effectors' dynamics, an LQR, an allocator that sees each failure after a "
        "detection latency; every failure run and the randomised campaign, with metrics and "
        "a dynamic verdict against the section's bounds. Under mpirun the campaign is shared "
        "out over the ranks.",
    )
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    add_out_arguments(p, files=True)
    p.add_argument("--json", metavar="FILE", help="also write simulation.json to FILE")
    p.add_argument("--csv", metavar="FILE", help="also write the failure runs' table (runs.csv) to FILE")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar (none either when stderr is not a terminal)"
    )
    add_allow_unmet(p)
    p.set_defaults(func=_simulate)


def _communicator():
    """MPI's world communicator under ``mpirun -n N`` (N > 1), else None (serial)."""
    from ftsizing.cli.main import mpi_ranks

    if mpi_ranks() <= 1:
        return None
    from ftsizing.mdao.drivers.mpi_env import single_node_transport

    single_node_transport()
    from mpi4py import MPI

    return MPI.COMM_WORLD if MPI.COMM_WORLD.size > 1 else None


def _simulate(args) -> int:
    from ftsizing.cli.finish import finish_line, finish_run_directory, warn_implausible
    from ftsizing.cli.preflight import preflight, preflight_outputs
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.dynamics.scenario_runs import run_simulation
    from ftsizing.io.rundir import fresh_run_directory

    preflight_outputs(args.out, args.force, args.json, args.csv)  # fail before the run, not after it
    study = load_scenario(args.scenario)
    preflight(study, "simulate")
    comm = _communicator()
    rank = 0 if comm is None else comm.rank
    if rank == 0:
        warn_implausible(study)
    started, t0 = time.time(), time.perf_counter()
    result = run_simulation(study, progress=not args.quiet, comm=comm)
    times = {"simulation": time.perf_counter() - t0}
    if rank != 0:
        return 0
    folder = fresh_run_directory(args.out, f"simulate-{study.name}", force=args.force)
    write_outputs(result, folder, force=args.force, json_copy=args.json, csv_copy=args.csv)
    if not args.no_figures:
        t1 = time.perf_counter()
        from ftsizing.plots.time_history import save_simulation_figures

        save_simulation_figures(result, folder / "figures")
        times["figures"] = time.perf_counter() - t1
    report = finish_run_directory(folder, "simulate", study, times, started, getattr(args, "argv", None))
    ranks = 1 if comm is None else comm.size
    for line in summary_lines(result, ranks=ranks):
        print(line)
    outcome = Outcome(len(result.runs) + len(result.campaign), (), tuple(result.not_met()))
    for line in outcome.lines(args.allow_unmet, name_unmet=False):
        print(line)
    print(finish_line(folder, report))
    return outcome.status(args.allow_unmet)


def write_outputs(result, folder, *, force: bool = False, json_copy=None, csv_copy=None) -> None:
    """``simulation.json``, ``runs.csv``, ``campaign.csv`` and ``history-<n>.csv`` into ``folder``."""
    from ftsizing.dynamics.scenario_runs import history_rows
    from ftsizing.io.output_schemas import CAMPAIGN_CSV, HISTORY_CSV, RUNS_CSV
    from ftsizing.io.results import csv_text, json_text, write_new
    from ftsizing.io.writers import effector_si_units

    names = list(result.vehicle.names)
    doc = json_text(result.to_dict())
    runs = csv_text(RUNS_CSV, result.run_rows(), effectors=names)
    write_new(folder / "simulation.json", doc, force=force)
    write_new(folder / "runs.csv", runs, force=force)
    if result.campaign:
        write_new(
            folder / "campaign.csv",
            csv_text(CAMPAIGN_CSV, result.campaign_rows(), effectors=names),
            force=force,
        )
    units = effector_si_units(result.vehicle)
    for i, run in enumerate(result.runs, start=1):
        text = csv_text(HISTORY_CSV, history_rows(run), effectors=names, effector_units=units)
        write_new(folder / f"history-{i}.csv", text, force=force)
    if json_copy:
        write_new(json_copy, doc, force=force)
    if csv_copy:
        write_new(csv_copy, runs, force=force)


def _time(value) -> str:
    return "never" if value is None or not math.isfinite(value) else f"{value:.2f}"


def summary_lines(result, *, ranks: int = 1) -> list[str]:
    """The console summary: the set-up, one line per failure run, the campaign, what is not met."""
    spec = result.spec
    b = spec.bounds
    lines = [
        f"scenario {result.scenario}: {len(result.runs)} failure run(s) of {result.vehicle.name}, "
        f"{spec.duration_s:g} s at {1000 * spec.step_s:g} ms, allocator {spec.allocator}; verdict: "
        f"|phi|, |theta| <= {b.max_attitude_deg:g} deg, recovery <= {b.max_recovery_s:g} s, a new trim"
    ]
    if result.runs:
        head = f"{'run':>3}  {'failures':<40} {'lat s':>5} {'peak deg':>8} {'rate deg/s':>10} "
        lines.append(head + f"{'recov s':>7} {'trim s':>7} {'deficit':>7}  verdict")
        for row in result.run_rows():
            verdict = "passed" if row["passed"] else "NOT MET (" + _why(row) + ")"
            lines.append(
                f"{row['run']:>3}  {row['failures'][:40]:<40} {row['latency_s']:>5.2f} "
                f"{row['peak_attitude_deg']:>8.2f} {row['peak_rate_deg_s']:>10.2f} "
                f"{_time(row['recovery_time_s']):>7} {_time(row['trim_time_s']):>7} "
                f"{row['effort_deficit']:>7.3f}  {verdict}"
            )
    if result.campaign:
        lines += _campaign_lines(result, ranks)
    bad = result.not_met()
    if bad:
        shown = "; ".join(bad[:5]) + ("; ..." if len(bad) > 5 else "")
        lines.append(f"DYNAMIC VERDICT NOT MET: {shown}")
    return lines


def _why(row: dict) -> str:
    reasons = []
    if not row["within_envelope"]:
        reasons.append("left the envelope")
    if not row["recovered"]:
        reasons.append("not recovered in time")
    if not row["trimmed"]:
        if row["trim_time_s"] is None:
            reasons.append("no new trim")
        else:
            reasons.append(f"settled, effort deficit {row['effort_deficit']:.3f} above tolerance")
    return ", ".join(reasons)


def _campaign_lines(result, ranks: int) -> list[str]:
    doc = result.to_dict()["campaign"]
    spread = f" on {ranks} processes" if ranks > 1 else ""
    lines = [
        f"campaign: {doc['count']} scenarios (seed {doc['seed']}){spread}: {doc['passed']} passed "
        f"({100 * doc['fraction']:.1f} %)"
    ]
    for key, label in (("by_type", "by type"), ("by_effector", "by effector")):
        cells = ", ".join(f"{k} {v['passed']}/{v['runs']}" for k, v in doc[key].items())
        lines.append(f"  {label}: {cells}")
    return lines
