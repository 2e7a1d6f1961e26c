"""Run directories of the command line: never write over what a user already has.

Every command that writes more than one file writes into a run directory: the
``--out`` the user named, if it is new or empty (or ``--force``), else a fresh
``ftsizing-runs/<prefix>-<YYYYmmdd-HHMMSS>[-N]`` in the current directory.

Outputs are never lost or half-written unnoticed:

* every output path (``--out``, ``--json``, ``--csv``) is checked before the work
  starts (:func:`check_out`, :func:`check_new_files`): a place that cannot be
  written, a parent that is a regular file, a device, or ``--json`` and ``--csv``
  naming one file are refused with one line;
* a run directory holds a file ``INCOMPLETE`` from its creation until the
  command has written everything (:func:`complete_run`); a run that stops on an
  error or Ctrl-C keeps the marker, and the command line says what it left
  where (:func:`abandon_runs`); a run that stopped before writing anything
  leaves no directory behind;
* a name from a file (a scenario's ``name``) is sanitised before it becomes
  part of a path (:func:`safe_name`).
"""

from __future__ import annotations

import os
import re
import tempfile
import time
from pathlib import Path

from ftsizing.io.errors import InputError

__all__ = [
    "DEFAULT_ROOT",
    "INCOMPLETE",
    "abandon_runs",
    "add_out_arguments",
    "check_new_files",
    "check_out",
    "check_writable",
    "complete_run",
    "fresh_run_directory",
    "safe_name",
]

DEFAULT_ROOT = "ftsizing-runs"
#: The marker file of a run directory the command has not finished writing.
INCOMPLETE = "INCOMPLETE"

#: Run directories this process opened and has not completed: path -> created by us.
_OPEN: dict[Path, bool] = {}


def add_out_arguments(parser, *, files: bool = False) -> None:
    """``--out DIR`` and ``--force`` of a command that writes a run directory.

    ``files``: the command also writes ``--json``/``--csv`` files, which
    ``--force`` lets it write over too.
    """
    parser.add_argument(
        "--out", metavar="DIR", help=f"run directory (default: a fresh one under ./{DEFAULT_ROOT}/)"
    )
    also = " and existing --json/--csv files" if files else ""
    parser.add_argument("--force", action="store_true", help=f"allow a non-empty --out directory{also}")


def safe_name(name: str) -> str:
    """``name`` as one path component: letters, digits, ``.``, ``_``, ``-`` kept, others ``_``.

    No separator, no leading dot, never empty: ``"x/../../escaped"`` becomes
    ``"x_.._.._escaped"``, which stays inside the folder it is joined to.
    """
    cleaned = re.sub(r"[^A-Za-z0-9._-]", "_", str(name)).lstrip(".")
    return cleaned[:120] or "unnamed"


def _existing_ancestor(path: Path) -> Path:
    """The nearest existing folder (or file) on the way up from ``path``."""
    probe = path.absolute()
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    return probe


def _probe_folder(folder: Path, target: Path, field: str) -> None:
    """Refuse a ``folder`` in which no file can be created (a temporary probe file, removed)."""
    if not folder.is_dir():
        raise InputError(
            f"cannot be created: {folder} is a file, not a folder", source=str(target), field=field
        )
    try:
        fd, probe = tempfile.mkstemp(prefix=".ftsizing-probe-", dir=folder)
    except OSError as exc:
        raise InputError(
            f"cannot write in {folder}: {exc.strerror or exc}", source=str(target), field=field
        ) from None
    os.close(fd)
    os.unlink(probe)


def check_writable(target: str | Path, field: str, *, folder: bool = False) -> None:
    """Refuse, before any work, an output path that cannot be written.

    ``folder``: ``target`` is a run directory (it may exist); else a file, which
    must be a regular file if it exists (not a folder, not a device such as
    ``/dev/full``).
    """
    path = Path(target)
    if path.exists():
        if folder:
            if not path.is_dir():
                raise InputError("exists and is not a directory", source=str(path), field=field)
            _probe_folder(path, path, field)
            return
        if path.is_dir():
            raise InputError("is a directory; expected a file name", source=str(path), field=field)
        if not path.is_file():
            raise InputError(
                "is not a regular file (a device or a pipe); expected a file name",
                source=str(path),
                field=field,
            )
        if not os.access(path, os.W_OK):
            raise InputError("cannot be written (permission denied)", source=str(path), field=field)
        _probe_folder(path.absolute().parent, path, field)
        return
    _probe_folder(_existing_ancestor(path.parent if not folder else path), path, field)


