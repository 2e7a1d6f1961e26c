"""Lifting surfaces and the control surfaces they carry: the layout's geometry.

A configuration's airframe is up to three lifting surfaces, each a trapezoidal
panel (or a mirrored pair of panels) described by FAST-OAD-style inputs:

``wing``
    ``data:geometry:wing:*``: area, span, taper; its aerodynamic centre
    ``data:geometry:wing:arm`` behind the CG (default 0: at the CG).
``horizontal_tail``
    ``data:geometry:tail:horizontal:*``: a tail (arm > 0, behind the CG), a
    canard (arm < 0, ahead of it) or, with a dihedral, a V-tail.
``vertical_tail``
    ``data:geometry:tail:vertical:*``: one fin on the plane of symmetry or
    twin fins (each of the given area) at ± half their spacing.

Every panel may be swept (``...:tip:quarter_chord:x:local``, the tip's
quarter-chord point behind the root's) and the mirrored ones tilted by a
dihedral (the configuration file's ``lifting_surfaces``). A control surface
sits on one panel (its type says which: :data:`SURFACE_PANEL`) between two
span fractions of it, with its chord ratio c_f/c (hinge at 1 − c_f/c of the
local chord). Its column is what the geometry gives
(:meth:`Panel.station`, :meth:`Panel.normal`): the lift increment of its
strip, normal to the panel, at the strip's centroid on the quarter-chord line;
the moments are r × F about the CG. The type name only picks the panel and the
inputs' names; an aileron on a swept wing pitches as an elevon does.

Everything here is complex-step safe in the inputs (no ``abs``, ``max`` or
``float()`` on them), as the MDAO layer differentiates it by complex step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftsizing.io.variables import (
    CONTROL_SURFACE_PANEL,
    HORIZONTAL_TAIL,
    LIFTING_SURFACE_PREFIX,
    TAIL_EFFICIENCY,
    VERTICAL_TAIL,
    WING,
)
from ftsizing.model.estimation import (
    flap_drag_secant,
    flap_effectiveness,
    lift_curve_slope,
    strip_integrals,
    surface_column,
)

__all__ = [
    "PANEL_PREFIX",
    "SIZING_GROUP",
    "SURFACE_PANEL",
    "Panel",
    "build_panel",
    "column",
    "panel_present",
    "panels",
    "partners",
    "strip",
    "surface_area",
    "surface_basis",
    "surface_prefix",
]

_WING, _HT, _VT = WING, HORIZONTAL_TAIL, VERTICAL_TAIL
#: lifting surface -> the prefix of its inputs
PANEL_PREFIX = LIFTING_SURFACE_PREFIX
#: control-surface type -> the lifting surface that carries it
SURFACE_PANEL = CONTROL_SURFACE_PANEL
#: lifting surface -> the effector group of its control surfaces (``mdao.effector_groups``)
SIZING_GROUP = {"wing": "aileron", "horizontal_tail": "elevator", "vertical_tail": "rudder"}
#: side -> sign of y
_SIDE = {"right": 1.0, "left": -1.0}


def panel_present(panel: str, values: dict) -> bool:
    """Whether the inputs describe ``panel`` (its area is given)."""
    return f"{PANEL_PREFIX[panel]}:surface" in values


@dataclass(frozen=True)
class Panel:
    """One lifting surface as the control surfaces see it.

    Attributes
    ----------
    name : {'wing', 'horizontal_tail', 'vertical_tail'}
    span : float
        Span of one panel along itself, m: the semi-span of a mirrored surface
        (half of ``...:span``), a fin's height.
    area : float
        Area of one panel, m².
    taper : float
        Tip over root chord.
    lift_slope : float or None
        Finite-surface lift-curve slope per rad, the tail efficiency η included
        (None: a tail whose η the inputs do not give, as for its area alone).
    ac_x : float or None
        x of the aerodynamic centre (the mean aerodynamic chord's quarter-chord
        point), m, body axes about the CG: −arm (None: a tail without its arm).
    sweep : float or None
        tan Λ_c/4 (the quarter-chord line goes aft outward); None: unswept.
    cos_dihedral, sin_dihedral : float
        The panel's tilt: 1, 0 for a flat panel; 0, 1 for a fin.
    mirrored : bool
        A right and a left panel (wing, horizontal tail); False: fins.
    fin_y : tuple of float
        Fins: y of each fin's root (0 for one fin, ± half the spacing for twin fins).
    """

    name: str
    span: object
    area: object
    taper: object
    lift_slope: object
    ac_x: object
    sweep: object
    cos_dihedral: float
    sin_dihedral: float
    mirrored: bool
    fin_y: tuple = (0.0,)

    @property
    def mac_station(self):
        """Spanwise distance of the mean aerodynamic chord from the root, m (Raymer ch. 7).

        .. math:: \\bar y = \\frac{s}{3} \\frac{1 + 2\\lambda}{1 + \\lambda}
        """
        return self.span / 3.0 * (1.0 + 2.0 * self.taper) / (1.0 + self.taper)

    def station(self, t, side: str):
        """(x, y, z) of the quarter-chord line at distance ``t`` along the panel, m.

        .. math:: x = x_{ac} - (t - \\bar y) \\tan\\Lambda_{c/4},\\quad
                  y = y_0 + \\sigma t \\cos\\Gamma,\\quad z = -t \\sin\\Gamma

        with σ = +1 on the right panel, −1 on the left; ``both`` (the two halves
        moving together) is the pair's mean, on the plane of symmetry. Fins rise
        from the CG's plane at y_0 (``right``/``left``: the right or left fin).
        """
        x = self.ac_x if self.sweep is None else self.ac_x - (t - self.mac_station) * self.sweep
        if self.mirrored:
            y = 0.0 * t if side == "both" else 0.0 + _SIDE[side] * t * self.cos_dihedral
        else:
            y = self._fin_root_y(side)
        return (x, y, 0.0 - t * self.sin_dihedral)

    def normal(self, side: str) -> tuple[float, float, float]:
        """Unit direction of the lift of a positive (trailing edge down) deflection.

        .. math:: n = (0,\\ -\\sigma \\sin\\Gamma,\\ -\\cos\\Gamma)

        Up (−Z) on a flat panel; a V-tail's right panel pushes up and left, so
        its force splits into Z = −cos Γ and Y = −σ sin Γ (Purser & Campbell,
        NACA Report 823, 1945). On a fin a positive deflection is trailing edge
        left and the force +Y (Nelson, 1998, §2.6: σ = −1 for every fin).
        """
        if not self.mirrored:
            return (0.0, 1.0, 0.0)
        if side == "both":
            return (0.0, 0.0, -self.cos_dihedral)
        return (0.0, -_SIDE[side] * self.sin_dihedral, -self.cos_dihedral)

    def halves(self, side: str) -> float:
        """How many panels a surface of ``side`` spans: 2 for ``both`` where there are two."""
        two = self.mirrored or len(self.fin_y) == 2
        return 2.0 if (side == "both" and two) else 1.0

    @property
    def even_axes(self) -> tuple[str, ...]:
        """Axes of the drag of a deflected surface on it (eq 33): X, and its moments.

        The drag on X at (x, y, z) pitches by z F_x (M: a panel that rises) and
        yaws by −y F_x (N: a panel off the plane of symmetry). Eq 33 gives each
        axis of an effector one law, linear or even: on an axis the lift already
        moves (M for a panel whose normal has a Z part, N for one with a Y part,
        e.g. a V-tail's), the lift's linear moment is kept and the drag's, an
        order smaller, is left out.
        """
        lift_z, lift_y = (
            self.mirrored and self.cos_dihedral != 0.0,
            (not self.mirrored or self.sin_dihedral != 0.0),
        )
        pitch = self.sin_dihedral != 0.0 and not lift_z
        yaw = (self.mirrored and self.cos_dihedral != 0.0) or any(y != 0.0 for y in self.fin_y)
        return ("X",) + (("M",) if pitch else ()) + (("N",) if yaw and not lift_y else ())

    def _fin_root_y(self, side):
        if side == "both" or len(self.fin_y) == 1:
            return 0.0
        return self.fin_y[0] if side == "right" else self.fin_y[1]

    def sections(self, side: str = "right") -> tuple[tuple, tuple]:
        """Root and tip sections of one panel: (x_le, y_le, z_le, chord), m.

        The leading edge is a quarter chord ahead of the quarter-chord line
        (:meth:`station`); the root chord is c_r = 2 S_panel / (s (1 + λ)).
        """
        root = 2.0 * self.area / (self.span * (1.0 + self.taper))
        out = []
        for t, c in ((0.0, root), (self.span, root * self.taper)):
            x, y, z = self.station(t, side)
            out.append((x + c / 4.0, y, z, c))
        return tuple(out)


def build_panel(name: str, values: dict, layout: dict) -> Panel:
    """The :class:`Panel` of lifting surface ``name`` from the inputs ``values`` (SI).

    Parameters
    ----------
    name : {'wing', 'horizontal_tail', 'vertical_tail'}
    values : dict
        FAST-OAD name → value (floats or complex numbers).
    layout : dict
        The file's ``lifting_surfaces`` entry for ``name`` (``dihedral_deg``,
        ``fins``, ``fin_spacing_m``), or empty.

    Returns
    -------
    Panel
        Lift slope (:func:`~ftsizing.model.estimation.lift_curve_slope`) from the
        aspect ratio b²/S of the whole surface (b along the panels; a fin: its
        height²/area), times η on the tails.
    """
    p = PANEL_PREFIX[name]
    span, area, taper = values[f"{p}:span"], values[f"{p}:surface"], values[f"{p}:lambda"]
    arm, eta = values.get(f"{p}:arm"), values.get(TAIL_EFFICIENCY)
    if name == "wing":
        slope = lift_curve_slope(span**2 / area)
        ac_x = 0.0 if arm is None else -arm
    else:  # areas alone (a mass model) need neither the arm nor η: None without them
        slope = None if eta is None else eta * lift_curve_slope(span**2 / area)
        ac_x = None if arm is None else -arm
    fin_y = (0.0,)
    if name == "vertical_tail":
        cos_g, sin_g, mirrored = 0.0, 1.0, False
        if layout.get("fins", 1) == 2:
            half = layout["fin_spacing_m"] / 2.0
            fin_y = (half, -half)
        panel_span, panel_area = span, area
    else:
        gamma = np.radians(layout.get("dihedral_deg", 0.0))
        cos_g, sin_g, mirrored = float(np.cos(gamma)), float(np.sin(gamma)), True
        panel_span, panel_area = span / 2.0, area / 2.0
    tip = f"{p}:tip:quarter_chord:x:local"
    sweep = values[tip] / panel_span if tip in values else None
    return Panel(name, panel_span, panel_area, taper, slope, ac_x, sweep, cos_g, sin_g, mirrored, fin_y)


# ---------------------------------------------------------------- control surfaces
def surface_prefix(surface) -> str:
    """The prefix of a control surface's chord and span ratios: its panel's, then its type.

    Parameters
    ----------
    surface : ConfigurationSurface
        A ``surfaces:`` entry of a configuration file.

    Returns
    -------
    str
        ``data:geometry:wing:elevon`` for an elevon, ``data:geometry:tail:horizontal:ruddervator``...
    """
    return f"{PANEL_PREFIX[SURFACE_PANEL[surface.type]]}:{surface.type}"


def panels(spec, v) -> dict:
    """Every lifting surface the inputs describe (its area given), as a :class:`Panel`.

    Parameters
    ----------
    spec : ConfigurationSpec
        The file (its ``lifting_surfaces`` layout).
    v : dict
        FAST-OAD name → SI value (floats or complex numbers).

    Returns
    -------
    dict
        Lifting-surface name → :class:`Panel`.
    """
    return {
        name: build_panel(name, v, layout_of(spec, name)) for name in PANEL_PREFIX if panel_present(name, v)
    }


def layout_of(spec, name) -> dict:
    """The file's ``lifting_surfaces`` entry of ``name`` as a dict (empty: flat, one fin)."""
    entry = spec.lifting_surfaces.get(name)
    return entry.model_dump(exclude_none=True) if entry is not None else {}


