"""Vortex-lattice geometry: lifting surfaces with sections, and the control surfaces on them.

A design's lifting surfaces are listed generically, whatever the layout (wing,
tails, fins, canards, V-tails, flying wings): each is a chain of sections (leading
edge x, y, z and chord, in AVL's geometry axes: x aft, y right, z up), optionally
mirrored about the plane of symmetry, and each control surface of the design is
placed on one of them by its hinge fraction and span fractions::

    geometry:
      length_units: in
      reference: {area: 479.516, span: 49.75, chord: 9.963, point: [8.74, 0.0, 1.811]}
      surfaces:
        - name: wing
          mirror: true                    # right half given, root first; left half mirrored
          translate: [6.25, 0.0, 3.0]
          sections:
            - {x: 0.0, y: 0.0, z: 0.0, chord: 10.25}
            - {x: 0.0, y: 22.25, z: 0.0, chord: 9.875}
      controls:
        - {effector: rho1, surface: wing, side: right, hinge_fraction: 0.817, span_fractions: [0.48, 0.89]}

The span fraction runs along the chain of sections (its length in the y-z plane)
from the first section (0) to the last (1); the hinge fraction is x_hinge / c.
The design's own inputs give the same description for the classical layouts
(:func:`ftsizing.model.aero.layout.geometry_from_inputs`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise
from typing import Literal

from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel
from ftsizing.io.units import UNITS

__all__ = [
    "LENGTH_UNITS",
    "AeroGeometry",
    "ControlSpec",
    "ControlSurface",
    "GeometrySpec",
    "LiftingSurface",
    "Section",
    "chain_length",
    "check_control",
    "geometry_from_spec",
    "planform_area",
]

#: Length unit -> metres.
#: A length unit -> its factor to metres (the length units of :data:`ftsizing.io.units.UNITS`).
LENGTH_UNITS = {u: factor for u, (quantity, factor) in UNITS.items() if quantity == "length"}


# ------------------------------------------------------------------ the numeric description
@dataclass(frozen=True)
class Section:
    """A section of a lifting surface: leading edge (x aft, y right, z up, m) and chord (m)."""

    x: float
    y: float
    z: float
    chord: float


@dataclass(frozen=True)
class ControlSurface:
    """A control surface on one lifting surface (one AVL surface: a panel chain).

    Attributes
    ----------
    effector : str
        The design's effector it belongs to (several pieces may share one).
    hinge_fraction : tuple of float
        x_hinge / c in (0, 1) at the inner and the outer edge (linear between):
        the movable part is the chord aft of it.
    span_fractions : tuple of float
        (inner, outer) in [0, 1] along the panel chain, first section 0.
    """

    effector: str
    hinge_fraction: tuple[float, float]
    span_fractions: tuple[float, float]

    def hinge_at(self, f: float) -> float:
        """x_hinge / c at span fraction ``f`` (linear between the edges)."""
        (h0, h1), (a, b) = self.hinge_fraction, self.span_fractions
        return h0 + (h1 - h0) * (f - a) / (b - a)


@dataclass(frozen=True)
class LiftingSurface:
    """One panel chain (an AVL SURFACE), sections first to last, with its control surfaces.

    Attributes
    ----------
    name : str
    sections : tuple of Section
        At least two, in metres, AVL geometry axes.
    controls : tuple of ControlSurface
    chordwise_panels : int
        Vortices along the chord (cosine spacing).
    spanwise_panels : int or tuple of int
        Strips over the whole chain, shared among its intervals by their length; or
        one count per interval between the given sections (AVL's Nspan).
    component : int or None
        Chains of one component are one surface for AVL (the two halves of a wing
        joined at the plane of symmetry); None: a component of its own.
    """

    name: str
    sections: tuple[Section, ...]
    controls: tuple[ControlSurface, ...] = ()
    chordwise_panels: int = 11
    spanwise_panels: int | tuple[int, ...] = 30
    component: int | None = None


@dataclass(frozen=True)
class AeroGeometry:
    """A vortex-lattice description of a design, SI.

    Attributes
    ----------
    surfaces : tuple of LiftingSurface
    area, span, chord : float
        Reference area (m²), span (m) and chord (m) of the coefficients.
    point : tuple of float
        Moment reference point (the centre of gravity), AVL geometry axes, m.
    """

    surfaces: tuple[LiftingSurface, ...]
    area: float
    span: float
    chord: float
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def effectors(self) -> tuple[str, ...]:
        """The effectors with at least one control surface, first appearance order."""
        out: list[str] = []
        for s in self.surfaces:
            for c in s.controls:
                if c.effector not in out:
                    out.append(c.effector)
        return tuple(out)


# ------------------------------------------------------------------ the file schema
class _SectionSpec(StrictModel):
    """A section: leading edge x (aft), y (right), z (up) and chord, in ``length_units``."""

    x: float = Field(description="leading edge, aft")
    y: float = Field(description="leading edge, right")
    z: float = Field(0.0, description="leading edge, up")
    chord: float = Field(gt=0, description="chord")


class _VortexPanels(StrictModel):
    """Vortex-lattice resolution of one surface."""

    chordwise: int = Field(11, ge=1, le=50, description="vortices along the chord (cosine spacing)")
    spanwise: int | list[int] = Field(
        30, description="strips over the whole half (or the fin), or one count per interval of sections"
    )

    @model_validator(mode="after")
    def _counts(self):
        counts = self.spanwise if isinstance(self.spanwise, list) else [self.spanwise]
        if not all(1 <= n <= 200 for n in counts):
            raise ValueError(f"spanwise: expected strip counts in [1, 200], got {self.spanwise}")
        return self


class _LiftingSurface(StrictModel):
    """A lifting surface: sections from root to tip; ``mirror`` adds the left half."""

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$", description="its name (controls name it)")
    mirror: bool = Field(False, description="the sections are the right half; the left is mirrored")
    joined: bool = Field(
        True, description="a mirrored surface's halves are one lifting surface (False: two, meeting at y = 0)"
    )
    translate: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="added to every section")
    sections: list[_SectionSpec] = Field(min_length=2, description="root first")
    panels: _VortexPanels = Field(_VortexPanels(), description="vortex-lattice resolution")

    @model_validator(mode="after")
    def _intervals(self):
        n = self.panels.spanwise
        if isinstance(n, list) and len(n) != len(self.sections) - 1:
            raise ValueError(
                f"panels.spanwise: {len(n)} counts for {len(self.sections) - 1} intervals of sections"
            )
        return self


class ControlSpec(StrictModel):
    """A control surface placed on a lifting surface of the ``geometry:`` block."""

    effector: str = Field(description="a name of the design's surfaces")
    surface: str = Field(description="the lifting surface that carries it")
    side: Literal["right", "left", "both"] = Field(
        "both", description="on a mirrored surface: the right half, the left or both"
    )
    hinge_fraction: float | tuple[float, float] = Field(
        description="x_hinge / c in (0, 1); or [inner, outer], linear between the edges"
    )
    span_fractions: tuple[float, float] = Field(description="(inner, outer) along the sections, in [0, 1]")


class _AeroReference(StrictModel):
    """Reference values of the coefficients; defaults: the wing's area, span and mean chord."""

    area: float | None = Field(None, gt=0, description="reference area S (length_units squared)")
    span: float | None = Field(None, gt=0, description="reference span b")
    chord: float | None = Field(None, gt=0, description="reference chord c")
    point: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="moment reference (the CG), x aft, y right, z up"
    )


