"""The variable names the FAST-UAV adapters read and write, in one place.

FAST-UAV's own names (``fastuav==0.2.0b0``'s model files) come first: the adapters read
them as they are, with FAST-UAV's units, so that a block added to a FAST-UAV
configuration needs no ``connections:`` and no renaming. Then the names ftsizing adds
(prefixes :data:`FT_MULTIROTOR` and :data:`FT_HYBRID`), and the control-surface inputs
FAST-UAV does not size, with their documented defaults (:data:`SURFACE_DEFAULTS`).
"""

from __future__ import annotations

__all__ = [
    "ARMS_LENGTH",
    "ARMS_NUMBER",
    "COG_X",
    "CRUISE_AIR_DENSITY",
    "CRUISE_ALTITUDE",
    "CRUISE_SPEED",
    "DISA",
    "FASTUAV_INPUTS",
    "FT_HYBRID",
    "FT_MULTIROTOR",
    "HORIZONTAL_TAIL",
    "HYBRID_ALPHA",
    "LIFT_PROPELLER",
    "LIFT_THRUST",
    "LIFT_TORQUE",
    "MISC_MASS",
    "MTOW",
    "MULTIROTOR_ALPHA",
    "MULTIROTOR_SPIN",
    "OSWALD",
    "OTHER_MISC",
    "PROP_NUMBER",
    "PROP_XF",
    "PROP_XR",
    "PROP_Y",
    "PUSHER_PROPELLER",
    "PUSHER_THRUST",
    "PUSHER_TORQUE",
    "SERVO_MASS",
    "SURFACE_AREAL_MASS",
    "SURFACE_DEFAULTS",
    "TAKEOFF_ALTITUDE",
    "VERTICAL_TAIL",
    "WING",
]

# ---------------------------------------------------------------- FAST-UAV's names
#: Multirotor geometry: arm length (D/2 / sin(π/N_arms)), m, and number of arms.
ARMS_LENGTH = "data:geometry:arms:length"
ARMS_NUMBER = "data:geometry:arms:number"
#: The (lift) rotors' propeller, multirotor and hybrid alike.
LIFT_PROPELLER = "data:propulsion:multirotor:propeller"
PROP_NUMBER = f"{LIFT_PROPELLER}:number"
#: Max (takeoff) thrust per propeller, N, and its torque, N·m.
LIFT_THRUST = f"{LIFT_PROPELLER}:thrust:takeoff"
LIFT_TORQUE = f"{LIFT_PROPELLER}:torque:takeoff"
#: The hybrid's pusher propeller, sized at climb.
PUSHER_PROPELLER = "data:propulsion:fixedwing:propeller"
PUSHER_THRUST = f"{PUSHER_PROPELLER}:thrust:climb"
PUSHER_TORQUE = f"{PUSHER_PROPELLER}:torque:climb"
#: Lift-rotor positions of the hybrid: y, and x of the front and rear rotors from the nose.
PROP_Y, PROP_XF, PROP_XR = (f"data:geometry:multirotor:propeller:{k}" for k in ("y", "x:front", "x:rear"))
WING = "data:geometry:wing"
HORIZONTAL_TAIL = "data:geometry:tail:horizontal"
VERTICAL_TAIL = "data:geometry:tail:vertical"
COG_X = "data:stability:CoG:x"
CD0 = "data:aerodynamics:CD0"
OSWALD = "data:aerodynamics:CDi:e"
MTOW = "data:weight:mtow"
#: FAST-UAV's input for non-modelled parts, which its MTOW sums.
MISC_MASS = "data:weight:misc:mass"
CRUISE_SPEED = "mission:sizing:main_route:cruise:speed:fixedwing"
CRUISE_ALTITUDE = "mission:sizing:main_route:cruise:altitude"
TAKEOFF_ALTITUDE = "mission:sizing:main_route:takeoff:altitude"
DISA = "mission:sizing:dISA"

#: The hybrid's continuous FAST-UAV inputs: name -> (units, description).
FASTUAV_INPUTS = {
    f"{WING}:surface": ("m**2", "wing reference area"),
    f"{WING}:span": ("m", "wing span"),
    f"{WING}:MAC:length": ("m", "wing mean aerodynamic chord"),
    f"{WING}:MAC:LE:x": ("m", "wing MAC leading edge, from the nose"),
    f"{WING}:root:chord": ("m", "wing root chord"),
    f"{WING}:tip:chord": ("m", "wing tip chord"),
    **{
        f"{t}:{k}": (u, f"{t.rsplit(':', 1)[1]} tail {d}")
        for t in (HORIZONTAL_TAIL, VERTICAL_TAIL)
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
    LIFT_THRUST: ("N", "max thrust of one lift rotor"),
    LIFT_TORQUE: ("N*m", "lift rotor torque at max thrust"),
    PUSHER_THRUST: ("N", "pusher thrust at its sizing point (climb)"),
    PUSHER_TORQUE: ("N*m", "pusher torque at climb thrust"),
    CD0: (None, "parasitic drag coefficient"),
    OSWALD: (None, "Oswald efficiency"),
    MTOW: ("kg", "maximum takeoff weight"),
    CRUISE_SPEED: ("m/s", "cruise speed"),
    CRUISE_ALTITUDE: ("m", "cruise altitude"),
    DISA: ("K", "temperature offset from ISA"),
}

# ---------------------------------------------------------------- ftsizing's names
#: Prefix of the variables ftsizing adds to a FAST-UAV multirotor design.
FT_MULTIROTOR = "data:fault_tolerance:multirotor:hover"
#: Prefix of the variables ftsizing adds to a FAST-UAV hybrid design.
FT_HYBRID = "data:fault_tolerance:hybrid"
#: The multirotor block's inputs FAST-UAV lacks: a spin (±1) per rotor and the requirement α.
MULTIROTOR_SPIN = f"{FT_MULTIROTOR}:propeller:spin"
MULTIROTOR_ALPHA = f"{FT_MULTIROTOR}:requirement:alpha"
#: The hybrid block's requirement α, and the cruise air density its cruise box reads.
HYBRID_ALPHA = f"{FT_HYBRID}:requirement:alpha"
CRUISE_AIR_DENSITY = f"{FT_HYBRID}:cruise:air_density"
#: The control surfaces' mass inputs: servo mass each, hinge areal mass, the rest of the
#: user's misc mass.
SERVO_MASS = f"{FT_HYBRID}:control_surfaces:servo:mass"
SURFACE_AREAL_MASS = f"{FT_HYBRID}:control_surfaces:areal_mass"
OTHER_MISC = f"{FT_HYBRID}:misc:mass:other"

#: Control surfaces FAST-UAV does not size: ftsizing's inputs and their defaults (the
#: assumptions of models/fastuav_hybrid.yaml), and the tail dynamic-pressure ratio η.
SURFACE_DEFAULTS = {
    f"{WING}:aileron:chord_ratio": 0.25,
    f"{WING}:aileron:span_ratio:inner": 0.5,
    f"{WING}:aileron:span_ratio:outer": 0.95,
    f"{HORIZONTAL_TAIL}:elevator:chord_ratio": 0.3,
    f"{HORIZONTAL_TAIL}:elevator:span_ratio:inner": 0.0,
    f"{HORIZONTAL_TAIL}:elevator:span_ratio:outer": 1.0,
    f"{VERTICAL_TAIL}:rudder:chord_ratio": 0.35,
    f"{VERTICAL_TAIL}:rudder:span_ratio:inner": 0.0,
    f"{VERTICAL_TAIL}:rudder:span_ratio:outer": 1.0,
    "data:aerodynamics:tail:efficiency": 0.9,
}
