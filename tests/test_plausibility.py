"""Plausibility warnings: thrust below weight, mass against size; console and results."""

from __future__ import annotations

import copy
import json
import re

import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.io.resources import bundled_names
from ftsizing.model.plausibility import plausibility_warnings
from test_bad_input_corpus import HEX, HYB, ROOT

TEMPLATES = sorted((ROOT / "models" / "templates").glob("*.yaml"))


@pytest.mark.parametrize("name", [n for n in bundled_names("models") if n != "nasa_lpc"])
def test_bundled_models_are_plausible(name):
    assert plausibility_warnings(fts.load_vehicle(name)) == []


@pytest.mark.parametrize("path", [p for p in TEMPLATES if "scenario" not in p.name], ids=str)
def test_templates_are_plausible(path):
    assert plausibility_warnings(fts.load_vehicle(path)) == []


def _vehicle(tmp_path, data, name="v.yaml"):
    (tmp_path / name).write_text(yaml.safe_dump(data), encoding="utf-8")
    return fts.load_vehicle(tmp_path / name)


def test_heavy_hexacopter_warns_twice(tmp_path):
    """A mass no drone of this size has: 1200 kg on a half-metre drone with 37 N of thrust."""
    ws = plausibility_warnings(_vehicle(tmp_path, {**HEX, "mass_kg": 1200.0}))
    assert len(ws) == 2
    assert "at most 36.75 N, below the weight m g = 1.176e+04 N" in ws[0] and "in hover" in ws[0]
    assert "mass 1200 kg for a size of about 0.55 m" in ws[1]


def test_thrust_just_above_the_weight_is_quiet(tmp_path):
    thrust = 6 * 6.125
    assert plausibility_warnings(_vehicle(tmp_path, {**HEX, "mass_kg": 0.99 * thrust / 9.8})) == []
    ws = plausibility_warnings(_vehicle(tmp_path, {**HEX, "mass_kg": 1.01 * thrust / 9.8}))
    assert len(ws) == 1 and "below the weight" in ws[0]


def test_lift_rotors_below_the_weight_in_cruise(tmp_path):
    ws = plausibility_warnings(_vehicle(tmp_path, {**HYB, "mass_kg": 3.0}))  # 4 x 6.01 N < 29.4 N
    assert len(ws) == 1 and "with its lift rotors" in ws[0]


def test_hover_without_lift(tmp_path):
    data = copy.deepcopy(HYB)
    data["flight_condition"]["u_b0_m_s"] = 0.0
    data["effectors"] = [
        e for e in data["effectors"] if not str(e["name"]).startswith("tau") or e["name"] == "tau_p"
    ]
    data["nominal_effort"] = {"method": "zero"}
    ws = plausibility_warnings(_vehicle(tmp_path, data))
    assert any("no rotor gives thrust along Z" in w for w in ws)


def _warnings(err: str) -> list[str]:
    return re.findall(r"ftsizing: warning: [^\r\n]*", err)


def test_cli_prints_and_stores_the_warnings(tmp_path, capsys):
    heavy = {**HYB, "mass_kg": 3.0}
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(heavy), encoding="utf-8")
    (tmp_path / "s.yaml").write_text(
        yaml.safe_dump(
            {
                "name": "s",
                "vehicle": "v.yaml",
                "failures": ["none"],
                "reference": {"vehicle": "v.yaml", "exclude": ["tau1", "tau2", "tau3", "tau4"]},
                "sizing": {"cases": [0.25], "compare": []},
            }
        ),
        encoding="utf-8",
    )
    s = str(tmp_path / "s.yaml")
    assert main(["assess", s, "--json", str(tmp_path / "a.json")]) == 0
    lines = _warnings(capsys.readouterr().err)
    assert len(lines) == 1 and "v.yaml: hybrid_fw_vtol: total rotor thrust" in lines[0]
    stored = json.loads((tmp_path / "a.json").read_text())["warnings"]
    assert stored == [lines[0].removeprefix("ftsizing: warning: ")]
    assert main(["size", s, "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    assert len(_warnings(capsys.readouterr().err)) == 1
    assert json.loads((tmp_path / "r" / "sizing.json").read_text())["warnings"] == stored


def test_plausible_results_hold_an_empty_list(tmp_path, capsys):
    assert main(["assess", "du2015_hexacopter", "--json", str(tmp_path / "a.json")]) == 3  # PNPNPN losses
    assert json.loads((tmp_path / "a.json").read_text())["warnings"] == []
    assert "warning" not in capsys.readouterr().err
