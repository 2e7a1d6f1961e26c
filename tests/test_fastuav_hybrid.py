"""ftsizing inside FAST-UAV, hybrid VTOL: the block, the shipped configuration, eval, XML, errors.

The block's numerics (its margins against ftsizing's own ``assess`` on the equivalent
quadplane model, its partials) need OpenMDAO only; the FAST-UAV runs are skipped when
FAST-UAV is not installed (``.ci/run`` installs the extra, so CI runs them).
"""

import importlib.resources
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
from ruamel.yaml import YAML

import ftsizing as fts
from fastoad_cli import FASTOAD, check_xml_round_trip, fastoad
from ftsizing.io.errors import InputError
from ftsizing.plugin.fastuav import files as fastuav_files
from ftsizing.plugin.fastuav.hybrid import (
    FT,
    SURFACE_DEFAULTS,
    HybridFaultTolerance,
    case_names,
    with_hybrid_systems,
)

needs_fastuav = pytest.mark.skipif(
    not fastuav_files.available(), reason="FAST-UAV is not installed (pip install -e '.[fastuav]')"
)
CONF = "fastuav_hybrid_fault_tolerance.yaml"
SOURCE = "problem_inputs_hybrid.xml"
BLOCK_ID = "ftsizing.fastuav.hybrid_fault_tolerance"

# FAST-UAV 0.2.0b0's hybrid MDO design (its outputs from problem_inputs_hybrid.xml), as inputs
DESIGN = {
    "data:geometry:wing:surface": 1.20145,
    "data:geometry:wing:span": 4.25887,
    "data:geometry:wing:MAC:length": 0.282105,
    "data:geometry:wing:MAC:LE:x": 0.516313,
    "data:geometry:wing:root:chord": 0.282105,
    "data:geometry:wing:tip:chord": 0.282105,
    "data:geometry:tail:horizontal:surface": 0.263761,
    "data:geometry:tail:horizontal:span": 1.25800,
    "data:geometry:tail:horizontal:arm": 0.706755,
    "data:geometry:tail:horizontal:lambda": 0.9,
    "data:geometry:tail:vertical:surface": 0.253396,
    "data:geometry:tail:vertical:span": 1.00677,
    "data:geometry:tail:vertical:arm": 0.706755,
    "data:geometry:tail:vertical:lambda": 0.9,
    "data:geometry:multirotor:propeller:y": 0.669979,
    "data:geometry:multirotor:propeller:x:front": 0.176549,
    "data:geometry:multirotor:propeller:x:rear": 1.13818,
    "data:stability:CoG:x": 0.664736,
    "data:propulsion:multirotor:propeller:thrust:takeoff": 47.8074,
    "data:propulsion:multirotor:propeller:torque:takeoff": 1.17571,
    "data:propulsion:fixedwing:propeller:thrust:climb": 41.3968,
    "data:propulsion:fixedwing:propeller:torque:climb": 2.29266,
    "data:aerodynamics:CD0": 0.0337851,
    "data:aerodynamics:CDi:e": 0.632691,
    "data:weight:mtow": 15.0,
    "mission:sizing:main_route:cruise:speed:fixedwing": 16.0,
    "mission:sizing:main_route:cruise:altitude": 150.0,
    "mission:sizing:dISA": 10.0,
    "mission:sizing:main_route:takeoff:altitude": 100.0,
}


def _problem(pattern="NPNP", **values):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ft", HybridFaultTolerance(spin_pattern=pattern), promotes=["*"])
    prob.setup()
    prob.set_val("data:propulsion:multirotor:propeller:number", float(len(pattern)))
    for name, value in {**DESIGN, **values}.items():
        prob.set_val(name, value)
    return prob


@pytest.fixture(scope="module")
def quad():
    prob = _problem()
    prob.run_model()
    return prob


@pytest.fixture(scope="module")
def coaxial():
    prob = _problem("NPPNNPPN")
    prob.run_model()
    return prob


