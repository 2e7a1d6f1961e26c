"""The MDAO loop in hover, for multirotors, and over several flight conditions."""

import importlib.util
import math
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
import yaml
from openmdao.utils.assert_utils import assert_check_partials

import ftsizing as fts
from conftest import scenario_with
from ftsizing.cli.main import main
from ftsizing.io.errors import InputError
from ftsizing.mdao import (
    ControlEffectiveness,
    InitialEffectorSizing,
    NominalTrim,
    converged_study,
    load_setup,
    run_mdao,
    setup_from_study,
)
from ftsizing.model.layout import rotor_position
from ftsizing.sizing.conditions import size
from ftsizing.sizing.problem import size_case

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------- rotor positions
@pytest.mark.parametrize(
    "model", ["hexacopter_pnpnpn", "hexacopter_ppnnpn", "m600_pnpnpn", "m600_ppnnpn", "m600_octo"]
)
def test_azimuth_and_arm_give_the_positions_of_the_derivatives(model):
    """x = arm cos ψ, y = arm sin ψ (ψ from the nose to the right): thrust T = -Z gives L = -T y, M = T x."""
    veh = fts.load_vehicle(model)
    for e in veh.effectors:
        x, y = rotor_position(e)
        arm, az = e.basis["arm_m"], math.radians(e.basis["azimuth_deg"])
        assert (x, y) == pytest.approx((arm * math.cos(az), arm * math.sin(az)), abs=1e-12)
        thrust = -e.derivatives[2]
        assert e.derivatives[3] == pytest.approx(-thrust * y, abs=1e-8), e.name
        assert e.derivatives[4] == pytest.approx(thrust * x, abs=1e-8), e.name


def test_rotor_position_given_twice_is_refused():
    veh = fts.load_vehicle("hexacopter_pnpnpn")
    e = veh.effectors[0]
    from dataclasses import replace

    with pytest.raises(InputError, match="not both"):
        rotor_position(replace(e, basis={**e.basis, "x_m": 0.1}))


def test_multirotor_family_moves_rotors_radially_with_the_arm_length():
    su = load_setup("m600_octo")
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("s", InitialEffectorSizing(setup=su), promotes=["*"])
    prob.setup()
    prob.set_val("data:geometry:arms:length", 0.7)
    prob.run_model()
    x = prob.get_val("data:geometry:multirotor:rotor:x")
    y = prob.get_val("data:geometry:multirotor:rotor:y")
    np.testing.assert_allclose(np.hypot(x, y), 0.7, rtol=1e-12)
    az = np.radians([e.basis["azimuth_deg"] for e in su.vehicle.effectors])
    np.testing.assert_allclose(x, 0.7 * np.cos(az), atol=1e-12)


# ---------------------------------------------------------------- hover multirotor loop
@pytest.fixture(scope="module")
def octo():
    return run_mdao("m600_octo")


def test_hovering_multirotor_converges(octo):
    assert octo.converged and octo.iterations > 2
    assert octo.fault_tolerance == "met" and octo.met == 8 and octo.unmet == 0
    assert octo.MTOW > octo.setup.design["data:weight:mtow"] + 0.1
    assert all(k > 1.05 for k in octo.K_max.values())
    h = octo.history
    assert abs(h[-1]["MTOW"] - h[-2]["MTOW"]) < 1e-5
    assert octo.values["data:control:hover:nominal_effort"][2] == pytest.approx(-octo.MTOW * 9.81, rel=1e-8)


def test_hover_kmax_is_the_standalone_sizing_of_the_converged_design(octo):
    """The slow obvious way: size_case on every loss of the converged vehicle, then the max."""
    study = converged_study(octo, "hover")
    alone = _kmax_alone(study)
    for name in octo.setup.vehicle.names:
        assert alone[name] == pytest.approx(octo.K_max[name], abs=1e-6), name
    veh = octo.vehicle
    ref = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value
    K = np.ones(veh.m)
    for case in octo.setup.cases:
        r = size_case(veh, case, alpha=octo.setup.alpha, rho_ref=ref, frozen=case.frozen(veh))
        assert r.ok
        K = np.maximum(K, r.K)
    np.testing.assert_allclose(K, list(octo.K_max.values()), atol=1e-6)


