"""Sizing allocation (eq 52), K_max (eq 53) and the paper_sizing study (sizing paper §VII.C).

Everything asserted is computed from the models; the paper's statements in prose
are the expectations. Where the honest computation differs from the prose, the
test asserts what is true and says so.
"""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ftsizing as fts
import ftsizing.sizing.cut_pool as sizing_cut_pool
from ftsizing.sizing import size_case, size_case_multistart
from ftsizing.sizing.problem import EQ_TOL

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import random_vehicle

VTOL = ("tau1", "tau2", "tau3", "tau4")
TABLE6 = (
    "rho1:lock@+25deg, rho2:lock@-25deg",
    "eta1:lock@+25deg, eta2:lock@+25deg",
    "rho1:lock@-25deg, tau2:loss",
)


@pytest.fixture(scope="module")
def study():
    return fts.load_scenario("paper_sizing")


@pytest.fixture(scope="module")
def result(study):
    return fts.size(study)


def _all_cases(result):
    yield from result.cases
    for cases in result.comparison.values():
        yield from cases


def _kmax(result, number, index=None):
    return result.case(number, index).kmax


def _scenario_max(case, name, select):
    return max(r.K_dict[name] for r in case.results if select(r.failure))


def _is_pair(*names):
    return lambda f: sorted(f.effectors) == sorted(names)


# ------------------------------------------------------------------ the scenario
def test_paper_sizing_enumerates_66_and_sizes_the_48_controllable(result):
    assert len(result.screened) == 66  # 10 single + 40 double surface locks + 16 aileron/rotor
    excluded = [s["failure"] for s in result.screened if not s["controllable"]]
    # every scenario with a locked rudder is uncontrollable (Table 4), nothing else is
    assert len(excluded) == 18 and all("zeta" in f for f in excluded)
    assert len(result.controllable) == 48
    assert [c.alpha for c in result.cases] == [1.0, 0.75, 0.5, 0.25]
    assert result.rho_ref == pytest.approx(1.7653, abs=5e-5)  # Table 5: 1.76


def test_every_scenario_meets_its_requirement_and_bounds(result, study):
    veh = study.vehicle
    for case in _all_cases(result):
        assert len(case.results) == 48
        for r in case.results:
            assert r.status == "optimal", (str(r.failure), r.reason)
            assert r.authority >= case.required - 1e-9
            assert r.residual <= EQ_TOL
            assert np.all(r.K >= 1.0)
            frozen = r.failure.frozen(veh)
            assert np.all(r.K[frozen] == 1.0)
            assert np.all(r.delta0 >= veh.lower - 1e-12) and np.all(r.delta0 <= veh.upper + 1e-12)


def test_results_recomputed_independently_from_the_vehicle(result, study):
    """XACAI on B_f H K and the equilibrium, rebuilt from the Vehicle, not from the solver."""
    veh = study.vehicle
    for r in result.case(1).results:
        case = r.failure
        live = case.live(veh)
        locked = np.array([f.mode == "lock" for f in case.failures])
        lock_names = [f.effector for f, is_lock in zip(case.failures, locked) if is_lock]
        for f in case.failures:
            if f.mode == "lock":
                assert r.delta0_dict[f.effector] == f.position
            else:
                assert r.delta0_dict[f.effector] == 0.0
        resized = veh.scaled(r.K)
        u_live = resized.effort(np.where(live, r.delta0, 0.0))
        u_lock = veh.effort(np.where(np.isin(veh.names, lock_names), r.delta0, 0.0))
        assert np.linalg.norm(u_live + u_lock - veh.u0) == pytest.approx(r.residual, abs=1e-12)
        x = fts.xacai(
            resized.Bl[:, live], resized.Bnl[:, live], veh.lower[live], veh.upper[live], case.u0_prime(veh)
        ).value
        assert x == pytest.approx(r.xacai, abs=1e-12)
        assert x >= result.rho_ref - 1e-9


# ------------------------------------------------------- the paper's statements
def test_both_ailerons_jammed_drive_the_vtol_rotors(result):
    """'The simultaneous jamming of both ailerons is the most critical failure for the VTOL
    rotors sizing, although ... both elevators results in sizing factors only slightly lower.'

    True for cases 1-3. In case 4 (α = 0.25) the order flips: both elevators need slightly
    more (1.556 vs 1.530) — the computation says so, and this test asserts it.
    """
    for number in (1, 2, 3, 4):
        case = result.case(number)
        ail = max(_scenario_max(case, t, _is_pair("rho1", "rho2")) for t in VTOL)
        ele = max(_scenario_max(case, t, _is_pair("eta1", "eta2")) for t in VTOL)
        assert 0.9 < ele / ail < 1.05
        drivers = {case.kmax_driver[t] for t in VTOL}
        if number <= 3:
            assert ele < ail
            assert all(sorted(fts.FailureCase.parse(d).effectors) == ["rho1", "rho2"] for d in drivers)
        else:
            assert ele > ail
            assert all(sorted(fts.FailureCase.parse(d).effectors) == ["eta1", "eta2"] for d in drivers)


