"""The vortex-lattice source in the MDAO loop: AVL's columns at every pass, exact partials, a cache."""

import importlib.util

import numpy as np
import openmdao.api as om
import pytest
import yaml

from conftest import scenario_with
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource
from ftsizing.mdao import variables as V
from ftsizing.mdao.boxes.estimated_effectiveness import EstimatedEffectivenessComp
from ftsizing.mdao.boxes.vlm_effectiveness import VlmEffectivenessComp
from ftsizing.mdao.boxes.xacai import AS_SIZED, REQUIRED, XACAIPerFailure
from ftsizing.mdao.design import setup_from_study
from ftsizing.mdao.groups.sizing_loop import add_box, effectiveness_boxes
from ftsizing.model.aero import surface_derivatives, vlm

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("optvl") is None, reason="OptVL is not installed (pip install 'ftsizing[vlm]')"
)

MARGIN = "margin"
TAIL = "data:geometry:tail:horizontal:surface"
SPAN = "data:geometry:wing:span"
ELEVATOR_CHORD = "data:geometry:tail:horizontal:elevator:chord_ratio"
ELEVON = "data:geometry:wing:elevon"
#: A design away from kinks: span ratios off the panels' ends (a step beyond is no
#: panel) and tapered surfaces (at taper 1 AVL's solution is not smooth in the taper).
INSIDE = {
    **{
        f"data:geometry:tail:{tail}:span_ratio:{end}": value
        for tail in ("horizontal:elevator", "vertical:rudder")
        for end, value in (("inner", 0.05), ("outer", 0.95))
    },
    "data:geometry:wing:lambda": 0.7,
    "data:geometry:tail:horizontal:lambda": 0.8,
    "data:geometry:tail:vertical:lambda": 0.6,
}


@pytest.fixture(scope="module")
def su(tmp_path_factory):
    """The fixed-wing design scenario on its model with ``aero: vlm``."""
    tmp = tmp_path_factory.mktemp("vlm_loop")
    data = yaml.safe_load(find_resource("fixed_wing_design", "models").read_text(encoding="utf-8"))
    data["aero"] = "vlm"
    model = tmp / "fixed_wing_design_vlm.yaml"
    model.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    study = scenario_with(
        tmp,
        "fixed_wing_design",
        vehicle=str(model),
        reference={"vehicle": str(model)},
        failures=["rho1:loss", "eta1:loss", "zeta:loss=0.5"],
    )
    return setup_from_study(study)


def _box_problem(su, *, margins=False):
    """The VLM box alone, or with the loop's XACAI box and the margins as-sized − α ρ_ref."""
    prob = om.Problem(reports=False)
    add_box(prob.model, "effectiveness", VlmEffectivenessComp.from_setup(su))
    if margins:
        prob.model.add_subsystem("xacai", XACAIPerFailure(setup=su), promotes=["*"])
        p = len(su.cases)
        margin = om.ExecComp(
            "margin = as_sized - required", margin=np.zeros(p), as_sized=np.zeros(p), required=np.zeros(1)
        )
        prob.model.add_subsystem(
            "margins", margin, promotes=[("as_sized", AS_SIZED), ("required", REQUIRED), ("margin", MARGIN)]
        )
    prob.setup()
    if margins:
        prob.set_val(V.U0, su.vehicle.u0_full)
    return prob


def test_the_loop_takes_the_vlm_source_of_the_model(su):
    ((name, box),) = effectiveness_boxes(su)
    assert name == "effectiveness" and isinstance(box, VlmEffectivenessComp)


def test_the_converged_loop_holds_avl_columns_at_its_own_mtow(su):
    """The XDSM loop to convergence: its B_l is AVL's trimmed at the loop's MTOW, not the model's."""
    from ftsizing.mdao.drivers.run import build_problem

    prob = build_problem(su)
    prob.setup()
    prob.run_model()
    mtow = prob.get_val(V.MTOW)[0]
    assert mtow > su.vehicle.mass  # fault tolerance costs mass: the trim moved
    design, cond = su.vehicle.design, su.conditions[0]
    values = {**design.inputs, "data:weight:mtow": mtow}
    aero = surface_derivatives(design, values, speed=cond.speed, density=cond.air_density, source="vlm")
    n = len(aero.effectors)
    Bl = prob.get_val(V.BL)[:, :n]
    np.testing.assert_allclose(Bl, np.where(aero.even, 0.0, aero.columns), rtol=1e-6, atol=1e-9)


def test_a_textbook_model_keeps_the_textbook_box():
    from ftsizing.mdao.design import load_setup

    ((_, box),) = effectiveness_boxes(load_setup("scenarios/fixed_wing_design.yaml"))
    assert type(box) is EstimatedEffectivenessComp


