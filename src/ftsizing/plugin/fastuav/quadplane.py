"""FAST-UAV's hybrid VTOL as ftsizing sees it: the quadplane, its failure cases, its efforts.

The quadplane :class:`~ftsizing.model.configuration.Configuration` the hybrid block
estimates FAST-UAV's design with (:func:`hybrid_configuration`), the failure cases' names
(:func:`case_names`), and the two conditions' efforts from FAST-UAV's values:
:func:`hover_efforts` (the lift rotors, the weight) and :func:`cruise_efforts` (the
surfaces and the pusher, the drag). Free of OpenMDAO; the boxes that use it are in
:mod:`ftsizing.plugin.fastuav.hybrid` (docs/fastuav.md).
"""

from __future__ import annotations

import numpy as np
from scipy.constants import g as G

from ftsizing.io.errors import InputError
from ftsizing.io.units import si_units
from ftsizing.io.variables import AIR_DENSITY, GRAVITY, INERTIA, SPAN_RATIO_INNER, SPAN_RATIO_OUTER
from ftsizing.model import estimation as est
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.design_inputs import VARIABLES
from ftsizing.plugin.fastuav.multirotor import spins_from_pattern
from ftsizing.plugin.fastuav.names import (
    CD0,
    COG_X,
    CRUISE_SPEED,
    FASTUAV_INPUTS,
    HORIZONTAL_TAIL,
    LIFT_THRUST,
    LIFT_TORQUE,
    MTOW,
    OSWALD,
    PROP_XF,
    PROP_XR,
    PROP_Y,
    PUSHER_PROPELLER,
    PUSHER_THRUST,
    PUSHER_TORQUE,
    SURFACE_DEFAULTS,
    VERTICAL_TAIL,
    WING,
)

__all__ = [
    "HOVER_INPUTS",
    "PLACEHOLDERS",
    "SURFACES",
    "airframe_placeholders",
    "case_names",
    "check_surface_ratios",
    "configuration_values",
    "cruise_efforts",
    "hover_efforts",
    "hybrid_configuration",
    "lift_rotor_names",
    "lift_rotor_positions",
]

SURFACES = (
    ("ail_r", "aileron", "right"),
    ("ail_l", "aileron", "left"),
    ("elev_r", "elevator", "right"),
    ("elev_l", "elevator", "left"),
    ("rudder", "rudder", None),
)
_ARMS = (("fr", 1.0, 1.0), ("rr", -1.0, 1.0), ("rl", -1.0, -1.0), ("fl", 1.0, -1.0))  # (name, front?, side)
#: Rounding allowed on the surfaces' chord and span ratios (a finite-difference step may
#: cross 0 or 1).
_TOL = 1e-6
#: Inputs of the hover cases (the lift rotors, the CoG they are placed about and the weight).
HOVER_INPUTS = (LIFT_THRUST, LIFT_TORQUE, PROP_Y, PROP_XF, PROP_XR, COG_X, MTOW)
#: Finite values of FAST-UAV's inputs a condition does not read (a hover box has no wing
#: input, a cruise box no lift rotor), so that the configuration's estimate is defined;
#: the condition's efforts do not depend on them.
PLACEHOLDERS = {
    **{name: 1.0 for name in FASTUAV_INPUTS},
    f"{WING}:span": 4.0,
    f"{WING}:MAC:length": 0.25,
    CD0: 0.03,
    OSWALD: 0.7,
    MTOW: 10.0,
    LIFT_THRUST: 40.0,
    PUSHER_THRUST: 40.0,
    PUSHER_TORQUE: 2.0,
    CRUISE_SPEED: 16.0,
    **SURFACE_DEFAULTS,
}


def lift_rotor_names(n: int) -> tuple[str, ...]:
    """FR, RR, RL, FL (4 rotors) or each arm's upper and lower rotor (8, coaxial)."""
    if n == 4:
        return tuple(f"lift_{a}" for a, _, _ in _ARMS)
    return tuple(f"lift_{a}_{k}" for a, _, _ in _ARMS for k in ("up", "low"))


def case_names(spin_pattern: str = "NPNP", lock_deg: float = 25.0) -> tuple[list[str], list[str]]:
    """The failure cases in output order: (hover rotor losses, cruise surface locks)."""
    n = spins_from_pattern(spin_pattern).size
    hover = [f"{r}:loss" for r in lift_rotor_names(n)]
    cruise = [f"{s}:lock@{sign}{lock_deg:g}deg" for s, _, _ in SURFACES for sign in "+-"]
    return hover, cruise


