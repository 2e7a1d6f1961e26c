"""Physical domains at load: every impossible value is refused, naming its file and field.

Each test writes a model or scenario next to the templates' own numbers, changes one
value the way a new user did (a negative MTOW, an arm length of 0 or -225 mm, a zero
take-off thrust, a quoted number, a key given twice, a DOE on a negative arm length,
derivatives that contradict the rotor's position), runs ``ftsizing check`` in-process
and asserts exit status 2 with one line naming the file and the field.
"""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path

import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.io.errors import InputError
from ftsizing.io.resources import read_yaml
from ftsizing.model.design_inputs import VARIABLES
from ftsizing.model.domains import DOMAINS, Domain, check_bounds, domain_of
from ftsizing.model.plausibility import plausibility_warnings
from ftsizing.model.vehicle import MOMENT_ARM_RTOL

ROOT = Path(fts.__file__).resolve().parents[2]
TEMPLATES = ROOT / "models" / "templates"
MTOW = "data:weight:mtow"
ARMS = "data:geometry:arms:length"
TAKEOFF = "data:propulsion:multirotor:propeller:thrust:takeoff"


def _load(path: Path) -> dict:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


MULTIROTOR = _load(TEMPLATES / "configuration_multirotor.yaml")
HEX = _load(ROOT / "models" / "hexacopter_pnpnpn.yaml")
HYB = _load(ROOT / "models" / "hybrid_fw_vtol.yaml")
M600_HOVER = _load(ROOT / "scenarios" / "m600_hexacopter_hover.yaml")


def _check(tmp_path, capsys, files: dict, target: str) -> tuple[int, str]:
    """Write ``files`` (name -> mapping or text) and run ``ftsizing check target`` there."""
    for name, content in files.items():
        text = content if isinstance(content, str) else yaml.safe_dump(content, sort_keys=False)
        (tmp_path / name).write_text(text, encoding="utf-8")
    status = main(["check", str(tmp_path / target)])
    err = capsys.readouterr().err
    return status, err


def _refused(tmp_path, capsys, files, target, where):
    status, err = _check(tmp_path, capsys, files, target)
    assert status == 2, err
    lines = re.findall(r"ftsizing: [^\r\n]*", err)
    assert len(lines) == 1, err
    assert f"{target}: {where}" in lines[0], err
    assert "Traceback" not in err
    return lines[0]


def _multirotor(**inputs) -> dict:
    data = copy.deepcopy(MULTIROTOR)
    for name, value in inputs.items():
        data["inputs"][name]["value"] = value
    return data


# --------------------------------------------------------------- configuration inputs
def test_negative_mtow_names_the_mtow(tmp_path, capsys):
    line = _refused(
        tmp_path, capsys, {"v.yaml": _multirotor(**{MTOW: -3.5})}, "v.yaml", f"inputs.{MTOW}.value"
    )
    assert "reference" not in line and "thrust below weight" not in line
    assert "physical domain > 0" in line


@pytest.mark.parametrize("arm", [0.0, -0.225])
def test_arm_length_zero_or_negative_is_refused(tmp_path, capsys, arm):
    line = _refused(
        tmp_path, capsys, {"v.yaml": _multirotor(**{ARMS: arm})}, "v.yaml", f"inputs.{ARMS}.value"
    )
    assert "a length" in line


def test_arm_length_in_millimetres_is_checked_after_conversion(tmp_path, capsys):
    data = _multirotor(**{ARMS: -225.0})
    data["inputs"][ARMS]["units"] = "mm"
    line = _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", f"inputs.{ARMS}.value")
    assert "-0.225" in line


def test_zero_takeoff_thrust_names_the_thrust_not_the_conditions(tmp_path, capsys):
    line = _refused(
        tmp_path, capsys, {"v.yaml": _multirotor(**{TAKEOFF: 0.0})}, "v.yaml", f"inputs.{TAKEOFF}.value"
    )
    assert "conditions" not in line


def test_the_template_itself_passes(tmp_path, capsys):
    status, err = _check(tmp_path, capsys, {"v.yaml": _multirotor()}, "v.yaml")
    assert status == 0, err


# --------------------------------------------------------------- strict numbers
@pytest.mark.parametrize(
    ("edit", "where"),
    [
        (lambda d: d.update(mass_kg="1.2"), "mass_kg"),
        (lambda d: d["effectors"][0].update(limits=["0", "1"]), "effectors[0].limits"),
        (lambda d: d["effectors"][0]["derivatives"].update(Z="-1"), "effectors[0].derivatives"),
        (lambda d: d["inertia_kg_m2"].update(Ixx="0.1"), "inertia_kg_m2.Ixx"),
    ],
    ids=["mass", "limits", "derivative", "inertia"],
)
def test_quoted_numbers_are_refused(tmp_path, capsys, edit, where):
    data = copy.deepcopy(HEX)
    edit(data)
    line = _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", where)
    assert "expected a number" in line and "without quotes" in line


