"""The maximum over K certified at the caps without an LP, a coefficient that is 0 up to rounding included."""

import numpy as np

import ftsizing as fts
import ftsizing.controllability.max_xacai as mx
from ftsizing.model.failures import FailureCase


def _m600_loss(name="f1"):
    study = fts.load_scenario("m600_octo")
    vehicle = next(iter(study.vehicles.values()))
    case = FailureCase.parse(f"{name}:loss").check(vehicle)
    fs = case.failed_system(vehicle)
    return study, fs, case.frozen(vehicle)[fs.live]


def _counting_lp(monkeypatch):
    calls, solve_lp = [], mx.solve_lp

    def solve(*args, **kwargs):
        calls.append(1)
        return solve_lp(*args, **kwargs)

    monkeypatch.setattr(mx, "solve_lp", solve)
    return calls


def test_a_rotor_loss_is_certified_at_the_caps_without_an_lp(monkeypatch):
    """An octocopter's rotor loss: the tied rows' rotor coefficients are -1e-16 (W - F of a [0, T] range).

    They used to send the case to the LP; all they could add on the box is far within
    the certificate's tolerance, so K = k_cap is certified, at the LP's optimum.
    """
    study, fs, frozen = _m600_loss()
    problem = (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
    opts = {"k_cap": study.k_cap, "frozen": frozen, "degenerate": study.degenerate}
    calls = _counting_lp(monkeypatch)
    best = fts.max_xacai(*problem, **opts)
    assert calls == [] and best.iterations == 0 and best.status == "optimal"
    np.testing.assert_array_equal(best.K, np.where(frozen, 1.0, study.k_cap))
    m = fs.Bl.shape[1]
    geo = mx.facet_geometry(*problem[:4])
    scale = mx.generator_scale(fs.Bl * study.k_cap, fs.Bnl * study.k_cap, fs.lower, fs.upper)
    k_cap = np.full(m, float(study.k_cap))
    lp = mx._max_xacai_lp(geo, *problem, k_cap, frozen, study.degenerate, False, scale, 1e-9, 100)
    assert lp.iterations >= 1 and calls  # the LP itself, for comparison
    assert abs(best.value - lp.value) <= 1e-12 * scale


def test_a_real_negative_coefficient_does_not_certify():
    """A row that still grows on the box (coefficient -1e-6 of the scale) leaves the case to the LP."""
    free = np.array([True, True, False])
    at_cap = np.array([3.0, 3.0, 1.0])
    rounding = np.array([[0.5, -1e-16 * 100.0, -5.0]])  # the frozen column's sign does not matter
    assert mx._certifies(rounding, free, at_cap, scale=100.0)
    grows = np.array([[0.5, -1e-6 * 100.0, 0.0]])
    assert not mx._certifies(grows, free, at_cap, scale=100.0)
    assert mx._certifies(np.vstack([grows, rounding]), free, at_cap, scale=100.0)  # any tied row serves
