"""The registry of authority indices: its records, a toy index registered from outside, errors.

The toy index is the ACAI of a *derated* linearised model: u = (Bl + Bnl) δ with every
input limited to the first ``fraction`` of its range. It is registered the documented
way (one IndexDefinition, :func:`ftsizing.register_index`), and the assessment, ρ_ref
and the sizing are then run on it by name; every expected value is computed here from
``fts.acai`` / ``fts.max_xacai`` on the derated model, not through the registry.
"""

from __future__ import annotations

import numpy as np
import pytest

import ftsizing as fts
from conftest import scenario_with
from ftsizing.controllability.exact_index import exact_index_gradient
from ftsizing.controllability.indices import INDICES, IndexDefinition, IndexMaximum, get_index, index_names
from ftsizing.controllability.xacai_gradient import xacai_gradient
from output_validation import check_file, unregistered_indices

TOY = "derated_acai"
FRACTION = 0.8


def derated(lower, upper, fraction=FRACTION):
    """Limits with only the first ``fraction`` of each range usable."""
    lower = np.asarray(lower, dtype=float)
    return lower, lower + fraction * (np.asarray(upper, dtype=float) - lower)


def toy_index(name: str, fraction: float) -> IndexDefinition:
    """The toy index's record: value, maximum over K (an LP) and its sizing model."""

    def evaluate(Bl, Bnl, lower, upper, u0, *, degenerate="min"):
        return fts.acai(np.add(Bl, Bnl), *derated(lower, upper, fraction), u0, degenerate=degenerate)

    def maximum(Bl, Bnl, lower, upper, u0, *, k_cap, frozen=None, degenerate="min"):
        B = np.add(Bl, Bnl)
        lo, hi = derated(lower, upper, fraction)
        zero = np.zeros_like(B)
        best = fts.max_xacai(B, zero, lo, hi, u0, k_cap=k_cap, frozen=frozen, degenerate=degenerate)
        return IndexMaximum(best.value, best.K, best.status, best.value)

    def sizing_models(Bl, Bnl, lower, upper):
        yield (), np.add(Bl, Bnl), *derated(lower, upper, fraction)

    return IndexDefinition(
        name=name,
        label="derated ACAI",
        description="ACAI of Bl + Bnl with a fraction of every input range (a test index)",
        evaluate=evaluate,
        maximum=maximum,
        sizing_models=sizing_models,
    )


@pytest.fixture
def toy():
    record = fts.register_index(toy_index(TOY, FRACTION))
    yield record
    del INDICES[TOY]


def toy_value(Bl, Bnl, lower, upper, u0) -> float:
    """The toy index computed here, without the registry."""
    return fts.acai(np.add(Bl, Bnl), *derated(lower, upper), u0).value


@pytest.fixture(scope="module")
def study():
    return fts.load_scenario("paper_sizing")


# ------------------------------------------------------------------ the toy index
def test_the_toy_is_registered_and_listed(toy):
    assert fts.get_index(TOY) is toy and fts.INDICES[TOY] is toy
    assert TOY in index_names("maximum") and TOY not in index_names("gradient")


def test_reference_index_of_the_toy(toy, study):
    ref = study.reference_vehicle()
    expected = toy_value(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0)
    assert expected > 0 and expected != pytest.approx(fts.reference_index(ref, None, "xacai"))
    assert fts.reference_index(ref, None, TOY) == pytest.approx(expected, rel=1e-12)
    # the same by the effectors of the full vehicle
    veh = study.sizing_vehicle()
    mask = ~np.isin(veh.names, ["tau1", "tau2", "tau3", "tau4"])
    assert fts.reference_index(veh, mask, TOY) == pytest.approx(expected, rel=1e-12)


