"""Sizing control allocation (sizing paper §V.B, eq 49-53), solved exactly.

For one concrete failure case (failure matrix H, revised nominal effort u0',
eq 16) the sizing allocation of eq 52 finds trimmed inputs δ and sizing factors
K = diag(k) (eq 49-50, B̃f = Bf H K):

    min_{δ,K}  ‖Bl H K δ + Bnl H K |δ| − u0'‖² + λ ‖K δ‖² + ε ‖K − I‖²       (52)
    s.t.       δ_min ≤ δ ≤ δ_max,   1 ≤ k_i (≤ cap_i),
               ρ(u0', ∂Ω̃') ≥ α ρ_ref                                      (51)

where ρ is the XACAI (eq 43) of the failed, resized effectors (or another
registered index, ``index=``: :data:`ftsizing.controllability.indices.INDICES`) and the failed
effectors and the symmetric partner of a failed surface keep k_i = 1.

Exact solution:

1. Substitute w = K δ. As k_i > 0, k_i |δ_i| = |w_i|; the bounds become
   k_i δ_min,i ≤ w_i ≤ k_i δ_max,i, linear in (w, k), and the energy is ‖w‖².
2. For a fixed sign pattern s of the live surfaces that have even terms,
   |w_i| = s_i w_i and the allocation term is the convex quadratic
   ‖(Bl + Bnl S) w − u0'‖².
3. Scaling a column does not change its span, so the facet normals ξ_k do not
   depend on K and every facet distance is d_k(K) = W_k·K − |F_k·K − ξ_kᵀu0'|:
   d_k ≥ αρ_ref is two linear inequalities in K. A degenerate subset (parallel
   ailerons, twin elevators) has d = min over a null-space circle of
   h(ξ) = Σ_j w_j |t_jᵀξ| − |cᵀξ| (w_j ≥ 0). For a positive requirement r,
   h ≥ r on the whole circle iff h ≥ r at the directions where some t_jᵀξ = 0:
   between two of them h is the minimum of two sinusoids, each ≥ r > 0 at the
   ends of an arc at most π long and so on all of it (the |cᵀξ| kink is
   concave). Those directions do not depend on K: they give exact cuts up
   front. Anything they miss (null spaces of dimension ≥ 3, a requirement ≤ 0,
   a subset without live terms) is caught by the exact check of ``facet_geometry.degenerate_distances``:
   the worst direction is added as a cut and the QP solved again.
4. Each sign pattern is then one convex QP (DAQP, a dual active-set solver);
   patterns are solved against the current cut pool (relaxations, i.e. lower
   bounds), the best one is checked exactly and the loop stops when the best
   pattern passes: the result is the certified global optimum.

:func:`size_case_multistart` (module ``sizing_baseline``) keeps the paper's own
method — SLSQP over [δ, K] from several starts — as the baseline; study level:
:func:`size` (module ``sizing_study``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.controllability.authority import xacai
from ftsizing.controllability.facet_geometry import facet_geometry
from ftsizing.controllability.indices import DEFAULT_INDEX, INDICES, IndexDefinition, get_index
from ftsizing.io.checks import as_float
from ftsizing.io.errors import InputError
from ftsizing.model.failures import FailureCase
from ftsizing.model.load import as_vehicle
from ftsizing.model.sections import EPSILON, LAMBDA
from ftsizing.model.vehicle import Vehicle
from ftsizing.sizing.cut_pool import solve_streamed, streams_facets
from ftsizing.sizing.exact import best_pattern, solve_exact
from ftsizing.sizing.sign_bnb import solve_exact_bnb

__all__ = ["EPSILON", "INDICES", "LAMBDA", "SizingResult", "size_case"]

#: Relative feasibility tolerance of the authority requirement.
TOL = 1e-9
#: Equilibrium residual ‖u(δ0') − u0'‖ (N, N·m) above which a result is "unbalanced".
#: In weighted mode the energy term alone leaves a residual of order λ‖w‖/σ², about
#: 1e-6 with the default λ; 1e-4 is 5e-5 of the cruise drag u0.
EQ_TOL = 1e-4


# --------------------------------------------------------------------- result
@dataclass(frozen=True)
class SizingResult:
    """Result of :func:`size_case` (and of the baseline ``size_case_multistart``).

    Attributes
    ----------
    failure : FailureCase
        The concrete failure case.
    status : {'optimal', 'unbalanced', 'infeasible', 'failed'}
        ``'optimal'``: eq 52 solved, requirement met, equilibrium held within
        ``EQ_TOL``. ``'unbalanced'``: solved, but the optimum leaves an
        equilibrium residual (the penalty weights trade it for sizing; raise the
        caps or use ``mode='lexicographic'``). ``'infeasible'``: no K within the
        caps meets the requirement (``reason`` says why). ``'failed'``: the
        solver did not finish.
    reason : str
        Why, in one sentence.
    names : tuple of str
        Effector names, the order of ``K`` and ``delta0``.
    K : ndarray, shape (m,)
        Sizing factors (1 for failed and frozen effectors); NaN when infeasible.
    delta0 : ndarray, shape (m,)
        Trimmed inputs δ0' in SI (locked effectors at their lock, lost ones at 0).
    residual : float
        ‖Bl H K δ0' + Bnl H K |δ0'| − u0'‖, the equilibrium error.
    xacai : float
        XACAI of the failed, resized effectors at u0', recomputed with :func:`xacai`.
    authority : float
        The index the requirement is on (``index``), recomputed at the solution.
    required : float
        α·ρ_ref.
    objective : float
        Eq 52 at the solution with the given λ, ε (energy over live effectors).
    terms : dict
        ``allocation`` ‖r‖², ``energy`` ‖Kδ‖², ``sizing`` ‖K − I‖².
    active : tuple of str
        Binding constraints: ``authority:a+b+c`` (facet of subset {a, b, c} at the
        requirement), ``delta:a@upper|lower``, ``K:a@cap``.
    solve_time : float
        Wall time in s.
    method, mode, index : str
        ``'exact'`` or ``'multistart'``; ``'weighted'`` or ``'lexicographic'``;
        the registered index of eq 51 (``'xacai'``, ``'acai'``, ``'exact'``...).
    patterns, qp_solves, cuts : int
        Sign patterns, QPs (or local solves) and degenerate-subset cuts used.
    branch : tuple of int
        An index sized on several models (``index='exact'``: the branch zonotope,
        +1/-1 per V column) : the model that holds the required ball at the
        solution (see :func:`size_case`); () otherwise.
    authority_bracket : tuple of float
        An index with certified bounds (``index='exact'``): the bracket of
        ``authority``; () otherwise.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 52 (K, delta_0 and the objective's three terms).

    Examples
    --------
    >>> import ftsizing as fts
    >>> res = fts.size_case("hybrid_fw_vtol", "tau2:loss", alpha=0.25, rho_ref=1.765)
    >>> isinstance(res, fts.SizingResult), sorted(res.terms)
    (True, ['allocation', 'energy', 'sizing'])
    """

    failure: FailureCase
    status: str
    reason: str
    names: tuple[str, ...]
    K: np.ndarray
    delta0: np.ndarray
    residual: float
    xacai: float
    authority: float
    required: float
    objective: float
    terms: dict = field(default_factory=dict)
    active: tuple[str, ...] = ()
    solve_time: float = 0.0
    method: str = "exact"
    mode: str = "weighted"
    index: str = DEFAULT_INDEX
    patterns: int = 0
    qp_solves: int = 0
    cuts: int = 0
    branch: tuple = ()
    authority_bracket: tuple = ()

    @property
    def ok(self) -> bool:
        """True when the requirement is met (status 'optimal' or 'unbalanced')."""
        return self.status in ("optimal", "unbalanced")

    @property
    def K_dict(self) -> dict:
        return dict(zip(self.names, self.K.tolist()))

    @property
    def delta0_dict(self) -> dict:
        return dict(zip(self.names, self.delta0.tolist()))

    def row(self) -> dict:
        """JSON-ready dictionary (the ``scenarios`` entries of ``ftsizing size --json``).

        Returns
        -------
        dict
        """
        return {
            "failure": str(self.failure),
            "status": self.status,
            "reason": self.reason,
            "K": self.K_dict,
            "delta0": self.delta0_dict,
            "xacai": self.xacai,
            "authority": self.authority,
            "required": self.required,
            "objective": self.objective,
            "residual": self.residual,
            **{t: self.terms.get(t) for t in ("allocation", "energy", "sizing")},
            "active": list(self.active),
            "method": self.method,
            "mode": self.mode,
            "index": self.index,
            "solve_time_s": self.solve_time,
        }


# ------------------------------------------------------------- problem binding
@dataclass(frozen=True)
class _Bound:
    """A failure case bound to a vehicle: the model sized, requirement, index geometry.

    ``Bl``, ``Bnl``, ``u`` are the live columns (H applied) and the revised effort
    u0' of the model being sized — without the even terms for an index that drops
    them (``index='acai'``) — and ``true_*`` the same with drag, on which the
    reported XACAI is computed.
    """

    case: FailureCase
    names: tuple[str, ...]
    live: np.ndarray  # (m,) bool
    Bl: np.ndarray  # (n, ml)
    Bnl: np.ndarray
    lower: np.ndarray  # (ml,)
    upper: np.ndarray
    u: np.ndarray  # u0'
    true_Bl: np.ndarray
    true_Bnl: np.ndarray
    true_u: np.ndarray
    delta_fixed: np.ndarray  # (m,) locked positions, zeros elsewhere
    resize: np.ndarray  # (ml,) bool
    caps: np.ndarray  # (ml,)
    required: float
    index: str
    degenerate: str
    geo: object
    auth: object = None  # the bound whose model the authority rows use (sizing.cut_pool)

    @property
    def live_names(self) -> list[str]:
        return [n for n, keep in zip(self.names, self.live) if keep]

    @property
    def record(self) -> IndexDefinition:
        """The registry's record of the index of eq 51."""
        return get_index(self.index)


# An index that drops the even terms ('acai', the "exclusion of control-surface drag" of
# the sizing paper's Fig. 5: a designer who uses Du's linear ACAI neglects drag
# throughout) has them dropped from the index, from the trim and from the locked
# surfaces' effort: u = Bl δ, u0' = u0 − Bl δ_L (the airframe's cruise drag in u0 is
# kept). Any other ('xacai', 'exact') sizes the model with drag, eq 40 and eq 16.


def _mask(vehicle, value, field_name: str) -> np.ndarray:
    if isinstance(value, str):
        value = [value]
    arr = np.asarray(value)
    if arr.dtype == bool:
        if arr.shape != (vehicle.m,):
            raise InputError(f"expected {vehicle.m} booleans, got shape {arr.shape}", field=field_name)
        return arr
    mask = np.zeros(vehicle.m, dtype=bool)
    for name in value:
        try:
            mask[vehicle.index(str(name))] = True
        except InputError as exc:
            raise InputError(exc.reason, field=field_name) from None
    return mask


def _caps(vehicle, k_caps) -> np.ndarray:
    if k_caps is None:
        return np.full(vehicle.m, np.inf)
    if isinstance(k_caps, dict):
        caps = np.full(vehicle.m, np.inf)
        for name, cap in k_caps.items():
            try:
                caps[vehicle.index(str(name))] = float(cap)
            except (InputError, TypeError, ValueError):
                raise InputError(f"expected effector: cap, got {name!r}: {cap!r}", field="k_caps") from None
    else:
        try:
            caps = np.broadcast_to(np.asarray(k_caps, dtype=float), (vehicle.m,)).copy()
        except (TypeError, ValueError):
            raise InputError(
                f"expected a number, {vehicle.m} numbers or a mapping, got {k_caps!r}", field="k_caps"
            ) from None
    if np.any(np.isnan(caps)) or np.any(caps < 1):
        raise InputError(
            f"sizing-factor caps must be >= 1 (inf: no cap), got {caps.tolist()}", field="k_caps"
        )
    return caps


def bind(
    vehicle,
    case,
    *,
    alpha,
    rho_ref,
    k_caps=None,
    frozen=None,
    degenerate="min",
    index=DEFAULT_INDEX,
    geometry=True,
) -> _Bound:
    """Validate the inputs of :func:`size_case` and bind the case to the vehicle.

    ``geometry=False`` leaves ``geo`` None (a streamed sizing sets its own,
    :func:`~ftsizing.sizing.cut_pool.streams_facets`).
    """
    vehicle = as_vehicle(vehicle)
    case = FailureCase.parse(case).check(vehicle)
    if case.is_symbolic:
        raise InputError(
            f"failure {str(case)!r} has a symbolic lock bound; size each of case.variants(vehicle)",
            field="failure",
        )
    alpha = as_float(alpha, "alpha", low=0.0)
    rho_ref = as_float(rho_ref, "rho_ref", low=0.0)  # as assess: a nominal index, >= 0
    if degenerate not in ("min", "skip"):
        raise InputError(f"expected 'min' or 'skip', got {degenerate!r}", field="degenerate")
    fs = case.failed_system(vehicle)
    live, Bl, Bnl, lo, hi, u_true = fs.live, fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0
    locked = case.locked_inputs(vehicle)
    rec = get_index(index)
    if not rec.drops_even_terms:
        sBl, sBnl, u = Bl, Bnl, u_true
    else:  # drag neglected throughout (the comment above)
        sBl, sBnl, u = Bl, np.zeros_like(Bnl), vehicle.u0 - vehicle.Bl @ locked
    held = case.frozen(vehicle) if frozen is None else _mask(vehicle, frozen, "frozen")
    return _Bound(
        case,
        vehicle.names,
        live,
        sBl,
        sBnl,
        lo,
        hi,
        u,
        Bl,
        Bnl,
        u_true,
        locked,
        ~held[live],
        _caps(vehicle, k_caps)[live],
        alpha * rho_ref,
        rec.name,
        degenerate,
        facet_geometry(sBl, sBnl, lo, hi) if geometry else None,
    )


# --------------------------------------------------------------------- public
def _active(b: _Bound, delta, K, idx, tol) -> tuple[str, ...]:
    names = b.live_names
    out = []
    d = idx.distances
    for k in (np.isfinite(d) & (d <= b.required + tol)).nonzero()[0]:
        out.append("authority:" + "+".join(names[j] for j in idx.subsets[k]))
    span = b.upper - b.lower
    upper = (b.upper > 0) & (delta >= b.upper - 1e-9 * span)
    lower = ~upper & (b.lower < 0) & (delta <= b.lower + 1e-9 * span)
    capped = b.resize & np.isfinite(b.caps) & (K >= b.caps - 1e-9)
    for i in (upper | lower | capped).nonzero()[0]:
        if upper[i]:
            out.append(f"delta:{names[i]}@upper")
        elif lower[i]:
            out.append(f"delta:{names[i]}@lower")
        if capped[i]:
            out.append(f"K:{names[i]}@cap")
    return tuple(dict.fromkeys(out))


def finish(
    b: _Bound, K_live, delta_live, *, status, reason, lam, eps, t0, shared=None, **meta
) -> SizingResult:
    """Assemble a :class:`SizingResult`, recomputing residual and indices from (δ, K).

    ``shared``: a dict kept with a shared solution (``size_case(solved=...)``); the
    XACAI of the sized model at the solution, a function of what the sharing key
    holds (live Bl, Bnl, limits, u0', K, the degenerate option), is computed once per
    dict. Everything about the case (names, locks, the true model of an index that
    drops the even terms) is recomputed.

    The requirement is verified on the index recomputed at (δ, K): for an index
    sized on the facet rows of the sized model (``sizing_models`` None) that is its
    XACAI; for any other, its own value (its certified lower bound when it
    ``verifies_lower_bound``), whose active facets replace the XACAI's.
    """
    m = len(b.names)
    if K_live is None:
        nan = np.full(m, np.nan)
        return SizingResult(
            b.case,
            status,
            reason,
            b.names,
            nan,
            nan,
            np.nan,
            np.nan,
            np.nan,
            b.required,
            np.nan,
            solve_time=time.perf_counter() - t0,
            index=b.index,
            **meta,
        )
    K = np.ones(m)
    K[b.live] = K_live
    delta = b.delta_fixed.copy()
    delta[b.live] = delta_live
    w = K_live * delta_live
    r = b.Bl @ w + b.Bnl @ np.abs(w) - b.u
    terms = {"allocation": float(r @ r), "energy": float(w @ w), "sizing": float((K - 1) @ (K - 1))}
    idx = None if shared is None else shared.get("xacai")
    if idx is None:
        idx = xacai(b.Bl * K_live, b.Bnl * K_live, b.lower, b.upper, b.u, degenerate=b.degenerate)
        if shared is not None:
            shared["xacai"] = idx
    rec = b.record
    x = (
        idx
        if not rec.drops_even_terms
        else xacai(
            b.true_Bl * K_live, b.true_Bnl * K_live, b.lower, b.upper, b.true_u, degenerate=b.degenerate
        )
    )
    tol = 1e-6 * max(1.0, abs(b.required))
    residual = float(np.linalg.norm(r))
    active, lin = None, idx
    if rec.sizing_models is not None:  # verified on the index itself of the resized model
        idx = rec.evaluate(b.Bl * K_live, b.Bnl * K_live, b.lower, b.upper, b.u, degenerate=b.degenerate)
        active = _own_active(b, idx, tol)
        if rec.has("bounds"):
            meta["authority_bracket"] = (idx.lower_bound, idx.upper_bound)
    if status == "optimal" and rec.certified(idx) < b.required - tol:
        status, reason = (
            "failed",
            (f"{b.index.upper()} recomputed at the solution is {idx.value:.6g} < required {b.required:.6g}"),
        )
    elif status == "optimal" and residual > EQ_TOL:
        status, reason = (
            "unbalanced",
            (
                f"equilibrium residual {residual:.3g} > {EQ_TOL:g}: "
                "eq 52 trades it for sizing (raise caps or use lexicographic)"
            ),
        )
    act = _active(b, delta_live, K_live, lin, tol)
    if active is not None:  # the exact index's active facets in place of the XACAI's
        act = tuple(dict.fromkeys(active + [a for a in act if not a.startswith("authority:")]))
    return SizingResult(
        b.case,
        status,
        reason,
        b.names,
        K,
        delta,
        residual,
        x.value,
        idx.value,
        b.required,
        terms["allocation"] + lam * terms["energy"] + eps * terms["sizing"],
        terms,
        act,
        time.perf_counter() - t0,
        index=b.index,
        **meta,
    )


def _own_active(b: _Bound, result, tol) -> list[str]:
    """The binding authority constraints of an index verified on its own value (:func:`finish`).

    Its active facets (``result.facets``, each with its ``columns``) when the index
    is at the requirement, or ``authority:<index>`` when it names none.
    """
    if result.value > b.required + tol:
        return []
    names = b.live_names
    active = ["authority:" + "+".join(names[j] for j in f.columns) for f in getattr(result, "facets", ())]
    return active or [f"authority:{b.index}"]


def check_weights(lam, eps, mode):
    """Validate λ, ε and the mode (shared with the baseline)."""
    if mode not in ("weighted", "lexicographic"):
        raise InputError(f"expected 'weighted' or 'lexicographic', got {mode!r}", field="mode")
    lam = as_float(lam, "lam", low=0.0, strict=mode == "weighted")
    eps = as_float(eps, "eps", low=0.0, strict=mode == "weighted")
    return lam, eps


def size_case(
    vehicle: Vehicle | str,
    case: FailureCase | str,
    *,
    alpha: float,
    rho_ref: float,
    lam: float = LAMBDA,
    eps: float = EPSILON,
    mode: str = "weighted",
    k_caps: float | ArrayLike | None = None,
    frozen: ArrayLike | None = None,
    degenerate: str = "min",
    index: str = DEFAULT_INDEX,
    tol: float = TOL,
    sign_search: str = "auto",
    solved: dict | None = None,
) -> SizingResult:
    """Sizing control allocation of one concrete failure case, solved exactly (eq 52).

    Minimises, over trimmed inputs δ and sizing factors K = diag(k),

        J = ‖Bl H K δ + Bnl H K |δ| − u0'‖² + λ ‖K δ‖² + ε ‖K − I‖²

    subject to δ_min ≤ δ ≤ δ_max, 1 ≤ k_i ≤ cap_i (eq 50) and the authority
    requirement ρ(u0', ∂Ω̃') ≥ α ρ_ref (eq 51), by one convex QP per sign pattern
    of the live surfaces in w = Kδ (see the module docstring for why this is exact).

    Parameters
    ----------
    vehicle : Vehicle
    case : FailureCase or str
        A concrete case (no ``lock@limits``; expand with ``case.variants(vehicle)``).
    alpha : float
        Fraction of the reference authority to keep, α ≥ 0 (Table 5: 1, 0.75, 0.5, 0.25).
    rho_ref : float
        Reference index ρ(u0, ∂Ω) of the initial sizing in normal operation.
    lam, eps : float
        Energy and sizing weights of eq 52, λ ≪ ε ≪ 1 as in the paper (defaults
        ``LAMBDA`` = 1e-6, ``EPSILON`` = 1e-3): allocation first, then sizing,
        energy last. Used for the objective only in lexicographic mode.
    mode : {'weighted', 'lexicographic'}
        ``'weighted'``: eq 52 as written. ``'lexicographic'``: minimise the
        allocation residual, then ‖K − I‖² among its minimisers, then ‖Kδ‖² —
        no weights to choose (each stage keeps the previous stage's optimal effort
        M w = v*, which is unique, and the sizing stage's K, which is unique).
    k_caps : None, float, array_like (m,) or dict name -> cap
        Upper bounds on k (None: none, eq 50's [1, +∞)).
    frozen : None, array_like of bool (m,) or sequence of names
        Effectors held at k = 1. None: the failed effectors and the symmetric
        partner of a failed surface (``case.frozen(vehicle)``), as in the paper.
    degenerate : {'min', 'skip'}
        Degenerate subsets of the index (see :func:`ftsizing.xacai`).
    index : str
        The authority index of eq 51, a registered name (:data:`ftsizing.INDICES`):
        ``'xacai'``, or ``'acai'`` with the surfaces' drag (even) terms dropped
        from the index (Fig. 5's comparison), or ``'exact'``, the exact index of
        the nonlinear set (see Notes), or any index registered with
        :func:`ftsizing.register_index`. ρ_ref must be the same index of the
        reference.
    tol : float
        Feasibility tolerance of the requirement, relative to max(1, α ρ_ref).
    sign_search : {'auto', 'bnb', 'enumerate'}
        How the sign patterns are searched: branch and bound (module
        ``sign_search``; same optimum to its tolerance) or enumeration of all 2^k
        (the reference). ``'auto'``: branch and bound in weighted mode, enumeration
        in lexicographic mode (which ``'bnb'`` does not cover).
    solved : dict, optional
        Solutions shared across calls (pass the same dict): a case whose bound
        problem, in live-effector coordinates, is identical bit for bit to one
        already solved (twin surfaces failing alike) reuses that solution; the
        result is assembled for this case as usual (the XACAI at the shared
        solution, a function of the key, computed once). Keyed on every array and
        option the solvers read (:func:`_bound_key`).

    Returns
    -------
    SizingResult
        ``status`` is never a silent failure: ``'infeasible'`` carries its reason.

    Raises
    ------
    InputError
        Unknown effectors, symbolic lock bounds, α < 0, caps < 1, non-positive
        weights in weighted mode, an unknown index.

    Notes
    -----
    **index='exact': method and guarantee.** The exact index is the radius of
    the largest ball about u0' inside A(K), the union of the 2^s branch
    zonotopes Z_β(K) of eq 33 (one arm of each V column; module
    :mod:`ftsizing.controllability.exact_index`). "B(u0', r) ⊂ A(K)" is not a
    set of linear facet cuts, but "B(u0', r) ⊂ Z_β(K)" is: Z_β(K) is a zonotope
    whose generators K_j a_j^β have K-independent directions, so, exactly as
    for the XACAI, it is d_k^β(K) ≥ r for every facet normal of Z_β (two linear
    rows in K each; degenerate subsets by the same exact breakpoint cuts).
    The problem is solved once per branch β with those rows (the allocation
    term stays the true nonlinear model, every sign pattern, as above) and the
    best branch is kept: a **disjunctive inner approximation** of eq 51.

    Guarantees: (i) *feasible*: the returned K satisfies the exact requirement
    exact_index(K) ≥ α ρ_ref, because the ball lies in one branch and so in the
    union; it is then verified by :func:`exact_index` (its certified lower
    bound; ``status='failed'`` if not) and reported in ``authority`` with its
    bracket. (ii) *conservative*: the objective is an upper bound on eq 52 with
    the exact constraint, and it is the optimum whenever an optimal design holds
    the required ball inside a single branch zonotope; a design that needs the
    union of two branches to hold the ball is missed, so K may be larger than
    necessary (never smaller), and ``'infeasible'`` means "no single branch can
    hold the ball within the caps", not a proof that none exists.
    For r ≤ 0 (α = 0) the per-branch rows are not an inclusion argument; the
    exact verification still decides the status. Cost: 2^s solves of eq 52.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 49-52 (the sizing control allocation), solved exactly: one
    convex QP per sign pattern of delta instead of the paper's multi-start trust-region solve.

    Examples
    --------
    >>> import ftsizing as fts
    >>> res = fts.size_case("hybrid_fw_vtol", "rho1:lock@+25deg", alpha=0.25, rho_ref=1.765)
    >>> res.status, res.xacai >= res.required
    ('optimal', True)
    """
    t0 = time.perf_counter()
    lam, eps = check_weights(lam, eps, mode)
    b = bind(
        vehicle,
        case,
        alpha=alpha,
        rho_ref=rho_ref,
        k_caps=k_caps,
        frozen=frozen,
        degenerate=degenerate,
        index=index,
        geometry=False,
    )
    streamed = streams_facets(b)
    if not streamed:
        b = replace(b, geo=facet_geometry(b.Bl, b.Bnl, b.lower, b.upper))
    tol_abs = as_float(tol, "tol", low=0.0) * max(1.0, abs(b.required))
    solve = solve_exact_bnb if _sign_search(sign_search, mode) == "bnb" else solve_exact
    key = None if solved is None else _bound_key(b, solve, mode, lam, eps, tol_abs)
    if key is not None and key in solved:
        sol, status, reason, stats, shared = solved[key]
    else:
        if b.record.sizing_models is not None:
            sol, status, reason, stats = _solve_branches(b, solve, mode, lam, eps, tol_abs)
        elif streamed:
            sol, status, reason, stats = solve_streamed(b, solve, mode, lam, eps, tol_abs)
        else:
            sol, status, reason, stats = solve(b, mode, lam, eps, tol_abs)
        shared = None if key is None else {}
        if key is not None:
            solved[key] = (sol, status, reason, stats, shared)
    meta = {"method": "exact", "mode": mode, **stats}
    if sol is None:
        return finish(b, None, None, status=status, reason=reason, lam=lam, eps=eps, t0=t0, **meta)
    delta = sol.w / sol.K
    return finish(
        b,
        sol.K,
        np.clip(delta, b.lower, b.upper),
        status=status,
        reason=reason,
        lam=lam,
        eps=eps,
        t0=t0,
        shared=shared,
        **meta,
    )


def _bound_key(b: _Bound, solve, mode, lam, eps, tol) -> tuple:
    """What the solvers read of a bound problem, as bytes: equal keys, equal solutions.

    The solvers see the live columns only (``Bl``, ``Bnl``, limits, u0', the resized
    mask, caps, the requirement, index and options; ``geo`` and the branch models are
    functions of these), never the case, the names or the locked positions.
    """
    arrays = (b.Bl, b.Bnl, b.lower, b.upper, b.u, b.resize, b.caps)
    return (
        b.Bl.shape,
        solve.__name__,
        mode,
        lam,
        eps,
        tol,
        b.required,
        b.index,
        b.degenerate,
        *(np.ascontiguousarray(a).tobytes() for a in arrays),
    )


def branch_bounds(b: _Bound):
    """``(pattern, bound)`` per sizing model of the index (the exact index's branch zonotopes):
    ``b`` with that model as its authority model."""
    for pattern, arms, lo, hi in b.record.sizing_models(b.Bl, b.Bnl, b.lower, b.upper):
        Z = np.zeros_like(arms)
        auth = replace(b, Bl=arms, Bnl=Z, lower=lo, upper=hi, geo=facet_geometry(arms, Z, lo, hi))
        yield pattern, replace(b, auth=auth)


def _solve_branches(b, solve, mode, lam, eps, tol):
    """Eq 52 with the ball in one branch zonotope, best over the branches (size_case, Notes)."""
    total = {"patterns": 0, "qp_solves": 0, "cuts": 0}
    sols, pats, reasons, failed = [], [], [], []
    for pattern, bb in branch_bounds(b):
        sol, status, reason, stats = solve(bb, mode, lam, eps, tol)
        for k in total:
            total[k] += stats.get(k, 0)
        if sol is not None:
            sols.append(sol)
            pats.append(pattern)
        elif status == "failed":
            failed.append(reason)
        else:
            reasons.append(reason)
    i = best_pattern(sols, mode, lam, eps)
    if i is None:
        if failed:
            return None, "failed", failed[0], total
        return (
            None,
            "infeasible",
            (
                "no single branch zonotope of the nonlinear set holds the "
                f"required ball within the caps (first branch: {reasons[0]})"
            ),
            total,
        )
    return sols[i], "optimal", "", {**total, "branch": pats[i]}


def _sign_search(sign_search, mode) -> str:
    """'bnb' or 'enumerate' for ``size_case(sign_search=...)``."""
    if sign_search not in ("auto", "bnb", "enumerate"):
        raise InputError(f"expected 'auto', 'bnb' or 'enumerate', got {sign_search!r}", field="sign_search")
    if sign_search == "bnb" and mode != "weighted":
        raise InputError("sign_search='bnb' covers the weighted mode only", field="sign_search")
    if sign_search == "auto":
        return "bnb" if mode == "weighted" else "enumerate"
    return sign_search
