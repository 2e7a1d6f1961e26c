"""The constraint form: exact-index margins, KS, counts, analytic derivatives, trade."""

import numpy as np
import openmdao.api as om
import pytest
import yaml

from conftest import few_case_setup
from ftsizing.controllability.exact_index import exact_index, exact_index_gradient
from ftsizing.mdao import load_setup
from ftsizing.mdao._base import vehicle_from_arrays
from ftsizing.mdao.boxes.constraints import (
    CONSTRAINED,
    INDEX,
    KS,
    MARGIN,
    REFERENCE,
    RELATIVE,
    TOLERATED,
    FaultToleranceConstraints,
)
from ftsizing.mdao.disciplines.margins import case_index_gradient
from ftsizing.mdao.drivers.optimisation import design_problem
from ftsizing.mdao.groups.fault_tolerant_design import FaultTolerantDesign
from ftsizing.mdao.variables import BL, BNL, LOWER, MTOW, U0, UPPER


def _design_variables() -> dict:
    """The shipped trade's design variables (paper_case_study's mdao.optimisation): name -> bounds."""
    spec = load_setup("paper_case_study").study.mdao.optimisation
    return {d.name: (d.lower, d.upper) for d in spec.design_variables}


FEW = ["rho1:lock@+25deg", "rho1:lock@-25deg, tau2:loss", "eta1:lock@+25deg, eta2:lock@+25deg"]


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """paper_case_study with five failure cases (fast enough for check_partials)."""
    return few_case_setup(tmp_path_factory, FEW)


def _asymmetric(veh, seed=0, scale=1e-3):
    """The vehicle's matrices with a small random asymmetry (no ties between facets).

    Structural zeros stay zero: at a zero generator component the index has a kink
    (±ε widens the set on either side), so derivatives are compared on the other
    entries only (:func:`_away_from_kinks`). Filling them would also lose the parallel
    generators the exact index merges, and its search grows by orders of magnitude.
    """
    rng = np.random.default_rng(seed)
    return (
        veh.Bl_full * (1 + scale * rng.standard_normal(veh.Bl_full.shape)),
        veh.Bnl_full * (1 + scale * rng.standard_normal(veh.Bnl_full.shape)),
    )


def _limits(veh, seed=5, scale=1e-3):
    """Limits moved off their symmetric ±25°: a V column's two arms then no longer tie."""
    rng = np.random.default_rng(seed)
    return (
        veh.lower * (1 + scale * rng.standard_normal(veh.m)),
        veh.upper * (1 + scale * rng.standard_normal(veh.m)),
    )


def _away_from_kinks(A, B, x):
    """A, B restricted to the entries of x that are not structural zeros."""
    keep = np.asarray(x).ravel() != 0
    return np.asarray(A).reshape(-1, keep.size)[:, keep], np.asarray(B).reshape(-1, keep.size)[:, keep]


def _fd(fun, x, h=1e-6):
    g = np.zeros_like(x)
    for idx in np.ndindex(x.shape):
        a, b = x.copy(), x.copy()
        step = h * max(1.0, abs(x[idx]))
        a[idx] += step
        b[idx] -= step
        g[idx] = (fun(a) - fun(b)) / (2 * step)
    return g


def test_exact_index_gradient_matches_finite_differences_on_a_random_model():
    rng = np.random.default_rng(3)
    Bl = rng.standard_normal((3, 5))
    Bnl = np.zeros((3, 5))
    Bnl[0, :2] = -np.abs(rng.standard_normal(2))
    lo, hi, u0 = -np.ones(5), np.ones(5), 0.1 * rng.standard_normal(3)
    g = exact_index_gradient(Bl, Bnl, lo, hi, u0)
    assert g.value > 0

    def val(**kw):
        return exact_index(**{"Bl": Bl, "Bnl": Bnl, "lower": lo, "upper": hi, "u0": u0, **kw}, rtol=0.0).value

    np.testing.assert_allclose(g.Bl, _fd(lambda x: val(Bl=x), Bl), atol=1e-6)
    np.testing.assert_allclose(g.u0, _fd(lambda x: val(u0=x), u0), atol=1e-6)
    np.testing.assert_allclose(g.upper, _fd(lambda x: val(upper=x), hi), atol=1e-6)
    mask = Bnl != 0
    np.testing.assert_allclose(g.Bnl[mask], _fd(lambda x: val(Bnl=x), Bnl)[mask], atol=1e-6)


