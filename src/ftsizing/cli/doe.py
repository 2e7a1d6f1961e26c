"""``ftsizing doe SCENARIO``: a design of experiments over the fault-tolerant sizing loop.

Runs the scenario's ``doe:`` section (:mod:`ftsizing.mdao.drivers.doe`) with
``om.DOEDriver`` and ``om.SqliteRecorder``, then, from ``om.CaseReader``,
prints a summary table and writes ``doe.csv``, ``doe.json`` and scatter plots
(``figures/doe_scatter.png|svg``) into a fresh run directory (``--out DIR``,
new or empty unless ``--force``; default ``ftsizing-runs/doe-<scenario>-<time>``).

Exit status 3 (``--allow-unmet``: 0) when the loop sized no failure case at some
point (``data:sizing:met_cases`` = 0: that point is not fault tolerant).

Parallel: ``mpirun -n N ftsizing doe SCENARIO`` spreads the cases over N ranks
(OpenMDAO's parallel DOE, one process per model); rank 0 collects and writes.

``--reports`` also writes OpenMDAO's reports (N2, inputs, ...) where OpenMDAO
puts them, ``<problem name>_out/reports`` in the current folder (or under
``OPENMDAO_WORKDIR``), and records the model's viewer data into ``cases.sql``
(``openmdao n2 cases.sql``); without it their plug-ins are not even loaded.
"""

from __future__ import annotations

import contextlib
import gc
import time
from pathlib import Path

from ftsizing.io.errors import InputError
from ftsizing.io.rundir import add_out_arguments

__all__ = ["add_parser"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "doe",
        help="design of experiments over the sizing loop (serial or mpirun -n N)",
        description="Run the doe: section of SCENARIO (full factorial or Latin hypercube over "
        "named FAST-OAD inputs), every case to convergence of the fault-tolerant "
        "sizing loop; record with SqliteRecorder, summarise and plot from CaseReader. "
        "Under mpirun the cases are spread over the ranks.",
    )
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    add_out_arguments(p)
    p.add_argument("--no-figures", action="store_true", help="skip the scatter plots")
    p.add_argument(
        "--reports",
        action="store_true",
        help="also write OpenMDAO's reports (N2, inputs, ...) where OpenMDAO puts them: "
        "<problem>_out/reports in the current folder or OPENMDAO_WORKDIR (the command prints "
        "where), and the model's viewer data into cases.sql; off by default, and then their "
        "plug-ins are not even loaded",
    )
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar (none either when stderr is not a terminal)"
    )
    from ftsizing.cli.status import add_allow_unmet

    add_allow_unmet(p)
    p.set_defaults(func=_doe)


def _shared_directory(args, rank: int, comm) -> Path:
    """Rank 0 picks (and checks) the run directory; every rank uses the same one."""
    from ftsizing.io.rundir import fresh_run_directory

    path, error = None, None
    if rank == 0:
        try:
            path = str(fresh_run_directory(args.out, f"doe-{Path(args.scenario).stem}", force=args.force))
        except InputError as exc:  # relayed to every rank, raised below
            error = exc
    if comm is not None:
        path, error = comm.bcast((path, error), root=0)
    if error is not None:
        raise error
    return Path(path)


@contextlib.contextmanager
def _imported_modules_frozen():
    """The loop's modules imported with the collector off, then kept out of its passes.

    Importing OpenMDAO, numba and the loop makes some 200 000 long-lived objects (classes,
    functions, module globals) and hardly any garbage, yet the collector's passes
    walk them while they import and again over a DOE's set-up and first point
    (measured with ``gc.callbacks`` in docs/performance.md, "The fixed cost of a
    run"). Off while importing; then ``gc.freeze`` moves every
    object alive to the permanent generation, which no pass walks, and
    ``gc.unfreeze`` puts them back when the command returns, so that a process that
    goes on (a test, a notebook) collects them as usual. What a run computes does
    not depend on when garbage is collected.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        from ftsizing.mdao.drivers.mpi_env import single_node_transport

        single_node_transport()  # before OpenMDAO's import starts MPI (one-node Open MPI jobs)
        import ftsizing.cli.preflight
        import ftsizing.controllability.indices.scenario
        import ftsizing.io.results
        import ftsizing.mdao.drivers.doe  # noqa: F401

        gc.freeze()
    finally:
        if enabled:
            gc.enable()
    try:
        yield
    finally:
        gc.unfreeze()


def _doe(args) -> int:
    with _imported_modules_frozen():
        return _run_doe(args)


def _run_doe(args) -> int:
    from openmdao.utils.mpi import MPI

    from ftsizing.cli.preflight import preflight_outputs
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.io.results import json_text, write_new
    from ftsizing.mdao.drivers.doe import prepare_doe, run_prepared

    study = load_scenario(args.scenario)  # a bad scenario fails before any folder exists
    study.require("doe")
    comm = MPI.COMM_WORLD if MPI is not None and MPI.COMM_WORLD.size > 1 else None
    from ftsizing.controllability.precompile import compile_on_rank0_unless_cached, kernel_axes

    # before the kernels' first use (the set-up): if they are not cached yet, rank 0
    # compiles them and the other ranks then load them; if they are, every rank loads
    compile_on_rank0_unless_cached(comm, kernel_axes(study.vehicles.values()))
    preflight_outputs(args.out, args.force)
    t0 = time.perf_counter()
    # set up once per rank, and checked (names, units) before any folder exists
    prepared = prepare_doe(study, progress=not args.quiet, reports=args.reports)
    rank = 0 if comm is None else comm.rank
    out = _shared_directory(args, rank, comm)
    result = run_prepared(prepared, out)
    if rank != 0:
        return 0
    total = time.perf_counter() - t0
    if args.reports:
        print(f"OpenMDAO's reports: {prepared.problem.get_reports_dir()}/")
    table = result.cases
    print(
        f"DOE {table.meta['scenario']}: {len(table)} cases ({result.spec.generator}) on "
        f"{result.ranks} process{'es' if result.ranks > 1 else ''}, {total:.1f} s"
    )
    print(table.format())
    from ftsizing.cli.status import doe_outcome
    from ftsizing.mdao.variables import MET

    outcome = doe_outcome(table.rows, MET)
    none = [r["index"] for r in table.rows if r.get(MET) == 0]
    if none:
        print(
            f"NOT FAULT TOLERANT at {len(none)} of {len(table)} points (cases {none[:10]}"
            f"{' ...' if len(none) > 10 else ''}): the loop sized no failure case there "
            "(data:sizing:met_cases = 0), their K_max = 1 is the initial sizing"
        )
    from ftsizing.mdao.drivers.doe import doe_csv_text, doe_rows

    write_new(out / "doe.csv", doe_csv_text(table), force=args.force)
    doc = {
        **table.meta,
        "rows": doe_rows(table),
        "files": [str(f) for f in result.files],
        "wall_time_s": total,
    }
    write_new(out / "doe.json", json_text(doc), force=args.force)
    if not args.no_figures:
        from ftsizing.plots import mdao as pm

        (out / "figures").mkdir(exist_ok=True)
        pm.save(pm.doe_scatter(result), out / "figures", "doe_scatter")
    from ftsizing.cli.finish import finish_line, finish_run_directory

    report = finish_run_directory(
        out, "doe", study, {"doe": total}, time.time() - total, getattr(args, "argv", None)
    )
    for line in outcome.lines(args.allow_unmet, name_unmet=False):
        print(line)
    print(finish_line(out, report))
    return outcome.status(args.allow_unmet)