def test_pnpnpn_tolerates_no_single_rotor_loss_and_says_so(tmp_path):
    r = run_mdao("m600_pnpnpn")
    assert r.fault_tolerance == "unmet" and r.met == 0 and r.unmet == 6
    assert {u["failure"] for u in r.unmet_pairs()} == {f"f{i}:loss" for i in range(1, 7)}
    assert r.summary()["fault_tolerance"] == "unmet"
    assert all(p is None for p in r.driver_pairs.values())
    assert main(["run", "m600_pnpnpn", "--no-figures", "--out", str(tmp_path / "run")]) == 3


def _kmax_alone(study) -> dict:
    """K_max of case 1 by ``ftsizing.size`` (over the study's conditions when it has some)."""
    result = size(study, cases=[1])
    return result.kmax(1)[0] if hasattr(result, "per_condition") else result.case(1).kmax


def _study_tool():
    spec = importlib.util.spec_from_file_location("m600_study", ROOT / "tools" / "m600_study.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_m600_study_table():
    tool = _study_tool()
    rows = {r["layout"]: r for r in tool.study_rows()}
    assert rows["m600_pnpnpn"]["fault_tolerance"] == "unmet"  # Du et al. 2015
    assert rows["m600_ppnnpn"]["unmet_failures"] == ["f5:loss", "f6:loss"]
    assert rows["m600_octo"]["fault_tolerance"] == "met"
    for name in ("m600_ppnnpn", "m600_octo"):
        r = rows[name]
        assert r["converged"] and r["mtow_with_kg"] > r["mtow_without_kg"] and r["k_max"] > 1
    table = tool.markdown(rows.values())
    doc = (ROOT / "docs" / "m600_study.md").read_text(encoding="utf-8")
    assert table in doc, "docs/m600_study.md is not the table tools/m600_study.py prints"


# ---------------------------------------------------------------- hover + cruise
@pytest.fixture(scope="module")
def hybrid(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hyb")
    study = scenario_with(
        folder, "hybrid_hover_cruise", failures=["tau1:loss", "rho1:lock@limits", "zeta:lock@+25deg"]
    )
    return run_mdao(study)


def test_hover_and_cruise_in_one_loop(hybrid):
    su = hybrid.setup
    assert su.multipoint and su.condition_names == ["hover", "cruise"]
    assert hybrid.converged
    v = hybrid.values
    # hover: surfaces carry nothing, u0 is the weight on Z (the hybrid's +Z thrust), axes Z L M N
    B = np.array(v["data:control:hover:effectiveness:linear"]) + np.array(
        v["data:control:hover:effectiveness:even"]
    )
    assert not np.any(B[:, :5])
    np.testing.assert_allclose(
        v["data:control:hover:nominal_effort"], [0, 0, hybrid.MTOW * 9.8, 0, 0, 0], rtol=1e-8
    )
    assert su.conditions[0].axes == ("Z", "L", "M", "N")
    assert v["data:aerodynamics:aircraft:cruise:drag"][0] > 0
    rows = {(r["condition"], r["failure"]): r for r in hybrid.cases}
    assert rows["hover", "tau1:loss"]["status"] == "not sized"  # a quad's lost rotor: no yaw
    assert rows["cruise", "zeta:lock@+25deg"]["status"] == "not sized"
    assert hybrid.fault_tolerance == "partial" and hybrid.unmet == 2


def test_kmax_over_conditions_and_its_driving_pair(hybrid):
    su, names = hybrid.setup, hybrid.setup.vehicle.names
    solved = [r for r in hybrid.cases if r["status"] in ("optimal", "unbalanced")]
    K = np.array([[r["K"][n] for n in names] for r in solved])
    np.testing.assert_allclose(np.maximum(K.max(axis=0), 1), list(hybrid.K_max.values()), rtol=1e-12)
    cond = np.asarray(hybrid.values["data:sizing:K_max_driving_condition"]).astype(int)
    case = np.asarray(hybrid.values["data:sizing:K_max_driving_case"]).astype(int)
    assert any(p is not None for p in hybrid.driver_pairs.values())
    for i, n in enumerate(names):
        pair = hybrid.driver_pairs[n]
        if pair is None:
            assert hybrid.K_max[n] == 1.0 and cond[i] == case[i] == -1
            continue
        assert pair == {"condition": su.conditions[cond[i]].name, "failure": str(su.cases[case[i]])}
        row = next(r for r in solved if (r["condition"], r["failure"]) == tuple(pair.values()))
        assert row["K"][n] == pytest.approx(hybrid.K_max[n], abs=1e-9)
        assert hybrid.drivers[n] == f"{pair['failure']} @ {pair['condition']}"


def test_hover_partials(tmp_path):
    """The hover branch of the nominal trim (u0 = m g along the thrust) and the effectiveness at v = 0."""
    su = load_setup("hybrid_hover_cruise")
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("e", ControlEffectiveness(setup=su, condition=0), promotes=["*"])
    prob.model.add_subsystem("t", NominalTrim(setup=su, condition=0), promotes=["*"])
    prob.setup()
    rng = np.random.default_rng(1)
    for f in su.layout.groups:
        prob.set_val(f.initial_spec_name, rng.uniform(0.5, 2.0, f.size))
        for axis in ("x", "y") if f.has_position else ():
            prob.set_val(f.position_name(axis), rng.uniform(-0.6, 0.6, f.size))
    prob.set_val("data:weight:mtow", 2.3)
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-6, out_stream=None, compact_print=True)
    data = {c: {k: v for k, v in d.items() if k[0] != "delta0"} for c, d in data.items()}  # local names
    assert ("u0", "mtow") in data["t.box"]
    assert_check_partials(data, atol=1e-8, rtol=1e-5)


# ---------------------------------------------------------------- named errors
def _m600_with(folder, effectors=None, **sections):
    path = ROOT / "models" / "m600_pnpnpn.yaml"
    model = yaml.safe_load(path.read_text(encoding="utf-8"))
    if effectors is not None:
        model["effectors"] = model["effectors"][:effectors]
        model["name"] = "m600_three"
        (folder / "m600_three.yaml").write_text(yaml.safe_dump(model), encoding="utf-8")
        sections.setdefault("vehicle", str(folder / "m600_three.yaml"))
        sections.setdefault("reference", {"vehicle": str(folder / "m600_three.yaml")})
        sections.setdefault("mdao", {"effector_groups": {"multirotor_rotor": ["f1", "f2", "f3"]}})
    return scenario_with(folder, "m600_pnpnpn", **sections)


def test_fewer_rotors_than_axes_in_hover(tmp_path):
    """Refused when the scenario loads (the vehicle at each condition is checked there)."""
    with pytest.raises(InputError, match="needs at least 4") as err:
        _m600_with(tmp_path, effectors=3)
    assert err.value.field == "conditions[0]"
    assert err.value.source.endswith("m600_pnpnpn.yaml")


def test_surface_family_on_a_hover_only_study(tmp_path):
    study = scenario_with(tmp_path, "hybrid_hover_cruise", conditions=[{"name": "hover", "speed_m_s": 0}])
    with pytest.raises(InputError, match="no effort in hover") as err:
        setup_from_study(study)
    assert err.value.field == "mdao.effector_groups.aileron"


def test_cruise_condition_without_a_wing(tmp_path):
    study = scenario_with(
        tmp_path,
        "hybrid_hover_cruise",
        mdao={
            **yaml.safe_load((ROOT / "scenarios" / "hybrid_hover_cruise.yaml").read_text(encoding="utf-8"))[
                "mdao"
            ],
            "design": {
                "tails": {"horizontal_tail_area_m2": 0.07, "vertical_tail_area_m2": 0.03},
                "area_ratio": {"aileron": 0.06, "elevator": 0.2, "rudder": 0.35},
            },
        },
    )
    with pytest.raises(InputError, match="wing") as err:
        setup_from_study(study)
    assert err.value.field == "mdao.design.wing"


def test_cruise_condition_for_a_hover_model_without_wing(tmp_path):
    """A hover model (u0 = weight, no drag polar) cannot be flown at 10 m/s: refused on load."""
    with pytest.raises(InputError, match="cannot be moved to 10 m/s") as err:
        _m600_with(tmp_path, conditions=[{"name": "cruise", "speed_m_s": 10}])
    assert err.value.field.startswith("conditions")


def test_negative_speed_is_refused(tmp_path):
    with pytest.raises(InputError) as err:
        _m600_with(tmp_path, conditions=[{"name": "back", "speed_m_s": -3}])
    assert "conditions" in err.value.field


def test_reference_without_authority_at_a_condition(tmp_path):
    """The paper's ρ_ref (no VTOL rotors) has no authority in hover: refused, not sized against 0."""
    study = scenario_with(
        tmp_path,
        "hybrid_hover_cruise",
        reference={"vehicle": "hybrid_fw_vtol", "exclude": ["tau1", "tau2", "tau3", "tau4"]},
    )
    with pytest.raises(InputError, match="no authority at condition 'hover'") as err:
        setup_from_study(study)
    assert err.value.field == "reference"


# ---------------------------------------------------------------- a hover model without conditions
HEXA_LOOP = """\
name: hexa_loop
vehicle: hexacopter_ppnnpn
reference: {vehicle: hexacopter_ppnnpn}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - {enumerate: {modes: [loss], orders: [1]}}
sizing:
  cases: [{alpha: 0.75}]
mdao:
  effector_groups: {multirotor_rotor: [f1, f2, f3, f4, f5, f6]}
  design: {thrust_to_weight: {multirotor_rotor: 2.44}}
  mass_model:
    rotor: {max_thrust_N: 6.0, propeller_kg: 0.008, motor_kg: 0.040, esc_kg: 0.012}
  solver: {maxiter: 30}
"""


def test_du_hexacopter_in_the_loop_without_conditions_is_its_hover_point(tmp_path):
    """Du's hexacopter (thrusts in N, rotors by arm and azimuth) sized at its own hover condition:
    the same loop as with ``conditions: [hover]``, named ``hover``."""
    path = tmp_path / "hexa_loop.yaml"
    path.write_text(HEXA_LOOP, encoding="utf-8")
    own = run_mdao(fts.load_scenario(path))
    path.write_text(HEXA_LOOP + "conditions: [{name: hover, speed_m_s: 0}]\n", encoding="utf-8")
    given = run_mdao(fts.load_scenario(path))
    assert own.setup.keys == given.setup.keys == ("hover",)
    assert own.converged and own.MTOW == pytest.approx(given.MTOW, rel=1e-12)
    assert own.K_max == pytest.approx(given.K_max, rel=1e-12)
    rows = {r["failure"]: r["status"] for r in own.cases}
    assert rows["f5:loss"] == rows["f6:loss"] == "not sized"  # Du et al.: PPNNPN loses f5, f6
    assert rows["f2:loss"] == rows["f3:loss"] == "infeasible"  # 75 % of rho_ref out of reach
    assert own.fault_tolerance == "partial" and own.unmet == 4
    assert max(own.K_max.values()) > 1.01 and own.MTOW > 1.535
    study = converged_study(own)
    alone = _kmax_alone(study)
    for name, k in own.K_max.items():
        assert alone[name] == pytest.approx(k, abs=1e-6), name


def test_doe_on_a_multirotor(tmp_path):
    out = tmp_path / "doe"
    assert main(["doe", "m600_ppnnpn", "--out", str(out)]) == 0
    assert (out / "doe.csv").exists() and (out / "figures" / "doe_scatter.png").exists()


@pytest.mark.parametrize("box", [InitialEffectorSizing, ControlEffectiveness])
def test_multirotor_partials(box):
    """The arm length moves every rotor radially (analytic partials), and the moments follow."""
    su = load_setup("m600_octo")
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", box(setup=su), promotes=["*"])
    prob.setup()
    rng = np.random.default_rng(2)
    f = su.layout.groups[0]
    if box is ControlEffectiveness:
        prob.set_val(f.initial_spec_name, rng.uniform(20.0, 60.0, f.size))
        for axis in ("x", "y"):
            prob.set_val(f.position_name(axis), rng.uniform(-0.6, 0.6, f.size))
    else:
        prob.set_val("data:geometry:arms:length", 0.61)
        prob.set_val("data:sizing:K_max", rng.uniform(1.0, 1.5, f.size))
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-6, out_stream=None, compact_print=True)
    assert_check_partials(data, atol=1e-8, rtol=1e-5)