def test_the_box_gives_the_vlm_columns_of_the_design(su):
    prob = _box_problem(su)
    prob.run_model()
    design, cond = su.vehicle.design, su.conditions[0]
    aero = surface_derivatives(
        design, speed=cond.speed, density=cond.air_density, source="vlm"
    )  # the same trim: C_L of the model's MTOW
    n = len(aero.effectors)
    B = prob.get_val(V.BL)[:, :n] + prob.get_val(V.BNL)[:, :n]
    np.testing.assert_allclose(B, aero.columns, rtol=1e-12, atol=1e-12)
    textbook = design.effectiveness(design.inputs, speed=cond.speed, density=cond.air_density)
    assert not np.allclose(B, textbook[:, :n], rtol=1e-2)  # not the textbook estimate


def test_an_unchanged_geometry_is_not_solved_again(su):
    prob = _box_problem(su)
    vlm.clear_cache()
    prob.run_model()
    prob.run_model()
    assert vlm.cache_info()["misses"] == 1  # the second pass: the same geometry, no solve
    assert vlm.cache_info()["hits"] == 1
    prob.set_val(TAIL, 0.08)
    prob.run_model()
    assert vlm.cache_info()["misses"] == 2  # a new tail: solved
    prob.set_val(TAIL, 0.07)
    prob.run_model()
    assert vlm.cache_info()["misses"] == 2


def test_a_larger_tail_pitches_more_in_the_vortex_lattice(su):
    prob = _box_problem(su)
    i = su.vehicle.index("eta1")
    prob.run_model()
    M0 = prob.get_val(V.BL)[4, i]
    prob.set_val(TAIL, 0.09)
    prob.run_model()
    assert M0 < 0 and prob.get_val(V.BL)[4, i] < M0


def _worst(pairs: dict, floor: float) -> dict:
    """max |analytic − FD| / max(max |FD|, floor) per pair.

    ``floor``: a derivative smaller than it is round-off of the difference (a
    reference chord moves no force: its difference is 1e-10, not a derivative).
    """
    out = {}
    for key, d in pairs.items():
        fd, an = np.asarray(d["J_fd"]), np.asarray(d["J_fwd"])
        out[key] = float(np.max(np.abs(an - fd)) / max(floor, np.max(np.abs(fd))))
    return out


def test_check_partials_of_the_vlm_box(su):
    """Central differences, relative step 1e-4 per input: every declared pair within 1e-5.

    The refused pairs (B_l against a chord ratio: it moves a hinge line, which OptVL
    does not differentiate) are not declared, and the difference shows the dependence
    they leave out.
    """
    prob = _box_problem(su)
    for name, value in INSIDE.items():
        prob.set_val(name, value)
    prob.run_model()
    box = prob.model.effectiveness
    assert "geometry:tail:horizontal:elevator:chord_ratio" in box.refused
    data = prob.check_partials(
        out_stream=None, method="fd", form="central", step=1e-4, step_calc="rel_element"
    )["effectiveness"]
    declared = {k for k in data if not (k[0] == "Bl" and k[1] in box.refused)}
    floor = 1e-6 * np.max(np.abs(prob.get_val(V.BL)))
    bad = {k: e for k, e in _worst({k: data[k] for k in declared}, floor).items() if e > 1e-5}
    assert not bad, bad
    wanted = {("Bl", "geometry:tail:horizontal:surface"), ("Bl", "geometry:wing:span"), ("Bl", "mtow")}
    assert wanted <= declared
    key = ("Bl", "geometry:tail:horizontal:elevator:chord_ratio")
    assert key in data and "J_fwd" not in data[key]  # not declared: no analytic value
    assert np.max(np.abs(data[key]["J_fd"])) > 1.0  # though B_l does depend on it


def test_a_hinge_fraction_as_a_design_variable_is_refused(su):
    prob = om.Problem(reports=False)
    add_box(prob.model, "effectiveness", VlmEffectivenessComp.from_setup(su))
    prob.model.add_design_var(ELEVATOR_CHORD, lower=0.2, upper=0.5)
    prob.model.add_objective(V.MTOW)
    prob.setup()
    prob.run_model()
    with pytest.raises(InputError, match="no derivative with respect to 'geometry:tail:horizontal:elevator"):
        prob.compute_totals(of=[V.BL], wrt=[ELEVATOR_CHORD])


