"""The required-set index in the MDAO loop and in the constraint form: the set as a box option."""

import numpy as np
import openmdao.api as om
import pytest

from conftest import scenario_with
from ftsizing.controllability.indices.required_set import required_set_index, requiring
from ftsizing.io.errors import InputError
from ftsizing.mdao import run_mdao, setup_from_study
from ftsizing.mdao._base import condition_required_set, point_vehicle
from ftsizing.mdao.boxes.constraints import FaultToleranceMarginsComp, constraint_index
from ftsizing.mdao.boxes.xacai import XACAIComp
from ftsizing.sizing.problem import size_case

#: The hybrid in hover and cruise, each condition with its required set; the cruise set asks
#: 1.4 m/s² of deceleration, more than the elevators' drag gives at K = 1, so the loop resizes.
REQUIRED = {
    "by_condition": {
        "hover": {"template": "multirotor_hover"},
        "cruise": {"template": "fixed_wing_cruise", "accelerations": {"X": 1.4}},
    }
}
FAILURES = ["tau1:loss", "rho1:lock@limits"]


def _study(folder, **changes):
    """The bundled hybrid required-set scenario with the loop of hybrid_hover_cruise."""
    from ftsizing.io.resources import find_resource, read_yaml

    loop = read_yaml(find_resource("hybrid_hover_cruise", "scenarios"))["mdao"]
    sections = {"required_set": REQUIRED, "failures": FAILURES, "mdao": loop, **changes}
    return scenario_with(folder, "hybrid_required_hover_cruise", **sections)


@pytest.fixture(scope="module")
def su(tmp_path_factory):
    return setup_from_study(_study(tmp_path_factory.mktemp("reqloop")))


@pytest.fixture(scope="module")
def result(su):
    return run_mdao(su)


def _vehicle_problem(box, vehicle):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", box, promotes=["*"])
    prob.setup(force_alloc_complex=False)
    prob.set_val("Bl", vehicle.Bl_full)
    prob.set_val("Bnl", vehicle.Bnl_full)
    prob.set_val("lower", vehicle.lower)
    prob.set_val("upper", vehicle.upper)
    prob.set_val("u0", vehicle.u0_full)
    return prob


def test_each_condition_gets_its_own_set_as_an_option(su):
    hover, cruise = (condition_required_set(su, c) for c in range(2))
    assert hover.axes == ("Z", "L", "M", "N") and cruise.axes == ("X", "L", "M", "N")
    box = XACAIComp.from_setup(su, 1)
    assert box.options["required_set"] is not None
    np.testing.assert_array_equal(box.options["required_set"].plus, cruise.plus)
    # a ball index gets none: nothing is put in force
    assert condition_required_set(su, 1, "exact") is None


def test_xacai_box_evaluates_lambda_with_its_set(su):
    """as_sized is λ of each failed system with the box's set, recomputed here; ρ_ref = 1, α ρ_ref = α."""
    box = XACAIComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _vehicle_problem(box, veh)
    prob.run_model()
    req = box.options["required_set"]
    for j, case in enumerate(su.cases):
        fs = case.failed_system(veh)
        lam = required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, req).value
        assert prob.get_val("as_sized")[j] == pytest.approx(lam, rel=1e-9), str(case)
    assert prob.get_val("rho_ref")[0] == 1.0
    assert prob.get_val("required")[0] == su.alpha


def test_the_box_without_its_set_is_refused(su):
    """The set is the box's option, not state left over from elsewhere: without it λ is refused."""
    box = XACAIComp.from_setup(su, 1)
    box.options["required_set"] = None
    prob = _vehicle_problem(box, point_vehicle(su.vehicle, su.conditions[1]))
    with pytest.raises(InputError, match="needs a required set"):
        prob.run_model()


def test_a_set_in_force_outside_does_not_reach_the_box(su):
    """The box's own set wins over one put in force around the model run."""
    box = XACAIComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _vehicle_problem(box, veh)
    prob.run_model()
    own = prob.get_val("as_sized").copy()
    with requiring(box.options["required_set"].scaled(2.0)):
        prob.run_model()
    np.testing.assert_array_equal(prob.get_val("as_sized"), own)


