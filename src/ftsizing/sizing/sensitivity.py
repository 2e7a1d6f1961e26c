r"""Analytic sensitivity of the sizing allocation (eq 52) on its active set.

At the optimum of one sign pattern (module :mod:`ftsizing.sizing.problem`), with
x = [w, k_R] (w = K δ over the live effectors, k_R the resizable factors) and
M = B_l + B_nl S (S = diag sign w), eq 52 in weighted mode is the smooth problem

.. math::

    \min_x J = \|M w - u_0'\|^2 + \lambda\|w\|^2 + \varepsilon\|k_R - 1\|^2
    \quad\text{s.t.}\quad c_a(x, p) \ge 0,

the constraints being the δ bounds k_i δ_max,i − w_i ≥ 0 and w_i − k_i δ_min,i ≥ 0,
1 ≤ k_i ≤ cap_i and, per regular facet pair of eq 43 with the sign σ of its
binding side, d(K) − α ρ_ref ≥ 0, d(K) = Σ_{i∉S} K_i(½Δ_i|ξᵀb_l,i| + ½Δ^nl_i|ξᵀb_nl,i|)
− σ ξᵀ(Σ_i K_i(b_l,i c_i + b_nl,i c^nl_i) − u_0') (affine in K; ξ ⊥ the subset's
columns of B_l + B_nl, independent of K). Every constraint is affine in x, so the
Hessian of the Lagrangian L = J − μᵀc_A is that of J,
H = blockdiag(2(MᵀM + λI), 2εI). On the active set A the optimum solves
∇J − A_xᵀμ = 0, c_A = 0, and the implicit function theorem gives

.. math::

    \begin{bmatrix} H & -A_x^\top \\ A_x & 0 \end{bmatrix}
    \begin{bmatrix} dx/dp \\ d\mu/dp \end{bmatrix}
    = -\begin{bmatrix} \partial_p\nabla J - \sum_a \mu_a \partial_p\nabla c_a \\
                       \partial_p c_A \end{bmatrix}.

The facet distance's partials follow :mod:`ftsizing.controllability.xacai_gradient`
(the normal moves with its own columns only: dξ = −A(AᵀA)⁻¹dAᵀξ), here with the
sizing factors kept: ∂d/∂K_i = W_i − σF_i and the mixed ∂²d/∂K∂p in closed form.

**Regular point** (else :func:`sizing_sensitivity` returns ``regular=False`` and
a reason, and the caller falls back to finite differences): weighted mode, index
``'xacai'``, requirement met; no live surface with even terms at w_i = 0 (the |δ|
kink); no degenerate facet subset at the requirement; no facet pair with both
sides binding; the active constraints' gradients independent (LICQ), the
stationarity residual small, and every active multiplier strictly positive
(strict complementarity, so the active set does not change within a small step).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.controllability.facet_geometry import abs_range, degenerate_distances
from ftsizing.controllability.indices import DEFAULT_INDEX, get_index
from ftsizing.controllability.xacai_gradient import abs_range_partials
from ftsizing.model.sections import EPSILON, LAMBDA
from ftsizing.sizing.problem import bind

__all__ = ["SizingSensitivity", "polished", "sizing_sensitivity"]

#: Relative tolerance of the active-set identification (δ bounds, caps, the requirement).
ACTIVE_TOL = 1e-7
#: Largest stationarity residual ‖∇J − Aᵀμ‖∞, relative to the size of the terms
#: of ∇J = Hx + f, T = ‖H‖∞ max(‖x‖∞, 1) + ‖f‖∞ (on the paper's cases the
#: solver's residual is ~1e-17 T).
KKT_TOL = 1e-9
#: An active multiplier (or a kink's subgradient margin) is strictly positive when
#: it exceeds MULTIPLIER_TOL times the stationarity residual (the accuracy of the
#: multipliers), and at least 1e-15 T.
MULTIPLIER_TOL = 1e3


@dataclass(frozen=True)
class SizingSensitivity:
    """Partials of :func:`~ftsizing.sizing.problem.size_case`'s K, δ0' and residual.

    Each of ``K``, ``delta0`` (shape (m, ...)) and ``residual`` (shape (...)) is a
    dict over the vehicle's data ``'Bl'`` (n, m), ``'Bnl'`` (n, m), ``'lower'``
    (m,), ``'upper'`` (m,), ``'u0'`` (n,) and ``'rho_ref'`` (), on the authority
    axes; e.g. ``K['Bl'][i, a, j]`` = ∂K_i/∂Bl[a, j]. Empty when not ``regular``;
    NaN for a parameter at which the solution has a kink (only one-sided
    derivatives, see ``_solve_kkt``): the caller differences those.
    """

    regular: bool
    reason: str
    K: dict
    delta0: dict
    residual: dict
    active: tuple = ()


def _irregular(reason):
    return SizingSensitivity(False, reason, {}, {}, {})


# ------------------------------------------------------------- facet partials
def _facet_partials(b, S, sigma, K, xi_ref):
    """d, ∂d/∂K (ml,), ∂d/∂p (P,) and ∂²d/∂K∂p (ml, P) of one facet side, p = [Bl, Bnl, lo, up, u].

    ``sigma`` is the sign of ξᵀ(F_c(K) − u0') for the normal oriented as ``xi_ref``.
    """
    Bl, Bnl, lo, up, u = b.Bl, b.Bnl, b.lower, b.upper, b.u
    n, ml = Bl.shape
    A = (Bl + Bnl)[:, S]
    U, _sv, _ = np.linalg.svd(A, full_matrices=True)
    xi = U[:, -1] if U[:, -1] @ xi_ref >= 0 else -U[:, -1]  # σ refers to xi_ref's side
    out = np.ones(ml, bool)
    out[S] = False
    alo, ahi, dalo, dahi = abs_range_partials(lo, up)
    hl, cl = 0.5 * (up - lo), 0.5 * (up + lo)
    hn, cn = 0.5 * (ahi - alo), 0.5 * (ahi + alo)
    pl, pn = xi @ Bl, xi @ Bnl
    sl, sn = np.sign(pl) * out, np.sign(pn) * out
    dK = out * (hl * np.abs(pl) + hn * np.abs(pn)) - sigma * (pl * cl + pn * cn)
    d = float(dK @ K + sigma * (xi @ u))
    Gam = Bl * (hl * sl - sigma * cl) + Bnl * (hn * sn - sigma * cn)  # ∂g/∂K_i, columns
    g = Gam @ K + sigma * u
    AtA = A.T @ A
    y = np.linalg.solve(AtA, A.T @ g)  # (|S|,)
    Y = np.linalg.solve(AtA, A.T @ Gam)  # (|S|, ml): ∂y/∂K
    al, an = K * (hl * sl - sigma * cl), K * (hn * sn - sigma * cn)
    yS = np.zeros(ml)
    yS[S] = y
    gBl, gBnl = np.outer(xi, al - yS), np.outer(xi, an - yS)
    # mixed ∂²d/∂K_i∂Bl[a, j] = δ_ij (hl σl − σ cl)_j ξ_a − [j∈S] Y[j, i] ξ_a
    YS = np.zeros((ml, ml))
    YS[S] = Y
    mBl = np.einsum("a,ij->iaj", xi, np.diag(hl * sl - sigma * cl) - YS.T)
    mBnl = np.einsum("a,ij->iaj", xi, np.diag(hn * sn - sigma * cn) - YS.T)
    # limits through Δ, c and the |δ| range
    w_hl, w_cl = out * np.abs(pl), -sigma * pl
    w_hn, w_cn = out * np.abs(pn), -sigma * pn
    d_ahi, d_alo = 0.5 * (w_hn + w_cn), 0.5 * (-w_hn + w_cn)
    e_up = 0.5 * (w_hl + w_cl) + d_ahi * dahi[1] + d_alo * dalo[1]
    e_lo = 0.5 * (-w_hl + w_cl) + d_ahi * dahi[0] + d_alo * dalo[0]
    grad = np.concatenate([gBl.ravel(), gBnl.ravel(), K * e_lo, K * e_up, sigma * xi])
    mixed = np.hstack(
        [mBl.reshape(ml, -1), mBnl.reshape(ml, -1), np.diag(e_lo), np.diag(e_up), np.zeros((ml, n))]
    )
    return d, dK, grad, mixed


# --------------------------------------------------------------- active set
@dataclass
class _Active:
    """Active constraints c_a ≥ 0: ∂c/∂x (na, nx), ∂c/∂p (na, P), ∂(∂c/∂x)/∂p (na, nx, P)."""

    names: list
    Ax: list
    Ap: list
    Axp: list
    free: list  # equality rows (multiplier of either sign)
    value: list  # c_a at the solution (≈ 0)

    def add(self, name, ax, ap, axp, value, free=False):
        self.names.append(name)
        self.Ax.append(ax), self.Ap.append(ap), self.Axp.append(axp), self.free.append(free)
        self.value.append(float(value))


def _bound_rows(b, w, K, delta, P, act):
    ml = w.size
    R = np.flatnonzero(b.resize)
    col = {i: ml + k for k, i in enumerate(R)}
    o_lo, o_up = 2 * b.Bl.size, 2 * b.Bl.size + ml
    span = b.upper - b.lower
    tol = ACTIVE_TOL * np.maximum(span, 1e-300)
    for i in range(ml):
        for side, lim, sgn, off in (("upper", b.upper, -1.0, o_up), ("lower", b.lower, 1.0, o_lo)):
            if abs(delta[i] - lim[i]) > tol[i]:
                continue
            ax, ap, axp = np.zeros(len(col) + ml), np.zeros(P), np.zeros((len(col) + ml, P))
            ax[i] = sgn  # c = sgn (w_i − K_i lim_i)
            ap[off + i] = -sgn * K[i]
            if i in col:
                ax[col[i]] = -sgn * lim[i]
                axp[col[i], off + i] = -sgn
            act.add(f"delta:{i}@{side}", ax, ap, axp, sgn * (w[i] - K[i] * lim[i]))
        if i in col:
            for side, ok, sgn, val in (
                ("one", K[i] <= 1 + ACTIVE_TOL, 1.0, K[i] - 1),
                ("cap", K[i] >= b.caps[i] * (1 - ACTIVE_TOL), -1.0, b.caps[i] - K[i]),
            ):
                if ok:
                    ax = np.zeros(len(col) + ml)
                    ax[col[i]] = sgn
                    act.add(f"K:{i}@{side}", ax, np.zeros(P), np.zeros((len(col) + ml, P)), val)


def _authority_rows(b, K, P, act):
    """Regular facet sides at the requirement; a reason string when the point is not regular."""
    geo = b.geo
    R = np.flatnonzero(b.resize)
    ml = K.size
    tol = ACTIVE_TOL * max(1.0, abs(b.required))
    if not geo.regular.all():
        vals, _ = degenerate_distances(geo, b.Bl, b.Bnl, b.u, K)
        if np.any(vals <= b.required + tol):
            return "a degenerate facet subset is at the requirement"
    c = geo.xi @ b.u
    lin = geo.F @ K - c
    dist = geo.W @ K - np.abs(lin)
    for k in np.flatnonzero(dist <= b.required + tol):
        if abs(lin[k]) <= tol:
            return "both sides of a facet pair are at the requirement (a tie)"
        S = list(geo.subsets[np.flatnonzero(geo.regular)[k]])
        sigma = float(np.sign(lin[k]))
        d, dK, grad, mixed = _facet_partials(b, S, sigma, K, geo.xi[k])
        ax = np.zeros(ml + R.size)
        ax[ml:] = dK[R]
        grad = np.append(grad, -1.0)  # c = d − α ρ_ref
        axp = np.zeros((ml + R.size, P))
        axp[ml:, :-1] = mixed[R]
        act.add("authority:" + "+".join(str(j) for j in S), ax, grad, axp, d - b.required)
    return None


def _kink_rows(b, r, w, idx, floor, nx, P, act):
    """Surfaces held at δ = 0 by their drag: w_i = 0 rows, regular when 0 is strictly inside
    the subdifferential [2(b_l − b_nl)ᵀr, 2(b_l + b_nl)ᵀr] of J in w_i."""
    for i in idx:
        g_minus, g_plus = 2 * (b.Bl[:, i] - b.Bnl[:, i]) @ r, 2 * (b.Bl[:, i] + b.Bnl[:, i]) @ r
        if not (g_minus < -floor and g_plus > floor):
            return "a surface with even terms is at δ = 0 on the edge of its kink"
        ax = np.zeros(nx)
        ax[i] = 1.0
        act.add(f"kink:{i}", ax, np.zeros(P), np.zeros((nx, P)), w[i], free=True)
    return None


# ------------------------------------------------------------------ the KKT
def _objective_partials(b, M, s, w, K, lam, eps):
    """∇J (nx,), H (nx, nx) and ∂∇J/∂p (nx, P) (p = [Bl, Bnl, lo, up, u, r])."""
    n, ml = b.Bl.shape
    R = np.flatnonzero(b.resize)
    nx = ml + R.size
    r = M @ w - b.u
    grad = np.concatenate([2 * M.T @ r + 2 * lam * w, 2 * eps * (K[R] - 1)])
    H = np.zeros((nx, nx))
    H[:ml, :ml] = 2 * (M.T @ M + lam * np.eye(ml))
    H[ml:, ml:] = 2 * eps * np.eye(R.size)
    D = 2 * np.einsum("ib,a->iab", np.eye(ml), r) + 2 * np.einsum("ai,b->iab", M, w)
    P = 2 * n * ml + 2 * ml + n + 1
    Jp = np.zeros((nx, P))
    Jp[:ml, : n * ml] = D.reshape(ml, -1)
    Jp[:ml, n * ml : 2 * n * ml] = (D * s).reshape(ml, -1)
    Jp[:ml, 2 * n * ml + 2 * ml : -1] = -2 * M.T
    return grad, H, Jp, r


def _ift(H, Jp, mu, Ax, Axp, Ap):
    """dx/dp on an active set with multipliers μ (the module's KKT system)."""
    nx, P = Jp.shape
    na = Ax.shape[0]
    rhs_x = Jp - np.einsum("a,axp->xp", mu, Axp.reshape(na, nx, P))
    KKT = np.block([[H, -Ax.T], [Ax, np.zeros((na, na))]])
    return np.linalg.solve(KKT, -np.vstack([rhs_x, Ap.reshape(na, P)]))[:nx]


def _solve_kkt(grad, H, Jp, act, scale):
    """dx/dp from the IFT on the active set, or a reason string.

    Equality rows (``free``: a surface held at its |δ| kink) may have either sign
    of multiplier. A weakly active inequality (zero multiplier, e.g. k_i = 1 where
    nothing asks for resizing) is harmless for a parameter when the sensitivity
    with it held and with it released agree (both one-sided derivatives are then
    the same); the parameters for which they differ get NaN columns (a kink: e.g. a
    rotor at δ = 0 = δ_min with k = 1, whose δ_min moved down would be resized).
    """
    nx, P = Jp.shape
    Ax = np.array(act.Ax).reshape(-1, nx)
    Ap, Axp = np.array(act.Ap).reshape(-1, P), np.array(act.Axp).reshape(-1, nx, P)
    free = np.array(act.free, dtype=bool)
    if Ax.shape[0] and np.linalg.matrix_rank(Ax) < Ax.shape[0]:
        return "the active constraints are dependent (LICQ fails)"
    mu = np.linalg.lstsq(Ax.T, grad, rcond=None)[0] if Ax.shape[0] else np.zeros(0)
    residual = np.abs(grad - Ax.T @ mu).max()
    if residual > KKT_TOL * scale:
        return "the optimum's stationarity does not hold on the identified active set"
    floor = max(MULTIPLIER_TOL * residual, 1e-15 * scale)
    strength = mu * np.linalg.norm(Ax, axis=1) if mu.size else mu
    if np.any(~free & (strength < -floor)):
        return "an active constraint has a negative multiplier (wrong active set)"
    weak = ~free & (strength <= floor)
    dx = _ift(H, Jp, mu, Ax, Axp, Ap)
    if weak.any():
        keep = ~weak
        dx_released = _ift(H, Jp, mu[keep], Ax[keep], Axp[keep], Ap[keep])
        tol = 1e-8 * max(np.abs(dx).max(), 1.0)
        dx[:, np.abs(dx_released - dx).max(axis=0) > tol] = np.nan  # one-sided only: a kink
    return dx, mu


@dataclass
class _Point:
    """The solution on its active set: x = [w, k_R] and the KKT ingredients."""

    K: np.ndarray
    delta: np.ndarray
    w: np.ndarray
    M: np.ndarray
    grad: np.ndarray
    H: np.ndarray
    Jp: np.ndarray
    r: np.ndarray
    act: _Active
    scale: float  # size of the terms of ∇J (the tolerances' unit)


def _active_point(b, result, lam, eps):
    """:class:`_Point` of ``result`` on the bound ``b``, or why it is not regular."""
    live = b.live
    K, delta = result.K[live], result.delta0[live]
    w = K * delta
    has_even = np.any(b.Bnl != 0, axis=0)
    _, ahi = abs_range(b.lower, b.upper)
    kink = has_even & (np.abs(w) <= ACTIVE_TOL * np.maximum(ahi, 1e-300)) & (b.lower < 0) & (b.upper > 0)
    s = np.where(w < 0, -1.0, 1.0)
    M = b.Bl + b.Bnl * s
    grad, H, Jp, r = _objective_partials(b, M, s, w, K, lam, eps)
    P = Jp.shape[1]
    x = np.concatenate([w, K[b.resize]])
    scale = np.abs(H).sum(axis=1).max() * max(np.abs(x).max(), 1.0) + np.abs(grad - H @ x).max()
    act = _Active([], [], [], [], [], [])
    why = _kink_rows(b, r, w, np.flatnonzero(kink), 1e-15 * scale, H.shape[0], P, act)
    if why:
        return why
    _bound_rows(b, w, K, delta, P, act)
    why = _authority_rows(b, K, P, act)
    if why:
        return why
    return _Point(K, delta, w, M, grad, H, Jp, r, act, scale)


def _bound_sensitivity(b, result, lam, eps):
    """Partials of (K_live, δ_live, residual) w.r.t. p = [Bl, Bnl, lo, up, u', r] of the bound."""
    pt = _active_point(b, result, lam, eps)
    if isinstance(pt, str):
        return pt
    K, delta, w, M, grad, H, Jp, r, act = (pt.K, pt.delta, pt.w, pt.M, pt.grad, pt.H, pt.Jp, pt.r, pt.act)
    P = Jp.shape[1]
    out = _solve_kkt(grad, H, Jp, act, pt.scale)
    if isinstance(out, str):
        return out
    dx, _ = out
    ml = w.size
    o = 2 * b.Bl.size  # a limit at 0 is the kink of the |δ| range (and of the sign): one-sided
    dx[:, o : o + ml][:, b.lower == 0] = np.nan
    dx[:, o + ml : o + 2 * ml][:, b.upper == 0] = np.nan
    R = np.flatnonzero(b.resize)
    dK = np.zeros((ml, P))
    dK[R] = dx[ml:]
    dw = dx[:ml]
    ddelta = (dw - delta[:, None] * dK) / K[:, None]
    n = b.u.size
    dr = M @ dw  # (n, P)
    dr[:, : n * ml] += np.einsum("ac,b->acb", np.eye(n), w).reshape(n, -1)
    dr[:, n * ml : 2 * n * ml] += np.einsum("ac,b->acb", np.eye(n), np.abs(w)).reshape(n, -1)
    dr[:, 2 * n * ml + 2 * ml : -1] -= np.eye(n)
    nr = np.linalg.norm(r)
    dres = r @ dr / nr if nr > 0 else np.zeros(P)
    return dK, ddelta, dres, tuple(act.names)


# ------------------------------------------------------------------ public
def _lift(b, vehicle, case, G, lead, alpha):
    """Chain ∂/∂[Bl_live, Bnl_live, lo_live, up_live, u', r] to the vehicle's data (see module doc)."""
    n, ml = b.Bl.shape
    m = vehicle.m
    live = np.flatnonzero(b.live)
    h = case.H(vehicle)[b.live]
    gBl = G[..., : n * ml].reshape(*lead, n, ml)
    gBnl = G[..., n * ml : 2 * n * ml].reshape(*lead, n, ml)
    o = 2 * n * ml
    glo, gup, gu = G[..., o : o + ml], G[..., o + ml : o + 2 * ml], G[..., o + 2 * ml : o + 2 * ml + n]
    dL = case.locked_inputs(vehicle) + case.lost_increments(vehicle)  # u' = u0 − Bl dL − Bnl |dL|
    out = {
        "Bl": np.zeros((*lead, n, m)),
        "Bnl": np.zeros((*lead, n, m)),
        "lower": np.zeros((*lead, m)),
        "upper": np.zeros((*lead, m)),
    }
    out["Bl"][..., live] = gBl * h
    out["Bnl"][..., live] = gBnl * h
    out["Bl"] -= gu[..., :, None] * dL
    out["Bnl"] -= gu[..., :, None] * np.abs(dL)
    out["lower"][..., live] = glo
    out["upper"][..., live] = gup
    out["u0"] = gu.copy()
    out["rho_ref"] = alpha * G[..., -1]  # α ρ_ref is the requirement r
    return out


def polished(
    vehicle,
    case,
    result,
    *,
    alpha,
    rho_ref,
    lam=LAMBDA,
    eps=EPSILON,
    k_caps=None,
    frozen=None,
    degenerate="min",
):
    """``result``'s (K, δ0', residual) refined by one exact KKT solve on its active set, or None.

    J is quadratic and every active constraint affine in x = [w, k_R] (module
    docstring), so one Newton step [H, −Aᵀ; A, 0][Δx; μ] = [−∇J; −c_A] lands on
    the exact optimum of that active set; the solver's own trims are accurate to
    about 1e-10 on these ill-conditioned QPs (λ = 1e-6). A reference for finite
    differences (the active set is still the solver's own at each point); None
    where the active set is not identified (an edge of the |δ| kink, a degenerate
    facet or a tie at the requirement) or the case was not sized.
    """
    if not result.ok:
        return None
    b = bind(vehicle, case, alpha=alpha, rho_ref=rho_ref, k_caps=k_caps, frozen=frozen, degenerate=degenerate)
    pt = _active_point(b, result, lam, eps)
    if isinstance(pt, str):
        return None
    ml = pt.w.size
    Ax = np.array(pt.act.Ax).reshape(-1, pt.H.shape[0])
    na = Ax.shape[0]
    KKT = np.block([[pt.H, -Ax.T], [Ax, np.zeros((na, na))]])
    step = np.linalg.solve(KKT, -np.concatenate([pt.grad, pt.act.value]))[: pt.H.shape[0]]
    R = np.flatnonzero(b.resize)
    w = pt.w + step[:ml]
    K_live = pt.K.copy()
    K_live[R] += step[ml:]
    K, delta = result.K.copy(), result.delta0.copy()
    K[b.live], delta[b.live] = K_live, w / K_live
    return K, delta, float(np.linalg.norm(pt.M @ w - b.u))


def _full(vehicle, b, G):
    F = np.zeros((vehicle.m, G.shape[1]))
    F[b.live] = G
    return F


def sizing_sensitivity(
    vehicle,
    case,
    result,
    *,
    alpha,
    rho_ref,
    lam=LAMBDA,
    eps=EPSILON,
    mode="weighted",
    k_caps=None,
    frozen=None,
    degenerate="min",
    index=DEFAULT_INDEX,
) -> SizingSensitivity:
    """∂(K, δ0', residual)/∂(Bl, Bnl, limits, u0, ρ_ref) of :func:`size_case` at ``result``.

    The arguments are those ``result`` was computed with (``vehicle`` already
    carrying the case's lock limits, as :func:`size_case` was called). Analytic by
    the implicit function theorem on the active set (module docstring); at a point
    that is not regular the result has ``regular=False`` and says why.
    """
    if mode != "weighted" or get_index(index) is not get_index(DEFAULT_INDEX):  # eq 43's facet rows
        return _irregular(
            f"analytic only in weighted mode with index '{DEFAULT_INDEX}' (got {mode}, {index})"
        )
    if not result.ok:
        return _irregular(f"no sizing to differentiate (status {result.status})")
    b = bind(
        vehicle,
        case,
        alpha=alpha,
        rho_ref=rho_ref,
        k_caps=k_caps,
        frozen=frozen,
        degenerate=degenerate,
        index=index,
    )
    out = _bound_sensitivity(b, result, lam, eps)
    if isinstance(out, str):
        return _irregular(out)
    dK, ddelta, dres, names = out
    m, a = vehicle.m, float(alpha)
    K = _lift(b, vehicle, b.case, _full(vehicle, b, dK), (m,), a)
    D = _lift(b, vehicle, b.case, _full(vehicle, b, ddelta), (m,), a)
    r = _lift(b, vehicle, b.case, dres, (), a)
    return SizingSensitivity(True, "", K, D, r, names)
