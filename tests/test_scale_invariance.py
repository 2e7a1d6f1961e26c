"""XACAI and ACAI are exact over the whole floating-point range, and ignore column order."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ftsizing as fts

#: Relative tolerance: a decimal scale 10^e is inexact in binary, so results agree to
#: a few ulps, not digit for digit (powers of two would be exact).
RTOL = 1e-12


def _reference_set():
    v = fts.load_vehicle("hybrid_fw_vtol").without(["tau1", "tau2", "tau3", "tau4"])
    return v.Bl, v.Bnl, v.lower, v.upper, v.u0


def _random_problem(seed: int, n: int, m: int):
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    Bnl = np.where(rng.random((n, m)) < 0.3, rng.normal(size=(n, m)) * 0.3, 0.0)
    lower = -rng.uniform(0.2, 1.0, m)
    upper = rng.uniform(0.2, 1.0, m)
    u0 = rng.normal(size=n) * 0.2
    return Bl, Bnl, lower, upper, u0


@settings(max_examples=80)
@given(
    e=st.integers(-100, 100),
    seed=st.integers(0, 2**32 - 1),
    n=st.sampled_from([2, 3, 4]),
    which=st.sampled_from(["efforts", "limits"]),
)
def test_xacai_is_scale_invariant(e, seed, n, which):
    """XACAI(s B, s u0) = s XACAI(B, u0) and XACAI(B / s, s lower, s upper) = XACAI, s = 10^e."""
    Bl, Bnl, lower, upper, u0 = _random_problem(seed, n, n + 3)
    s = 10.0**e
    ref = fts.xacai(Bl, Bnl, lower, upper, u0)
    if which == "efforts":
        got = fts.xacai(Bl * s, Bnl * s, lower, upper, u0 * s)
        assert got.value == pytest.approx(ref.value * s, rel=RTOL, abs=1e-300)
    else:
        got = fts.xacai(Bl / s, Bnl / s, lower * s, upper * s, u0)
        assert got.value == pytest.approx(ref.value, rel=RTOL, abs=1e-300)
    assert got.binding == ref.binding and got.full_rank == ref.full_rank


@pytest.mark.parametrize("e", [-100, -77, -54, 0, 51, 77, 100, 152, 300])
def test_acai_and_the_papers_xacai_over_the_whole_range(e):
    Bl, Bnl, lower, upper, u0 = _reference_set()
    s = 10.0**e
    ref = fts.xacai(Bl, Bnl, lower, upper, u0).value
    assert ref == pytest.approx(1.7653, abs=1e-4)  # the sizing paper's rho_ref (Table 5)
    assert fts.xacai(Bl * s, Bnl * s, lower, upper, u0 * s).value == pytest.approx(ref * s, rel=RTOL)
    h = fts.load_vehicle("hexacopter_pnpnpn")
    a = fts.acai(h.Bl, h.lower, h.upper, h.u0).value
    assert fts.acai(h.Bl * s, h.lower, h.upper, h.u0 * s).value == pytest.approx(a * s, rel=RTOL)


def test_powers_of_two_scale_exactly():
    Bl, Bnl, lower, upper, u0 = _reference_set()
    ref = fts.xacai(Bl, Bnl, lower, upper, u0).value
    for k in (-300, -60, 60, 300):
        s = 2.0**k
        assert fts.xacai(Bl * s, Bnl * s, lower, upper, u0 * s).value == ref * s


@settings(max_examples=60)
@given(seed=st.integers(0, 2**32 - 1), n=st.sampled_from([2, 3, 4]), extra=st.integers(0, 3))
def test_xacai_ignores_the_order_of_the_columns(seed, n, extra):
    Bl, Bnl, lower, upper, u0 = _random_problem(seed, n, n - 1 + extra + 1)
    perm = np.random.default_rng(seed + 1).permutation(Bl.shape[1])
    ref = fts.xacai(Bl, Bnl, lower, upper, u0).value
    got = fts.xacai(Bl[:, perm], Bnl[:, perm], lower[perm], upper[perm], u0).value
    assert got == pytest.approx(ref, rel=1e-9, abs=1e-12)
