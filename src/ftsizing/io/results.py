"""Tables of results that can be printed, and written as JSON and CSV."""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

__all__ = ["ResultTable", "format_k", "to_jsonable", "write_new"]


def to_jsonable(obj):
    """Convert numpy scalars/arrays, tuples and NaN to plain JSON values."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        return None if not math.isfinite(float(obj)) else float(obj)
    return obj


def format_k(k) -> str:
    """A sizing factor with enough digits to tell 1.0001 from 1: ``1`` when not resized
    (within 1e-6), 7 decimals below 1 + 1e-4, 5 below 1.01, else 3; ``-`` when undefined."""
    if k is None or not math.isfinite(float(k)):
        return "-"
    d = abs(float(k) - 1.0)
    if d < 1e-6:
        return "1"
    return f"{k:.7f}" if d < 1e-4 else (f"{k:.5f}" if d < 1e-2 else f"{k:.3f}")


def write_new(path: str | Path, text: str, *, force: bool = False) -> Path:
    """Write ``text`` to ``path`` unless it exists (then ``force`` is required)."""
    from ftsizing.io.errors import InputError

    path = Path(path)
    if path.exists() and not force:
        raise InputError("exists already; choose another name or pass --force", source=str(path))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


class ResultTable(Sequence):
    """A list of row dictionaries with a header of metadata.

    Parameters
    ----------
    rows : list of dict
        One dictionary per row; values are numbers, strings, lists or dicts.
    meta : dict
        Fields written at the top of the JSON document (scenario, rho_ref, ...).
    columns : list of (key, title, format)
        What :meth:`format` prints.
    """

    def __init__(self, rows, meta=None, columns=None):
        self.rows = list(rows)
        self.meta = dict(meta or {})
        self.columns = columns or [(k, k, "{}") for k in (self.rows[0] if self.rows else {})]

    def __getitem__(self, i):
        return self.rows[i]

    def __len__(self):
        return len(self.rows)

    def to_dict(self) -> dict:
        return to_jsonable({**self.meta, "rows": self.rows})

    def to_json(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """JSON text; written to ``path`` when given (never over an existing file without force)."""
        text = json.dumps(self.to_dict(), indent=2, ensure_ascii=False) + "\n"
        if path is not None:
            write_new(path, text, force=force)
        return text

    def to_csv(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """CSV text of the rows (lists joined by ';', dicts flattened as key=value)."""
        keys = []
        for row in self.rows:
            keys.extend(k for k in row if k not in keys)
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n")
        writer.writeheader()
        for row in self.rows:
            writer.writerow({k: _cell(row.get(k)) for k in keys})
        text = buf.getvalue()
        if path is not None:
            write_new(path, text, force=force)
        return text

    def format(self) -> str:
        """A fixed-width text table of the configured columns."""
        head = [title for _, title, _ in self.columns]
        body = [[_fmt(row.get(key), fmt) for key, _, fmt in self.columns] for row in self.rows]
        widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h) for i, h in enumerate(head)]
        line = "  ".join(h.ljust(w) for h, w in zip(head, widths))
        rule = "  ".join("-" * w for w in widths)
        rows = ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in body]
        return "\n".join([line, rule, *rows])

    def __str__(self) -> str:
        return self.format()


def _fmt(value, fmt: str) -> str:
    if value is None:
        return "-"
    if isinstance(value, (list, tuple)):
        return " ".join(str(v) for v in value)
    if isinstance(value, bool):
        return "yes" if value else "no"
    try:
        return fmt.format(value)
    except (ValueError, TypeError):
        return str(value)


def _cell(value):
    value = to_jsonable(value)
    if isinstance(value, list):
        return ";".join(str(v) for v in value)
    if isinstance(value, dict):
        return ";".join(f"{k}={v}" for k, v in value.items())
    return value