def _directional_check(prob, vehicle, outputs, seed=0, step=1e-6):
    """The box's analytic partials along a random move of the model against central differences.

    The move keeps the template's linear/even pattern and moves the limits of the columns
    without even terms only: the twin elevators (drag as an even term) make two mirror
    branches whose λ tie, so one twin's limit alone has one-sided derivatives there (their
    entries in B_l and B_nl do not). A rotor's lower limit stays 0 (a positive one makes
    a resizable column's range exclude 0, where the maximum over K is refused).
    """
    rng = np.random.default_rng(seed)
    even = np.column_stack([e.even_mask for e in vehicle.effectors])
    linear = ~even.any(axis=0)
    base = {n: np.array(prob.get_val(n), dtype=float) for n in ("Bl", "Bnl", "lower", "upper", "u0")}
    move = {
        "Bl": np.where(even | (base["Bl"] == 0), 0.0, rng.normal(size=base["Bl"].shape)),
        "Bnl": np.where(even & (base["Bnl"] != 0), rng.normal(size=base["Bnl"].shape), 0.0),
        "lower": np.where(linear & (base["lower"] < 0), rng.normal(size=base["lower"].shape), 0.0),
        "upper": np.where(linear, rng.normal(size=base["upper"].shape), 0.0),
        "u0": np.where(base["u0"] != 0, rng.normal(size=base["u0"].shape), 0.0),
    }
    J = prob.compute_totals(of=outputs, wrt=list(base), return_format="dict")
    predicted = {o: sum(J[o][w] @ move[w].ravel() for w in base) for o in outputs}

    def at(t):
        for w in base:
            prob.set_val(w, base[w] + t * move[w])
        prob.run_model()
        return {o: np.array(prob.get_val(o), dtype=float) for o in outputs}

    hi, lo = at(step), at(-step)
    at(0.0)
    for o in outputs:
        fd = (hi[o] - lo[o]) / (2 * step)
        np.testing.assert_allclose(predicted[o], fd, rtol=1e-5, atol=1e-7, err_msg=o)
    return predicted


def test_xacai_box_partials_are_lambdas_active_facet(su):
    box = XACAIComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _vehicle_problem(box, veh)
    prob.run_model()
    for seed in range(3):
        d = _directional_check(prob, veh, ["as_sized", "rho_ref", "required"], seed=seed)
        assert np.abs(d["as_sized"]).max() > 0  # λ moves with the model
        assert d["rho_ref"] == pytest.approx(0.0) and d["required"] == pytest.approx(0.0)


def test_the_loop_converges_and_holds_each_conditions_set(result, su):
    """K_max equals size_case's on every case of the converged vehicle, with each condition's set
    taken at the converged MTOW (it follows the design)."""
    assert result.converged
    assert max(result.K_max.values()) > 1.0 + 1e-6  # the cruise set needs a resizing
    K = np.ones(su.vehicle.m)
    for c, cond in enumerate(su.conditions):
        veh = result.point_vehicles[cond.name]
        req = condition_required_set(su, c).at(result.MTOW)
        rows = {r["failure"]: r for r in result.cases if r["condition"] == cond.name}
        with requiring(req):
            for case in su.cases:
                if rows[str(case)]["status"] == "not sized":
                    continue
                r = size_case(
                    veh, case, alpha=su.alpha, rho_ref=1.0, frozen=case.frozen(veh), index="required_set"
                )
                assert r.ok, (cond.name, str(case))
                K = np.maximum(K, r.K)
                fs = case.failed_system(veh, r.K)
                lam = required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, req).lower_bound
                assert lam >= su.alpha - 1e-6, (cond.name, str(case))
    np.testing.assert_allclose(K, list(result.K_max.values()), atol=1e-6)


# ---------------------------------------------------------------- the constraint form
def test_constraint_form_measures_lambda_minus_alpha(su):
    assert constraint_index(su) == "required_set"
    box = FaultToleranceMarginsComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _vehicle_problem(box, veh)
    prob.run_model()
    req = box.options["required_set"]
    lam = []
    for case in su.cases:
        fs = case.failed_system(veh)
        lam.append(required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, req).value)
    assert prob.get_val("reference")[0] == 1.0
    np.testing.assert_allclose(prob.get_val("index"), lam, rtol=1e-9)
    np.testing.assert_allclose(prob.get_val("margin"), np.array(lam) - su.alpha, rtol=1e-9, atol=1e-12)
    assert prob.get_val("tolerated")[0] == sum(v >= su.alpha for v in lam)


