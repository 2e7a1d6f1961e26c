"""Public functions refuse what the command line refuses, naming the argument."""

from __future__ import annotations

import math

import pytest
import yaml

import ftsizing as fts
from ftsizing.io.resources import find_resource, yaml_position


@pytest.mark.parametrize("rho_ref", [-5.0, -1e-9, math.nan, math.inf])
def test_size_case_refuses_a_bad_reference_like_assess(hybrid, rho_ref):
    for call in (
        lambda: fts.size_case(hybrid, "rho1:lock@+25deg", alpha=1.0, rho_ref=rho_ref),
        lambda: fts.assess(hybrid, "rho1:lock@+25deg", rho_ref=rho_ref),
    ):
        with pytest.raises(fts.InputError) as err:
            call()
        assert err.value.field == "rho_ref"


def test_size_refuses_a_case_twice():
    study = fts.load_scenario("paper_sizing")
    with pytest.raises(fts.InputError, match="case 1 given twice") as err:
        fts.size(study, cases=[1, 1])
    assert err.value.field == "case"


def test_yaml_position_walks_mappings_and_lists(tmp_path):
    p = tmp_path / "m.yaml"
    p.write_text("name: x\neffectors:\n  - {name: a}\n  - name: b\n    partner: a\n", encoding="utf-8")
    assert yaml_position(p, "effectors[1].partner") == "line 5, column 14"
    assert yaml_position(p, "effectors[0].name") == "line 3, column 12"
    assert yaml_position(p, "effectors[1].missing") == "line 4, column 5"  # its mapping
    assert yaml_position(p, "effectors[7]") == "line 3, column 3"  # the list
    assert yaml_position(tmp_path / "none.yaml", "name") is None


def test_model_errors_give_line_and_column(tmp_path):
    data = yaml.safe_load(find_resource("hexacopter_pnpnpn", "models").read_text(encoding="utf-8"))
    data["effectors"][2]["partner"] = "f3"
    p = tmp_path / "v.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    with pytest.raises(fts.InputError) as err:
        fts.load_vehicle(p)
    where = yaml_position(p, "effectors[2].partner")
    assert err.value.field == "effectors[2].partner" and f"({where})" in str(err.value)
