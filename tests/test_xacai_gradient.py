"""XACAI's analytic gradient (binding facet pair) against central finite differences."""

import numpy as np
import pytest

from ftsizing.controllability.authority import xacai
from ftsizing.controllability.xacai_gradient import xacai_gradient


def _fd(f, x, h=1e-7):
    g = np.zeros_like(x)
    for i in np.ndindex(x.shape):
        a, b = x.copy(), x.copy()
        a[i] += h
        b[i] -= h
        g[i] = (f(a) - f(b)) / (2 * h)
    return g


def _model(seed):
    """Four axes, three surfaces with even terms on X (drag), three one-sided rotors."""
    rng = np.random.default_rng(seed)
    n, m = 4, 6
    Bl = rng.standard_normal((n, m))
    Bl[0, :3] = 0.0
    Bnl = np.zeros((n, m))
    Bnl[0, :3] = -0.3 * np.abs(rng.standard_normal(3))
    lo = -1 - 0.2 * rng.random(m)
    hi = 1 + 0.3 * rng.random(m)
    lo[3:] = 0.0
    return Bl, Bnl, lo, hi, 0.2 * rng.standard_normal(n)


@pytest.mark.parametrize("seed", range(6))
def test_gradient_matches_finite_differences(seed):
    Bl, Bnl, lo, hi, u0 = _model(seed)
    g = xacai_gradient(Bl, Bnl, lo, hi, u0)
    assert g.regular and g.value == xacai(Bl, Bnl, lo, hi, u0).value

    def v(**kw):
        return xacai(**{"Bl": Bl, "Bnl": Bnl, "lower": lo, "upper": hi, "u0": u0, **kw}).value

    np.testing.assert_allclose(g.Bl, _fd(lambda x: v(Bl=x), Bl), atol=1e-7)
    on = Bnl != 0
    np.testing.assert_allclose(g.Bnl[on], _fd(lambda x: v(Bnl=x), Bnl)[on], atol=1e-7)
    np.testing.assert_allclose(g.u0, _fd(lambda x: v(u0=x), u0), atol=1e-7)
    np.testing.assert_allclose(g.lower, _fd(lambda x: v(lower=x), lo), atol=1e-7)
    np.testing.assert_allclose(g.upper, _fd(lambda x: v(upper=x), hi), atol=1e-7)


def test_negative_index_follows_du_sign_rule():
    values = [xacai_gradient(*_model(s)).value for s in range(6)]
    assert min(values) < 0 < max(values)  # both regimes are covered above


def test_degenerate_binding_subset_has_no_gradient():
    """Two parallel ailerons: XACAI is discontinuous there (see ftsizing.xacai)."""
    from ftsizing import load_vehicle

    veh = load_vehicle("fixed_wing_ultrastick25e")
    g = xacai_gradient(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0)
    assert not g.regular and np.all(np.isnan(g.Bl))