def test_per_condition_boxes_by_option_as_a_fastoad_configuration_builds_them(hybrid):
    """Boxes built from options only (``scenario`` path, ``condition`` name) give the group's loop."""
    from ftsizing.mdao import (
        EffectorMass,
        KmaxAggregation,
        MaximumTakeoffWeight,
        SizingAllocation,
        XACAIPerFailure,
    )

    path = hybrid.setup.study.source
    prob = om.Problem(reports=False)
    loop = prob.model.add_subsystem("loop", om.Group(), promotes=["*"])
    loop.add_subsystem("initial_sizing", InitialEffectorSizing(scenario=path), promotes=["*"])
    for name in ("hover", "cruise"):
        point = loop.add_subsystem(name, om.Group(), promotes=["*"])
        for box, cls in (
            ("effectiveness", ControlEffectiveness),
            ("nominal_trim", NominalTrim),
            ("xacai", XACAIPerFailure),
            ("sizing", SizingAllocation),
        ):
            point.add_subsystem(box, cls(scenario=path, condition=name), promotes=["*"])
    for box, cls in (("k_max", KmaxAggregation), ("mass", EffectorMass), ("mtow", MaximumTakeoffWeight)):
        loop.add_subsystem(box, cls(scenario=path), promotes=["*"])
    loop.nonlinear_solver = om.NonlinearBlockGS(maxiter=20, atol=1e-6, rtol=1e-8)
    prob.setup()
    prob.run_model()
    assert prob.get_val("data:weight:mtow")[0] == pytest.approx(hybrid.MTOW, rel=1e-6)
    np.testing.assert_allclose(prob.get_val("data:sizing:K_max"), list(hybrid.K_max.values()), rtol=1e-6)
    with pytest.raises(InputError, match="unknown condition 'climb'"):
        bad = om.Problem(reports=False)
        bad.model.add_subsystem("e", ControlEffectiveness(scenario=path, condition="climb"))
        bad.setup()


