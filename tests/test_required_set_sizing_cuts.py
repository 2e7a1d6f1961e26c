"""Sizing to a required set when the binding facet lies on a degenerate subset's null-space circle.

A quadrotor with two same-spin rotors side by side on each arm has pairs of parallel
columns: every 3-subset holding a pair spans two dimensions only, and its null space is
a circle of directions. After a rotor loss the binding facet of λ (yaw and thrust) is
normal to such a pair, so it lies on those circles. The degenerate-subset check of the
sizing must then ask the set's support α h_R(ξ) there, as the facet rows do, and not the
ball's level α ρ_ref (which, in N·m, asks a yaw margin of 1 N·m the vehicle cannot give
and made the case infeasible).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.facet_geometry import degenerate_distances
from ftsizing.controllability.indices import requiring
from ftsizing.controllability.indices.required_set import required_set_index
from ftsizing.model.required_sets import RequiredSet, required_set_from_mapping
from ftsizing.sizing import problem
from ftsizing.sizing.cut_pool import CutPool, violated_cuts


def _write_model(path):
    """A 2 kg quad, arms 0.25 m at 45° + k·90°, two same-spin rotors per arm (8 N each)."""
    rows = []
    for i in range(9):
        row = [0.0] * 9
        row[7] = -9.80665 if i == 0 else 0.0
        row[6] = 9.80665 if i == 1 else 0.0
        if i >= 6:
            row[i - 3] = 1.0
        rows.append("  - [" + ", ".join(str(x) for x in row) + "]")
    effectors = []
    for arm, az, spin in (("a", 45, 1), ("b", 135, -1), ("c", 225, 1), ("d", 315, -1)):
        L, M = -0.25 * math.sin(math.radians(az)), 0.25 * math.cos(math.radians(az))
        for j in (1, 2):
            d = f"{{Z: -1.0, L: {L:.12f}, M: {M:.12f}, N: {0.02 * spin}}}"
            effectors.append(f"  - {{name: {arm}{j}, kind: rotor, limits_N: [0, 8.0], derivatives: {d}}}")
    text = [
        "name: quad_twin_rotors",
        "description: two same-spin rotors side by side on each arm of a quad",
        "source: test model",
        "mass_kg: 2.0",
        "inertia_kg_m2: {Ixx: 0.03, Iyy: 0.03, Izz: 0.05}",
        "flight_condition: {u_b0_m_s: 0.0, g_m_s2: 9.80665}",
        "state_matrix:",
        *rows,
        "authority_axes: [Z, L, M, N]",
        "nominal_effort: {method: weight}",
        "effectors:",
        *effectors,
    ]
    path.write_text("\n".join(text) + "\n", encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def quad(tmp_path_factory):
    veh = fts.load_vehicle(_write_model(tmp_path_factory.mktemp("model") / "quad_twin_rotors.yaml"))
    hover = required_set_from_mapping(
        {"template": "multirotor_hover"}, veh.authority_axes, mass=veh.mass, inertia=veh.inertia
    )
    factor = np.array([1.5, 4.0, 4.0, 5.0])  # more than the template, so that a1's loss needs resizing
    R = RequiredSet(hover.axes, "box", hover.minus * factor, hover.plus * factor)
    with requiring(R):
        res = fts.size_case(
            veh, "a1:loss", alpha=1.0, rho_ref=1.0, index="required_set", mode="lexicographic"
        )
    b = problem.bind(veh, "a1:loss", alpha=1.0, rho_ref=1.0, index="required_set")
    return veh, R, res, b


def _lam(b, R, K):
    return required_set_index(b.Bl * K, b.Bnl * K, b.lower, b.upper, b.u, R)


def test_sized_to_the_set_with_the_binding_facet_on_a_degenerate_circle(quad):
    veh, R, res, b = quad
    assert res.ok, res.reason
    K = res.K[b.live]
    assert res.K[veh.index("a2")] > 1.05  # the lost rotor's arm partner is resized
    lam = _lam(b, R, K)
    assert lam.exact and lam.value == pytest.approx(1.0, abs=1e-6)  # met, and no more than met
    # the binding normal is orthogonal to every column of some degenerate live subset
    geo = problem.facet_geometry(b.Bl, b.Bnl, b.lower, b.upper)
    S = geo.sub.S[~geo.sub.regular]
    scale = np.abs(b.Bl).max()
    on_circle = [s for s in S if np.all(np.abs(lam.normal @ b.Bl[:, s]) < 1e-9 * scale)]
    assert on_circle
    # minimal: a2 a little smaller no longer holds the set
    smaller = K.copy()
    smaller[b.live_names.index("a2")] -= 1e-4
    assert _lam(b, R, smaller).value < 1.0


def test_the_degenerate_check_asks_the_sets_support_not_the_balls_level(quad):
    _, R, res, b = quad
    (_, bb), *_ = list(problem.branch_bounds(b))  # no even terms: one branch, the model itself
    K = res.K[b.live]
    auth = bb.auth
    with requiring(R):
        # the ball's level: at the solution a degenerate subset's least distance is far
        # below α ρ_ref = 1 N·m, so a ball-level cut would have been added (and made the
        # case infeasible)
        vals, _ = degenerate_distances(auth.geo, auth.Bl, auth.Bnl, auth.u, K)
        assert vals.min() < 0.5 * b.required
        assert violated_cuts(bb, K, 1e-9) is None  # the set is held: nothing to cut
        # planted violation: at K = 1 λ < 1, and the check finds the set short on a circle
        ones = np.ones_like(K)
        assert _lam(b, R, ones).value < 0.99
        cut = violated_cuts(bb, ones, 1e-9)
        assert cut is not None
        pool = CutPool(np.zeros((0, K.size)), np.zeros(0))
        pool.add(*cut, b.required)
    # the cut's rows are violated at K = 1 and hold at the sized K (the set's levels)
    assert np.any(pool.G @ ones < pool.g - 1e-9)
    assert np.all(pool.G @ K >= pool.g - 1e-7)
