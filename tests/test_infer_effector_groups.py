"""mdao.effector_groups inferred from a configuration model (surfaces by type, rotors by role)."""

import pytest

from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml
from ftsizing.model.scenario import load_scenario


def _without_groups(tmp_path, name):
    import yaml

    data = read_yaml(find_resource(name, "scenarios"))
    del data["mdao"]["effector_groups"]
    data["name"] = f"{name}_inferred"
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_scenario(path)


def _groups(layout):
    return {f.name: (f.columns, f.radial) for f in layout.groups}


@pytest.mark.parametrize(
    "name", ["m600_hexacopter_hover", "fastuav_hybrid_hover_cruise", "fixed_wing_design"]
)
def test_inferred_groups_are_the_written_ones(tmp_path, name):
    written = load_scenario(name).mdao_layout
    assert _groups(_without_groups(tmp_path, name).mdao_layout) == _groups(written)


def test_a_plain_model_still_needs_its_groups(tmp_path):
    with pytest.raises(InputError, match="not a configuration model") as info:
        _ = _without_groups(tmp_path, "paper_case_study").mdao_layout
    assert info.value.field == "mdao.effector_groups"
    assert str(tmp_path) in str(info.value)


def _with_old_key(tmp_path, name, **extra):
    import yaml

    data = read_yaml(find_resource(name, "scenarios"))
    data["mdao"] = {("families" if k == "effector_groups" else k): v for k, v in data["mdao"].items()}
    data["mdao"].update(extra)
    path = tmp_path / f"{name}_old.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_the_old_families_key_loads_with_a_one_line_warning(tmp_path):
    path = _with_old_key(tmp_path, "paper_case_study")
    with pytest.warns(DeprecationWarning) as caught:
        old = load_scenario(path)
    messages = [str(w.message) for w in caught]
    assert messages == [f"{path}: mdao.families is now mdao.effector_groups"]
    assert _groups(old.mdao_layout) == _groups(load_scenario("paper_case_study").mdao_layout)


def test_the_old_and_the_new_key_together_are_refused(tmp_path):
    path = _with_old_key(tmp_path, "paper_case_study", effector_groups={"aileron": ["rho1", "rho2"]})
    with pytest.raises(InputError, match=r"give mdao\.effector_groups only") as info:
        load_scenario(path)
    assert info.value.field == "mdao.families"