def test_quad_tolerates_no_lift_rotor_loss_and_the_aileron_locks(quad):
    get = quad.get_val
    assert get(f"{FT}:case_count")[0] == 14
    np.testing.assert_array_equal(get(f"{FT}:hover:rotor_loss:index"), 0.0)  # a quad: Du et al.
    np.testing.assert_array_equal(get(f"{FT}:hover:rotor_loss:sizable"), 0.0)
    assert get(f"{FT}:hover:thrust_weight_ratio:required")[0] == 0.0
    # cruise: ail_r ±, ail_l ± pass; an elevator half or the rudder locked at full deflection never
    np.testing.assert_array_equal(get(f"{FT}:cruise:surface_lock:sizable"), [1, 1, 1, 1, 0, 0, 0, 0, 0, 0])
    assert get(f"{FT}:tolerated_count")[0] == 4 and get(f"{FT}:sizable_count")[0] == 4
    ratio = get(f"{FT}:cruise:surface_lock:margin_ratio")
    assert get(f"{FT}:margin_ratio:sizable_min")[0] == pytest.approx(ratio[:4].min(), rel=1e-12)
    assert get(f"{FT}:cruise:margin_ratio:sizable_min")[0] == pytest.approx(ratio[:4].min(), rel=1e-12)
    tw = 4 * 47.8074 / (15.0 * 9.80665)
    assert get(f"{FT}:hover:thrust_weight_ratio")[0] == pytest.approx(tw, rel=1e-12)
    assert get(f"{FT}:cruise:air_density")[0] == pytest.approx(fts_isa(150.0, 10.0), rel=1e-12)


def fts_isa(h, dt):
    from ftsizing.model.physics.atmosphere import isa_air_density

    return float(isa_air_density(h, dt))


def test_coaxial_arms_make_every_rotor_loss_sizable_and_need_more_thrust(coaxial):
    get = coaxial.get_val
    assert get(f"{FT}:case_count")[0] == 18
    np.testing.assert_array_equal(get(f"{FT}:hover:rotor_loss:sizable"), 1.0)
    k = get(f"{FT}:hover:thrust_scale:required")[0]
    assert 0 < k < 3
    assert get(f"{FT}:hover:thrust_weight_ratio:required")[0] == pytest.approx(
        k * get(f"{FT}:hover:thrust_weight_ratio")[0], rel=1e-12
    )
    assert get(f"{FT}:hover:propeller:thrust:required")[0] == pytest.approx(k * 47.8074, rel=1e-12)
    tw = get(f"{FT}:hover:thrust_weight_ratio")[0]
    assert get(f"{FT}:hover:thrust_weight_ratio:margin")[0] == pytest.approx(tw * (1 - k), rel=1e-12)
    # the T/W margin and the margin ratio agree in sign: the rotor losses pass at this T/W
    assert get(f"{FT}:hover:rotor_loss:margin_ratio").min() > 0 and k < 1


