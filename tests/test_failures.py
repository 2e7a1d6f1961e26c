"""Failure strings, H, u0', enumeration."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ftsizing as fts
from ftsizing.model.failures import enumerate_cases


@pytest.mark.parametrize(
    "text, canonical",
    [
        ("rho1:lock@+25deg, tau2:loss", "rho1:lock@+25deg, tau2:loss"),
        ("rho1 : lock @ 25 deg & tau2:loss", "rho1:lock@+25deg, tau2:loss"),
        ("eta1:loss=0.4", "eta1:loss=0.4"),
        ("eta1:loss=1", "eta1:loss"),
        ("rho1:lock@limits", "rho1:lock@limits"),
        ("tau1:lock@0.5", "tau1:lock@+0.5"),
        ("none", "none"),
        ("", "none"),
    ],
)
def test_parse_and_canonical(text, canonical):
    case = fts.FailureCase.parse(text)
    assert str(case) == canonical
    assert fts.FailureCase.parse(str(case)) == case


@given(
    deg=st.floats(-25, 25, allow_nan=False).map(lambda x: round(x, 3)),
    frac=st.floats(0.01, 1.0).map(lambda x: round(x, 4)),
)
def test_round_trip(deg, frac):
    case = fts.FailureCase.parse(f"rho2:lock@{deg}deg, tau3:loss={frac}")
    assert fts.FailureCase.parse(str(case)) == case


def test_H_and_partial_loss(hybrid):
    h = fts.FailureCase.parse("eta1:loss=0.4, zeta:lock@-10deg").H(hybrid)
    expected = np.ones(hybrid.m)
    expected[hybrid.index("eta1")] = 0.6
    expected[hybrid.index("zeta")] = 0.0
    np.testing.assert_allclose(h, expected)


def test_variants_both_limits(hybrid):
    vs = fts.FailureCase.parse("rho1:lock@limits, rho2:lock@limits").variants(hybrid)
    assert [str(v) for v in vs] == [
        "rho1:lock@+25deg, rho2:lock@+25deg",
        "rho1:lock@+25deg, rho2:lock@-25deg",
        "rho1:lock@-25deg, rho2:lock@+25deg",
        "rho1:lock@-25deg, rho2:lock@-25deg",
    ]


def test_frozen_includes_partner(hybrid):
    frozen = fts.FailureCase.parse("rho1:lock@limits, tau2:loss").frozen(hybrid)
    assert {hybrid.names[i] for i in np.flatnonzero(frozen)} == {"rho1", "rho2", "tau2"}


def test_enumeration_counts(hybrid):
    singles_doubles = enumerate_cases(hybrid, modes=["loss"], orders=[1, 2])
    assert len(singles_doubles) == 10 + 45
    locks = enumerate_cases(hybrid, modes=["lock"], orders=[1, 2])
    assert len(locks) == 5 + 10  # surfaces only lock
    mixed = enumerate_cases(hybrid, modes=["loss", "lock"], orders=[2])
    assert all(len(c) == 2 for c in mixed)


def test_worst_variant_ignores_rounding_between_mirror_variants(hybrid):
    """zeta locked at ±25°: max XACAI ties up to rounding; the lower as-sized XACAI is the worst."""
    from dataclasses import replace

    from ftsizing.controllability.assessment import VARIANT_TIE, _worst_variant

    a = fts.assess(hybrid, "zeta:lock@limits", rho_ref=1.0, k_cap=3.0)
    plus, minus = (
        fts.assess(hybrid, v, rho_ref=1.0, k_cap=3.0)
        for v in fts.FailureCase.parse("zeta:lock@limits").variants(hybrid)
    )
    assert plus.max_authority == pytest.approx(minus.max_authority, rel=1e-12)
    assert str(a.failure) == str(min((plus, minus), key=lambda r: r.authority).failure) == "zeta:lock@-25deg"
    for eps in (-1e-15, 0.0, 1e-15):  # the rounding of either max index must not decide
        nudged = replace(plus, max_xacai=minus.max_authority * (1 + eps))
        assert _worst_variant([nudged, minus]).authority == min(plus.authority, minus.authority)
    # a real difference (beyond the tie) still decides
    lower = replace(plus, max_xacai=minus.max_authority - 10 * VARIANT_TIE * abs(minus.max_authority))
    assert _worst_variant([lower, minus]) is lower
