"""The required set in the outputs: console, required_set.json (by its schema), CSV, figure, report.

Also the per-condition sets of a scenario over hover and cruise: each condition's verdict
reads its own set.
"""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

import ftsizing as fts
from conftest import scenario_with
from ftsizing.controllability.indices.required_set import required_set_index
from output_validation import check_file, check_run_directory


@pytest.fixture(scope="module")
def y6_run(tmp_path_factory):
    from ftsizing.cli.main import main

    folder = tmp_path_factory.mktemp("y6") / "run"
    status = main(["size", "y6_coaxial_hover", "--out", str(folder)])
    return status, folder


def test_the_size_command_writes_lambda_and_margins(y6_run, capsys):
    status, folder = y6_run
    assert status == 0
    doc = check_file(folder / "required_set.json")  # validated against its schema
    checked = check_run_directory(folder, "size")
    assert "required_set.json" in checked and "required_set.csv" in checked
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    sizing = json.loads((folder / "sizing.json").read_text(encoding="utf-8"))
    assert len(doc["cases"]) == 6 == len(sizing["cases"][0]["scenarios"])
    for row, sc in zip(doc["cases"], sizing["cases"][0]["scenarios"]):
        case = fts.FailureCase.parse(row["failure"])
        fs = case.failed_system(veh)
        K = np.array([sc["K"][n] for n in veh.names])[fs.live]
        lam = required_set_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0, R)
        assert row["lambda"] == pytest.approx(lam.value, rel=1e-12) and row["met"]
        assert row["binding_axes"] == list(lam.binding_axes) and row["binding_axes"][0] == "Z-"
        by_side = {(m["axis"], m["side"]): m for m in row["margins"]}
        assert by_side[("Z", "-")]["required"] == pytest.approx(0.2 * veh.mass * veh.flight.g, rel=1e-12)
        assert by_side[("N", "+")]["unit"] == "N·m" and by_side[("Z", "+")]["unit"] == "N"
        for m in row["margins"]:
            assert m["margin"] == pytest.approx(m["available"] - m["required"], rel=1e-12, abs=1e-12)
    rows = list(csv.DictReader((folder / "required_set.csv").open(encoding="utf-8")))
    assert len(rows) == 6 * 8 and {r["axis"] for r in rows} == {"Z", "L", "M", "N"}
    assert (folder / "figures" / "required_set_margins.png").stat().st_size > 10_000
    report = (folder / "report.html").read_text(encoding="utf-8")
    assert 'id="required-set"' in report and "required_set_margins.png" in report


def test_the_console_names_lambda_and_the_binding_axis(y6_run):
    from ftsizing.sizing.required_set_report import format_required_set

    _, folder = y6_run
    doc = json.loads((folder / "required_set.json").read_text(encoding="utf-8"))
    text = format_required_set(doc)
    assert text.count("lambda 1.0000 (met), binding Z-") == 6 and "N required" in text


def test_a_report_without_a_required_set_has_no_section(tmp_path):
    from ftsizing.report.required_set import required_set_section

    assert required_set_section(None) == "" and required_set_section({"cases": []}) == ""


def test_a_short_axis_is_marked_in_the_report():
    from ftsizing.report.required_set import required_set_section

    margins = [{"axis": "Z", "side": "-", "unit": "N", "required": 2.0, "available": 1.0, "margin": -1.0}]
    doc = {
        "scenario": "s",
        "sets": {
            "-": {"axes": ["Z"], "shape": "box", "minus": [2.0], "plus": [2.0], "units": ["N"], "source": ""}
        },
        "cases": [
            {
                "condition": None,
                "case": 1,
                "failure": "f1:loss",
                "lambda": 0.5,
                "met": False,
                "binding_axes": ["Z-"],
                "margins": margins,
            }
        ],
    }
    html = required_set_section(doc)
    assert '<td class="bad"' in html and "<b>NO</b>" in html


# ------------------------------------------------------------------ per condition
def test_hover_and_cruise_carry_their_own_sets(tmp_path):
    st = scenario_with(
        tmp_path,
        "hybrid_required_hover_cruise",
        failures=["eta1:lock@+25deg"],
    )
    veh = st.sizing_vehicle()
    sets = {c.name: st.required_set_for(st.vehicle_at(veh.name, c), c.name) for c in st.conditions}
    assert sets["hover"].axes == ("Z", "L", "M", "N") and sets["cruise"].axes == ("X", "L", "M", "N")
    assert sets["hover"].given[0] == "thrust headroom" and sets["cruise"].given[0] == "acceleration"
    table = fts.run_assessment(st)
    for row in table.rows:
        c = next(c for c in st.conditions if c.name == row["condition"])
        fs = fts.FailureCase.parse(row["failure"]).check(veh).failed_system(st.vehicle_at(veh.name, c))
        expected = required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, sets[c.name]).value
        assert row["index_value"] == pytest.approx(expected, rel=1e-12)


def test_a_condition_without_a_set_is_named(tmp_path):
    with pytest.raises(fts.InputError) as exc:
        scenario_with(
            tmp_path,
            "hybrid_required_hover_cruise",
            required_set={"by_condition": {"hover": {"template": "multirotor_hover"}}},
        )
    assert exc.value.field == "required_set.by_condition" and "'cruise'" in str(exc.value)
    assert "hybrid_required_hover_cruise.yaml" in str(exc.value)


def test_the_report_of_a_sizing_over_conditions_reads_each_conditions_set(tmp_path):
    from ftsizing.sizing.required_set_report import required_set_report

    st = scenario_with(tmp_path, "hybrid_required_hover_cruise", failures=["eta1:lock@+25deg", "tau1:loss"])
    doc = required_set_report(st, fts.size(st))
    assert list(doc["sets"]) == ["hover", "cruise"]
    assert doc["sets"]["hover"]["axes"] == ["Z", "L", "M", "N"] and doc["sets"]["cruise"]["axes"][0] == "X"
    veh = st.sizing_vehicle()
    for row in doc["cases"]:
        c = next(c for c in st.conditions if c.name == row["condition"])
        at = st.vehicle_at(veh.name, c)
        R = st.required_set_for(at, c.name)
        assert [m["required"] for m in row["margins"]] == [x for pair in zip(R.minus, R.plus) for x in pair]
        assert row["met"] == (row["lambda"] >= row["alpha"] * (1 - 1e-6))


def test_the_assess_command_takes_the_required_set_index(tmp_path):
    from ftsizing.cli.main import main

    out = tmp_path / "assessment-y6_coaxial_hover.json"
    assert main(["assess", "y6_coaxial_hover", "--json", str(out)]) == 0
    doc = check_file(out)
    assert doc["index"] == "required_set" and doc["rho_ref"] == 1.0
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    for row in doc["rows"]:
        fs = fts.FailureCase.parse(row["failure"]).check(veh).failed_system(veh)
        assert row["index_value"] == pytest.approx(
            required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, R).value, rel=1e-12
        )
        assert row["controllable"] == (row["max_index"] >= 1.0)
