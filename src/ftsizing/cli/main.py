"""The ``ftsizing`` command.

Sub-commands live in their own modules (``cli/<name>.py``), each with an
``add_parser(subparsers)`` that registers itself and sets ``func``. Bad input
ends with one line on stderr naming file, field and expectation, and exit 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from ftsizing.io.errors import InfeasibleError, InputError

__all__ = ["main"]

#: Modules that contribute sub-commands, in the order ``--help`` lists them.
SUBCOMMAND_MODULES = [
    "ftsizing.cli.assess",
    "ftsizing.cli.size",
    "ftsizing.cli.run",
    "ftsizing.cli.doe",
    "ftsizing.cli.evaluate",
    "ftsizing.cli.schema",
    "ftsizing.cli.audit",
    "ftsizing.cli.report",
]


def build_parser() -> argparse.ArgumentParser:
    from importlib.metadata import version

    parser = argparse.ArgumentParser(
        prog="ftsizing",
        description="Fault tolerance of over-actuated aircraft: controllability under effector "
                    "failures, fault-tolerant sizing, control-allocation evaluation.")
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
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f"ftsizing: error: {exc}", file=sys.stderr)
        return 2
    except InfeasibleError as exc:
        print(f"ftsizing: infeasible: {exc}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("ftsizing: interrupted", file=sys.stderr)
        return 130


