"""``ftsizing size``: run directory, outputs, figures, refusals."""

import csv
import json

import pytest

from ftsizing.cli import main
from output_validation import check_file, check_run_directory


def test_size_writes_tables_json_and_figures(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["size", "paper_sizing", "--case", "1", "--out", str(out)]) == 3  # 18 uncontrollable
    text = capsys.readouterr().out
    assert "66 failure scenarios enumerated, 48 controllable" in text
    assert "zeta   driven by rho1:lock@-25deg, tau2:loss" in text
    rows = list(csv.DictReader((out / "kmax.csv").open()))
    zeta = [r for r in rows if r["index"] == "xacai" and r["effector"] == "zeta"]
    assert len(zeta) == 1 and float(zeta[0]["kmax"]) > 1.2
    assert zeta[0]["kmax_driver"] == "rho1:lock@-25deg, tau2:loss"
    doc = json.loads((out / "sizing.json").read_text())
    assert [c["alpha"] for c in doc["cases"]] == [1.0]
    assert len(doc["cases"][0]["scenarios"]) == 48
    scen = list(csv.DictReader((out / "scenarios.csv").open()))
    assert len(scen) == 2 * 48  # XACAI and the ACAI comparison
    assert check_run_directory(out) == ["kmax.csv", "run-info.json", "scenarios.csv", "sizing.json"]
    assert {"K_tau1", "delta0_rho1_rad", "delta0_tau1", "xacai_SI", "solve_time_s"} <= set(scen[0])
    for name in ("kmax", "acai_vs_xacai_case1", "heatmap_case1"):
        for ext in ("png", "svg"):
            assert (out / "figures" / f"{name}.{ext}").stat().st_size > 1000
    assert f"results in {out}/" in text and "report.html" in text
    report = (out / "report.html").read_text(encoding="utf-8")
    assert "Sizing: paper_sizing" in report and "rho1:lock@-25deg, tau2:loss" in report
    assert report.count("<img ") == 3 and "✕ failed" in report  # figures inlined, failed effectors marked


def test_rerun_never_overwrites_without_force(tmp_path, capsys):
    out = tmp_path / "run"
    args = ["size", "paper_sizing", "--case", "4", "--out", str(out), "--no-figures", "--allow-unmet"]
    assert main(args) == 0
    before = (out / "sizing.json").read_text()
    capsys.readouterr()
    assert main(args) == 2
    assert "not empty" in capsys.readouterr().err
    assert (out / "sizing.json").read_text() == before
    assert main([*args, "--force"]) == 0


def test_default_run_directories_are_fresh(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    args = ["size", "paper_sizing", "--case", "4", "--no-figures", "--allow-unmet"]
    assert main(args) == 0 and main(args) == 0
    runs = sorted((tmp_path / "ftsizing-runs").iterdir())
    assert len(runs) == 2 and all((r / "kmax.csv").exists() for r in runs)


def test_json_and_csv_files_refused_before_the_run(tmp_path, capsys):
    target = tmp_path / "mine.json"
    target.write_text("keep me")
    code = main(["size", "paper_sizing", "--json", str(target), "--out", str(tmp_path / "r")])
    assert code == 2
    assert "exists already" in capsys.readouterr().err
    assert target.read_text() == "keep me"
    assert not (tmp_path / "r").exists()
    csv_path = tmp_path / "table.csv"
    assert (
        main(
            [
                "size",
                "paper_sizing",
                "--case",
                "4",
                "--csv",
                str(csv_path),
                "--json",
                str(tmp_path / "new.json"),
                "--out",
                str(tmp_path / "r2"),
                "--no-figures",
            ]
        )
        == 3  # paper_sizing screens 18 of its 66 scenarios out as uncontrollable
    )
    assert csv_path.read_text().startswith("index,case,alpha,failure,status")
    assert json.loads((tmp_path / "new.json").read_text())["scenario"] == "paper_sizing"
    check_file(tmp_path / "new.json", "sizing.json")
    check_file(csv_path, "scenarios.csv")


@pytest.mark.parametrize(
    "args, message",
    [
        (["--case", "7"], "unknown case 7"),
        (["--case", "0"], "unknown case 0"),
    ],
)
def test_bad_case_number(tmp_path, capsys, args, message):
    assert main(["size", "paper_sizing", *args, "--out", str(tmp_path / "r")]) == 2
    assert message in capsys.readouterr().err


def test_scenario_without_sizing_section(capsys, tmp_path):
    assert main(["size", "paper_lock_in_place", "--out", str(tmp_path / "r")]) == 2
    assert "sizing: no sizing section" in capsys.readouterr().err


def test_out_is_a_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["size", "paper_sizing", "--case", "4", "--out", str(f), "--no-figures"]) == 2
    assert "not a directory" in capsys.readouterr().err
