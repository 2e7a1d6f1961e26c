"""ftsizing inside FAST-UAV, fixed wing: the block, the shipped configuration, eval, XML.

The block's numerics need OpenMDAO only; the FAST-UAV runs are skipped when FAST-UAV is
not installed (``.ci/run`` installs the extra, so CI runs them).
"""

import importlib.resources
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
from ruamel.yaml import YAML

from fastoad_cli import FASTOAD, check_xml_round_trip, fastoad
from ftsizing.plugin.fastuav import files as fastuav_files
from ftsizing.plugin.fastuav.fixedwing import (
    FT,
    FixedwingFaultTolerance,
    lock_names,
    with_fixedwing_system,
)
from ftsizing.plugin.fastuav.names import SURFACE_DEFAULTS

needs_fastuav = pytest.mark.skipif(
    not fastuav_files.available(), reason="FAST-UAV is not installed (pip install -e '.[fastuav]')"
)
CONF = "fastuav_fixedwing_fault_tolerance.yaml"
SOURCE = "problem_inputs_FW.xml"
BLOCK_ID = "ftsizing.fastuav.fixedwing_fault_tolerance"
#: FAST-UAV's inputs the block reads, as FAST-UAV's fixed-wing outputs name them
READ = (
    "data:geometry:wing:surface",
    "data:geometry:wing:span",
    "data:geometry:tail:horizontal:arm",
    "data:stability:CoG:x",
    "data:propulsion:fixedwing:propeller:thrust:climb",
    "data:aerodynamics:CD0",
    "data:weight:mtow",
    "mission:sizing:main_route:cruise:speed:fixedwing",
)


def _evaluate(folder: Path, add_block: bool):
    import fastoad.api as oad
    from fastoad.io import DataFile

    folder.mkdir()
    conf = folder / "conf.yaml"
    data = fastuav_files.resolved_configuration("fixedwing_mdo.yaml")
    if add_block:
        data = with_fixedwing_system(data)
    with conf.open("w") as stream:
        YAML(typ="safe").dump(data, stream)
    oad.generate_inputs(str(conf), str(fastuav_files.source_file(SOURCE)), overwrite=True)
    oad.evaluate_problem(str(conf), overwrite=True)
    return DataFile(str(folder / "problem_outputs.xml"))


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory):
    if not fastuav_files.available():
        pytest.skip("FAST-UAV is not installed")
    d = tmp_path_factory.mktemp("fastuav_fixedwing")
    return _evaluate(d / "own", False), _evaluate(d / "block", True)


@needs_fastuav
def test_block_adds_its_outputs_and_changes_nothing_of_fastuavs(evaluated):
    own, block = evaluated
    for var in own:
        np.testing.assert_allclose(block[var.name].value, var.value, rtol=1e-12, atol=0, err_msg=var.name)
    added = sorted(set(block.names()) - set(own.names()))
    assert added and all(n.startswith(FT) or n in SURFACE_DEFAULTS for n in added), added
    assert all(n in own.names() for n in READ)  # the block reads FAST-UAV's own names


@needs_fastuav
def test_the_evaluated_design_cannot_hold_its_cruise_and_the_block_says_why(evaluated):
    """FAST-UAV's fixed wing evaluated at its source inputs (before ``fastoad optim``): the
    pusher's climb thrust is below the cruise drag of FAST-UAV's own polar, q S (C_D0 + C_L²/(π e A)),
    so u0 lies outside the attainable set: ρ_ref < 0, every ratio −1, no lock sizable."""
    from scipy.constants import g as G

    from ftsizing.model.estimation import cruise_drag

    _, out = evaluated
    n = len(lock_names())
    assert out[f"{FT}:case_count"].value[0] == n == 10
    v = {name: out[name].value[0] for name in out.names()}
    wing = v["data:geometry:wing:surface"], v["data:geometry:wing:span"]
    rho = v[f"{FT}:cruise:air_density"]
    speed = v["mission:sizing:main_route:cruise:speed:fixedwing"]
    drag = cruise_drag(
        v["data:weight:mtow"], G, speed, rho, *wing, v["data:aerodynamics:CD0"], v["data:aerodynamics:CDi:e"]
    )
    assert v["data:propulsion:fixedwing:propeller:thrust:climb"] < drag
    assert v[f"{FT}:cruise:reference_index"] < 0
    assert out[f"{FT}:cruise:surface_lock:margin_ratio"].value == [-1.0] * n
    assert out[f"{FT}:sizable_count"].value[0] == 0 and out[f"{FT}:tolerated_count"].value[0] == 0