def strip(s, panel, v):
    r"""Area of a surface's strip and the distance of its centroid along the panel.

    .. math:: S_{strip} = h \int_{\eta_i s}^{\eta_o s} c\,dy,\qquad
              \bar t = \frac{\int c\, y\, dy}{\int c\, dy}

    (:func:`~ftsizing.model.estimation.strip_integrals`), h = 2 for ``side: both``
    where there are two halves (both tail halves, both twin fins).

    Returns
    -------
    area, centroid : float
        m², m.
    """
    p = surface_prefix(s)
    I0, I1 = strip_integrals(
        panel.span, panel.area, panel.taper, v[f"{p}:span_ratio:inner"], v[f"{p}:span_ratio:outer"]
    )
    return panel.halves(s.side) * I0, I1 / I0


def surface_area(s, panel, v):
    """Area of control surface ``s``, m²: its chord ratio times its strip's area (:func:`strip`)."""
    return v[f"{surface_prefix(s)}:chord_ratio"] * strip(s, panel, v)[0]


def column(s, panel, v, q):
    """Derivatives (6,) of surface ``s`` on ``panel``: linear, and even on the drag's axes.

    The lift of the strip, q C_Lα τ(c_f/c) S_strip per rad (Nelson 1998, ch. 2), along
    the panel's normal at the strip's centroid on the quarter-chord line; its drag
    (Raymer's secant, :func:`~ftsizing.model.estimation.flap_drag_secant`) on −X at the
    same point (:func:`~ftsizing.model.estimation.surface_column`).

    Parameters
    ----------
    s : ConfigurationSurface
    panel : Panel
    v : dict
        FAST-OAD name → SI value.
    q : float
        Dynamic pressure, Pa.

    Returns
    -------
    ndarray, shape (6,)
        X Y Z L M N, per rad of δ (linear axes) or of |δ| (:attr:`Panel.even_axes`).
    """
    E = v[f"{surface_prefix(s)}:chord_ratio"]
    tau = flap_effectiveness(E)
    area, centroid = strip(s, panel, v)
    drag = flap_drag_secant(E, area, v[f"{_WING}:surface"], math.radians(max(map(abs, s.limits_deg))))
    linear, even = surface_column(
        q,
        lift_per_rad=panel.lift_slope * tau * area,
        drag_per_rad=drag * v[f"{_WING}:surface"],
        position=panel.station(centroid, s.side),
        normal=panel.normal(s.side),
    )
    mask = np.isin(("X", "Y", "Z", "L", "M", "N"), panel.even_axes)
    return np.where(mask, even, linear)


def surface_basis(s, area) -> dict:
    """A surface's ``basis``: its area and its sizing effector group (``type``: the MDAO effector group).

    A type other than its panel's effector group (an elevon is sized with the wing's
    surfaces, ``aileron``) keeps its own name under ``surface_type``.
    """
    group = SIZING_GROUP[SURFACE_PANEL[s.type]]
    basis = {"area_m2": float(area), "type": group}
    if s.type != group:
        basis["surface_type"] = s.type
    return basis


def partners(surfaces) -> dict[str, str]:
    """Symmetric partners: the file's, else the other side's surface of the same type."""
    out = {s.name: s.partner for s in surfaces if s.partner}
    for kind in SURFACE_PANEL:
        right = [s.name for s in surfaces if s.type == kind and s.side == "right"]
        left = [s.name for s in surfaces if s.type == kind and s.side == "left"]
        if len(right) == 1 and len(left) == 1 and right[0] not in out and left[0] not in out:
            out[right[0]], out[left[0]] = left[0], right[0]
    return out