def airframe_placeholders() -> dict[str, float]:
    """Placeholder values of the wing's, the tails' and the drag's inputs, SI.

    The configurations of FAST-UAV's hybrid and fixed wing are built once with these
    values for their structure; every compute passes FAST-UAV's own values.

    Returns
    -------
    dict
        FAST-OAD name -> value.
    """
    return {
        f"{WING}:surface": 1.0,
        f"{WING}:span": 4.0,
        f"{WING}:MAC:length": 0.25,
        f"{WING}:lambda": 1.0,
        CD0: 0.03,
        OSWALD: 0.7,
        MTOW: 10.0,
        **{
            f"{t}:{k}": v
            for t in (HORIZONTAL_TAIL, VERTICAL_TAIL)
            for k, v in (("surface", 0.2), ("span", 0.8), ("arm", 0.7), ("lambda", 1.0))
        },
    }


def hybrid_configuration(spins, lock_deg: float = 25.0):
    """The quadplane :class:`~ftsizing.model.configuration.Configuration` of FAST-UAV's hybrid.

    Values are placeholders (every compute passes FAST-UAV's); the structure is fixed:
    the five surfaces of :data:`SURFACES` (limits ± ``lock_deg``), a pusher (spin +1) and
    the lift rotors of :func:`lift_rotor_names` with ``spins``.
    """
    spins = np.asarray(spins, dtype=float)
    unit = {
        **airframe_placeholders(),
        LIFT_THRUST: 40.0,
        LIFT_TORQUE: 1.0,
        f"{PUSHER_PROPELLER}:thrust:max": 40.0,
        f"{PUSHER_PROPELLER}:torque_to_thrust": 0.05,
        **SURFACE_DEFAULTS,
        # the authority indices do not use the inertia (only the rank test's A would)
        **{INERTIA[k]: 1.0 for k in ("Ixx", "Iyy", "Izz")},
    }
    rotors = [{"name": "pusher", "role": "forward", "spin": 1}]
    for name, s in zip(lift_rotor_names(spins.size), spins):
        rotors.append({"name": name, "role": "vtol", "x_m": 0.5, "y_m": 0.5, "spin": int(s)})
    surfaces = [
        {"name": n, "type": t, **({"side": side} if side else {}), "limits_deg": [-lock_deg, lock_deg]}
        for n, t, side in SURFACES
    ]
    data = {
        "configuration": "quadplane",
        "name": "fastuav_hybrid_block",
        "inputs": {k: {"value": v, "units": si_units(VARIABLES[k][0]) or "-"} for k, v in unit.items()},
        "surfaces": surfaces,
        "rotors": rotors,
        "conditions": [{"name": "cruise", "speed_m_s": 16.0}, {"name": "hover", "speed_m_s": 0.0}],
    }
    return configuration_from_data(data, source="ftsizing.plugin.fastuav.hybrid")


def configuration_values(x: dict) -> dict:
    """FAST-UAV values (SI, complex-step safe) → the inputs of :func:`hybrid_configuration`.

    The wing taper is tip / root chord; FAST-UAV's tail arms run from the wing's
    aerodynamic centre (MAC leading edge + MAC/4), the configuration's from the CoG; the
    pusher's max thrust and torque ratio are its climb thrust and torque over thrust.

    Parameters
    ----------
    x : dict
        Every name of :data:`~ftsizing.plugin.fastuav.names.FASTUAV_INPUTS` and
        :data:`~ftsizing.plugin.fastuav.names.SURFACE_DEFAULTS` → value.

    Returns
    -------
    dict
        The configuration's inputs (FAST-OAD names, SI).
    """
    v = {
        k: x[k]
        for k in (
            f"{WING}:surface",
            f"{WING}:span",
            f"{WING}:MAC:length",
            CD0,
            OSWALD,
            MTOW,
            LIFT_THRUST,
            LIFT_TORQUE,
            *SURFACE_DEFAULTS,
        )
    }
    v[f"{WING}:lambda"] = x[f"{WING}:tip:chord"] / x[f"{WING}:root:chord"]
    wing_ac = x[f"{WING}:MAC:LE:x"] + 0.25 * x[f"{WING}:MAC:length"]
    for t in (HORIZONTAL_TAIL, VERTICAL_TAIL):
        for k in ("surface", "span", "lambda"):
            v[f"{t}:{k}"] = x[f"{t}:{k}"]
        v[f"{t}:arm"] = x[f"{t}:arm"] + wing_ac - x[COG_X]  # FAST-UAV's arm is from the wing's AC
    v[f"{PUSHER_PROPELLER}:thrust:max"] = x[PUSHER_THRUST]
    v[f"{PUSHER_PROPELLER}:torque_to_thrust"] = x[PUSHER_TORQUE] / x[PUSHER_THRUST]
    v[GRAVITY], v[AIR_DENSITY] = G, 1.225
    return v


