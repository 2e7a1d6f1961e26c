"""Bad input: one clear error naming file, field and expectation; CLI exit 2, no traceback."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main

MODELS = Path(fts.__file__).resolve().parents[2] / "models"


def _model(tmp_path, edit, name="bad.yaml"):
    data = yaml.safe_load((MODELS / "hybrid_fw_vtol.yaml").read_text(encoding="utf-8"))
    edit(data)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return path


def _error(path):
    with pytest.raises(fts.InputError) as exc:
        fts.load_vehicle(path)
    return str(exc.value)


def test_malformed_yaml(tmp_path):
    p = tmp_path / "broken.yaml"
    p.write_text("name: x\neffectors: [\n  {name: a,\n", encoding="utf-8")
    msg = _error(p)
    assert str(p) in msg and "malformed YAML" in msg and "line" in msg


def test_missing_field(tmp_path):
    msg = _error(_model(tmp_path, lambda d: d.pop("mass_kg")))
    assert "bad.yaml: mass_kg: missing required field" in msg


def test_wrong_matrix_shape(tmp_path):
    msg = _error(_model(tmp_path, lambda d: d["state_matrix"].pop()))
    assert "state_matrix" in msg and "9x9" in msg


def test_nan_and_inf(tmp_path):
    def nan(d):
        d["effectors"][2]["derivatives"]["M"] = float("nan")

    msg = _error(_model(tmp_path, nan))
    assert "effectors[2].derivatives" in msg and "finite" in msg

    def inf(d):
        d["state_matrix"][0][0] = float("inf")

    assert "finite" in _error(_model(tmp_path, inf, "inf.yaml"))


def test_reversed_limits(tmp_path):
    def rev(d):
        d["effectors"][0]["limits_deg"] = [25, -25]

    msg = _error(_model(tmp_path, rev))
    assert "effectors[0]" in msg and "lower < upper" in msg


def test_duplicate_effector_names(tmp_path):
    def dup(d):
        d["effectors"][1]["name"] = "rho1"
        d["effectors"][0]["partner"] = None
        d["effectors"][1]["partner"] = None

    assert "duplicate effector names ['rho1']" in _error(_model(tmp_path, dup))


def test_unknown_axis_in_model(tmp_path):
    def axis(d):
        d["effectors"][0]["derivatives"]["Q"] = 1.0

    msg = _error(_model(tmp_path, axis))
    assert "unknown axis 'Q'" in msg and "effectors[0].derivatives" in msg


def test_unknown_field_names_the_unit_suffix(tmp_path):
    def unit(d):
        d["effectors"][0]["limits_rad"] = d["effectors"][0].pop("limits_deg")

    msg = _error(_model(tmp_path, unit))
    assert "effectors[0].limits_rad" in msg


def test_failure_string_errors(hybrid):
    with pytest.raises(fts.InputError, match="unknown effector 'rho9'"):
        fts.assess(hybrid, "rho9:loss")
    with pytest.raises(fts.InputError, match="cannot read failure"):
        fts.FailureCase.parse("rho1:stuck")
    with pytest.raises(fts.InputError, match="outside its limits"):
        fts.assess(hybrid, "rho1:lock@+40deg")
    with pytest.raises(fts.InputError, match="loss fraction must be in"):
        fts.FailureCase.parse("rho1:loss=1.5")
    with pytest.raises(fts.InputError, match="fails twice"):
        fts.FailureCase.parse("rho1:loss, rho1:lock@0deg")


def test_array_errors():
    B = np.eye(3)
    with pytest.raises(fts.InputError, match="u0: expected shape"):
        fts.acai(B, np.zeros(3), np.ones(3), np.zeros(2))
    with pytest.raises(fts.InputError, match="reversed limits"):
        fts.acai(B, np.ones(3), np.zeros(3), np.zeros(3))
    with pytest.raises(fts.InputError, match="NaN"):
        fts.acai(B * np.nan, np.zeros(3), np.ones(3), np.zeros(3))
    with pytest.raises(fts.InputError, match="2-D matrix"):
        fts.acai(np.ones(3), np.zeros(3), np.ones(3), np.zeros(3))


def _scenario(tmp_path, text):
    p = tmp_path / "s.yaml"
    p.write_text(text, encoding="utf-8")
    return p


def test_scenario_errors(tmp_path):
    p = _scenario(tmp_path, "name: s\nvehicle: hybrid_fw_vtol\nfailures: [rho9:loss]\n")
    with pytest.raises(fts.InputError, match=r"s.yaml: failures\[0\]: unknown effector 'rho9'"):
        fts.load_scenario(p)
    p = _scenario(tmp_path, "name: s\nvehicle: no_such_plane\n")
    with pytest.raises(fts.InputError, match=r"s\.yaml: vehicle: unknown model 'no_such_plane'"):
        fts.load_scenario(p)
    p = _scenario(tmp_path, "name: s\nvehicle: hybrid_fw_vtol\nrequirement: {k_cap: 0.5}\n")
    with pytest.raises(fts.InputError, match=r"requirement\.k_cap"):
        fts.load_scenario(p)


def test_cli_exit_code_2_and_one_line(tmp_path, capsys):
    p = _scenario(tmp_path, "name: s\nvehicle: hybrid_fw_vtol\nfailures: [rho1:lock@+90deg]\n")
    assert main(["assess", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "outside its limits" in err and "s.yaml" in err


def test_cli_subprocess_no_traceback(tmp_path):
    p = _scenario(tmp_path, "name: s\nvehicle: hybrid_fw_vtol\nfailures: [rho1:stuck]\n")
    r = subprocess.run(
        [sys.executable, "-m", "ftsizing.cli", "assess", str(p)], capture_output=True, text=True, check=False
    )
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and "cannot read failure" in r.stderr


def test_outputs_never_overwritten(tmp_path, capsys):
    out = tmp_path / "rows.json"
    out.write_text("mine", encoding="utf-8")
    assert main(["assess", "du2015_hexacopter", "--json", str(out)]) == 2
    assert out.read_text(encoding="utf-8") == "mine"
    assert "--force" in capsys.readouterr().err


def test_public_functions_name_the_bad_argument(hybrid):
    assert fts.assess("hybrid_fw_vtol", "rho1:loss").vehicle == "hybrid_fw_vtol"  # a name works
    cases = [
        (lambda: fts.assess(42, "rho1:loss"), "vehicle"),
        (lambda: fts.assess(hybrid, "rho1:loss", alpha_min="x", rho_ref=1.0), "alpha_min"),
        (lambda: fts.assess(hybrid, "rho1:loss", k_cap=0.5), "k_cap"),
        (lambda: fts.trim_case(hybrid, "rho9:loss"), "failure"),
        (lambda: hybrid.with_u0([1.0, 2.0]), "u0_full"),
        (lambda: hybrid.scaled({"rho1": "x"}), "K"),
        (lambda: fts.enumerate_cases(hybrid, orders=[0]), "orders"),
        (lambda: fts.enumerate_cases(hybrid, modes=["lok"]), "modes"),
    ]
    for call, field in cases:
        with pytest.raises(fts.InputError) as err:
            call()
        assert err.value.field == field, (field, str(err.value))


def test_enumerate_order_zero_in_a_scenario(tmp_path):
    p = _scenario(tmp_path, "name: s\nvehicle: hybrid_fw_vtol\nfailures: [{enumerate: {orders: [0]}}]\n")
    with pytest.raises(fts.InputError, match=r"failures\[0\]\.enumerate\.orders"):
        fts.load_scenario(p)


def test_a_vehicle_without_state_matrix_gets_gravity_and_kinematics(tmp_path):
    """Omitted A: the rigid-body matrix at the model's speed, not zero (a zero A fails every rank test)."""
    from ftsizing.model.vehicle import rigid_body_state_matrix

    given = yaml.safe_load((MODELS / "hexacopter_pnpnpn.yaml").read_text(encoding="utf-8"))
    path = tmp_path / "no_a.yaml"
    path.write_text(yaml.safe_dump({k: v for k, v in given.items() if k != "state_matrix"}), encoding="utf-8")
    v = fts.load_vehicle(path)
    np.testing.assert_array_equal(v.A, np.array(given["state_matrix"], dtype=float))  # its hover A
    cruise = fts.load_vehicle(MODELS / "hybrid_fw_vtol.yaml")
    np.testing.assert_array_equal(rigid_body_state_matrix(19.0, 9.8)[6:, :], cruise.A[6:, :])
    single = fts.assess(v, "f1:loss", rho_ref=1.0)
    assert single.rank_full and single.rank_margin > 1e-3