def _equivalent_quadplane(tmp_path, pattern):
    """The same design written by hand as a ftsizing quadplane model (docs/estimation.md)."""
    d = DESIGN
    cog = d["data:stability:CoG:x"]
    wing_ac = d["data:geometry:wing:MAC:LE:x"] + 0.25 * d["data:geometry:wing:MAC:length"]
    xf = cog - d["data:geometry:multirotor:propeller:x:front"]
    xr = cog - d["data:geometry:multirotor:propeller:x:rear"]
    y = d["data:geometry:multirotor:propeller:y"]
    spins = [1 if c == "P" else -1 for c in pattern]
    arms = [(xf, y), (xr, y), (xr, -y), (xf, -y)]
    per = len(spins) // 4
    rotors = [{"name": "pusher", "role": "forward", "spin": 1}]
    rotors += [
        {"name": f"lift{i}", "role": "vtol", "x_m": arms[i // per][0], "y_m": arms[i // per][1], "spin": s}
        for i, s in enumerate(spins)
    ]
    names = ("surface", "span", "lambda")
    inputs = {
        k: {"value": d[k]}
        for k in (
            "data:geometry:wing:surface",
            "data:geometry:wing:span",
            "data:geometry:wing:MAC:length",
            "data:aerodynamics:CD0",
            "data:aerodynamics:CDi:e",
            "data:weight:mtow",
            "data:propulsion:multirotor:propeller:thrust:takeoff",
            "data:propulsion:multirotor:propeller:torque:takeoff",
        )
    }
    units = {"surface": "m**2", "span": "m", "MAC:length": "m", "mtow": "kg", "takeoff": "N"}
    for k, q in inputs.items():
        tail = k.rsplit(":", 1)[1]
        q["units"] = "N*m" if "torque" in k else ("m" if "MAC" in k else units.get(tail))
    for t in ("horizontal", "vertical"):
        p = f"data:geometry:tail:{t}"
        inputs.update(
            {
                f"{p}:{n}": {"value": d[f"{p}:{n}"], "units": {"surface": "m**2", "span": "m"}.get(n)}
                for n in names
            }
        )
        inputs[f"{p}:arm"] = {"value": d[f"{p}:arm"] + wing_ac - cog, "units": "m"}
    inputs["data:geometry:wing:lambda"] = {"value": 1.0}
    inputs["data:propulsion:fixedwing:propeller:thrust:max"] = {
        "value": d["data:propulsion:fixedwing:propeller:thrust:climb"],
        "units": "N",
    }
    inputs["data:propulsion:fixedwing:propeller:torque_to_thrust"] = {
        "value": d["data:propulsion:fixedwing:propeller:torque:climb"]
        / d["data:propulsion:fixedwing:propeller:thrust:climb"],
        "units": "m",
    }
    for k, value in (
        ("wing:aileron", (0.25, 0.5, 0.95)),
        ("tail:horizontal:elevator", (0.3, 0.0, 1.0)),
        ("tail:vertical:rudder", (0.35, 0.0, 1.0)),
    ):  # the block's documented defaults
        for field, x in zip(("chord_ratio", "span_ratio:inner", "span_ratio:outer"), value):
            inputs[f"data:geometry:{k}:{field}"] = {"value": x}
    inputs["data:environment:air_density"] = {"value": fts_isa(150.0, 10.0), "units": "kg/m**3"}
    for k in ("Ixx", "Iyy", "Izz"):
        inputs[f"data:weight:inertia:{k}"] = {"value": 1.0, "units": "kg*m**2"}
    model = {
        "configuration": "quadplane",
        "name": "fastuav_hybrid_by_hand",
        "inputs": inputs,
        "surfaces": [
            {"name": "ail_r", "type": "aileron", "side": "right"},
            {"name": "ail_l", "type": "aileron", "side": "left"},
            {"name": "elev_r", "type": "elevator", "side": "right"},
            {"name": "elev_l", "type": "elevator", "side": "left"},
            {"name": "rudder", "type": "rudder"},
        ],
        "rotors": rotors,
        "conditions": [{"name": "cruise", "speed_m_s": 16.0}, {"name": "hover", "speed_m_s": 0.0}],
    }
    path = tmp_path / "by_hand.yaml"
    with path.open("w") as stream:
        YAML(typ="safe").dump(model, stream)
    return fts.load_vehicle(path)


@pytest.mark.parametrize("pattern", ["NPNP", "NPPNNPPN"])
def test_margins_are_ftsizing_own_assess_of_the_equivalent_quadplane(tmp_path, pattern, quad, coaxial):
    """Slow obvious route: the same design as a quadplane model file, every case by ``assess``."""
    prob = quad if pattern == "NPNP" else coaxial
    v = _equivalent_quadplane(tmp_path, pattern)  # at cruise, its first condition
    fw = v.subset(["ail_r", "ail_l", "elev_r", "elev_l", "rudder", "pusher"])
    hover_cases, cruise_cases = case_names(pattern)
    cruise = [fts.assess(fw, c, index="xacai").xacai for c in cruise_cases]
    np.testing.assert_allclose(prob.get_val(f"{FT}:cruise:surface_lock:index"), cruise, rtol=1e-9, atol=1e-12)
    ref_c = fts.xacai(fw.Bl, fw.Bnl, fw.lower, fw.upper, fw.u0).value
    assert prob.get_val(f"{FT}:cruise:reference_index")[0] == pytest.approx(ref_c, rel=1e-9)
    lift = [n for n in v.names if n.startswith("lift")]
    hv = v.design.at(0.0).subset(lift)
    names = [c.split(":")[0] for c in hover_cases]
    hover = [fts.assess(hv, f"{lift[i]}:loss", index="exact").authority for i in range(len(names))]
    np.testing.assert_allclose(prob.get_val(f"{FT}:hover:rotor_loss:index"), hover, rtol=1e-9, atol=1e-12)
    ref_h = fts.exact_index(hv.Bl, hv.Bnl, hv.lower, hv.upper, hv.u0, rtol=0.0).value
    assert prob.get_val(f"{FT}:hover:reference_index")[0] == pytest.approx(ref_h, rel=1e-9)


def test_partials_of_every_box_match_finite_differences(coaxial):
    """Per box: analytic (index gradients + complex step of the estimate + implicit k*, ISA,
    T/W, the smallest ratio) against central FD."""
    data = coaxial.check_partials(
        out_stream=None, method="fd", step=1e-7, form="central", step_calc="rel_avg"
    )
    boxes = {"hover_air_density", "cruise_air_density", "hover", "cruise", "thrust_requirement", "summary"}
    assert {name.split(".")[-1] for name in data} == boxes
    checked = dict.fromkeys(boxes, 0)
    for box, partials in data.items():
        for (of, wrt), d in partials.items():
            if "span_ratio:inner" in wrt or "J_fwd" not in d:  # at 0 a central step leaves the strip's
                continue  # domain; undeclared: the piecewise-constant counts, masks and driving rotor
            fd, an = d["J_fd"], d["J_fwd"]
            scale = max(1e-6, np.max(np.abs(fd)))
            np.testing.assert_allclose(an, fd, atol=1e-6 + 2e-4 * scale, err_msg=f"{box}: {of} / {wrt}")
            checked[box.split(".")[-1]] += np.count_nonzero(fd)
    assert all(checked.values()), checked
    assert sum(checked.values()) > 300


def test_totals_of_the_group_match_finite_differences(coaxial):
    """The boxes chained by the group: total derivatives of the constraints against central FD."""
    ofs = [f"{FT}:margin_ratio:sizable_min", f"{FT}:hover:thrust_weight_ratio:margin"]
    ofs += [f"{FT}:cruise:margin_ratio:sizable_min", f"{FT}:hover:thrust_scale:required"]
    wrt = [
        "data:propulsion:multirotor:propeller:thrust:takeoff",
        "data:weight:mtow",
        "data:stability:CoG:x",
        "mission:sizing:main_route:cruise:altitude",
        "mission:sizing:dISA",
        f"{FT}:requirement:alpha",
    ]
    data = coaxial.check_totals(of=ofs, wrt=wrt, method="fd", form="central", step=1e-6, out_stream=None)
    assert len(data) == len(ofs) * len(wrt)
    for key, d in data.items():
        fd, an = d["J_fd"], d["J_rev"] if "J_rev" in d else d["J_fwd"]  # OpenMDAO picks the mode
        np.testing.assert_allclose(an, fd, atol=1e-6 + 2e-4 * max(1e-6, np.max(np.abs(fd))), err_msg=str(key))


@pytest.mark.parametrize("k", [0.0, 1.3])
def test_thrust_requirement_box_by_hand(k):
    """T/W = N T / (MTOW g); k* scales thrust and T/W; the T/W margin is 0 when k* = 0."""
    from ftsizing.plugin.fastuav.hybrid import HoverThrustRequirement

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("tw", HoverThrustRequirement(n_lift=4), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    prob.set_val("data:propulsion:multirotor:propeller:thrust:takeoff", 40.0)
    prob.set_val("data:weight:mtow", 12.0)
    prob.set_val(f"{FT}:hover:thrust_scale:required", k)
    prob.run_model()
    tw = 4 * 40.0 / (12.0 * 9.80665)
    assert prob.get_val(f"{FT}:hover:thrust_weight_ratio")[0] == pytest.approx(tw, rel=1e-15)
    assert prob.get_val(f"{FT}:hover:thrust_weight_ratio:required")[0] == pytest.approx(k * tw, rel=1e-15)
    assert prob.get_val(f"{FT}:hover:propeller:thrust:required")[0] == pytest.approx(k * 40.0, rel=1e-15)
    margin = prob.get_val(f"{FT}:hover:thrust_weight_ratio:margin")[0]
    assert margin == (pytest.approx(tw * (1 - k), rel=1e-15) if k else 0.0)
    for (of, wrt), d in prob.check_partials(method="cs", out_stream=None)["tw"].items():
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], rtol=1e-12, atol=1e-14, err_msg=f"{of} / {wrt}")


def test_case_summary_box_counts_and_takes_the_smallest_sizable_ratio():
    """Hover first, then cruise; a case with index 0 or a ρ_ref <= 0 is not tolerated."""
    from ftsizing.plugin.fastuav.hybrid import CaseSummary

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("s", CaseSummary(n_hover=2, n_cruise=3), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    values = {
        "hover:reference_index": 2.0,
        "hover:rotor_loss:index": [0.0, 1.0],
        "hover:rotor_loss:margin": [0.0, 0.5],
        "hover:rotor_loss:margin_ratio": [0.0, 0.25],
        "hover:rotor_loss:sizable": [0.0, 1.0],
        "cruise:reference_index": 1.0,
        "cruise:surface_lock:index": [0.1, 0.5, 0.3],
        "cruise:surface_lock:margin": [-0.15, 0.25, 0.05],
        "cruise:surface_lock:margin_ratio": [-0.15, 0.25, 0.05],
        "cruise:surface_lock:sizable": [0.0, 1.0, 1.0],
    }
    for name, value in values.items():
        prob.set_val(f"{FT}:{name}", value)
    prob.run_model()
    # tolerated: hover rotor 2 (rotor 1 has index 0), cruise locks 2 and 3
    assert prob.get_val(f"{FT}:tolerated_count")[0] == 3
    assert prob.get_val(f"{FT}:sizable_count")[0] == 3 and prob.get_val(f"{FT}:case_count")[0] == 5
    assert prob.get_val(f"{FT}:margin_ratio:sizable_min")[0] == 0.05  # cruise lock 3, not lock 1
    partials = prob.check_partials(method="cs", out_stream=None)["s"]
    d = partials[f"{FT}:margin_ratio:sizable_min", f"{FT}:cruise:surface_lock:margin_ratio"]
    np.testing.assert_array_equal(d["J_fwd"], [[0.0, 0.0, 1.0]])
    for key, d in partials.items():
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], atol=1e-14, err_msg=str(key))


