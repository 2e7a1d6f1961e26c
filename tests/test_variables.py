"""One variables module: every FAST-OAD name the loop declares is described there, with its unit.

:mod:`ftsizing.io.variables` holds each name once, FAST-UAV's where FAST-UAV has
the quantity; FAST-OAD's ``variable_descriptions.txt`` is written from it.
"""

import warnings
from pathlib import Path

import openmdao.api as om
import pytest

from ftsizing import load_scenario
from ftsizing.io import variables as V
from ftsizing.mdao import FaultTolerantSizing, load_setup

ROOT = Path(__file__).resolve().parents[1]
DESCRIPTIONS = ROOT / "src" / "ftsizing" / "plugin" / "models" / "variable_descriptions.txt"


def test_the_descriptions_file_is_written_from_the_module():
    assert DESCRIPTIONS.read_text(encoding="utf-8") == V.variable_descriptions_text(), (
        "variable_descriptions.txt is out of date: run python tools/make_variable_docs.py"
    )


def test_a_name_declared_twice_is_refused():
    with pytest.raises(ValueError, match="declared twice"):
        V._var(V.MTOW, "kg", "a second MTOW")


def test_the_descriptions_file_names_each_variable_once():
    names = [line.split(" || ")[0] for line in V.variable_descriptions_text().splitlines() if " || " in line]
    assert len(names) == len(set(names))
    assert {
        V.MTOW,
        V.WING_AREA,
        V.HORIZONTAL_TAIL_AREA,
        "data:geometry:tail:horizontal:elevator:area",
    } <= set(names)


@pytest.mark.parametrize(
    "scenario",
    [
        "paper_case_study",
        ROOT / "scenarios" / "fixed_wing_design.yaml",
        ROOT / "scenarios" / "m600_hexacopter_hover.yaml",
        ROOT / "scenarios" / "hybrid_hover_cruise.yaml",
    ],
)
def test_every_variable_of_the_loop_is_in_the_module_with_its_units(scenario):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("loop", FaultTolerantSizing(setup=load_setup(scenario)), promotes=["*"])
    prob.setup()
    meta = prob.model.get_io_metadata(metadata_keys=["units"], get_remote=True)
    seen = {m["prom_name"]: m["units"] for m in meta.values() if m["prom_name"].startswith("data:")}
    assert seen, "the loop declares no FAST-OAD variable"
    unknown, wrong_units = [], []
    for name, units in sorted(seen.items()):
        try:
            v = V.describe(name)
        except KeyError:
            unknown.append(name)
            continue
        if v.units != units:
            wrong_units.append((name, units, v.units))
    assert unknown == []
    assert wrong_units == []


def test_describe_finds_a_multipoint_copy_and_refuses_an_unknown_name():
    assert V.describe("data:control:hover:nominal_effort") is V.VARIABLES[V.U0]
    assert V.describe("data:sizing:cruise:cases:K") is V.VARIABLES[V.K_CASES]
    with pytest.raises(KeyError):
        V.describe("data:control:hover:not_a_variable")


def test_every_new_name_of_a_renamed_variable_is_described():
    for old, new in V.RENAMED.items():
        V.describe(new)
        with pytest.raises(KeyError):
            V.describe(old)


def test_a_scenario_with_old_variable_names_loads_with_one_warning_each(tmp_path):
    text = (ROOT / "scenarios" / "paper_case_study.yaml").read_text(encoding="utf-8")
    old = text.replace(V.MTOW, "data:weight:aircraft:MTOW").replace(
        V.VERTICAL_TAIL_AREA, "data:geometry:vertical_tail:area"
    )
    assert old != text
    path = tmp_path / "old_names.yaml"
    path.write_text(old, encoding="utf-8")
    with pytest.warns(DeprecationWarning) as caught:
        scenario = load_scenario(path)
    messages = sorted(str(w.message) for w in caught)
    assert all(m.startswith(f"{path}: ") for m in messages)
    assert any(m.endswith(f"data:weight:aircraft:MTOW is now {V.MTOW}") for m in messages)
    assert any(
        m.endswith(f"data:geometry:vertical_tail:area is now {V.VERTICAL_TAIL_AREA}") for m in messages
    )
    opt = scenario.mdao.optimisation
    assert opt.objective.name == V.MTOW
    assert V.VERTICAL_TAIL_AREA in [v.name for v in opt.design_variables]
    assert V.MTOW in scenario.doe.responses


def test_a_current_scenario_loads_without_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scenario("paper_case_study")
