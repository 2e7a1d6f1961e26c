"""`ftsizing assess`, `models`, `scenarios`: output formats."""

import csv
import json

from ftsizing.cli import main
from output_validation import check_file


def test_assess_json_and_csv(tmp_path, capsys):
    j, c = tmp_path / "a.json", tmp_path / "a.csv"
    assert main(["assess", "paper_lock_in_place", "--json", str(j), "--csv", str(c)]) == 3  # Table 4's "no"s
    out = capsys.readouterr().out
    assert "rho_ref = 1.7653" in out and "controllable" in out
    assert out.rstrip().endswith(f"done: wrote {j} and {c}")  # says where it wrote
    doc = json.loads(j.read_text(encoding="utf-8"))
    assert doc["scenario"] == "paper_lock_in_place"
    assert abs(doc["rho_ref"] - 1.765) < 1e-3
    row = doc["rows"][0]
    for key in (
        "vehicle",
        "failure",
        "xacai",
        "max_xacai",
        "binding",
        "rank_full",
        "rank_margin",
        "controllable",
    ):
        assert key in row
    assert row["vehicle"] == "fixed_wing_ultrastick25e"
    rows = list(csv.DictReader(c.open(encoding="utf-8")))
    assert len(rows) == len(doc["rows"]) == 30
    # the documented schemas (docs/outputs.md): every key written, one value per CSV cell
    check_file(j, "assessment-<scenario>.json")
    assert "vehicle" not in doc and doc["vehicles"] == ["fixed_wing_ultrastick25e", "hybrid_fw_vtol"]
    cells = check_file(c, "assessment-<scenario>.csv")
    assert cells[0]["K_authority_zeta"] == "3.0" and cells[0]["K_authority_rho1"] == ""  # rho1 failed
    assert float(cells[0]["delta0_rho1_rad"]) == doc["rows"][0]["delta0"]["rho1"]
    assert doc["effector_units"]["rho1"] == "rad" and doc["effector_units"]["tau_p"] == "1"


def test_lists(capsys):
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    assert "hybrid_fw_vtol" in out and "hexacopter_ppnnpn" in out
    assert main(["scenarios"]) == 0
    assert "paper_lock_in_place" in capsys.readouterr().out


def test_path_works_as_well_as_name(tmp_path, capsys):
    from ftsizing.io.resources import find_resource

    path = find_resource("du2015_hexacopter", "scenarios")
    assert main(["assess", str(path)]) == 3  # PNPNPN: no rotor loss is controllable
    assert "hexacopter_pnpnpn" in capsys.readouterr().out


def test_index_option_is_checked_against_the_registry(capsys):
    """``--index`` picks a registered verdict index; an unknown one is refused before any work."""
    assert main(["assess", "paper_lock_in_place", "--index", "bogus"]) == 2
    assert "--index: unknown index 'bogus'" in capsys.readouterr().err
    status = main(["assess", "paper_lock_in_place", "--index", "xacai", "--allow-unmet"])
    out = capsys.readouterr().out
    assert status == 0 and "UNCONTROLLABLE: 12 of 30" in out