def test_case_gradient_on_the_full_model_matches_finite_differences(small):
    """Chain rule through H, the locks' u0' (eq 16) and the linear/even pattern."""
    veh = small.vehicle
    Bl0, Bnl0 = _asymmetric(veh)
    for case in small.cases:

        def value(Bl=Bl0, Bnl=Bnl0, u0=veh.u0_full, case=case):
            return case_index_gradient(
                vehicle_from_arrays(veh, Bl, Bnl, veh.lower, veh.upper, u0), case
            ).value

        g = case_index_gradient(vehicle_from_arrays(veh, Bl0, Bnl0, veh.lower, veh.upper, veh.u0_full), case)
        np.testing.assert_allclose(
            *_away_from_kinks(g.Bl, _fd(lambda x: value(Bl=x), Bl0), Bl0), atol=2e-6, err_msg=str(case)
        )
        np.testing.assert_allclose(
            *_away_from_kinks(g.Bnl, _fd(lambda x: value(Bnl=x), Bnl0), Bnl0), atol=2e-6, err_msg=str(case)
        )
        np.testing.assert_allclose(
            g.u0, _fd(lambda x: value(u0=x), veh.u0_full), atol=2e-6, err_msg=str(case)
        )


def test_exact_index_reports_the_facet_when_the_first_ray_binds(small):
    """At this asymmetric point the search finds nothing nearer than the first ray's exit."""
    Bl, Bnl = _asymmetric(small.vehicle)
    v = vehicle_from_arrays(
        small.vehicle, Bl, Bnl, small.vehicle.lower, small.vehicle.upper, small.vehicle.u0_full
    )
    fs = small.cases[0].failed_system(v)
    r = exact_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, rtol=0.0)
    assert len(r.facets) == 1 and r.facets[0].mu == pytest.approx(r.value)
    np.testing.assert_allclose(r.facets[0].normal, r.direction, atol=1e-9)


def _hand_ks_min(r, k):
    """KS lower bound of min(r) (Martins and Poon 2005, eq 4), written out."""
    r = np.asarray(r, dtype=float)
    return r.min() - np.log(np.sum(np.exp(-k * (r - r.min())))) / k


def _ks_comp(r, k, **options):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ks", om.KSComp(width=r.size, rho=k, **options))
    prob.setup()
    prob.set_val("ks.g", r)
    prob.run_model()
    return float(prob.get_val("ks.KS").ravel()[0])


def test_om_kscomp_with_minimum_is_the_ks_lower_bound_of_the_minimum():
    r = np.array([0.3, 0.05, 0.2, 0.051])
    for k in (10.0, 100.0, 1000.0):
        ks = _ks_comp(r, k, minimum=True)
        assert ks == pytest.approx(_hand_ks_min(r, k), rel=1e-14, abs=1e-15)
        assert r.min() - np.log(r.size) / k <= ks <= r.min()
        # lower_flag instead aggregates max(-r): the same number with the other sign
        assert _ks_comp(r, k, lower_flag=True) == pytest.approx(-ks, rel=1e-14, abs=1e-15)


def _constraints_problem(su, **options):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", FaultToleranceConstraints(setup=su, **options), promotes=["*"])
    prob.setup()
    Bl, Bnl = _asymmetric(su.vehicle)
    prob.set_val(BL, Bl)
    prob.set_val(BNL, Bnl)
    prob.set_val(U0, su.vehicle.u0_full)
    prob.run_model()  # the set-up point (pattern checked), then off the symmetric limits
    lo, hi = _limits(su.vehicle)
    prob.set_val(LOWER, lo)
    prob.set_val(UPPER, hi)
    prob.run_model()
    return prob


def _worst_rel(data, prob=None):
    """‖J_fd − J_analytic‖ / ‖J_fd‖ per (component, of, wrt) (absolute where J_fd = 0).

    With ``prob``, the columns of B_l / B_nl at structural zeros (kinks) are left out.
    """
    worst = {}
    for comp, d in data.items():
        for key, v in d.items():
            if "J_fwd" not in v:  # undeclared: NominalEffort's δ0 (local name), which carries no derivatives
                assert key[0] == "delta0", key
                continue
            J_fd, J_an = np.asarray(v["J_fd"]), np.asarray(v["J_fwd"])
            if prob is not None and key[1] in (BL, BNL):
                J_fd, J_an = _away_from_kinks(J_fd, J_an, prob.get_val(key[1]))
            diff = np.linalg.norm(J_fd - J_an)
            ref = np.linalg.norm(J_fd)
            worst[(comp, *key)] = diff / ref if ref > 1e-12 else diff
    return worst


