"""Moments of inertia of a configuration, estimated from its masses and geometry.

Used when a configuration file does not give ``data:weight:inertia:Ixx``,
``Iyy``, ``Izz`` (all three, or none).

multirotor
    Point masses and simple bodies: each rotor unit (propeller + motor + ESC) a
    point mass at its (x, y); each arm a slender rod from the centre to its rotor
    (m l²/3 about the axes across it); the rest of the mass (MTOW minus units and
    arms) a uniform solid sphere of radius ``data:geometry:body:radius``
    (2/5 m r²).
quadplane, fixed_wing
    The airframe by non-dimensional radii of gyration (Raymer, *Aircraft Design:
    A Conceptual Approach*, the moments-of-inertia estimate of its stability
    chapter, after Roskam, *Airplane Design* Part V), for a high-wing light
    monoplane R̄x = 0.242, R̄y = 0.397, R̄z = 0.393:

        I_xx = m (b R̄x / 2)²,  I_yy = m (L R̄y / 2)²,  I_zz = m ((b + L)/2 · R̄z / 2)²,

    with b the span and L ``data:geometry:fuselage:length``; plus the lift rotors
    (quadplane) as point masses, their units' mass taken out of the airframe's.
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.io.variables import ARMS_MASS, BODY_RADIUS, FUSELAGE_LENGTH, LIFT_UNIT_WEIGHT, MTOW, SPAN

__all__ = ["RADII_OF_GYRATION", "estimate_inertia"]

#: Raymer / Roskam radii of gyration of a high-wing light monoplane (R̄x, R̄y, R̄z).
RADII_OF_GYRATION = (0.242, 0.397, 0.393)
_UNIT = ("propeller", "motor", "esc")
_W = LIFT_UNIT_WEIGHT


def _need(config, v, names, why):
    for n in names:
        if n not in v:
            raise InputError(
                f"no inertia given (data:weight:inertia:Ixx, Iyy, Izz) and {n} is missing "
                f"to estimate it ({why})",
                source=config.source,
                field=f"inputs.{n}",
            )


def _rotor_units(config, v):
    """Point masses (kg) and (x, y) of the lift rotor units."""
    lift = [r for r in config.spec.rotors if r.role == "vtol"]
    if not lift:
        return 0.0, np.zeros((0, 2))
    names = [f"{_W}:{p}:mass" for p in _UNIT]
    _need(config, v, names, "lift rotor units as point masses")
    unit = sum(v[n] for n in names)
    xy = config.rotor_positions(v)
    return unit, np.array([xy[r.name] for r in lift], dtype=float)


def estimate_inertia(config, v: dict) -> np.ndarray:
    """The 3×3 inertia (kg·m², body axes, no products) of ``config`` with inputs ``v``.

    Raises
    ------
    InputError
        When a mass or a length the estimate needs is missing (named).
    """
    mtow = v[MTOW]
    unit, xy = _rotor_units(config, v)
    n = xy.shape[0]
    x2, y2 = (xy[:, 0] ** 2).sum(), (xy[:, 1] ** 2).sum()
    I = np.diag([unit * y2, unit * x2, unit * (x2 + y2)])
    rest = mtow - unit * n
    if config.family == "multirotor":
        _need(
            config,
            v,
            [ARMS_MASS, BODY_RADIUS],
            "arms as rods, the body as a sphere",
        )
        arms = v[ARMS_MASS] / n
        I += np.diag([arms * y2 / 3, arms * x2 / 3, arms * (x2 + y2) / 3])
        rest -= arms * n
        I += np.eye(3) * 0.4 * rest * v[BODY_RADIUS] ** 2
    else:
        _need(config, v, [FUSELAGE_LENGTH], "Raymer's radii of gyration")
        b, L = v[SPAN], v[FUSELAGE_LENGTH]
        rx, ry, rz = RADII_OF_GYRATION
        I += np.diag([rest * (b * rx / 2) ** 2, rest * (L * ry / 2) ** 2, rest * ((b + L) / 2 * rz / 2) ** 2])
    if rest <= 0:
        raise InputError(
            f"the rotor units and arms ({mtow - rest:.3g} kg) weigh more than the MTOW",
            source=config.source,
            field="inputs.data:weight:mtow",
        )
    return I
