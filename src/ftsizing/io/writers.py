"""Writers of the output files: one value per CSV cell, headers from the documented columns.

:func:`csv_text` builds a CSV file from rows and the :class:`~ftsizing.io.schema_types.Column`
list of its kind (:data:`ftsizing.io.output_schemas.CSV_COLUMNS`): a dict-valued field
(K, δ0', K_authority) becomes one named column per effector, a list of names one
space-separated cell, ``None`` an empty cell. :func:`json_text` writes a JSON document
(NaN and infinities as ``null``). A new column is one more :class:`Column` in the
kind's list and one more field in the rows.
"""

from __future__ import annotations

import json
from pathlib import Path

from ftsizing.io.results import csv_text, to_jsonable, write_new

__all__ = ["SI_UNIT_OF", "csv_text", "effector_si_units", "json_text", "write_csv", "write_json"]

#: The SI unit of an effector input, by the unit its model file uses.
SI_UNIT_OF = {"deg": "rad", "rad": "rad", "rpm": "rad/s", "N": "N", "-": "1"}


def effector_si_units(vehicle) -> dict:
    """``{effector: SI unit of its input}`` of a vehicle (rad, rad/s, N, 1)."""
    effs = getattr(vehicle, "effectors", None) or ()
    return {e.name: SI_UNIT_OF.get(getattr(e, "unit", "-"), getattr(e, "unit", "1")) for e in effs}


def write_csv(path, columns, rows, *, force: bool = False, **kwargs) -> str:
    """:func:`csv_text`, written to ``path`` when given (never over a file without ``force``)."""
    text = csv_text(columns, rows, **kwargs)
    if path is not None:
        write_new(Path(path), text, force=force)
    return text


def json_text(doc) -> str:
    """A JSON document: indented, UTF-8, non-finite numbers as null."""
    return json.dumps(to_jsonable(doc), indent=2, ensure_ascii=False) + "\n"


def write_json(path, doc, *, force: bool = False) -> str:
    text = json_text(doc)
    if path is not None:
        write_new(Path(path), text, force=force)
    return text
