"""The exact index: radius of the largest ball about u0 in eq 33's attainable set.

The attainable set of ``u = Bl δ + Bnl |δ|`` is the union of the 2^s branch
zonotopes (one arm of each V column); the index is computed with a certified
bracket by :func:`ftsizing.controllability.exact_index.exact_index`, its maximum
over the sizing factors is at K = k_cap
(:func:`~ftsizing.controllability.exact_index.max_exact_index`, monotonicity) and
its gradient comes from the active facets
(:func:`~ftsizing.controllability.exact_index.exact_index_gradient`). It is
continuous (1-Lipschitz in u0), the index to constrain in optimisation.

Verdicts and the sizing's verification compare its certified lower bound with the
requirement; sizing holds the required ball in one branch zonotope
(``sizing_models``: the branches, :func:`ftsizing.size_case` Notes).
"""

from __future__ import annotations

from ftsizing.controllability.exact_index import (
    ExactIndexGradient,
    branch_sets,
    exact_index,
    exact_index_gradient,
    max_exact_index,
)
from ftsizing.controllability.indices.registry import IndexDefinition, IndexMaximum

__all__ = ["EXACT", "exact_bounds", "exact_gradient", "exact_maximum", "exact_of_model"]


def exact_of_model(Bl, Bnl, lower, upper, u0, *, degenerate="min", rtol=1e-6):
    """:func:`~ftsizing.controllability.exact_index.exact_index` (``degenerate`` does not apply).

    ``rtol``: the relative width of the certified bracket at which the search stops
    (0: to rounding).

    Returns
    -------
    ExactIndex
    """
    return exact_index(Bl, Bnl, lower, upper, u0, rtol=rtol)


def exact_maximum(Bl, Bnl, lower, upper, u0, *, k_cap, frozen=None, degenerate="min") -> IndexMaximum:
    """The exact index at K = k_cap (its maximum over 1 ≤ K ≤ k_cap).

    Returns
    -------
    IndexMaximum
        ``certified``: the certified lower bound of the maximum when it is positive,
        else the value (a verdict is then negative either way).
    """
    top = max_exact_index(Bl, Bnl, lower, upper, u0, k_cap=k_cap, frozen=frozen)
    certified = top.index.lower_bound if top.value > 0 else top.value
    return IndexMaximum(top.value, top.K, top.status, certified)


def exact_gradient(Bl, Bnl, lower, upper, u0) -> ExactIndexGradient:
    """The exact index (to rounding, ``rtol=0``) and its gradient from the active facets."""
    r = exact_index(Bl, Bnl, lower, upper, u0, rtol=0.0)
    return exact_index_gradient(Bl, Bnl, lower, upper, u0, index=r)


def exact_bounds(Bl, Bnl, lower, upper, u0) -> tuple[float, float]:
    """The certified bracket (lower, upper) of the exact index."""
    r = exact_index(Bl, Bnl, lower, upper, u0)
    return r.lower_bound, r.upper_bound


EXACT = IndexDefinition(
    name="exact",
    label="exact index",
    description="radius of the largest ball about u0 in eq 33's nonlinear attainable set",
    evaluate=exact_of_model,
    short_label="exact",
    maximum=exact_maximum,
    gradient=exact_gradient,
    bounds=exact_bounds,
    continuous=True,
    verifies_lower_bound=True,
    result_field="exact",
    maximum_at="K=cap",
    sizing_models=branch_sets,
)
