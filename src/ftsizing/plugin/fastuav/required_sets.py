r"""FAST-UAV adapter: a block's required set, given as options, for ``index='required_set'``.

A FAST-UAV block evaluates the required-set index λ (the largest scale with u0 + λR
attainable, :mod:`ftsizing.controllability.indices.required_set`) on a set its
configuration gives as options, as a scenario's ``required_set:`` section would:

.. code-block:: yaml

    fault_tolerance:
      id: ftsizing.fastuav.multirotor_fault_tolerance
      index: required_set
      alpha: 1.0                       # λ ≥ 1: the set itself is the requirement
      required_set: {template: multirotor_hover}
      inertia: [0.4028, 0.4028, 0.6883]   # Ixx Iyy Izz, kg·m² (for accelerations on L M N)

``required_set`` takes the fields of the scenario section (``template``, ``efforts`` in
N and N·m, ``accelerations`` in m/s² and rad/s², ``thrust_headroom``, ``shape``), or
``by_condition: {hover: {...}, cruise: {...}}`` where the block has both conditions (the
hybrid); it is validated by the scenario's own model
(:class:`~ftsizing.model.required_sets.RequiredSetSpec`) and converted by its one
conversion (:func:`~ftsizing.model.required_sets.build_required_set`) with the mass of
the condition (FAST-UAV's MTOW input, so that the set follows the design's mass) and the
``inertia`` option, FAST-UAV having no inertia of its aircraft.

The set moves with the mass on the axes given as a fraction of the weight or as a linear
acceleration (each such extent is proportional to m, the others are fixed), and λ with
it. On λ's active facet ξ, touched along r ∈ ∂R (R's support point, or the binding ray
on the union of branches), the envelope theorem gives that term of the derivative,

.. math::

    \left.\frac{\partial\lambda}{\partial m}\right|_{B, u_0}
        = -\frac{\lambda}{\xi^\top r}\sum_i \xi_i\, r_i\, \frac{1}{e_i}\frac{\partial e_i}{\partial m},

with e_i the extent of axis i on r_i's side (:func:`set_mass_derivative`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices.required_set import is_set_index, required_set_index
from ftsizing.io.errors import InputError
from ftsizing.io.resources import validate
from ftsizing.model.required_sets import RequiredSet, RequiredSetSpec, build_required_set

__all__ = [
    "block_required_set",
    "declare_required_set_options",
    "required_set_mass_rates",
    "required_set_needed",
    "set_mass_derivative",
]

#: Where a block's set comes from, for errors: its options in the FAST-OAD configuration.
SOURCE = "options"


def declare_required_set_options(options) -> None:
    """Declare ``required_set`` (a scenario-style mapping, or None) and ``inertia`` on a block.

    Parameters
    ----------
    options : OptionsDictionary
        The block's ``self.options``.
    """
    options.declare(
        "required_set",
        default=None,
        allow_none=True,
        types=dict,
        desc="the required set of index required_set, as a scenario's required_set: section "
        "(template, efforts, accelerations, thrust_headroom; or by_condition: {hover, cruise})",
    )
    options.declare(
        "inertia",
        default=None,
        allow_none=True,
        desc="principal moments of inertia Ixx, Iyy, Izz (kg*m**2) converting angular accelerations",
    )


def required_set_needed(options) -> bool:
    """Whether the block's index measures a required set; InputError when it has none.

    Parameters
    ----------
    options : OptionsDictionary
        The block's options (``index``, ``required_set``).

    Returns
    -------
    bool
        True for a set index (``required_set``) with its set given.

    Raises
    ------
    InputError
        A set index without the option ``required_set``.
    """
    if not is_set_index(options["index"]):
        return False
    if options["required_set"] is None:
        raise InputError(
            f"index {options['index']!r} needs the option required_set (e.g. "
            "required_set: {template: multirotor_hover})",
            source=SOURCE,
            field="required_set",
        )
    return True


def _inertia(options):
    """The ``inertia`` option as a diagonal (3, 3) matrix, or None."""
    inertia = options["inertia"]
    if inertia is None:
        return None
    moments = np.asarray(inertia, dtype=float).reshape(-1)
    if moments.size != 3:
        raise InputError(f"expected Ixx, Iyy, Izz, got {inertia!r}", source=SOURCE, field="inertia")
    return np.diag(moments)


def _condition_spec(options, condition: str):
    """The validated set of ``condition`` and its field: the section, or its by_condition entry."""
    section = validate(RequiredSetSpec, dict(options["required_set"]), SOURCE, prefix="required_set")
    if section.by_condition is None:
        return section, "required_set"
    if condition not in section.by_condition:
        raise InputError(
            f"no required set for condition {condition!r}; by_condition gives "
            f"{', '.join(section.by_condition)}",
            source=SOURCE,
            field="required_set.by_condition",
        )
    return section.by_condition[condition], f"required_set.by_condition.{condition}"


def block_required_set(options, axes, *, mass: float, g: float, condition: str = "hover") -> RequiredSet:
    """The block's required set on ``axes`` at ``condition``, at the design's ``mass``.

    Parameters
    ----------
    options : OptionsDictionary
        The block's options (``required_set``, ``inertia``).
    axes : sequence of str
        The condition's authority axes (Z L M N in hover, X L M N in cruise).
    mass : float
        The mass of the condition, kg (FAST-UAV's MTOW).
    g : float
        Gravity, m/s².
    condition : str
        ``'hover'`` or ``'cruise'``: the ``by_condition`` entry read, if the option has one.

    Returns
    -------
    RequiredSet

    Raises
    ------
    InputError
        A malformed set, a condition ``by_condition`` lacks, an axis the condition lacks,
        an authority axis without extent, or accelerations on L M N without ``inertia``,
        naming the field.
    """
    spec, field = _condition_spec(options, condition)
    return build_required_set(
        spec, tuple(axes), mass=mass, inertia=_inertia(options), g=g, source=SOURCE, field=field
    )


def required_set_mass_rates(build, mass: float) -> tuple[np.ndarray, np.ndarray]:
    """(1/e) ∂e/∂m of each extent, along −axis and +axis: 1/m where e ∝ m, 0 where fixed.

    Each extent is either proportional to the mass (thrust headroom, a linear
    acceleration) or independent of it, so the set built at 2m gives the rate exactly.

    Parameters
    ----------
    build : callable
        ``mass -> RequiredSet`` (:func:`block_required_set` at the other options).
    mass : float
        kg.

    Returns
    -------
    minus, plus : ndarray (n,)
        1/kg.
    """
    at, twice = build(mass), build(2.0 * mass)
    return (twice.minus / at.minus - 1.0) / mass, (twice.plus / at.plus - 1.0) / mass


def set_mass_derivative(Bl, Bnl, lower, upper, u0, required: RequiredSet, rates) -> float:
    r"""∂λ/∂m through the set alone (B and u0 fixed): the module docstring's envelope term.

    Parameters
    ----------
    Bl, Bnl, lower, upper, u0 : array_like
        The failed system, as :func:`~ftsizing.controllability.indices.required_set.required_set_index`.
    required : RequiredSet
        The set at the design's mass.
    rates : tuple of ndarray (n,)
        :func:`required_set_mass_rates`.

    Returns
    -------
    float
        0 where λ has no active facet (no full-dimensional branch).
    """
    r = required_set_index(Bl, Bnl, lower, upper, u0, required, directions=0)
    if r.branch is None:
        return 0.0
    ray, xi = r.support_point, r.normal
    minus, plus = rates
    share = np.where(ray >= 0.0, plus, minus)
    return -r.value * float(xi @ (ray * share)) / float(xi @ ray)
