"""The required-set index λ against slow obvious computations, its invariance, gradient and sizing.

* convex cases (no even terms): λ equals the LP "max λ such that u0 + λ v is attainable
  for every vertex v of the box R" (scipy linprog, one δ per vertex), and each facet's
  support term equals an LP over R;
* nonlinear cases: dense ray casting against each branch zonotope's H-representation
  (scipy's ConvexHull of its vertices, independent of the index's own facets);
* rescaling one axis's unit by 100 leaves λ, the verdicts and K_max unchanged; the ball
  indices change, by the factors computed here;
* the gradient against central differences;
* the Y6 coaxial hexacopter sized to 20 % thrust headroom after any single-rotor loss.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import ftsizing as fts
from conftest import scenario_with
from ftsizing.controllability.exact_index import branch_sets
from ftsizing.controllability.indices import INDICES, requiring
from ftsizing.controllability.indices.required_set import (
    axis_margins,
    required_set_gradient,
    required_set_index,
)
from ftsizing.model.required_sets import RequiredSet, required_set_from_mapping


def box(minus, plus, axes=None) -> RequiredSet:
    """A box required set (axes named only for reports)."""
    minus, plus = np.asarray(minus, float), np.asarray(plus, float)
    return RequiredSet(tuple(axes or "ZLMN"[: len(minus)]), "box", minus, plus)


def lp_lambda(B, lo, hi, u0, R: RequiredSet) -> float:
    """max λ s.t. B δ_v = u0 + λ v, lo ≤ δ_v ≤ hi for every vertex v of R (variables λ, δ_v)."""
    n, m = B.shape
    V = R.vertices()
    nv = len(V)
    c = np.zeros(1 + nv * m)
    c[0] = -1.0
    A = np.zeros((nv * n, 1 + nv * m))
    b = np.zeros(nv * n)
    for k, v in enumerate(V):
        A[k * n : (k + 1) * n, 0] = -v
        A[k * n : (k + 1) * n, 1 + k * m : 1 + (k + 1) * m] = B
        b[k * n : (k + 1) * n] = u0
    bounds = [(None, None)] + [(lo[j], hi[j]) for _ in range(nv) for j in range(m)]
    res = linprog(c, A_eq=A, b_eq=b, bounds=bounds, method="highs")
    assert res.status == 0, res.message
    return -res.fun


def random_case(rng, n, m, inside=True):
    B = rng.standard_normal((n, m))
    lo = -rng.uniform(0.2, 1.0, m)
    hi = rng.uniform(0.2, 1.0, m)
    delta = rng.uniform(0.3, 0.7, m) * (hi - lo) + lo if inside else hi * 1.5
    return B, lo, hi, B @ delta


# ------------------------------------------------------------------ convex cases
@pytest.mark.parametrize("seed", range(8))
def test_lambda_equals_the_vertex_lp_on_random_zonotopes(seed):
    rng = np.random.default_rng(seed)
    n, m = (3, 6) if seed % 2 else (4, 7)
    B, lo, hi, u0 = random_case(rng, n, m)
    R = box(rng.uniform(0.05, 0.5, n), rng.uniform(0.05, 0.5, n))
    r = required_set_index(B, None, lo, hi, u0, R)
    expected = lp_lambda(B, lo, hi, u0, R)
    assert expected > 0
    assert r.value == pytest.approx(expected, rel=1e-7)
    assert r.exact and r.upper_bound == r.lower_bound == r.value  # one branch: closed
    # u0 + λR touches the boundary at the reported point, on the binding facet
    assert r.normal @ r.point == pytest.approx(
        np.sum((r.normal @ B) * np.where(r.normal @ B > 0, hi, lo)), rel=1e-9
    )


@pytest.mark.parametrize("seed", range(4))
def test_each_facet_support_term_is_an_lp_over_the_box(seed):
    rng = np.random.default_rng(100 + seed)
    R = box(rng.uniform(0.1, 2.0, 4), rng.uniform(0.1, 2.0, 4))
    for xi in rng.standard_normal((5, 4)):
        res = linprog(-xi, bounds=list(zip(-R.minus, R.plus)), method="highs")
        assert R.support(xi) == pytest.approx(-res.fun, rel=1e-12)
        assert xi @ R.support_point(xi) == pytest.approx(R.support(xi), rel=1e-12)


def test_an_ellipsoid_is_the_exact_index_in_scaled_axes():
    """u0 + λ diag(a) B ⊂ A  ⟺  diag(a)⁻¹u0 + λ B ⊂ diag(a)⁻¹A: λ is the exact index there."""
    rng = np.random.default_rng(7)
    B, lo, hi, u0 = random_case(rng, 3, 6)
    a = np.array([0.5, 2.0, 0.1])
    R = RequiredSet(("L", "M", "N"), "ellipsoid", a, a)
    lam = required_set_index(B, None, lo, hi, u0, R).value
    rho = fts.exact_index(B / a[:, None], np.zeros_like(B), lo, hi, u0 / a, rtol=0.0).value
    assert lam == pytest.approx(rho, rel=1e-9)


def test_outside_the_set_lambda_is_negative_and_continuous():
    rng = np.random.default_rng(3)
    B, lo, hi, u0 = random_case(rng, 3, 5)
    R = box([0.2, 0.3, 0.1], [0.4, 0.3, 0.2])
    # walk u0 out along a ray: λ decreases through 0 where u0 crosses the boundary
    d = rng.standard_normal(3)
    ts = np.linspace(0, 20, 401)
    lam = np.array([required_set_index(B, None, lo, hi, u0 + t * d, R).value for t in ts])
    inside = np.array([_in_zonotope(B, lo, hi, u0 + t * d) for t in ts])
    assert np.all((lam >= -1e-9) == inside) and not inside[-1]
    # Lipschitz in u0 with constant max_f 1/h_R(ξ_f) ≤ 1 / min(extent): no jump
    step = np.abs(np.diff(lam)) / (np.linalg.norm(d) * (ts[1] - ts[0]))
    assert step.max() <= 1.0 / min(R.minus.min(), R.plus.min()) + 1e-9


def _in_zonotope(B, lo, hi, x) -> bool:
    res = linprog(np.zeros(B.shape[1]), A_eq=B, b_eq=x, bounds=list(zip(lo, hi)), method="highs")
    return res.status == 0


# ------------------------------------------------------------------ nonlinear cases
def _hulls(Bl, Bnl, lo, hi):
    """Each branch zonotope as (A, b) with A x ≤ b, from scipy's hull of its vertices."""
    out = []
    for _, arms, blo, bhi in branch_sets(Bl, Bnl, lo, hi):
        m = arms.shape[1]
        corners = np.array(list(itertools.product(*[(blo[j], bhi[j]) for j in range(m)])))
        P = corners @ arms.T
        try:
            h = ConvexHull(P)
        except Exception:  # flat branch: no interior
            continue
        out.append((h.equations[:, :-1], -h.equations[:, -1]))
    return out