def test_constraint_gradient_says_more_lift_thrust_helps_the_coaxial_rotor_losses(coaxial):
    prob = _problem("NPPNNPPN", **{"data:propulsion:multirotor:propeller:thrust:takeoff": 25.0})
    prob.run_model()
    assert prob.get_val(f"{FT}:margin_ratio:sizable_min")[0] < 0  # below the required T/W 1.53
    assert prob.get_val(f"{FT}:hover:thrust_weight_ratio:margin")[0] < 0
    thrust = "data:propulsion:multirotor:propeller:thrust:takeoff"
    J = prob.compute_totals(
        [f"{FT}:margin_ratio:sizable_min", f"{FT}:hover:thrust_weight_ratio:margin"], [thrust]
    )
    assert J[f"{FT}:margin_ratio:sizable_min", thrust] > 0
    assert J[f"{FT}:hover:thrust_weight_ratio:margin", thrust] > 0


@pytest.mark.parametrize(
    "pattern, values, field",
    [
        ("NPN", {}, "spin_pattern"),
        ("NPXP", {}, "spin_pattern"),
        ("NPNP", {"data:propulsion:multirotor:propeller:number": 8.0}, "propeller:number"),
        ("NPNP", {"data:geometry:wing:aileron:chord_ratio": 1.5}, "aileron:chord_ratio"),
        (
            "NPNP",
            {
                "data:geometry:tail:vertical:rudder:span_ratio:inner": 0.8,
                "data:geometry:tail:vertical:rudder:span_ratio:outer": 0.5,
            },
            "rudder:span_ratio",
        ),
        ("NPNP", {"data:stability:CoG:x": np.nan}, "CoG:x"),
    ],
)
def test_bad_options_and_inputs_are_named(pattern, values, field):
    with pytest.raises(InputError, match=field.replace(":", ".?")):
        prob = _problem(pattern, **values)
        prob.run_model()


