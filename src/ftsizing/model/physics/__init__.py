"""The physics of the effectors and of the air, written once: numpy only, SI units.

:mod:`~ftsizing.model.physics.atmosphere`
    The ISA troposphere with a temperature offset.
:mod:`~ftsizing.model.physics.rotor`
    The rotor column of the sizing paper's eqs 34-36 in body axes (X forward,
    Y right, Z down; moments L M N about the centre of gravity) and rotor
    positions from an arm and an azimuth.

Every caller (the configuration models, the MDAO calibration, the FAST-UAV
adapter, the model-file tools) computes these quantities through these functions;
where a caller's convention differs (the calibration's unsigned basis, FAST-UAV's
hover rows Z L M N) it states its mapping from this one.
"""

from ftsizing.model.physics.atmosphere import isa_air_density, isa_air_density_partials
from ftsizing.model.physics.rotor import AXES, moments, rotor_column, rotor_polar_position

__all__ = [
    "AXES",
    "isa_air_density",
    "isa_air_density_partials",
    "moments",
    "rotor_column",
    "rotor_polar_position",
]
