"""Effector dynamics: how fast an effector follows its command.

A model file may give each effector a ``dynamics:`` mapping::

    dynamics: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}

Every field is optional; an effector without ``dynamics:`` is ideal (it is where it
is commanded, at once), which is what the static indices assume. The fields:

``rate_limit_per_s``
    The largest speed of the effector, in the unit of its limits per second: deg/s for
    a surface given in ``limits_deg``, rpm/s, N/s, or 1/s for a thrust setting.
``time_constant_s``
    A first-order lag ``τ δ̇ = c − δ``.
``bandwidth_rad_s`` and ``damping``
    A second-order actuator ``δ̈ = ω² (c − δ) − 2 ζ ω δ̇`` instead of the lag
    (give both, and no ``time_constant_s``).
``delay_s``
    A transport delay on the command.
``spin_up_s`` and ``spin_down_s``
    For rotors: the lag's time constant when the command is above (spin-up) or below
    (spin-down) the current setting; give both, and no ``time_constant_s``.

The values are converted to SI once, on load, as the limits are. The closed loop of
:mod:`ftsizing.dynamics` reads them; the static indices ignore them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel

__all__ = ["EffectorDynamics", "EffectorDynamicsSpec"]


@dataclass(frozen=True)
class EffectorDynamics:
    """The response of one effector to its command (SI; None: not modelled).

    Attributes
    ----------
    rate_limit : float or None
        Largest |δ̇|, SI per second (rad/s for surfaces); None: unlimited.
    time_constant : float or None
        First-order lag τ, s (``τ δ̇ = c − δ``).
    bandwidth : float or None
        Natural frequency ω of a second-order actuator, rad/s.
    damping : float or None
        Damping ratio ζ of the second-order actuator.
    delay : float
        Transport delay of the command, s (0: none).
    spin_up, spin_down : float or None
        Rotors: the lag's time constant when speeding up or slowing down, s.

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation: the actuator models (rate limit, first- or
    second-order lag, delay) whose parameters this record holds.

    Examples
    --------
    >>> import ftsizing as fts
    >>> fts.EffectorDynamics(rate_limit=1.0).delay
    0.0
    """

    rate_limit: float | None = None
    time_constant: float | None = None
    bandwidth: float | None = None
    damping: float | None = None
    delay: float = 0.0
    spin_up: float | None = None
    spin_down: float | None = None

    @property
    def order(self) -> int:
        """0 for an ideal (algebraic) actuator, 1 for a lag or spin-up/down, 2 for second order."""
        if self.bandwidth is not None:
            return 2
        return 1 if (self.time_constant is not None or self.spin_up is not None) else 0

    @property
    def ideal(self) -> bool:
        """No lag, no rate limit and no delay: the effector is where it is commanded."""
        return self.order == 0 and self.rate_limit is None and self.delay == 0.0

    def lag_constants(self) -> tuple[float, float]:
        """The lag's time constants (rising, falling), s; (0, 0) for an ideal actuator.

        Returns
        -------
        tuple of float
            ``(τ, τ)`` for a first-order lag, ``(spin_up, spin_down)`` for a rotor.
        """
        if self.spin_up is not None:
            return self.spin_up, self.spin_down
        tau = self.time_constant or 0.0
        return tau, tau


def _rate_scale(unit: str) -> float:
    """SI per file unit of a rate: deg/s → rad/s, rpm/s → rad/s², otherwise 1."""
    if unit == "deg":
        return math.pi / 180.0
    if unit == "rpm":
        return 2.0 * math.pi / 60.0
    return 1.0


class EffectorDynamicsSpec(StrictModel):
    """An effector's ``dynamics:`` in a model file (rate in the limits' unit per second)."""

    rate_limit_per_s: float | None = Field(
        None,
        gt=0,
        description="largest speed, in the unit of the limits per second (deg/s, rpm/s, N/s, 1/s); "
        "omitted: unlimited",
    )
    time_constant_s: float | None = Field(None, gt=0, description="first-order lag τ, s")
    bandwidth_rad_s: float | None = Field(None, gt=0, description="second-order natural frequency ω, rad/s")
    damping: float | None = Field(None, gt=0, description="second-order damping ratio ζ")
    delay_s: float = Field(0.0, ge=0, description="transport delay of the command, s")
    spin_up_s: float | None = Field(None, gt=0, description="rotors: lag time constant speeding up, s")
    spin_down_s: float | None = Field(None, gt=0, description="rotors: lag time constant slowing down, s")

    @model_validator(mode="after")
    def _one_response(self):
        pairs = (("bandwidth_rad_s", "damping"), ("spin_up_s", "spin_down_s"))
        for a, b in pairs:
            if (getattr(self, a) is None) != (getattr(self, b) is None):
                missing = b if getattr(self, b) is None else a
                raise FieldError(missing, f"give {a} and {b} together")
        given = [
            name
            for name, value in (
                ("time_constant_s", self.time_constant_s),
                ("bandwidth_rad_s", self.bandwidth_rad_s),
                ("spin_up_s", self.spin_up_s),
            )
            if value is not None
        ]
        if len(given) > 1:
            raise FieldError(
                given[1], f"give one response: time_constant_s, bandwidth_rad_s or spin_up_s; got {given}"
            )
        return self

    def to_dynamics(self, unit: str, kind: str, field: str = "dynamics") -> EffectorDynamics:
        """The SI :class:`EffectorDynamics` of an effector whose limits are in ``unit``.

        Parameters
        ----------
        unit : str
            The unit of the effector's limits (``deg``, ``rpm``, ``N``, ``-``).
        kind : {'surface', 'rotor'}
            Spin-up and spin-down times are for rotors only.
        field : str
            The field named in errors.

        Returns
        -------
        EffectorDynamics

        Raises
        ------
        InputError
            Spin-up/down times on a surface.
        """
        if kind != "rotor" and self.spin_up_s is not None:
            raise InputError(
                "spin_up_s and spin_down_s are for rotors; a surface takes time_constant_s",
                field=f"{field}.spin_up_s",
            )
        rate = None if self.rate_limit_per_s is None else self.rate_limit_per_s * _rate_scale(unit)
        return EffectorDynamics(
            rate_limit=rate,
            time_constant=self.time_constant_s,
            bandwidth=self.bandwidth_rad_s,
            damping=self.damping,
            delay=self.delay_s,
            spin_up=self.spin_up_s,
            spin_down=self.spin_down_s,
        )