class GeometrySpec(StrictModel):
    """The ``geometry:`` block of a configuration model: the design as a vortex-lattice model."""

    length_units: Literal[tuple(LENGTH_UNITS)] = Field("m", description="unit of every length of the block")
    reference: _AeroReference = Field(_AeroReference(), description="reference values and moment point")
    surfaces: list[_LiftingSurface] = Field(min_length=1, description="the lifting surfaces, the wing first")
    controls: list[ControlSpec] = Field([], description="every control surface of the design, placed")

    @model_validator(mode="after")
    def _names(self):
        names = [s.name for s in self.surfaces]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"duplicate surface names {dup}")
        mirror = {s.name: s.mirror for s in self.surfaces}
        for i, c in enumerate(self.controls):
            wrong = check_control(c, mirror)
            if wrong:
                raise FieldError(f"controls[{i}].{wrong[0]}", wrong[1])
        return self


def check_control(c, surfaces: dict) -> tuple[str, str] | None:
    """What is wrong with a control surface's placement, or None.

    A control on a missing panel, a hinge fraction outside (0, 1), span fractions
    beyond the panel ([0, 1]), or a side on a surface that is not mirrored.

    Parameters
    ----------
    c : ControlSpec
    surfaces : dict
        Lifting-surface name -> its ``mirror`` flag.

    Returns
    -------
    (field, message) or None
        ``field`` relative to the control (``hinge_fraction``, ...).
    """
    if c.surface not in surfaces:
        return "surface", (
            f"control surface {c.effector!r} is on {c.surface!r}, which is not a lifting surface "
            f"of the geometry ({', '.join(surfaces)})"
        )
    hinge = c.hinge_fraction if isinstance(c.hinge_fraction, tuple) else (c.hinge_fraction,)
    if not all(0.0 < h < 1.0 for h in hinge):
        return "hinge_fraction", f"hinge_fraction must be in (0, 1) (x_hinge / chord), got {c.hinge_fraction}"
    inner, outer = c.span_fractions
    if not 0.0 <= inner < outer <= 1.0:
        return "span_fractions", (
            f"span_fractions must satisfy 0 <= inner < outer <= 1 (fractions of the panel "
            f"{c.surface!r}), got [{inner}, {outer}]"
        )
    if c.side != "both" and not surfaces[c.surface]:
        return "side", f"side {c.side!r}: {c.surface!r} is not mirrored (it has no left and right halves)"
    return None


