"""The exact index settles branch zonotopes by bounds and returns what the full branch search returns.

``exact_index(..., prune=False)`` gives every one of the 2^s branch zonotopes' facets to
the facet search (the reference); the default settles branches by the bounds of
src/ftsizing/controllability/branch_search.py. The two are compared field by field, bit
for bit, on seeded random vehicles with s = 0..4 V columns at n = 3 and 4, with u0
inside, outside, and on the boundary (where facets of several branches tie).
"""

from __future__ import annotations

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.branch_search import flat_burier, near_facets
from ftsizing.controllability.exact_index import exact_index, exact_index_gradient, hull_distance
from ftsizing.controllability.exact_kernel import FACET_TOL, branch_zonotopes

SIZES = {3: 6, 4: 7}  # m at each n: the reference search answers within a second or so
KINDS = ("inside", "outside", "boundary")


def vehicle(seed: int, n: int, m: int, s: int):
    """Random effectiveness whose first s columns are V columns (an even term, a range about 0)."""
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    Bnl = np.zeros((n, m))
    Bnl[:, :s] = 0.4 * rng.normal(size=(n, s))
    lower = np.where(rng.random(m) < 0.5, -rng.uniform(0.3, 1.0, m), 0.0)
    lower[:s] = -rng.uniform(0.3, 1.0, s)
    upper = rng.uniform(0.3, 1.0, m)
    u0 = Bl @ (0.5 * (lower + upper)) + 0.1 * rng.normal(size=n)
    return Bl, Bnl, lower, upper, u0


def case(seed: int, n: int, s: int, kind: str):
    Bl, Bnl, lower, upper, u0 = vehicle(seed, n, SIZES[n], s)
    if kind == "outside":
        u0 = u0 + 3.0 * np.abs(Bl).sum(axis=1).max() * np.random.default_rng(seed + 99).normal(size=n)
    elif kind == "boundary":  # the binding point of the inside index lies on the boundary of A
        u0 = exact_index(Bl, Bnl, lower, upper, u0, rtol=0.0, prune=False).point
    return Bl, Bnl, lower, upper, u0


def assert_same(a, b, label=""):
    """Every field of two ExactIndex results, bit for bit (the facets included)."""
    for name in ("value", "lower_bound", "upper_bound", "inside", "branch", "v_columns", "branch_acai"):
        assert getattr(a, name) == getattr(b, name), (label, name)
    assert a.n_branches == b.n_branches and a.exact == b.exact, label
    assert np.array_equal(a.point, b.point) and np.array_equal(a.direction, b.direction), label
    assert len(a.facets) == len(b.facets), label
    for fa, fb in zip(a.facets, b.facets):
        assert (fa.branch, fa.offset, fa.columns, fa.mu) == (fb.branch, fb.offset, fb.columns, fb.mu), label
        assert np.array_equal(fa.normal, fb.normal) and np.array_equal(fa.efforts, fb.efforts), label


CASES = [(seed, n, s, kind) for n in SIZES for s in range(5) for kind in KINDS for seed in (0, 1)]


@pytest.fixture(scope="module")
def results():
    """(case, pruned, reference) at rtol = 0 and at the default rtol."""
    out = []
    for c in CASES:
        P = case(*c)
        for rtol in (0.0, 1e-6):
            out.append((c, rtol, exact_index(*P, rtol=rtol), exact_index(*P, rtol=rtol, prune=False)))
    return out


def test_pruned_equals_the_full_branch_search(results):
    kinds = set()
    for c, rtol, pruned, reference in results:
        assert_same(pruned, reference, (c, rtol))
        kinds.add((c[3], pruned.inside, pruned.value == 0.0))
    # the cases cover u0 inside, outside and exactly on the boundary
    assert ("inside", True, False) in kinds and ("outside", False, False) in kinds
    assert any(k == "boundary" and zero for k, _, zero in kinds)


def test_pruned_gradient_equals_the_full_branch_search(results):
    for c, rtol, pruned, reference in results:
        if rtol or pruned.value == 0.0:
            continue
        P = case(*c)
        ga, gb = exact_index_gradient(*P, index=pruned), exact_index_gradient(*P, index=reference)
        for name in ("Bl", "Bnl", "lower", "upper", "u0"):
            assert np.array_equal(getattr(ga, name), getattr(gb, name), equal_nan=True), (c, name)


