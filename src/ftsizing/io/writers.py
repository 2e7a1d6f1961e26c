"""Writers of the output files: one value per CSV cell, headers from the documented columns.

:func:`csv_text` builds a CSV file from rows and the :class:`~ftsizing.io.schema_types.Column`
list of its kind (:data:`ftsizing.io.output_schemas.CSV_COLUMNS`): a dict-valued field
(K, δ0', K_authority) becomes one named column per effector, a list of names one
space-separated cell, ``None`` an empty cell; :func:`~ftsizing.io.results.json_text`
writes a JSON document (NaN and infinities as ``null``). A new column is one more
:class:`Column` in the kind's list and one more field in the rows.
"""

from __future__ import annotations

from ftsizing.io.results import csv_text
from ftsizing.io.units import EFFECTOR_SI_UNITS

__all__ = ["SI_UNIT_OF", "csv_text", "effector_si_units"]

#: The SI unit of an effector input, by the unit its model file uses (the one unit table).
SI_UNIT_OF = EFFECTOR_SI_UNITS


def effector_si_units(vehicle) -> dict:
    """``{effector: SI unit of its input}`` of a vehicle (rad, rad/s, N, 1)."""
    effs = getattr(vehicle, "effectors", None) or ()
    return {e.name: SI_UNIT_OF.get(getattr(e, "unit", "-"), getattr(e, "unit", "1")) for e in effs}
