"""Effector groups: how a vehicle's effectors map onto FAST-OAD variable names.

An effector group is the set of effectors that are sized and named together (the two ailerons
are ``data:geometry:wing:aileron:*`` arrays of two). :data:`EFFECTOR_GROUPS` fixes the
FAST-OAD prefixes; a scenario's ``mdao.effector_groups`` says which effectors belong
to which effector group (:func:`build_layout` builds the :class:`Layout` when the
scenario loads).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.io.variables import (
    ARMS_LENGTH,
    EFFECTOR_GROUPS,
    FLIGHT_CONTROLS_WEIGHT,
    LIFTING_SURFACE_OF,
    PARENT_AREA,
    RADIAL_GROUPS,
    WEIGHT,
)
from ftsizing.model.physics.rotor import rotor_polar_position
from ftsizing.model.vehicle import Vehicle

__all__ = [
    "ARM_LENGTH",
    "EFFECTOR_GROUPS",
    "RADIAL_GROUPS",
    "EffectorGroup",
    "Layout",
    "build_layout",
    "column",
    "infer_effector_groups",
    "rotor_position",
]

#: The arm length of a radial effector group: every rotor at arm · (its radius / the largest radius).
ARM_LENGTH = ARMS_LENGTH
#: The lifting surface a surface effector group's parent prefix names.
PARENT_AREA_KEY = LIFTING_SURFACE_OF


@dataclass(frozen=True)
class EffectorGroup:
    """Effectors sized together and named together in FAST-OAD.

    Attributes
    ----------
    name : str
        Key of :data:`EFFECTOR_GROUPS` (``aileron``, ``vtol_rotor``, ...).
    kind : {'surface', 'rotor'}
    prefix : str
        FAST-OAD prefix of the effectors' variables (``data:propulsion:vtol:rotor``).
    parent : str
        Surfaces: the lifting surface carrying them; rotors: the propulsion system.
    geometry : str or None
        Rotors with positions: prefix of the position variables.
    columns : tuple of int
        Effector columns of the vehicle, in effector group order.
    pattern_x, pattern_y : ndarray
        Rotors: positions of the initial layout divided by the effector group's arm, so that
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
    radial: bool = False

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
        """Surfaces: the area of the lifting surface carrying them (FAST-UAV's ``:surface``)."""
        return PARENT_AREA[self.parent]

    def arm_name(self, axis: str) -> str:
        """The arm that scales the ``axis`` coordinates (radial effector groups: the arm length)."""
        return ARM_LENGTH if self.radial else f"{self.geometry}:{axis}_arm"

    @property
    def arm_names(self) -> tuple[str, ...]:
        """The distinct arm variables (one for a radial effector group, x and y otherwise)."""
        return tuple(dict.fromkeys(self.arm_name(a) for a in ("x", "y"))) if self.has_position else ()

    def position_name(self, axis: str) -> str:
        return f"{self.geometry}:{axis}"

    @property
    def mass_name(self) -> str:
        if self.kind == "surface":
            return f"{FLIGHT_CONTROLS_WEIGHT}:{self.name}:mass"
        return f"{WEIGHT}:{self.parent.removeprefix('data:')}:rotor:mass"


@dataclass(frozen=True)
class Layout:
    """How a vehicle's effectors map onto FAST-OAD effector groups."""

    vehicle: Vehicle
    groups: tuple[EffectorGroup, ...]

    @property
    def m(self) -> int:
        return self.vehicle.m

    def gather(self, values: dict[str, np.ndarray], name_of) -> np.ndarray:
        """Per-effector vector from per-group arrays ``values[name_of(group)]``."""
        out = np.zeros(self.m)
        for f in self.groups:
            out[list(f.columns)] = np.asarray(values[name_of(f)], dtype=float).reshape(f.size)
        return out

    def scatter(self, vector: np.ndarray) -> dict[str, np.ndarray]:
        """Per-group slices of a per-effector vector, keyed by effector group name."""
        return {f.name: np.asarray(vector)[list(f.columns)] for f in self.groups}

    @property
    def surfaces(self) -> tuple[EffectorGroup, ...]:
        return tuple(f for f in self.groups if f.kind == "surface")

    @property
    def rotors(self) -> tuple[EffectorGroup, ...]:
        return tuple(f for f in self.groups if f.kind == "rotor")


def column(vehicle: Vehicle, name: str, source, field: str) -> int:
    """``vehicle.index(name)``, an unknown name reported in ``source`` at ``field``."""
    try:
        return vehicle.index(name)
    except InputError as exc:
        raise InputError(exc.reason, source=source, field=field) from None


