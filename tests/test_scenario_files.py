"""A scenario names its vehicles by name or path: which file an error belongs to, and how names bind."""

from __future__ import annotations

import pytest
import yaml

import ftsizing as fts
from ftsizing.io.resources import find_resource


def _model(folder, name="my_hybrid", **changes):
    data = yaml.safe_load(find_resource("hybrid_fw_vtol", "models").read_text(encoding="utf-8"))
    data = {**data, "name": name, **changes}
    for key in [k for k, v in changes.items() if v is None]:
        data.pop(key)
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return path


def _scenario(folder, text):
    path = folder / "s.yaml"
    path.write_text("name: s\n" + text, encoding="utf-8")
    return path


def test_an_error_inside_the_model_file_names_the_model_file(tmp_path):
    model = _model(tmp_path, mass_kg=None)
    path = _scenario(tmp_path, f"vehicle: {model}\nfailures: [rho1:loss]\n")
    with pytest.raises(fts.InputError, match="missing required field") as err:
        fts.load_scenario(path)
    assert (err.value.source, err.value.field) == (str(model), "mass_kg")


def test_a_misspelt_field_of_the_model_is_named(tmp_path):
    model = _model(tmp_path, mass_kgs=2.0)
    with pytest.raises(fts.InputError, match="unknown field") as err:
        fts.load_scenario(_scenario(tmp_path, f"vehicle: {model}\nfailures: [rho1:loss]\n"))
    assert err.value.source == str(model) and err.value.field == "mass_kgs"


def test_a_missing_model_file_is_the_scenario_error(tmp_path):
    path = _scenario(tmp_path, "vehicle: nowhere.yaml\nfailures: [rho1:loss]\n")
    with pytest.raises(fts.InputError, match="no such model file") as err:
        fts.load_scenario(path)
    assert (err.value.source, err.value.field) == (str(path), "vehicle")


def test_relative_model_paths_are_read_from_the_scenario_folder(tmp_path, monkeypatch):
    (tmp_path / "models").mkdir()
    _model(tmp_path / "models")
    path = _scenario(tmp_path, "vehicles: [models/my_hybrid.yaml]\nfailures: [rho1:loss]\n")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    study = fts.load_scenario(path)
    assert list(study.vehicles) == ["my_hybrid"]


def test_a_vehicle_is_known_by_its_name_whatever_path_loaded_it(tmp_path):
    _model(tmp_path)
    path = _scenario(
        tmp_path,
        "vehicles: [my_hybrid.yaml]\nreference: {vehicle: my_hybrid.yaml}\n"
        "failures:\n  - {case: rho1:loss, vehicles: [my_hybrid]}\n"
        "  - {case: rho2:loss, vehicles: [my_hybrid.yaml]}\n",
    )
    study = fts.load_scenario(path)
    assert list(study.vehicles) == ["my_hybrid"]
    assert [e.vehicle for e in study.entries] == ["my_hybrid", "my_hybrid"]
    assert fts.run_assessment(study).rows[0]["vehicle"] == "my_hybrid"


def test_two_models_with_one_name_are_refused(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    _model(tmp_path / "a")
    _model(tmp_path / "b")
    path = _scenario(tmp_path, "vehicles: [a/my_hybrid.yaml, b/my_hybrid.yaml]\nfailures: [rho1:loss]\n")
    with pytest.raises(fts.InputError, match="two vehicles are named 'my_hybrid'") as err:
        fts.load_scenario(path)
    assert err.value.field == "vehicles[1]"


@pytest.mark.parametrize(
    "text, field, words",
    [
        ("vehicles: []\nfailures: [rho1:loss]\n", "vehicles", "at least 1 item"),
        (
            "vehicle: hybrid_fw_vtol\nfailures: [{enumerate: {orders: [11]}}]\n",
            "failures[0].enumerate",
            "gives no failure case",
        ),
        (
            "vehicle: fixed_wing_ultrastick25e\nfailures: [{enumerate: {kinds: [rotor], orders: [2]}}]\n",
            "failures[0].enumerate",
            "gives no failure case",
        ),
    ],
)
def test_empty_enumerations_are_errors(tmp_path, text, field, words):
    path = _scenario(tmp_path, text)
    with pytest.raises(fts.InputError, match=words) as err:
        fts.load_scenario(path)
    assert (err.value.source, err.value.field) == (str(path), field)


@pytest.mark.parametrize(
    "case, words",
    [
        ("tau1:lock@+25deg", "written as an angle"),
        ("tau1:lock@0.5rad", "written as an angle"),
    ],
)
def test_a_lock_position_in_the_wrong_unit_is_refused(hybrid, case, words):
    with pytest.raises(fts.InputError, match=words) as err:
        fts.FailureCase.parse(case).check(hybrid)
    assert "dimensionless setting" in str(err.value)


@pytest.mark.parametrize("case", ["tau1:lock@0.5", "rho1:lock@0.3rad", "rho1:lock@+25deg", "rho1:lock@0.3"])
def test_a_lock_position_in_the_effectors_unit_is_accepted(hybrid, case):
    assert fts.FailureCase.parse(case).check(hybrid).failures[0].position is not None


@pytest.mark.parametrize(
    "partners, words",
    [
        ({"rho1": "rho1"}, "its own partner"),
        ({"rho1": "tau1"}, "partners are of one kind"),
        ({"rho1": "eta1"}, "partners name each other"),
    ],
)
def test_inconsistent_partners_are_refused(tmp_path, partners, words):
    data = yaml.safe_load(find_resource("hybrid_fw_vtol", "models").read_text(encoding="utf-8"))
    for e in data["effectors"]:
        if e["name"] in partners:
            e["partner"] = partners[e["name"]]
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    with pytest.raises(fts.InputError, match=words) as err:
        fts.load_vehicle(path)
    assert err.value.source == str(path)
