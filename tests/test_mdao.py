"""The OpenMDAO boxes of the sizing paper's XDSM and the FaultTolerantSizing loop."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

import ftsizing as fts
from conftest import scenario_with
from ftsizing.io.errors import InputError
from ftsizing.mdao import (
    ControlEffectiveness,
    EffectorMass,
    InitialEffectorSizing,
    MaximumTakeoffWeight,
    NominalTrim,
    converged_study,
    load_setup,
    run_mdao,
    setup_from_study,
)
from ftsizing.mdao.boxes.initial_sizing import initial_specifications
from ftsizing.mdao.boxes.mass import effector_masses
from ftsizing.sizing.study import size

# Eq 83 of the sizing paper (Pollet et al. 2023), rows X Y Z L M N, columns
# rho1 rho2 eta1 eta2 zeta tau_p tau1..tau4: the expected effectiveness of the
# initial design.
EQ83 = np.array(
    [
        [0.0, 0.0, -0.35, -0.35, 0.0, 6.73, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 5.84, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, -3.55, -3.55, 0.0, 0.0, 6.01, 6.01, 6.01, 6.01],
        [-6.19, 6.19, 0.0, 0.0, 0.58, 0.02, 1.91, -1.91, -1.91, 1.91],
        [0.0, 0.0, -10.19, -10.19, 0.0, 0.0, 3.00, 3.00, -3.00, -3.00],
        [1.39, -1.39, 0.0, 0.0, -4.28, 0.0, 0.03, -0.03, 0.03, -0.03],
    ]
)
TABLE2_MASS_KG = 1.959


@pytest.fixture(scope="module")
def su():
    return load_setup("paper_case_study")


@pytest.fixture(scope="module")
def result(su):
    return run_mdao(su)


def _problem(su, *boxes):
    prob = om.Problem(reports=False)
    for name, cls in boxes:
        prob.model.add_subsystem(name, cls(setup=su), promotes=["*"])
    prob.setup()
    return prob


# ------------------------------------------------------------------ calibration
def test_initial_design_reproduces_eq83_exactly(su):
    prob = _problem(su, ("sizing", InitialEffectorSizing), ("eff", ControlEffectiveness))
    prob.run_model()
    B = prob.get_val("data:control:effectiveness:linear") + prob.get_val("data:control:effectiveness:even")
    np.testing.assert_allclose(B, EQ83, rtol=1e-12, atol=1e-12)
    # the split into linear and even parts is the vehicle's (eq 41-42)
    np.testing.assert_array_equal(
        prob.get_val("data:control:effectiveness:even") != 0, su.vehicle.Bnl_full != 0
    )


def test_calibration_uses_physics_not_copies(su):
    """Off the initial design the derivatives follow eq 34-37, not the calibration target."""
    prob = _problem(su, ("sizing", InitialEffectorSizing), ("eff", ControlEffectiveness))
    prob.set_val("data:geometry:vtol:rotor:y_arm", 2 * su.design["data:geometry:vtol:rotor:y_arm"])
    prob.set_val("data:mission:cruise:speed", 2 * su.design["data:mission:cruise:speed"])
    prob.run_model()
    B = prob.get_val("data:control:effectiveness:linear") + prob.get_val("data:control:effectiveness:even")
    L, X = 3, 0
    np.testing.assert_allclose(B[L, 6:], 2 * EQ83[L, 6:], rtol=1e-12)  # eq 34: L = f_max y
    np.testing.assert_allclose(B[:, :5], 4 * EQ83[:, :5], rtol=1e-12)  # eq 37: ½ρv²SC
    np.testing.assert_allclose(B[X, 5], EQ83[X, 5], rtol=1e-12)  # rotor thrust: no v


def test_initial_mass_and_drag_are_the_vehicle(su):
    spec, _, _ = initial_specifications(su.layout, su.design, su.vehicle.flight.g)
    mass = su.calibration.fixed_mass + effector_masses(su.layout, spec, su.mass_model).sum()
    assert mass == pytest.approx(TABLE2_MASS_KG, rel=1e-12)
    prob = _problem(su, ("trim", NominalTrim))
    prob.run_model()
    np.testing.assert_allclose(
        prob.get_val("data:control:nominal_effort"), su.vehicle.u0_full, rtol=1e-12, atol=1e-12
    )
    # the induced part is real: a heavier aircraft needs more thrust at trim
    prob.set_val("data:weight:mtow", 1.2 * TABLE2_MASS_KG)
    prob.run_model()
    assert prob.get_val("data:control:nominal_effort")[0] > su.vehicle.u0_full[0] * 1.01


# ---------------------------------------------------------------- partials
@pytest.mark.parametrize(
    "box", [InitialEffectorSizing, ControlEffectiveness, EffectorMass, MaximumTakeoffWeight, NominalTrim]
)
def test_check_partials_smooth_components(su, box):
    prob = _problem(su, ("c", box))
    prob.final_setup()
    rng = np.random.default_rng(0)
    for _name, meta in prob.model.c.list_inputs(out_stream=None, prom_name=True, val=True):
        if not meta["prom_name"].startswith(("data:control", "data:sizing")):
            prob.set_val(meta["prom_name"], meta["val"] * rng.uniform(1.05, 1.3, np.shape(meta["val"])))
    if box is ControlEffectiveness:  # away from zero positions and unit thrust defaults
        for f in su.layout.groups:
            prob.set_val(f.initial_spec_name, rng.uniform(0.5, 2.0, f.size))
            for axis in ("x", "y") if f.has_position else ():
                prob.set_val(f.position_name(axis), rng.uniform(-0.6, 0.6, f.size))
    if box is EffectorMass:
        prob.set_val("data:sizing:K_max", rng.uniform(1.0, 2.0, su.layout.m))
    if box is NominalTrim:  # a real effectiveness, so that the trim moves with u0
        prob.set_val("data:control:effectiveness:linear", su.vehicle.Bl_full)
        prob.set_val("data:control:effectiveness:even", su.vehicle.Bnl_full)
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-6, out_stream=None)
    if box is NominalTrim:  # δ0 is a non-smooth allocation: FD partials, declared (local name)
        data = {c: {k: v for k, v in d.items() if k[0] != "delta0"} for c, d in data.items()}
    assert_check_partials(data, atol=1e-8, rtol=1e-6)


# ---------------------------------------------------------------- the loop
def test_nlbgs_converges_within_ten_iterations(result):
    assert result.converged
    assert 1 < result.iterations <= 10
    assert len(result.residuals) == result.iterations == len(result.history)
    assert result.residuals[-1] <= result.solver["atol"]
    # the fixed point contracts: every pass after the second shrinks the residual
    assert all(b < a for a, b in zip(result.residuals[1:], result.residuals[2:]))


def test_converged_design_differs_from_a_single_pass(result, su):
    first = result.first_pass
    assert first["MTOW"] > TABLE2_MASS_KG  # the failure cases oversize the rotors
    assert abs(result.MTOW - first["MTOW"]) > 1e-3
    k1 = np.array([first["K_max"][n] for n in su.vehicle.names])
    k = np.array([result.K_max[n] for n in su.vehicle.names])
    assert np.max(np.abs(k - k1)) > 0.05
    # the single pass is the standalone sizing of the vehicle as published
    alone = size(su.study, cases=[1]).case(1).kmax
    np.testing.assert_allclose(k1, [alone[n] for n in su.vehicle.names], rtol=1e-9)


def test_mtow_is_a_fixed_point(result, su):
    """MTOW = fixed + masses(K_max · initial(MTOW)): the loop closed on itself."""
    values = {**su.design, "data:weight:mtow": result.MTOW}
    spec, _, _ = initial_specifications(su.layout, values, su.vehicle.flight.g)
    K = np.array([result.K_max[n] for n in su.vehicle.names])
    mass = su.calibration.fixed_mass + effector_masses(su.layout, K * spec, su.mass_model).sum()
    assert mass == pytest.approx(result.MTOW, abs=1e-5)


def test_standalone_sizing_of_the_converged_vehicle_gives_the_same_kmax(result, su):
    study = converged_study(result)
    assert study.vehicles[su.vehicle.name] is result.vehicle
    kmax = size(study, cases=[1]).case(1).kmax
    for name in su.vehicle.names:
        assert kmax[name] == pytest.approx(result.K_max[name], abs=1e-6), name


def test_rank_and_verdicts_after_convergence(result):
    rows = {r["failure"]: r for r in result.cases}
    # Table 4, hybrid: a stuck rudder is uncontrollable, every other single lock is not
    for failure, row in rows.items():
        single = "," not in failure
        if single:
            assert row["controllable"] == (not failure.startswith("zeta")), failure
        if row["controllable"]:
            assert row["rank_full"] and row["status"] in ("optimal", "unbalanced")
    assert all(r["rank_margin"] > 0 for r in result.cases)


def test_solver_options_are_exposed(su):
    short = run_mdao(su, maxiter=3)
    assert short.iterations == 3 and not short.converged
    assert short.MTOW == pytest.approx(short.history[-1]["MTOW"])
    aitken = run_mdao(su, use_aitken=True)
    assert aitken.converged and aitken.solver["use_aitken"] is True


# ---------------------------------------------------------------- bad input
def _study_with(folder, mdao_changes):
    return scenario_with(folder, "paper_case_study", mdao=mdao_changes)


@pytest.mark.parametrize(
    "changes, field, words",
    [
        (
            {"effector_groups": {"aileron": ["rho1", "rho2"]}},
            "mdao.effector_groups",
            "belong to no effector group",
        ),
        ({"effector_groups": {"wingtip": ["rho1"]}}, "mdao.effector_groups", "unknown effector groups"),
        (
            {"effector_groups": {"aileron": ["rho1", "rho2", "tau1"]}},
            "mdao.effector_groups.aileron",
            "is a rotor",
        ),
        ({"case": 9}, "mdao.case", "unknown case 9"),
        (
            {
                "design": {
                    "wing": {"area_m2": 0.31, "oswald": 0.8},
                    "area_ratio": {"aileron": 0.06, "elevator": 0.2, "rudder": 0.35},
                }
            },
            "mdao.design.tails",
            "horizontal_tail area",
        ),
        ({"mass_model": {"rotor": {"max_thrust_N": -1}}}, "mdao.mass_model", ""),
    ],
)
def test_bad_mdao_section_names_file_and_field(tmp_path, changes, field, words):
    with pytest.raises(InputError) as err:
        setup_from_study(_study_with(tmp_path, changes))
    assert err.value.source.endswith("paper_case_study.yaml")
    assert err.value.field.startswith(field), err.value.field
    assert words in str(err.value)


def test_scenario_without_mdao_section():
    study = fts.load_scenario("paper_lock_in_place")
    with pytest.raises(InputError, match="no mdao: section"):
        setup_from_study(study)
