"""``ftsizing variables SCENARIO`` and docs/variables.md, which the same code writes."""

from __future__ import annotations

import functools
import re
from pathlib import Path

import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.cli.variables import DOC_SCENARIOS, loop_variables, variables_markdown
from ftsizing.model.domains import domain_of

ROOT = Path(fts.__file__).resolve().parents[2]


@functools.cache
def _rows(scenario: str):
    return tuple(loop_variables(scenario))


def _names(scenario: str, io: str) -> set[str]:
    return {v.name for v in _rows(scenario) if v.io == io}


def test_the_committed_doc_matches_the_generator():
    doc = (ROOT / "docs" / "variables.md").read_text(encoding="utf-8")
    assert doc == variables_markdown(), (
        "docs/variables.md is out of date: run python tools/make_variable_docs.py"
    )


def test_the_command_lists_inputs_with_units_value_and_domain(capsys):
    assert main(["variables", "m600_hexacopter_hover"]) == 0
    out = capsys.readouterr().out
    line = next(t for t in out.splitlines() if "data:geometry:arms:length" in t)
    assert re.search(r"data:geometry:arms:length\s+m\s+0\.489\s+> 0 \(a length\)", line), line
    assert out.index("Inputs") < out.index("data:geometry:arms:length") < out.index("Outputs")


def test_markdown_option_prints_the_doc_section(capsys):
    assert main(["variables", "m600_hexacopter_hover", "--markdown"]) == 0
    out = capsys.readouterr().out
    assert "## `m600_hexacopter_hover`" in out
    assert "| `data:geometry:arms:length` | m | 0.489 | > 0 (a length) |" in out


@pytest.mark.parametrize(
    "scenario",
    [
        s
        for s in DOC_SCENARIOS
        if "doe" in yaml.safe_load((ROOT / "scenarios" / f"{s}.yaml").read_text(encoding="utf-8"))
    ],
)
def test_every_bundled_doe_uses_listed_names(scenario):
    """The names a bundled DOE uses are the ones the command lists, inputs and outputs."""
    doe = yaml.safe_load((ROOT / "scenarios" / f"{scenario}.yaml").read_text(encoding="utf-8"))["doe"]
    assert {v["name"] for v in doe["design_variables"]} <= _names(scenario, "input")
    assert set(doe["responses"]) <= _names(scenario, "output")


def test_inputs_are_free_and_domains_are_the_table(tmp_path):
    rows = _rows("m600_hexacopter_hover")
    inputs, outputs = _names("m600_hexacopter_hover", "input"), _names("m600_hexacopter_hover", "output")
    assert inputs and outputs and not inputs & outputs
    assert "data:sizing:K_max" in outputs  # computed by the loop: a response, not a design variable
    for v in rows:
        d = domain_of(v.name)
        assert v.domain == (f"{d} ({d.why})" if d.bounded else "any")


def test_a_scenario_without_a_loop_is_refused_in_one_line(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text(
        yaml.safe_dump({"name": "s", "vehicle": "hybrid_fw_vtol", "failures": ["none"]}), encoding="utf-8"
    )
    assert main(["variables", str(tmp_path / "s.yaml")]) == 2
    err = capsys.readouterr().err
    lines = re.findall(r"ftsizing: [^\r\n]*", err)
    assert len(lines) == 1 and "s.yaml" in lines[0] and "mdao" in lines[0], err
