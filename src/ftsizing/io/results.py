"""Tables of results that can be printed, and written as JSON and CSV."""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

__all__ = ["ResultTable", "csv_text", "format_k", "to_jsonable", "write_new"]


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


def json_text(doc) -> str:
    """A JSON document as every output file holds it: indented, UTF-8, non-finite numbers
    as null (:func:`to_jsonable`), a final newline."""
    return json.dumps(to_jsonable(doc), indent=2, ensure_ascii=False) + "\n"


def text_out(text: str, path: str | Path | None = None, *, force: bool = False) -> str:
    """``text``, also written to ``path`` when given (:func:`write_new`: never over a file
    without ``force``)."""
    if path is not None:
        write_new(path, text, force=force)
    return text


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

    def __init__(
        self, rows, meta=None, columns=None, *, csv_columns=None, effectors=None, effector_units=None
    ):
        self.rows = list(rows)
        self.meta = dict(meta or {})
        self.columns = columns or [(k, k, "{}") for k in (self.rows[0] if self.rows else {})]
        self.csv_columns = csv_columns
        self.effectors = effectors
        self.effector_units = effector_units

    def __getitem__(self, i):
        return self.rows[i]

    def __len__(self):
        return len(self.rows)

    def to_dict(self) -> dict:
        return to_jsonable({**self.meta, "rows": self.rows})

    def to_json(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """JSON text; written to ``path`` when given (never over an existing file without force)."""
        return text_out(json_text(self.to_dict()), path, force=force)

    def to_csv(self, path: str | Path | None = None, *, force: bool = False) -> str:
        """CSV text of the rows, one value per cell (:func:`csv_text` with ``csv_columns``).

        Without ``csv_columns`` every field is a column and a dict-valued field one
        column per key (``<field>_<key>``). Written to ``path`` when given.
        """
        return text_out(
            csv_text(
                self.csv_columns or _plain_columns(self.rows),
                self.rows,
                effectors=self.effectors,
                effector_units=self.effector_units,
            ),
            path,
            force=force,
        )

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


class _Field:
    """A column of :func:`_plain_columns` (the interface of ``schema_types.Column``)."""

    def __init__(self, key: str, per: bool):
        self.key, self.header, self.optional = key, key, False
        self.per = "effector" if per else None

    def headers(self, effectors=(), effector_units=None):
        return [f"{self.key}_{n}" for n in effectors] if self.per else [self.key]


def _plain_columns(rows) -> list:
    keys: dict = {}
    for row in rows:
        for k, v in row.items():
            keys[k] = keys.get(k, False) or isinstance(v, dict)
    return [_Field(k, per) for k, per in keys.items()]


def _effectors(rows, columns) -> list[str]:
    """Effector names in order of first appearance over the per-effector fields of the rows."""
    out: dict = {}
    for row in rows:
        for c in columns:
            if c.per == "effector" and isinstance(row.get(c.key), dict):
                out.update(dict.fromkeys(row[c.key]))
    return list(out)


def _value(value):
    value = to_jsonable(value)
    if isinstance(value, list):
        return " ".join(str(v) for v in value)
    if isinstance(value, dict):
        raise TypeError("a dict in a CSV cell: give the column per='effector'")
    return "" if value is None else value


def csv_text(columns, rows, *, effectors=None, effector_units=None) -> str:
    """CSV text of ``rows`` with the headers of ``columns`` (a kind's Column list).

    Parameters
    ----------
    columns : sequence of Column
    rows : list of dict
    effectors : list of str, optional
        Order of the per-effector columns (default: as they appear in the rows).
    effector_units : dict, optional
        SI unit per effector, for ``{unit}`` in headers (default: dimensionless).
    """
    rows = list(rows)
    effectors = list(effectors) if effectors is not None else _effectors(rows, columns)
    header, getters = [], []
    for c in columns:
        if c.optional and not any(c.key in r for r in rows):
            continue
        heads = c.headers(effectors, effector_units)
        header += heads
        if c.per == "effector":
            getters += [(c.key, n) for n in effectors]
        else:
            getters.append((c.key, None))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        cells = []
        for key, name in getters:
            v = row.get(key)
            cells.append(
                _value(v.get(name) if isinstance(v, dict) else None) if name is not None else _value(v)
            )
        writer.writerow(cells)
    return buf.getvalue()
