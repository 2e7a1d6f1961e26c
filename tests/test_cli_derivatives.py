"""``ftsizing derivatives``: every bundled configuration model, both sources, its files."""

from __future__ import annotations

import importlib.util
import json
import os
from pathlib import Path

import pytest

from ftsizing.cli.main import main
from ftsizing.model.aero.summary import COEFFICIENT_ORDER
from output_validation import check_csv, check_json

ROOT = Path(__file__).resolve().parents[1]
HAVE_OPTVL = importlib.util.find_spec("optvl") is not None
needs_optvl = pytest.mark.skipif(
    not HAVE_OPTVL and not os.environ.get("CI"), reason="OptVL is not installed (pip install 'ftsizing[vlm]')"
)


def _is_configuration(stem: str) -> bool:
    from ruamel.yaml import YAML

    return "configuration" in YAML(typ="safe").load((ROOT / "models" / f"{stem}.yaml").read_text())


#: every bundled configuration model (a design), found, not listed
MODELS = sorted(p.stem for p in (ROOT / "models").glob("*.yaml") if _is_configuration(p.stem))


def _run(tmp_path, model, aero):
    out = tmp_path / f"{model}-{aero}.json"
    assert main(["derivatives", model, "--aero", aero, "--json", str(out)]) == 0
    return check_json(out, "derivatives.json")


def test_every_configuration_model_is_found():
    expected = {"fixed_wing_design", "hybrid_fw_vtol_design", "ultrastick25e_design", "m600_hexacopter"}
    assert expected <= set(MODELS)


@pytest.mark.parametrize("model", MODELS)
def test_textbook_on_every_configuration_model(tmp_path, model, capsys):
    doc = _run(tmp_path, model, "textbook")
    text = capsys.readouterr().out
    assert "reference:" in text and "coefficients" in text
    _check_document(doc)


@needs_optvl
@pytest.mark.parametrize("model", MODELS)
def test_vlm_on_every_configuration_model_with_surfaces(tmp_path, model, capsys):
    has_surfaces = model != "m600_hexacopter"
    if not has_surfaces:
        assert main(["derivatives", model, "--aero", "vlm"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and f"{model}.yaml: aero:" in err and "no control surfaces" in err
        return
    doc = _run(tmp_path, model, "vlm")
    _check_document(doc)
    assert doc["reference"]["alpha_deg"] is not None
    for name, e in doc.items():
        if name != "reference" and e["kind"] == "surface":
            assert e["source"] == "vlm"


def _check_document(doc):
    """Keys: 'reference' and the effectors; each effector's coefficients then its SI column,
    related by the reference values the document states."""
    r = doc["reference"]
    q, S, b, c = r["dynamic_pressure_Pa"], r["area_m2"], r["span_m"], r["chord_m"]
    effectors = {k: v for k, v in doc.items() if k != "reference"}
    assert effectors
    for e in effectors.values():
        assert list(e)[:6] == list(COEFFICIENT_ORDER)
        if q == 0 or not S:
            assert all(e[k] is None for k in COEFFICIENT_ORDER)
            continue
        assert e["X"] == pytest.approx(-q * S * e["CD"], rel=1e-12, abs=1e-15)
        assert e["Y"] == pytest.approx(q * S * e["CY"], rel=1e-12, abs=1e-15)
        assert e["Z"] == pytest.approx(-q * S * e["CL"], rel=1e-12, abs=1e-15)
        assert e["L"] == pytest.approx(q * S * b * e["Cl"], rel=1e-12, abs=1e-15)
        assert e["M"] == pytest.approx(q * S * c * e["Cm"], rel=1e-12, abs=1e-15)
        assert e["N"] == pytest.approx(q * S * b * e["Cn"], rel=1e-12, abs=1e-15)


def test_reference_values_and_the_csv(tmp_path, capsys):
    j, c = tmp_path / "d.json", tmp_path / "d.csv"
    assert main(["derivatives", "fixed_wing_design", "--json", str(j), "--csv", str(c)]) == 0
    doc = check_json(j, "derivatives.json")
    rows = check_csv(c, "derivatives.csv")
    r = doc["reference"]
    assert (r["area_m2"], r["span_m"], r["chord_m"]) == (0.31, 1.27, 0.25)
    assert r["dynamic_pressure_Pa"] == pytest.approx(0.5 * 1.225 * 19.0**2, rel=1e-12)
    assert [row["effector"] for row in rows] == [k for k in doc if k != "reference"]
    rho1 = next(row for row in rows if row["effector"] == "rho1")
    assert float(rho1["L_SI"]) == pytest.approx(doc["rho1"]["L"], rel=1e-12)
    assert rho1["even"] == "X N"
    text = capsys.readouterr().out
    assert "q 221.1 Pa" in text and "S 0.31 m²" in text


def test_an_existing_output_needs_force(tmp_path, capsys):
    j = tmp_path / "d.json"
    j.write_text("{}")
    assert main(["derivatives", "fixed_wing_design", "--json", str(j)]) == 2
    assert "--force" in capsys.readouterr().err
    assert json.loads(j.read_text()) == {}
    assert main(["derivatives", "fixed_wing_design", "--json", str(j), "--force"]) == 0
    assert "reference" in json.loads(j.read_text())


def test_a_derivative_table_is_not_a_design(capsys):
    assert main(["derivatives", "fixed_wing_ultrastick25e"]) == 2
    err = capsys.readouterr().err.strip()
    assert "fixed_wing_ultrastick25e.yaml: configuration:" in err and "derivative table" in err


def test_an_unknown_condition_names_the_choices(capsys):
    assert main(["derivatives", "hybrid_fw_vtol_design", "--condition", "climb"]) == 2
    err = capsys.readouterr().err
    assert "--condition" in err and "no condition 'climb'" in err


def test_hover_has_no_coefficients(tmp_path):
    doc = _run(tmp_path, "m600_hexacopter", "textbook")
    assert doc["reference"]["dynamic_pressure_Pa"] == 0.0
    assert all(e["Cl"] is None for k, e in doc.items() if k != "reference")
