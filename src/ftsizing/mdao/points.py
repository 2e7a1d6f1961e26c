"""Flight conditions of the loop: one OpenMDAO "point" per condition, and its variable names.

A scenario without ``conditions:`` sizes at the vehicle's own flight condition,
with the variable names of the sizing paper's loop (``data:mission:cruise:speed``,
``data:control:effectiveness:linear``, ...): one point, named as before. A vehicle
whose own model is a hover model (speed 0, a multirotor) has no such "cruise" names:
its one point is the condition ``hover``, named as below.

With ``conditions:`` (``[{name: hover, speed_m_s: 0}, {name: cruise, speed_m_s: 19}]``)
the loop is a multipoint model in the way OpenMDAO users build one (one group of
boxes per point, the shared design outside): per condition ``<c>``, a subgroup
``loop.<c>`` holds its effectiveness, nominal trim, XACAI and sizing-allocation
boxes, and every variable that depends on the condition carries its name after
the discipline prefix, as FAST-OAD names mission phases::

    data:mission:<c>:speed, data:mission:<c>:air_density
    data:control:<c>:effectiveness:linear / :even, data:control:<c>:limits:lower / :upper
    data:control:<c>:nominal_effort, data:control:<c>:nominal_trim
    data:control:<c>:xacai:reference / :required / :as_sized / :max_resized
    data:aerodynamics:aircraft:<c>:CL / :drag
    data:sizing:<c>:cases:K / :delta0 / :residual / :solved / :status
    data:control:<c>:rank:margin / :value / :full, data:control:<c>:controllable

The design (MTOW, areas, thrusts, arms, masses, ``data:sizing:K_max``) is shared:
K_max is the maximum over conditions × failure cases (eq 53 over both).
``<c>`` is the condition's name with every character other than a letter, a
digit or ``_`` replaced by ``_`` (``v30.9`` → ``v30_9``).
"""

from __future__ import annotations

import re

from ftsizing.io.variables import CONDITION_PREFIXES
from ftsizing.model.conditions import Condition

__all__ = ["condition_key", "default_condition", "point_name"]

_PREFIXES = CONDITION_PREFIXES


def condition_key(name: str) -> str:
    """The condition's name as it appears in variable and subsystem names."""
    key = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return key if key[:1].isalpha() else f"c_{key}"


def point_name(name: str, key: str | None) -> str:
    """The variable ``name`` of the loop at the condition ``key`` (None: the one-point names)."""
    if key is None:
        return name
    for old, new in _PREFIXES:
        if name.startswith(old):
            return new.format(c=key) + name[len(old) :]
    return name


def default_condition(vehicle) -> Condition:
    """The one condition of a scenario without ``conditions:``: the vehicle's own.

    Its axes are the vehicle's authority axes (a hover model already says Z L M N).
    """
    fc = vehicle.flight
    return Condition(
        "hover" if fc.u_b0 == 0 else "cruise",
        float(fc.u_b0),
        float(fc.air_density),
        tuple(vehicle.authority_axes),
    )
