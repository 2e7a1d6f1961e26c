"""The one unit table: the units ftsizing reads in files, their quantity, and SI.

Files give quantities in the units people use (a design input in ``cm**2``, a
limit in ``deg``, a speed in ``rpm``); ftsizing computes in SI and hands OpenMDAO
SI units. Every conversion reads this module:

* :data:`UNITS`: a unit a file may give -> (quantity, factor to SI);
* :data:`SI_UNITS`: a quantity -> its SI unit as OpenMDAO writes it (None:
  dimensionless);
* :data:`EFFECTOR_SI_UNITS`: an effector's input unit -> the SI unit of its
  trimmed input (what ``effector_units`` reports);
* :data:`EFFECTOR_UNIT_WORDS`: how an effector's input unit reads in a message;
* :data:`AXIS_UNITS`: an axis of the effort (X Y Z L M N) -> its unit;
* :data:`CSV_SUFFIX`: a unit -> the suffix of a CSV header (``m/s`` -> ``m_s``).
"""

from __future__ import annotations

import math

__all__ = [
    "ACCELERATION_UNITS",
    "AXIS_UNITS",
    "CSV_SUFFIX",
    "EFFECTOR_SI_UNITS",
    "EFFECTOR_UNIT_WORDS",
    "SI_UNITS",
    "UNITS",
    "factor_to_si",
    "si_units",
]

#: unit -> (quantity, factor to SI). Dimensionless inputs take ``-`` or no unit.
UNITS: dict[str, tuple[str, float]] = {
    "m": ("length", 1.0),
    "cm": ("length", 1e-2),
    "mm": ("length", 1e-3),
    "in": ("length", 0.0254),
    "ft": ("length", 0.3048),
    "m**2": ("area", 1.0),
    "cm**2": ("area", 1e-4),
    "dm**2": ("area", 1e-2),
    "kg": ("mass", 1.0),
    "g": ("mass", 1e-3),
    "N": ("force", 1.0),
    "N*m": ("torque", 1.0),
    "kg*m**2": ("inertia", 1.0),
    "rad": ("angle", 1.0),
    "deg": ("angle", math.pi / 180.0),
    "m/s": ("speed", 1.0),
    "km/h": ("speed", 1.0 / 3.6),
    "m/s**2": ("acceleration", 1.0),
    "kg/m**3": ("density", 1.0),
    "-": ("dimensionless", 1.0),
}

#: quantity -> its SI unit as OpenMDAO writes it (None: dimensionless).
SI_UNITS: dict[str, str | None] = {
    "length": "m",
    "area": "m**2",
    "mass": "kg",
    "force": "N",
    "torque": "N*m",
    "inertia": "kg*m**2",
    "angle": "rad",
    "speed": "m/s",
    "acceleration": "m/s**2",
    "density": "kg/m**3",
    "dimensionless": None,
}

#: An effector's input unit in a model file -> the SI unit of its input once loaded.
EFFECTOR_SI_UNITS = {"deg": "rad", "rad": "rad", "rpm": "rad/s", "N": "N", "-": "1"}

#: How an effector's input unit reads in a message ("limits are thrusts in N").
EFFECTOR_UNIT_WORDS = {"-": "a dimensionless setting", "N": "thrusts in N", "rpm": "speeds in rpm"}

#: Axis of the effort -> its unit (forces on X Y Z, moments on L M N).
AXIS_UNITS = {"X": "N", "Y": "N", "Z": "N", "L": "N·m", "M": "N·m", "N": "N·m"}
#: An axis of the effort -> the unit of the acceleration it gives (required sets).
ACCELERATION_UNITS = {"X": "m/s²", "Y": "m/s²", "Z": "m/s²", "L": "rad/s²", "M": "rad/s²", "N": "rad/s²"}

#: A unit -> the suffix of a CSV header (``_<suffix>``); dimensionless quantities take none.
CSV_SUFFIX = {
    "1": "",
    "": "",
    None: "",
    "SI": "SI",
    "kg": "kg",
    "s": "s",
    "m": "m",
    "m/s": "m_s",
    "rad": "rad",
    "rad/s": "rad_s",
    "N": "N",
    "N·m": "Nm",
    "m**2": "m2",
    "kg/m**2": "kg_m2",
}


def si_units(quantity: str) -> str | None:
    """The SI unit OpenMDAO takes for ``quantity`` (``area`` -> ``m**2``)."""
    return SI_UNITS[quantity]


def factor_to_si(unit: str, quantity: str | None = None) -> float:
    """The factor that takes a value in ``unit`` to SI.

    Parameters
    ----------
    unit : str
        A key of :data:`UNITS`.
    quantity : str, optional
        The quantity ``unit`` must measure.

    Raises
    ------
    KeyError
        ``unit`` is unknown.
    ValueError
        ``unit`` measures another quantity than ``quantity``.
    """
    kind, factor = UNITS[unit]
    if quantity is not None and kind != quantity:
        raise ValueError(f"units {unit!r} measure a {kind}, not a {quantity}")
    return factor