def _block_on(values):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ft", FixedwingFaultTolerance(), promotes=["*"])
    prob.setup()
    for name, value in values.items():
        if "multirotor" not in name and "takeoff" not in name:  # the hybrid's lift rotors
            prob.set_val(name, value)
    prob.run_model()
    return prob


def test_an_optimised_fastuav_airframe_tolerates_its_aileron_locks():
    """FAST-UAV's optimised hybrid airframe (wing, tails, pusher: the same names as its fixed
    wing's) as a fixed wing: healthy authority; each aileron lock is sizable (the other aileron
    and the elevators hold the roll), a rudder lock is not (nothing else yaws)."""
    from test_fastuav_hybrid import DESIGN

    prob = _block_on(DESIGN)
    assert prob.get_val(f"{FT}:cruise:reference_index")[0] > 0
    sizable = prob.get_val(f"{FT}:cruise:surface_lock:sizable")
    assert sizable[:4].tolist() == [1.0] * 4 and sizable[8:].tolist() == [0.0, 0.0]
    ratio = prob.get_val(f"{FT}:cruise:surface_lock:margin_ratio")
    assert prob.get_val(f"{FT}:cruise:margin_ratio:sizable_min")[0] == pytest.approx(ratio[:4].min())
    assert prob.get_val(f"{FT}:sizable_count")[0] == sizable.sum()


@needs_fastuav
def test_xml_round_trip_holds_no_nan(evaluated, tmp_path):
    assert len(check_xml_round_trip(evaluated[1], tmp_path / "round_trip.xml", FT)) >= 10


def test_partials_of_the_block_match_finite_differences():
    """The cruise box (XACAI gradient + complex step of the estimate) and the ISA box, central FD."""
    from test_fastuav_hybrid import DESIGN

    prob = _block_on(DESIGN)
    data = prob.check_partials(out_stream=None, method="fd", step=1e-7, form="central", step_calc="rel_avg")
    checked = 0
    for box, partials in data.items():
        for (of, wrt), d in partials.items():
            if "span_ratio:inner" in wrt or "J_fwd" not in d:  # at 0 a step leaves the strip; counts
                continue
            fd, an = d["J_fd"], d["J_fwd"]
            scale = max(1e-6, np.max(np.abs(fd)))
            np.testing.assert_allclose(an, fd, atol=1e-6 + 2e-4 * scale, err_msg=f"{box}: {of} / {wrt}")
            checked += np.count_nonzero(fd)
    assert checked > 100


def _shipped() -> dict:
    text = (importlib.resources.files("ftsizing.plugin.configurations") / CONF).read_text(encoding="utf-8")
    return YAML(typ="safe").load(text)


@needs_fastuav
def test_shipped_configuration_is_fastuav_fixedwing_mdo_plus_one_block():
    ours, theirs = _shipped(), fastuav_files.resolved_configuration("fixedwing_mdo.yaml")
    assert "connections" not in ours
    model = dict(ours["model"])
    assert model.pop("fault_tolerance")["id"] == BLOCK_ID
    assert list(with_fixedwing_system(theirs)["model"]) == list(ours["model"])
    mission = model["performance"]["missions"]
    assert mission == {"id": "ftsizing.fastuav.mission", "file_path": "fastuav::missions_fixedwing.yaml"}
    model["performance"]["missions"] = theirs["model"]["performance"]["missions"]
    assert model == theirs["model"] and ours["driver"] == theirs["driver"]
    opt, ref = ours["optimization"], theirs["optimization"]
    assert opt["design_variables"] == ref["design_variables"] and opt["objective"] == ref["objective"]
    assert [c for c in opt["constraints"] if c not in ref["constraints"]] == [
        {"name": f"{FT}:cruise:margin_ratio:sizable_min", "lower": 0.0}
    ]


@needs_fastuav
@pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")
def test_fastoad_finds_the_configuration_and_the_block(tmp_path):
    """``gen_conf -p ftsizing -s`` finds the shipped file (``plugin_info`` cuts its list of
    configurations to the table's width); ``list_modules`` lists the block."""
    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=tmp_path)
    assert (
        YAML(typ="safe").load((tmp_path / "conf.yaml").read_text())["model"]["fault_tolerance"]["id"]
        == BLOCK_ID
    )
    assert "| ftsizing" in fastoad("plugin_info", cwd=tmp_path)
    assert f"| {BLOCK_ID} " in fastoad("list_modules", cwd=tmp_path)
