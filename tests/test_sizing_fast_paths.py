"""The sizing solver's fast constructions against the previous, obvious ones.

Each fast path of ``sizing.exact`` / ``sizing.sign_bnb`` / ``sign_search`` is checked
on random problems (and on the paper's case, which has degenerate subsets) against
the construction it replaced, kept here verbatim (or, where one line changed, the
function with that line put back): the QPs must be the same arrays
bit for bit, so that the solutions are too. The working set's seed changes which
QPs are solved, not the bound: checked against the whole pool.
"""

import sys
from dataclasses import replace
from pathlib import Path
from unittest import mock

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.authority import xacai
from ftsizing.controllability.facet_geometry import direction_rows
from ftsizing.controllability.sign_search import Signs
from ftsizing.controllability.trim import sign_patterns
from ftsizing.mdao import load_setup
from ftsizing.mdao._base import for_case
from ftsizing.mdao.boxes.sizing_allocation import frozen_effectors
from ftsizing.mdao.boxes.xacai import reference_index
from ftsizing.sizing import EPSILON, LAMBDA, cut_pool, exact, sign_bnb
from ftsizing.sizing.cut_pool import (
    CutPool,
    _breakpoint_directions,
    first_unique_rows,
    initial_pool,
    system_memo,
)
from ftsizing.sizing.exact import _pattern_constraints
from ftsizing.sizing.problem import _active, bind

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import random_vehicle


# ------------------------------------------------------- previous constructions
def _old_breakpoint_directions(b):
    """``_breakpoint_directions`` with its previous dedupe, ``np.unique(axis=0)``: the one line
    that changed (the memo is not involved, so the function itself runs)."""

    def np_unique_first(keys):
        return np.unique(keys, axis=0, return_index=True)[1]

    with mock.patch.object(cut_pool, "first_unique_rows", np_unique_first):
        return _breakpoint_directions(b)


def _old_initial_pool(b):
    geo, r = b.geo, b.required
    c = geo.xi @ b.u
    pool = CutPool(np.vstack([geo.W - geo.F, geo.W + geo.F]), np.concatenate([r - c, r + c]))
    Z, deg = _old_breakpoint_directions(b)
    if len(Z):
        comp = geo.sub.complement[~geo.regular][deg]
        W, F = direction_rows(geo, b.Bl, b.Bnl, Z, comp)
        pool.add(W, F, Z @ b.u, r)
        pool.cuts = 0
    return pool


def _old_pattern_constraints(b, lo_s, hi_s, pool):
    ml = b.lower.size
    R = np.flatnonzero(b.resize)
    nx = ml + R.size
    fz = ~b.resize
    w_lo = np.where(fz, lo_s, np.where(lo_s == 0, 0.0, -np.inf))
    w_hi = np.where(fz, hi_s, np.where(hi_s == 0, 0.0, np.inf))
    blocks, r_lo, r_hi = [], [], []
    for lim, lower_side in ((hi_s, False), (lo_s, True)):
        sel = R[lim[R] != 0]
        A = np.zeros((sel.size, nx))
        A[np.arange(sel.size), sel] = 1.0
        A[np.arange(sel.size), ml + np.searchsorted(R, sel)] = -lim[sel]
        blocks.append(A)
        r_lo.append(np.zeros(sel.size) if lower_side else np.full(sel.size, -np.inf))
        r_hi.append(np.full(sel.size, np.inf) if lower_side else np.zeros(sel.size))
    keep = np.any(pool.G[:, R] != 0, axis=1)
    Ga = np.zeros((int(keep.sum()), nx))
    Ga[:, ml:] = pool.G[keep][:, R]
    blocks.append(Ga)
    r_lo.append(pool.g[keep] - pool.G[keep][:, fz].sum(axis=1))
    r_hi.append(np.full(Ga.shape[0], np.inf))
    lo = np.concatenate([w_lo, np.ones(R.size), *r_lo])
    hi = np.concatenate([w_hi, b.caps[R], *r_hi])
    return np.vstack(blocks), lo, hi


def _old_envelope_rows(sg, F, n_x, e0, x_of, k_of=None):
    f = F.size
    A = np.zeros((3 * f, n_x))
    hi3 = np.empty(f)
    for j, i in enumerate(F):
        c = sg.cols[i]
        xc, ej = x_of(c), e0 + j
        A[j, [xc, ej]] = (-1.0, 1.0)
        A[f + j, [xc, ej]] = (1.0, 1.0)
        A[2 * f + j, [xc, ej]] = (-sg.a[i], 1.0)
        kc = None if k_of is None else k_of(c)
        if kc is None:
            hi3[j] = sg.b[i]
        else:
            A[2 * f + j, kc] = -sg.b[i]
            hi3[j] = 0.0
    lo = np.concatenate([np.zeros(2 * f), np.full(f, -np.inf)])
    hi = np.concatenate([np.full(2 * f, np.inf), hi3])
    return A, lo, hi