def test_assess_on_the_toy(toy, study):
    veh = study.sizing_vehicle()
    ref = study.reference_vehicle()
    rho = toy_value(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0)
    for text in ("rho1:lock@+25deg", "tau1:loss", "zeta:lock@-25deg, tau2:loss"):
        case = fts.FailureCase.parse(text)
        a = fts.assess(veh, case, k_cap=3.0, alpha_min=0.25, rho_ref=rho, index=TOY)
        fs = case.failed_system(veh)
        now = toy_value(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
        assert a.index == TOY and a.authority == pytest.approx(now, rel=1e-12, abs=1e-12)
        assert a.index_value == a.authority and a.row()["max_index"] == a.max_authority
        # the maximum over K: the toy at the reported sizing factors, within the caps
        K = np.array([a.K_authority[n] for n in fs.names])
        frozen = case.frozen(veh)[fs.live]
        assert np.all((K >= 1 - 1e-9) & (K <= 3 + 1e-9)) and np.all(K[frozen] == 1.0)
        if a.max_authority >= 0:  # (the LP's value is min_k d_k: Du's sign rule only from 0 up)
            at_K = toy_value(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
            assert a.max_authority == pytest.approx(at_K, rel=1e-7, abs=1e-9)
            assert a.max_authority >= now - 1e-9
        assert a.controllable == (a.rank_full and a.max_authority >= 0.25 * rho)
        # the XACAI is reported beside it, as for every verdict index
        assert a.xacai == pytest.approx(fts.xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0).value, rel=1e-12)


def test_size_case_on_the_toy(toy, study):
    veh = study.sizing_vehicle()
    ref = study.reference_vehicle()
    rho = toy_value(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0)
    case = fts.FailureCase.parse("rho1:lock@+25deg")
    res = fts.size_case(veh, case, alpha=1.0, rho_ref=rho, index=TOY)
    assert res.ok and res.index == TOY
    fs = case.failed_system(veh)
    K = res.K[fs.live]
    sized = toy_value(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
    assert res.authority == pytest.approx(sized, rel=1e-12)
    assert sized >= rho - 1e-6 * rho and np.any(K > 1 + 1e-6)  # the requirement needs resizing
    assert sized == pytest.approx(rho, rel=1e-6)  # and it binds: no more sizing than needed
    assert res.xacai == pytest.approx(
        fts.xacai(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0).value, rel=1e-12
    )
    # the equilibrium of eq 52 holds with the true (drag) model: the toy sizes, it does not trim
    w = K * res.delta0[fs.live]
    assert np.linalg.norm(fs.Bl @ w + fs.Bnl @ np.abs(w) - fs.u0) == pytest.approx(res.residual, abs=1e-12)


def test_size_a_study_on_the_toy(toy, study):
    result = fts.size(study, cases=1, index=TOY)
    ref = study.reference_vehicle()
    rho = toy_value(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0)
    assert result.index == TOY and result.rho_ref == pytest.approx(rho, rel=1e-12)
    assert result.options["screening"]["index"] == TOY  # it has a maximum: screened on itself
    veh = study.sizing_vehicle()
    verdicts = {}
    for s in result.screened:  # each verdict from the toy's maximum computed here
        case = fts.FailureCase.parse(s["failure"])
        fs = case.failed_system(veh)
        B = fs.Bl + fs.Bnl
        lo, hi = derated(fs.lower, fs.upper)
        top = fts.max_xacai(B, np.zeros_like(B), lo, hi, fs.u0, k_cap=3.0, frozen=case.frozen(veh)[fs.live])
        verdicts[s["failure"]] = s["rank_full"] and top.value >= 0.25 * rho
    assert [s["controllable"] for s in result.screened] == list(verdicts.values())
    sized = result.cases[0].results
    assert len(sized) == sum(verdicts.values()) > 0
    for r in sized:
        fs = r.failure.failed_system(veh)
        K = r.K[fs.live]
        assert r.ok and r.required == pytest.approx(rho, rel=1e-12)
        sized = toy_value(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
        assert r.authority == pytest.approx(sized, rel=1e-12)
        assert r.authority >= r.required * (1 - 1e-6)


def test_a_scenario_names_the_toy(toy, tmp_path):
    st = scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": TOY})
    table = fts.run_assessment(st)
    assert table.meta["index"] == TOY and all(r["index"] == TOY for r in table.rows)
    veh = st.reference_vehicle()
    assert table.meta["rho_ref"] == pytest.approx(toy_value(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0))
    assert all(r["max_index"] >= r["index_value"] - 1e-9 for r in table.rows)
    assert "max derated_acai (K<=cap)" in table.format()


def test_the_assess_command_writes_the_toy_by_its_schema(toy, tmp_path):
    from ftsizing.cli.main import main

    st = scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": TOY})
    out = tmp_path / "a.json"
    # answered: paper_lock_in_place has uncontrollable cases, so the status is 3
    assert main(["assess", st.source, "--json", str(out)]) == 3
    doc = check_file(out, "assessment-<scenario>.json")  # index fields: registered names
    assert any(r["controllable"] is False for r in doc["rows"])
    assert doc["index"] == TOY and all("max_index" in r for r in doc["rows"])
    assert unregistered_indices({"rows": [{"index": TOY}, {"index": "nope"}]}) == ["/rows/1/index: nope"]


# ------------------------------------------------------------------ the built-in records
VEHICLES = ["hybrid_fw_vtol", "fixed_wing_ultrastick25e", "hexacopter_ppnnpn"]
CASES = {
    "hybrid_fw_vtol": "rho1:lock@+25deg",
    "fixed_wing_ultrastick25e": "eta1:loss",
    "hexacopter_ppnnpn": "f1:loss",
}


@pytest.fixture(scope="module", params=VEHICLES)
def model(request):
    veh = fts.load_vehicle(request.param)
    case = fts.FailureCase.parse(CASES[request.param]).check(veh)
    fs = case.failed_system(veh)
    return veh, case, (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0), case.frozen(veh)[fs.live]


def test_records_agree_with_the_functions(model):
    veh, _, failed, frozen = model
    for arrays in ((veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0), failed):
        Bl, _, lo, hi, u0 = arrays
        assert INDICES["xacai"].value(*arrays) == fts.xacai(*arrays).value
        skip = fts.xacai(*arrays, degenerate="skip").value
        assert INDICES["xacai"].value(*arrays, degenerate="skip") == skip
        assert INDICES["acai"].value(*arrays) == fts.acai(Bl, lo, hi, u0).value
        ex = fts.exact_index(*arrays)
        assert INDICES["exact"].value(*arrays) == ex.value
        assert INDICES["exact"].bounds(*arrays) == (ex.lower_bound, ex.upper_bound)
        assert INDICES["exact"].value(*arrays, rtol=0.0) == fts.exact_index(*arrays, rtol=0.0).value
    best = INDICES["xacai"].maximum(*failed, k_cap=3.0, frozen=frozen)
    direct = fts.max_xacai(*failed, k_cap=3.0, frozen=frozen)
    assert (best.value, best.certified, best.status) == (direct.value, direct.value, direct.status)
    assert np.array_equal(best.K, direct.K)
    top = INDICES["exact"].maximum(*failed, k_cap=3.0, frozen=frozen)
    direct = fts.max_exact_index(*failed, k_cap=3.0, frozen=frozen)
    assert top.value == direct.value and np.array_equal(top.K, direct.K)
    assert top.certified == (direct.index.lower_bound if direct.value > 0 else direct.value)


def test_record_gradients_agree_with_the_functions(model):
    failed = model[2]
    g = INDICES["exact"].gradient(*failed)
    direct = exact_index_gradient(*failed, index=fts.exact_index(*failed, rtol=0.0))
    for f in ("Bl", "Bnl", "lower", "upper", "u0"):
        assert np.array_equal(getattr(g, f), getattr(direct, f), equal_nan=True)
    gx, dx = INDICES["xacai"].gradient(*failed), xacai_gradient(*failed)
    assert gx.value == dx.value
    if dx.regular:  # the analytic gradient of the binding facet pair
        assert np.array_equal(gx.u0, dx.u0)
    else:  # central differences of the index itself
        Bl, Bnl, lo, hi, u0 = (np.array(a, dtype=float) for a in failed)
        h = 1e-7 * max(1.0, abs(u0[0]))
        up, dn = u0.copy(), u0.copy()
        up[0] += h
        dn[0] -= h
        fd = (fts.xacai(Bl, Bnl, lo, hi, up).value - fts.xacai(Bl, Bnl, lo, hi, dn).value) / (2 * h)
        assert gx.u0[0] == pytest.approx(fd, rel=1e-12, abs=1e-12)


def test_record_flags():
    assert INDICES["exact"].continuous and not INDICES["xacai"].continuous
    assert INDICES["acai"].drops_even_terms and not INDICES["xacai"].drops_even_terms
    assert INDICES["exact"].verifies_lower_bound and INDICES["exact"].sizing_models is not None
    assert INDICES["acai"].maximum is None and INDICES["acai"].gradient is None
    assert [n for n in INDICES if INDICES[n].has("maximum")][:2] == ["xacai", "exact"]


# ------------------------------------------------------------------ errors
def test_unknown_names_list_the_known_ones(hybrid):
    for call in (
        lambda: fts.get_index("nope"),
        lambda: fts.assess(hybrid, "tau1:loss", index="nope"),
        lambda: fts.size_case(hybrid, "tau1:loss", alpha=0.5, rho_ref=1.0, index="nope"),
        lambda: fts.reference_index(hybrid, None, "nope"),
    ):
        with pytest.raises(fts.InputError) as exc:
            call()
        assert "'nope'" in str(exc.value) and all(n in str(exc.value) for n in INDICES)
        assert exc.value.field == "index"


def test_a_missing_capability_names_the_indices_that_have_it(hybrid, tmp_path):
    with pytest.raises(fts.InputError, match="no maximum, which a verdict needs; use one of xacai, exact"):
        fts.assess(hybrid, "tau1:loss", index="acai")
    with pytest.raises(fts.InputError) as exc:
        scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": "acai"})
    assert exc.value.field == "requirement.index" and "paper_lock_in_place.yaml" in str(exc.value)
    with pytest.raises(fts.InputError) as exc:
        scenario_with(tmp_path, "paper_case_study", sizing={"index": "acai"})
    assert exc.value.field == "sizing.index" and "the MDAO loop needs" in str(exc.value)


def test_an_unknown_scenario_index_is_refused_on_load_and_where_it_is_used(tmp_path):
    from ftsizing.cli.main import main
    from ftsizing.model.scenario import load_scenario as load_unchecked

    with pytest.raises(fts.InputError) as exc:  # ftsizing.load_scenario checks the names
        scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": "nope"})
    assert exc.value.field == "requirement.index" and "known: xacai, acai, exact" in str(exc.value)
    path = tmp_path / "paper_lock_in_place.yaml"  # the file scenario_with wrote
    study = load_unchecked(path)  # the model layer cannot know the names...
    with pytest.raises(fts.InputError) as exc:  # ...and its callers check them where they read them
        fts.run_assessment(study)
    assert exc.value.field == "requirement.index" and exc.value.source == str(path)
    assert main(["check", str(path)]) == 2 and main(["assess", str(path)]) == 2


def test_register_index_refuses_a_taken_name_and_a_non_record():
    with pytest.raises(fts.InputError, match="already registered"):
        fts.register_index(toy_index("xacai", 1.0))
    with pytest.raises(fts.InputError, match="expected an IndexDefinition"):
        fts.register_index("xacai")
    assert get_index("xacai").label == "XACAI"


def test_reference_index_rules(toy, study):
    ref = study.reference_vehicle()
    assert fts.reference_index(None, None, "exact", value=1.5) == 1.5  # a value stands for any index
    with pytest.raises(fts.InputError, match=r"the EXACT comparison needs reference\.vehicle"):
        fts.reference_index(ref, None, "exact", value=1.5, value_index="xacai")
    half = fts.register_index(toy_index("half_range_acai", 0.5))
    try:  # half the range cannot hold the cruise drag and more: 0 exactly
        B = ref.Bl + ref.Bnl
        assert fts.acai(B, *derated(ref.lower, ref.upper, 0.5), ref.u0).value == 0.0
        assert fts.reference_index(ref, None, half.name, refuse="negative") == 0.0
        with pytest.raises(fts.InputError, match="is 0: no margin to scale by alpha"):
            fts.reference_index(ref, None, half.name, refuse="nonpositive")
        with pytest.raises(fts.InputError, match="no authority at condition cruise"):
            fts.reference_index(ref, None, half.name, refuse="nonpositive", condition="cruise")
    finally:
        del INDICES[half.name]
