"""XACAI, the sizing paper's extended available control authority index (eq 38-43).

The index itself is :func:`ftsizing.controllability.authority.xacai`, its maximum
over the sizing factors :func:`ftsizing.controllability.max_xacai.max_xacai` (a
linear programme in (K, t)) and its gradient
:func:`ftsizing.controllability.xacai_gradient.xacai_gradient` (the binding facet
pair); this module binds them into the registry's record.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.authority import xacai
from ftsizing.controllability.indices.registry import IndexDefinition, IndexMaximum
from ftsizing.controllability.max_xacai import max_xacai
from ftsizing.controllability.xacai_gradient import XACAIGradient, xacai_gradient

__all__ = ["XACAI", "xacai_central_differences", "xacai_index_gradient", "xacai_maximum"]


def xacai_maximum(Bl, Bnl, lower, upper, u0, *, k_cap, frozen=None, degenerate="min") -> IndexMaximum:
    """Largest XACAI over 1 ≤ K ≤ k_cap (:func:`~ftsizing.controllability.max_xacai.max_xacai`).

    Returns
    -------
    IndexMaximum
        ``certified`` is the LP's value itself (exact to the LP's tolerance).
    """
    best = max_xacai(Bl, Bnl, lower, upper, u0, k_cap=k_cap, frozen=frozen, degenerate=degenerate)
    return IndexMaximum(best.value, best.K, best.status, best.value)


def xacai_central_differences(Bl, Bnl, lower, upper, u0, h=1e-7) -> XACAIGradient:
    """XACAI's gradient by central differences, for a degenerate binding subset.

    A subset whose columns span fewer than n−1 dimensions sets d as a minimum over
    its null-space sphere, with no closed-form gradient; each entry is
    (ρ(x + s) − ρ(x − s)) / (2·s) with s = h max(1, |x|).
    """
    args = [np.array(a, dtype=float) for a in (Bl, Bnl, lower, upper, u0)]
    grads = []
    for k, x in enumerate(args):
        g = np.zeros_like(x)
        for idx in np.ndindex(x.shape):
            step = h * max(1.0, abs(x[idx]))
            vals = []
            for sgn in (1.0, -1.0):
                y = [a.copy() for a in args]
                y[k][idx] += sgn * step
                vals.append(xacai(*y).value)
            g[idx] = (vals[0] - vals[1]) / (2 * step)
        grads.append(g)
    return XACAIGradient(xacai(*args).value, *grads, regular=False)


def xacai_index_gradient(Bl, Bnl, lower, upper, u0) -> XACAIGradient:
    """XACAI and its gradient: analytic at a regular binding subset, else central differences.

    The analytic gradient is that of the binding facet pair
    (:func:`~ftsizing.controllability.xacai_gradient.xacai_gradient`); a degenerate
    binding subset (parallel or structurally dependent columns) falls back to
    :func:`xacai_central_differences`; a value reported as 0 keeps NaN (no derivative).
    """
    g = xacai_gradient(Bl, Bnl, lower, upper, u0)
    return g if g.regular or g.value == 0.0 else xacai_central_differences(Bl, Bnl, lower, upper, u0)


XACAI = IndexDefinition(
    name="xacai",
    label="XACAI",
    description="extended available control authority index, drag as even terms (sizing paper eq 43)",
    evaluate=xacai,
    maximum=xacai_maximum,
    gradient=xacai_index_gradient,
    continuous=False,
    result_field="xacai",
)