def lift_rotor_positions(x: dict, names) -> dict:
    """Lift-rotor positions in body axes (x forward of the CoG, y right), m.

    Parameters
    ----------
    x : dict
        FAST-UAV's lift-rotor positions (y, x front and rear, from the nose) and CoG.
    names : sequence of str
        :func:`lift_rotor_names`: FR RR RL FL, each arm's rotors in turn.

    Returns
    -------
    dict
        Rotor name → (x, y), m.
    """
    per_arm = len(names) // 4
    out = {}
    for i, name in enumerate(names):
        _, front, side = _ARMS[i // per_arm]
        xs = x[PROP_XF] if front > 0 else x[PROP_XR]
        out[name] = (x[COG_X] - xs, side * x[PROP_Y])
    return out


def check_surface_ratios(x: dict) -> None:
    """Raise :class:`~ftsizing.io.errors.InputError` on a chord ratio outside (0, 1] or a span
    strip outside 0 <= inner < outer <= 1 (to rounding, :data:`_TOL`)."""
    for k in SURFACE_DEFAULTS:
        if k.endswith("chord_ratio") and not 0.0 < x[k] <= 1.0 + _TOL:
            raise InputError(f"expected 0 < chord ratio <= 1, got {x[k]}", field=k)
    for p in (f"{WING}:aileron", f"{HORIZONTAL_TAIL}:elevator", f"{VERTICAL_TAIL}:rudder"):
        lo, hi = x[f"{p}:{SPAN_RATIO_INNER}"], x[f"{p}:{SPAN_RATIO_OUTER}"]
        if not -_TOL <= lo < hi <= 1.0 + _TOL:  # (a finite-difference step may cross 0 or 1)
            raise InputError(
                f"expected 0 <= inner < outer <= 1, got {lo}, {hi}",
                field=f"{p}:{SPAN_RATIO_INNER}",
            )


def hover_efforts(config, x: dict, lift: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    r"""Hover effectiveness of the lift rotors and the weight to hold (sizing paper eqs 34-36).

    Each lift rotor's column is eq 34-36's with a thrust along −Z at its position about
    the CoG (:func:`lift_rotor_positions`); in hover (q = 0) the surfaces give nothing and
    the pusher is idle, so only the lift columns are kept, and u0 = (0, 0, −MTOW g, 0, 0, 0).
    Complex-step safe.

    Parameters
    ----------
    config : Configuration
        :func:`hybrid_configuration`.
    x : dict
        FAST-UAV's values (:data:`HOVER_INPUTS`; the others are not read, any finite value).
    lift : tuple of str
        :func:`lift_rotor_names`.

    Returns
    -------
    B : ndarray (6, n_lift)
    u0 : ndarray (6,)
    """
    v = configuration_values({**PLACEHOLDERS, **x})
    cols = [config.effector_names.index(n) for n in lift]
    B = config.effectiveness(v, speed=0.0, density=1.0, rotor_xy=lift_rotor_positions(x, lift))[:, cols]
    u0 = np.zeros(6, dtype=B.dtype)
    u0[2] = -x[MTOW] * G
    return B, u0


def cruise_efforts(config, x: dict, density) -> tuple[np.ndarray, np.ndarray]:
    r"""Cruise effectiveness of the surfaces and the pusher, and the drag to hold.

    The surfaces' columns by strip theory at q = ½ ρ V² (sizing paper eq 37), the
    pusher's along +X (eqs 34-36); u0 = (D, 0, 0, 0, 0, 0) with the cruise drag
    D = q S (C_D0 + C_L² / (π e A)), C_L = MTOW g / (q S)
    (:func:`~ftsizing.model.estimation.cruise_drag`). Complex-step safe.

    Parameters
    ----------
    config : Configuration
        :func:`hybrid_configuration`.
    x : dict
        FAST-UAV's values and the control surfaces' (the lift rotors' are not read).
    density : float or complex
        ρ at the cruise altitude, kg/m³.

    Returns
    -------
    B : ndarray (6, 6)
        Columns ail_r ail_l elev_r elev_l rudder pusher.
    u0 : ndarray (6,)
    """
    x = {**PLACEHOLDERS, **x}
    names = config.effector_names
    cols = [names.index(n) for n in (*(s for s, _, _ in SURFACES), "pusher")]
    speed = x[CRUISE_SPEED]
    B = config.effectiveness(configuration_values(x), speed=speed, density=density)[:, cols]
    u0 = np.zeros(6, dtype=B.dtype)
    wing = x[f"{WING}:surface"], x[f"{WING}:span"]
    u0[0] = est.cruise_drag(x[MTOW], G, speed, density, *wing, x[CD0], x[OSWALD])
    return B, u0
