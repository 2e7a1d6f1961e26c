r"""Analytic partials of the FAST-UAV multirotor block (``MultirotorHoverRotorLoss``).

Pure numpy (no OpenMDAO): the block hands over its hover model (Bl, upper, u0) with
their derivatives with respect to its P continuous design inputs θ, and gets the
Jacobian of every continuous output with respect to (θ, α).

Indices. The exact index's gradient with respect to (Bl, limits, u0) comes from its
active facets (:func:`ftsizing.mdao.disciplines.margins.single_loss_index_gradients`), then the chain
rule through the model,

.. math::

    \frac{d\rho}{d\theta_p} = \Big\langle \frac{\partial\rho}{\partial B_l},
        \frac{\partial B_l}{\partial\theta_p}\Big\rangle
        + \frac{\partial\rho}{\partial\upsilon}\cdot\frac{\partial\upsilon}{\partial\theta_p}
        + \frac{\partial\rho}{\partial u_0}\cdot\frac{\partial u_0}{\partial\theta_p},

gives ρ_ref, ρ_j, the margins m_j = ρ_j − α ρ_ref (sizing paper eq 51) and the
ratios m_j / ρ_ref = ρ_j / ρ_ref − α.

Required thrust scale. k* is the first root of w(k; θ, α) = min over the sizable
losses of m_j at limits k υ. At a transversal root where the driving loss j* binds,
the implicit-function theorem gives

.. math::

    \frac{dk^*}{d(\theta,\alpha)} = -\frac{\partial m_{j^*}/\partial(\theta, \alpha)}
        {\partial m_{j^*}/\partial k},\qquad
    \frac{\partial m_{j^*}}{\partial k} = \Big(\frac{\partial\rho_{j^*}}{\partial\upsilon}
        - \alpha\frac{\partial\rho_{ref}}{\partial\upsilon}\Big)\cdot\upsilon,

both evaluated on the scaled model (Bl, k* υ, u0), where ∂(k υ)/∂θ = k ∂υ/∂θ. The
search runs on XACAI, which equals the exact index where a case passes
(ρ_j* = α ρ_ref > 0 at the root), so the exact index's gradient is XACAI's there.

Where these are not differentiable (stated choices, tested in
tests/test_fastuav_partials.py):

* an index exactly 0 (PNPNPN after any loss): gradient 0, its derivative along the
  block's design inputs, which keep the index at 0 (see ``single_loss_index_gradients``);
* ties, a symmetric pair of losses (PPNNPN: rotors 2 and 3): the lowest rotor number's
  gradient at the smallest margin ratio, the driving rotor's (either, by rounding) at
  k*. The block's inputs keep the vehicle's mirror symmetry, so the tied branches have
  the same derivative;
* ``index='xacai'``: the exact index's gradient where u0 is inside (XACAI equals it
  there, also with parallel coaxial columns), XACAI's own outside;
* the ratio when ρ_ref ≤ 0 is the constant −1, the smallest ratio and k* with no
  sizable loss the constant 0: partials 0; a root where ∂m/∂k ≤ 0 (w touches 0
  without crossing): no derivative, 0 is reported.

Counts, sizable flags and the driving rotor are piecewise constant: no partials.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices import get_index
from ftsizing.mdao.disciplines.margins import single_loss_index_gradients

#: The index whose gradient the rotor-loss block uses where u0 is inside (for rotors
#: alone XACAI = ACAI equals it there: :func:`_gradients`).
INSIDE = "exact"

__all__ = ["rotor_loss_jacobian"]


def _along(g, dBl, dupper, du0, scale=1.0):
    """dρ/dθ (P,) of one index gradient ``g`` through the model's derivatives."""
    return np.einsum("rm,prm->p", g.Bl, dBl) + scale * (dupper @ g.upper) + du0 @ g.u0


def _gradients(Bl, upper, u0, index, result):
    """Index gradients of ρ_ref and every loss at the design, for the block's ``index``.

    XACAI (= ACAI for rotors alone) equals the exact index where u0 is inside (value > 0),
    so there the exact index's gradient is XACAI's; it also holds with parallel (coaxial,
    same spin) columns, where XACAI's own gradient is not defined. Outside, XACAI is Du's
    sign rule, not a distance: its own gradient
    (:func:`ftsizing.controllability.xacai_gradient.xacai_gradient`).
    """
    lower = np.zeros_like(upper)
    ref, losses = single_loss_index_gradients(Bl, lower, upper, u0, index=INSIDE)
    outside = [j for j, value in enumerate(result["index"]) if value <= 0.0]
    own = get_index(index, needs=("gradient",)).gradient is not get_index(INSIDE).gradient
    if own and (outside or result["reference"] <= 0.0):
        ref_x, losses_x = single_loss_index_gradients(Bl, lower, upper, u0, index=index, losses=outside)
        ref = ref if result["reference"] > 0.0 else ref_x
        for j, g in zip(outside, losses_x):
            losses[j] = g
    return ref, losses


