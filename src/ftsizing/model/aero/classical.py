"""The vortex-lattice geometry of a classical layout from its FAST-OAD inputs.

When a configuration model has no ``geometry:`` block, its wing and tails are
trapezoids built from the inputs the textbook source reads (AVL geometry axes:
x aft, y right, z up, origin at the centre of gravity):

- the wing: area S, span b, taper λ, unswept quarter-chord line through the CG
  (the textbook source takes the wing's aerodynamic centre at the CG), no dihedral;
- the horizontal tail: its area, span and taper, quarter chord at its arm behind the CG;
- the fin: its area, height and taper, root on the CG's plane, quarter chord at its arm;
- a control surface: hinge fraction 1 − chord ratio, span ratios as given.

Chord at span fraction η of a panel: c(η) = c_r (1 − (1 − λ) η), c_r = 2 S_panel / (s (1 + λ))
(the trapezoid of :func:`ftsizing.model.estimation.strip_integrals`). Surface
types this builder does not know need a ``geometry:`` block.
"""

from __future__ import annotations

from ftsizing.io.errors import InputError
from ftsizing.io.variables import HORIZONTAL_TAIL, VERTICAL_TAIL, WING
from ftsizing.model.aero.geometry import AeroGeometry, ControlSurface, LiftingSurface, Section

__all__ = ["geometry_from_inputs"]

_WING = WING
_HT, _VT = HORIZONTAL_TAIL, VERTICAL_TAIL
#: surface type -> (lifting surface, prefix of its chord and span ratios)
_CARRIER = {
    "aileron": ("wing", f"{_WING}:aileron"),
    "elevator": ("htail", f"{_HT}:elevator"),
    "rudder": ("fin", f"{_VT}:rudder"),
}


def _trapezoid(area, span, taper, x_quarter, vertical=False):
    """Root and tip sections of one panel of span ``span`` and area ``area``."""
    root = 2.0 * area / (span * (1.0 + taper))
    tip = taper * root
    if vertical:
        return (Section(x_quarter - root / 4, 0.0, 0.0, root), Section(x_quarter - tip / 4, 0.0, span, tip))
    return (Section(x_quarter - root / 4, 0.0, 0.0, root), Section(x_quarter - tip / 4, span, 0.0, tip))


def _mirror(sections):
    return tuple(Section(s.x, -s.y, s.z, s.chord) for s in sections)


def _control(s, v, source):
    prefix = _CARRIER[s.type][1]
    ratio = v[f"{prefix}:chord_ratio"]
    if not 0.0 < ratio < 1.0:
        raise InputError(
            "the vortex-lattice source needs a hinge fraction 1 - chord ratio in (0, 1), "
            f"got chord ratio {ratio}",
            source=source,
            field=f"inputs.{prefix}:chord_ratio",
        )
    return ControlSurface(
        s.name, (1.0 - ratio, 1.0 - ratio), (v[f"{prefix}:span_ratio:inner"], v[f"{prefix}:span_ratio:outer"])
    )


def geometry_from_inputs(surfaces, v: dict, source=None) -> AeroGeometry:
    """Wing, horizontal tail and fin of a classical layout as an :class:`AeroGeometry`.

    Parameters
    ----------
    surfaces : sequence
        The configuration's surfaces (``name``, ``type``, ``side``).
    v : dict
        FAST-OAD name → SI value.
    source : str, optional

    Returns
    -------
    AeroGeometry
        Panels ``wing_right``, ``wing_left``, ``htail_right``, ``htail_left``, ``fin``;
        reference: wing area, span, mean aerodynamic chord; moment point the CG.

    Raises
    ------
    InputError
        A surface type without a place in this layout, or a chord ratio of 1.
    """
    for i, s in enumerate(surfaces):
        if s.type not in _CARRIER:
            raise InputError(
                f"surface type {s.type!r} has no place in the classical layout of the vlm source; "
                "describe the design in a geometry: block",
                source=source,
                field=f"surfaces[{i}].type",
            )
    wing = _trapezoid(v[f"{_WING}:surface"] / 2, v[f"{_WING}:span"] / 2, v[f"{_WING}:lambda"], 0.0)
    tail = _trapezoid(v[f"{_HT}:surface"] / 2, v[f"{_HT}:span"] / 2, v[f"{_HT}:lambda"], v[f"{_HT}:arm"])
    fin = _trapezoid(v[f"{_VT}:surface"], v[f"{_VT}:span"], v[f"{_VT}:lambda"], v[f"{_VT}:arm"], True)
    halves = {
        "wing_right": ("wing", "right", wing),
        "wing_left": ("wing", "left", _mirror(wing)),
        "htail_right": ("htail", "right", tail),
        "htail_left": ("htail", "left", _mirror(tail)),
        "fin": ("fin", "both", fin),
    }
    chains = []
    for name, (carrier, side, sections) in halves.items():
        controls = tuple(
            _control(s, v, source)
            for s in surfaces
            if _CARRIER[s.type][0] == carrier and s.side in (side, "both")
        )
        component = {"wing": 1, "htail": 2}.get(carrier)
        chains.append(
            LiftingSurface(name, sections, controls, 11, 24 if carrier == "wing" else 12, component)
        )
    return AeroGeometry(
        tuple(chains), v[f"{_WING}:surface"], v[f"{_WING}:span"], v[f"{_WING}:MAC:length"], (0.0, 0.0, 0.0)
    )
