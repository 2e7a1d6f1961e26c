"""Overflow and underflow: exact over the finite range by internal scaling, or a named
error; never a silent 0, NaN or -inf, and no flood of warnings."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.allocation.attainable import Zonotope


@pytest.fixture(scope="module")
def hexa():
    v = fts.load_vehicle("hexacopter_pnpnpn")
    return v.Bl, np.zeros_like(v.Bl), v.lower, v.upper, v.u0


def _quiet(call):
    """The call's result, asserting it warned at most once."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = call()
    assert len(caught) <= 1, [str(w.message) for w in caught]
    return out


def test_xacai_with_limits_of_1e308(hexa):
    Bl, Bnl, _, _, u0 = hexa
    lo, hi = np.full(6, -1e308), np.full(6, 1e308)
    value = _quiet(lambda: fts.xacai(Bl, Bnl, lo, hi, u0).value)
    small = 2.0**-900  # the same problem, exactly scaled into the ordinary range
    expected = fts.xacai(Bl, Bnl, lo * small, hi * small, u0 * small).value / small
    assert math.isfinite(value) and value > 0
    assert value == pytest.approx(expected, rel=1e-12)


def test_max_xacai_with_limits_of_1e308(hexa):
    Bl, Bnl, _, _, u0 = hexa
    lo, hi = np.full(6, -1e308), np.full(6, 1e308)
    best = _quiet(lambda: fts.max_xacai(Bl, Bnl, lo, hi, u0, k_cap=1.5))
    small = 2.0**-900
    ref = fts.max_xacai(Bl, Bnl, lo * small, hi * small, u0 * small, k_cap=1.5)
    assert best.status == "optimal" and math.isfinite(best.value) and best.value > 0
    assert best.value == pytest.approx(ref.value / small, rel=1e-9)


@pytest.mark.parametrize("exp2", [-1000, -300, -100, -65, -30, -11, 21, 30, 65, 100, 300, 1000])
def test_max_xacai_scale_invariant(hexa, exp2):
    """Efforts (limits and u0) scaled by 2^k: max XACAI scales by 2^k (the LP never sees 1e20+)."""
    Bl, Bnl, lo, hi, u0 = hexa
    c = 2.0**exp2
    ref = fts.max_xacai(Bl, Bnl, lo, hi, u0)
    got = _quiet(lambda: fts.max_xacai(Bl, Bnl, lo * c, hi * c, u0 * c))
    assert got.status == "optimal"
    assert got.value / c == pytest.approx(ref.value, rel=1e-9)
    np.testing.assert_allclose(got.K, ref.K, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("exp2", [-250, -100, -70, 70, 100, 250])
def test_zonotope_volume_exact_by_scaling(hexa, exp2):
    Bl, _, lo, hi, _ = hexa
    c = 2.0**exp2
    v0 = Zonotope(Bl, lo, hi).volume
    for args in [(Bl * c, lo, hi), (Bl, lo * c, hi * c)]:
        v = _quiet(lambda a=args: Zonotope(*a).volume)
        assert v / c**4 == pytest.approx(v0, rel=1e-12)  # four axes: the volume scales as c^4


@pytest.mark.parametrize("scale", [1e307, 1e-307])
def test_zonotope_volume_beyond_the_float_range_is_refused(hexa, scale):
    Bl, _, lo, hi, _ = hexa
    Z = Zonotope(Bl * scale, lo, hi)
    assert Z.dim == 4
    with pytest.raises(fts.InputError, match="outside the floating-point range") as err:
        _quiet(lambda: Z.volume)
    assert err.value.field == "B"


@pytest.mark.parametrize("scale", [1e-200, 1e200, 1e307])
def test_coverage_scale_invariant(hexa, scale):
    Bl, _, lo, hi, _ = hexa
    ref = fts.coverage(Bl, lo, hi, "pseudoinverse", method="exact")
    for args in [(Bl * scale, lo, hi), (Bl, lo * scale, hi * scale)]:
        got = _quiet(lambda a=args: fts.coverage(*a, "pseudoinverse", method="exact"))
        assert got == pytest.approx(ref, rel=1e-9)


def test_geometry_beyond_the_ordinary_range_is_refused_by_name(hexa):
    Bl, _, lo, hi, _ = hexa
    with pytest.raises(fts.InputError, match="rescale") as err:
        Zonotope(Bl * 1e200, lo, hi).vertices  # noqa: B018
    assert err.value.field == "B"
