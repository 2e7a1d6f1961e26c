"""A vehicle at a flight condition: what a study with ``conditions:`` assesses and sizes.

:func:`vehicle_at` gives, for one :class:`~ftsizing.model.conditions.Condition`,
the :class:`~ftsizing.model.vehicle.Vehicle` that the assessment and the sizing
take, from any of three kinds of model:

* a vehicle with a ``design`` (configuration families estimated from the
  design): ``vehicle.design.at(speed, air_density=...)``;
* a speed-scheduled vehicle (:class:`~ftsizing.model.scheduled.ScheduledVehicle`,
  ``nasa_lpc``): the linear model about trim at that speed (inputs are
  increments about trim; a lost effector stops at absolute zero, see
  :meth:`~ftsizing.model.failures.FailureCase.u0_prime`), with the rigid-body
  state matrix of :func:`rigid_body_state_matrix` (the tables give no stability
  derivatives);
* a plain vehicle, rescaled from its own flight condition (:func:`rescaled`):
  surface effectiveness ∝ ρV² (sizing paper eq 37), rotors unchanged, u0 the
  weight in hover (:func:`~ftsizing.model.conditions.hover_effort`) or the
  cruise drag ∝ ρV² when the model's ``nominal_effort`` is ``cruise_drag``.

The authority axes are the condition's (``Z L M N`` in hover by default). A
condition at which fewer effectors act on those axes than there are axes (a
vehicle with fewer than four rotors in hover, a fixed wing in hover) is an
InputError, as is a speed outside a scheduled vehicle's table.

A scenario's ``condition_table:`` (:class:`ConditionTable`) writes "every table
speed of the scheduled vehicle" in one line; :func:`table_conditions` expands it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from pydantic import Field, field_validator, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import StrictModel, read_yaml
from ftsizing.model.conditions import Condition, ConditionSpec, hover_effort
from ftsizing.model.scheduled import ScheduledVehicle
from ftsizing.model.vehicle import Vehicle, rigid_body_state_matrix

__all__ = [
    "ConditionTable",
    "condition_name",
    "rescaled",
    "rigid_body_state_matrix",
    "table_conditions",
    "vehicle_at",
]


class ConditionTable(StrictModel):
    """``condition_table:``: every table speed of a speed-scheduled vehicle, one condition each.

    ``condition_table: {vehicle: nasa_lpc, axes: [X, Z, L, M, N]}`` expands on load
    into the conditions ``v0, v2.572, ..., v66.88`` (named by :func:`condition_name`),
    after any explicit ``conditions:``.
    """

    vehicle: str | None = Field(
        None,
        description="the scheduled vehicle whose table speeds are taken (default: the "
        "scenario's only scheduled vehicle)",
    )
    speeds_m_s: tuple[float, float] | None = Field(
        None, description="[lowest, highest]: keep the table speeds in this range (default: all)"
    )
    every: int = Field(1, ge=1, description="keep every n-th table speed (1: all)")
    axes: list[str] | None = Field(
        None, description="authority axes at every speed; default Z L M N in hover, the vehicle's otherwise"
    )

    @field_validator("axes")
    @classmethod
    def _axes(cls, v):
        return ConditionSpec._axes(v)

    @model_validator(mode="after")
    def _range(self):
        if self.speeds_m_s is not None and not self.speeds_m_s[0] <= self.speeds_m_s[1]:
            raise ValueError(f"speeds_m_s: expected [lowest, highest], got {list(self.speeds_m_s)}")
        return self


def condition_name(speed: float) -> str:
    """``v`` and the speed to 4 significant digits (``v0``, ``v30.87``, ``v48.77``)."""
    return f"v{speed:.4g}"


def table_conditions(
    table: ConditionTable, vehicles: dict, *, source=None, field: str = "condition_table"
) -> tuple[Condition, ...]:
    """The conditions a ``condition_table:`` stands for: one per kept table speed."""
    scheduled = {n: v for n, v in vehicles.items() if isinstance(v, ScheduledVehicle)}
    name = table.vehicle
    if name is None:
        if len(scheduled) != 1:
            raise InputError(
                f"expected one speed-scheduled vehicle to take the table speeds of, the "
                f"scenario has {sorted(scheduled) or 'none'}; name it with vehicle:",
                source=source,
                field=f"{field}.vehicle",
            )
        name = next(iter(scheduled))
    if name not in scheduled:
        raise InputError(
            f"{name!r} is not a speed-scheduled vehicle of the scenario ({sorted(scheduled) or 'none'})",
            source=source,
            field=f"{field}.vehicle",
        )
    speeds = [float(s) for s in scheduled[name].speeds]
    if table.speeds_m_s is not None:
        lo, hi = table.speeds_m_s
        speeds = [s for s in speeds if lo <= s <= hi]
    speeds = speeds[:: table.every]
    if not speeds:
        raise InputError(
            f"no table speed of {name} in {list(table.speeds_m_s)} m/s",
            source=source,
            field=f"{field}.speeds_m_s",
        )
    axes = None if table.axes is None else tuple(table.axes)
    return tuple(Condition(condition_name(s), s, None, axes) for s in speeds)


def _nominal_effort_method(vehicle: Vehicle) -> str | None:
    """The ``nominal_effort.method`` of the vehicle's model file (None if not from a file)."""
    if not vehicle.source:
        return None
    data = read_yaml(vehicle.source)
    ne = data.get("nominal_effort") if isinstance(data, dict) else None
    if not isinstance(ne, dict) or ne.get("efforts"):
        return None
    return ne.get("method")