def _in_union(hulls, x, tol=1e-9) -> bool:
    return any(np.all(A @ x <= b + tol * (1 + np.abs(b))) for A, b in hulls)


def _ray_exit(hulls, u0, r, t_max, steps=400) -> float:
    """First exit of u0 + t r from the union: march, then bisect."""
    ts = np.linspace(0, t_max, steps)
    prev = 0.0
    for t in ts[1:]:
        if not _in_union(hulls, u0 + t * r):
            a, b = prev, t
            for _ in range(60):
                c = 0.5 * (a + b)
                a, b = (c, b) if _in_union(hulls, u0 + c * r) else (a, c)
            return a
        prev = t
    return t_max


@pytest.mark.parametrize("failure", ["none", "rho1:lock@+25deg", "zeta:lock@-25deg"])
def test_lambda_against_dense_ray_casting_on_the_hybrid(failure):
    veh = fts.load_vehicle("hybrid_fw_vtol")
    case = fts.FailureCase.parse(failure).check(veh)
    fs = case.failed_system(veh)
    R = required_set_from_mapping(
        {"template": "fixed_wing_cruise", "efforts": {"X": 1.0}},
        veh.authority_axes,
        mass=veh.mass,
        inertia=veh.inertia,
    )
    r = required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, R)
    hulls = _hulls(fs.Bl, fs.Bnl, fs.lower, fs.upper)
    if not _in_union(hulls, fs.u0):  # the locked rudder's yaw cannot be balanced: λ < 0
        assert r.value < 0 and not r.inside
        return
    rng = np.random.default_rng(11)
    P = rng.uniform(-R.minus, R.plus, size=(60, 4))
    P /= np.max(np.maximum(P / R.plus, -P / R.minus), axis=1)[:, None]
    dirs = np.vstack([R.vertices(), P, r.support_point])
    exits = np.array([_ray_exit(hulls, fs.u0, d, 3 * r.upper_bound + 1) for d in dirs])
    # every ray reaches at least λ (u0 + λR is attainable) ...
    assert exits.min() >= r.lower_bound * (1 - 1e-7)
    # ... the upper bound is no more than the rays found, and the binding direction exits at λ
    assert r.upper_bound <= exits.min() * (1 + 1e-6)
    if r.exact:
        assert exits[-1] == pytest.approx(r.value, rel=1e-6)


