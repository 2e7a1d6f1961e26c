"""FAST-UAV's hybrid VTOL as ftsizing sees it: names, defaults, the quadplane, the surfaces' mass.

The variables the hybrid block reads (FAST-UAV's names and units) and supplies (the control
surfaces FAST-UAV does not size, with documented defaults), the quadplane
:class:`~ftsizing.model.configuration.Configuration` the block estimates FAST-UAV's design
with, the failure cases' names, and :class:`ControlSurfacesMass`, the system that puts the
control surfaces' mass into FAST-UAV's MTOW. The block itself is
:class:`ftsizing.plugin.fastuav_hybrid.HybridFaultTolerance` (docs/fastuav.md).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.constants import g as G

from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.design_inputs import VARIABLES
from ftsizing.plugin.fastuav import spins_from_pattern

__all__ = [
    "FASTUAV_INPUTS",
    "FT",
    "SURFACES",
    "SURFACE_DEFAULTS",
    "SYSTEMS",
    "ControlSurfacesMass",
    "case_names",
    "hybrid_configuration",
    "lift_rotor_names",
    "with_hybrid_systems",
]

#: Prefix of the variables ftsizing adds to a FAST-UAV hybrid design.
FT = "data:fault_tolerance:hybrid"

_W, _HT, _VT = "data:geometry:wing", "data:geometry:tail:horizontal", "data:geometry:tail:vertical"
_MR, _FW = "data:propulsion:multirotor:propeller", "data:propulsion:fixedwing:propeller"
MTOW = "data:weight:mtow"
COG_X = "data:stability:CoG:x"
PROP_Y, PROP_XF, PROP_XR = (f"data:geometry:multirotor:propeller:{k}" for k in ("y", "x:front", "x:rear"))
PROP_NUMBER = f"{_MR}:number"
CRUISE_SPEED = "mission:sizing:main_route:cruise:speed:fixedwing"
CRUISE_ALTITUDE = "mission:sizing:main_route:cruise:altitude"
DISA = "mission:sizing:dISA"
TAKEOFF_ALTITUDE = "mission:sizing:main_route:takeoff:altitude"
MISC_MASS = "data:weight:misc:mass"

#: FAST-UAV's continuous inputs: name -> (units, description).
FASTUAV_INPUTS = {
    f"{_W}:surface": ("m**2", "wing reference area"),
    f"{_W}:span": ("m", "wing span"),
    f"{_W}:MAC:length": ("m", "wing mean aerodynamic chord"),
    f"{_W}:MAC:LE:x": ("m", "wing MAC leading edge, from the nose"),
    f"{_W}:root:chord": ("m", "wing root chord"),
    f"{_W}:tip:chord": ("m", "wing tip chord"),
    **{
        f"{t}:{k}": (u, f"{t.rsplit(':', 1)[1]} tail {d}")
        for t in (_HT, _VT)
        for k, u, d in (
            ("surface", "m**2", "area"),
            ("span", "m", "span (fin: height)"),
            ("arm", "m", "arm, wing AC to tail AC"),
            ("lambda", None, "taper ratio"),
        )
    },
    PROP_Y: ("m", "lift rotors' y"),
    PROP_XF: ("m", "front lift rotors' x from the nose"),
    PROP_XR: ("m", "rear lift rotors' x from the nose"),
    COG_X: ("m", "centre of gravity, from the nose"),
    f"{_MR}:thrust:takeoff": ("N", "max thrust of one lift rotor"),
    f"{_MR}:torque:takeoff": ("N*m", "lift rotor torque at max thrust"),
    f"{_FW}:thrust:climb": ("N", "pusher thrust at its sizing point (climb)"),
    f"{_FW}:torque:climb": ("N*m", "pusher torque at climb thrust"),
    "data:aerodynamics:CD0": (None, "parasitic drag coefficient"),
    "data:aerodynamics:CDi:e": (None, "Oswald efficiency"),
    MTOW: ("kg", "maximum takeoff weight"),
    CRUISE_SPEED: ("m/s", "cruise speed"),
    CRUISE_ALTITUDE: ("m", "cruise altitude"),
    DISA: ("K", "temperature offset from ISA"),
}
#: Control surfaces FAST-UAV does not size: ftsizing's inputs and their defaults
#: (the assumptions of models/fastuav_hybrid.yaml).
SURFACE_DEFAULTS = {
    f"{_W}:aileron:chord_ratio": 0.25,
    f"{_W}:aileron:span_ratio:inner": 0.5,
    f"{_W}:aileron:span_ratio:outer": 0.95,
    f"{_HT}:elevator:chord_ratio": 0.3,
    f"{_HT}:elevator:span_ratio:inner": 0.0,
    f"{_HT}:elevator:span_ratio:outer": 1.0,
    f"{_VT}:rudder:chord_ratio": 0.35,
    f"{_VT}:rudder:span_ratio:inner": 0.0,
    f"{_VT}:rudder:span_ratio:outer": 1.0,
    "data:aerodynamics:tail:efficiency": 0.9,
}
SURFACES = (
    ("ail_r", "aileron", "right"),
    ("ail_l", "aileron", "left"),
    ("elev_r", "elevator", "right"),
    ("elev_l", "elevator", "left"),
    ("rudder", "rudder", None),
)
_ARMS = (("fr", 1.0, 1.0), ("rr", -1.0, 1.0), ("rl", -1.0, -1.0), ("fl", 1.0, -1.0))  # (name, front?, side)
_SI = {
    "length": "m",
    "area": "m**2",
    "mass": "kg",
    "force": "N",
    "torque": "N*m",
    "dimensionless": "-",
    "inertia": "kg*m**2",
}
_TOL = 1e-6
#: Inputs of the hover cases (the lift rotors, the CoG they are placed about and the weight).
_HOVER_INPUTS = (f"{_MR}:thrust:takeoff", f"{_MR}:torque:takeoff", PROP_Y, PROP_XF, PROP_XR, COG_X, MTOW)
#: Inputs the control surfaces' areas follow.
_AREA_PREFIXES = (
    f"{_W}:surface",
    f"{_W}:span",
    f"{_W}:root",
    f"{_W}:tip",
    f"{_HT}:surface",
    f"{_HT}:span",
    f"{_HT}:lambda",
    f"{_VT}:surface",
    f"{_VT}:span",
    f"{_VT}:lambda",
    f"{_W}:aileron",
    f"{_HT}:elevator",
    f"{_VT}:rudder",
)
ALPHA = f"{FT}:requirement:alpha"
SERVO_MASS = f"{FT}:control_surfaces:servo:mass"
SURFACE_AREAL_MASS = f"{FT}:control_surfaces:areal_mass"
OTHER_MISC = f"{FT}:misc:mass:other"


#: The two ftsizing systems of a FAST-UAV hybrid configuration, and the FAST-UAV system each
#: goes before (None: at the end). FAST-UAV's solver makes one pass, so the surfaces' mass
#: must be computed before its MTOW sum.
SYSTEMS = {
    "control_surfaces": ({"id": "ftsizing.fastuav.control_surfaces"}, "mtow"),
    "fault_tolerance": ({"id": "ftsizing.fastuav.hybrid_fault_tolerance"}, None),
}


def with_hybrid_systems(conf: dict, **block_options) -> dict:
    """A FAST-UAV hybrid configuration (a dict) with :data:`SYSTEMS` placed in its ``model:``.

    ``block_options`` go to the fault-tolerance block (``spin_pattern``, ``alpha``...).
    """
    model = {k: v for k, v in conf["model"].items() if k not in SYSTEMS}
    for name, (system, before) in SYSTEMS.items():
        system = {**system, **(block_options if name == "fault_tolerance" else {})}
        keys = list(model)
        at = keys.index(before) if before in keys else len(keys)
        model = {**{k: model[k] for k in keys[:at]}, name: system, **{k: model[k] for k in keys[at:]}}
    return {**conf, "model": model}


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


def hybrid_configuration(spins, lock_deg: float = 25.0):
    """The quadplane :class:`~ftsizing.model.configuration.Configuration` of FAST-UAV's hybrid.

    Values are placeholders (every compute passes FAST-UAV's); the structure is fixed:
    the five surfaces of :data:`SURFACES` (limits ± ``lock_deg``), a pusher (spin +1) and
    the lift rotors of :func:`lift_rotor_names` with ``spins``.
    """
    spins = np.asarray(spins, dtype=float)
    unit = {
        f"{_W}:surface": 1.0,
        f"{_W}:span": 4.0,
        f"{_W}:MAC:length": 0.25,
        f"{_W}:lambda": 1.0,
        "data:aerodynamics:CD0": 0.03,
        "data:aerodynamics:CDi:e": 0.7,
        MTOW: 10.0,
        **{
            f"{t}:{k}": v
            for t in (_HT, _VT)
            for k, v in (("surface", 0.2), ("span", 0.8), ("arm", 0.7), ("lambda", 1.0))
        },
        f"{_MR}:thrust:takeoff": 40.0,
        f"{_MR}:torque:takeoff": 1.0,
        f"{_FW}:thrust:max": 40.0,
        f"{_FW}:torque_to_thrust": 0.05,
        **SURFACE_DEFAULTS,
        # the authority indices do not use the inertia (only the rank test's A would)
        **{f"data:weight:inertia:{k}": 1.0 for k in ("Ixx", "Iyy", "Izz")},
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
        "inputs": {k: {"value": v, "units": _SI[VARIABLES[k][0]]} for k, v in unit.items()},
        "surfaces": surfaces,
        "rotors": rotors,
        "conditions": [{"name": "cruise", "speed_m_s": 16.0}, {"name": "hover", "speed_m_s": 0.0}],
    }
    return configuration_from_data(data, source="ftsizing.plugin.fastuav_hybrid")


def _config_values(x: dict) -> dict:
    """FAST-UAV values (SI, complex-step safe) → the configuration's inputs."""
    v = {
        k: x[k]
        for k in (
            f"{_W}:surface",
            f"{_W}:span",
            f"{_W}:MAC:length",
            "data:aerodynamics:CD0",
            "data:aerodynamics:CDi:e",
            MTOW,
            f"{_MR}:thrust:takeoff",
            f"{_MR}:torque:takeoff",
            *SURFACE_DEFAULTS,
        )
    }
    v[f"{_W}:lambda"] = x[f"{_W}:tip:chord"] / x[f"{_W}:root:chord"]
    wing_ac = x[f"{_W}:MAC:LE:x"] + 0.25 * x[f"{_W}:MAC:length"]
    for t in (_HT, _VT):
        for k in ("surface", "span", "lambda"):
            v[f"{t}:{k}"] = x[f"{t}:{k}"]
        v[f"{t}:arm"] = x[f"{t}:arm"] + wing_ac - x[COG_X]  # FAST-UAV's arm is from the wing's AC
    v[f"{_FW}:thrust:max"] = x[f"{_FW}:thrust:climb"]
    v[f"{_FW}:torque_to_thrust"] = x[f"{_FW}:torque:climb"] / x[f"{_FW}:thrust:climb"]
    v["data:environment:gravity"], v["data:environment:air_density"] = G, 1.225
    return v


def _rotor_xy(x: dict, names) -> dict:
    """Lift-rotor positions in body axes (x forward of the CoG, y right), m."""
    per_arm = len(names) // 4
    out = {}
    for i, name in enumerate(names):
        _, front, side = _ARMS[i // per_arm]
        xs = x[PROP_XF] if front > 0 else x[PROP_XR]
        out[name] = (x[COG_X] - xs, side * x[PROP_Y])
    return out


class ControlSurfacesMass(om.ExplicitComponent):
    r"""The control surfaces FAST-UAV does not size: their area and mass, in FAST-UAV's misc mass.

    .. math::

        S_{cs} = \sum_s (c_f/c)_s \int_{\eta_i b}^{\eta_o b} c\,dy,\qquad
        m_{cs} = n_s\,m_{servo} + \sigma_{hinge} S_{cs}

    (each surface's strip of its trapezoidal wing or tail,
    :func:`~ftsizing.model.estimation.strip_integrals`; five surfaces). The surfaces' skin
    is already in FAST-UAV's wing and tail masses (area × areal density), so only the
    servos (55 g each, assumed) and hinges and reinforcement (0.5 kg/m², assumed) are
    added. FAST-UAV's MTOW sums ``data:weight:misc:mass`` (its input for non-modelled
    parts); this system writes it, as the surfaces' mass plus
    ``data:fault_tolerance:hybrid:misc:mass:other`` (the rest of the user's misc mass), and
    must come before FAST-UAV's ``mtow`` system: FAST-UAV's solver makes one pass (its first
    residuals are NaN), so the MTOW sees only what was computed before it.

    Drag: FAST-UAV's CD0 is the sum of its wing, tail and fuselage outputs, with no input a
    system could add to without renaming; the profile drag of the surfaces' area is in
    those already, and a deflected surface's drag (Raymer's plain-flap law, zero below
    10°) is in the cruise cases' even terms (eq 33), not in FAST-UAV's cruise CD0.

    Partials: complex step.
    """

    def setup(self):
        for name in (
            f"{_W}:surface",
            f"{_W}:span",
            f"{_W}:root:chord",
            f"{_W}:tip:chord",
            *(f"{t}:{k}" for t in (_HT, _VT) for k in ("surface", "span", "lambda")),
        ):
            units, desc = FASTUAV_INPUTS[name]
            self.add_input(name, val=np.nan, units=units, desc=desc)
        for name, value in SURFACE_DEFAULTS.items():
            if ":span_ratio:" in name or name.endswith("chord_ratio"):
                self.add_input(
                    name, val=value, units=None, desc="(ftsizing) control surface, default assumed"
                )
        self.add_input(SERVO_MASS, val=0.055, units="kg", desc="servo mass per control surface (assumed)")
        self.add_input(
            SURFACE_AREAL_MASS,
            val=0.5,
            units="kg/m**2",
            desc="hinge and reinforcement mass per m² of control surface (assumed)",
        )
        self.add_input(OTHER_MISC, val=0.0, units="kg", desc="the rest of FAST-UAV's misc mass")
        self.add_output(
            f"{FT}:control_surfaces:area", val=0.0, units="m**2", desc="area of the five control surfaces"
        )
        self.add_output(
            f"{FT}:control_surfaces:mass",
            val=0.0,
            units="kg",
            desc="servos, hinges and reinforcement of the control surfaces",
        )
        self.add_output(
            MISC_MASS, val=0.0, units="kg", desc="miscellaneous mass: control surfaces (ftsizing) + other"
        )
        self._config = hybrid_configuration(spins_from_pattern("NPNP"))
        self.declare_partials("*", "*", method="cs")

    def compute(self, inputs, outputs):
        x = {k: inputs[k][0] for k in inputs}
        v = dict(x)
        v[f"{_W}:lambda"] = x[f"{_W}:tip:chord"] / x[f"{_W}:root:chord"]
        areas = self._config.surface_areas(v)
        area = sum(areas[s] for s, _, _ in SURFACES)
        mass = len(SURFACES) * x[SERVO_MASS] + x[SURFACE_AREAL_MASS] * area
        outputs[f"{FT}:control_surfaces:area"] = area
        outputs[f"{FT}:control_surfaces:mass"] = mass
        outputs[MISC_MASS] = mass + x[OTHER_MISC]
