"""An :class:`~ftsizing.model.aero.geometry.AeroGeometry` written as an AVL geometry file.

AVL (Drela and Youngren, *AVL 3.36 User Primer*, 2017) reads surfaces as chains of
sections; a control surface is declared on every section it spans (``CONTROL name
gain x_hinge/c hinge-vector sign-dup``), its hinge vector default the line through
the sections' hinges in the order they are listed, and a positive deflection is a
right-handed rotation about that vector.

The chains are written so that this gives ftsizing's sign of every deflection:
a chain running mostly along y is written left to right (hinge vector +y: positive
is trailing edge down), a chain running mostly along z top to bottom (hinge vector
−z: positive is trailing edge left, the rudder's side force +Y). The two halves of a
joined surface share an AVL ``COMPONENT`` (one surface across the plane of
symmetry; apart, each half's root vortex sees the other through AVL's finite core
and the root unloads). Sections are added
at the ends of every control surface, by linear interpolation along the chain.

:func:`section_arrays` gives the numbers AVL holds for every written section
(leading edges and chords, in the file's order; hinge fractions): the geometry
variables OptVL differentiates. Lengths along a chain are written so that
a complex step through them is exact (:mod:`ftsizing.model.aero.sensitivities`).
"""

from __future__ import annotations

from itertools import pairwise

from ftsizing.model.aero.geometry import AeroGeometry, LiftingSurface, Section

__all__ = ["avl_geometry_text", "section_arrays", "split_sections"]

#: Span fractions closer than this to a section are that section.
_SNAP = 1e-6


def _length(a: Section, b: Section):
    """Distance of two leading edges in the y-z plane (complex-step safe, unlike ``math.hypot``)."""
    return ((b.y - a.y) ** 2 + (b.z - a.z) ** 2) ** 0.5


def split_sections(surface: LiftingSurface) -> list[tuple[Section, float]]:
    """The chain's sections with one added at each end of a control surface.

    Parameters
    ----------
    surface : LiftingSurface

    Returns
    -------
    list of (Section, float)
        Sections first to last, each with its span fraction along the chain (0 to 1).
    """
    secs = surface.sections
    steps = [_length(a, b) for a, b in pairwise(secs)]
    total = sum(steps)
    at = [0.0]
    for d in steps:
        at.append(at[-1] + d / total)
    at[-1] = 1.0
    out = list(zip(secs, at, strict=True))
    cuts = sorted({f for c in surface.controls for f in c.span_fractions}, key=lambda f: f.real)
    for f in cuts:
        if any(abs(f - g) <= _SNAP for _, g in out):
            continue
        i = next(k for k, (_, g) in enumerate(out) if g.real > f.real)
        (a, fa), (b, fb) = out[i - 1], out[i]
        t = (f - fa) / (fb - fa)
        out.insert(i, (Section(*(u + t * (w - u) for u, w in zip(_tuple(a), _tuple(b), strict=True))), f))
    return out


def _strips(surface: LiftingSurface, chain) -> list[int]:
    """Strips of every interval of the split chain (its order): by length, or per given interval."""
    n = surface.spanwise_panels
    given = [f for _, f in split_sections(LiftingSurface(surface.name, surface.sections))]
    out = []
    for (_, a), (_, b) in pairwise(chain):
        if isinstance(n, int):
            out.append(max(1, round(n * (b - a))))
            continue
        k = next(i for i in range(len(given) - 1) if given[i] - _SNAP <= a < given[i + 1] - _SNAP)
        out.append(max(1, round(n[k] * (b - a) / (given[k + 1] - given[k]))))
    return out


def _tuple(s: Section) -> tuple[float, float, float, float]:
    return (s.x, s.y, s.z, s.chord)


def _controls_at(surface: LiftingSurface, f: float):
    """The control surfaces a section carries, one per effector (pieces meet at a section)."""
    out = {}
    for c in surface.controls:
        if c.span_fractions[0].real - _SNAP <= f.real <= c.span_fractions[1].real + _SNAP:
            out.setdefault(c.effector, c)
    return list(out.values())


def _write_reversed(sections) -> bool:
    """Whether AVL needs the chain reversed: left to right along y, top to bottom along z."""
    a, b = sections[0], sections[-1]
    dy, dz = (b.y - a.y).real, (b.z - a.z).real
    return dy < 0 if abs(dy) >= abs(dz) else dz > 0


def _written_order(surface: LiftingSurface, chain) -> range:
    """The indices of the split chain in the order AVL reads them (:func:`_write_reversed`)."""
    order = range(len(chain))
    return order[::-1] if _write_reversed([s for s, _ in chain]) else order


def _surface_text(surface: LiftingSurface) -> list[str]:
    chain = split_sections(surface)
    strips = [*_strips(surface, chain), 1]
    lines = ["SURFACE", surface.name, f"{surface.chordwise_panels} 1.0"]
    if surface.component is not None:
        lines += ["COMPONENT", str(surface.component)]
    order = _written_order(surface, chain)
    if order[0] != 0:  # reversed: interval i is then written after section i + 1
        strips = [1, *strips[:-1]]
    for i in order:
        s, f = chain[i]
        lines += ["SECTION", f"{s.x:.15g} {s.y:.15g} {s.z:.15g} {s.chord:.15g} 0.0 {strips[i]} 0"]
        for c in _controls_at(surface, f):
            lines += ["CONTROL", f"{c.effector} 1.0 {c.hinge_at(f):.15g} 0.0 0.0 0.0 1.0"]
    return lines


def section_arrays(geometry: AeroGeometry) -> dict[str, dict[str, list]]:
    """What AVL holds of every section written by :func:`avl_geometry_text`, in the file's order.

    Parameters
    ----------
    geometry : AeroGeometry
        Real, or complex (a complex step through the builder that made it).

    Returns
    -------
    dict
        Surface name → ``xles``, ``yles``, ``zles``, ``chords`` (one value per written
        section, OptVL's geometry variables of that surface) and ``xhinged``
        (per written section, ``{effector: x_hinge / c}`` of the controls it carries).
    """
    out = {}
    for surface in geometry.surfaces:
        chain = split_sections(surface)
        rows = [chain[i] for i in _written_order(surface, chain)]
        out[surface.name] = {
            "xles": [s.x for s, _ in rows],
            "yles": [s.y for s, _ in rows],
            "zles": [s.z for s, _ in rows],
            "chords": [s.chord for s, _ in rows],
            "xhinged": [{c.effector: c.hinge_at(f) for c in _controls_at(surface, f)} for _, f in rows],
        }
    return out


def avl_geometry_text(geometry: AeroGeometry, title: str = "ftsizing") -> str:
    """The AVL geometry file of ``geometry`` (metres; Mach 0; no symmetry plane).

    Parameters
    ----------
    geometry : AeroGeometry
    title : str

    Returns
    -------
    str
        The file's text; the same geometry always gives the same text (the cache key).
    """
    x, y, z = geometry.point
    lines = [
        title,
        "0.0",
        "0 0 0.0",
        f"{geometry.area:.15g} {geometry.chord:.15g} {geometry.span:.15g}",
        f"{x:.15g} {y:.15g} {z:.15g}",
        "0.0",
    ]
    for s in geometry.surfaces:
        lines += _surface_text(s)
    return "\n".join(lines) + "\n"
