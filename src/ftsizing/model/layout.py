"""Effector families: how a vehicle's effectors map onto FAST-OAD variable names.

A family groups effectors that are sized and named together (the two ailerons
are ``data:geometry:wing:aileron:*`` arrays of two). :data:`FAMILIES` fixes the
FAST-OAD prefixes; a scenario's ``mdao.families`` says which effectors belong
to which family (:func:`build_layout` builds the :class:`Layout` when the
scenario loads).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.vehicle import Vehicle

__all__ = ["FAMILIES", "Family", "Layout", "build_layout", "column"]

#: family -> (kind, FAST-OAD prefix of its effectors, prefix of the parent / propulsion
#: system, prefix of the rotor geometry). Names follow FAST-OAD's ``data:`` tree.
FAMILIES: dict[str, tuple[str, str, str, str | None]] = {
    "aileron": ("surface", "data:geometry:wing:aileron", "data:geometry:wing", None),
    "elevator": ("surface", "data:geometry:horizontal_tail:elevator",
                 "data:geometry:horizontal_tail", None),
    "rudder": ("surface", "data:geometry:vertical_tail:rudder", "data:geometry:vertical_tail", None),
    "forward_rotor": ("rotor", "data:propulsion:forward:rotor", "data:propulsion:forward",
                      "data:geometry:forward:rotor"),
    "vtol_rotor": ("rotor", "data:propulsion:vtol:rotor", "data:propulsion:vtol",
                   "data:geometry:vtol:rotor"),
}
_PARENT_AREA_KEY = {"data:geometry:wing": "wing", "data:geometry:horizontal_tail": "horizontal_tail",
                    "data:geometry:vertical_tail": "vertical_tail"}


@dataclass(frozen=True)
class Family:
    """Effectors sized together and named together in FAST-OAD.

    Attributes
    ----------
    name : str
        Key of :data:`FAMILIES` (``aileron``, ``vtol_rotor``, ...).
    kind : {'surface', 'rotor'}
    prefix : str
        FAST-OAD prefix of the effectors' variables (``data:propulsion:vtol:rotor``).
    parent : str
        Surfaces: the lifting surface carrying them; rotors: the propulsion system.
    geometry : str or None
        Rotors with positions: prefix of the position variables.
    columns : tuple of int
        Effector columns of the vehicle, in family order.
    pattern_x, pattern_y : ndarray
        Rotors: positions of the initial layout divided by the family's arm, so that
        position = arm · pattern (signs and relative spacing kept).
    """

    name: str
    kind: str
    prefix: str
    parent: str
    geometry: str | None
    columns: tuple[int, ...]
    pattern_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pattern_y: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def size(self) -> int:
        return len(self.columns)

    @property
    def has_position(self) -> bool:
        return self.kind == "rotor" and bool(np.any(self.pattern_x) or np.any(self.pattern_y))

    # FAST-OAD names --------------------------------------------------------
    @property
    def spec_name(self) -> str:
        """Sized specification (K_max applied): area or max thrust."""
        return f"{self.prefix}:{'area' if self.kind == 'surface' else 'max_thrust'}"

    @property
    def initial_spec_name(self) -> str:
        """Initial specification (normal operations, K = 1)."""
        return f"{self.prefix}:{'initial_area' if self.kind == 'surface' else 'initial_max_thrust'}"

    @property
    def spec_units(self) -> str:
        return "m**2" if self.kind == "surface" else "N"

    @property
    def ratio_name(self) -> str:
        """Surfaces: area of one surface over its parent's area; rotors: thrust-to-weight."""
        return f"{self.prefix}:area_ratio" if self.kind == "surface" else f"{self.parent}:thrust_to_weight"

    @property
    def parent_area_name(self) -> str:
        return f"{self.parent}:area"

    def arm_name(self, axis: str) -> str:
        return f"{self.geometry}:{axis}_arm"

    def position_name(self, axis: str) -> str:
        return f"{self.geometry}:{axis}"

    @property
    def mass_name(self) -> str:
        if self.kind == "surface":
            return f"data:weight:flight_controls:{self.name}:mass"
        return f"data:weight:{self.parent.removeprefix('data:')}:rotor:mass"


@dataclass(frozen=True)
class Layout:
    """How a vehicle's effectors map onto FAST-OAD families."""

    vehicle: Vehicle
    families: tuple[Family, ...]

    @property
    def m(self) -> int:
        return self.vehicle.m

    def gather(self, values: dict[str, np.ndarray], name_of) -> np.ndarray:
        """Per-effector vector from per-family arrays ``values[name_of(family)]``."""
        out = np.zeros(self.m)
        for f in self.families:
            out[list(f.columns)] = np.asarray(values[name_of(f)], dtype=float).reshape(f.size)
        return out

    def scatter(self, vector: np.ndarray) -> dict[str, np.ndarray]:
        """Per-family slices of a per-effector vector, keyed by family name."""
        return {f.name: np.asarray(vector)[list(f.columns)] for f in self.families}

    @property
    def surfaces(self) -> tuple[Family, ...]:
        return tuple(f for f in self.families if f.kind == "surface")

    @property
    def rotors(self) -> tuple[Family, ...]:
        return tuple(f for f in self.families if f.kind == "rotor")


def column(vehicle: Vehicle, name: str, source, field: str) -> int:
    """``vehicle.index(name)``, an unknown name reported in ``source`` at ``field``."""
    try:
        return vehicle.index(name)
    except InputError as exc:
        raise InputError(exc.reason, source=source, field=field) from None


def build_layout(vehicle: Vehicle, families: dict[str, list[str]], src=None) -> Layout:
    """The :class:`Layout` of a scenario's ``mdao.families`` on ``vehicle``.

    Every effector must belong to exactly one family of its kind; errors name
    ``mdao.families.<family>`` in ``src``.
    """
    seen: dict[str, str] = {}
    out = []
    for fname, names in families.items():
        kind, prefix, parent, geometry = FAMILIES[fname]
        cols = []
        for n in names:
            column(vehicle, n, src, f"mdao.families.{fname}")
            if n in seen:
                raise InputError(f"effector {n!r} is in both {seen[n]} and {fname}",
                                 source=src, field=f"mdao.families.{fname}")
            e = vehicle.effector(n)
            if e.kind != kind:
                raise InputError(f"{n!r} is a {e.kind}; family {fname} holds {kind}s",
                                 source=src, field=f"mdao.families.{fname}")
            seen[n] = fname
            cols.append(vehicle.index(n))
        px, py = _patterns(vehicle, cols) if kind == "rotor" else (np.zeros(0), np.zeros(0))
        out.append(Family(fname, kind, prefix, parent, geometry, tuple(cols), px, py))
    missing = [n for n in vehicle.names if n not in seen]
    if missing:
        raise InputError(f"effectors {missing} belong to no family; every effector must be sized",
                         source=src, field="mdao.families")
    return Layout(vehicle, tuple(out))


def _patterns(vehicle: Vehicle, cols: list[int]) -> tuple[np.ndarray, np.ndarray]:
    x = np.array([float(vehicle.effectors[i].basis.get("x_m", 0.0)) for i in cols])
    y = np.array([float(vehicle.effectors[i].basis.get("y_m", 0.0)) for i in cols])
    px = x / np.abs(x).max() if np.any(x) else np.zeros_like(x)
    py = y / np.abs(y).max() if np.any(y) else np.zeros_like(y)
    return px, py
