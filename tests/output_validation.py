"""Check output files against their documented schemas (``ftsizing.io.output_schemas``).

Used by the tests of every command (``check_run_directory`` on the folder it wrote,
``check_file`` on a ``--json``/``--csv`` copy) and by ``tests/test_outputs.py``.
"""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import jsonschema

from ftsizing.controllability.indices import INDICES
from ftsizing.io.output_schemas import find_output, json_schema
from ftsizing.io.schema_types import column_regex

#: Files of a run directory that are neither JSON nor CSV outputs with a schema.
OTHER = {"report.html", "n2.html", "summary.txt", "audit.md"}


def check_json(path: Path, name: str | None = None, command: str | None = None) -> dict:
    """Validate a JSON file against the schema of ``name`` (default: its own file name)."""
    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    schema = json_schema(name or Path(path).name, command)
    jsonschema.Draft202012Validator.check_schema(schema)
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(doc), key=lambda e: list(e.path))
    assert not errors, f"{path}: " + "; ".join(
        f"{'/'.join(map(str, e.path)) or '<root>'}: {e.message[:200]}" for e in errors[:5]
    )
    unknown = unregistered_indices(doc)
    assert not unknown, f"{path}: index fields that name no registered index: {unknown}"
    return doc


def unregistered_indices(doc, where: str = "") -> list[str]:
    """``path: name`` of every ``index`` field in ``doc`` whose name is not registered.

    The schemas describe index fields as names of the registry (they sit below it and
    cannot list them); this is the check that the names a run wrote are registered.
    """
    out = []
    if isinstance(doc, dict):
        for key, value in doc.items():
            here = f"{where}/{key}"
            if key == "index" and isinstance(value, str) and value not in INDICES:
                out.append(f"{here}: {value}")
            out += unregistered_indices(value, here)
    elif isinstance(doc, list):
        for i, value in enumerate(doc):
            out += unregistered_indices(value, f"{where}/{i}")
    return out


def check_csv(path: Path, name: str | None = None, command: str | None = None) -> list[dict]:
    """The header against the documented columns, one value per cell, no packed cell."""
    spec = find_output(name or Path(path).name, command)
    assert spec is not None and spec.columns, f"{path}: no documented columns"
    with Path(path).open(encoding="utf-8", newline="") as fh:
        reader = csv.reader(fh)
        header = next(reader)
        body = list(reader)
    assert len(header) == len(set(header)), f"{path}: repeated columns"
    patterns = [(c, column_regex(c.header)) for c in spec.columns]
    for h in header:
        assert any(rx.match(h) for _, rx in patterns), f"{path}: column {h!r} is not documented"
    for c, _ in patterns:
        if not c.optional and "{" not in c.header:
            assert c.header in header, f"{path}: documented column {c.header!r} missing"
    for i, row in enumerate(body):
        assert len(row) == len(header), f"{path} row {i + 1}: {len(row)} cells for {len(header)} columns"
        packed = [v for v in row if ";" in v or re.fullmatch(r"(\w+=\S+\s?)+", v)]
        assert not packed, f"{path} row {i + 1}: packed cells {packed[:2]}"
    return [dict(zip(header, row)) for row in body]


def check_file(path: Path, name: str | None = None, command: str | None = None):
    """Validate one output file (JSON or CSV) against the schema of ``name`` or its own name."""
    path = Path(path)
    if path.suffix == ".json":
        return check_json(path, name, command)
    assert path.suffix == ".csv", path
    return check_csv(path, name, command)


def check_run_directory(folder: Path, command: str | None = None) -> list[str]:
    """Validate every JSON and CSV file of a run directory; returns the names checked.

    ``command``: whose files these are (default: ``run-info.json``'s). A JSON or CSV
    file without a documented schema fails.
    """
    info = Path(folder) / "run-info.json"
    if command is None and info.is_file():
        command = json.loads(info.read_text(encoding="utf-8"))["command"]
    checked = []
    for path in sorted(Path(folder).iterdir()):
        if path.is_dir() or path.name in OTHER or path.name.startswith("cases.sql"):
            continue
        assert find_output(path.name, command) is not None, (
            f"{path.name}: an output without a documented schema"
        )
        check_file(path, command=command)
        checked.append(path.name)
    return checked