@pytest.mark.parametrize("reference", ["design", pytest.param("input", marks=pytest.mark.slow)])
def test_constraints_outputs_and_check_partials(small, reference):
    prob = _constraints_problem(small, reference=reference, cases="all")
    index, margin = prob.get_val(INDEX), prob.get_val(MARGIN)
    rho = prob.get_val(REFERENCE)[0]
    np.testing.assert_allclose(margin, index - small.alpha * rho, rtol=1e-12)
    assert prob.get_val(TOLERATED)[0] == np.sum(margin >= 0)
    assert prob.get_val(KS).ravel()[0] <= margin.min() / rho
    np.testing.assert_allclose(prob.get_val(RELATIVE), margin / rho, rtol=1e-12)
    assert prob.get_val(KS).ravel()[0] == pytest.approx(_hand_ks_min(margin / rho, 100.0), rel=1e-12)
    # cross-check: the index of each case is the plain exact index of its failed system
    v = vehicle_from_arrays(
        small.vehicle,
        prob.get_val(BL),
        prob.get_val(BNL),
        prob.get_val(LOWER),
        prob.get_val(UPPER),
        prob.get_val(U0),
    )
    for j, case in enumerate(small.cases):
        fs = case.failed_system(v)
        assert index[j] == pytest.approx(
            exact_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0).value, rel=1e-6
        )
    # check_partials would step every entry of B, the structural zeros too (kinks, and a
    # search 10^3 times longer there): the same comparison, central differences on the
    # other entries, against the box's analytic partials (compute_totals of a lone box)
    outs = [INDEX, MARGIN, RELATIVE, KS] + ([REFERENCE] if reference == "design" else [])
    wrts = [BL, BNL, LOWER, UPPER, U0] + ([REFERENCE] if reference == "input" else [])
    _check_box(prob, outs, wrts)


def _check_box(prob, outs, wrts):
    """Analytic partials of a lone box (its compute_totals) against central differences.

    check_partials would step every entry of B, the structural zeros too (kinks, and an
    exact-index search 10^3 times longer there); this steps the other entries only.
    """
    J = prob.compute_totals(of=outs, wrt=wrts)
    for wrt in wrts:
        x0 = np.asarray(prob.get_val(wrt), dtype=float).copy()
        for idx in np.ndindex(x0.shape):
            if wrt in (BL, BNL) and x0[idx] == 0:
                continue
            h = 1e-7 * max(1.0, abs(x0[idx]))
            vals = []
            for sgn in (1, -1):
                x = x0.copy()
                x[idx] += sgn * h
                prob.set_val(wrt, x)
                prob.run_model()
                vals.append({o: np.asarray(prob.get_val(o)).ravel().copy() for o in outs})
            prob.set_val(wrt, x0)
            col = np.ravel_multi_index(idx, x0.shape)
            for o in outs:
                fd = (vals[0][o] - vals[1][o]) / (2 * h)
                an = np.asarray(J[o, wrt])[:, col]
                assert np.allclose(an, fd, rtol=1e-5, atol=1e-5 * max(1.0, np.abs(fd).max())), (
                    o,
                    wrt,
                    idx,
                    an,
                    fd,
                )
    prob.run_model()


def test_xacai_box_partials_by_the_binding_facet(small):
    """XACAIPerFailure: ρ_ref, α ρ_ref and the as-sized XACAI, away from parallel columns."""
    from ftsizing.mdao.boxes.xacai import AS_SIZED, REQUIRED, XACAIPerFailure
    from ftsizing.mdao.variables import RHO_REF

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("x", XACAIPerFailure(setup=small), promotes=["*"])
    prob.setup()
    Bl, Bnl = _asymmetric(small.vehicle)
    prob.set_val(BL, Bl)
    prob.set_val(BNL, Bnl)
    prob.set_val(U0, small.vehicle.u0_full)
    prob.run_model()
    _check_box(prob, [RHO_REF, REQUIRED, AS_SIZED], [BL, BNL, U0])
    lo, hi = _limits(small.vehicle)
    prob.set_val(LOWER, lo)
    prob.set_val(UPPER, hi)
    prob.run_model()
    _check_box(prob, [RHO_REF, REQUIRED, AS_SIZED], [LOWER, UPPER])


def test_screening_keeps_the_cases_resizing_can_hold(small):
    prob = _constraints_problem(small)
    C = prob.get_val(CONSTRAINED)
    # both elevators locked: the hybrid's VTOL rotors can hold it when resized (Table 4)
    assert C.tolist() == [1.0] * len(FEW)
    assert prob.get_val(TOLERATED)[0] < len(FEW)  # at K = 1 the double elevator lock fails