def _old_relaxation_system(b, sg, pool, fix, rows, lam, eps):
    """relax_rows of the previous _search_pool, up to the QP (rows: mask of the pool's R rows)."""
    ml = b.lower.size
    R = np.flatnonzero(b.resize)
    nr = R.size
    kpos = {int(c): ml + j for j, c in enumerate(R)}
    keep = np.flatnonzero(np.any(pool.G[:, R] != 0, axis=1))[rows]
    sub = CutPool(pool.G[keep], pool.g[keep])
    s, lo_s, hi_s = sg.pattern(fix)
    F = np.flatnonzero(fix == 0)
    cF = sg.cols[F]
    f = F.size
    A0, lo0, hi0 = _old_pattern_constraints(b, lo_s, hi_s, sub)
    nx = ml + nr
    Ae, rlo, rhi = _old_envelope_rows(sg, F, nx + f, nx, lambda c: c, lambda c: kpos.get(int(c)))
    A = np.vstack([np.hstack([A0, np.zeros((A0.shape[0], f))]), Ae])
    lo = np.concatenate([lo0[:nx], np.zeros(f), lo0[nx:], rlo])
    hi = np.concatenate([hi0[:nx], np.full(f, np.inf), hi0[nx:], rhi])
    G = np.hstack([b.Bl + b.Bnl * s, np.zeros((b.u.size, nr)), b.Bnl[:, cF]])
    wt = np.zeros(nx + f)
    wt[:ml] = lam
    wt[cF] = wt[nx:] = lam / 2
    wt[ml:nx] = eps
    H = 2 * (G.T @ G + np.diag(wt))
    q = -2 * G.T @ b.u
    q[ml:nx] -= 2 * eps
    return H, q, A, lo, hi


def _old_active(b, delta, K, idx, tol):
    names = b.live_names
    out = []
    d = idx.distances
    for k in np.flatnonzero(np.isfinite(d) & (d <= b.required + tol)):
        out.append("authority:" + "+".join(names[j] for j in idx.subsets[k]))
    span = b.upper - b.lower
    for i, name in enumerate(names):
        if b.upper[i] > 0 and delta[i] >= b.upper[i] - 1e-9 * span[i]:
            out.append(f"delta:{name}@upper")
        elif b.lower[i] < 0 and delta[i] <= b.lower[i] + 1e-9 * span[i]:
            out.append(f"delta:{name}@lower")
        if b.resize[i] and np.isfinite(b.caps[i]) and K[i] >= b.caps[i] - 1e-9:
            out.append(f"K:{name}@cap")
    return tuple(dict.fromkeys(out))


# ------------------------------------------------------------------ problems
def _twin_vehicle(rng):
    """A random vehicle whose surface e1 is parallel to e0 (degenerate subsets, breakpoint rows)."""
    veh = random_vehicle(rng, 4, 3, random_limits=True)
    effs = list(veh.effectors)
    effs[1] = replace(effs[1], derivatives=effs[0].derivatives * rng.uniform(0.5, 2.0))
    return replace(veh, effectors=tuple(effs))


def _random_bounds(seed, count=6):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        veh = _twin_vehicle(rng) if len(out) % 2 else random_vehicle(rng, 5, 3, random_limits=True)
        rho = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value
        if rho < 0:
            continue
        case = f"e{veh.m - 1}:loss" if len(out) % 3 else f"e2:lock@{veh.upper[2] * 0.7:.3f}"
        cap = None if len(out) % 4 else 2.5
        out.append(bind(veh, case, alpha=rng.choice([0.5, 1.0]), rho_ref=rho, k_caps=cap))
    return out


@pytest.fixture(scope="module")
def paper_bounds():
    su = load_setup("paper_case_study")
    rho = reference_index(su, su.vehicle)
    opts = {k: v for k, v in su.sizing_options.items() if k in ("k_caps", "degenerate", "index")}
    return [
        bind(
            for_case(su.vehicle, c),
            c,
            alpha=su.alpha,
            rho_ref=rho,
            frozen=frozen_effectors(su.vehicle, c, su.sizing_options.get("extra_frozen", ())),
            **opts,
        )
        for c in su.cases
    ]


