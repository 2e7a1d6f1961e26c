"""``ftsizing run``: the main job, its summary and its run directory."""

import csv
import html
import json
from pathlib import Path

import pytest

from ftsizing.cli import main
from output_validation import check_run_directory

# Sizing paper, Tables 3 and 4 (hybrid FW-VTOL column): expected verdicts.
HYBRID_TABLE3 = {
    "ρ1 or ρ2": True,
    "η1 or η2": True,
    "ζ": True,
    "ρ1 & ρ2": True,
    "η1 & η2": True,
    "ρ & η": True,
    "ρ1 & τ": True,
    "ρ2 & τ": True,
}
HYBRID_TABLE4 = {**HYBRID_TABLE3, "ζ": False}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "paper"
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = main(["run", "--out", str(out)])
    return status, out, buf.getvalue()


def test_run_succeeds_and_prints_the_summary(run):
    status, out, text = run
    assert status == 3  # answered: Tables 3 and 4 hold uncontrollable cases
    assert "MDAO loop (alpha 1): converged in" in text
    assert "MTOW: single pass" in text and f"results in {out}/" in text and "report.html" in text
    assert "assessment paper_lock_in_place" in text and "case 4 (alpha 0.25)" in text
    # every effector, K = 1 included, and enough digits to tell 1.00006 from 1
    summary = json.loads((out / "summary.json").read_text())
    km = summary["mdao"]["kmax"]
    assert 0 < km["eta1"] - 1 < 1e-4
    line = next(s for s in text.splitlines() if s.startswith("  K_max:"))
    assert f"eta1={km['eta1']:.7f}" in line and "rho1=1 " in line and "tau_p=1 " in line


def test_format_k_tells_small_increments_from_one():
    from ftsizing.io.results import format_k

    assert [format_k(k) for k in (1.0, 1 + 4e-7, 1.0000636, 1.0052, 1.8807, None, float("nan"))] == [
        "1",
        "1",
        "1.0000636",
        "1.00520",
        "1.881",
        "-",
        "-",
    ]


def test_run_directory_holds_every_product(run):
    _, out, _ = run
    for name in (
        "summary.json",
        "mdao.json",
        "mdao-cases.csv",
        "mdao-history.csv",
        "sizing.json",
        "sizing-kmax.csv",
        "sizing-scenarios.csv",
        "n2.html",
        "assessment-paper_loss_of_effectiveness.json",
        "assessment-paper_lock_in_place.csv",
    ):
        assert (out / name).stat().st_size > 0, name
    for stem in ("convergence", "kmax_single_pass_vs_converged", "sizing/kmax"):
        for ext in ("png", "svg"):
            assert (out / "figures" / f"{stem}.{ext}").stat().st_size > 0
    assert "<html" in (out / "n2.html").read_text(errors="replace")[:2000].lower()


def test_summary_numbers_are_consistent(run):
    _, out, _ = run
    summary = json.loads((out / "summary.json").read_text())
    mdao = json.loads((out / "mdao.json").read_text())
    m = summary["mdao"]
    assert m["converged"] and 1 < m["iterations"] <= 10
    assert m["kmax"] == mdao["kmax"] and m["MTOW_kg"] == mdao["MTOW_kg"]
    assert len(m["residuals"]) == m["iterations"]
    # the single pass is Table 5 case 1 sized on the vehicle as published
    case1 = summary["sizing"]["cases"][0]
    assert case1["alpha"] == 1.0
    assert m["first_pass"]["kmax"] == pytest.approx(case1["kmax"], rel=1e-9)
    with (out / "mdao-history.csv").open() as fh:
        history = list(csv.DictReader(fh))
    assert len(history) == m["iterations"]
    assert float(history[-1]["MTOW_kg"]) == pytest.approx(m["MTOW_kg"], rel=1e-9)


def test_every_file_has_its_documented_schema(run):
    _, out, _ = run
    assert check_run_directory(out) == [
        "assessment-paper_lock_in_place.csv",
        "assessment-paper_lock_in_place.json",
        "assessment-paper_loss_of_effectiveness.csv",
        "assessment-paper_loss_of_effectiveness.json",
        "mdao-cases.csv",
        "mdao-history.csv",
        "mdao.json",
        "run-info.json",
        "sizing-kmax.csv",
        "sizing-scenarios.csv",
        "sizing.json",
        "summary.json",
    ]
    mdao = json.loads((out / "mdao.json").read_text())
    # every array of the model is keyed by the names of its entries (66 cases, 10 effectors, ...)
    keys = {name: v["keys"] for name, v in mdao["values"].items()}
    assert keys["data:sizing:cases:K"] == "case×effector" and keys["data:control:rank:margin"] == "case"
    assert keys["data:weight:propulsion:vtol:rotor:mass"] == "effector_group:vtol_rotor"
    assert keys["data:control:effectiveness:linear"] == "axis×effector"
    assert "entry" not in {str(k).split("×")[0] for k in keys.values()}
    cases = mdao["values"]["data:control:xacai:as_sized"]["value"]
    assert len(cases) == 66 and "rho1:lock@-25deg, tau2:loss" in cases
    assert mdao["values"]["data:weight:mtow"] == {
        "units": "kg",
        "keys": None,
        "value": mdao["MTOW_kg"],
    }
    summary = json.loads((out / "summary.json").read_text())
    grid = summary["assessment"][1]["verdicts"]  # the fixed wing has no VTOL rotor: null, not left out
    assert {r["failures"]: r["fixed_wing_ultrastick25e"] for r in grid}["ρ1 & τ"] is None


