"""The compiled XACAI pass against the array code it must equal, subset by subset."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ftsizing as fts
from ftsizing.controllability import facet_geometry
from ftsizing.controllability.authority import _xacai_arrays, check_problem, xacai_compiled

REL = 1e-10  # relative to the generator scale: both sum the same terms in another order


def _problem(seed, n, m, parallel, spread):
    """Random (Bl, Bnl, limits, u0); ``parallel`` columns copied (scaled) from others."""
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    Bnl = np.where(rng.random((n, m)) < 0.3, rng.normal(size=(n, m)), 0.0)
    for j in range(min(parallel, m - 1)):  # twin surfaces: same direction, other size
        src = rng.integers(0, m)
        dst = (src + 1 + j) % m
        Bl[:, dst], Bnl[:, dst] = rng.uniform(0.3, 2) * Bl[:, src], rng.uniform(0.3, 2) * Bnl[:, src]
    lower = -rng.uniform(0.0, 1.0, m) * rng.choice([0.0, 1.0], m, p=[0.2, 0.8])
    upper = rng.uniform(0.1, 1.0, m)
    u0 = rng.normal(size=n) * spread
    return Bl, Bnl, lower, upper, u0


def _assert_same(problem, skip):
    fast = xacai_compiled(*problem, skip=skip)
    assert fast is not None
    ref = _xacai_arrays(*problem, degenerate="skip" if skip else "min")
    scale = facet_geometry.generator_scale(*problem[:4])
    np.testing.assert_array_equal(fast.degenerate, ref.degenerate)
    np.testing.assert_array_equal(np.isnan(fast.distances), np.isnan(ref.distances))
    np.testing.assert_allclose(fast.distances, ref.distances, rtol=0, atol=REL * scale)
    assert fast.full_rank == ref.full_rank
    assert fast.value == pytest.approx(ref.value, abs=REL * scale)
    if fast.value != 0.0:  # ties may bind another subset with the same distance
        k = [tuple(s) for s in fast.subsets.tolist()].index(fast.binding)
        assert abs(fast.distances[k]) == pytest.approx(abs(fast.value), abs=REL * scale)


@settings(max_examples=150, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    n=st.integers(2, 5),
    extra=st.integers(0, 5),
    parallel=st.integers(0, 3),
    spread=st.sampled_from([0.0, 0.3, 3.0]),
    skip=st.booleans(),
)
def test_compiled_equals_array_code(seed, n, extra, parallel, spread, skip):
    """Degenerate subsets (twins), u0 inside and outside (the circle's full arc method)."""
    problem = _problem(seed, n, n - 1 + extra, parallel, spread)
    fast = xacai_compiled(*problem, skip=skip)
    if fast is None:  # a null space of dimension >= 3: the array code answers
        # on balanced inputs (fts.xacai rescales rows and columns), so equal to rounding
        scale = facet_geometry.generator_scale(*problem[:4])
        assert fts.xacai(*problem).value == pytest.approx(_xacai_arrays(*problem).value, abs=REL * scale)
        return
    _assert_same(problem, skip)


def test_both_circle_branches_and_the_hybrid(hybrid):
    """Hybrid as sized and under failures' efforts, inside (shortcut) and far outside (arcs)."""
    v = hybrid
    for u0 in (v.u0, v.u0 + [0, 3.0, -2.0, 1.0], 40 * np.ones(4)):
        _assert_same((v.Bl, v.Bnl, v.lower, v.upper, np.asarray(u0, float)), skip=False)
    assert fts.xacai(v.Bl, v.Bnl, v.lower, v.upper, 40 * np.ones(4)).value < 0


def test_rank_deficient_and_three_parallel_columns():
    B = np.array([[1.0, 2.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0]])
    problem = (B, 0 * B, -np.ones(4), np.ones(4), np.zeros(3))
    assert xacai_compiled(*problem, skip=False).value == 0.0  # rank 2 < n = 3
    _assert_same(problem, skip=False)
    # four axes, three parallel columns: a 3-D null space goes to the array code
    B = np.hstack([np.outer([1.0, 0.5, 0, 0], [1, 2, -1]), np.eye(4)])
    problem = (B, 0 * B, -np.ones(7), np.ones(7), np.zeros(4))
    assert xacai_compiled(*problem, skip=False) is None
    assert fts.xacai(*problem).value == _xacai_arrays(*problem).value > 0


@pytest.mark.parametrize("field, bad", [("Bl", np.nan), ("u0", np.inf), ("lower/upper", None)])
def test_kernel_hands_bad_values_back_to_the_named_checks(field, bad):
    B = np.eye(3)
    Bl, lower, upper, u0 = B.copy(), -np.ones(3), np.ones(3), np.zeros(3)
    if field == "Bl":
        Bl[1, 1] = bad
    elif field == "u0":
        u0[2] = bad
    else:
        lower[0] = 2.0
    problem = check_problem(Bl, None, lower, upper, u0, values=False)
    assert xacai_compiled(*problem, skip=False) is None
    with pytest.raises(fts.InputError, match=field):
        fts.xacai(Bl, None, lower, upper, u0)