# ------------------------------------------------------------------ gradient
@pytest.mark.parametrize(
    "vehicle, failure", [("hexacopter_ppnnpn", "f1:loss"), ("hybrid_fw_vtol", "rho1:lock@+25deg")]
)
def test_gradient_against_central_differences(vehicle, failure):
    veh = fts.load_vehicle(vehicle)
    fs = fts.FailureCase.parse(failure).check(veh).failed_system(veh)
    R = box(np.full(4, 0.3), np.full(4, 0.5), axes=veh.authority_axes)
    arrays = [np.array(a, dtype=float) for a in (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)]
    g = required_set_gradient(*arrays, R)

    def lam(a):
        return required_set_index(*a, R, directions=0).value

    # the hybrid's mirror-image branches (one aileron's arm or the other's) tie: there λ is
    # differentiable in u0 and in the columns without even terms only, which are checked
    even = np.linalg.norm(arrays[1], axis=0) > 0
    checked = 0
    for k, name in enumerate(("Bl", "Bnl", "lower", "upper", "u0")):
        G = np.array(getattr(g, name), dtype=float)
        if name != "u0" and even.any():
            G[..., even] = np.nan
            if name == "Bnl":
                continue
        mag = np.nan_to_num(np.abs(G).ravel(), nan=-1.0)  # NaN: no derivative there
        flat = np.argsort(-mag)[:3]  # the largest entries, and one zero
        for idx in [*flat, int(np.argmin(np.where(mag < 0, np.inf, mag)))]:
            h = 1e-6 * max(1.0, abs(arrays[k].ravel()[idx]))
            up = [a.copy() for a in arrays]
            dn = [a.copy() for a in arrays]
            up[k].ravel()[idx] += h
            dn[k].ravel()[idx] -= h
            if np.any(up[2] > up[3]) or np.any(dn[2] > dn[3]) or np.isnan(G.ravel()[idx]):
                continue
            fd = (lam(up) - lam(dn)) / (2 * h)
            assert G.ravel()[idx] == pytest.approx(fd, rel=1e-5, abs=1e-6), (name, idx)
            checked += 1
    assert checked >= 15


# ------------------------------------------------------------------ unit invariance
def _in_cm(veh):
    """Moments in N·cm: the L, M, N rows of the model and u0 times 100."""
    f = np.array([100.0 if a in "LMN" else 1.0 for a in veh.authority_axes])
    return f