# ---------------------------------------------------------------- inside FAST-UAV
def _shipped() -> dict:
    text = (importlib.resources.files("ftsizing.plugin.configurations") / CONF).read_text(encoding="utf-8")
    return YAML(typ="safe").load(text)


@needs_fastuav
def test_shipped_configuration_is_fastuav_hybrid_mdo_plus_one_block():
    ours, theirs = _shipped(), fastuav_files.resolved_configuration("hybrid_mdo.yaml")
    assert "connections" not in ours
    model = dict(ours["model"])
    assert model.pop("fault_tolerance")["id"] == BLOCK_ID
    names = list(ours["model"])
    assert model.pop("control_surfaces") == {"id": "ftsizing.fastuav.control_surfaces"}
    assert names.index("control_surfaces") < names.index("mtow")  # FAST-UAV's one pass sums it
    assert list(with_hybrid_systems(theirs)["model"]) == names
    mission = model["performance"]["missions"]
    assert mission == {"id": "ftsizing.fastuav.mission", "file_path": "fastuav::missions_hybrid.yaml"}
    model["performance"]["missions"] = theirs["model"]["performance"]["missions"]
    assert model == theirs["model"] and ours["driver"] == theirs["driver"]
    opt, ref = ours["optimization"], theirs["optimization"]
    assert [d for d in opt["design_variables"] if d not in ref["design_variables"]] == [
        {"name": "mission:sizing:thrust_weight_ratio:multirotor", "lower": 1.3, "upper": 3.0}
    ]
    assert [c["name"] for c in opt["constraints"] if c not in ref["constraints"]] == [
        f"{FT}:hover:thrust_weight_ratio:margin",
        f"{FT}:cruise:margin_ratio:sizable_min",
    ]
    assert len(opt["constraints"]) - 2 == len(ref["constraints"])
    assert len(opt["design_variables"]) - 1 == len(ref["design_variables"])
    assert opt["objective"] == ref["objective"]


