"""Outputs are never lost or half-written unnoticed, and unmet requirements are loud."""

from __future__ import annotations

import csv
import errno
import json
import re

import pytest
import yaml

from ftsizing.cli import main
from ftsizing.io.rundir import INCOMPLETE, fresh_run_directory, safe_name
from test_bad_input_corpus import HEX, HYB, HYB_STUDY, ROOT


def _lines(err: str) -> list[str]:
    """The command's own lines on stderr (the progress bar's are drawn with carriage returns)."""
    return re.findall(r"ftsizing: [^\r\n]*", err)


def _write(folder, name, data):
    (folder / name).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return str(folder / name)


@pytest.fixture
def hex_sizing(tmp_path):
    _write(tmp_path, "v.yaml", HEX)
    return _write(
        tmp_path,
        "s.yaml",
        {
            "name": "hex",
            "vehicle": "v.yaml",
            "reference": {"vehicle": "v.yaml"},
            "failures": ["none", "f1:loss=0.2"],
            "sizing": {"cases": [0.5]},
        },
    )


# --------------------------------------------------------------- interrupted and failed runs
def test_interrupted_sizing_leaves_no_directory(hex_sizing, tmp_path, monkeypatch, capsys):
    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("ftsizing.sizing.study.size_case", interrupt)
    out = tmp_path / "r"
    assert main(["size", hex_sizing, "--out", str(out), "--no-figures"]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert not out.exists()


def test_interrupted_figures_leave_a_directory_marked_incomplete(hex_sizing, tmp_path, monkeypatch, capsys):
    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("ftsizing.plots.sizing.save_all", interrupt)
    out = tmp_path / "r"
    assert main(["size", hex_sizing, "--out", str(out)]) == 130
    err = capsys.readouterr().err
    assert (out / INCOMPLETE).is_file() and (out / "sizing.json").is_file()
    assert "did not finish" in err and str(out / INCOMPLETE) in err and "Traceback" not in err
    assert len(_lines(err)) == 2


def test_interrupted_run_keeps_its_marker(tmp_path, monkeypatch, capsys):
    """``run`` writes its directory first: interrupted in the sizing, the assessment stays, marked."""
    (tmp_path / "v.yaml").write_text((ROOT / "models" / "hybrid_fw_vtol.yaml").read_text())
    scenario = _write(tmp_path, "s.yaml", HYB_STUDY)

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("ftsizing.sizing.study.size_case", interrupt)
    out = tmp_path / "r"
    assert main(["run", scenario, "--out", str(out), "--no-figures"]) == 130
    err = capsys.readouterr().err
    assert (out / INCOMPLETE).is_file()
    assert (out / "assessment-paper_case_study.json").is_file()
    assert not (out / "summary.json").exists()
    assert f"1 file(s) left in {out}/" not in err and "file(s) left in" in err


def test_complete_run_has_no_marker(hex_sizing, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["size", hex_sizing, "--out", str(out), "--no-figures"]) == 0
    assert not (out / INCOMPLETE).exists() and (out / "report.html").is_file()


def test_disk_full_during_the_run_is_one_line(hex_sizing, tmp_path, monkeypatch, capsys):
    def full(text, path=None, *, force=False):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr("ftsizing.sizing.study.text_out", full)
    out = tmp_path / "r"
    assert main(["size", hex_sizing, "--out", str(out), "--no-figures"]) == 4
    err = capsys.readouterr().err
    assert "Traceback" not in err
    first = _lines(err)[0]
    assert first.startswith("ftsizing: error: ") and "No space left on device" in first
    assert f"{out}/scenarios.csv: cannot write" in first  # the first file written by study.text_out
    assert (out / INCOMPLETE).is_file() and (out / "kmax.csv").is_file()  # written before


def test_dev_full_refused_before_the_work(hex_sizing, tmp_path, monkeypatch, capsys):
    def never(*args, **kwargs):
        raise AssertionError("sizing started")

    monkeypatch.setattr("ftsizing.sizing.study.size", never)
    assert main(["size", hex_sizing, "--json", "/dev/full", "--force", "--out", str(tmp_path / "r")]) == 2
    assert "/dev/full: --json" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_escaping_name_stays_inside(tmp_path, monkeypatch):
    """A name from a file never becomes a path outside the runs folder."""
    monkeypatch.chdir(tmp_path)
    assert safe_name("x/../../../escaped") == "x_.._.._.._escaped"
    assert safe_name("..") == "unnamed" and safe_name("") == "unnamed"
    path = fresh_run_directory(None, "size-x/../../../escaped")
    assert path.resolve().parent == (tmp_path / "ftsizing-runs").resolve()
    assert (path / INCOMPLETE).is_file()


# --------------------------------------------------------------- unmet requirements
@pytest.fixture(scope="module")
def capped(tmp_path_factory):
    """The sizing paper's scenarios with every sizing factor capped at 1: case 1 cannot be met."""
    folder = tmp_path_factory.mktemp("capped")
    data = yaml.safe_load((ROOT / "scenarios" / "paper_sizing.yaml").read_text(encoding="utf-8"))
    data["sizing"]["k_cap"] = 1.0
    data["sizing"]["compare"] = []
    return _write(folder, "capped.yaml", data)


def test_size_unmet_is_loud(capped, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["size", capped, "--case", "1", "--out", str(out), "--no-figures"]) == 3
    text = capsys.readouterr().out
    doc = json.loads((out / "sizing.json").read_text())
    unmet = doc["unmet"]
    assert unmet["count"] == len(doc["cases"][0]["not_met"]) > 0
    assert unmet["cases"][0]["case"] == 1 and unmet["cases"][0]["count"] == unmet["count"]
    assert f"REQUIREMENT NOT MET for {unmet['count']} scenario(s) in 1 case(s)" in text
    assert unmet["cases"][0]["failures"][0] in text
    with open(out / "kmax.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert {r["not_met"] for r in rows} == {str(unmet["count"])}
    assert not (out / INCOMPLETE).exists()  # every output written


def test_size_unmet_allowed(capped, tmp_path, capsys):
    assert (
        main(["size", capped, "--case", "1", "--out", str(tmp_path / "r"), "--no-figures", "--allow-unmet"])
        == 0
    )
    assert "REQUIREMENT NOT MET" in capsys.readouterr().out


def test_size_met_has_an_empty_unmet(hex_sizing, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["size", hex_sizing, "--out", str(out), "--no-figures"]) == 0
    assert json.loads((out / "sizing.json").read_text())["unmet"] == {"count": 0, "cases": []}
    assert "NOT MET" not in capsys.readouterr().out
    with open(out / "kmax.csv", newline="") as fh:
        assert {r["not_met"] for r in csv.DictReader(fh)} == {"0"}


def test_run_status_reads_the_loop_and_the_sizing():
    from ftsizing.cli.run import _mdao_sized, run_status

    rows = [
        {"failure": "a", "status": "optimal", "potentially_controllable": True},
        {"failure": "b", "status": "infeasible", "potentially_controllable": True},
        {"failure": "c", "status": "not sized", "potentially_controllable": False},
    ]
    m = {**_mdao_sized(rows), "converged": True}
    assert m == {"cases_total": 3, "cases_sized": 1, "cases_not_met": ["b"], "converged": True}
    met = {"sizing": {"unmet": {"count": 0, "cases": []}}}
    assert run_status({**met, "mdao": m}, False) == 3
    assert run_status({**met, "mdao": m}, True) == 0
    none = {
        **_mdao_sized([{**r, "status": "not sized", "potentially_controllable": False} for r in rows]),
        "converged": True,
    }
    assert run_status({**met, "mdao": none}, False) == 3  # no case sized: never a quiet design
    ok = {**_mdao_sized(rows[:1]), "converged": True}
    assert run_status({**met, "mdao": ok}, False) == 0
    assert run_status({**met, "mdao": {**ok, "converged": False}}, False) == 3  # not a design
    assert run_status({"sizing": {"unmet": {"count": 2, "cases": []}}, "mdao": ok}, False) == 3


def test_help_documents_the_exit_status(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "3 answered, and some requirement is not met" in text
    assert "--allow-unmet" in text and "INCOMPLETE" in text


def test_hybrid_fixture_is_the_bundled_model():
    assert HYB["name"] == "hybrid_fw_vtol"


def test_run_unmet_is_loud(tmp_path, capsys):
    """A loop that cannot size (sizing.k_cap 1, mdao.alpha 1.5): no case sized, exit 3, every file written."""
    data = yaml.safe_load((ROOT / "scenarios" / "paper_case_study.yaml").read_text(encoding="utf-8"))
    data["sizing"]["k_cap"] = 1.0
    data["mdao"]["alpha"] = 1.5
    data["mdao"].pop("case", None)
    data["outputs"] = {"assessment": None}
    scenario = _write(tmp_path, "loud.yaml", data)
    out = tmp_path / "r"
    assert main(["run", scenario, "--out", str(out), "--no-figures"]) == 3
    text = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sizing"]["unmet"]["count"] > 0
    assert summary["mdao"]["cases_sized"] == 0 and summary["mdao"]["cases_total"] > 0
    assert "NO CASE SIZED" in text and "REQUIREMENT NOT MET" in text
    assert not (out / INCOMPLETE).exists()
