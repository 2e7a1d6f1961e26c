r"""Fault-tolerance margins of a design and their gradients on the full six-axis model.

For a concrete failure case j of a vehicle (failure matrix H, eq 13; revised
nominal effort u0' = u0 − Σ_locked (B_l,i δ_i + B_nl,i |δ_i|), eq 16) the index
is the exact authority index of the failed system on the vehicle's authority
axes (:func:`ftsizing.controllability.exact_index.exact_index`, the radius of the
largest ball about u0' in eq 33's true attainable set), and its gradient comes
from the active facets (:func:`~ftsizing.controllability.exact_index.exact_index_gradient`).
This module carries that gradient back, by the chain rule, to the arrays the
effectiveness box produces (B_l, B_nl on X Y Z L M N, limits, u0 on six axes):

.. math::

    \frac{\partial\rho_j}{\partial B_{l}[a, i]} = h_i\,g_{B_l}[a, i]
        - g_{u_0}[a]\,\delta_{i}\,[i\ \text{locked}],\qquad
    \frac{\partial\rho_j}{\partial u_0[a]} = g_{u_0}[a],

(the same with |δ_i| for B_nl), on the authority rows a and only on the entries of
the vehicle's linear/even pattern (:func:`~ftsizing.mdao._base.vehicle_from_arrays`
reads nothing else), and ∂ρ_j/∂(lower, upper) on the live columns.

Why the exact index and not XACAI (eq 43): XACAI is discontinuous where two
columns become parallel; at the symmetric design (two identical ailerons) a
1e-8 asymmetry moves ρ_ref from 1.7653 to 2.2078 (docs/exact_index_audit.md),
so its derivative at a symmetric design means nothing and a finite-difference
step lands on the other branch. The exact index is 1-Lipschitz in u0 and
continuous in the model; where several binding points tie by symmetry it has a
kink, but for design variables that keep the symmetry (rotor arms, T/W, tail
areas) the tied branches move together and the derivative along the design is
the same on each.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.exact_index import ExactIndexGradient
from ftsizing.controllability.indices import get_index
from ftsizing.mdao._base import for_case

__all__ = [
    "IndexGradient",
    "case_index_gradient",
    "reference_index_gradient",
    "screened_cases",
    "single_loss_index_gradients",
]


#: An exact index and its gradient on the full model (6, m): the numeric layer's container
#: (zeros where not differentiable).
IndexGradient = ExactIndexGradient


def _even(vehicle) -> np.ndarray:
    return np.column_stack([e.even_mask for e in vehicle.effectors])


def _finite(a):
    return np.where(np.isfinite(a), a, 0.0)


def _lift(vehicle, columns, h, g, locked=None) -> IndexGradient:
    """Gradient ``g`` of the index of columns ``columns`` (scaled by ``h``) on the full model."""
    m = vehicle.m
    rows = vehicle.axis_rows
    Bl = np.zeros((6, m))
    Bnl = np.zeros((6, m))
    Bl[np.ix_(rows, columns)] = _finite(g.Bl) * h
    Bnl[np.ix_(rows, columns)] = _finite(g.Bnl) * h
    gu0 = _finite(g.u0)
    if locked is not None:  # u0' = u0 − Bl δ_lock − Bnl |δ_lock| (eq 16)
        Bl[rows] -= np.outer(gu0, locked)
        Bnl[rows] -= np.outer(gu0, np.abs(locked))
    even = _even(vehicle)
    lower = np.zeros(m)
    upper = np.zeros(m)
    lower[columns] = _finite(g.lower)
    upper[columns] = _finite(g.upper)
    u0 = np.zeros(6)
    u0[rows] = gu0
    return IndexGradient(float(g.value), np.where(even, 0.0, Bl), np.where(even, Bnl, 0.0), lower, upper, u0)


def _index_gradient(Bl, Bnl, lower, upper, u0, index):
    """The registered index's value and gradient on its own arrays (its record's ``gradient``)."""
    return get_index(index, needs=("gradient",), purpose="a gradient").gradient(Bl, Bnl, lower, upper, u0)


def case_index_gradient(vehicle, case, *, K=None, index="exact") -> IndexGradient:
    """Index (a registered one with a gradient: ``'exact'``, ``'xacai'``) of ``case`` on
    ``vehicle`` (sized by ``K``) and its gradient."""
    vehicle = for_case(vehicle, case)
    fs = case.failed_system(vehicle, K)
    g = _index_gradient(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, index)
    h = case.H(vehicle) * (1.0 if K is None else np.asarray(K, dtype=float))
    cols = np.flatnonzero(fs.live)
    return _lift(vehicle, cols, h[cols], g, locked=case.locked_inputs(vehicle))


def reference_index_gradient(vehicle, columns, *, index="exact") -> IndexGradient:
    """Nominal index of the effectors ``columns`` (bool mask): ρ_ref and its gradient."""
    cols = np.flatnonzero(columns)
    v = vehicle.subset([vehicle.names[i] for i in cols])
    g = _index_gradient(v.Bl, v.Bnl, v.lower, v.upper, v.u0, index)
    return _lift(vehicle, cols, np.ones(cols.size), g)


def single_loss_index_gradients(Bl, lower, upper, u0, *, Bnl=None, index="exact", losses=None):
    r"""Index of the healthy set and of every single-effector loss, with their gradients.

    For the effort model of eq 33 on the rows of ``Bl`` (for instance a rotor vehicle's
    hover model on Z L M N), loss j removes column j (H of eq 13 with h_j = 0, no lock).
    Each gradient is on the full arrays: column j of loss j's ∂/∂(Bl, Bnl, lower, upper) is
    0, since its effector is gone. The margin of loss j against a required fraction α of
    the reference (sizing paper eq 51) then has

    .. math::

        \frac{\partial(\rho_j - \alpha\rho_{ref})}{\partial\theta}
            = \frac{\partial\rho_j}{\partial\theta} - \alpha\frac{\partial\rho_{ref}}{\partial\theta},
        \qquad \frac{\partial(\rho_j - \alpha\rho_{ref})}{\partial\alpha} = -\rho_{ref}.

    Where an index is not differentiable the convention of :func:`case_index_gradient`
    holds: an index exactly 0 (u0 on the boundary, or a set with empty interior, as for
    the PNPNPN hexacopter after any rotor loss) has gradient 0, the subgradient that is
    the derivative along designs keeping the structure that makes it 0; tied active
    sets give the derivative along the binding set found
    (:func:`~ftsizing.controllability.exact_index.exact_index_gradient`).

    Parameters
    ----------
    Bl : ndarray (n, m)
    lower, upper : ndarray (m,)
    u0 : ndarray (n,)
    Bnl : ndarray (n, m), optional
        Even part (zeros when omitted).
    index : str
        A registered index with a gradient (``'exact'``, ``'xacai'``).
    losses : sequence of int, optional
        The lost columns to assess (default: every column, in order).

    Returns
    -------
    reference : IndexGradient
    losses : list of IndexGradient
        One per lost column.
    """
    Bl = np.asarray(Bl, dtype=float)
    Bnl = np.zeros_like(Bl) if Bnl is None else np.asarray(Bnl, dtype=float)
    lower, upper, u0 = (np.asarray(a, dtype=float) for a in (lower, upper, u0))
    n, m = Bl.shape

    def lifted(cols):
        g = _index_gradient(Bl[:, cols], Bnl[:, cols], lower[cols], upper[cols], u0, index)
        full = [np.zeros((n, m)), np.zeros((n, m)), np.zeros(m), np.zeros(m)]
        for out, part in zip(full, (g.Bl, g.Bnl, g.lower, g.upper)):
            out[..., cols] = _finite(part)
        return IndexGradient(float(g.value), *full, _finite(g.u0))

    every = np.arange(m)
    return lifted(every), [lifted(every[every != j]) for j in (range(m) if losses is None else losses)]


def screened_cases(su, vehicle, rho_ref: float, *, index: str = "exact") -> np.ndarray:
    """Cases the requirement covers: max index (1 ≤ K ≤ k_cap) ≥ alpha_min ρ_ref (bool, p).

    The screening of the sizing paper (§VI, "non-restrictive effectiveness
    values"), by default with the exact index (:func:`ftsizing.max_exact_index`),
    on the certified value of the index's maximum: a case no resizing within the
    caps can make controllable is not a constraint on the design.
    """
    rec = get_index(index, needs=("maximum",), purpose="the screening")
    screen = su.alpha_min * rho_ref
    tol = 1e-9 * max(1.0, abs(screen))
    out = np.zeros(su.p, dtype=bool)
    for j, case in enumerate(su.cases):
        fs = case.failed_system(vehicle)
        best = rec.maximum(
            fs.Bl,
            fs.Bnl,
            fs.lower,
            fs.upper,
            fs.u0,
            k_cap=su.k_cap,
            frozen=case.frozen(vehicle)[fs.live],
            degenerate=su.degenerate,
        )
        value = best.certified
        out[j] = value > 0 and value >= screen - tol
    return out