def _evaluate(folder: Path, add_model, inputs=None):
    import fastoad.api as oad
    from fastoad.io import DataFile

    folder.mkdir()
    conf = folder / "conf.yaml"
    data = fastuav_files.resolved_configuration("hybrid_mdo.yaml")
    if add_model:
        data = with_hybrid_systems(data)  # the two systems, where the shipped configuration has them
    with conf.open("w") as stream:
        YAML(typ="safe").dump(data, stream)
    oad.generate_inputs(str(conf), str(fastuav_files.source_file(SOURCE)), overwrite=True)
    if inputs:
        data = DataFile(str(folder / "problem_inputs.xml"))
        for name, value in inputs.items():
            data[name].value = [value]
        data.save()
    oad.evaluate_problem(str(conf), overwrite=True)
    return DataFile(str(folder / "problem_outputs.xml"))


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory):
    if not fastuav_files.available():
        pytest.skip("FAST-UAV is not installed")
    d = tmp_path_factory.mktemp("fastuav_hybrid")
    block = True
    massless = {f"{FT}:control_surfaces:servo:mass": 0.0, f"{FT}:control_surfaces:areal_mass": 0.0}
    return (
        _evaluate(d / "own", None),
        _evaluate(d / "massless", block, massless),
        _evaluate(d / "combined", block),
    )


@needs_fastuav
def test_block_leaves_fastuav_outputs_unchanged_when_the_surfaces_weigh_nothing(evaluated):
    own, massless, _ = evaluated
    for var in own:
        np.testing.assert_allclose(massless[var.name].value, var.value, rtol=1e-12, atol=0, err_msg=var.name)
    added = sorted(set(massless.names()) - set(own.names()))
    assert added and all(n.startswith(FT) or n in SURFACE_DEFAULTS for n in added), added
    assert set(SURFACE_DEFAULTS) <= set(added)  # the control surfaces, as data: inputs


@needs_fastuav
def test_surfaces_mass_enters_fastuav_mtow_through_misc_mass(evaluated):
    own, _, combined = evaluated
    misc = combined["data:weight:misc:mass"].value[0]
    assert misc == pytest.approx(combined[f"{FT}:control_surfaces:mass"].value[0], rel=1e-12) and misc > 0
    # FAST-UAV's sizing scenarios use its MTOW guess, so at eval the MTOW moves by the mass alone
    moved = combined["data:weight:mtow"].value[0] - own["data:weight:mtow"].value[0]
    assert moved == pytest.approx(misc, rel=1e-9)


