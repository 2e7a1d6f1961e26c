"""The physics of the XDSM boxes, free of OpenMDAO: initial sizing, masses, cruise drag.

The drag polar (``cruise_drag``, ``induced_drag_coefficient``) lives in the model layer
(:mod:`ftsizing.model.estimation`), which the configuration families share; it is
re-exported here.

The components of :mod:`ftsizing.mdao` wrap these functions; the calibration of
:mod:`ftsizing.mdao.disciplines.calibration` calls them directly. The laws and their sources
are in the docstrings of :mod:`~ftsizing.mdao.boxes.initial_sizing`,
:mod:`~ftsizing.mdao.boxes.mass` and :mod:`~ftsizing.mdao.boxes.nominal_trim`.
"""

from __future__ import annotations

import numpy as np

from ftsizing.mdao.variables import MTOW
from ftsizing.model.estimation import cruise_drag, induced_drag_coefficient

__all__ = [
    "cruise_drag",
    "effector_masses",
    "induced_drag_coefficient",
    "initial_specifications",
    "rotor_mass",
    "surface_mass",
]


def initial_specifications(layout, values: dict, g: float):
    """Initial (K = 1) specification and position of every effector.

    Parameters
    ----------
    layout : Layout
    values : dict
        By FAST-OAD name: MTOW, the effector groups' ratios, parent areas and arms.
    g : float
        Gravity, m/s².

    Returns
    -------
    spec, x, y : ndarray, shape (m,)
        Area (m²) of surfaces or max thrust (N) of rotors; rotor positions (m).
    """
    m = layout.m
    spec, x, y = np.zeros(m), np.zeros(m), np.zeros(m)
    mtow = float(np.asarray(values[MTOW]).reshape(-1)[0])
    for f in layout.groups:
        cols = list(f.columns)
        ratio = float(np.asarray(values[f.ratio_name]).reshape(-1)[0])
        if f.kind == "surface":
            spec[cols] = ratio * float(np.asarray(values[f.parent_area_name]).reshape(-1)[0])
        else:
            spec[cols] = ratio * mtow * g / f.size
            if f.has_position:
                x[cols] = float(np.asarray(values[f.arm_name("x")]).reshape(-1)[0]) * f.pattern_x
                y[cols] = float(np.asarray(values[f.arm_name("y")]).reshape(-1)[0]) * f.pattern_y
    return spec, x, y


#: Exponents of the laws above (similarity, not fitted numbers).
PROPELLER_EXP = 1.5
MOTOR_EXP = 1.5 * 3.0 / 3.5
ESC_EXP = 1.0
SERVO_EXP = 1.5 * 3.0 / 3.5


def rotor_mass(f, ref: dict):
    """Propeller + motor + ESC mass (kg) of rotors of max thrust ``f`` (N), and d/df."""
    r = np.asarray(f, dtype=float) / ref["max_thrust_N"]
    terms = ((ref["propeller_kg"], PROPELLER_EXP), (ref["motor_kg"], MOTOR_EXP), (ref["esc_kg"], ESC_EXP))
    mass = sum(m0 * r**e for m0, e in terms)
    dmass = sum(m0 * e * r ** (e - 1) for m0, e in terms) / ref["max_thrust_N"]
    return mass, dmass


def rotor_mass_reference_partials(f, ref: dict) -> dict:
    """d m_rotor / d (reference data), keyed like ``ref``."""
    r = np.asarray(f, dtype=float) / ref["max_thrust_N"]
    terms = ((ref["propeller_kg"], PROPELLER_EXP), (ref["motor_kg"], MOTOR_EXP), (ref["esc_kg"], ESC_EXP))
    return {
        "propeller_kg": r**PROPELLER_EXP,
        "motor_kg": r**MOTOR_EXP,
        "esc_kg": r**ESC_EXP,
        "max_thrust_N": -sum(m0 * e * r**e for m0, e in terms) / ref["max_thrust_N"],
    }


def surface_mass_reference_partials(S, ref: dict) -> dict:
    """d m_surface / d (reference data), keyed like ``ref``."""
    S = np.asarray(S, dtype=float)
    r = S / ref["servo_area_m2"]
    return {
        "areal_density_kg_m2": S,
        "servo_kg": r**SERVO_EXP,
        "servo_area_m2": -ref["servo_kg"] * SERVO_EXP * r**SERVO_EXP / ref["servo_area_m2"],
    }


def surface_mass(S, ref: dict):
    """Panel + servo mass (kg) of control surfaces of area ``S`` (m²), and d/dS."""
    S = np.asarray(S, dtype=float)
    r = S / ref["servo_area_m2"]
    mass = ref["areal_density_kg_m2"] * S + ref["servo_kg"] * r**SERVO_EXP
    dservo = ref["servo_kg"] * SERVO_EXP * r ** (SERVO_EXP - 1) / ref["servo_area_m2"]
    dmass = ref["areal_density_kg_m2"] + dservo
    return mass, dmass


def effector_masses(layout, spec, mass_model: dict) -> np.ndarray:
    """Mass of every effector (m,) from its specification (area or max thrust)."""
    out = np.zeros(layout.m)
    for f in layout.groups:
        cols = list(f.columns)
        law = surface_mass if f.kind == "surface" else rotor_mass
        out[cols] = law(np.asarray(spec)[cols], mass_model[f.kind])[0]
    return out
