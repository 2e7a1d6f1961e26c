"""The variable names the FAST-UAV adapters read and write.

The names are those of :mod:`ftsizing.io.variables` (every FAST-OAD name of the
package, with its unit and description): FAST-UAV's own (``fastuav==0.2.0b0``'s
model files), which the adapters read as they are, with FAST-UAV's units, so that a
block added to a FAST-UAV configuration needs no ``connections:`` and no renaming,
and the names ftsizing adds (prefixes :data:`FT_MULTIROTOR` and :data:`FT_HYBRID`).
This module adds the control-surface inputs FAST-UAV does not size, with their
documented defaults (:data:`SURFACE_DEFAULTS`).
"""

from __future__ import annotations

__all__ = [
    "ARMS_LENGTH",
    "ARMS_NUMBER",
    "CD0",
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

from ftsizing.io.variables import (
    ARMS_LENGTH,
    ARMS_NUMBER,
    COG_X,
    CRUISE_AIR_DENSITY,
    CRUISE_ALTITUDE,
    CRUISE_SPEED,
    DISA,
    FASTUAV_INPUTS,
    FT_HYBRID,
    FT_MULTIROTOR,
    HORIZONTAL_TAIL,
    HYBRID_ALPHA,
    LIFT_PROPELLER,
    LIFT_THRUST,
    LIFT_TORQUE,
    MISC_MASS,
    MTOW,
    MULTIROTOR_ALPHA,
    MULTIROTOR_SPIN,
    OTHER_MISC,
    PROP_NUMBER,
    PROP_XF,
    PROP_XR,
    PROP_Y,
    PUSHER_PROPELLER,
    PUSHER_THRUST,
    PUSHER_TORQUE,
    SERVO_MASS,
    SURFACE_AREAL_MASS,
    TAIL_EFFICIENCY,
    TAKEOFF_ALTITUDE,
    VERTICAL_TAIL,
    WING,
)
from ftsizing.io.variables import POLAR_CD0 as CD0
from ftsizing.io.variables import POLAR_OSWALD as OSWALD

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
    TAIL_EFFICIENCY: 0.9,
}