@needs_fastuav
def test_xml_round_trip_holds_no_nan(evaluated, tmp_path):
    assert len(check_xml_round_trip(evaluated[2], tmp_path / "round_trip.xml", FT)) > 20


@needs_fastuav
@pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")
def test_fastoad_eval_runs_the_shipped_configuration(tmp_path):
    from fastoad.io import DataFile

    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", str(fastuav_files.source_file(SOURCE)), "-f", cwd=tmp_path)
    fastoad("eval", "conf.yaml", "-f", cwd=tmp_path)
    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    assert out[f"{FT}:case_count"].value[0] == 14
    assert out[f"{FT}:hover:rotor_loss:sizable"].value == [0.0] * 4
    assert np.isfinite(out["data:weight:mtow"].value[0])


@pytest.mark.slow
@needs_fastuav
@pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")
def test_fastoad_optim_of_the_shipped_configuration(tmp_path):
    """FAST-UAV's quad has no sizable rotor loss and its aileron locks pass: T/W stays at 1.3.

    ``fastoad optim`` takes 60-75 s through the CLI on 2 loaded cores (slow, like the M600's).
    """
    from fastoad.io import DataFile

    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", str(fastuav_files.source_file(SOURCE)), "-f", cwd=tmp_path)
    log = fastoad("optim", "conf.yaml", "-f", cwd=tmp_path, timeout=1800)
    assert "Optimization Complete" in log and "terminated successfully" in log
    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    assert out["data:weight:mtow"].value[0] == pytest.approx(15.0, rel=1e-6)  # FAST-UAV's requirement
    assert out["mission:sizing:thrust_weight_ratio:multirotor"].value[0] == pytest.approx(1.3, rel=1e-6)
    assert out[f"{FT}:margin_ratio:sizable_min"].value[0] >= -1e-6
    assert out[f"{FT}:cruise:margin_ratio:sizable_min"].value[0] >= -1e-6
    assert out[f"{FT}:hover:thrust_weight_ratio:margin"].value[0] == 0.0  # no rotor loss sizable
    assert out[f"{FT}:sizable_count"].value[0] == 4  # the four aileron locks
    assert out["data:weight:misc:mass"].value[0] == pytest.approx(out[f"{FT}:control_surfaces:mass"].value[0])


def test_control_surfaces_area_and_mass_by_hand():
    """Rectangular wing: each aileron 0.25 × 0.45 of a semi-wing; full-span elevator and rudder."""
    from ftsizing.plugin.fastuav.control_surfaces import ControlSurfacesMass

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("cs", ControlSurfacesMass(), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    for name, value in DESIGN.items():
        if name in prob.model.cs._var_rel_names["input"]:
            prob.set_val(name, value)
    prob.set_val(f"{FT}:misc:mass:other", 0.2)
    prob.run_model()
    S, S_ht, S_vt = (
        DESIGN[f"data:geometry:{k}:surface"] for k in ("wing", "tail:horizontal", "tail:vertical")
    )
    area = 2 * 0.25 * 0.45 * S / 2 + 0.3 * S_ht + 0.35 * S_vt
    assert prob.get_val(f"{FT}:control_surfaces:area")[0] == pytest.approx(area, rel=1e-12)
    mass = 5 * 0.055 + 0.5 * area
    assert prob.get_val(f"{FT}:control_surfaces:mass")[0] == pytest.approx(mass, rel=1e-12)
    assert prob.get_val("data:weight:misc:mass")[0] == pytest.approx(mass + 0.2, rel=1e-12)
    data = prob.check_partials(out_stream=None, method="fd", step=1e-7, form="central")["cs"]
    for (of, wrt), d in data.items():
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], atol=1e-6, err_msg=f"{of} / {wrt}")


def test_hybrid_systems_go_where_fastuav_sums_the_mass():
    conf = {"model": {"geometry": {}, "mtow": {}, "performance": {}}}
    out = with_hybrid_systems(conf, spin_pattern="NPPNNPPN")
    assert list(out["model"]) == ["geometry", "control_surfaces", "mtow", "performance", "fault_tolerance"]
    assert out["model"]["fault_tolerance"] == {"id": BLOCK_ID, "spin_pattern": "NPPNNPPN"}
    assert list(with_hybrid_systems(out)["model"]) == list(out["model"])  # placed once
