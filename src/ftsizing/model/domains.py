"""Physical domains of the FAST-OAD variables: where a value can describe an aircraft.

A length, a mass, an area, a thrust or a moment of inertia is positive; a ratio
lies in [0, 1]; a position is signed. :data:`DOMAINS` writes this once, as an
ordered table of name patterns (the last segments of a FAST-OAD ``data:`` name)
and their domain; the first pattern that matches a name gives its domain.

It is read where values enter ftsizing:

* a configuration model's ``inputs:`` (:func:`ftsizing.model.design_inputs.si_inputs`),
* the bounds of a scenario's DOE design variables (and of an optimisation's):
  both bounds must lie in the variable's domain (:func:`check_bounds`), so a DOE
  on an arm length of -0.5...0.3 m is refused at load,
* the ``variables`` command and ``docs/variables.md``, which show each domain.

The bounds of every domain are 0, 1 or infinite, and a bound of 1 only belongs to
dimensionless names: a domain therefore holds in any units of its quantity
(m or mm, kg or g), and no unit conversion is needed to check a value against it.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ftsizing.io.errors import InputError

__all__ = ["DOMAINS", "Domain", "check_bounds", "check_value", "domain_of"]


@dataclass(frozen=True)
class Domain:
    """An interval of the real line, each end open or closed.

    Attributes
    ----------
    lower, upper : float
        The ends; ``-inf`` / ``inf`` when unbounded.
    lower_open, upper_open : bool
        True when the end itself is outside the domain (``> 0`` rather than ``>= 0``).
    why : str
        The physical reason, as a user reads it (``a length``).
    """

    lower: float = -math.inf
    upper: float = math.inf
    lower_open: bool = False
    upper_open: bool = False
    why: str = "any real number"

    def __contains__(self, value: float) -> bool:
        above = value > self.lower if self.lower_open else value >= self.lower
        below = value < self.upper if self.upper_open else value <= self.upper
        return bool(above and below)

    @property
    def bounded(self) -> bool:
        """True when the domain excludes some real number."""
        return self.lower > -math.inf or self.upper < math.inf

    def __str__(self) -> str:
        if not self.bounded:
            return "any"
        if self.upper == math.inf:
            return f"{'>' if self.lower_open else '>='} {self.lower:g}"
        if self.lower == -math.inf:
            return f"{'<' if self.upper_open else '<='} {self.upper:g}"
        left, right = "(" if self.lower_open else "[", ")" if self.upper_open else "]"
        return f"{left}{self.lower:g}, {self.upper:g}{right}"


_POSITIVE = {"lower": 0.0, "lower_open": True}
_NON_NEGATIVE = {"lower": 0.0}
_FRACTION = {"lower": 0.0, "upper": 1.0}

#: (pattern on the FAST-OAD name, domain), first match wins. Positions (``:x``, ``:y``,
#: a product of inertia ``Ixz``) come first: they are signed.
DOMAINS: tuple[tuple[re.Pattern, Domain], ...] = tuple(
    (re.compile(pattern), domain)
    for pattern, domain in (
        (r":(x|y|z)$|:inertia:Ixz$", Domain(why="a signed position or product of inertia")),
        # a lifting surface's arm is the signed x distance of its aerodynamic centre behind
        # the CG: negative for a canard or a wing ahead of the CG
        (r":(wing|tail:horizontal|tail:vertical):arm$", Domain(why="a signed arm (a canard's is < 0)")),
        (r":(x_arm|y_arm)$", Domain(**_NON_NEGATIVE, why="a rotor's distance from a body axis")),
        (r":chord_ratio$", Domain(0.0, 1.0, True, False, "a hinge fraction of the chord")),
        (r":(span_ratio:inner|span_ratio:outer)$", Domain(**_FRACTION, why="a fraction")),
        (r":area_ratio$", Domain(0.0, 1.0, True, False, "a fraction of a lifting surface")),
        (r":(oswald_efficiency|CDi:e)$", Domain(0.0, 1.0, True, False, "an efficiency")),
        (r":CD0$", Domain(**_NON_NEGATIVE, why="a drag coefficient")),
        (r":lambda$", Domain(**_NON_NEGATIVE, why="a taper ratio")),
        (r":K_max$", Domain(lower=1.0, why="a sizing factor, eq 53")),
        (r":(mtow|MTOW)$", Domain(**_POSITIVE, why="the aircraft's mass")),
        (r"(:|_)mass$|:areal_density$", Domain(**_NON_NEGATIVE, why="a mass")),
        (r":inertia:I(xx|yy|zz)$", Domain(**_POSITIVE, why="a moment of inertia")),
        (r"thrust_to_weight$", Domain(**_POSITIVE, why="a thrust-to-weight ratio")),
        (r"torque_to_thrust$", Domain(**_POSITIVE, why="a torque-to-thrust ratio, a length")),
        (r"thrust(:takeoff|:max)?$|:torque:takeoff$", Domain(**_POSITIVE, why="a rotor's thrust or torque")),
        (r"(:area|_area|:surface)$", Domain(**_POSITIVE, why="an area")),
        (r":(span|length|radius|arm|diameter)$", Domain(**_POSITIVE, why="a length")),
        (r":(gravity|air_density|tail:efficiency)$", Domain(**_POSITIVE, why="a positive property")),
        (r":speed$", Domain(**_NON_NEGATIVE, why="an airspeed")),
    )
)

_ANY = Domain()


def domain_of(name: str) -> Domain:
    """The physical domain of the FAST-OAD variable ``name`` (any real number when unknown).

    Parameters
    ----------
    name : str
        A FAST-OAD name, e.g. ``data:geometry:arms:length``.

    Returns
    -------
    Domain
        The first entry of :data:`DOMAINS` whose pattern matches ``name``.
    """
    for pattern, domain in DOMAINS:
        if pattern.search(name):
            return domain
    return _ANY


def _outside(name: str, value: float, domain: Domain) -> str:
    return f"{name} = {value:g} is outside its physical domain {domain} ({domain.why})"


def check_value(name: str, value: float, *, source=None, field=None) -> None:
    """Refuse a value outside the domain of ``name``.

    Raises
    ------
    InputError
        Naming ``source`` and ``field``, the domain and why.
    """
    domain = domain_of(name)
    if value not in domain:
        raise InputError(_outside(name, value, domain), source=source, field=field)


def check_bounds(name: str, lower: float | None, upper: float | None, *, source=None, field=None) -> None:
    """Refuse design-variable bounds that leave the domain of ``name``.

    Both bounds must lie in the domain: a DOE or an optimiser may evaluate the
    design at either of them.

    Parameters
    ----------
    name : str
        The FAST-OAD name of the design variable.
    lower, upper : float or None
        Its bounds, in any units of its quantity (see the module docstring); None (a
        bound left out) is not checked.
    source, field : str, optional
        The file, and the field of the variable (``doe.design_variables[0]``).

    Raises
    ------
    InputError
        Naming ``<field>.lower`` or ``<field>.upper``.
    """
    domain = domain_of(name)
    for end, value in (("lower", lower), ("upper", upper)):
        if value is not None and value not in domain:
            where = f"{field}.{end}" if field else end
            raise InputError(
                f"bound {_outside(name, value, domain)}; choose bounds inside it",
                source=source,
                field=where,
            )