def test_constraint_form_partials(su):
    box = FaultToleranceMarginsComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _vehicle_problem(box, veh)
    prob.run_model()
    for seed in range(3):
        d = _directional_check(prob, veh, ["index", "margin", "relative", "reference"], seed=seed)
        assert np.abs(d["margin"]).max() > 0
        np.testing.assert_allclose(d["margin"], d["index"], rtol=1e-12)  # ρ_ref = 1 does not move


def test_a_discontinuous_loop_index_constrains_the_exact_index(tmp_path):
    study = scenario_with(tmp_path, "hybrid_hover_cruise", failures=FAILURES)
    su = setup_from_study(study)
    assert su.index == "xacai" and constraint_index(su) == "exact"
    box = FaultToleranceMarginsComp.from_setup(su, 0)
    assert box.options["index"] == "exact" and box.options["required_set"] is None


# ---------------------------------------------------------------- ftsizing assess
def test_assess_writes_each_axis_margin_in_physical_units(tmp_path, capsys):
    """Per row and axis side, the attainable increment is an LP's (max t: B δ = u0' + t e_i)."""
    from scipy.optimize import linprog

    import ftsizing as fts
    from ftsizing.cli.main import main
    from output_validation import check_file

    out = tmp_path / "assessment-y6_coaxial_hover.json"
    main(["assess", "y6_coaxial_hover", "--json", str(out)])
    assert "Z- 0.58" in capsys.readouterr().out  # the tightest side, in N
    doc = check_file(out)
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    assert doc["required_sets"]["-"]["axes"] == list(R.axes)
    for row in doc["rows"]:
        fs = fts.FailureCase.parse(row["failure"]).check(veh).failed_system(veh)
        assert not np.any(fs.Bnl)  # rotors: linear, one LP per side
        n, m = fs.Bl.shape
        assert len(row["margins"]) == 2 * n
        for k, mg in enumerate(row["margins"]):
            i, sign = k // 2, (-1.0 if mg["side"] == "-" else 1.0)
            e = np.zeros(n)
            e[i] = sign
            lp = linprog(
                np.r_[np.zeros(m), -1.0],
                A_eq=np.c_[fs.Bl, -e],
                b_eq=fs.u0,
                bounds=[*zip(fs.lower, fs.upper), (0, None)],
                method="highs",
            )
            available = -lp.fun if lp.status == 0 else 0.0
            assert mg["axis"] == R.axes[i] and mg["unit"] == R.units[i]
            assert mg["available"] == pytest.approx(available, rel=1e-7, abs=1e-9), (row["failure"], mg)
            assert mg["required"] == pytest.approx(R.minus[i] if sign < 0 else R.plus[i], rel=1e-12)
            assert mg["margin"] == pytest.approx(mg["available"] - mg["required"], rel=1e-12)


def test_assess_under_a_ball_index_adds_no_margins():
    import ftsizing as fts
    from ftsizing.cli.assess import add_required_set_margins

    st = fts.load_scenario("y6_coaxial_hover")
    table = fts.run_assessment(st, index="exact")
    add_required_set_margins(st, table)
    assert "required_sets" not in table.meta and all("margins" not in row for row in table)
    table = fts.run_assessment(st)  # the scenario's own index, required_set: the margins are there
    add_required_set_margins(st, table)
    assert all(len(row["margins"]) == 8 for row in table)


def test_ftsizing_run_takes_the_loop_to_convergence_on_the_set_index(tmp_path, capsys, result):
    """The command line's loop on the same scenario: converged, with the library's K_max."""
    from ftsizing.cli.main import main
    from ftsizing.io.results import format_k

    study = _study(tmp_path)
    status = main(["run", str(study.source), "--out", str(tmp_path / "run"), "--no-figures", "--quiet"])
    text = capsys.readouterr().out
    assert status in (0, 3)  # 3: a case no sizing within k_cap makes controllable, said so
    assert "MDAO loop (alpha 1): converged" in text
    line = next(s for s in text.splitlines() if s.strip().startswith("K_max:") and "=" in s)
    for name, k in result.K_max.items():
        assert f"{name}={format_k(k)}" in line, name