def test_rudder_driven_by_aileron_and_vtol_rotor_failure_in_cases_1_and_2(result):
    for number in (1, 2):
        case = result.case(number)
        assert case.kmax["zeta"] > 1.01
        driver = fts.FailureCase.parse(case.kmax_driver["zeta"])
        modes = sorted((f.effector[:3], f.mode) for f in driver.failures)
        assert modes[0][1] == "lock" and modes[0][0] == "rho" and modes[1] == ("tau", "loss")
    assert result.case(1).kmax["zeta"] > result.case(2).kmax["zeta"]


def test_single_failures_need_no_significant_oversizing_but_a_small_rudder_one(result):
    for number in (1, 2, 3, 4):
        singles = [r for r in result.case(number).results if len(r.failure) == 1]
        assert len(singles) == 8
        top = np.max([r.K for r in singles], axis=0)
        others = np.delete(top, result.names.index("zeta"))
        assert np.all(others < 1.01)
        if number == 1:
            assert 1.005 < top[result.names.index("zeta")] < 1.10
        else:
            assert top[result.names.index("zeta")] < 1.01


def test_surfaces_other_than_the_rudder_stay_at_one(result):
    for case in _all_cases(result):
        for name in ("rho1", "rho2", "eta1", "eta2", "tau_p"):
            assert case.kmax[name] == pytest.approx(1.0, abs=1e-3)


def test_kmax_decreases_from_case_1_to_case_4(result):
    for index in (None, "acai"):
        K = np.array([[_kmax(result, n, index)[e] for e in result.names] for n in (1, 2, 3, 4)])
        assert np.all(np.diff(K, axis=0) <= 1e-9)
        vtol = [result.names.index(t) for t in VTOL]
        assert np.all(np.diff(K[:, vtol], axis=0) < -0.05)


def test_acai_misses_the_rudder_but_not_the_vtol_rotors(result):
    """Fig. 5: 'The ACAI approach, which neglects drag forces, fails to recognize the need for
    oversizing the rudder'; 'the sizing of the VTOL rotors remains unchanged'."""
    x, a = result.case(1), result.case(1, "acai")
    assert x.kmax["zeta"] > 1.2
    assert a.kmax["zeta"] < 1.01
    for t in VTOL:
        assert a.kmax[t] == pytest.approx(x.kmax[t], rel=0.03)
    # the ACAI design falls short of the XACAI requirement in the rudder's scenario
    r = next(r for r in a.results if str(r.failure) == x.kmax_driver["zeta"])
    assert r.xacai < result.rho_ref - 0.05


# ------------------------------------------------------------- exact vs baseline
@pytest.mark.parametrize("failure", TABLE6[1:])
def test_exact_never_worse_than_multistart_on_paper_scenarios(hybrid, rho_ref, failure):
    for alpha in (1.0, 0.25):
        exact = size_case(hybrid, failure, alpha=alpha, rho_ref=rho_ref)
        base = size_case_multistart(hybrid, failure, alpha=alpha, rho_ref=rho_ref, starts=2)
        assert base.ok
        assert exact.objective <= base.objective * (1 + 1e-9) + 1e-15
        assert base.xacai >= alpha * rho_ref - 1e-6


@pytest.mark.slow
def test_exact_never_worse_than_multistart_on_every_scenario(result, study):
    for case in result.cases:
        for r in case.results:
            base = size_case_multistart(
                study.vehicle, r.failure, alpha=case.alpha, rho_ref=result.rho_ref, starts=4
            )
            if base.ok:
                assert r.objective <= base.objective * (1 + 1e-9) + 1e-15


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), alpha=st.sampled_from([0.25, 0.5, 1.0]))
def test_exact_never_worse_than_multistart_on_random_vehicles(seed, alpha):
    rng = np.random.default_rng(seed)
    veh = random_vehicle(rng, 3, 2)
    rho = abs(rng.normal()) + 0.1
    case = fts.FailureCase.parse("e0:lock@+0.3")
    exact = size_case(veh, case, alpha=alpha, rho_ref=rho, k_caps=4.0)
    base = size_case_multistart(veh, case, alpha=alpha, rho_ref=rho, k_caps=4.0, starts=3, seed=seed)
    if base.ok:
        assert exact.ok
        assert exact.objective <= base.objective * (1 + 1e-7) + 1e-12
    if exact.ok:
        assert exact.authority >= alpha * rho - 1e-9
        assert np.all(exact.K <= 4.0) and np.all(exact.K >= 1.0)


