"""The file-format reference and the JSON Schemas come from the schemas that validate files."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.io.resources import bundled_names, find_resource
from ftsizing.model.formats import KINDS, json_schema, markdown_reference

ROOT = Path(__file__).resolve().parents[1]


def test_docs_formats_is_the_generated_reference():
    assert (ROOT / "docs" / "formats.md").read_text(encoding="utf-8") == markdown_reference(), (
        "docs/formats.md is out of date: run python tools/make_format_docs.py"
    )


def test_the_reference_names_every_field_of_every_schema():
    text = markdown_reference()
    for kind in KINDS:
        schema = json_schema(kind)
        for props in [schema, *schema.get("$defs", {}).values()]:
            for field in props.get("properties", {}):
                assert f"| `{field}` |" in text, (kind, field)


def _kind(data) -> str:
    if "configuration" in data:
        return "configuration-model"
    return "scheduled-model" if "schedule" in data else "model"


@pytest.mark.parametrize("name", bundled_names("models"))
def test_bundled_models_follow_the_exported_schema(name):
    data = yaml.safe_load(find_resource(name, "models").read_text(encoding="utf-8"))
    jsonschema.validate(data, json_schema(_kind(data)))


@pytest.mark.parametrize("name", bundled_names("scenarios"))
def test_bundled_scenarios_follow_the_exported_schema(name):
    data = yaml.safe_load(find_resource(name, "scenarios").read_text(encoding="utf-8"))
    jsonschema.validate(data, json_schema("scenario"))


def test_the_exported_schema_refuses_what_the_loader_refuses():
    data = yaml.safe_load(find_resource("hybrid_fw_vtol", "models").read_text(encoding="utf-8"))
    bad = {**data, "mass_kgs": 2.0}
    with pytest.raises(jsonschema.ValidationError, match="mass_kgs"):
        jsonschema.validate(bad, json_schema("model"))


def test_cli_prints_the_schema(capsys):
    assert main(["schema", "model"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert "effectors" in schema["properties"] and schema["title"].startswith("Vehicle model")
    assert main(["schema", "--markdown"]) == 0
    assert capsys.readouterr().out == markdown_reference() + "\n"


def test_unknown_kind_is_a_named_error():
    with pytest.raises(fts.InputError, match="unknown file kind 'modle'") as err:
        json_schema("modle")
    assert err.value.field == "kind"


@pytest.mark.parametrize(
    "field, value, words",
    [
        ("mass_kg", True, "expected a number, got a boolean"),
        ("mass_kg", float("nan"), "finite number"),
        ("inertia_kg_m2", {"Ixx": float("inf"), "Iyy": 0.1, "Izz": 0.1}, "finite number"),
    ],
)
def test_booleans_and_non_finite_numbers_are_refused_on_load(tmp_path, field, value, words):
    data = yaml.safe_load(find_resource("hybrid_fw_vtol", "models").read_text(encoding="utf-8"))
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump({**data, field: value}), encoding="utf-8")
    with pytest.raises(fts.InputError, match=words) as err:
        fts.load_vehicle(path)
    assert err.value.source == str(path) and err.value.field.startswith(field)


def test_non_finite_requirement_in_a_scenario_is_refused_on_load(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(
        "name: s\nvehicle: hybrid_fw_vtol\nrequirement: {k_cap: .inf}\nfailures: [rho1:loss]\n",
        encoding="utf-8",
    )
    with pytest.raises(fts.InputError, match="finite number") as err:
        fts.load_scenario(path)
    assert err.value.field == "requirement.k_cap"
