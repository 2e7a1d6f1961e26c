"""The exact index of eq 33's attainable set (src/ftsizing/controllability/exact_index.py).

Published numbers (the sizing paper's, and the bracket of the reference set) appear
only as expected values with a stated tolerance; everything is computed here, and checked against
independent slow implementations: ray casting with fine steps against the
branch zonotopes' own H-representations (ftsizing.allocation.attainable.Zonotope), and
bounded least squares for distances from outside.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import lsq_linear

import ftsizing as fts
from ftsizing.controllability.exact_index import (
    exact_index,
    exact_index_gradient,
    hull_distance,
    lipschitz_bound,
)
from ftsizing.io.errors import InputError

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import branches, ray_exits

EPS_TABLE = (0.0, 1e-9, 1e-8, 1e-5, 1e-3, 1e-1)


# ------------------------------------------------------------ independent oracles
def union_distance(Bl, Bnl, lower, upper, u0):
    """dist(u0, A) = min over branches of a bounded least-squares distance."""
    best = np.inf
    for arms, lo, hi in branches(Bl, Bnl, lower, upper):
        res = lsq_linear(arms, u0, bounds=(lo, hi + 1e-300), method="bvls", tol=1e-14)
        best = min(best, float(np.linalg.norm(arms @ res.x - u0)))
    return best


def perturbed(veh, eps):
    """The reference set with rho2's even N derivative multiplied by (1 + eps)."""
    Bnl = veh.Bnl.copy()
    Bnl[veh.authority_axes.index("N"), [e.name for e in veh.effectors].index("rho2")] *= 1 + eps
    return veh.Bl, Bnl, veh.lower, veh.upper, veh.u0


@pytest.fixture(scope="module")
def reference(hybrid):
    return hybrid.without(["tau1", "tau2", "tau3", "tau4"])


def _problem(draw_data, n, m, v_frac=0.5):
    rng = np.random.default_rng(draw_data)
    Bl = rng.normal(size=(n, m))
    Bnl = rng.normal(size=(n, m)) * 0.4 * (rng.random(m) < v_frac)
    lower = np.where(rng.random(m) < 0.7, -rng.uniform(0.1, 1.0, m), rng.uniform(0.0, 0.3, m))
    upper = np.maximum(lower + 0.1, rng.uniform(0.2, 1.0, m))
    return rng, Bl, Bnl, lower, upper


# ------------------------------------------------------------------ 1. ACAI case
@settings(max_examples=40)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(2, 4),
    extra=st.integers(0, 3),
    scale=st.sampled_from([0.0, 0.3, 1.0, 3.0]),
)
def test_equals_acai_without_even_terms(seed, n, extra, scale):
    rng = np.random.default_rng(seed)
    m = n + extra
    B = rng.normal(size=(n, m))
    lower, upper = -rng.uniform(0, 1, m), rng.uniform(0.1, 1, m)
    u0 = B @ ((lower + upper) / 2) + scale * rng.normal(size=n)
    r = exact_index(B, None, lower, upper, u0, rtol=0)
    a = fts.acai(B, lower, upper, u0).value
    if a >= 0:  # inside: both are the distance to the boundary
        assert r.value == pytest.approx(a, abs=1e-9)
        assert r.lower_bound == pytest.approx(r.upper_bound, abs=1e-12)
    else:  # outside: Du's rule gives a facet distance; the exact index is the Euclidean one
        assert r.value < 0 and r.value <= a + 1e-9
        assert -r.value == pytest.approx(union_distance(B, np.zeros_like(B), lower, upper, u0), abs=1e-8)


