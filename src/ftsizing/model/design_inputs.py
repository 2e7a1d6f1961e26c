"""The file schema of a configuration model: FAST-OAD ``data:`` inputs with units.

A model file with a top-level ``configuration:`` (``multirotor``, ``quadplane``,
``fixed_wing``) is a design, not a derivative table::

    configuration: quadplane
    name: fastuav_hybrid
    inputs:
      data:weight:mtow: {value: 15.0, units: kg}
      data:geometry:wing:surface: {value: 1.201, units: m**2}
      data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true}
    surfaces:
      - {name: rho1, type: aileron, side: right, limits_deg: [-25, 25]}
    rotors:
      - {name: tau1, role: vtol, x_m: 0.5, y_m: -0.318, spin: 1}
      - {name: tau_p, role: forward, spin: 1}
    conditions:
      - {name: cruise, speed_m_s: 16}       # the first is the default
      - {name: hover, speed_m_s: 0}

A tailless design leaves the tails' inputs out; ``lifting_surfaces:`` tilts the
wing or the tail (a V-tail: ``{horizontal_tail: {dihedral_deg: 40}}``) or makes
the fin twin fins, and each surface's ``type`` picks the lifting surface that
carries it (docs/layouts.md).

Input names are FAST-UAV's where it has them (``data:geometry:wing:surface``,
``data:geometry:tail:horizontal:arm``, ``data:aerodynamics:CDi:e``,
``data:propulsion:multirotor:propeller:thrust:takeoff``...) and ftsizing's for
what it lacks (control-surface chord and span ratios, spin, inertia, air
density): :data:`VARIABLES` (from :mod:`ftsizing.io.variables`) lists them all.
Units are converted here with the one unit table (:data:`ftsizing.io.units.UNITS`);
an unknown unit, an unknown name or a unit of the wrong kind is an
:class:`~ftsizing.io.errors.InputError` naming the field.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel
from ftsizing.io.units import UNITS
from ftsizing.io.variables import (
    DESIGN_DEFAULTS,
    DESIGN_INPUTS,
    ENVIRONMENT,
    HORIZONTAL_TAIL,
    TAIL_EFFICIENCY,
    VERTICAL_TAIL,
)
from ftsizing.model.aero.geometry import GeometrySpec
from ftsizing.model.conditions import ConditionSpec
from ftsizing.model.domains import check_value
from ftsizing.model.effector_dynamics import EffectorDynamicsSpec
from ftsizing.model.lifting_surfaces import SURFACE_PANEL

__all__ = ["FAMILIES", "UNITS", "VARIABLES", "ConfigurationSpec", "si_inputs"]

FAMILIES = ("multirotor", "quadplane", "fixed_wing")

#: The inputs a configuration model reads: name -> (quantity, description)
#: (:data:`ftsizing.io.variables.DESIGN_INPUTS`).
VARIABLES = DESIGN_INPUTS
#: Defaults of optional inputs (reported as assumed when the file leaves them out).
DEFAULTS = DESIGN_DEFAULTS
_HT, _VT = HORIZONTAL_TAIL, VERTICAL_TAIL


class _Quantity(StrictModel):
    """One input: ``{value: 1.2, units: m**2}``; ``assumed: true`` marks a value not from the source."""

    value: float
    units: str | None = Field(None, description=f"one of {', '.join(UNITS)}; none or - if dimensionless")
    assumed: bool = Field(False, description="the value is an assumption, not from the design's source")
    note: str = ""


#: The spin convention of eq 36's ω, with its viewpoint (the sign the rotor column gives).
SPIN_DESCRIPTION = (
    "eq 36's ω, +1 or -1: +1 makes the reactive torque on the airframe positive, yawing the "
    "nose right (+N) for a lift rotor and rolling the right wing down (+L) for a forward "
    "rotor; such a lift rotor turns counter-clockwise seen from above (clockwise seen from "
    "below), such a forward rotor counter-clockwise seen from behind; -1 the other way"
)


class _Rotor(StrictModel):
    """A rotor: a lift rotor (``vtol``, thrust along -Z) or a forward propeller (``forward``, +X).

    Position: ``x_m`` and ``y_m`` (body axes, m), or ``azimuth_deg`` from the nose toward the
    right wing with ``arm_m`` (default: ``data:geometry:arms:length``).
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    label: str = ""
    role: Literal["vtol", "forward"] = "vtol"
    x_m: float | None = None
    y_m: float | None = None
    azimuth_deg: float | None = None
    arm_m: float | None = Field(None, gt=0)
    spin: Literal[1, -1] = Field(description=SPIN_DESCRIPTION)
    dynamics: EffectorDynamicsSpec | None = Field(
        None, description="rate limit (1/s), lag or spin-up/down and delay (ftsizing.model.effector_dynamics)"
    )

    @model_validator(mode="after")
    def _position(self):
        xy = self.x_m is not None or self.y_m is not None
        if xy and self.azimuth_deg is not None:
            raise ValueError("give x_m/y_m or azimuth_deg (with arm_m), not both")
        if self.arm_m is not None and self.azimuth_deg is None:
            raise ValueError("arm_m goes with azimuth_deg")
        return self