@pytest.mark.slow
def test_run_and_doe_on_the_hybrid_in_hover_and_cruise(tmp_path):
    import json

    assert main(["run", "hybrid_hover_cruise", "--no-figures", "--out", str(tmp_path / "run")]) == 3  # hover
    m = json.loads((tmp_path / "run" / "summary.json").read_text(encoding="utf-8"))["mdao"]
    assert m["converged"] and m["fault_tolerance"] == "partial"
    assert [c["name"] for c in m["conditions"]] == ["hover", "cruise"]
    # hover: a lost VTOL rotor leaves no yaw authority, so the cruise cases drive K_max
    assert {u["failure"] for u in m["unmet_pairs"] if u["condition"] == "hover"} == {
        f"tau{i}:loss" for i in range(1, 5)
    }
    assert all(p is None or p["condition"] == "cruise" for p in m["driver_pairs"].values())
    assert main(["doe", "hybrid_hover_cruise", "--out", str(tmp_path / "doe")]) == 0


def test_each_condition_of_the_converged_design_sized_standalone(hybrid):
    """K_max over conditions = the max of the standalone sizing at each condition's converged vehicle."""
    names = hybrid.setup.vehicle.names
    per = []
    for cond in hybrid.setup.condition_names:
        study = converged_study(hybrid, cond)
        assert (
            study.vehicle.authority_axes
            == hybrid.setup.conditions[hybrid.setup.condition_names.index(cond)].axes
        )
        kmax = size(study, cases=[1]).case(1).kmax
        per.append([1.0 if kmax[n] is None else kmax[n] for n in names])
    np.testing.assert_allclose(np.max(per, axis=0), list(hybrid.K_max.values()), atol=1e-6)


def test_every_condition_array_is_keyed_by_its_tags(hybrid):
    """mdao.json keys each condition's arrays as the single-point loop's (cases, axes, effectors)."""
    from ftsizing.mdao.drivers.run import named_values

    named = named_values(hybrid.values, hybrid.units, hybrid.setup, hybrid.keys)
    cases = hybrid.setup.case_names
    for c in ("hover", "cruise"):
        assert named[f"data:sizing:{c}:cases:K"]["keys"] == "case×effector"
        assert list(named[f"data:sizing:{c}:cases:K"]["value"]) == cases
        assert named[f"data:control:{c}:xacai:as_sized"]["keys"] == "case"
        assert named[f"data:control:{c}:rank:margin"]["keys"] == "case"
        assert named[f"data:control:{c}:effectiveness:linear"]["keys"] == "axis×effector"
        assert named[f"data:control:{c}:nominal_effort"]["keys"] == "axis"
    assert "entry" not in {str(v["keys"]).split("×")[0] for v in named.values()}