@pytest.mark.parametrize("model", ["hexacopter_pnpnpn", "hexacopter_ppnnpn"])
def test_equals_acai_on_hexacopters(model):
    veh = fts.load_vehicle(model)
    assert not np.any(veh.Bnl)
    ref = fts.acai(veh.Bl, veh.lower, veh.upper, veh.u0).value
    for fail in [None, *[[e.name] for e in veh.effectors[:2]]]:
        v = veh if fail is None else veh.without(fail)
        r = exact_index(v.Bl, v.Bnl, v.lower, v.upper, v.u0, rtol=0)
        assert r.value == pytest.approx(fts.acai(v.Bl, v.lower, v.upper, v.u0).value, abs=1e-9)
    assert exact_index(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value == pytest.approx(ref, abs=1e-9)


# ------------------------------------------------- 2. full hybrid: bracket closes
def test_full_hybrid_equals_xacai_and_hull(hybrid):
    h = hybrid
    r = exact_index(h.Bl, h.Bnl, h.lower, h.upper, h.u0, rtol=0)
    x = fts.xacai(h.Bl, h.Bnl, h.lower, h.upper, h.u0).value
    hull = hull_distance(h.Bl, h.Bnl, h.lower, h.upper, h.u0)
    assert r.n_branches == 16 and r.inside and r.exact
    assert r.value == pytest.approx(x, rel=1e-9)
    assert r.value == pytest.approx(hull, rel=1e-9)
    assert r.branch_acai == pytest.approx(r.value, rel=1e-9)  # the bounds close
    assert r.value == pytest.approx(2.3618, abs=1e-4)  # the linearised hull's radius
    assert r.direction[0] == pytest.approx(-1.0, abs=1e-9)  # binds on -X


# --------------------------------------------- reference set: bracket and oracle
def test_reference_set_bracket(reference):
    v = reference
    r = exact_index(v.Bl, v.Bnl, v.lower, v.upper, v.u0, rtol=0)
    hull = hull_distance(v.Bl, v.Bnl, v.lower, v.upper, v.u0)
    assert r.lower_bound == r.upper_bound == r.value
    assert r.branch_acai <= r.value <= hull
    assert r.branch_acai == pytest.approx(1.8762, abs=1e-4)  # the best branch's ACAI: a lower bound
    assert r.value == pytest.approx(1.8838, abs=1e-4)  # found by sampling: an upper bound
    assert hull == pytest.approx(2.3618, abs=1e-4)
    # the binding point: mostly +N, some -L; it lies on facets of two branches
    assert r.direction[3] > 0.9 and r.direction[1] < 0
    assert len(r.facets) >= 1 and all(f.mu >= 0 for f in r.facets)
    p = np.array(r.point)
    assert np.allclose(p - v.u0, sum(f.mu * f.normal for f in r.facets), atol=1e-12)
    for f in r.facets:  # the facet's preimage δ* maps to the binding point on its branch
        d = f.efforts
        assert np.all(d >= v.lower - 1e-12) and np.all(d <= v.upper + 1e-12)
        assert np.allclose(v.Bl @ d + v.Bnl @ np.abs(d), p, atol=1e-9)
    # rtol certifies a bracket around the exact value
    c = exact_index(v.Bl, v.Bnl, v.lower, v.upper, v.u0, rtol=1e-6)
    assert c.lower_bound <= r.value <= c.upper_bound
    assert c.upper_bound - c.lower_bound <= 1e-6 * c.value + 1e-15


def test_sampled_rays_never_exit_before_the_radius(reference):
    v = reference
    r = exact_index(v.Bl, v.Bnl, v.lower, v.upper, v.u0, rtol=0)
    rng = np.random.default_rng(0)
    D = rng.normal(size=(150, 4))
    # and rays near the binding direction, where the nearest exits are
    near = r.direction + 0.02 * rng.normal(size=(60, 4))
    D = np.vstack([D, near, r.direction])
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    step = 2e-3
    t = ray_exits(v.Bl, v.Bnl, v.lower, v.upper, v.u0, D, step, 2.5)
    assert np.all(t >= r.value - 1e-9)  # no sampled boundary point is closer
    assert t.min() <= r.value + 0.02  # and the nearest approach it


@settings(max_examples=30)
@given(seed=st.integers(0, 2**32 - 1), n=st.sampled_from([2, 3]))
def test_random_union_against_ray_casting(seed, n):
    rng, Bl, Bnl, lower, upper = _problem(seed, n, n + 2)
    u0 = 0.2 * rng.normal(size=n)
    r = exact_index(Bl, Bnl, lower, upper, u0, rtol=0)
    if not r.inside or r.value <= 0:
        return
    D = rng.normal(size=(150, n))
    D = np.vstack([D, r.direction + 0.01 * rng.normal(size=(40, n))])
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    step = 2e-3 * max(r.value, 0.1)
    t = ray_exits(Bl, Bnl, lower, upper, u0, D, step, 1.5 * r.value)  # inf: no exit before 1.5 r
    assert np.all(t >= r.value - 1e-9)
    assert t.min() <= r.value + 5 * step + 0.02 * r.value


# ------------------------------------------------------ 3. the perturbation table
def test_perturbation_table(reference):
    v = reference
    base = perturbed(v, 0.0)
    r0 = exact_index(*base, rtol=0).value
    rows = []
    for eps in EPS_TABLE:
        prob = perturbed(v, eps)
        x = fts.xacai(*prob).value
        r = exact_index(*prob, rtol=0)
        eta = lipschitz_bound(*base, *prob)
        rows.append((eps, x, r.value, eta))
        assert abs(r.value - r0) <= eta + 1e-12, (eps, r.value, r0, eta)
        assert r.lower_bound == r.upper_bound
    xs = {eps: x for eps, x, _, _ in rows}
    assert xs[0.0] == pytest.approx(1.7653, abs=1e-4)  # XACAI at exact symmetry
    assert xs[1e-9] == pytest.approx(1.7653, abs=1e-4)
    for eps in (1e-8, 1e-5, 1e-3, 1e-1):
        assert xs[eps] == pytest.approx(2.2078, abs=1e-4)  # ... and the jump
    skips = [fts.xacai(*perturbed(v, eps), degenerate="skip").value for eps in EPS_TABLE]
    assert skips == pytest.approx([2.4367] * len(EPS_TABLE), abs=1e-4)  # no jump, but 29 % over
    assert all(s > r0 for s in skips)
    # the exact index does not jump: within 1e-6 for eps <= 1e-5
    for eps, _, value, _ in rows:
        if eps <= 1e-5:
            assert value == pytest.approx(r0, abs=1e-6)


# ------------------------------------------------------------ 4. Lipschitz bounds
@settings(max_examples=40)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.sampled_from([2, 3, 4]),
    what=st.sampled_from(["u0", "Bl", "Bnl", "limits", "all"]),
    size=st.sampled_from([1e-6, 1e-3, 1e-1]),
)
def test_lipschitz(seed, n, what, size):
    rng, Bl, Bnl, lower, upper = _problem(seed, n, n + 2)
    u0 = 0.3 * rng.normal(size=n)
    a = (Bl, Bnl, lower, upper, u0)
    Bl2, Bnl2, lo2, hi2, u02 = (x.copy() for x in a)
    if what in ("u0", "all"):
        u02 = u0 + size * rng.normal(size=n)
    if what in ("Bl", "all"):
        Bl2 = Bl + size * rng.normal(size=Bl.shape)
    if what in ("Bnl", "all"):
        Bnl2 = Bnl + size * rng.normal(size=Bl.shape) * (Bnl != 0)
    if what in ("limits", "all"):
        lo2 = lower + size * rng.normal(size=lower.shape)
        hi2 = np.maximum(lo2, upper + size * rng.normal(size=upper.shape))
    b = (Bl2, Bnl2, lo2, hi2, u02)
    r1 = exact_index(*a, rtol=0).value
    r2 = exact_index(*b, rtol=0).value
    assert abs(r1 - r2) <= lipschitz_bound(*a, *b) * (1 + 1e-9) + 1e-10