def test_the_bounds_settle_branches(results):
    """Most searches with V columns evaluate fewer than 2^s branches; inside, far fewer hyperplane sets."""
    with_v = [(c, p, r) for c, rtol, p, r in results if c[2] >= 2 and rtol == 0.0 and c[3] != "boundary"]
    settled = [p.searched < p.n_branches for _, p, _ in with_v]
    assert sum(settled) > 0.6 * len(settled), f"{sum(settled)} of {len(settled)}"
    assert all(p.searched <= p.n_branches for _, p, _ in with_v)
    inside = [(p, r) for c, p, r in with_v if c[3] == "inside"]
    assert sum(p.nodes for p, _ in inside) < 0.05 * sum(r.nodes for _, r in inside)
    outside = [(p, r) for c, p, r in with_v if c[3] == "outside"]
    assert sum(p.nodes for p, _ in outside) < sum(r.nodes for _, r in outside)


def test_reference_counts_every_branch(results):
    for c, _, _, reference in results:
        if reference.value != 0.0 or reference.inside:
            assert reference.searched == reference.n_branches, c


def test_max_exact_index_uses_the_pruned_search():
    Bl, Bnl, lower, upper, u0 = vehicle(3, 4, 7, 3)
    best = fts.max_exact_index(Bl, Bnl, lower, upper, u0, k_cap=2.0)
    reference = exact_index(Bl * 2.0, Bnl * 2.0, lower, upper, u0, prune=False)
    assert_same(best.index, reference)
    assert best.index.nodes < reference.nodes


def test_six_v_columns_finish_within_their_bounds():
    """s = 6 at n = 4, m = 10: 64 branch zonotopes; the value lies between max ACAI and conv A's radius."""
    rng = np.random.default_rng(6)
    n, m, s = 4, 10, 6
    Bl = rng.normal(size=(n, m))
    Bnl = np.zeros((n, m))
    Bnl[:, :s] = 0.3 * rng.normal(size=(n, s))
    lower, upper = np.zeros(m), np.ones(m)
    lower[:s] = -1.0
    u0 = Bl @ (0.5 * upper)
    r = exact_index(Bl, Bnl, lower, upper, u0, rtol=0.0)
    assert r.inside and r.n_branches == 64 and r.facets
    assert r.branch_acai * (1 - 1e-12) <= r.value <= hull_distance(Bl, Bnl, lower, upper, u0) * (1 + 1e-12)
    # the binding point is at the distance found
    assert np.isclose(np.linalg.norm(r.point - u0), r.value, rtol=1e-12)


# ------------------------------------------------------------ the bound itself
def _box(half):
    """The zonotope [-half, half]^3 as one branch: its H-representation."""
    n = 3
    built = branch_zonotopes(np.diag(half), np.zeros((n, n)), -np.ones(n), np.ones(n))
    return built[6], built[7], built[9], built[10]


def test_a_disc_inside_a_branch_is_held_and_one_that_pokes_out_is_not():
    XI, H, NF, full = _box(np.array([1.0, 1.0, 1.0]))
    u0 = np.zeros(3)
    start, idx = near_facets(XI, H, NF, full, u0, 3, 10.0)
    order = np.array([0])
    Q = np.array([[0.0, 0.0, 1.0]])  # the plane z = 0.5 through the box
    c = np.array([0.0, 0.0, 0.5])

    def held(r, eps=0.0):
        return flat_burier(XI, H, start, idx, order, -1, -1, Q, 1, c, r, eps, 3, 2 * FACET_TOL) >= 0

    assert held(0.9)
    assert not held(1.0 + 1e-3)  # the disc reaches past x = 1
    assert not held(0.9, eps=0.5 + 1e-3)  # thick enough to cross z = 1
    # a line (two planes) along x through the box: held while it stays inside in y and z
    Q2 = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    assert flat_burier(XI, H, start, idx, order, -1, -1, Q2, 2, c, 0.9, 0.0, 3, 0.0) == 0
    assert flat_burier(XI, H, start, idx, order, -1, -1, Q2, 2, c, 1.1, 0.0, 3, 0.0) == -1
    # the branch being buried is never its own burier
    assert flat_burier(XI, H, start, idx, order, -1, 0, Q, 1, c, 0.5, 0.0, 3, 0.0) == -1


def test_near_facets_keeps_only_facets_within_reach():
    XI, H, NF, full = _box(np.array([1.0, 2.0, 3.0]))
    start, idx = near_facets(XI, H, NF, full, np.zeros(3), 3, 1.5)
    e = H[0, idx[start[0] : start[1]]]
    assert sorted(e.tolist()) == [1.0, 1.0]  # the two x faces; y (2) and z (3) are out of reach
    start, idx = near_facets(XI, H, NF, full, np.zeros(3), 3, 2.5)
    assert np.all(np.diff(H[0, idx[start[0] : start[1]]]) >= 0) and start[1] == 4