class _Surface(StrictModel):
    """A control surface on a lifting surface; its chord and span ratios are inputs of its
    type on that surface (``data:geometry:wing:elevon:chord_ratio``, ...).

    The type picks the lifting surface (aileron, elevon, flaperon: the wing; elevator,
    ruddervator: the horizontal tail; rudder: the fin); the column is what that
    surface's geometry gives.
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    label: str = ""
    type: Literal[tuple(SURFACE_PANEL)] = Field(
        description="aileron, elevon, flaperon (wing); elevator, ruddervator (horizontal tail); rudder (fin)"
    )
    side: Literal["right", "left", "both"] = Field(
        "both",
        description="wing surfaces: right or left; tail surfaces: a half-tail or both halves; "
        "rudder: both (one fin, or twin fins together) or the right or left fin",
    )
    limits_deg: tuple[float, float] = (-25.0, 25.0)
    partner: str | None = Field(None, description="default: the other side's surface of the same type")
    dynamics: EffectorDynamicsSpec | None = Field(
        None, description="rate limit (deg/s), lag and delay (ftsizing.model.effector_dynamics)"
    )

    @model_validator(mode="after")
    def _side(self):
        if self.dynamics is not None and self.dynamics.spin_up_s is not None:
            raise FieldError("dynamics.spin_up_s", "spin_up_s and spin_down_s are for rotors")
        lo, hi = self.limits_deg
        if not lo < 0 < hi:
            raise ValueError(f"limits_deg: expected lower < 0 < upper, got [{lo}, {hi}]")
        if SURFACE_PANEL[self.type] == "wing" and self.side == "both":
            raise ValueError(f"an {self.type} is on the right or the left wing: give side")
        return self


class _LiftingSurface(StrictModel):
    """How a lifting surface is laid out, beyond its inputs' sizes: its tilt, its fins."""

    dihedral_deg: float = Field(
        0.0,
        gt=-90.0,
        lt=90.0,
        description="wing, horizontal tail: the panels' dihedral (a V-tail: 30 to 50 deg)",
    )
    fins: Literal[1, 2] = Field(1, description="vertical tail: one fin on the plane of symmetry or twin fins")
    fin_spacing_m: float | None = Field(
        None, gt=0.0, description="twin fins: distance between them (each of the tail's area)"
    )


class ConfigurationSpec(StrictModel):
    """A configuration model file (``models/*.yaml`` with ``configuration:``): a design."""

    configuration: Literal[FAMILIES] = Field(description="multirotor, quadplane or fixed_wing")
    name: str
    description: str = ""
    source: str = ""
    inputs: dict[str, _Quantity] = Field(description="FAST-OAD data: variables with units")
    rotors: list[_Rotor] = []
    surfaces: list[_Surface] = []
    lifting_surfaces: dict[Literal["wing", "horizontal_tail", "vertical_tail"], _LiftingSurface] = Field(
        {}, description="dihedral of the wing or the tail (V-tail), twin fins; default flat, one fin"
    )
    conditions: list[ConditionSpec] = Field(min_length=1, description="the first is the default")
    cruise_axes: list[Literal["X", "Y", "Z", "L", "M", "N"]] = Field(
        ["X", "L", "M", "N"], min_length=1, description="authority axes at speed > 0 (hover: Z L M N)"
    )
    aero: Literal["textbook", "vlm"] = Field("textbook", description="source of the surfaces' derivatives")
    geometry: GeometrySpec | None = Field(None, description="the design as a vortex-lattice model (vlm)")

    @field_validator("cruise_axes")
    @classmethod
    def _distinct_axes(cls, v):
        if len(set(v)) != len(v):
            raise ValueError(f"expected distinct axes, got {v}")
        return v

    @model_validator(mode="after")
    def _names(self):
        fields = [f"surfaces[{i}].name" for i in range(len(self.surfaces))]
        fields += [f"rotors[{j}].name" for j in range(len(self.rotors))]
        names = [e.name for e in (*self.surfaces, *self.rotors)]
        for k, n in enumerate(names):
            if n in names[:k]:
                first = fields[names.index(n)]
                raise FieldError(fields[k], f"duplicate effector names [{n!r}] ({first} has that name too)")
        return self


def si_inputs(spec: ConfigurationSpec, source=None) -> tuple[dict[str, float], tuple[str, ...]]:
    """The inputs in SI by name, and the names of the assumed ones (defaults included).

    Raises
    ------
    InputError
        An unknown variable, an unknown unit or a unit of the wrong quantity, or a
        value outside the variable's physical domain
        (:func:`ftsizing.model.domains.domain_of`: a length, mass or thrust > 0...).
    """
    out, assumed = {}, []
    for name, q in spec.inputs.items():
        field = f"inputs.{name}"
        if name not in VARIABLES:
            raise InputError(
                f"unknown input {name!r}; ftsizing reads {', '.join(sorted(VARIABLES))}",
                source=source,
                field=field,
            )
        quantity = VARIABLES[name][0]
        unit = q.units or "-"
        if unit not in UNITS:
            raise InputError(
                f"unknown units {unit!r}; expected one of {', '.join(UNITS)}",
                source=source,
                field=f"{field}.units",
            )
        kind, factor = UNITS[unit]
        if kind != quantity:
            raise InputError(
                f"units {unit!r} measure a {kind}; {name} is a {quantity}",
                source=source,
                field=f"{field}.units",
            )
        out[name] = q.value * factor
        check_value(name, out[name], source=source, field=f"{field}.value")
        if q.assumed:
            assumed.append(name)
    for name, value in DEFAULTS.items():
        if spec.configuration == "multirotor" and not name.startswith(ENVIRONMENT):
            continue
        tail = name.removesuffix(":lambda")
        if tail in (_HT, _VT) and f"{tail}:surface" not in out:
            continue  # no such tail (a flying wing): no taper to assume
        tails = [t for t in (_HT, _VT) if f"{t}:surface" in out]
        if name == TAIL_EFFICIENCY and not tails:
            continue
        if name not in out:
            out[name] = value
            assumed.append(name)
    return out, tuple(assumed)
