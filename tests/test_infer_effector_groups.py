"""mdao.families inferred from a configuration model (surfaces by type, rotors by role)."""

import pytest

from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml
from ftsizing.model.scenario import load_scenario


def _without_families(tmp_path, name):
    import yaml

    data = read_yaml(find_resource(name, "scenarios"))
    del data["mdao"]["families"]
    data["name"] = f"{name}_inferred"
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_scenario(path)


def _families(layout):
    return {f.name: (f.columns, f.radial) for f in layout.families}


@pytest.mark.parametrize(
    "name", ["m600_hexacopter_hover", "fastuav_hybrid_hover_cruise", "fixed_wing_design"]
)
def test_inferred_families_are_the_written_ones(tmp_path, name):
    written = load_scenario(name).mdao_layout
    assert _families(_without_families(tmp_path, name).mdao_layout) == _families(written)


def test_a_plain_model_still_needs_its_families(tmp_path):
    with pytest.raises(InputError, match="not a configuration model") as info:
        _ = _without_families(tmp_path, "paper_case_study").mdao_layout
    assert info.value.field == "mdao.families"
    assert str(tmp_path) in str(info.value)
