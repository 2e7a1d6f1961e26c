r"""The required-set index's derivative when the required set itself moves (a mass, an inertia).

A set given as accelerations or as thrust headroom scales with the vehicle's mass
(ΔF = m a, h m g; :meth:`~ftsizing.model.required_sets.RequiredSet.at`), so λ changes
with the mass even where the model and the trim u0 do not. With λ at its active facet
(unit normal ξ, touching point u0 + λ r* of the facet ξ·x = d, r* ∈ ∂R; eq (1) of
:mod:`ftsizing.controllability.indices.required_set`),

.. math::

    \lambda = \frac{d - \xi^\top u_0}{\xi^\top r^*}, \qquad
    \frac{\partial\lambda}{\partial t} = -\lambda\,
        \frac{\xi^\top \dot r^*}{\xi^\top r^*}, \qquad
    \dot r^*_i = r^*_i\,\frac{\dot e_i}{e_i},

for a parameter t that moves R's extents e at rates ė (the extent on r*_i's side:
``plus`` where r*_i ≥ 0, ``minus`` below). On one branch r* is R's support point in ξ
and ξ·r* = h_R(ξ), so this is −λ (∂h_R/∂t)/h_R (a box:
∂h_R/∂t = Σ_i max-side ė_i |ξ_i|); on the union it is the binding ray's, the same
formula by the envelope theorem on λ = inf over ∂R of the ray's first exit. The model
(B_l, B_nl, limits) and u0 are held: a trim that depends on the same parameter adds
its own term through ∂λ/∂u0 (:func:`~ftsizing.controllability.indices.required_set.required_set_gradient`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices.required_set import RequiredSetIndex, required_set_index
from ftsizing.model.required_sets import RequiredSet

__all__ = ["required_set_extent_rate", "required_set_mass_partial"]


def required_set_extent_rate(result: RequiredSetIndex, d_minus, d_plus) -> float:
    r"""∂λ/∂t of a required-set index when R's extents move at rates (d_minus, d_plus).

    .. math::
        \frac{\partial\lambda}{\partial t} = -\lambda\,\frac{\xi^\top (r^*\circ\dot e/e)}{\xi^\top r^*}

    (module docstring), the model and u0 held.

    Parameters
    ----------
    result : RequiredSetIndex
        λ with its binding facet (``normal``), its point of R (``support_point``) and
        the set (``required``), from
        :func:`~ftsizing.controllability.indices.required_set.required_set_index`.
    d_minus, d_plus : array_like (n,)
        ∂(minus, plus)/∂t, the extents' rates.

    Returns
    -------
    float
        0 where λ has no binding facet (no full-dimensional branch: λ = 0).

    References
    ----------
    docs/required_sets.md (the gradient from the active facet); Durham, the required
    moment set (J. Guidance 16(4), 1993).

    Examples
    --------
    >>> import numpy as np
    >>> from ftsizing.controllability.indices.required_set import required_set_index
    >>> from ftsizing.model.required_sets import RequiredSet
    >>> R = RequiredSet(("X", "Z"), "box", np.ones(2), np.ones(2))
    >>> r = required_set_index(np.eye(2), None, [-2.0, -2.0], [2.0, 2.0], [0.0, 0.0], R)
    >>> round(r.value, 12), round(required_set_extent_rate(r, np.ones(2), np.ones(2)), 12)
    (2.0, -2.0)
    """
    req = result.required
    if result.branch is None or req is None:
        return 0.0
    r = np.asarray(result.support_point, dtype=float)
    rate = np.where(r >= 0, np.asarray(d_plus, float) / req.plus, np.asarray(d_minus, float) / req.minus)
    xi = np.asarray(result.normal, dtype=float)
    return float(-result.value * (xi @ (r * rate)) / (xi @ r))


def required_set_mass_partial(Bl, Bnl, lower, upper, u0, required: RequiredSet) -> float:
    """∂λ/∂m of the model about u0 for a set that follows the mass (:meth:`RequiredSet.mass_rates`).

    Parameters
    ----------
    Bl, Bnl, lower, upper, u0 : array_like
        As :func:`~ftsizing.controllability.indices.required_set.required_set_index`.
    required : RequiredSet
        The set at the current mass.

    Returns
    -------
    float
        1/kg; 0 for a set given in N and N·m.

    References
    ----------
    docs/required_sets.md.

    Examples
    --------
    >>> import numpy as np
    >>> from ftsizing.model.required_sets import required_set_from_mapping
    >>> R = required_set_from_mapping({"accelerations": {"X": 1.0, "Z": 1.0}}, ("X", "Z"), mass=2.0)
    >>> round(required_set_mass_partial(np.eye(2), None, [-4.0, -4.0], [4.0, 4.0], [0.0, 0.0], R), 12)
    -1.0
    """
    if not required.follows_mass:
        return 0.0
    r = required_set_index(Bl, Bnl, lower, upper, u0, required, directions=0)
    return required_set_extent_rate(r, *required.mass_rates())