def test_assessment_reproduces_tables_3_and_4(run):
    _, out, _ = run
    summary = json.loads((out / "summary.json").read_text())
    tables = {
        a["scenario"]: {r["failures"]: r["hybrid_fw_vtol"] for r in a["verdicts"]}
        for a in summary["assessment"]
    }
    assert tables["paper_loss_of_effectiveness"] == HYBRID_TABLE3
    assert tables["paper_lock_in_place"] == HYBRID_TABLE4


def test_report_shows_tables_3_and_4_and_links_n2(run):
    _, out, _ = run
    text = (out / "report.html").read_text(encoding="utf-8")
    for scenario, table in (
        ("paper_loss_of_effectiveness", HYBRID_TABLE3),
        ("paper_lock_in_place", HYBRID_TABLE4),
    ):
        section = text.split(f'id="assessment-{scenario}"', 1)[1].split("</section>", 1)[0]
        for failures, ok in table.items():
            verdict = "controllable" if ok else "uncontrollable"
            assert (
                f'data-verdict="{verdict}" data-vehicle="hybrid_fw_vtol" '
                f'data-failures="{html.escape(failures)}"'
            ) in section, (scenario, failures)
    assert 'href="n2.html"' in text and "MDAO loop" in text and "K_max converged" in text
    info = json.loads((out / "run-info.json").read_text())
    assert info["command"] == "run" and set(info["times_s"]) >= {"assessment", "sizing", "mdao", "total"}


def test_run_never_writes_into_a_used_directory(run, capsys):
    _, out, _ = run
    before = (out / "summary.json").read_text()
    assert main(["run", "--out", str(out), "--no-figures"]) == 2
    assert "not empty" in capsys.readouterr().err
    assert (out / "summary.json").read_text() == before


def test_default_directories_are_fresh(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    scenario = str(Path(__file__).parent / "data" / "doe_small.yaml")
    assert main(["run", scenario, "--no-figures"]) == 0
    assert main(["run", scenario, "--no-figures"]) == 0
    runs = sorted(p.name for p in (tmp_path / "ftsizing-runs").iterdir())
    assert len(runs) == 2 and all(r.startswith("run-doe_small-") for r in runs)
    assert not any((tmp_path / "ftsizing-runs" / r / "n2.html").exists() for r in runs)
    capsys.readouterr()


def test_unknown_scenario_is_one_line_error(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "no_such_scenario"]) == 2
    err = capsys.readouterr().err
    assert "unknown scenario 'no_such_scenario'" in err and err.count("\n") == 1
    assert not any(tmp_path.iterdir())  # no run directory left behind


@pytest.mark.parametrize("command, option", [("run", "--out"), ("size", "--out"), ("assess", "--json")])
def test_a_one_process_command_refuses_to_run_on_several_mpi_ranks(
    tmp_path, monkeypatch, capsys, command, option
):
    """Under ``mpirun -n 2`` every rank would run the whole job into the same files."""
    monkeypatch.setenv("OMPI_COMM_WORLD_SIZE", "2")
    out = tmp_path / "out"
    assert main([command, "paper_case_study", option, str(out)]) == 2
    err = capsys.readouterr().err
    assert f"`ftsizing {command}` runs in one process" in err and "2 MPI ranks" in err
    assert "ftsizing doe" in err
    assert not out.exists()  # refused before any work


@pytest.mark.parametrize(
    "env, ranks",
    [
        ({}, 1),
        ({"OMPI_COMM_WORLD_SIZE": "4"}, 4),
        ({"PMI_SIZE": "3"}, 3),
        ({"PMI_SIZE": "x"}, 1),
        ({"OMPI_COMM_WORLD_SIZE": "1"}, 1),
    ],
)
def test_mpi_ranks_reads_the_launcher_environment(env, ranks):
    from ftsizing.cli.main import mpi_ranks

    assert mpi_ranks(env) == ranks