def _all_bounds(paper_bounds):
    return paper_bounds[::3] + _random_bounds(7)


def _assert_same(got, ref):
    assert len(got) == len(ref)
    for a, b in zip(got, ref):
        assert np.asarray(a).shape == np.asarray(b).shape
        np.testing.assert_array_equal(a, b)


# -------------------------------------------------------------------- tests
@pytest.mark.parametrize("seed", range(20))
def test_first_unique_rows_is_np_unique_return_index(seed):
    rng = np.random.default_rng(seed)
    n, c = rng.integers(0, 40), rng.integers(1, 5)
    keys = rng.choice([-1.0, -0.0, 0.0, 0.5, 2.0, np.pi], size=(n, c))  # many ties, signed zeros
    _assert_same([first_unique_rows(keys)], [np.unique(keys, axis=0, return_index=True)[1]])


def test_breakpoints_and_initial_pool_are_the_previous_construction(paper_bounds):
    bounds = _all_bounds(paper_bounds)
    assert sum(len(_old_breakpoint_directions(b)[0]) > 0 for b in bounds) >= 5  # degenerate ones
    for b in bounds:
        _assert_same(_breakpoint_directions(b), _old_breakpoint_directions(b))
        for _ in range(2):  # cold, then from the memo
            new, old = initial_pool(b), _old_initial_pool(b)
            _assert_same([new.G, new.g], [old.G, old.g])
            assert (new.cuts, new.version) == (old.cuts, old.version)


def test_memo_is_keyed_on_the_bytes():
    a = np.arange(6.0).reshape(2, 3)
    built = []
    first = system_memo("test", (a,), lambda: built.append(1) or object())
    assert system_memo("test", (a.copy(),), lambda: built.append(1) or object()) is first
    b = a.copy()
    b[1, 2] = np.nextafter(b[1, 2], 9.0)
    assert system_memo("test", (b,), lambda: built.append(1) or object()) is not first
    assert system_memo("test", (a.reshape(3, 2),), lambda: built.append(1) or object()) is not first
    assert system_memo("test", (a,), lambda: built.append(1) or object(), "option") is not first
    assert len(built) == 4
    for i in range(2 * cut_pool._SYSTEM_CACHE):
        system_memo("fill", (np.array([float(i)]),), object)
    assert len(cut_pool._SYSTEMS) == cut_pool._SYSTEM_CACHE


def _pools(b, rng):
    """The initial pool and one with random extra rows (as cuts add)."""
    pool = initial_pool(b)
    cut = initial_pool(b)
    m = b.lower.size
    W, F = rng.normal(size=(3, m)), rng.normal(size=(3, m))
    W[0, b.resize] = 0.0  # a row on frozen factors only
    cut.add(W, F, rng.normal(size=3), b.required)
    return pool, cut


def test_pattern_constraints_are_the_previous_construction(paper_bounds):
    rng = np.random.default_rng(3)
    for b in _all_bounds(paper_bounds):
        for pool in _pools(b, rng):
            for p in sign_patterns(b.Bnl, b.lower, b.upper):
                _assert_same(
                    _pattern_constraints(b, p[1], p[2], pool), _old_pattern_constraints(b, p[1], p[2], pool)
                )


def test_envelope_rows_are_the_previous_loop():
    rng = np.random.default_rng(5)
    for _ in range(20):
        m = int(rng.integers(2, 8))
        Bnl = rng.normal(size=(4, m)) * (rng.random(m) < 0.7)
        lo, hi = -rng.uniform(0.1, 1, m), rng.uniform(0.1, 1, m)
        sg = Signs(Bnl, lo, hi)
        F = np.sort(rng.choice(sg.k, size=int(rng.integers(0, sg.k + 1)), replace=False))
        sized = rng.random(m) < 0.5
        kcol = np.where(sized, m + np.cumsum(sized) - 1, -1)
        nx = m + int(sized.sum()) + F.size
        _assert_same(
            sg.envelope_rows(F, nx, m + sized.sum(), sg.cols[F], kcol[sg.cols[F]]),
            _old_envelope_rows(
                sg, F, nx, m + sized.sum(), lambda c: c, lambda c, kc=kcol: int(kc[c]) if kc[c] >= 0 else None
            ),
        )
        _assert_same(
            sg.envelope_rows(F, m + F.size, m, sg.cols[F]),
            _old_envelope_rows(sg, F, m + F.size, m, lambda c: c),
        )


