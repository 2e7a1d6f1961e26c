"""The required-set index's bracket on the union of branch zonotopes closes, and is right.

On the hybrid's 16 branch zonotopes with a box R (0.3 down, 0.5 up on every axis) the
binding point of λ lies where the ray passes from one branch to another: splitting R into
boxes that each fit one branch left the bracket 3.5e-4 apart. Subtracting the branches
along their facets certifies the lower bound to rtol; λ is checked against dense ray
casting on each branch's H-representation from scipy's ConvexHull (the helpers of
tests/test_required_set.py), and the certificate is shown refusing a planted point.
"""

from __future__ import annotations

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.indices.required_set import (
    branch_halfspaces,
    first_exits,
    required_set_index,
)
from ftsizing.controllability.union_cover import box_in_union
from ftsizing.model.required_sets import RequiredSet
from test_required_set import _hulls, _in_union, _ray_exit

RTOL = 1e-6


@pytest.fixture(scope="module")
def hybrid():
    return fts.load_vehicle("hybrid_fw_vtol")


def _box(veh) -> RequiredSet:
    return RequiredSet(tuple(veh.authority_axes), "box", np.full(4, 0.3), np.full(4, 0.5))


def _model(veh, failure):
    fs = fts.FailureCase.parse(failure).check(veh).failed_system(veh)
    return fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0


@pytest.mark.parametrize("failure", ["none", "tau1:loss"])
def test_the_bracket_closes_on_the_union_and_matches_dense_ray_casting(hybrid, failure):
    m = _model(hybrid, failure)
    R = _box(hybrid)
    r = required_set_index(*m, R, rtol=RTOL)
    branches = branch_halfspaces(*m[:4])
    best_branch = max(float(np.min((b.offsets - b.normals @ m[4]) / R.support(b.normals))) for b in branches)
    assert len(branches) == 16 and r.value > best_branch * (1 + 1e-4)  # the union binds
    assert r.exact and r.upper_bound - r.lower_bound <= RTOL * r.upper_bound
    hulls = _hulls(*m[:4])
    rng = np.random.default_rng(5)
    P = rng.uniform(-R.minus, R.plus, size=(60, 4))
    P /= np.max(np.maximum(P / R.plus, -P / R.minus), axis=1)[:, None]
    dirs = np.vstack([R.vertices(), P, r.support_point])
    exits = np.array([_ray_exit(hulls, m[4], d, 3 * r.upper_bound + 1) for d in dirs])
    assert exits.min() >= r.lower_bound * (1 - 1e-7)  # u0 + λR is attainable along every ray
    assert exits[-1] == pytest.approx(r.value, rel=1e-6)  # and the binding ray leaves at λ


def test_the_certificate_refuses_a_box_that_pokes_out(hybrid):
    """Planted violation: just above λ's upper bound the box holds a point outside the union;
    the certificate returns it, and the hulls of scipy agree that it is outside."""
    m = _model(hybrid, "none")
    R = _box(hybrid)
    r = required_set_index(*m, R, rtol=RTOL)
    branches = branch_halfspaces(*m[:4])
    u0 = m[4]
    lam = r.upper_bound * (1 + 1e-5)
    got = box_in_union(u0 - lam * R.minus, u0 + lam * R.plus, branches, 1e-12, 1e-12)
    assert isinstance(got, np.ndarray)
    assert np.all(got >= u0 - lam * R.minus - 1e-9) and np.all(got <= u0 + lam * R.plus + 1e-9)
    assert not _in_union(_hulls(*m[:4]), got)
    # the witness's ray leaves before the box's scale: the upper bound it gives is below lam
    d = (got - u0) / lam
    d /= np.max(np.maximum(d / R.plus, -d / R.minus))
    assert first_exits(branches, u0, d[None, :], 1e-12)[0] < lam
    # and at the lower bound the same certificate holds
    lo = r.lower_bound
    assert box_in_union(u0 - lo * R.minus, u0 + lo * R.plus, branches, 1e-12, 1e-12) is True
