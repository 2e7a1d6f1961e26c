"""The ``ftsizing`` command.

Sub-commands live in their own modules (``cli/<name>.py``), each with an
``add_parser(subparsers)`` that registers itself and sets ``func``. Bad input
ends with one line on stderr naming file, field and expectation, and exit 2.

Exit status (:data:`EXIT_STATUS`, printed by ``ftsizing --help``): 0 done;
2 bad input or an output path that cannot be written (refused before any work);
3 a requirement not met (a case ``size``/``run`` could not size, or the MDAO
loop did not converge, unless ``--allow-unmet``; every output is written) or an
infeasible request; 4 an
output could not be written during the run (disk full, permissions); 130
interrupted. After 4, 130 or an error in the middle of a run, one more line
says what the run left where (its directory keeps an ``INCOMPLETE`` marker).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from ftsizing.io.errors import InfeasibleError, InputError

__all__ = ["EXIT_STATUS", "main"]

#: Exit status -> meaning (``ftsizing --help`` prints it; README's "Exit status").
EXIT_STATUS = {
    0: "done",
    2: "bad input: a file, a field or an option (one line names it), or an output path that "
    "cannot be written; refused before any work",
    3: "requirement not met: a case of size/run could not be sized, or run's MDAO loop did not "
    "converge (outputs are written; "
    "--allow-unmet exits 0), or an infeasible request",
    4: "an output could not be written during the run (disk full, permissions)",
    130: "interrupted (Ctrl-C)",
}

#: Modules that contribute sub-commands, in the order ``--help`` lists them.
SUBCOMMAND_MODULES = [
    "ftsizing.cli.assess",
    "ftsizing.cli.size",
    "ftsizing.cli.run",
    "ftsizing.cli.doe",
    "ftsizing.cli.evaluate",
    "ftsizing.cli.schema",
    "ftsizing.cli.check",
    "ftsizing.cli.audit",
    "ftsizing.cli.report",
    "ftsizing.cli.derivatives",
]


#: Sub-commands that share their work out over MPI ranks (the others refuse to run on several).
MPI_COMMANDS = ("doe",)


def mpi_ranks(environ=None) -> int:
    """The number of ranks of the MPI job this process belongs to (1 outside MPI).

    Read from the launcher's environment (Open MPI's ``OMPI_COMM_WORLD_SIZE``, the
    ``PMI_SIZE`` of MPICH and Intel MPI), without starting MPI.
    """
    env = os.environ if environ is None else environ
    for name in ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE"):
        try:
            return max(int(env[name]), 1)
        except (KeyError, ValueError):
            continue
    return 1


def build_parser() -> argparse.ArgumentParser:
    from importlib.metadata import version

    parser = argparse.ArgumentParser(
        prog="ftsizing",
        description="Fault tolerance of over-actuated aircraft: controllability under effector "
        "failures, fault-tolerant sizing, control-allocation evaluation.",
        epilog="exit status: " + "; ".join(f"{k} {v}" for k, v in EXIT_STATUS.items()) + ". "
        "A run directory holds a file INCOMPLETE until its command has written everything.",
    )
    parser.add_argument("--version", action="version", version=f"ftsizing {version('ftsizing')}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(name).add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # recorded in run-info.json
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    ranks = mpi_ranks()
    if ranks > 1 and args.command not in MPI_COMMANDS:
        return _stop(
            f"error: `ftsizing {args.command}` runs in one process, and this is one of {ranks} MPI "
            "ranks: each would do the whole job into the same files. Run it without "
            "mpirun; `ftsizing doe` is the command that spreads its cases over ranks",
            2,
        )
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        return _stop(f"error: {exc}", 2)
    except InfeasibleError as exc:
        return _stop(f"infeasible: {exc}", 3)
    except OSError as exc:  # an output that could not be written during the run
        where = f"{exc.filename}: " if exc.filename else ""
        return _stop(f"error: {where}cannot write: {exc.strerror or exc}", 4)
    except KeyboardInterrupt:
        return _stop("interrupted", 130)


def _stop(message: str, status: int) -> int:
    """Print the one-line reason, then what any unfinished run directory holds; return ``status``."""
    from ftsizing.io.rundir import abandon_runs

    print(f"ftsizing: {message}", file=sys.stderr)
    for line in abandon_runs():
        print(f"ftsizing: {line}", file=sys.stderr)
    return status