# --------------------------------------------------------------- 6. u0 outside A
@settings(max_examples=25)
@given(seed=st.integers(0, 2**32 - 1), n=st.sampled_from([2, 3, 4]), far=st.sampled_from([1.0, 3.0, 10.0]))
def test_outside_is_minus_distance(seed, n, far):
    rng, Bl, Bnl, lower, upper = _problem(seed, n, n + 2)
    u0 = far * rng.normal(size=n)
    r = exact_index(Bl, Bnl, lower, upper, u0, rtol=0)
    dist = union_distance(Bl, Bnl, lower, upper, u0)
    if dist > 1e-9:
        assert not r.inside
        assert r.value == pytest.approx(-dist, abs=1e-8)
        assert np.linalg.norm(r.point - u0) == pytest.approx(dist, abs=1e-8)
    else:
        assert r.value >= -1e-9


def test_outside_reference(reference):
    v = reference
    u0 = v.u0 + np.array([0.0, 0.0, 0.0, 30.0])
    r = exact_index(v.Bl, v.Bnl, v.lower, v.upper, u0)
    assert r.value == pytest.approx(-union_distance(v.Bl, v.Bnl, v.lower, v.upper, u0), abs=1e-8)
    assert r.value < 0 and not r.inside


# ------------------------------------------------------------ gradient and misc
def test_gradient_matches_finite_differences():
    rng = np.random.default_rng(7)
    n, m = 3, 5
    Bl = rng.normal(size=(n, m))
    Bnl = rng.normal(size=(n, m)) * 0.3 * np.array([1, 0, 1, 0, 1])
    lower = np.array([-0.6, -0.3, -0.8, 0.1, -0.5])
    upper = np.array([0.7, 0.9, 0.4, 0.8, 0.6])
    for u0 in (0.2 * rng.normal(size=n), 3.0 * rng.normal(size=n)):
        g = exact_index_gradient(Bl, Bnl, lower, upper, u0)

        def f(Bl=Bl, Bnl=Bnl, lower=lower, upper=upper, u0=u0):
            return exact_index(Bl, Bnl, lower, upper, u0, rtol=0).value

        h = 1e-6
        E = np.eye(n * m).reshape(n * m, n, m)
        fd_Bl = np.array([(f(Bl=Bl + h * e) - f(Bl=Bl - h * e)) / (2 * h) for e in E]).reshape(n, m)
        fd_Bnl = np.array([(f(Bnl=Bnl + h * e) - f(Bnl=Bnl - h * e)) / (2 * h) for e in E]).reshape(n, m)
        I = np.eye(m)
        fd_lo = np.array([(f(lower=lower + h * e) - f(lower=lower - h * e)) / (2 * h) for e in I])
        fd_hi = np.array([(f(upper=upper + h * e) - f(upper=upper - h * e)) / (2 * h) for e in I])
        fd_u0 = np.array([(f(u0=u0 + h * e) - f(u0=u0 - h * e)) / (2 * h) for e in np.eye(n)])
        for a, b in ((g.Bl, fd_Bl), (g.Bnl, fd_Bnl), (g.lower, fd_lo), (g.upper, fd_hi), (g.u0, fd_u0)):
            assert np.allclose(a, b, atol=1e-6)
        assert np.allclose(g.u0, exact_index(Bl, Bnl, lower, upper, u0).grad_u0)