def test_quoted_limits_name_the_position(tmp_path, capsys):
    data = copy.deepcopy(HEX)
    data["effectors"][0]["limits"] = [0, "7.85"]
    line = _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", "effectors[0].limits")
    assert "at [1]" in line and "'7.85'" in line


def test_quoted_configuration_value_is_refused(tmp_path, capsys):
    line = _refused(
        tmp_path, capsys, {"v.yaml": _multirotor(**{MTOW: "3.5"})}, "v.yaml", f"inputs.{MTOW}.value"
    )
    assert "'3.5'" in line


@pytest.mark.parametrize("spin", [True, "1"])
def test_a_spin_is_a_number(tmp_path, capsys, spin):
    """``spin: true`` was read as +1 (a Literal of numbers took the boolean)."""
    data = _multirotor()
    data["rotors"][0]["spin"] = spin
    _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", "rotors[0].spin")


def test_strings_where_strings_belong_still_load(tmp_path):
    data = copy.deepcopy(HEX)
    data["name"] = "123"  # a name that looks like a number is still a name
    data["effectors"][0]["label"] = "1"
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    assert fts.load_vehicle(tmp_path / "v.yaml").name == "123"


# --------------------------------------------------------------- duplicate keys
def test_duplicate_key_is_refused_with_its_line(tmp_path, capsys):
    text = (ROOT / "models" / "hexacopter_pnpnpn.yaml").read_text(encoding="utf-8")
    line_of_mass = next(i for i, t in enumerate(text.splitlines(), 1) if t.startswith("mass_kg:"))
    text = text.replace("mass_kg:", "mass_kg: 99.0\nmass_kg:", 1)
    line = _refused(tmp_path, capsys, {"v.yaml": text}, "v.yaml", f"line {line_of_mass + 1}, column 1")
    assert f"duplicate key 'mass_kg' (first given on line {line_of_mass})" in line