def build_layout(vehicle: Vehicle, groups: dict[str, list[str]], src=None) -> Layout:
    """The :class:`Layout` of a scenario's ``mdao.effector_groups`` on ``vehicle``.

    Every effector must belong to exactly one effector group of its kind; errors name
    ``mdao.effector_groups.<group>`` in ``src``.
    """
    seen: dict[str, str] = {}
    out = []
    for fname, names in groups.items():
        kind, prefix, parent, geometry = EFFECTOR_GROUPS[fname]
        cols = []
        for n in names:
            column(vehicle, n, src, f"mdao.effector_groups.{fname}")
            if n in seen:
                raise InputError(
                    f"effector {n!r} is listed twice in {fname}"
                    if seen[n] == fname
                    else f"effector {n!r} is in both {seen[n]} and {fname}",
                    source=src,
                    field=f"mdao.effector_groups.{fname}",
                )
            e = vehicle.effector(n)
            if e.kind != kind:
                raise InputError(
                    f"{n!r} is a {e.kind}; effector group {fname} holds {kind}s",
                    source=src,
                    field=f"mdao.effector_groups.{fname}",
                )
            seen[n] = fname
            cols.append(vehicle.index(n))
        radial = fname in RADIAL_GROUPS
        px, py = _patterns(vehicle, cols, radial, src) if kind == "rotor" else (np.zeros(0), np.zeros(0))
        out.append(EffectorGroup(fname, kind, prefix, parent, geometry, tuple(cols), px, py, radial))
    missing = [n for n in vehicle.names if n not in seen]
    if missing:
        raise InputError(
            f"effectors {missing} belong to no effector group; every effector must be sized",
            source=src,
            field="mdao.effector_groups",
        )
    return Layout(vehicle, tuple(out))


#: The effector group of a configuration's rotor role (the multirotor effector group's rotors are radial).
_ROLE_GROUP = {"forward": "forward_rotor", "vtol": "vtol_rotor"}


def infer_effector_groups(vehicle: Vehicle, src=None) -> dict[str, list[str]]:
    """``mdao.effector_groups`` of a configuration model: surfaces by type, rotors by role.

    A multirotor configuration's rotors form ``multirotor_rotor`` (one arm length);
    a quadplane's lift rotors ``vtol_rotor`` and its pushers ``forward_rotor``.

    Raises
    ------
    InputError
        At ``mdao.effector_groups``: the vehicle is not a configuration model, whose effectors
        say their type or role.
    """
    design = getattr(vehicle, "design", None)
    if design is None:
        raise InputError(
            "expected mdao.effector_groups (which effectors are sized together): the vehicle "
            "is not a configuration model, whose effector groups could be inferred",
            source=src,
            field="mdao.effector_groups",
        )
    out: dict[str, list[str]] = {}
    for e in vehicle.effectors:
        if e.kind == "surface":
            name = e.basis["type"]
        else:
            name = "multirotor_rotor" if design.family == "multirotor" else _ROLE_GROUP[e.basis["role"]]
        out.setdefault(name, []).append(e.name)
    return out


def rotor_position(effector, source=None) -> tuple[float, float]:
    """A rotor's (x, y) in body axes, m, from its ``basis`` (0, 0 when none is given).

    The basis gives either ``x_m``/``y_m`` or ``arm_m``/``azimuth_deg``; the azimuth is
    measured from the nose (+x) towards the right (+y), i.e. clockwise seen from above
    (a positive rotation about the body z axis, which points down):

        x = arm · cos(azimuth),   y = arm · sin(azimuth)

    (:func:`ftsizing.model.physics.rotor_polar_position`, Du et al.'s JGCD 2015
    convention).
    """
    b = effector.basis
    polar = ("arm_m" in b) or ("azimuth_deg" in b)
    if polar and ("x_m" in b or "y_m" in b):
        raise InputError(
            f"{effector.name}: give the rotor's position as x_m/y_m or as arm_m/azimuth_deg, not both",
            source=source,
            field=f"effectors.{effector.name}.basis",
        )
    if not polar:
        return float(b.get("x_m", 0.0)), float(b.get("y_m", 0.0))
    try:
        arm, az = float(b["arm_m"]), math.radians(float(b["azimuth_deg"]))
    except (KeyError, TypeError, ValueError):
        raise InputError(
            f"{effector.name}: expected numbers arm_m (m, >= 0) and azimuth_deg "
            f"(deg from the nose towards the right), got {b}",
            source=source,
            field=f"effectors.{effector.name}.basis",
        ) from None
    if not (arm >= 0 and math.isfinite(arm) and math.isfinite(az)):
        raise InputError(
            f"{effector.name}: expected a finite arm_m >= 0, got {arm}",
            source=source,
            field=f"effectors.{effector.name}.basis.arm_m",
        )
    return rotor_polar_position(arm, az)


def _patterns(
    vehicle: Vehicle, cols: list[int], radial: bool = False, src=None
) -> tuple[np.ndarray, np.ndarray]:
    """Positions over the effector group's arm(s): per axis (x/|x|max, y/|y|max), or over the radius."""
    pos = np.array([rotor_position(vehicle.effectors[i], src) for i in cols], dtype=float)
    x, y = (pos[:, 0], pos[:, 1]) if pos.size else (np.zeros(0), np.zeros(0))
    if radial:
        r = np.hypot(x, y).max() if x.size else 0.0
        return (x / r, y / r) if r > 0 else (np.zeros_like(x), np.zeros_like(y))
    px = x / np.abs(x).max() if np.any(x) else np.zeros_like(x)
    py = y / np.abs(y).max() if np.any(y) else np.zeros_like(y)
    return px, py
