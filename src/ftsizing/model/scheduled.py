"""Speed-scheduled vehicles: a linear model about trim at each table airspeed.

A model file with a top-level ``schedule:`` key (``models/nasa_lpc.yaml``) is
read here; :func:`ftsizing.model.load.load_vehicle` dispatches to
:func:`scheduled_vehicle_from_data`. The file gives, per effector, the trim
and the derivatives on X Y Z L M N at each table speed, and named limit sets
of which ``limits:`` picks one. :meth:`ScheduledVehicle.at` gives the linear
model at any speed in the table's range (linear interpolation of derivatives
and trim between table points) as a :class:`~ftsizing.model.vehicle.Vehicle` whose
inputs are increments about trim (the allocation paper's eq 2-3):

.. math:: Δu_{min} = u_{min} - u_0(V), \\quad Δu_{max} = u_{max} - u_0(V)

A rotor whose trim speed is zero and whose derivatives all vanish (GUAM's lift
rotors from 48.87 m/s) is parked: its increment limits are ``[0, 0]``.

Effector dynamics (:mod:`ftsizing.model.effector_dynamics`, read by the closed loop of
:mod:`ftsizing.dynamics` only) are given per group and per effector, the effector's
replacing its group's; without either an effector is ideal, as in any model file::

    dynamics:                       # per group: lift, pusher, surface
      lift: {spin_up_s: 0.10, spin_down_s: 0.15}
      surface: {rate_limit_per_s: 100, time_constant_s: 0.05}
    effectors:
      - {name: n1, ..., dynamics: {spin_up_s: 0.08, spin_down_s: 0.12}}

Rates are in the limits' unit per second (rpm/s for rotors, deg/s for surfaces).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import StrictModel, validate
from ftsizing.model.effector_dynamics import EffectorDynamics, EffectorDynamicsSpec
from ftsizing.model.vehicle import AXES, Effector, FlightCondition, Vehicle, axis_rows

__all__ = ["ScheduledVehicle", "scheduled_vehicle_from_data"]

_RPM = 2 * math.pi / 60
#: speeds this close (m/s) outside the table are taken at its end (rounded table speeds)
_SPEED_TOL = 1e-3


class _Schedule(StrictModel):
    variable: Literal["airspeed"]
    speeds_m_s: list[float] = Field(min_length=2)

    @model_validator(mode="after")
    def _increasing(self):
        s = self.speeds_m_s
        if any(not math.isfinite(x) or x < 0 for x in s) or any(b <= a for a, b in itertools.pairwise(s)):
            raise ValueError("speeds_m_s must be finite, non-negative and strictly increasing")
        return self


class _LimitSet(StrictModel):
    lift_rpm: tuple[float, float]
    pusher_rpm: tuple[float, float]
    surface_deg: tuple[float, float]

    @model_validator(mode="after")
    def _ordered(self):
        for key in ("lift_rpm", "pusher_rpm", "surface_deg"):
            lo, hi = getattr(self, key)
            if not lo < hi:
                raise ValueError(f"{key}: expected lower < upper, got [{lo}, {hi}]")
        return self


class _Inertia(StrictModel):
    Ixx: float = Field(gt=0)
    Iyy: float = Field(gt=0)
    Izz: float = Field(gt=0)


class _Effector(StrictModel):
    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    label: str = ""
    kind: Literal["rotor", "surface"]
    group: Literal["lift", "pusher", "surface"]
    partner: str | None = None
    trim_rpm: list[float] | None = None
    trim_deg: list[float] | None = None
    derivatives_per_rad_s: dict[Literal["X", "Y", "Z", "L", "M", "N"], list[float]] | None = None
    derivatives_per_rad: dict[Literal["X", "Y", "Z", "L", "M", "N"], list[float]] | None = None
    dynamics: EffectorDynamicsSpec | None = Field(
        None, description="rate limit, lag and delay (replaces the group's); omitted: the group's or ideal"
    )

    @model_validator(mode="after")
    def _units(self):
        rotor = self.kind == "rotor"
        trim, deriv = ("trim_rpm", "derivatives_per_rad_s") if rotor else ("trim_deg", "derivatives_per_rad")
        other = ("trim_deg", "derivatives_per_rad") if rotor else ("trim_rpm", "derivatives_per_rad_s")
        if getattr(self, trim) is None or getattr(self, deriv) is None:
            raise ValueError(f"a {self.kind} needs {trim} and {deriv}")
        if any(getattr(self, k) is not None for k in other):
            raise ValueError(f"a {self.kind} takes {trim} and {deriv}, not {' or '.join(other)}")
        if (self.group == "surface") == rotor:
            raise ValueError(f"group {self.group!r} does not fit kind {self.kind!r}")
        return self


class ScheduledSpec(StrictModel):
    name: str
    description: str = ""
    source: str = ""
    schedule: _Schedule
    limits: str
    limit_sets: dict[str, _LimitSet] = Field(min_length=1)
    mass_kg: float = Field(gt=0)
    inertia_kg_m2: _Inertia
    effectors: list[_Effector] = Field(min_length=1)
    allocation_weights: dict[str, dict[str, float]] = {}
    dynamics: dict[Literal["lift", "pusher", "surface"], EffectorDynamicsSpec] = Field(
        {}, description="effector dynamics per group (ftsizing.model.effector_dynamics); omitted: ideal"
    )

    @model_validator(mode="after")
    def _consistent(self):
        if self.limits not in self.limit_sets:
            raise ValueError(f"limits {self.limits!r} is not one of the limit_sets {sorted(self.limit_sets)}")
        K = len(self.schedule.speeds_m_s)
        names = [e.name for e in self.effectors]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate effector names in {names}")
        for e in self.effectors:
            trim = e.trim_rpm if e.trim_rpm is not None else e.trim_deg
            deriv = e.derivatives_per_rad_s or e.derivatives_per_rad
            rows = {"trim": trim, **{f"derivatives.{a}": v for a, v in deriv.items()}}
            for key, vals in rows.items():
                if len(vals) != K or not all(math.isfinite(x) for x in vals):
                    raise ValueError(
                        f"effector {e.name!r} {key}: expected {K} finite values "
                        f"(one per speed), got {len(vals)}"
                    )
            if e.partner is not None and e.partner not in names:
                raise ValueError(f"effector {e.name!r}: partner {e.partner!r} is not an effector")
        for axes, w in self.allocation_weights.items():
            axis_rows(axes)
            for n, x in w.items():
                if n not in names or not (math.isfinite(x) and x > 0):
                    raise ValueError(
                        f"allocation_weights.{axes}.{n}: expected a positive weight of a known effector"
                    )
        return self


@dataclass(frozen=True)
class ScheduledVehicle:
    """A vehicle whose linear model about trim is tabulated over airspeed.

    Attributes
    ----------
    speeds : ndarray (K,)
        Table airspeeds, m/s.
    derivatives : ndarray (K, 6, m)
        Control derivatives on X Y Z L M N per SI input (N or N·m per rad/s or rad).
    trim : ndarray (K, m)
        Trim inputs, SI (rad/s, rad).
    limit_sets : dict
        Absolute limits ``(lower, upper)`` (m,) SI per named set; ``limits`` is the active one.
    weights : dict
        Per axis set (``longitudinal``, ``lateral``): allocation weights (m,)
        (NaN where the file gives none).
    """

    name: str
    effector_names: tuple[str, ...]
    kinds: tuple[str, ...]
    groups: tuple[str, ...]
    partners: tuple[str | None, ...]
    speeds: np.ndarray
    derivatives: np.ndarray
    trim: np.ndarray
    limit_sets: dict
    limits: str
    mass: float
    inertia: np.ndarray
    weights: dict = field(default_factory=dict)
    description: str = ""
    source: str | None = None
    dynamics: tuple[EffectorDynamics, ...] = ()

    # -- Vehicle-like views (for failure cases and scenarios) -----------------
    @property
    def names(self) -> tuple[str, ...]:
        return self.effector_names

    @property
    def m(self) -> int:
        return len(self.effector_names)

    def index(self, name: str) -> int:
        try:
            return self.effector_names.index(name)
        except ValueError:
            raise InputError(
                f"unknown effector {name!r}; {self.name} has {', '.join(self.effector_names)}",
                source=self.source,
                field="effector",
            ) from None

    def effector(self, name: str) -> Effector:
        """The effector at the first table speed (absolute limits)."""
        return self.at(float(self.speeds[0]), increments=False).effector(name)

    @property
    def lower(self) -> np.ndarray:
        """Absolute lower limits of the active set, SI."""
        return self.limit_sets[self.limits][0]

    @property
    def upper(self) -> np.ndarray:
        return self.limit_sets[self.limits][1]

    def with_limits(self, name: str) -> ScheduledVehicle:
        """The same vehicle with another named limit set (``'guam'``, ``'paper'``)."""
        if name not in self.limit_sets:
            raise InputError(
                f"unknown limit set {name!r}; {self.name} has {', '.join(sorted(self.limit_sets))}",
                source=self.source,
                field="limits",
            )
        return replace(self, limits=name)

    # -- schedule ------------------------------------------------------------
    def _weights(self, speed: float) -> tuple[int, int, float]:
        v = float(speed)
        lo, hi = float(self.speeds[0]), float(self.speeds[-1])
        if not (math.isfinite(v) and lo - _SPEED_TOL <= v <= hi + _SPEED_TOL):
            raise InputError(
                f"airspeed {speed!r} m/s outside the table [{lo:g}, {hi:g}] m/s",
                source=self.source,
                field="speed",
            )
        v = min(max(v, lo), hi)
        k = int(np.clip(np.searchsorted(self.speeds, v, side="right") - 1, 0, len(self.speeds) - 2))
        w = (v - self.speeds[k]) / (self.speeds[k + 1] - self.speeds[k])
        return k, k + 1, float(w)

    def effectiveness(self, speed: float, axes="full") -> np.ndarray:
        """Derivatives (n, m) on ``axes`` at ``speed`` (linear interpolation)."""
        a, b, w = self._weights(speed)
        B = (1 - w) * self.derivatives[a] + w * self.derivatives[b]
        return B[axis_rows(axes)]

    def trim_at(self, speed: float) -> np.ndarray:
        """Trim inputs (m,) SI at ``speed``."""
        a, b, w = self._weights(speed)
        return (1 - w) * self.trim[a] + w * self.trim[b]

    def parked(self, speed: float) -> np.ndarray:
        """Rotors stopped at trim with no effect at ``speed``."""
        B = self.effectiveness(speed)
        return (np.array(self.kinds) == "rotor") & (self.trim_at(speed) == 0) & ~B.any(axis=0)

    def increment_limits(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """``(u_min - u0, u_max - u0)`` at ``speed``; ``[0, 0]`` for parked rotors."""
        u0 = self.trim_at(speed)
        park = self.parked(speed)
        return np.where(park, 0.0, self.lower - u0), np.where(park, 0.0, self.upper - u0)

    def trim_inside(self, speed: float) -> np.ndarray:
        """Whether each effector's trim lies within the active limits at ``speed``."""
        lo, hi = self.increment_limits(speed)
        return (lo <= 0) & (hi >= 0)

    def allocation_weights(self, axes: str) -> np.ndarray | None:
        """The file's allocation weights for ``axes`` (m,), 1 where absent; None if none."""
        key = {"lon": "longitudinal", "lat": "lateral"}.get(axes, axes)
        w = self.weights.get(key)
        return None if w is None else np.where(np.isnan(w), 1.0, w)

    def at(self, speed: float, *, increments: bool = True) -> Vehicle:
        """The linear model at ``speed`` as a :class:`~ftsizing.model.vehicle.Vehicle`.

        With ``increments=True`` (default) inputs and limits are increments about
        trim and the nominal effort is zero (trim is the origin); otherwise the
        limits are absolute. ``extras`` holds the speed, the trim and the
        absolute limits; with increments each effector's ``basis["trim"]`` is its
        trim (SI), from which a lost effector stops (absolute output zero:
        :meth:`~ftsizing.model.failures.FailureCase.u0_prime`).
        """
        B = self.effectiveness(speed)
        u0 = self.trim_at(speed)
        lo, hi = self.increment_limits(speed) if increments else (self.lower, self.upper)
        effs = tuple(
            Effector(
                name=n,
                kind=k,
                lower=float(lo[j]),
                upper=float(hi[j]),
                derivatives=B[:, j].copy(),
                unit="rpm" if k == "rotor" else "deg",
                partner=p,
                label=n,
                basis={"group": g, **({"trim": float(u0[j])} if increments else {})},
                dynamics=self.dynamics[j] if self.dynamics else EffectorDynamics(),
            )
            for j, (n, k, g, p) in enumerate(zip(self.effector_names, self.kinds, self.groups, self.partners))
        )
        return Vehicle(
            name=self.name,
            effectors=effs,
            mass=self.mass,
            inertia=self.inertia,
            flight=FlightCondition(u_b0=float(speed)),
            A=np.zeros((9, 9)),
            authority_axes=AXES,
            u0_full=np.zeros(6),
            description=self.description,
            source=self.source,
            extras={
                "speed_m_s": float(speed),
                "trim": u0,
                "lower_abs": self.lower,
                "upper_abs": self.upper,
                "limits": self.limits,
                "increments": increments,
            },
        )

    def __repr__(self) -> str:
        return (
            f"ScheduledVehicle({self.name!r}, m={self.m}, {len(self.speeds)} speeds "
            f"{self.speeds[0]:g}-{self.speeds[-1]:g} m/s, limits={self.limits!r})"
        )


