"""FAST-UAV adapter: a block's required set, given as options, for ``index='required_set'``.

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
N and N·m, ``accelerations`` in m/s² and rad/s², ``thrust_headroom``, ``shape``); the
accelerations are converted with the block's MTOW input (so the set follows the design's
mass) and the ``inertia`` option, FAST-UAV having no inertia of the multirotor.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices.required_set import is_set_index
from ftsizing.io.errors import InputError
from ftsizing.model.required_sets import RequiredSet, required_set_from_mapping

__all__ = ["block_required_set", "declare_required_set_options", "required_set_needed"]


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
        "(template, efforts, accelerations, thrust_headroom)",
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
            field="required_set",
        )
    return True


def block_required_set(options, axes, *, mass: float, g: float) -> RequiredSet:
    """The block's required set on ``axes`` at the design's ``mass``.

    Parameters
    ----------
    options : OptionsDictionary
        The block's options (``required_set``, ``inertia``).
    axes : sequence of str
        The block's authority axes (Z L M N in hover).
    mass : float
        The design's mass, kg (MTOW).
    g : float
        Gravity, m/s².

    Returns
    -------
    RequiredSet

    Raises
    ------
    InputError
        A malformed set, or accelerations on L M N without ``inertia``, naming the field.
    """
    inertia = options["inertia"]
    if inertia is not None:
        moments = np.asarray(inertia, dtype=float).reshape(-1)
        if moments.size != 3:
            raise InputError(f"expected Ixx, Iyy, Izz, got {inertia!r}", field="inertia")
        inertia = np.diag(moments)
    return required_set_from_mapping(
        dict(options["required_set"]), tuple(axes), mass=mass, inertia=inertia, g=g, source="options"
    )
