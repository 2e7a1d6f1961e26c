"""The vortex-lattice geometry of a classical layout from its FAST-OAD inputs.

When a configuration model has no ``geometry:`` block, its lifting surfaces are
the trapezoidal panels the textbook source reads
(:func:`ftsizing.model.lifting_surfaces.panels`: area, span, taper, sweep of the
quarter-chord line through the mean aerodynamic chord's quarter-chord point,
dihedral, arm; one fin or twin fins), written in AVL's geometry axes (x aft, y
right, z up, origin at the centre of gravity): a body-axis point (x, y, z) is
(−x, y, −z). Every layout of docs/layouts.md has its geometry:

- the wing, whatever it carries: ailerons, elevons, flaperons (a flying wing is a
  swept wing alone);
- the horizontal tail: a tail, a canard (arm < 0) or, with a dihedral, a V-tail
  (ruddervators on its two panels);
- the fin, or twin fins at ± half their spacing; tails are optional.

A control surface lies on its type's panel (:data:`~ftsizing.model.lifting_surfaces.SURFACE_PANEL`)
between its span ratios, hinged at 1 − chord ratio of the local chord. Chord at
span fraction η of a panel: c(η) = c_r (1 − (1 − λ) η), c_r = 2 S_panel / (s (1 + λ)).
"""

from __future__ import annotations

from ftsizing.io.errors import InputError
from ftsizing.io.variables import WING
from ftsizing.model import lifting_surfaces as lift
from ftsizing.model.aero.geometry import AeroGeometry, ControlSurface, LiftingSurface, Section

__all__ = ["geometry_from_inputs"]

_WING = WING
#: panel -> (name of its vortex-lattice chains, AVL component of a mirrored pair, strips)
_CHAINS = {"wing": ("wing", 1, 24), "horizontal_tail": ("htail", 2, 12), "vertical_tail": ("fin", None, 12)}


def _avl_sections(sections) -> tuple[Section, ...]:
    """Body-axis (x_le, y_le, z_le, chord) sections in AVL's axes (x aft, z up)."""
    return tuple(Section(0.0 - x, y, 0.0 - z, c) for x, y, z, c in sections)


def _control(s, v, source):
    prefix = lift.surface_prefix(s)
    ratio = v[f"{prefix}:chord_ratio"]
    if not 0.0 < ratio.real < 1.0:
        raise InputError(
            "the vortex-lattice source needs a hinge fraction 1 - chord ratio in (0, 1), "
            f"got chord ratio {ratio}",
            source=source,
            field=f"inputs.{prefix}:chord_ratio",
        )
    inner, outer = v[f"{prefix}:span_ratio:inner"], v[f"{prefix}:span_ratio:outer"]
    if not 0.0 <= inner.real < outer.real <= 1.0:
        raise InputError(
            "the vortex-lattice source needs span ratios 0 <= inner < outer <= 1 (fractions of the "
            f"panel), got [{inner}, {outer}]",
            source=source,
            field=f"inputs.{prefix}:span_ratio:{'inner' if not 0.0 <= inner.real < 1.0 else 'outer'}",
        )
    return ControlSurface(s.name, (1.0 - ratio, 1.0 - ratio), (inner, outer))


def _halves(panel) -> list[tuple[str, str]]:
    """(chain name suffix, side) of every panel chain of a lifting surface."""
    if panel.mirrored or len(panel.fin_y) == 2:
        return [("_right", "right"), ("_left", "left")]
    return [("", "both")]


def geometry_from_inputs(spec, v: dict, source=None) -> AeroGeometry:
    """Every lifting surface of a classical layout, with its control surfaces, as an :class:`AeroGeometry`.

    Parameters
    ----------
    spec : ConfigurationSpec
        The configuration (its surfaces and ``lifting_surfaces`` layout).
    v : dict
        FAST-OAD name → SI value (floats, or complex numbers for a complex step).
    source : str, optional

    Returns
    -------
    AeroGeometry
        Chains ``wing_right``, ``wing_left``, ``htail_right``, ``htail_left`` and
        ``fin`` (twin fins: ``fin_right``, ``fin_left``) for the panels the inputs
        describe; reference: wing area, span, mean aerodynamic chord; moment point
        the CG.

    Raises
    ------
    InputError
        A control surface on a panel the inputs do not describe, a chord ratio
        outside (0, 1), span ratios beyond the panel.
    """
    panels = lift.panels(spec, v)
    for i, s in enumerate(spec.surfaces):
        if lift.SURFACE_PANEL[s.type] not in panels:
            raise InputError(
                f"surface {s.name!r} ({s.type}) is on the {lift.SURFACE_PANEL[s.type]}, which the "
                "inputs do not describe (its area is not given)",
                source=source,
                field=f"surfaces[{i}].type",
            )
    controls = [(s, _control(s, v, source)) for s in spec.surfaces]
    chains = []
    for name, panel in panels.items():
        base, component, strips = _CHAINS[name]
        for suffix, side in _halves(panel):
            on = tuple(
                c
                for s, c in controls
                if lift.SURFACE_PANEL[s.type] == name and (s.side == side or s.side == "both")
            )
            sections = _avl_sections(panel.sections(side if side != "both" else "right"))
            chains.append(LiftingSurface(base + suffix, sections, on, 11, strips, component))
    return AeroGeometry(
        tuple(chains), v[f"{_WING}:surface"], v[f"{_WING}:span"], v[f"{_WING}:MAC:length"], (0.0, 0.0, 0.0)
    )
