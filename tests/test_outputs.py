"""The output schemas: docs/outputs.md current, the writers, and the checks that can fail.

Every command's own test validates the files it wrote (``output_validation``):
tests/test_cli_assess.py, test_cli_size.py, test_cli_run.py, test_doe.py,
test_evaluation.py. Here: the schemas themselves, the CSV writer, and that the
checks reject the faults they were written for (packed cells, a key left out, an unnamed array).
"""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from ftsizing.io.output_docs import markdown_outputs, schema_fields
from ftsizing.io.output_schemas import CSV_COLUMNS, OUTPUT_FILES, find_output, json_schema
from ftsizing.io.results import ResultTable, csv_text
from ftsizing.io.schema_types import column_regex, unit_suffix
from output_validation import check_csv, check_json

ROOT = Path(__file__).resolve().parents[1]


def test_outputs_doc_is_current():
    assert (ROOT / "docs" / "outputs.md").read_text(encoding="utf-8") == markdown_outputs(), (
        "docs/outputs.md is out of date: run python tools/make_output_docs.py"
    )


@pytest.mark.parametrize("f", [f for f in OUTPUT_FILES if f.schema is not None], ids=lambda f: f.pattern)
def test_every_json_schema_is_valid_and_documents_every_field(f):
    schema = json_schema(f.pattern)
    jsonschema.Draft202012Validator.check_schema(schema)
    fields = schema_fields(schema)
    assert fields and all(desc for _, _, _, desc, _ in fields), [p for p, *_, d, _ in fields if not d]


def test_every_file_kind_is_found_by_its_name():
    assert find_output("assessment-paper_lock_in_place.json").schema is not None
    assert find_output("sizing-kmax.csv").columns == CSV_COLUMNS["kmax"]
    assert find_output("notes.txt") is None


def test_unit_suffixes():
    assert [unit_suffix(u) for u in ("1", "kg", "m/s", "rad", "rad/s", "N", "SI", "m**2")] == [
        "",
        "_kg",
        "_m_s",
        "_rad",
        "_rad_s",
        "_N",
        "_SI",
        "_m2",
    ]


def test_csv_writer_one_value_per_cell_with_named_effector_columns():
    rows = [
        {
            "index": "xacai",
            "case": 1,
            "alpha": 1.0,
            "failure": "rho1:loss",
            "status": "optimal",
            "xacai": 1.5,
            "authority": 1.5,
            "required": 1.2,
            "objective": 0.1,
            "residual": None,
            "solve_time_s": 0.01,
            "reason": "",
            "K": {"rho1": 1.0, "tau1": 1.25},
            "delta0": {"rho1": 0.1, "tau1": 0.5},
        }
    ]
    text = csv_text(CSV_COLUMNS["scenarios"], rows, effector_units={"rho1": "rad", "tau1": "1"})
    header, line = text.splitlines()
    assert header.split(",")[-4:] == ["K_rho1", "K_tau1", "delta0_rho1_rad", "delta0_tau1"]
    assert "xacai_SI" in header and "solve_time_s" in header
    cells = dict(zip(header.split(","), line.split(",")))
    assert cells["residual_SI"] == "" and cells["K_tau1"] == "1.25"  # None: an empty cell


def test_optional_columns_appear_only_when_the_rows_have_them():
    row = {"index": "xacai", "case": 1, "alpha": 1.0, "effector": "zeta", "kmax": 1.2, "driver": None}
    assert "not_met" not in csv_text(CSV_COLUMNS["kmax"], [row]).splitlines()[0]
    header = csv_text(CSV_COLUMNS["kmax"], [{**row, "not_met": 2}]).splitlines()[0].split(",")
    assert header[-1] == "not_met"


def test_a_table_without_columns_never_packs_a_dict():
    text = ResultTable([{"a": 1, "K": {"x": 1.0, "y": 2.0}, "names": ["p", "q"]}]).to_csv()
    assert text.splitlines() == ["a,K_x,K_y,names", "1,1.0,2.0,p q"]


def test_column_templates_match_their_headers_only():
    rx = column_regex("delta0_{effector}{unit}")
    assert rx.match("delta0_rho1_rad") and rx.match("delta0_tau1")
    assert not rx.match("K_rho1")


def test_the_checks_reject_the_old_packed_csv(tmp_path):
    old = tmp_path / "assessment-x.csv"
    old.write_text("vehicle,failure,K_authority\nv,rho1:loss,rho2=1.0;eta1=3.0\n", encoding="utf-8")
    with pytest.raises(AssertionError, match="not documented"):
        check_csv(old)
    packed = tmp_path / "kmax.csv"
    packed.write_text("index,case,alpha,effector,kmax,kmax_driver\nxacai,1,1.0,tau1,1.0;1.2,\n")
    with pytest.raises(AssertionError, match="packed"):
        check_csv(packed)


def test_the_checks_reject_a_key_left_out_and_an_undocumented_key(tmp_path):
    doc = {
        "command": "size",
        "argv": None,
        "scenario_name": "s",
        "scenario_source": None,
        "scenario_text": None,
        "started_utc": "2026-01-01T00:00:00Z",
        "times_s": {"sizing": 1.0},
        "versions": {"python": "3.11"},
    }
    path = tmp_path / "run-info.json"
    path.write_text(json.dumps(doc))
    check_json(path)
    path.write_text(json.dumps({k: v for k, v in doc.items() if k != "argv"}))
    with pytest.raises(AssertionError, match="'argv' is a required property"):
        check_json(path)
    path.write_text(json.dumps({**doc, "MTOW": 2.0}))
    with pytest.raises(AssertionError, match="Additional properties"):
        check_json(path)


def test_schema_command_prints_an_output_schema(capsys):
    from ftsizing.cli import main

    assert main(["schema", "--output", "mdao.json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["title"] == "mdao.json" and "values" in doc["properties"]
    assert main(["schema", "--output", "kmax.csv"]) == 2
    assert "expected a JSON output file" in capsys.readouterr().err


def test_the_unmet_counts_fit_the_schemas(tmp_path):
    """kmax.csv's ``not_met`` column and the required ``unmet: {count, cases}`` of size/run JSON."""
    unmet = {
        "count": 2,
        "cases": [
            {"index": "xacai", "case": 1, "alpha": 1.0, "count": 2, "failures": ["tau1:loss", "tau2:loss"]}
        ],
    }
    for name, path in (
        ("sizing.json", ("properties", "unmet")),
        ("summary.json", ("properties", "sizing", "properties", "unmet")),
    ):
        schema = json_schema(name)
        for form in schema.get("anyOf", [schema]):  # sizing.json: one condition, or over conditions
            sub = form
            for key in path:
                sub = sub[key]
            jsonschema.validate(unmet, sub)
            with pytest.raises(jsonschema.ValidationError):
                jsonschema.validate({"count": 2, "cases": [1, 3]}, sub)
            assert "unmet" in (form if name == "sizing.json" else form["properties"]["sizing"])["required"]
    kmax = tmp_path / "kmax.csv"
    kmax.write_text(
        csv_text(
            CSV_COLUMNS["kmax"],
            [
                {
                    "index": "xacai",
                    "case": 1,
                    "alpha": 1.0,
                    "effector": "zeta",
                    "kmax": None,
                    "driver": None,
                    "not_met": 3,
                }
            ],
        )
    )
    assert check_csv(kmax)[0]["not_met"] == "3"
