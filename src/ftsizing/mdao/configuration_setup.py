"""The loop's initial design when its vehicle is a configuration (``vehicle.design``).

A configuration model (:mod:`ftsizing.model.configuration`) already holds the
design: wing, tails, control-surface fractions, rotor layout and thrust, drag
polar. The loop's initial design is read from it, not from ``mdao.design`` (which
may then give nothing but the mass model's context): one source of truth.

* wing area, span and Oswald factor: the configuration's
  ``data:geometry:wing:surface``, ``:span``, ``data:aerodynamics:CDi:e``;
* a surface effector group's area ratio: the surface's area (chord ratio × its strip)
  over its lifting surface's area;
* a rotor effector group's thrust-to-weight ratio: n f_max / (MTOW g);
* rotor arms: the largest |x| and |y| of the effector group.

Nothing is calibrated on this route: C_D0 is the configuration's
``data:aerodynamics:CD0`` and only the fixed (non-effector) mass is set so that
the initial design weighs the configuration's MTOW.
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.io.variables import DENSITY, MTOW, OSWALD, POLAR_CD0, POLAR_OSWALD, SPAN, SPEED, WING_AREA
from ftsizing.mdao.disciplines.calibration import Calibration
from ftsizing.mdao.disciplines.physics import effector_masses, initial_specifications
from ftsizing.mdao.points import point_name

__all__ = ["configuration_calibration", "configuration_design"]

_ROLE = {"forward_rotor": "forward", "vtol_rotor": "vtol", "multirotor_rotor": "vtol"}
_FROM_FILE = ("wing", "area_ratio", "thrust_to_weight", "rotor_arms", "mtow_kg")


def _refuse_overrides(spec, src):
    d = spec.design
    given = [k for k in _FROM_FILE if getattr(d, k)]
    if d.tails.horizontal_tail_area_m2 is not None or d.tails.vertical_tail_area_m2 is not None:
        given.append("tails")
    if given:
        raise InputError(
            f"the vehicle is a configuration model: its design comes from the model's "
            f"inputs; remove mdao.design.{given[0]} (set the model's data: inputs instead)",
            source=src,
            field=f"mdao.design.{given[0]}",
        )


def configuration_design(spec, vehicle, layout, points, src) -> dict:
    """Initial design values by FAST-OAD name, SI, read from ``vehicle.design``.

    ``points``: (variable-name key, resolved Condition) of every condition of the loop
    (:func:`ftsizing.mdao.design.setup_from_study`).

    Raises
    ------
    InputError
        ``mdao.design`` fields the configuration already sets; a rotor effector group of the
        other role; surfaces of one effector group with different areas.
    """
    _refuse_overrides(spec, src)
    config = vehicle.design
    v, g = config.inputs, vehicle.flight.g
    out = {MTOW: vehicle.mass}
    for key, cond in points:
        out[point_name(SPEED, key)] = cond.speed
        out[point_name(DENSITY, key)] = cond.air_density
    if WING_AREA in v:  # a multirotor has no wing
        out.update({WING_AREA: v[WING_AREA], SPAN: v[SPAN], OSWALD: v[POLAR_OSWALD]})
    areas = config.surface_areas()
    for f in layout.surfaces:
        kinds = {vehicle.effectors[i].basis["type"] for i in f.columns}
        if kinds != {f.name}:
            raise InputError(
                f"effector group {f.name} holds surfaces of type {sorted(kinds)}",
                source=src,
                field=f"mdao.effector_groups.{f.name}",
            )
        a = np.array([areas[vehicle.names[i]] for i in f.columns])
        if not np.allclose(a, a[0], rtol=1e-12):
            raise InputError(
                f"effector group {f.name}: its surfaces have different areas {a.tolist()} m2; the "
                "loop sizes an effector group with one area ratio",
                source=src,
                field=f"mdao.effector_groups.{f.name}",
            )
        parent = config.surface_parent_area(f.name)
        out[f.parent_area_name] = parent
        out[f.ratio_name] = float(a[0] / parent)
    for f in layout.rotors:
        effs = [vehicle.effectors[i] for i in f.columns]
        if any(e.basis["role"] != _ROLE[f.name] for e in effs):
            roles = sorted({e.basis["role"] for e in effs})
            raise InputError(
                f"effector group {f.name} holds rotors of role {roles}; expected {_ROLE[f.name]}",
                source=src,
                field=f"mdao.effector_groups.{f.name}",
            )
        thrust = sum(e.basis["max_thrust_N"] for e in effs)
        out[f.ratio_name] = thrust / (vehicle.mass * g)
        if f.has_position and f.radial:  # one arm length moves every rotor radially
            out[f.arm_name("x")] = max(float(np.hypot(e.basis["x_m"], e.basis["y_m"])) for e in effs)
        elif f.has_position:
            out[f.arm_name("x")] = max(abs(e.basis["x_m"]) for e in effs)
            out[f.arm_name("y")] = max(abs(e.basis["y_m"]) for e in effs)
    return out


def configuration_calibration(vehicle, layout, design: dict, mass_model: dict, *, source=None) -> Calibration:
    """The :class:`Calibration` of the configuration route: C_D0 given, fixed mass set.

    ``coefficients`` are not used on this route (the effectiveness is estimated,
    :class:`~ftsizing.mdao.boxes.estimated_effectiveness.EstimatedEffectiveness`); they are NaN.
    """
    spec, _, _ = initial_specifications(layout, design, vehicle.flight.g)
    masses = effector_masses(layout, spec, mass_model)
    fixed = design[MTOW] - masses.sum()
    if fixed <= 0:
        raise InputError(
            f"effector masses ({masses.sum():.3g} kg) exceed the MTOW", source=source, field="mdao.mass_model"
        )
    # a multirotor (hover only) has no drag polar: C_D0 is 0 and unused, as on the calibrated route
    cd0 = float(vehicle.design.inputs.get(POLAR_CD0, 0.0))
    return Calibration(np.full((6, vehicle.m), np.nan), cd0, float(fixed))
