"""Baseline: the sizing paper's own method for eq 52 (multi-start local optimisation).

The paper solves the penalised problem over [δ, K] with a local nonlinear
least-squares / SLSQP method from several starts (§V.B). This module keeps that
method as the reference the exact solver (:func:`ftsizing.sizing.problem.size_case`) is
compared with in the tests and benchmarks:

* variables x = [δ_live, k_resizable], bounds δ_min ≤ δ ≤ δ_max, 1 ≤ k ≤ cap;
* objective J of eq 52 with its analytic gradient (sign(δ) for |δ|);
* the authority requirement as a nonlinear constraint: every facet distance of
  the index, d_k(K) − αρ_ref ≥ 0 (⟺ ρ ≥ αρ_ref), with Danskin gradients
  (degenerate subsets at their minimising direction) — the most favourable form
  for SLSQP of "XACAI as a constraint";
* starts: the exact trim at K = I, then points drawn uniformly in the box (K up to
  min(cap, 3)) from a seeded generator, so runs are repeatable.

It is local: it can end at a worse pattern of signs, or slightly infeasible
(such starts are discarded), and it certifies nothing.
"""

from __future__ import annotations

import time

import numpy as np

from ftsizing.controllability.facet_geometry import degenerate_distances, direction_rows
from ftsizing.controllability.trim import trim
from ftsizing.io.errors import InputError
from ftsizing.sizing.problem import EPSILON, LAMBDA, bind, check_weights, finish

__all__ = ["size_case_multistart"]


def _facets(b, K):
    """All facet distances d(K) − αρ_ref and their Jacobian wrt the live K."""
    geo = b.geo
    s = np.sign(geo.F @ K - geo.xi @ b.u)
    d = geo.W @ K - np.abs(geo.F @ K - geo.xi @ b.u)
    J = geo.W - s[:, None] * geo.F
    if b.degenerate == "min" and not geo.regular.all():
        vals, Z = degenerate_distances(geo, b.Bl, b.Bnl, b.u, K)
        Wz, Fz = direction_rows(geo, b.Bl, b.Bnl, Z, geo.sub.complement[~geo.regular])
        sz = np.sign(Fz @ K - Z @ b.u)
        d = np.concatenate([d, vals])
        J = np.vstack([J, Wz - sz[:, None] * Fz])
    return d - b.required, J


def _split(b, x):
    ml = b.lower.size
    K = np.ones(ml)
    K[b.resize] = x[ml:]
    return x[:ml], K


def _objective(b, lam, eps):
    def fun(x):
        delta, K = _split(b, x)
        a = np.abs(delta)
        r = b.Bl @ (K * delta) + b.Bnl @ (K * a) - b.u
        J = r @ r + lam * (K * delta) @ (K * delta) + eps * (K - 1) @ (K - 1)
        gr = 2 * r
        g_delta = K * (b.Bl.T @ gr + np.sign(delta) * (b.Bnl.T @ gr)) + 2 * lam * K**2 * delta
        g_K = delta * (b.Bl.T @ gr) + a * (b.Bnl.T @ gr) + 2 * lam * K * delta**2 + 2 * eps * (K - 1)
        return float(J), np.concatenate([g_delta, g_K[b.resize]])

    return fun


def _starts(b, count, seed):
    ml, R = b.lower.size, np.flatnonzero(b.resize)
    first = trim(b.Bl, b.Bnl, b.lower, b.upper, b.u).delta
    yield np.concatenate([first, np.ones(R.size)])
    rng = np.random.default_rng(seed)
    top = np.minimum(b.caps[R], 3.0)
    for _ in range(count - 1):
        yield np.concatenate([rng.uniform(b.lower, b.upper, ml), rng.uniform(1.0, top)])


def size_case_multistart(
    vehicle,
    case,
    *,
    alpha,
    rho_ref,
    lam=LAMBDA,
    eps=EPSILON,
    k_caps=None,
    frozen=None,
    degenerate="min",
    index="xacai",
    starts=8,
    seed=0,
    maxiter=300,
    tol=1e-7,
):
    """The paper's method for eq 52: SLSQP over [δ, K] from ``starts`` starts.

    Parameters are those of :func:`ftsizing.sizing.problem.size_case` (weighted mode
    only), plus:

    starts : int
        Number of starts (the first is the exact trim at K = I).
    seed : int
        Seed of the start generator (results are repeatable).
    maxiter : int
        SLSQP iterations per start.
    tol : float
        A start's end point counts only if every facet distance is ≥ αρ_ref − tol.

    Returns
    -------
    SizingResult
        ``method='multistart'``; status ``'infeasible'`` when no start ended
        feasible (not a proof: the method is local).
    """
    from scipy.optimize import minimize  # here: its import costs every command's start-up

    t0 = time.perf_counter()
    lam, eps = check_weights(lam, eps, "weighted")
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
    if int(starts) < 1:
        raise InputError(f"expected at least one start, got {starts!r}", field="starts")
    ml, R = b.lower.size, np.flatnonzero(b.resize)
    fun = _objective(b, lam, eps)
    bounds = list(zip(b.lower, b.upper)) + [(1.0, c if np.isfinite(c) else None) for c in b.caps[R]]
    lo = np.concatenate([b.lower, np.ones(R.size)])
    hi = np.concatenate([b.upper, b.caps[R]])

    def cons(x):
        return _facets(b, _split(b, x)[1])[0]

    def cons_jac(x):
        J = _facets(b, _split(b, x)[1])[1]
        return np.hstack([np.zeros((J.shape[0], ml)), J[:, R]])

    best = None
    for x0 in _starts(b, int(starts), seed):
        sol = minimize(
            fun,
            np.clip(x0, lo, hi),
            jac=True,
            method="SLSQP",
            bounds=bounds,
            constraints=[{"type": "ineq", "fun": cons, "jac": cons_jac}],
            options={"maxiter": int(maxiter), "ftol": 1e-12},
        )
        x = np.clip(sol.x, lo, hi)
        if cons(x).min() < -tol * max(1.0, abs(b.required)):
            continue
        J = fun(x)[0]
        if best is None or J < best[0]:
            best = (J, x)
    meta = {"method": "multistart", "mode": "weighted", "qp_solves": int(starts)}
    if best is None:
        return finish(
            b,
            None,
            None,
            status="infeasible",
            lam=lam,
            eps=eps,
            t0=t0,
            reason=f"none of {starts} SLSQP starts ended feasible (local method)",
            **meta,
        )
    delta, K = _split(b, best[1])
    return finish(
        b,
        K,
        delta,
        status="optimal",
        reason=f"best of {starts} local solves",
        lam=lam,
        eps=eps,
        t0=t0,
        **meta,
    )