def _limits(spec: ScheduledSpec, ls: _LimitSet) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = [], []
    for e in spec.effectors:
        if e.group == "surface":
            a, b = (math.radians(x) for x in ls.surface_deg)
        else:
            a, b = ((x * _RPM) for x in (ls.lift_rpm if e.group == "lift" else ls.pusher_rpm))
        lo.append(a)
        hi.append(b)
    return np.array(lo), np.array(hi)


def scheduled_vehicle_from_data(data: dict, source: str | None = None) -> ScheduledVehicle:
    """Validate a parsed ``schedule:`` model file and build the :class:`ScheduledVehicle`."""
    spec = validate(ScheduledSpec, data, source)
    names = [e.name for e in spec.effectors]
    K = len(spec.schedule.speeds_m_s)
    D = np.zeros((K, 6, len(names)))
    trim = np.zeros((K, len(names)))
    for j, e in enumerate(spec.effectors):
        deriv = e.derivatives_per_rad_s or e.derivatives_per_rad
        for axis, vals in deriv.items():
            D[:, AXES.index(axis), j] = vals
        trim[:, j] = np.array(e.trim_rpm) * _RPM if e.kind == "rotor" else np.radians(e.trim_deg)
    weights = {}
    for axes, w in spec.allocation_weights.items():
        key = {"lon": "longitudinal", "lat": "lateral"}.get(axes, axes)
        weights[key] = np.array([w.get(n, np.nan) for n in names], dtype=float)
    I = spec.inertia_kg_m2
    return ScheduledVehicle(
        name=spec.name,
        effector_names=tuple(names),
        kinds=tuple(e.kind for e in spec.effectors),
        groups=tuple(e.group for e in spec.effectors),
        partners=tuple(e.partner for e in spec.effectors),
        speeds=np.array(spec.schedule.speeds_m_s),
        derivatives=D,
        trim=trim,
        limit_sets={k: _limits(spec, v) for k, v in spec.limit_sets.items()},
        limits=spec.limits,
        mass=spec.mass_kg,
        inertia=np.diag([I.Ixx, I.Iyy, I.Izz]),
        weights=weights,
        description=spec.description,
        source=source,
        dynamics=_dynamics(spec, source),
    )


def _dynamics(spec: ScheduledSpec, source: str | None) -> tuple[EffectorDynamics, ...]:
    """Each effector's dynamics in SI: its own ``dynamics:``, else its group's, else ideal."""
    out = []
    for i, e in enumerate(spec.effectors):
        own = e.dynamics is not None
        given = e.dynamics if own else spec.dynamics.get(e.group)
        field_name = f"effectors[{i}].dynamics" if own else f"dynamics.{e.group}"
        unit = "rpm" if e.kind == "rotor" else "deg"
        try:
            dyn = EffectorDynamics() if given is None else given.to_dynamics(unit, e.kind, field=field_name)
        except InputError as exc:
            raise exc.located(source) from None
        out.append(dyn)
    return tuple(out)