def _fixes(k, rng, count=4):
    out = [np.zeros(k, dtype=np.int8)]
    out += [rng.choice(np.array([-1, 0, 1], dtype=np.int8), size=k) for _ in range(count)]
    return out


def test_relaxation_system_is_the_previous_construction(paper_bounds):
    rng = np.random.default_rng(11)
    for b in _all_bounds(paper_bounds):
        sg = Signs(b.Bnl, b.lower, b.upper)
        for pool in _pools(b, rng):
            rel = sign_bnb._Relaxations(b, sg, pool, LAMBDA, EPSILON, {"qp_solves": 0})
            for fix in _fixes(sg.k, rng):
                rows = rng.random(rel.rhs.size) < 0.5
                _assert_same(
                    rel.system(fix, rows)[:5], _old_relaxation_system(b, sg, pool, fix, rows, LAMBDA, EPSILON)
                )


def test_seeded_working_set_gives_the_whole_pool_bound(paper_bounds):
    """Seeded, empty and whole working sets: one bound (the whole pool's), one rounding."""
    rng = np.random.default_rng(13)
    resolved = 0
    for b in _all_bounds(paper_bounds) + paper_bounds[1::3]:
        if cut_pool.authority_infeasibility(b, initial_pool(b), 1e-9):
            continue
        sg = Signs(b.Bnl, b.lower, b.upper)
        pool = initial_pool(b)
        for fix in _fixes(sg.k, rng, 2):
            stats = {"qp_solves": 0}
            seeded = sign_bnb._Relaxations(b, sg, pool, LAMBDA, EPSILON, stats)(fix)
            empty = sign_bnb._Relaxations(b, sg, pool, LAMBDA, EPSILON, stats, seed=False)
            unseeded = empty(fix)
            whole = empty.solve(fix, np.ones(empty.rhs.size, dtype=bool))[0]
            if whole is None:
                assert seeded is None and unseeded is None
                continue
            resolved += empty.work.any()
            for rel in (seeded, unseeded):
                assert rel.bound == pytest.approx(whole.bound, rel=1e-7, abs=1e-12)
                np.testing.assert_array_equal(rel.signs, whole.signs)
    assert resolved >= 5  # the empty working set did need rows: the bound is not trivial


def test_active_list_is_the_previous_loop(paper_bounds):
    rng = np.random.default_rng(17)
    for b in _all_bounds(paper_bounds):
        ml = b.lower.size
        for _ in range(4):
            delta = rng.uniform(b.lower, b.upper)
            at = rng.random(ml)
            delta = np.where(at < 0.3, b.upper, np.where(at > 0.7, b.lower, delta))
            delta = delta + rng.choice([0.0, 1e-12, -1e-12, 5e-9, -5e-9], size=ml) * (b.upper - b.lower)
            K = np.where(np.isfinite(b.caps) & (rng.random(ml) < 0.5), b.caps, 1.0 + rng.random(ml))
            K = np.where(b.resize, K, 1.0)
            idx = xacai(b.Bl * K, b.Bnl * K, b.lower, b.upper, b.u, degenerate=b.degenerate)
            tol = rng.choice([1e-6, 1.0, 1e3])
            assert _active(b, delta, K, idx, tol) == _old_active(b, delta, K, idx, tol)


def test_weighted_pattern_qp_is_the_previous_construction(paper_bounds, monkeypatch):
    """The leaf's H and f (eq 52 in x = [w, k_R]) as the previous concatenations built them."""
    seen = []
    monkeypatch.setattr(exact, "qp", lambda H, f, A, lo, hi: seen.append((H, f)) or (None, -1))
    rng = np.random.default_rng(19)
    for b in _all_bounds(paper_bounds):
        pool = initial_pool(b)
        ml, nr = b.lower.size, int(b.resize.sum())
        for p in list(sign_patterns(b.Bnl, b.lower, b.upper))[:4]:
            lam, eps = LAMBDA * rng.uniform(0.5, 2), EPSILON * rng.uniform(0.5, 2)
            M = b.Bl + b.Bnl * p[0]
            exact.solve_pattern(b, p, pool, "weighted", lam, eps)
            H = np.zeros((ml + nr, ml + nr))
            H[:ml, :ml] = 2 * (M.T @ M + lam * np.eye(ml))
            H[ml:, ml:] = 2 * eps * np.eye(nr)
            f = np.concatenate([-2 * M.T @ b.u, -2 * eps * np.ones(nr)])
            _assert_same(seen.pop(), (H, f))