def _index_rows(Bl, upper, u0, dBl, dupper, du0, gradients, scale=1.0):
    """dρ_ref (P,) and dρ_j (·, P) from index ``gradients`` (ρ_ref, losses) at limits ``scale`` × upper."""
    ref, losses = gradients
    d_ref = _along(ref, dBl, dupper, du0, scale)
    d_rho = np.array([_along(g, dBl, dupper, du0, scale) for g in losses])
    return ref, losses, d_ref, d_rho


def _thrust_scale_row(Bl, upper, u0, dBl, dupper, du0, *, alpha, k, driver):
    """dk*/d(θ, α) (P + 1,) by the implicit-function theorem at the root k*.

    The exact index's gradients, for either index option: the root is inside (ρ_ref > 0,
    ρ_j* = α ρ_ref), where XACAI equals the exact index.
    """
    gradients = single_loss_index_gradients(Bl, np.zeros_like(upper), k * upper, u0, losses=[driver])
    ref, (loss,), d_ref, (d_rho,) = _index_rows(Bl, upper, u0, dBl, dupper, du0, gradients, scale=k)
    dm_dk = (loss.upper - alpha * ref.upper) @ upper
    if not dm_dk > 0.0:  # a touch, not a crossing: k* jumps, no derivative
        return np.zeros(d_ref.size + 1)
    dm = np.append(d_rho - alpha * d_ref, -ref.value)
    return -dm / dm_dk


def rotor_loss_jacobian(Bl, upper, u0, dBl, dupper, du0, *, alpha, result, index="exact"):
    """Jacobian of the block's continuous outputs with respect to (θ, α).

    Parameters
    ----------
    Bl : ndarray (r, m)
        Hover effectiveness.
    upper : ndarray (m,)
        Max thrust per rotor, N (lower limits 0); ``upper[0]`` is the reported thrust.
    u0 : ndarray (r,)
        The effort to hold; ``-u0[0]`` is the weight.
    dBl, dupper, du0 : ndarray (P, r, m), (P, m), (P, r)
        Their derivatives with respect to the P design inputs θ.
    alpha : float
        Required fraction of ρ_ref.
    result : dict
        :func:`~ftsizing.plugin.fastuav.multirotor.rotor_loss_margins`'s result at this design.
    index : {'exact', 'xacai'}

    Returns
    -------
    dict of ndarray
        Rows d/d(θ, α), shape (size, P + 1), for ``reference_index``, ``required_index``,
        ``rotor_loss:index``, ``rotor_loss:margin``, ``rotor_loss:margin_ratio``,
        ``margin_ratio:sizable_min``, ``thrust_weight_ratio``, ``thrust_scale:required``,
        ``propeller:thrust:required``, ``thrust_weight_ratio:required``.
    """
    ref, _, d_ref, d_rho = _index_rows(
        Bl, upper, u0, dBl, dupper, du0, _gradients(Bl, upper, u0, index, result)
    )
    m, p = upper.size, d_ref.size
    rho, d_ref1 = result["index"], np.append(d_ref, 0.0)
    d_index = np.column_stack([d_rho, np.zeros(m)])
    d_margin = d_index - alpha * d_ref1
    d_margin[:, -1] = -ref.value
    out = {
        "reference_index": d_ref1[None],
        "required_index": np.append(alpha * d_ref, ref.value)[None],
        "rotor_loss:index": d_index,
        "rotor_loss:margin": d_margin,
    }
    ratio = np.zeros((m, p + 1))
    if ref.value > 0.0:  # ρ_j / ρ_ref − α
        ratio = (d_index - np.outer(rho, d_ref1) / ref.value) / ref.value
        ratio[:, -1] = -1.0
    out["rotor_loss:margin_ratio"] = ratio
    sizable = np.flatnonzero(result["sizable"])
    out["margin_ratio:sizable_min"] = np.zeros((1, p + 1))
    if sizable.size:  # ties: the first (lowest rotor number) of the smallest ratios
        first = sizable[np.argmin(result["margin"][sizable])]
        out["margin_ratio:sizable_min"] = ratio[first][None]
    weight = -u0[0]
    tw = upper.sum() / weight
    d_tw = np.append((dupper.sum(axis=1) + tw * du0[:, 0]) / weight, 0.0)
    out["thrust_weight_ratio"] = d_tw[None]
    k, d_k = 0.0, np.zeros(p + 1)
    if sizable.size:
        k = result["k_required"]
        d_k = _thrust_scale_row(Bl, upper, u0, dBl, dupper, du0, alpha=alpha, k=k, driver=result["driver"])
    out["thrust_scale:required"] = d_k[None]
    out["propeller:thrust:required"] = (d_k * upper[0] + k * np.append(dupper[:, 0], 0.0))[None]
    out["thrust_weight_ratio:required"] = (d_k * tw + k * d_tw)[None]
    return out