def test_every_box_of_the_design_group_has_exact_partials(small):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("d", FaultTolerantDesign(setup=small, reference="input"), promotes=["*"])
    prob.setup()
    prob.set_val("data:geometry:vtol:rotor:x_arm", 0.47)
    prob.set_val("data:propulsion:vtol:thrust_to_weight", 1.9)
    prob.run_model()
    # the constraints box has its own check (test_constraints_outputs_and_check_partials)
    data = prob.check_partials(
        out_stream=None,
        method="fd",
        step=1e-7,
        form="central",
        step_calc="rel_element",
        excludes=["*constraints*"],
    )
    assert {
        "d.loop.initial_sizing",
        "d.loop.effectiveness",
        "d.loop.arms",
        "d.loop.mass",
        "d.loop.trade",
        "d.loop.mtow",
        "d.loop.nominal",
    } <= set(data)
    bad = {k: e for k, e in _worst_rel(data).items() if e > 1e-5}
    assert not bad, bad
    totals = prob.check_totals(
        of=[MTOW, KS], wrt=list(_design_variables()), out_stream=None, step=1e-6, form="central"
    )
    for key, v in totals.items():
        err = v["rel error"].forward if v["rel error"].forward is not None else v["rel error"].reverse
        assert err <= 1e-5, key


def test_mtow_as_an_input_leaves_the_mass_loop_to_the_host(small):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("d", FaultTolerantDesign(setup=small, mtow="input"), promotes=["*"])
    prob.setup()
    prob.set_val(MTOW, 2.5)
    prob.run_model()
    assert prob.get_val(MTOW)[0] == 2.5
    outputs = prob.model.list_outputs(out_stream=None, prom_name=True, return_format="dict")
    assert "data:weight:mtow_ftsizing" in {m["prom_name"] for m in outputs.values()}
    u0_heavy = prob.get_val(U0)[0]
    prob.set_val(MTOW, 2.0)
    prob.run_model()
    assert prob.get_val(U0)[0] < u0_heavy  # induced drag follows the host's MTOW


@pytest.mark.slow
def test_the_shipped_trade_has_an_interior_optimum():
    prob = design_problem(load_setup("paper_case_study"), "SLSQP")
    prob.run_driver()
    assert prob.driver.result.success
    assert prob.get_val(KS)[0] >= -1e-6
    for name, (lo, hi) in _design_variables().items():
        v = prob.get_val(name)[0]
        assert lo + 0.02 * (hi - lo) < v < hi - 0.02 * (hi - lo), name


def test_kmax_partials_are_the_driving_cases(small):
    from ftsizing.mdao import KmaxAggregation
    from ftsizing.mdao.variables import K_CASES, SOLVED

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("k", KmaxAggregation(setup=small), promotes=["*"])
    prob.setup()
    rng = np.random.default_rng(0)
    prob.set_val(K_CASES, 1 + rng.random((small.p, small.layout.m)))
    prob.set_val(SOLVED, np.array([1.0, 0.0, 1.0]))
    prob.run_model()
    data = prob.check_partials(out_stream=None, method="fd", step=1e-7, form="central")
    assert max(_worst_rel(data).values()) <= 1e-6


def test_shipped_configuration_is_the_python_problem():
    import importlib.resources as ir

    text = (ir.files("ftsizing.plugin.configurations") / "fault_tolerant_design_optim.yaml").read_text()
    conf = yaml.safe_load(text)
    dvs = {d["name"]: (d["lower"], d["upper"]) for d in conf["optimization"]["design_variables"]}
    assert dvs == _design_variables()
    assert conf["optimization"]["constraints"] == [{"name": KS, "lower": 0.0}]
    assert conf["optimization"]["objective"][0]["name"] == MTOW
    assert conf["model"]["design"]["id"] == "ftsizing.fault_tolerant_design"
    assert "SLSQP" in conf["driver"]


def test_required_ratio_is_the_smallest_factor_that_holds(small):
    """Bisection on a monotone index: at k the case holds, just below it does not."""
    from ftsizing.mdao.boxes.required_ratios import RequiredRatios, _index, required_factor

    veh = small.vehicle
    vtol = next(f for f in small.layout.groups if f.name == "vtol_rotor")
    case = small.cases[0]  # rho1:lock@+25deg: its roll margin grows with the VTOL rotors
    k1 = np.ones(veh.m)
    target = _index(veh, case, k1) + 0.05
    k, met = required_factor(veh, [case], vtol.columns, target, k_cap=small.k_cap)
    assert met and 1.0 < k < small.k_cap

    def at(s):
        K = np.ones(veh.m)
        K[list(vtol.columns)] = s
        return _index(veh, case, K)

    assert at(k) >= target > at(k * (1 - 1e-4))
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("r", RequiredRatios(setup=small), promotes=["*"])
    prob.setup()
    prob.set_val(BL, veh.Bl_full)
    prob.set_val(BNL, veh.Bnl_full)
    prob.set_val(U0, veh.u0_full)
    prob.run_model()
    for f in small.layout.groups:  # within k_cap of the current ratio, flagged when not met
        r = prob.get_val(f"data:fault_tolerance:required_ratio:{f.name}")[0]
        assert prob.get_val(f.ratio_name)[0] <= r <= small.k_cap * prob.get_val(f.ratio_name)[0]
