"""An aerodynamics source per configuration: ``textbook`` (the default) or ``vlm``.

A configuration model chooses with ``aero: textbook | vlm``; the commands take
``--aero`` over it. Both give every control surface's column of the vehicle's
B (X Y Z L M N per rad of deflection, SI, ftsizing's body axes):

``textbook``
    :mod:`ftsizing.model.aero.textbook` (strip theory, Raymer's flap drag).
``vlm``
    The linear part from AVL through OptVL (:mod:`ftsizing.model.aero.vlm`) on the
    design's geometry (its ``geometry:`` block, or the classical layout built from
    its inputs, :mod:`ftsizing.model.aero.classical`); the even part (profile
    drag of a deflected surface, on the axes eq 33 makes even) stays Raymer's,
    since AVL gives induced drag only. The vehicle's state matrix gains AVL's
    stability derivatives (:func:`aero_state_matrix`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.io.variables import GRAVITY, MTOW, SPAN, WING_AREA, WING_MAC
from ftsizing.model.aero import textbook, vlm
from ftsizing.model.aero.axes import dimensional
from ftsizing.model.aero.classical import geometry_from_inputs
from ftsizing.model.aero.geometry import AeroGeometry, geometry_from_spec

__all__ = ["AERO_SOURCES", "AeroDerivatives", "aero_state_matrix", "design_geometry", "surface_derivatives"]

AERO_SOURCES = ("textbook", "vlm")


@dataclass(frozen=True)
class AeroDerivatives:
    """The control surfaces' derivatives of one source at one condition.

    Attributes
    ----------
    source : {'textbook', 'vlm'}
    effectors : tuple of str
        The surfaces, in the design's order.
    columns : ndarray, shape (6, n)
        X Y Z L M N per rad as the vehicle uses them (even axes: per rad of |δ|).
    even : ndarray of bool, shape (6, n)
        Where a column is even in δ (eq 33).
    q : float
        Dynamic pressure, Pa.
    reference : dict
        ``area_m2``, ``span_m``, ``chord_m`` and ``point_m`` (moment reference,
        AVL geometry axes) of the coefficients.
    solution : VlmSolution or None
        AVL's solution (``vlm`` only).
    """

    source: str
    effectors: tuple[str, ...]
    columns: np.ndarray
    even: np.ndarray
    q: float
    reference: dict
    solution: object = field(default=None, repr=False)


def design_geometry(design, values: dict | None = None) -> AeroGeometry:
    """The vortex-lattice geometry of a design: its ``geometry:`` block, or its classical layout.

    Parameters
    ----------
    design : Configuration
    values : dict, optional
        FAST-OAD name → SI value (default the design's inputs).

    Returns
    -------
    AeroGeometry
    """
    v = design.inputs if values is None else values
    names = [s.name for s in design.spec.surfaces]
    if not names:
        raise InputError(
            f"{design.name} has no control surfaces: the vlm source has nothing to compute",
            source=design.source,
            field="aero",
        )
    spec = getattr(design.spec, "geometry", None)
    if spec is not None:
        return geometry_from_spec(spec, names, design.source)
    return geometry_from_inputs(design.spec, v, design.source)


def _reference(design, v, geometry=None) -> dict:
    if geometry is not None:
        return {
            "area_m2": geometry.area,
            "span_m": geometry.span,
            "chord_m": geometry.chord,
            "point_m": list(geometry.point),
        }
    return {
        "area_m2": v[WING_AREA],
        "span_m": v[SPAN],
        "chord_m": v[WING_MAC],
        "point_m": [0.0, 0.0, 0.0],
    }


def surface_derivatives(design, values=None, *, speed: float, density: float, source: str) -> AeroDerivatives:
    """Every control surface's column from the chosen source.

    Parameters
    ----------
    design : Configuration
    values : dict, optional
        FAST-OAD name → SI value (default the design's inputs).
    speed, density : float
        The condition (m/s, kg/m³); level flight, C_L = m g / (q S_ref) for ``vlm``.
    source : {'textbook', 'vlm'}

    Returns
    -------
    AeroDerivatives

    Raises
    ------
    InputError
        An unknown source, a vlm source without OptVL or without a geometry.
    """
    if source not in AERO_SOURCES:
        raise InputError(
            f"unknown aerodynamics source {source!r}; expected one of {AERO_SOURCES}", field="aero"
        )
    v = design.inputs if values is None else values
    n = len(design.spec.surfaces)
    names = tuple(s.name for s in design.spec.surfaces)
    even = design.even_masks[:, :n]
    q = 0.5 * density * speed**2
    base = textbook.surface_columns(design, v, speed=speed, density=density)
    if source == "textbook":
        return AeroDerivatives(source, names, base, even, q, _reference(design, v))
    vlm.require_optvl(design.source)
    geometry = design_geometry(design, v)
    ref = _reference(design, v, geometry)
    if q == 0.0:
        return AeroDerivatives(source, names, base, even, q, ref)
    cl = v[MTOW] * v[GRAVITY] / (q * geometry.area)
    sol = vlm.solve(geometry, cl)
    coeffs = np.column_stack([sol.control(e) for e in names])
    linear = dimensional(coeffs, q, geometry.area, geometry.span, geometry.chord)
    return AeroDerivatives(source, names, np.where(even, base, linear), even, q, ref, sol)


def aero_state_matrix(
    A, derivs: AeroDerivatives, *, mass: float, inertia, speed: float, drag: float, g: float
):
    """The state matrix with AVL's stability derivatives added to the rigid body's.

    States u v w p q r φ θ ψ. For a state s among w (α = w/V), v (β = v/V) and p,
    q, r (AVL's p b/2V, q c/2V, r b/2V), the aerodynamic force and moment per unit
    of s is F_s = :func:`~ftsizing.model.aero.axes.dimensional` (∂C/∂s) · k_s with
    k = 1/V, 1/V, b/2V, c/2V, b/2V; then

    .. math:: \\dot u, \\dot v, \\dot w \\mathrel{+}= F_{s,XYZ}/m, \\qquad
              \\dot p, \\dot q, \\dot r \\mathrel{+}= I^{-1} F_{s,LMN}

    (Etkin and Reid, *Dynamics of Flight*, 3rd ed., 1996, ch. 4, the linear
    equations in dimensional derivatives). AVL's stability axes turn with α, the
    body-fixed axes of the state do not: the trimmed lift and drag add
    X_α = q S C_L and Z_α = −D (Nelson, *Flight Stability and Automatic Control*,
    1998, §3.5: C_Xα = C_L − C_Dα, C_Zα = −(C_Lα + C_D)). The speed derivatives are those of a
    dynamic pressure ∝ V² at trim (AVL is incompressible): X_u = −2D/(mV),
    Z_u = −2g/V, M_u = 0 (Nelson, *Flight Stability and Automatic Control*, 1998,
    §3.5 with C_Du = C_Lu = C_mu = 0).

    Parameters
    ----------
    A : ndarray, shape (9, 9)
        The rigid body's (:func:`~ftsizing.model.vehicle.rigid_body_state_matrix`).
    derivs : AeroDerivatives
        Of the ``vlm`` source (with its solution).
    mass : float
    inertia : ndarray, shape (3, 3)
    speed : float
    drag : float
        Trimmed drag, N.
    g : float
        Gravity, m/s² (trimmed lift m g).

    Returns
    -------
    ndarray, shape (9, 9)
    """
    sol = derivs.solution
    if sol is None:
        return A
    ref = derivs.reference
    S, b, c = ref["area_m2"], ref["span_m"], ref["chord_m"]
    out = np.array(A, dtype=float)
    Iinv = np.linalg.inv(np.asarray(inertia, dtype=float))
    per_unit = {
        "beta": (1, 1.0 / speed),
        "alpha": (2, 1.0 / speed),
        "p": (3, b / (2 * speed)),
        "q": (4, c / (2 * speed)),
        "r": (5, b / (2 * speed)),
    }
    for state, (col, k) in per_unit.items():
        F = dimensional(sol.stability[state], derivs.q, S, b, c) * k
        out[0:3, col] += F[:3] / mass
        out[3:6, col] += Iinv @ F[3:]
    # the body-fixed axes see the trimmed lift and drag turn with α (Nelson §3.5, C_Xα and C_Zα)
    out[0, 2] += derivs.q * S * sol.cl / (mass * speed)
    out[2, 2] += -drag / (mass * speed)
    out[0, 0] += -2.0 * drag / (mass * speed)
    out[2, 0] += -2.0 * g / speed
    return out
