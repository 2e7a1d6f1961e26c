"""λ's facet efforts and gradient where effectors coincide (coaxial rotors).

Two rotors at one point make several column subsets span one facet plane: the face of
the attainable set in that direction holds more columns than the plane's dimension. The
facet efforts δ* must still reproduce the touching point (B δ* = u0 + λ r*, within the
limits), and the gradient must match central differences of λ along the changes a
sizing makes: u0, a column's sizing factor K_j (B → B diag(K)), and a coaxial pair's
arm length and torque ratio. Cases: the Y6 coaxial
hexacopter (partners differ only in yaw) and a coaxial octocopter whose partners spin
the same way (identical columns), healthy and after each single-rotor loss.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.constants import g as G

import ftsizing as fts
from ftsizing.controllability.indices.required_set import required_set_gradient, required_set_index
from ftsizing.model.required_sets import RequiredSet
from ftsizing.plugin.fastuav.multirotor import multirotor_hover_effectiveness

LOSSES = [None, *range(6)]


def _y6():
    veh = fts.load_vehicle("y6_coaxial")
    R = fts.load_scenario("y6_coaxial_hover").required_set_for(veh)
    Bl, lo, up, u0 = (np.array(a, dtype=float) for a in (veh.Bl, veh.lower, veh.upper, veh.u0))
    return Bl, lo, up, u0, R


def _octo():
    """Four arms, a same-spin coaxial pair on each: partners' columns are identical."""
    mass = 20.0
    Bl, lo, up, u0 = multirotor_hover_effectiveness(
        arm_length=0.56,
        n_arms=4,
        thrust=50.0,
        torque_ratio=0.024,
        spins=[1, 1, -1, -1, 1, 1, -1, -1],
        mass=mass,
    )
    ext = np.array([0.2 * mass * G, 1.0, 1.0, 0.3])
    return Bl, lo, up, u0, RequiredSet(("Z", "L", "M", "N"), "box", ext, ext)


def _case(model, loss):
    Bl, lo, up, u0, R = model()
    if loss is not None:
        up[loss] = 0.0
    return Bl, lo, up, u0, R


def _lam(Bl, lo, up, u0, R) -> float:
    return required_set_index(Bl, None, lo, up, u0, R, directions=0).value


def _fd(f, h=1e-6) -> float:
    return (f(h) - f(-h)) / (2 * h)


@pytest.mark.parametrize("model, loss", [(_y6, k) for k in LOSSES] + [(_octo, k) for k in (None, 0, 3, 6)])
def test_the_facet_efforts_reproduce_the_touching_point_within_the_limits(model, loss):
    Bl, lo, up, u0, R = _case(model, loss)
    r = required_set_index(Bl, None, lo, up, u0, R, directions=0)
    np.testing.assert_allclose(Bl @ r.efforts, u0 + r.value * r.support_point, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.point, u0 + r.value * r.support_point, rtol=0, atol=1e-12)
    assert np.all(r.efforts >= lo - 1e-12) and np.all(r.efforts <= up + 1e-12)


def _directions(Bl):
    """(name, dB) of the sizing's changes: each column's sizing factor (dB = b_j e_jᵀ), the
    arm length shared by all rotors (the L, M rows) and the torque ratio (the N row).

    These keep the coincident columns' dependence, so the face stays one face and λ is
    differentiable along them; moving one pair's arm alone may split it (λ has a kink).
    """
    out = []
    for j in range(Bl.shape[1]):
        dB = np.zeros_like(Bl)
        dB[:, j] = Bl[:, j]
        out.append((f"K{j}", dB))
    for name, rows in (("arm", [1, 2]), ("torque ratio", [3])):
        dB = np.zeros_like(Bl)
        dB[rows] = Bl[rows]
        out.append((name, dB))
    return out


@pytest.mark.parametrize("model, loss", [(_y6, k) for k in range(6)] + [(_octo, k) for k in (0, 3, 6)])
def test_the_gradient_matches_central_differences_along_the_sizings_directions(model, loss):
    Bl, lo, up, u0, R = _case(model, loss)
    g = required_set_gradient(Bl, None, lo, up, u0, R)
    scale = max(1.0, float(np.abs(u0).max()))
    for i in range(u0.size):
        e = np.zeros(u0.size)
        e[i] = scale
        fd = _fd(lambda t, e=e: _lam(Bl, lo, up, u0 + t * e, R))
        assert g.u0[i] * scale == pytest.approx(fd, rel=1e-5, abs=1e-7), ("u0", i)
    for name, dB in _directions(Bl):
        fd = _fd(lambda t, dB=dB: _lam(Bl + t * dB, lo, up, u0, R))
        assert float(np.sum(g.Bl * dB)) == pytest.approx(fd, rel=1e-5, abs=1e-7), name


@pytest.mark.parametrize("seed", [0, 3])
def test_outside_the_set_the_gradient_is_the_facet_planes_with_exact_efforts(seed):
    """u0 outside (λ < 0): the touching point lies on the facet's plane off its face, so
    the efforts representing it leave the limits; ∂λ/∂B still matches central differences."""
    rng = np.random.default_rng(seed)
    B = rng.standard_normal((3, 6))
    lo, hi = -rng.uniform(0.2, 1.0, 6), rng.uniform(0.2, 1.0, 6)
    u0 = B @ (1.5 * hi)
    R = RequiredSet(("Z", "L", "M"), "box", rng.uniform(0.05, 0.5, 3), rng.uniform(0.05, 0.5, 3))
    r = required_set_index(B, None, lo, hi, u0, R, directions=0)
    assert r.value < 0
    np.testing.assert_allclose(B @ r.efforts, r.point, rtol=0, atol=1e-9)
    g = required_set_gradient(B, None, lo, hi, u0, R)
    for idx in np.ndindex(*B.shape):
        e = np.zeros_like(B)
        e[idx] = 1.0
        fd = _fd(lambda t, e=e: _lam(B + t * e, lo, hi, u0, R))
        assert g.Bl[idx] == pytest.approx(fd, rel=1e-5, abs=1e-7), idx
