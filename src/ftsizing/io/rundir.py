"""Run directories of the command line: never write over what a user already has.

Every command that writes more than one file writes into a run directory: the
``--out`` the user named, if it is new or empty (or ``--force``), else a fresh
``ftsizing-runs/<prefix>-<YYYYmmdd-HHMMSS>[-N]`` in the current directory.
"""

from __future__ import annotations

import time
from pathlib import Path

from ftsizing.io.errors import InputError

__all__ = ["DEFAULT_ROOT", "add_out_arguments", "check_new_files", "check_out", "fresh_run_directory"]

DEFAULT_ROOT = "ftsizing-runs"


def add_out_arguments(parser, *, files: bool = False) -> None:
    """``--out DIR`` and ``--force`` of a command that writes a run directory.

    ``files``: the command also writes ``--json``/``--csv`` files, which
    ``--force`` lets it write over too.
    """
    parser.add_argument("--out", metavar="DIR",
                        help=f"run directory (default: a fresh one under ./{DEFAULT_ROOT}/)")
    also = " and existing --json/--csv files" if files else ""
    parser.add_argument("--force", action="store_true", help=f"allow a non-empty --out directory{also}")


def check_out(out: str | None, force: bool = False) -> None:
    """Refuse an ``--out`` that is a file or a non-empty directory (unless ``force``).

    Call it before a long run, so that the refusal comes first.
    """
    if out is None:
        return
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise InputError("exists and is not a directory", source=str(path), field="--out")
    if path.is_dir() and any(path.iterdir()) and not force:
        raise InputError("exists and is not empty; choose another directory or pass --force",
                         source=str(path), field="--out")


def check_new_files(*paths: str | None, force: bool = False) -> None:
    """Refuse output files that exist already (unless ``force``); None entries are skipped."""
    for target in paths:
        if target and Path(target).exists() and not force:
            raise InputError("exists already; choose another name or pass --force", source=target)


def fresh_run_directory(out: str | None, prefix: str, *, force: bool = False) -> Path:
    """Create and return the run directory (see the module docstring)."""
    check_out(out, force)
    if out is not None:
        path = Path(out)
        path.mkdir(parents=True, exist_ok=True)
        return path
    stem = Path(DEFAULT_ROOT) / f"{prefix}-{time.strftime('%Y%m%d-%H%M%S')}"
    path, n = stem, 1
    while path.exists():
        n += 1
        path = stem.with_name(f"{stem.name}-{n}")
    path.mkdir(parents=True)
    return path