def test_duplicate_key_in_a_nested_mapping(tmp_path):
    (tmp_path / "a.yaml").write_text("a:\n  b: 1\n  c: 2\n  b: 3\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"line 4, column 3: duplicate key 'b' \(first given on line 2\)"):
        read_yaml(tmp_path / "a.yaml")


def test_merge_keys_may_be_overridden(tmp_path):
    (tmp_path / "a.yaml").write_text("base: &b {x: 1, y: 2}\nk:\n  <<: *b\n  x: 5\n", encoding="utf-8")
    assert read_yaml(tmp_path / "a.yaml") == {"base": {"x": 1, "y": 2}, "k": {"x": 5, "y": 2}}


# --------------------------------------------------------------- DOE bounds
def test_doe_bounds_on_a_negative_arm_length_are_refused(tmp_path, capsys):
    scenario = copy.deepcopy(M600_HOVER)
    scenario["doe"]["design_variables"] = [{"name": ARMS, "lower": -0.5, "upper": 0.3, "units": "m"}]
    line = _refused(tmp_path, capsys, {"s.yaml": scenario}, "s.yaml", "doe.design_variables[0].lower")
    assert "-0.5" in line and "a length" in line


def test_doe_bounds_above_a_fraction_are_refused(tmp_path, capsys):
    scenario = copy.deepcopy(M600_HOVER)
    scenario["doe"]["design_variables"] = [
        {"name": "data:geometry:wing:aileron:chord_ratio", "lower": 0.2, "upper": 1.5}
    ]
    _refused(tmp_path, capsys, {"s.yaml": scenario}, "s.yaml", "doe.design_variables[0].upper")


def test_check_bounds_accepts_bounds_inside_the_domain():
    check_bounds(ARMS, 0.4, 0.6)
    check_bounds("data:geometry:vtol:rotor:x", -0.5, 0.5)  # a position is signed
    check_bounds(ARMS, None, 0.6)  # a bound left out is not checked
    with pytest.raises(InputError, match=r"f\.lower"):
        check_bounds(ARMS, 0.0, 0.6, field="f")
    with pytest.raises(InputError, match=r"f\.upper"):
        check_bounds(ARMS, None, -0.1, field="f")


# --------------------------------------------------------------- plain models: basis
def _rotor_index(data, name):
    return next(i for i, e in enumerate(data["effectors"]) if e["name"] == name)


@pytest.mark.parametrize("arm", [0.0, -0.225])
def test_basis_arm_length_must_be_positive(tmp_path, capsys, arm):
    data = copy.deepcopy(HEX)
    data["effectors"][0]["basis"]["arm_m"] = arm
    line = _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", "effectors[0].basis.arm_m")
    assert "an arm length is positive" in line


def test_basis_max_thrust_must_be_positive(tmp_path, capsys):
    data = copy.deepcopy(HYB)
    i = _rotor_index(data, "tau1")
    data["effectors"][i]["basis"]["max_thrust_N"] = -6.01
    _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", f"effectors[{i}].basis.max_thrust_N")


def test_derivatives_contradicting_the_basis_position_are_refused(tmp_path, capsys):
    data = copy.deepcopy(HYB)
    i = _rotor_index(data, "tau1")
    data["effectors"][i]["basis"]["y_m"] = 0.159  # half the arm its roll derivative says
    line = _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", f"effectors[{i}].derivatives.L")
    assert "contradicts the basis position" in line


def test_the_moment_arm_tolerance_is_the_stated_one(tmp_path):
    """A position off by less than the tolerance loads; one off by more is refused."""
    data = copy.deepcopy(HYB)
    i = _rotor_index(data, "tau1")
    basis = data["effectors"][i]["basis"]
    F = abs(data["effectors"][i]["derivatives"]["Z"])
    r = math.hypot(basis["x_m"], basis["y_m"])
    for shift, ok in ((0.5, True), (1.5, False)):
        trial = copy.deepcopy(data)
        trial["effectors"][i]["derivatives"]["L"] += shift * MOMENT_ARM_RTOL * r * F
        (tmp_path / "v.yaml").write_text(yaml.safe_dump(trial), encoding="utf-8")
        if ok:
            fts.load_vehicle(tmp_path / "v.yaml")
        else:
            with pytest.raises(InputError, match=r"derivatives\.L"):
                fts.load_vehicle(tmp_path / "v.yaml")


def test_azimuth_and_arm_are_cross_checked(tmp_path, capsys):
    data = copy.deepcopy(HEX)
    data["effectors"][0]["basis"]["azimuth_deg"] = 90.0  # the rotor at 0 deg moved to the right arm
    _refused(tmp_path, capsys, {"v.yaml": data}, "v.yaml", "effectors[0].derivatives")


# --------------------------------------------------------------- zero columns
def test_an_effector_with_all_zero_derivatives_is_warned_about(tmp_path):
    data = copy.deepcopy(HYB)
    i = _rotor_index(data, "tau_p")
    data["effectors"][i]["derivatives"] = {"X": 0.0}
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    warnings = plausibility_warnings(fts.load_vehicle(tmp_path / "v.yaml"))
    assert any("'tau_p' has every derivative zero" in w for w in warnings), warnings


def test_surfaces_in_hover_are_not_warned_about(tmp_path):
    """A quadplane estimated in hover: its surfaces act on nothing there, as they should."""
    data = copy.deepcopy(_load(TEMPLATES / "configuration_quadplane.yaml"))
    data["conditions"] = sorted(data["conditions"], key=lambda c: c["speed_m_s"])  # hover first
    assert data["conditions"][0]["speed_m_s"] == 0
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    vehicle = fts.load_vehicle(tmp_path / "v.yaml")
    assert any(e.kind == "surface" and not e.derivatives.any() for e in vehicle.effectors)
    assert not any("every derivative zero" in w for w in plausibility_warnings(vehicle))


# --------------------------------------------------------------- the table itself
#: The design inputs that may be any real number, and why.
SIGNED = {
    "data:weight:inertia:Ixz": "a product of inertia",
    "data:aerodynamics:aircraft:cruise:CmAlpha": "a stability derivative (< 0 when stable)",
    "data:aerodynamics:aircraft:cruise:CnBeta": "a stability derivative (> 0 when stable)",
    "data:geometry:wing:arm": "the wing's aerodynamic centre, behind or ahead of the CG",
    "data:geometry:tail:horizontal:arm": "a canard's arm is negative",
    "data:geometry:tail:vertical:arm": "a fin ahead of the CG has a negative arm",
    "data:geometry:wing:tip:quarter_chord:x:local": "sweep: a forward-swept tip is ahead",
    "data:geometry:tail:horizontal:tip:quarter_chord:x:local": "sweep, either way",
    "data:geometry:tail:vertical:tip:quarter_chord:x:local": "sweep, either way",
}


def test_every_configuration_input_has_a_domain():
    """Only the signed quantities of :data:`SIGNED` may be any real number among a design's inputs."""
    unbounded = sorted(n for n in VARIABLES if not domain_of(n).bounded)
    assert unbounded == sorted(SIGNED)


@pytest.mark.parametrize("name", sorted(VARIABLES))
def test_domains_hold_in_any_units_of_their_quantity(name):
    """A bound is 0 or infinite, or 1 for a dimensionless name: no conversion needed."""
    d = domain_of(name)
    for bound in (d.lower, d.upper):
        assert bound in (0.0, -math.inf, math.inf) or VARIABLES[name][0] == "dimensionless", name


def test_domain_text_and_membership():
    positive = Domain(0.0, math.inf, True, False)
    assert 0.0 not in positive and 1e-9 in positive and str(positive) == "> 0"
    assert str(Domain(0.0, 1.0)) == "[0, 1]" and 1.0 in Domain(0.0, 1.0)
    assert str(Domain()) == "any"
    assert all(p.pattern for p, _ in DOMAINS)
