"""The ``ftsizing`` command.

Sub-commands live in their own modules (``cli/<name>.py``), each with an
``add_parser(subparsers)`` that registers itself and sets ``func``. A command
line that names a module's command (``ftsizing doe ...``) imports that module
only; ``ftsizing --help`` and any other command line import them all
(:func:`build_parser`). Bad input ends with one line on stderr naming file,
field and expectation, and exit 2.

Exit status (:mod:`ftsizing.cli.status`, printed by ``ftsizing --help``, the table
of ``docs/exit_status.md``), the same in every command: 0 everything answered and
every requirement met; 2 refused before any work, nothing written; 3 answered, and
some case is uncontrollable or some requirement not met (every output written;
``--allow-unmet`` exits 0); 4 an output could not be written during the run; 130
interrupted. After 4, 130 or an error in the middle of a run, one more line says
what the run left where (its directory keeps an ``INCOMPLETE`` marker).
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import sys
import warnings

from ftsizing.cli.status import (
    EXIT_INTERRUPTED,
    EXIT_NOT_WRITTEN,
    EXIT_PIPE_CLOSED,
    EXIT_REFUSED,
    EXIT_STATUS,
    EXIT_UNMET,
)
from ftsizing.io.errors import InfeasibleError, InputError

__all__ = ["EXIT_PIPE_CLOSED", "EXIT_STATUS", "exit_without_collecting", "main", "one_line_warnings"]

#: Modules that contribute sub-commands, in the order ``--help`` lists them. Each
#: registers the command of its own name (``ftsizing.cli.doe``: ``doe``), and may
#: register others (``ftsizing.cli.assess``: ``models`` and ``scenarios`` too).
SUBCOMMAND_MODULES = [
    "ftsizing.cli.assess",
    "ftsizing.cli.size",
    "ftsizing.cli.run",
    "ftsizing.cli.doe",
    "ftsizing.cli.evaluate",
    "ftsizing.cli.schema",
    "ftsizing.cli.check",
    "ftsizing.cli.variables",
    "ftsizing.cli.audit",
    "ftsizing.cli.report",
    "ftsizing.cli.derivatives",
    "ftsizing.cli.simulate",
]


#: Sub-commands that share their work out over MPI ranks (the others refuse to run on several).
MPI_COMMANDS = ("doe", "simulate")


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


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The ``ftsizing`` parser: every sub-command, or only ``command``'s module's.

    Parameters
    ----------
    command : str, optional
        The first word of a command line. When it names one of
        :data:`SUBCOMMAND_MODULES` (``doe`` for ``ftsizing.cli.doe``), only that
        module is imported and only its sub-commands are registered: a command
        then starts without importing every other command's modules (numpy, the
        file formats, ...). Each sub-command's parser, and so its parsing,
        ``--help`` and errors, is the one the full parser holds. Otherwise (None,
        ``--help``, another command's name, a mistyped one) every module's.

    Returns
    -------
    argparse.ArgumentParser
    """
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
    for name in _modules_for(command):
        importlib.import_module(name).add_parser(sub)
    return parser


def _modules_for(command: str | None) -> list[str]:
    """The one module named ``command`` (``ftsizing.cli.<command>``), else all of them."""
    own = f"{__package__}.{command}"
    return [own] if own in SUBCOMMAND_MODULES else list(SUBCOMMAND_MODULES)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status.

    ``argv`` None: the process's own command line (``sys.argv``; the ``ftsizing``
    script, ``python -m ftsizing.cli``), after which the process exits: the command's
    objects are then left to the exit (:func:`exit_without_collecting`).
    """
    if argv is None:
        try:
            return _main(None)
        finally:
            exit_without_collecting()
    return _main(argv)


def exit_without_collecting() -> None:
    """Freeze the garbage collector's objects (``gc.freeze``) before the interpreter exits.

    At exit the interpreter collects every object a run left, cycle by cycle: after
    a DOE or a loop run (OpenMDAO's systems, numba's dispatchers), a measurable share
    of a short run's wall time (docs/performance.md, "The fixed cost of a run").
    Frozen objects are not collected; the memory goes back to the system with the
    process, and ``atexit`` handlers (MPI's finalisation) and file closing are unchanged.
    Only for a process about to exit: objects frozen in a process that goes on are
    never collected.
    """
    import gc

    gc.freeze()


def _main(argv: list[str] | None) -> int:
    words = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(words[0] if words else None)
    args = parser.parse_args(words)
    args.argv = words  # recorded in run-info.json
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_REFUSED
    ranks = mpi_ranks()
    if ranks > 1 and args.command not in MPI_COMMANDS:
        return _stop(
            f"error: `ftsizing {args.command}` runs in one process, and this is one of {ranks} MPI "
            "ranks: each would do the whole job into the same files. Run it without "
            "mpirun; `ftsizing doe` and `ftsizing simulate` are the commands that spread their "
            "cases over ranks",
            EXIT_REFUSED,
        )
    try:
        with one_line_warnings():
            return int(args.func(args) or 0)
    except BrokenPipeError:
        return _pipe_closed()
    except InputError as exc:
        return _stop(f"error: {exc}", EXIT_REFUSED)
    except InfeasibleError as exc:  # an answer: the request has no solution
        return _stop(f"infeasible: {exc}", EXIT_UNMET)
    except OSError as exc:  # an output that could not be written during the run
        where = f"{exc.filename}: " if exc.filename else ""
        return _stop(f"error: {where}cannot write: {exc.strerror or exc}", EXIT_NOT_WRITTEN)
    except KeyboardInterrupt:
        return _stop("interrupted", EXIT_INTERRUPTED)


def _stop(message: str, status: int) -> int:
    """Print the one-line reason, then what any unfinished run directory holds; return ``status``."""
    from ftsizing.io.rundir import abandon_runs

    print(f"ftsizing: {message}", file=sys.stderr)
    for line in abandon_runs():
        print(f"ftsizing: {line}", file=sys.stderr)
    return status


def _pipe_closed() -> int:
    """Stdout's reader has gone (``| head``): say nothing more and exit as SIGPIPE would.

    Stdout is pointed at the null device first, so that the interpreter's last flush
    at exit does not raise (and print) the same broken pipe again.
    """
    with contextlib.suppress(OSError, ValueError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return EXIT_PIPE_CLOSED


@contextlib.contextmanager
def one_line_warnings():
    """ftsizing's own warnings as one ``ftsizing: warning: ...`` line each, without a source line.

    Warnings of other packages keep Python's format.
    """
    default = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if category.__module__.startswith("ftsizing."):
            print(f"ftsizing: warning: {message}", file=sys.stderr if file is None else file)
        else:
            default(message, category, filename, lineno, file, line)

    warnings.showwarning = show
    try:
        yield
    finally:
        warnings.showwarning = default