def test_check_totals_from_the_design_to_the_margins(su):
    """Tail area and wing span → the VLM columns → XACAI margins (as sized − α ρ_ref, eq 51):
    central FD, step 1e-5, rel ≤ 1e-5. (The exact index of five surfaces with drag takes tens
    of seconds a call; XACAI's binding facet is smooth away from parallel columns.)"""
    prob = _box_problem(su, margins=True)
    for name, value in INSIDE.items():
        prob.set_val(name, value)
    prob.run_model()
    margins = prob.get_val(MARGIN)
    assert np.all(np.isfinite(margins))
    totals = prob.check_totals(
        of=[MARGIN], wrt=[TAIL, SPAN], method="fd", form="central", step=1e-5, out_stream=None
    )
    for key, v in totals.items():
        fd, an = np.asarray(v["J_fd"]), np.asarray(v["J_fwd"] if "J_fwd" in v else v["J_rev"])
        assert np.max(np.abs(an - fd)) <= 1e-5 * max(1e-6, np.max(np.abs(fd))), (key, an, fd)


# ------------------------------------------------------------------ the layouts' vortex lattice
def _vlm(model, **inputs):
    import ftsizing as fts

    design = fts.load_vehicle(model).design
    cond = design.conditions[0]
    values = {**design.inputs, **inputs}
    rho = values["data:environment:air_density"]
    return design, surface_derivatives(design, values, speed=cond.speed, density=rho, source="vlm")


def test_the_flying_wing_elevons_roll_and_pitch_in_the_vortex_lattice():
    """Each elevon lifts behind the CG (the sweep): it pitches nose down and rolls to its side."""
    design, aero = _vlm("flying_wing_x8_design")
    r, left = (aero.columns[:, aero.effectors.index(n)] for n in ("elevon_r", "elevon_l"))
    assert r[2] < 0 and r[3] < 0 and r[4] < 0  # lift up, roll left, nose down per rad down
    np.testing.assert_allclose(left[[2, 4]], r[[2, 4]], rtol=1e-9)  # mirror images
    np.testing.assert_allclose(left[[1, 3]], -r[[1, 3]], rtol=1e-9)
    textbook = design.effectiveness(design.inputs, speed=18.0, density=1.225)[:, :2]
    assert np.all(np.sign(textbook[2:5, 0]) == np.sign(r[2:5]))  # the sources agree on the signs


def test_the_vtail_ruddervators_pitch_together_and_yaw_apart():
    _, aero = _vlm("vtail_design")
    r, left = (aero.columns[:, aero.effectors.index(n)] for n in ("rv_r", "rv_l"))
    assert r[4] < 0 and left[4] < 0  # both nose down per rad trailing edge down
    assert r[1] < 0 < left[1]  # the right panel pushes up and left
    assert r[5] > 0 > left[5]  # a force to the left, aft of the CG: nose right
    assert abs(r[5] + left[5]) < 1e-9 * abs(r[5])  # deflected together they do not yaw


def test_the_classical_builder_places_every_panel_of_the_layout():
    import ftsizing as fts
    from ftsizing.model.aero import design_geometry
    from ftsizing.model.aero.geometry import planform_area

    design = fts.load_vehicle("flying_wing_x8_design").design
    g = design_geometry(design)
    assert [s.name for s in g.surfaces] == ["wing_right", "wing_left"]  # no tail
    v = design.inputs
    assert 2 * planform_area(g.surfaces[0].sections) == pytest.approx(v["data:geometry:wing:surface"])
    root, tip = g.surfaces[0].sections
    # the sweep: the tip's quarter-chord point lies its input behind the root's (x aft)
    assert (tip.x + tip.chord / 4) - (root.x + root.chord / 4) == pytest.approx(
        v["data:geometry:wing:tip:quarter_chord:x:local"]
    )
    vtail = design_geometry(fts.load_vehicle("vtail_design").design)
    right = next(s for s in vtail.surfaces if s.name == "htail_right")
    z_up, y_out = right.sections[-1].z - right.sections[0].z, right.sections[-1].y - right.sections[0].y
    assert np.degrees(np.arctan2(z_up, y_out)) == pytest.approx(40.0)  # the V's dihedral


@pytest.mark.parametrize(
    ("name", "value", "field"),
    [
        ("data:geometry:wing:elevon:chord_ratio", 1.0, "inputs.data:geometry:wing:elevon:chord_ratio"),
        (
            "data:geometry:wing:elevon:span_ratio:outer",
            1.2,
            "inputs.data:geometry:wing:elevon:span_ratio:outer",
        ),
    ],
)
def test_a_control_surface_off_its_panel_is_one_named_error(name, value, field):
    import ftsizing as fts

    design = fts.load_vehicle("flying_wing_x8_design").design
    with pytest.raises(InputError) as info:
        surface_derivatives(design, {**design.inputs, name: value}, speed=18.0, density=1.225, source="vlm")
    assert info.value.field == field and "\n" not in str(info.value)
    assert str(info.value).startswith(str(design.source))