def geometry_from_spec(spec: GeometrySpec, effectors, source=None) -> AeroGeometry:
    """The :class:`AeroGeometry` of a ``geometry:`` block, in metres.

    A mirrored surface becomes two panel chains, ``<name>_right`` and ``<name>_left``
    (so that the right and left control surfaces are independent effectors).

    Parameters
    ----------
    spec : GeometrySpec
    effectors : sequence of str
        The design's control-surface names: every control names one, every one has a control.
    source : str, optional

    Returns
    -------
    AeroGeometry

    Raises
    ------
    InputError
        An unknown effector or a surface without a control (the placement of each
        control is checked on load, :func:`check_control`).
    """
    k = LENGTH_UNITS[spec.length_units]
    for i, c in enumerate(spec.controls):
        if c.effector not in effectors:
            raise InputError(
                f"{c.effector!r} is not a surface of the design ({', '.join(effectors)})",
                source=source,
                field=f"geometry.controls[{i}].effector",
            )
    placed = {c.effector for c in spec.controls}
    missing = [e for e in effectors if e not in placed]
    if missing:
        raise InputError(
            f"surfaces {missing} have no control surface in the geometry; add them to geometry.controls",
            source=source,
            field="geometry.controls",
        )
    chains = []
    for n, s in enumerate(spec.surfaces):
        component = n + 1 if (s.mirror and s.joined) else None
        tx, ty, tz = s.translate
        right = tuple(
            Section(k * (p.x + tx), k * (p.y + ty), k * (p.z + tz), k * p.chord) for p in s.sections
        )
        halves = (("right", right), ("left", _mirrored(right))) if s.mirror else (("both", right),)
        for side, sections in halves:
            controls = tuple(
                ControlSurface(c.effector, _edges(c.hinge_fraction), tuple(c.span_fractions))
                for c in spec.controls
                if c.surface == s.name and (c.side == "both" or c.side == side)
            )
            name = s.name if side == "both" else f"{s.name}_{side}"
            spanwise = s.panels.spanwise
            spanwise = tuple(spanwise) if isinstance(spanwise, list) else spanwise
            chains.append(LiftingSurface(name, sections, controls, s.panels.chordwise, spanwise, component))
    ref = spec.reference
    wing = chains[0]
    half = 2.0 if spec.surfaces[0].mirror else 1.0
    area = ref.area * k**2 if ref.area else half * planform_area(wing.sections)
    span = ref.span * k if ref.span else half * chain_length(wing.sections)
    chord = ref.chord * k if ref.chord else area / span
    return AeroGeometry(tuple(chains), area, span, chord, tuple(k * p for p in ref.point))


def _edges(hinge) -> tuple[float, float]:
    return tuple(hinge) if isinstance(hinge, tuple) else (hinge, hinge)


def _mirrored(sections):
    return tuple(Section(p.x, -p.y, p.z, p.chord) for p in sections)


def chain_length(sections) -> float:
    """Length of a chain of sections' leading edges in the y-z plane, m."""
    return sum(math.hypot(b.y - a.y, b.z - a.z) for a, b in pairwise(sections))


def planform_area(sections) -> float:
    """Area of a chain of trapezoids, m²: Σ (c_i + c_{i+1})/2 · Δs (Δs in the y-z plane)."""
    return sum(0.5 * (a.chord + b.chord) * math.hypot(b.y - a.y, b.z - a.z) for a, b in pairwise(sections))