def test_lambda_verdicts_and_kmax_do_not_depend_on_the_moment_unit():
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    f = _in_cm(veh)
    Rc = R.rescaled(f)
    for failure in ("none", "au:loss", "bl:loss"):
        fs = fts.FailureCase.parse(failure).check(veh).failed_system(veh)
        m = (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
        mc = (fs.Bl * f[:, None], fs.Bnl * f[:, None], fs.lower, fs.upper, fs.u0 * f)
        a, b = required_set_index(*m, R), required_set_index(*mc, Rc)
        assert b.value == pytest.approx(a.value, rel=1e-9) and b.binding_axes == a.binding_axes
        with requiring(R):
            top_a = INDICES["required_set"].maximum(*m, k_cap=3.0)
        with requiring(Rc):
            top_b = INDICES["required_set"].maximum(*mc, k_cap=3.0)
        assert top_b.value == pytest.approx(top_a.value, rel=1e-9)
        assert (top_a.certified >= 1) == (top_b.certified >= 1)


def test_the_ball_indices_change_with_the_moment_unit_by_these_factors():
    """XACAI and the exact index measure a radius in mixed N / N·m: in N·cm the Y6's
    nominal ball is no longer bounded by the small yaw moments, and the radius grows."""
    veh = fts.load_vehicle("y6_coaxial")
    f = _in_cm(veh)
    m = (veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0)
    mc = (veh.Bl * f[:, None], veh.Bnl * f[:, None], veh.lower, veh.upper, veh.u0 * f)
    x, xc = fts.xacai(*m).value, fts.xacai(*mc).value
    e, ec = fts.exact_index(*m, rtol=0).value, fts.exact_index(*mc, rtol=0).value
    # in N·m the ball is stopped in yaw: the binding direction is almost pure N ...
    assert abs(fts.exact_index(*m, rtol=0).direction[3]) > 0.999
    # ... in N·cm thrust and yaw share it and the radius is more than 40 times larger
    assert abs(fts.exact_index(*mc, rtol=0).direction[0]) > 0.8
    assert xc / x > 40 and ec / e > 40
    assert xc / x == pytest.approx(ec / e, rel=1e-6)  # no even terms: XACAI is the exact index
    R = fts.load_scenario("y6_coaxial_hover").required_set_for(veh)
    assert required_set_index(*mc, R.rescaled(f)).value == pytest.approx(
        required_set_index(*m, R).value, rel=1e-9
    )


def test_sizing_is_the_same_in_n_cm(tmp_path):
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    res = {}
    for unit, scale in (("m", 1.0), ("cm", 100.0)):
        f = np.array([scale if a in "LMN" else 1.0 for a in veh.authority_axes])
        v = veh if scale == 1.0 else _vehicle_in(veh, f)
        with requiring(R.rescaled(f)):
            r = fts.size_case(
                v, "au:loss", alpha=1.0, rho_ref=1.0, index="required_set", mode="lexicographic"
            )
        assert r.ok, r.reason
        res[unit] = r
    assert res["cm"].K == pytest.approx(res["m"].K, rel=1e-6)
    assert res["cm"].authority == pytest.approx(res["m"].authority, rel=1e-9)


def _vehicle_in(veh, f):
    """``veh`` with its authority rows scaled by f (the unit of each axis divided by f)."""
    import dataclasses

    rows = [("XYZLMN".index(a)) for a in veh.authority_axes]
    F = np.ones(6)
    F[rows] = f
    effs = tuple(dataclasses.replace(e, derivatives=np.asarray(e.derivatives) * F) for e in veh.effectors)
    return dataclasses.replace(veh, effectors=effs, u0_full=veh.u0_full * F)


# ------------------------------------------------------------------ the Y6 case
@pytest.fixture(scope="module")
def y6_sizing():
    st = fts.load_scenario("y6_coaxial_hover")
    return st, fts.size(st)


def test_y6_sized_to_20_percent_thrust_headroom_after_any_rotor_loss(y6_sizing):
    st, res = y6_sizing
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    W = veh.mass * veh.flight.g
    assert R.minus[0] == pytest.approx(0.2 * W, rel=1e-12)  # −Z: up-thrust headroom
    results = res.cases[0].results
    assert len(results) == 6 and all(r.ok for r in results)
    for r in results:
        failed = r.failure.failed_system(veh)
        lost = next(n for n in veh.names if n not in failed.names)
        partner = lost[0] + ("l" if lost[1] == "u" else "u")
        j = veh.index(partner)
        K = r.K[j]
        thrust = K * r.delta0[j]  # the partner's trim thrust on the resized rotor
        capacity = K * veh.upper[j]
        # the headroom is really there: the trim uses at most 1/1.2 of the partner's thrust
        assert thrust <= capacity / 1.2 * (1 + 1e-9)
        # and moment balance makes the partner carry its arm's third of the weight
        assert thrust == pytest.approx(W / 3, rel=1e-4)
        # the resized vehicle meets the set (λ ≥ 1) and λ binds: no more sizing than needed
        live = failed.live
        lam = required_set_index(
            failed.Bl * r.K[live], failed.Bnl * r.K[live], failed.lower, failed.upper, failed.u0, R
        )
        assert lam.value >= 1 - 1e-6 and lam.value == pytest.approx(1.0, rel=1e-6)
        assert lam.binding_axes[0] == "Z-"  # the thrust headroom binds first
        # the up-thrust alone: the attainable increment along −Z is at least 0.2 W
        margins = axis_margins(
            failed.Bl * r.K[live], failed.Bnl * r.K[live], failed.lower, failed.upper, failed.u0, R
        )
        up = next(a for a in margins if a.axis == "Z" and a.side == "-")
        assert up.available >= 0.2 * W * (1 - 1e-9)
        assert K > 1.2 - 1e-9  # 20 % more thrust from the partner alone
    # the ball requirement of the issue accepted the loss at K ≈ 1.0057 (about 98 % throttle)


def test_the_paper_requirement_leaves_the_y6_partner_near_full_throttle():
    """α ρ_ref with a ball index (ρ_ref = the nominal XACAI, α = 1/4 ... 1) asks almost nothing of
    the thrust axis: the partner's throttle after the loss, sized so, is above 95 %."""
    veh = fts.load_vehicle("y6_coaxial")
    rho = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value
    r = fts.size_case(veh, "au:loss", alpha=0.25, rho_ref=rho, index="xacai", mode="lexicographic")
    j = veh.index("al")
    assert r.ok and r.delta0[j] / veh.upper[j] > 0.95


# ------------------------------------------------------------------ input errors
@pytest.mark.parametrize(
    "section, field, text",
    [
        ({"efforts": {"Z": 0.0, "L": 1, "M": 1, "N": 1}}, "required_set.efforts.Z", "must be > 0"),
        (
            {"efforts": {"Z": {"minus": -1.0, "plus": 2.0}, "L": 1, "M": 1, "N": 1}},
            "required_set.efforts.Z",
            "minus extent must be > 0",
        ),
        (
            {"efforts": {"X": 1.0, "Z": 1, "L": 1, "M": 1, "N": 1}},
            "required_set.efforts.X",
            "not among the vehicle's authority axes",
        ),
        (
            {"template": None, "efforts": {"Z": 1, "L": 1, "M": 1}},
            "required_set",
            "no extent for authority axis N",
        ),
        ({"efforts": {"Q": 1.0}}, "required_set.efforts.Q", "unknown axis"),
        (
            {"shape": "ellipsoid", "efforts": {"Z": {"minus": 1, "plus": 2}, "L": 1, "M": 1, "N": 1}},
            "required_set",
            "symmetric",
        ),
    ],
)
def test_bad_required_sets_are_one_line_errors_naming_file_and_field(tmp_path, section, field, text):
    with pytest.raises(fts.InputError) as exc:
        scenario_with(tmp_path, "y6_coaxial_hover", required_set=section)
    msg = str(exc.value)
    assert "\n" not in msg and "y6_coaxial_hover.yaml" in msg and exc.value.field == field and text in msg


def test_accelerations_without_inertia_name_the_field():
    with pytest.raises(fts.InputError) as exc:
        required_set_from_mapping(
            {"accelerations": {"L": 2.0}, "efforts": {"Z": 1.0}}, ("Z", "L"), source="req.yaml"
        )
    assert exc.value.field == "required_set.accelerations.L" and "needs the vehicle's inertia" in str(
        exc.value
    )
    assert "req.yaml" in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(fts.InputError, match="needs the vehicle's mass"):
        required_set_from_mapping({"accelerations": {"Z": 2.0}}, ("Z",))


def test_accelerations_convert_with_mass_and_principal_inertia():
    veh = fts.load_vehicle("y6_coaxial")
    R = required_set_from_mapping(
        {"accelerations": {"Z": {"minus": 3.0, "plus": 1.0}, "L": 2.0, "M": 2.0, "N": 0.5}},
        veh.authority_axes,
        mass=veh.mass,
        inertia=veh.inertia,
    )
    assert R.minus.tolist() == pytest.approx([3.0 * 3.0, 2 * 0.075, 2 * 0.075, 0.5 * 0.13], rel=1e-12)
    assert R.plus[0] == pytest.approx(3.0, rel=1e-12) and R.units == ("N", "N·m", "N·m", "N·m")


def test_the_index_without_a_required_set_says_what_to_do():
    veh = fts.load_vehicle("y6_coaxial")
    with pytest.raises(fts.InputError, match="needs a required set") as exc:
        INDICES["required_set"].value(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0)
    assert exc.value.field == "required_set"


def test_the_record():
    rec = fts.get_index("required_set")
    assert rec.continuous and rec.verifies_lower_bound and rec.has("maximum") and rec.has("gradient")
    assert rec.has("bounds") and rec.reference == 1.0
    assert fts.reference_index(None, None, "required_set") == 1.0  # the set states the requirement


def test_the_union_certificate_refuses_a_scale_a_ray_leaves_at():
    """The box-split certificate (an ellipsoid's lower bound): accepted 0.1 % below λ's lower
    bound, refused just above a ray's exit (a planted violation: u0 + λR then holds a point
    outside the set). A box R's bound is certified by subtracting the branches
    (tests/test_required_set_bracket.py)."""
    from ftsizing.controllability.indices.required_set import branch_halfspaces, covers_union, first_exits

    veh = fts.load_vehicle("hybrid_fw_vtol")
    R = box(np.full(4, 0.3), np.full(4, 0.5), axes=veh.authority_axes)
    m = (veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0)
    r = required_set_index(*m, R)
    branches = branch_halfspaces(*m[:4])
    assert len(branches) > 1 and r.upper_bound > r.lower_bound > 0
    assert covers_union(branches, veh.u0, R, r.lower_bound * (1 - 1e-3), 1e-12)
    t = first_exits(branches, veh.u0, r.support_point[None, :], 1e-12)[0]
    assert t >= r.lower_bound and not covers_union(branches, veh.u0, R, t * 1.001, 1e-12)
