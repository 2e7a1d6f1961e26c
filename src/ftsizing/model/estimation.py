"""Control derivatives estimated from a design's geometry: textbook formulas, SI.

The sizing paper calibrates its derivatives to a flight-identified model (eq 83).
A design tool must instead compute them from the design, so that a bigger tail
or a moved rotor changes the authority. The formulas here are the classical
preliminary-design estimates; every one names its source. They are pure
functions of floats (or complex numbers: no ``abs``, ``max`` or ``float()`` on
an input, so the MDAO layer differentiates them by complex step).

Body axes: X forward, Y right, Z down; moments ``r × F`` about the centre of
gravity (L = y F_z − z F_y, M = z F_x − x F_z, N = x F_y − y F_x).

Rotors (sizing paper eq 34-36)
    :func:`ftsizing.model.physics.rotor_column` (re-exported here, with
    :func:`~ftsizing.model.physics.moments`): a lift rotor of max thrust f at
    (x, y) thrusts along −Z: Z = −f, L = −y f, M = x f, and its reactive torque
    is N = ω k f with ω = ±1 its spin and k = C_Q D / C_T the torque-to-thrust
    ratio (m). A pusher thrusts along +X, with its reactive torque on L.

Control surfaces (linear part of eq 33)
    Thin-airfoil flap effectiveness τ, finite-wing lift-curve slope, strip
    theory over the surface's span (Nelson, *Flight Stability and Automatic
    Control*, 2nd ed., 1998, ch. 2: elevator, rudder and roll control; the
    aileron's C_lδa = 2 C_Lα τ/(S b) ∫ c y dy, here per aileron). Each surface is
    a force per radian along its panel's normal at the centroid of its strip, and
    its moments are r × F (:mod:`ftsizing.model.lifting_surfaces` gives the
    geometry of every layout): this gives Nelson's C_mδe = −V_H η τ C_Lα,t and
    C_nδr = −V_V η τ C_Lα,v when the surface spans its whole tail.

Drag of a deflected surface (even part of eq 33)
    Raymer, *Aircraft Design: A Conceptual Approach* (6th ed., 2018, ch. 12, the
    drag of deployed flaps): ΔC_D0 = F_flap (c_f/c) (S_flapped/S_ref) (δ − 10°),
    δ in degrees, F_flap = 0.0144 for plain flaps. Eq 33 needs d·|δ|: the even
    derivative is the secant of Raymer's law at the deflection limit (the drag
    at full deflection is exact, below it overestimated). The drag acts at the
    strip's centroid, so it yaws (ailerons, elevator halves) or pitches (rudder).
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.model.physics.rotor import moments, rotor_column

__all__ = [
    "AIRFOIL_EFFICIENCY",
    "PLAIN_FLAP_DRAG_FACTOR",
    "compare_derivatives",
    "cruise_drag",
    "flap_drag_secant",
    "flap_effectiveness",
    "induced_drag_coefficient",
    "lift_curve_slope",
    "moments",
    "rotor_column",
    "strip_integrals",
    "surface_column",
]

#: Section lift slope over 2π in the Helmholtz/DATCOM formula (Raymer ch. 12: "about 0.95").
AIRFOIL_EFFICIENCY = 0.95
#: Raymer's F_flap for plain flaps (0.0074 split flaps), per degree beyond 10° (ch. 12).
PLAIN_FLAP_DRAG_FACTOR = 0.0144
#: Raymer's law starts at 10° of deflection.
_FLAP_DRAG_ONSET_DEG = 10.0

X, Y, Z, L, M, N = range(6)


# ---------------------------------------------------------------- aerodynamics
def lift_curve_slope(aspect_ratio, *, airfoil_efficiency: float = AIRFOIL_EFFICIENCY):
    """Finite-wing lift-curve slope, per rad (Helmholtz; DATCOM; Raymer ch. 12).

    .. math:: C_{L\\alpha} = \\frac{2\\pi A}{2 + \\sqrt{4 + A^2/\\eta^2}}

    at low Mach number and no sweep (Raymer 6th ed., ch. 12, the subsonic lift-curve
    slope with β = 1, Λ = 0, exposed-area and fuselage factors 1).

    Parameters
    ----------
    aspect_ratio : float
        A = b²/S.
    airfoil_efficiency : float
        η = c_lα / 2π of the section.

    Returns
    -------
    float
    """
    A = aspect_ratio
    return 2.0 * np.pi * A / (2.0 + np.sqrt(4.0 + A**2 / airfoil_efficiency**2))


def flap_effectiveness(chord_ratio):
    """Flap effectiveness τ = ∂α_0/∂δ from thin-airfoil theory (Glauert).

    .. math:: \\tau = 1 - \\frac{\\theta_f - \\sin\\theta_f}{\\pi},\\quad
              \\cos\\theta_f = 2\\,\\frac{c_f}{c} - 1

    (Glauert's thin-airfoil theory of the cambered airfoil applied to a plain flap;
    Anderson, *Fundamentals of Aerodynamics*, ch. 4). Thin-airfoil theory ignores
    the boundary layer at the hinge: it gives more than the empirical curves
    (Nelson ch. 2; DATCOM's correction factor is not applied).

    Parameters
    ----------
    chord_ratio : float
        c_f / c in (0, 1].

    Returns
    -------
    float
    """
    theta = np.arccos(2.0 * chord_ratio - 1.0)
    return 1.0 - (theta - np.sin(theta)) / np.pi


def strip_integrals(span, area, taper, inner, outer):
    """∫c dy and ∫c y dy over one panel's strip [inner, outer]·s of a trapezoidal panel.

    The panel of span ``span`` (the semi-span s of a wing or tail, the height of a
    fin) and area ``area`` has root chord c_r = 2 S_panel/(s (1 + λ)) and
    c(y) = c_r (1 − (1 − λ) y/s) (the tapered wing of Nelson's C_lδa integral, ch. 2).

    Returns
    -------
    I0, I1 : float
        Strip area (m²) and its first moment about the root (m³).
    """
    root = 2.0 * area / (span * (1.0 + taper))
    y1, y2 = inner * span, outer * span
    k = (1.0 - taper) / span
    I0 = root * ((y2 - y1) - k * (y2**2 - y1**2) / 2.0)
    I1 = root * ((y2**2 - y1**2) / 2.0 - k * (y2**3 - y1**3) / 3.0)
    return I0, I1


def flap_drag_secant(chord_ratio, flapped_area, ref_area, limit_rad: float):
    """Even drag derivative ∂C_D/∂|δ| (per rad, on ``ref_area``): the secant of Raymer's law.

    .. math:: \\frac{\\Delta C_{D0}(\\delta_{max})}{\\delta_{max}} =
              \\frac{F_{flap} (c_f/c) (S_{flapped}/S_{ref}) (\\delta_{max,deg} - 10)}
                    {\\delta_{max}}

    Zero when the limit is 10° or less (Raymer's law starts there).
    """
    limit_deg = math.degrees(limit_rad)
    if limit_deg <= _FLAP_DRAG_ONSET_DEG:
        return 0.0 * chord_ratio
    return (
        PLAIN_FLAP_DRAG_FACTOR
        * chord_ratio
        * flapped_area
        / ref_area
        * (limit_deg - _FLAP_DRAG_ONSET_DEG)
        / limit_rad
    )


def induced_drag_coefficient(mass, g, q, area, span, oswald):
    """C_Di = C_L² / (π e A) with C_L = m g / (q S) and A = b² / S."""
    cl = mass * g / (q * area)
    return cl**2 / (np.pi * oswald * span**2 / area)


def cruise_drag(mass, g, speed, density, area, span, cd0, oswald):
    """Drag in steady level flight, D = q S C_D0 + (m g)² / (q π e b²), N.

    Classical parabolic polar (Anderson, *Aircraft Performance and Design*, 1999,
    §2.9) with C_L = m g/(q S).
    """
    q = 0.5 * density * speed**2
    return q * area * cd0 + (mass * g) ** 2 / (q * np.pi * oswald * span**2)


# ---------------------------------------------------------------- columns
def surface_column(q, *, lift_per_rad, drag_per_rad, position, normal):
    r"""Derivatives (6,) of a control surface, linear and even parts together.

    The lift increment of a deflection acts along the panel's ``normal`` at the
    centroid of the surface's strip, its drag along −X at the same point; the
    moments are r × F about the CG (:func:`moments`):

    .. math:: F_{lin} = q\,\frac{\partial (L/q)}{\partial \delta}\, n,\quad
              F_{even} = -q\,\frac{\partial (D/q)}{\partial |\delta|}\, e_x

    (strip theory, Nelson 1998 ch. 2; drag: Raymer 2018 ch. 12).

    Parameters
    ----------
    q : float
        Dynamic pressure ½ρv², Pa (0 in hover: no effort).
    lift_per_rad : float
        ∂(lift / q)/∂δ, m²: C_Lα τ ∫c dy (times the tail efficiency η).
    drag_per_rad : float
        ∂(drag / q)/∂|δ|, m².
    position : tuple of float
        Centroid of the surface's strip (x, y, z), m.
    normal : tuple of float
        Unit direction of the lift of a positive deflection: (0, 0, −1) on a flat
        panel (trailing edge down), (0, 1, 0) on a fin (trailing edge left, Nelson
        §2.6), (0, −σ sin Γ, −cos Γ) on a panel of dihedral Γ on side σ.

    Returns
    -------
    linear, even : ndarray, shape (6,)
        ``linear`` per rad of δ; ``even`` per rad of |δ| (drag on X and its moments).
    """
    lift = q * lift_per_rad
    linear = moments(tuple(n * lift for n in normal), position)
    even = moments((-q * drag_per_rad, 0.0 * lift, 0.0 * lift), position)
    return linear, even


# ---------------------------------------------------------------- against a published model
def compare_derivatives(
    estimated, published, *, published_thrust_up: bool = False, atol: float = 1e-12
) -> list[dict]:
    """Estimated against published derivatives, one row per derivative non-zero in either.

    Parameters
    ----------
    estimated, published : Vehicle
        Effectors are matched by name (those of ``published`` missing from
        ``estimated`` are an InputError).
    published_thrust_up : bool
        The published model writes lift-rotor thrust as +Z (the sizing paper's
        eq 83) where the estimate uses body axes (Z down, thrust −Z): its rotors'
        Z row is then compared with the sign flipped, and the row says so.
    atol : float
        Below this a derivative counts as zero.

    Returns
    -------
    list of dict
        ``effector``, ``axis``, ``part`` (``linear`` or ``even``, eq 33), ``estimated``,
        ``published`` (as printed), ``ratio`` (estimated / published in the estimate's
        convention; NaN where the published value is zero), ``note``.
    """
    from ftsizing.io.errors import InputError

    rows = []
    for e in published.effectors:
        if e.name not in estimated.names:
            raise InputError(
                f"{e.name} of {published.name} is not an effector of {estimated.name}", field="effector"
            )
        mine = estimated.effector(e.name)
        for a, axis in enumerate(("X", "Y", "Z", "L", "M", "N")):
            est_v, pub_v = float(mine.derivatives[a]), float(e.derivatives[a])
            if abs(est_v) <= atol and abs(pub_v) <= atol:
                continue
            note, ref = "", pub_v
            if published_thrust_up and e.kind == "rotor" and axis == "Z":
                ref, note = -pub_v, "published writes thrust as +Z"
            if abs(pub_v) <= atol:
                note = "not in the published model"
            rows.append(
                {
                    "effector": e.name,
                    "axis": axis,
                    "part": "even" if axis in mine.even else "linear",
                    "estimated": est_v,
                    "published": pub_v,
                    "ratio": est_v / ref if abs(ref) > atol else float("nan"),
                    "note": note,
                }
            )
    return rows