def rescaled(vehicle: Vehicle, condition: Condition, *, source=None, field: str = "conditions") -> Vehicle:
    """A plain vehicle moved from its own flight condition to ``condition``.

    Surface derivatives (linear and even terms) scale with the dynamic pressure,
    ``q/q0 = ρV²/(ρ0V0²)`` (sizing paper eq 37: d ∝ ½ρV²S c); rotors are
    unchanged. u0 is the weight along the rotors' thrust in hover
    (:func:`hover_effort`), and ``q/q0`` times the model's u0 in cruise when the
    model's ``nominal_effort`` is ``cruise_drag`` (D = ½ρV²S C_D0). The
    aerodynamic block of A (rows and columns u v w p q r: stability derivatives
    ∝ ρV and the V-coupling terms ∝ V) scales with V/V0, gravity and kinematics
    stay: in hover A is :func:`rigid_body_state_matrix`'s.

    Raises
    ------
    InputError
        When the model cannot be moved there: surfaces from a hover model, or a
        u0 that is not a cruise drag (``weight``, ``explicit``) at another cruise
        condition.
    """
    fc = vehicle.flight
    rho = fc.air_density if condition.air_density is None else condition.air_density
    speed = condition.speed
    if speed == fc.u_b0 and rho == fc.air_density:
        return vehicle
    where = f"{vehicle.name} (modelled at {fc.u_b0:g} m/s)"
    surfaces = [e.name for e in vehicle.effectors if e.kind == "surface" and np.any(e.derivatives)]
    if fc.u_b0 <= 0 and surfaces and speed > 0:
        raise InputError(
            f"{where}: its surfaces' effectiveness cannot be scaled from hover to "
            f"{speed:g} m/s (eq 37 scales it from the model's dynamic pressure); give "
            "a model at a cruise speed",
            source=source,
            field=field,
        )
    ratio = rho * speed**2 / (fc.air_density * fc.u_b0**2) if fc.u_b0 > 0 else 1.0
    effs = tuple(e.scaled(ratio) if e.kind == "surface" else e for e in vehicle.effectors)
    moved = replace(
        vehicle,
        effectors=effs,
        flight=replace(fc, u_b0=speed, air_density=rho),
        A=_scaled_state_matrix(vehicle.A, speed / fc.u_b0 if fc.u_b0 > 0 else 1.0),
    )
    if condition.is_hover:
        A = rigid_body_state_matrix(0.0, fc.g) if fc.u_b0 > 0 else vehicle.A
        return replace(
            moved, A=A, u0_full=hover_effort(moved.Bf_full, vehicle.mass, fc.g, source=source, field=field)
        )
    method = _nominal_effort_method(vehicle)
    if method == "zero":
        return moved
    if method != "cruise_drag" or fc.u_b0 <= 0:
        raise InputError(
            f"{where}: its nominal effort (nominal_effort.method {method or 'unknown'}) "
            f"cannot be moved to {speed:g} m/s; only a cruise_drag u0 scales with ρV² "
            "(give the condition at the model's own speed, or a hover)",
            source=source,
            field=field,
        )
    return replace(moved, u0_full=vehicle.u0_full * ratio)


def _scaled_state_matrix(A: np.ndarray, k: float) -> np.ndarray:
    A = np.array(A, dtype=float)
    A[:6, :6] *= k
    return A


def _scheduled_at(vehicle: ScheduledVehicle, condition: Condition, *, source, field) -> Vehicle:
    if condition.air_density is not None:
        raise InputError(
            f"{vehicle.name}'s tables are at one air density; leave air_density_kg_m3 out of the condition",
            source=source,
            field=f"{field}.air_density_kg_m3",
        )
    try:
        v = vehicle.at(condition.speed)
    except InputError as exc:
        raise InputError(
            f"{exc.reason} of {vehicle.name}", source=source, field=f"{field}.speed_m_s"
        ) from None
    return replace(v, A=rigid_body_state_matrix(condition.speed, v.flight.g))


def _check_acting(v: Vehicle, condition: Condition, *, source, field) -> None:
    """Fewer effectors acting on the authority axes than axes: the index is empty."""
    acting = [n for n, col in zip(v.names, (v.Bl + v.Bnl).T) if np.any(col)]
    if len(acting) < v.n:
        what = " (a vehicle needs at least four rotors to hover)" if condition.is_hover else ""
        raise InputError(
            f"at condition {condition.name} ({condition.speed:g} m/s) only {len(acting)} effectors "
            f"of {v.name} act on {' '.join(v.authority_axes)} ({', '.join(acting) or 'none'}): an "
            f"authority index over {v.n} axes needs at least {v.n}{what}",
            source=source,
            field=field,
        )


def vehicle_at(vehicle, condition: Condition, *, source=None, field: str = "conditions") -> Vehicle:
    """The vehicle the assessment and the sizing take at ``condition`` (module docstring).

    Parameters
    ----------
    vehicle : Vehicle or ScheduledVehicle
        As loaded; one with a ``design`` attribute is rebuilt from its design.
    condition : Condition
    source, field :
        Where errors are reported (the scenario and its ``conditions[i]``).
    """
    design = getattr(vehicle, "design", None)
    if design is not None:
        try:
            v = design.at(condition.speed, air_density=condition.air_density)
        except InputError as exc:  # the condition's fault (its speed): the scenario's condition
            if exc.field != "conditions" or source is None:
                raise
            raise InputError(exc.reason, source=source, field=field) from None
    elif isinstance(vehicle, ScheduledVehicle):
        v = _scheduled_at(vehicle, condition, source=source, field=field)
    else:
        v = rescaled(vehicle, condition, source=source, field=field)
    v = v.with_axes(condition.authority_axes(v.authority_axes))
    _check_acting(v, condition, source=source, field=field)
    return v
