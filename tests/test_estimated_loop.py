"""The XDSM loop on a configuration model: the derivatives follow the design inputs."""

import contextlib
import io
import json

import numpy as np
import openmdao.api as om
import pytest

import ftsizing as fts
from conftest import scenario_with
from ftsizing.io.errors import InputError
from ftsizing.mdao import variables as V
from ftsizing.mdao.boxes.estimated_effectiveness import EstimatedEffectiveness
from ftsizing.mdao.design import load_setup, setup_from_study
from ftsizing.mdao.drivers.run import build_problem

FW = "scenarios/fixed_wing_design.yaml"
QP = "scenarios/fastuav_hybrid_cruise.yaml"


@pytest.fixture(scope="module")
def fw_problem():
    prob = build_problem(load_setup(FW))
    prob.setup()
    return prob


def _elevator_M(prob, tail_area):
    prob.set_val("data:geometry:tail:horizontal:surface", tail_area)
    prob.run_model()
    su = prob.model.fts.su
    return prob.get_val(V.BL)[4, su.vehicle.index("eta1")], prob.get_val(V.MTOW)[0]


def test_growing_the_tail_raises_the_elevator_pitch_derivative(fw_problem):
    M0, mtow0 = _elevator_M(fw_problem, 0.07)
    M1, mtow1 = _elevator_M(fw_problem, 0.09)
    assert M0 < 0 and M1 < M0  # nose-down per rad of trailing edge down, and larger
    # strip theory: the elevator's lift grows with its strip's area, less than linearly in
    # the tail area (the tail's aspect ratio falls at fixed span)
    assert 1 < M1 / M0 < 0.09 / 0.07
    assert mtow1 > mtow0  # the elevators' area ratio is kept: bigger elevators, heavier


def test_chord_ratio_moves_effectiveness_and_mass(fw_problem):
    fw_problem.set_val("data:geometry:tail:horizontal:surface", 0.07)
    fw_problem.run_model()
    i = fw_problem.model.fts.su.vehicle.index("rho1")
    L0 = fw_problem.get_val(V.BL)[3, i]
    r0 = fw_problem.get_val("data:geometry:wing:aileron:area_ratio")[0]
    fw_problem.set_val("data:geometry:wing:aileron:chord_ratio", 0.3)
    fw_problem.run_model()
    assert fw_problem.get_val(V.BL)[3, i] < L0 < 0
    assert fw_problem.get_val("data:geometry:wing:aileron:area_ratio")[0] == pytest.approx(r0 * 0.3 / 0.25)
    fw_problem.set_val("data:geometry:wing:aileron:chord_ratio", 0.25)


def test_initial_effectiveness_is_the_models_estimate():
    su = load_setup(QP)
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("eff", EstimatedEffectiveness(setup=su), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    prob.run_model()
    np.testing.assert_allclose(prob.get_val(V.BL) + prob.get_val(V.BNL), su.vehicle.Bf_full, rtol=1e-12)
    assert not np.any(prob.get_val(V.BL)[su.vehicle.design.even_masks])
    data = prob.check_partials(method="fd", out_stream=None)
    for key, v in data["eff.box"].items():
        if "J_fwd" in v:
            scale = max(1e-6, np.max(np.abs(v["J_fd"])))
            assert np.max(np.abs(v["J_fwd"] - v["J_fd"])) / scale < 1e-4, key


def test_drag_polar_is_the_designs_not_calibrated():
    su = load_setup(QP)
    v = su.vehicle.design.inputs
    assert su.calibration.cd0 == v["data:aerodynamics:CD0"]
    assert su.design["data:aerodynamics:wing:oswald_efficiency"] == v["data:aerodynamics:CDi:e"]
    assert su.design["data:geometry:wing:surface"] == v["data:geometry:wing:surface"]
    tw = su.design["data:propulsion:vtol:thrust_to_weight"]
    assert tw == pytest.approx(4 * 47.8 / (15.0 * 9.80665))


def test_design_fields_of_a_configuration_are_refused(tmp_path):
    study = scenario_with(tmp_path, QP, mdao={"design": {"wing": {"area_m2": 1.0, "oswald": 0.8}}})
    with pytest.raises(InputError) as info:
        setup_from_study(study)
    assert info.value.field == "mdao.design.wing"


def test_calibrated_route_still_needs_its_wing(tmp_path):
    study = scenario_with(
        tmp_path, "paper_case_study", mdao={"design": {"thrust_to_weight": {"vtol_rotor": 1.25}}}
    )
    with pytest.raises(InputError) as info:
        setup_from_study(study)
    assert info.value.field == "mdao.design.wing"


def test_assess_size_run_on_the_quadplane_cruise(tmp_path):
    from ftsizing.cli import main

    for command in (
        ["assess", QP],
        ["size", QP, "--no-figures", "--out", str(tmp_path / "size")],
        ["run", QP, "--no-figures", "--out", str(tmp_path / "run")],
    ):
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            assert main(command) == 3, command  # answered: some locks are uncontrollable
    text = buf.getvalue()
    assert "MDAO loop (alpha 1): converged in" in text
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    km = summary["mdao"]["kmax"]
    assert set(km) == set(fts.load_vehicle("fastuav_hybrid").names)
    assert summary["mdao"]["MTOW_kg"] > 15.0  # fault tolerance costs mass


def test_doe_over_the_design_geometry(tmp_path):
    """A DOE on the tail area and the fin arm: the loop's result follows the geometry."""
    from ftsizing.cli import main

    out = tmp_path / "doe"
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["doe", FW, "--no-figures", "--out", str(out)]) == 0
    rows = json.loads((out / "doe.json").read_text())["rows"]
    eta = "eta1"  # doe.json keys a per-effector response by effector
    by = {(r["data:geometry:tail:horizontal:surface"], r["data:geometry:tail:vertical:arm"]): r for r in rows}
    for arm in (0.6, 0.9):  # a bigger tail needs less oversizing of its elevators
        assert by[0.09, arm]["data:sizing:K_max"][eta] < by[0.05, arm]["data:sizing:K_max"][eta]
    assert len({r["data:weight:mtow"] for r in rows}) == 4


def test_hover_only_loop_refuses_the_quadplane_surfaces(tmp_path):
    """Hover first (its own condition): the surfaces carry nothing there, a named error."""
    import yaml

    from ftsizing.io.resources import find_resource

    data = yaml.safe_load(find_resource("fastuav_hybrid", "models").read_text())
    data["conditions"] = data["conditions"][::-1]  # hover first: the default condition
    model = tmp_path / "hover_first.yaml"
    model.write_text(yaml.safe_dump(data, allow_unicode=True))
    study = scenario_with(
        tmp_path, QP, vehicle=str(model), reference={"vehicle": str(model), "exclude": ["lift_fr"]}
    )
    with pytest.raises(InputError, match="no effort in hover") as info:
        setup_from_study(study)
    assert info.value.field == "mdao.effector_groups.aileron"
