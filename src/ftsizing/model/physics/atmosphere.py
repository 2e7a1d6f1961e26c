r"""The ISA troposphere with a temperature offset (ΔISA), as FAST-OAD models it.

Source: ICAO, *Manual of the ICAO Standard Atmosphere*, Doc 7488/3, 1993 (identical
to ISO 2533:1975 up to 32 km): sea-level temperature T₀ = 288.15 K and pressure
p₀ = 101 325 Pa, troposphere lapse rate L = 0.0065 K/m up to 11 km geopotential,
specific gas constant of dry air R = 287.052 87 J/(kg·K), standard gravity
g₀ = 9.806 65 m/s². A temperature offset ΔT_ISA changes the temperature, not the
pressure (the hydrostatic pressure is the standard day's), as FAST-OAD's
``Atmosphere`` does.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "GAS_CONSTANT_DRY_AIR",
    "ISA_LAPSE_RATE",
    "ISA_SEA_LEVEL_PRESSURE",
    "ISA_SEA_LEVEL_TEMPERATURE",
    "STANDARD_GRAVITY",
    "isa_air_density",
    "isa_air_density_partials",
]

#: T₀, K (ICAO Doc 7488/3).
ISA_SEA_LEVEL_TEMPERATURE = 288.15
#: p₀, Pa.
ISA_SEA_LEVEL_PRESSURE = 101325.0
#: L, K/m, from 0 to 11 km.
ISA_LAPSE_RATE = 0.0065
#: R of dry air, J/(kg·K).
GAS_CONSTANT_DRY_AIR = 287.05287
#: g₀, m/s² (standard gravity, exact by definition).
STANDARD_GRAVITY = 9.80665
#: g₀ / (R L) ≈ 5.2559, the exponent of the troposphere's pressure law.
_EXPONENT = STANDARD_GRAVITY / (GAS_CONSTANT_DRY_AIR * ISA_LAPSE_RATE)


def isa_air_density(altitude, d_isa=0.0):
    r"""Air density of the ISA troposphere with a temperature offset.

    .. math::

        T = T_0 - L h + \Delta T_{ISA},\quad p = p_0 (1 - L h / T_0)^{g_0/(R L)},\quad \rho = p / (R T)

    (ICAO Doc 7488/3, h ≤ 11 km; the offset changes the temperature, not the
    pressure, as FAST-OAD's ``Atmosphere`` does). Complex-step safe.

    Parameters
    ----------
    altitude : float or ndarray
        Geopotential altitude h, m.
    d_isa : float or ndarray
        ΔT_ISA, K.

    Returns
    -------
    float or ndarray
        ρ, kg/m³ (1.225 at sea level, standard day).
    """
    h = np.asarray(altitude)
    t0, lapse = ISA_SEA_LEVEL_TEMPERATURE, ISA_LAPSE_RATE
    pressure = ISA_SEA_LEVEL_PRESSURE * (1.0 - lapse * h / t0) ** _EXPONENT
    return pressure / (GAS_CONSTANT_DRY_AIR * (t0 - lapse * h + np.asarray(d_isa)))


def isa_air_density_partials(altitude, d_isa=0.0):
    r"""∂ρ/∂h and ∂ρ/∂ΔT_ISA of :func:`isa_air_density`.

    .. math::

        \frac{\partial \rho}{\partial h} = \rho \left(-\frac{g_0/(R L)\, L}{T_0 - L h}
        + \frac{L}{T}\right),\qquad
        \frac{\partial \rho}{\partial \Delta T_{ISA}} = -\frac{\rho}{T}

    (ln ρ = ln p − ln R − ln T, with T = T₀ − L h + ΔT_ISA).

    Parameters
    ----------
    altitude : float or ndarray
        h, m.
    d_isa : float or ndarray
        ΔT_ISA, K.

    Returns
    -------
    drho_dh, drho_ddisa : float or ndarray
        kg/m⁴ and kg/(m³·K).
    """
    h, dt = altitude, d_isa
    rho = isa_air_density(h, dt)
    t0, lapse = ISA_SEA_LEVEL_TEMPERATURE, ISA_LAPSE_RATE
    temperature = t0 - lapse * h + dt
    dlnp_dh = -_EXPONENT * lapse / (t0 - lapse * h)
    return rho * (dlnp_dh + lapse / temperature), -rho / temperature
