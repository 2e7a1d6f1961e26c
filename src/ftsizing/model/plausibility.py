"""Plausibility warnings for a vehicle model: numbers that validate but cannot fly.

Not errors: the model may be a deliberate test case. Each warning is one line,
printed by the command line and stored in the results (``warnings: [...]``).

* **Thrust below weight.** When the vehicle hovers (``u_b0_m_s: 0``) or has rotors
  acting along Z (lift rotors), the largest vertical rotor force
  Σ |∂Z/∂u_j| max(|u_j,min|, |u_j,max|) over the rotors whose limits are thrust
  (``limits_N``) or a thrust setting (``limits``) must reach the weight m g.
* **Mass against size.** With a size L from the rotor positions (twice the largest
  distance from the centre, ``x_m``/``y_m`` or ``arm_m`` in ``basis``) or
  ``extras.wing_span_m``, the mass over L³ should stay below
  :data:`MAX_MASS_PER_VOLUME` (flying vehicles are far below: about 10 kg/m³ for the
  bundled hexacopters, 1 kg/m³ for the hybrid).
* **An effector that acts on nothing.** A column of the control effectiveness
  (eq 4's B_f, linear and even parts) that is zero on all six axes X Y Z L M N:
  the effector cannot help any failure case, and its loss changes nothing. Surfaces in
  hover are not warned about: without airspeed they act on nothing by design.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["MAX_MASS_PER_VOLUME", "plausibility_warnings"]

#: kg/m³ of m / L³ above which a model is warned about (a dense racing quad is ~40).
MAX_MASS_PER_VOLUME = 300.0
_THRUST_UNITS = ("N", "-")


def _vertical_thrust(vehicle) -> float | None:
    """Largest vertical rotor force, N; None when no rotor acts along Z in thrust units."""
    z = 2  # X Y Z L M N
    total, seen = 0.0, False
    for e in vehicle.effectors:
        dz = float(e.derivatives[z]) if len(e.derivatives) > z else 0.0
        if e.kind != "rotor" or dz == 0.0 or e.unit not in _THRUST_UNITS:
            continue
        seen = True
        total += abs(dz) * max(abs(e.lower), abs(e.upper))
    return total if seen else None


def _size_m(vehicle) -> tuple[float, str] | None:
    """A characteristic size, m, and where it comes from; None when the model gives none."""
    reach = []
    for e in vehicle.effectors:
        b = e.basis or {}
        if "x_m" in b or "y_m" in b:
            reach.append(math.hypot(float(b.get("x_m", 0.0)), float(b.get("y_m", 0.0))))
        elif "arm_m" in b:
            reach.append(abs(float(b["arm_m"])))
    span = (vehicle.extras or {}).get("wing_span_m")
    candidates = []
    if reach and max(reach) > 0:
        candidates.append((2.0 * max(reach), "rotor positions"))
    if isinstance(span, (int, float)) and not isinstance(span, bool) and span > 0:
        candidates.append((float(span), "extras.wing_span_m"))
    return max(candidates) if candidates else None


def _inert_effectors(vehicle) -> list[str]:
    """Names of the effectors whose derivatives are zero on all six axes (in hover, the
    surfaces excepted: without airspeed they carry no effort, as a configuration estimates)."""
    hover = vehicle.flight.u_b0 == 0.0
    return [
        e.name
        for e in vehicle.effectors
        if not np.any(np.asarray(e.derivatives, dtype=float)) and not (hover and e.kind == "surface")
    ]


def plausibility_warnings(vehicle) -> list[str]:
    """One line per implausible feature of ``vehicle`` (see the module docstring); [] if none."""
    if not hasattr(vehicle, "effectors") or not hasattr(vehicle, "flight"):
        return []
    out = []
    weight = vehicle.mass * vehicle.flight.g
    thrust = _vertical_thrust(vehicle)
    hover = vehicle.flight.u_b0 == 0.0
    if thrust is not None and thrust < weight:
        where = "in hover" if hover else "with its lift rotors"
        out.append(
            f"{vehicle.name}: total rotor thrust along Z is at most {thrust:.4g} N, below the "
            f"weight m g = {weight:.4g} N: it cannot fly {where} (check mass_kg and the "
            "rotors' limits and Z derivatives)"
        )
    elif thrust is None and hover:
        out.append(
            f"{vehicle.name}: hovers (u_b0_m_s: 0) but no rotor gives thrust along Z in N or "
            "as a setting: the weight cannot be held"
        )
    size = _size_m(vehicle)
    if size is not None:
        L, origin = size
        density = vehicle.mass / L**3
        if density > MAX_MASS_PER_VOLUME or not np.isfinite(density):
            out.append(
                f"{vehicle.name}: mass {vehicle.mass:.4g} kg for a size of about {L:.3g} m "
                f"({origin}) is {density:.3g} kg/m^3, far above any flying vehicle "
                f"(< {MAX_MASS_PER_VOLUME:g}): check mass_kg and the positions"
            )
    for name in _inert_effectors(vehicle):
        out.append(
            f"{vehicle.name}: effector {name!r} has every derivative zero (X Y Z L M N): it acts "
            "on no axis (check its derivatives)"
        )
    return out