def test_facet_preimage_with_dependent_generators():
    """A facet spanned by more than n−1 dependent generators has many preimages of the
    binding point; the one reported must lie in the box and map to the point, so that the
    gradient along a row scaling (which keeps the dependence) is right.

    PPNNPN hexacopter (Du et al.) with the thrust of FAST-UAV's M600 MDO design, 20 kg,
    rotor 1 lost: rotors 2-5 span only 3 dimensions; the least-norm preimage leaves the box.
    """
    h = fts.load_vehicle("hexacopter_ppnnpn")
    Bl = h.Bl[:, 1:] * np.array([[1.0], [0.4887 / 0.275], [0.4887 / 0.275], [0.2507]])
    upper = np.full(5, 49.66)
    u0 = np.array([-20.0 * 9.80665, 0.0, 0.0, 0.0])
    assert np.linalg.matrix_rank(Bl[:, :4]) == 3
    r = exact_index(Bl, None, 0 * upper, upper, u0, rtol=0)
    assert r.value > 0
    for f in r.facets:
        assert np.all(f.efforts >= -1e-12) and np.all(f.efforts <= upper + 1e-12)
        np.testing.assert_allclose(Bl @ f.efforts, r.point, atol=1e-9)
    g = exact_index_gradient(Bl, None, 0 * upper, upper, u0)
    for row in range(4):
        D = np.zeros((4, 1))
        D[row] = 1e-6
        fd = (
            exact_index(Bl * (1 + D), None, 0 * upper, upper, u0, rtol=0).value
            - exact_index(Bl * (1 - D), None, 0 * upper, upper, u0, rtol=0).value
        ) / 2e-6
        assert np.sum(g.Bl[row] * Bl[row]) == pytest.approx(fd, rel=1e-6, abs=1e-9), row


def test_empty_interior_and_bad_input():
    Bl = np.array([[1.0, 2.0], [0.0, 0.0]])
    r = exact_index(Bl, None, [-1, -1], [1, 1], [0.0, 0.0])
    assert r.value == 0.0
    with pytest.raises(InputError):
        exact_index(Bl, None, [1, -1], [0, 1], [0.0, 0.0])
    with pytest.raises(InputError):
        exact_index(Bl, None, [-1, -1], [1, 1], [0.0, np.nan])