# ------------------------------------------------------------------ exactness
def test_cutting_planes_alone_reach_the_same_optimum(hybrid, rho_ref, monkeypatch):
    """Without the fixed breakpoint cuts, the exact degenerate check + cuts must converge to it."""
    seeded = {f: size_case(hybrid, f, alpha=1.0, rho_ref=rho_ref) for f in TABLE6}
    assert all(r.cuts == 0 for r in seeded.values())
    empty = (np.zeros((0, 4)), np.zeros(0, dtype=int))
    monkeypatch.setattr(sizing_cut_pool, "_breakpoint_directions", lambda b: empty)
    for f, ref in seeded.items():
        r = size_case(hybrid, f, alpha=1.0, rho_ref=rho_ref)
        assert r.status == "optimal"
        assert r.objective == pytest.approx(ref.objective, rel=1e-7, abs=1e-12)
        np.testing.assert_allclose(r.K, ref.K, atol=1e-6)
    assert any(size_case(hybrid, f, alpha=1.0, rho_ref=rho_ref).cuts > 0 for f in TABLE6)


def test_lexicographic_mode_matches_weighted_sizing_with_smaller_residual(hybrid, rho_ref):
    for f in TABLE6:
        w = size_case(hybrid, f, alpha=1.0, rho_ref=rho_ref)
        lx = size_case(hybrid, f, alpha=1.0, rho_ref=rho_ref, mode="lexicographic")
        assert lx.status == "optimal" and lx.mode == "lexicographic"
        assert lx.terms["allocation"] <= w.terms["allocation"] + 1e-15
        assert lx.terms["sizing"] <= w.terms["sizing"] + 1e-9
        np.testing.assert_allclose(lx.K, w.K, atol=1e-4)


def test_table6_scenarios_active_constraints(hybrid, rho_ref):
    both = size_case(hybrid, TABLE6[0], alpha=1.0, rho_ref=rho_ref)
    assert any(a.startswith("authority:") for a in both.active)
    assert both.xacai == pytest.approx(rho_ref, abs=1e-9)  # the requirement binds
    # the locked ailerons demand a positive roll: the rotors on the +L side are the resized ones
    plus_roll = [t for t in VTOL if hybrid.effector(t).derivatives[3] > 0]
    assert all(both.K_dict[t] > 1.5 for t in plus_roll)


def test_infeasible_is_a_status_with_its_reason(hybrid, rho_ref):
    r = size_case(hybrid, "zeta:lock@+25deg", alpha=1.0, rho_ref=rho_ref, k_caps=3.0)
    assert r.status == "infeasible" and not r.ok
    assert "largest reachable" in r.reason
    assert np.all(np.isnan(r.K))
    held = size_case(hybrid, TABLE6[0], alpha=1.0, rho_ref=rho_ref, frozen=list(hybrid.names))
    assert held.status == "infeasible" and "resized" in held.reason
    # without a cap the rudder lock can be sized, at a price (Table 4, note 1: K > 3)
    free = size_case(hybrid, "zeta:lock@+25deg", alpha=1.0, rho_ref=rho_ref)
    assert free.status == "optimal" and free.K.max() > 3


def test_infeasible_scenarios_are_reported_not_aggregated(study):
    from ftsizing.sizing.study import kmax

    ok = size_case(study.vehicle, TABLE6[2], alpha=1.0, rho_ref=1.7653)
    bad = size_case(study.vehicle, "zeta:lock@+25deg", alpha=1.0, rho_ref=1.7653, k_caps=3.0)
    km, drv = kmax([bad, ok], study.vehicle.names)
    assert km == ok.K_dict
    assert drv["zeta"] == str(ok.failure)


def test_caps_are_respected(hybrid, rho_ref):
    r = size_case(hybrid, TABLE6[0], alpha=1.0, rho_ref=rho_ref, k_caps={"tau1": 1.5})
    assert r.status == "optimal"
    assert r.K_dict["tau1"] <= 1.5 + 1e-12
    assert "K:tau1@cap" in r.active
    assert r.K_dict["tau4"] > 1.9  # the other +roll rotor makes up for it


# ------------------------------------------------------------------ outputs
def test_json_document_has_the_documented_shape(result, study):
    doc = json.loads(result.to_json())
    assert doc["scenario"] == "paper_sizing" and doc["rho_ref"] == pytest.approx(result.rho_ref)
    case = doc["cases"][0]
    assert case["alpha"] == 1.0 and set(case["kmax"]) == set(study.vehicle.names)
    s = case["scenarios"][0]
    for key in ("failure", "status", "K", "delta0", "xacai", "objective"):
        assert key in s
    assert str(fts.FailureCase.parse(s["failure"])) == s["failure"]
    assert set(s["K"]) == set(study.vehicle.names)
    assert doc["comparison"]["acai"]["cases"][0]["kmax"]["zeta"] < 1.01