def check_out(out: str | None, force: bool = False) -> None:
    """Refuse an ``--out`` that is a file, a non-empty directory (unless ``force``) or unwritable.

    Without ``--out``, the default root ``ftsizing-runs/`` must be writable.
    Call it before a long run, so that the refusal comes first.
    """
    if out is None:
        check_writable(DEFAULT_ROOT, "--out", folder=True)
        return
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise InputError("exists and is not a directory", source=str(path), field="--out")
    if path.is_dir() and any(path.iterdir()) and not force:
        raise InputError(
            "exists and is not empty; choose another directory or pass --force",
            source=str(path),
            field="--out",
        )
    check_writable(path, "--out", folder=True)


def check_new_files(
    *paths: str | None,
    force: bool = False,
    fields: tuple[str, ...] = ("--json", "--csv"),
    out: str | None = None,
) -> None:
    """Refuse output files that exist already (unless ``force``), cannot be written, or repeat.

    ``paths`` are the values of the options ``fields`` (None entries are skipped);
    ``out``: the ``--out`` run directory, inside which they may not be (the run's own
    files would collide with them).
    """
    inside = Path(out).absolute().resolve() if out else None
    for target, name in zip(paths, fields):
        if target and inside is not None and inside in Path(target).absolute().resolve().parents:
            raise InputError(
                f"is inside the run directory --out {out}, which the command fills; choose a path outside it",
                source=str(target),
                field=name,
            )
    seen: dict[Path, str] = {}
    for target, name in zip(paths, [*fields, *[f"output {i}" for i in range(len(paths))]]):
        if not target:
            continue
        key = Path(target).absolute().resolve()
        if key in seen:
            raise InputError(
                f"names the same file as {seen[key]}; give each output its own file",
                source=str(target),
                field=name,
            )
        seen[key] = name
        if Path(target).exists() and not force and not Path(target).is_dir():
            raise InputError("exists already; choose another name or pass --force", source=target, field=name)
        check_writable(target, name)


def fresh_run_directory(out: str | None, prefix: str, *, force: bool = False) -> Path:
    """Create and return the run directory (see the module docstring), marked ``INCOMPLETE``.

    ``prefix`` (which may hold a name from a file) is sanitised with :func:`safe_name`.
    """
    check_out(out, force)
    if out is not None:
        path = Path(out)
        created = not path.exists()
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(
                f"cannot be created: {exc.strerror or exc}", source=str(path), field="--out"
            ) from None
    else:
        stem = Path(DEFAULT_ROOT) / f"{safe_name(prefix)}-{time.strftime('%Y%m%d-%H%M%S')}"
        path, n = stem, 1
        while path.exists():
            n += 1
            path = stem.with_name(f"{stem.name}-{n}")
        path.mkdir(parents=True)
        created = True
    (path / INCOMPLETE).write_text(
        f"ftsizing started writing this run directory at {time.strftime('%Y-%m-%d %H:%M:%S')} "
        "and has not finished: its files may be missing or partial.\n",
        encoding="utf-8",
    )
    _OPEN[path] = created
    return path


def complete_run(folder: str | Path) -> None:
    """The run in ``folder`` is complete: remove its ``INCOMPLETE`` marker."""
    path = Path(folder)
    (path / INCOMPLETE).unlink(missing_ok=True)
    _OPEN.pop(path, None)


def abandon_runs() -> list[str]:
    """After a failure: one line per run directory left unfinished by this process.

    A directory this process created and wrote nothing into is removed; any
    other keeps its ``INCOMPLETE`` marker, and its line says what is in it.
    """
    lines = []
    for path, created in list(_OPEN.items()):
        _OPEN.pop(path, None)
        if not path.is_dir():
            continue
        files = [p for p in path.rglob("*") if p.is_file() and p.name != INCOMPLETE]
        if not files and created:
            for sub in sorted(path.rglob("*"), reverse=True):
                (sub.unlink if not sub.is_dir() else sub.rmdir)()
            path.rmdir()
            lines.append(f"nothing was kept (the empty run directory {path}/ was removed)")
            continue
        lines.append(
            f"the run did not finish: {len(files)} file(s) left in {path}/, marked {path / INCOMPLETE}"
        )
    return lines
