"""Flight conditions: where a vehicle must survive its failures (hover, cruise, transition).

A study may hold several conditions; K_max is then taken over conditions × failure
cases (the design card's "Flight conditions"). A condition is a speed and,
optionally, an air density and the authority axes:

* **hover** (speed 0): no dynamic pressure, so control surfaces carry no effort;
  u0 is the weight on Z and the authority axes are Z L M N;
* **cruise** (speed > 0): the vehicle's own axes (X L M N for the sizing paper's hybrid).

Scenario and model files write a condition as ``{name: hover, speed_m_s: 0}``
(:class:`ConditionSpec`); the rest of ftsizing sees :class:`Condition`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydantic import Field, field_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import StrictModel
from ftsizing.model.vehicle import AXES

__all__ = ["HOVER_AXES", "Condition", "ConditionSpec", "conditions_from_specs", "hover_effort"]

#: Authority axes in hover: thrust and the three moments (Du et al. 2015).
HOVER_AXES = ("Z", "L", "M", "N")


@dataclass(frozen=True)
class Condition:
    """One flight condition of a study.

    Attributes
    ----------
    name : str
        How results name it (``hover``, ``cruise``, ``v30.9``).
    speed : float
        Airspeed, m/s (0: hover).
    air_density : float or None
        kg/m³; None takes the vehicle's.
    axes : tuple of str or None
        Authority axes; None takes :data:`HOVER_AXES` in hover, the vehicle's otherwise.
    """

    name: str
    speed: float
    air_density: float | None = None
    axes: tuple[str, ...] | None = None

    @property
    def is_hover(self) -> bool:
        return self.speed == 0.0

    def authority_axes(self, vehicle_axes: Sequence[str]) -> tuple[str, ...]:
        """The axes of the authority index at this condition."""
        if self.axes is not None:
            return tuple(self.axes)
        return HOVER_AXES if self.is_hover else tuple(vehicle_axes)


class ConditionSpec(StrictModel):
    """A flight condition in a file: ``{name: cruise, speed_m_s: 16, air_density_kg_m3: 1.2}``."""

    name: str = Field(
        pattern=r"^[A-Za-z_][A-Za-z0-9_.+-]*$",
        description="how results name the condition (hover, cruise, ...)",
    )
    speed_m_s: float = Field(ge=0, description="airspeed, m/s; 0 is hover (negative speeds are refused)")
    air_density_kg_m3: float | None = Field(None, gt=0, description="air density; default: the vehicle's")
    axes: list[str] | None = Field(
        None, description="authority axes; default Z L M N in hover, the vehicle's otherwise"
    )

    @field_validator("axes")
    @classmethod
    def _axes(cls, v):
        if v is None:
            return v
        bad = [a for a in v if a not in AXES]
        if bad or not v or len(set(v)) != len(v):
            raise ValueError(f"expected distinct axes among {', '.join(AXES)}, got {v}")
        return v

    def condition(self) -> Condition:
        return Condition(
            self.name,
            float(self.speed_m_s),
            self.air_density_kg_m3,
            None if self.axes is None else tuple(self.axes),
        )


def conditions_from_specs(
    specs: Sequence[ConditionSpec], *, source=None, field: str = "conditions"
) -> tuple[Condition, ...]:
    """The :class:`Condition` of each spec; two conditions of one name are an InputError."""
    out = tuple(s.condition() for s in specs)
    names = [c.name for c in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(
            f"two conditions are named {dup[0]!r}; give each its own name", source=source, field=field
        )
    return out


def hover_effort(Bf_full, mass: float, g: float, *, source=None, field: str = "conditions"):
    """u0 in hover (6,): the weight on Z, in the direction the effectors' thrust acts.

    Models keep one sign convention for thrust: Du et al.'s hexacopters write it
    as -Z (body Z down), the sizing paper's eq 83 as +Z. The effort the effectors
    must supply is m g along their own thrust direction, so u0_Z = m g · sign(Σ_i B_Z,i).

    Raises
    ------
    InputError
        When no effector acts on Z (the vehicle cannot hover).
    """
    total = float(np.sum(np.asarray(Bf_full, dtype=float)[AXES.index("Z")]))
    if total == 0.0:
        raise InputError(
            "no effector acts on Z: the vehicle cannot hover (give lift rotors, or "
            "a condition with speed > 0)",
            source=source,
            field=field,
        )
    u0 = np.zeros(6)
    u0[AXES.index("Z")] = mass * g * np.sign(total)
    return u0