def test_outputs_never_overwrite_silently(result, tmp_path):
    path = tmp_path / "s.json"
    result.to_json(path)
    with pytest.raises(fts.InputError, match="exists"):
        result.to_json(path)
    result.to_csv(tmp_path / "s.csv")
    with pytest.raises(fts.InputError, match="exists"):
        result.to_csv(tmp_path / "s.csv")
    result.to_csv(tmp_path / "s.csv", force=True)
    assert "K_tau1" in (tmp_path / "s.csv").read_text().splitlines()[0]


def test_determinism(study, result):
    again = fts.size(study, cases=[1, 4])
    for number in (1, 4):
        a, b = result.case(number), again.case(number)
        assert a.kmax == b.kmax and a.kmax_driver == b.kmax_driver
        for ra, rb in zip(a.results, b.results):
            assert np.array_equal(ra.K, rb.K) and np.array_equal(ra.delta0, rb.delta0)
            assert ra.objective == rb.objective
    base = [
        size_case_multistart(study.vehicle, TABLE6[2], alpha=1.0, rho_ref=result.rho_ref, starts=2, seed=3)
        for _ in range(2)
    ]
    assert np.array_equal(base[0].K, base[1].K)


# ------------------------------------------------------------------ bad input
def _scenario(tmp_path, sizing: str) -> str:
    path = tmp_path / "s.yaml"
    path.write_text(
        "name: s\nvehicle: hybrid_fw_vtol\nreference: {vehicle: hybrid_fw_vtol, "
        'exclude: [tau1, tau2, tau3, tau4]}\nfailures: ["rho1:lock@+25deg"]\n' + sizing,
        encoding="utf-8",
    )
    return str(path)


@pytest.mark.parametrize(
    "section, field, message",
    [
        ("sizing: {cases: []}", "sizing.cases", "at least 1"),
        ("sizing: {cases: [{alpha: -1}]}", "sizing.cases[0].alpha", "greater than or equal"),
        ("sizing: {cases: [1, -0.5]}", "sizing.cases[1].alpha", "greater than or equal"),
        ("sizing: {cases: [1.0], lamda: 1.0e-6}", "sizing.lamda", "unknown field"),
        ("sizing: {cases: [1.0], k_cap: 0.5}", "sizing.k_cap", ">= 1"),
        ("sizing: {cases: [1.0], mode: best}", "sizing.mode", "weighted"),
        ("sizing: {cases: [1.0], frozen: [rho9]}", "sizing.frozen", "unknown effector"),
        ("sizing: {cases: [1.0], k_cap: {tau9: 2}}", "sizing.k_cap", "unknown effector"),
        ("sizing: {cases: [1.0], vehicle: other}", "sizing.vehicle", "not one of"),
        ("sizing: [1.0]", "sizing", "dictionary"),
        ("description: no sizing", "sizing", "no sizing section"),
    ],
)
def test_malformed_sizing_section(tmp_path, section, field, message):
    path = _scenario(tmp_path, section)
    with pytest.raises(fts.InputError, match=message) as err:
        fts.size(fts.load_scenario(path))
    assert err.value.field == field
    assert err.value.source == path


@pytest.mark.parametrize("cases", [0, 5, [1, 9], "1", [True]])
def test_unknown_case_number(study, cases):
    with pytest.raises(fts.InputError, match="unknown case") as err:
        fts.size(study, cases=cases)
    assert err.value.field == "case"


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"alpha": -0.1}, "alpha"),
        ({"alpha": float("nan")}, "alpha"),
        ({"rho_ref": "big"}, "rho_ref"),
        ({"k_caps": 0.5}, "k_caps"),
        ({"k_caps": {"nope": 2}}, "k_caps"),
        ({"k_caps": [1.0, 2.0]}, "k_caps"),
        ({"frozen": ["rho7"]}, "frozen"),
        ({"frozen": np.ones(3, dtype=bool)}, "frozen"),
        ({"mode": "pareto"}, "mode"),
        ({"lam": 0.0}, "lam"),
        ({"eps": -1.0}, "eps"),
        ({"index": "daci"}, "index"),
        ({"degenerate": "maybe"}, "degenerate"),
    ],
)
def test_size_case_bad_arguments(hybrid, kwargs, field):
    args = {"alpha": 1.0, "rho_ref": 1.7653, **kwargs}
    with pytest.raises(fts.InputError) as err:
        size_case(hybrid, "rho1:lock@+25deg", **args)
    assert err.value.field == field


def test_size_case_needs_a_concrete_case(hybrid):
    with pytest.raises(fts.InputError, match="symbolic"):
        size_case(hybrid, "rho1:lock@limits", alpha=1.0, rho_ref=1.7653)
    with pytest.raises(fts.InputError, match="unknown effector"):
        size_case(hybrid, "rho9:loss", alpha=1.0, rho_ref=1.7653)
