"""Every "no" of ``ftsizing assess`` carries its reason; a ρ_ref of 0 names the axis without authority."""

from pathlib import Path

import numpy as np
import pytest

from ftsizing.cli.main import main
from ftsizing.controllability.reasons import missing_authority

TEMPLATES = Path(__file__).resolve().parents[1] / "models" / "templates"


def test_missing_authority_names_empty_axes_and_unreached_directions():
    Bl = np.array([[1.0, 0.0, 0.5], [0.0, 2.0, 0.0], [0.0, 0.0, 0.0]])
    assert missing_authority(Bl, np.zeros_like(Bl), "LMN") == "no effector acts on N"
    # three columns, four axes: the direction they miss is reported, here mostly N
    B = np.array([[1.0, 1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    B[3] = [0.05, 0.0, 0.0]
    text = missing_authority(B, np.zeros_like(B), "XLMN")
    assert text.startswith("no effort along") and "mostly N" in text
    assert missing_authority(np.eye(4), np.zeros((4, 4)), "XLMN") is None


def test_even_terms_count_as_authority():
    """A surface whose only effect on X is its drag (an even term) still acts on X."""
    Bl = np.array([[0.0, 0.0], [1.0, -1.0]])
    Bnl = np.array([[-0.1, -0.1], [0.0, 0.0]])
    assert missing_authority(Bl, Bnl, "XL") is None
    assert missing_authority(Bl, np.zeros_like(Bnl), "XL") == "no effector acts on X"


def _write(folder, name, text):
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_each_no_in_assess_says_why(tmp_path, capsys):
    model = TEMPLATES / "multirotor_hover.yaml"
    path = _write(
        tmp_path,
        "quad.yaml",
        f"name: quad\nvehicle: {model}\nreference: {{vehicle: {model}}}\n"
        "requirement: {k_cap: 3, alpha_min: 0.25}\nfailures:\n  - none\n  - m1:loss\n  - m2:loss=0.99\n",
    )
    main(["assess", str(path)])
    out = capsys.readouterr().out
    reasons = out.split("why not controllable:\n", 1)[1].splitlines()
    assert reasons[0].startswith("  m1:loss: PBH rank deficient (rank 8 of 9 states, margin 4.1e-18 below")
    assert "no authority: no effort along" in reasons[0] and "mostly N" in reasons[0]
    assert reasons[1].startswith("  m2:loss=0.99: max XACAI ")
    assert "< required 0.0466 within the K cap" in reasons[1]
    assert len([line for line in out.splitlines() if line.rstrip().endswith(" no")]) == 2


@pytest.fixture()
def tailless(tmp_path):
    """A flying wing with elevons and a propeller: nothing acts on yaw (N)."""
    text = (TEMPLATES / "fixed_wing_cruise.yaml").read_text(encoding="utf-8")
    head = text[: text.index("effectors:")]
    model = _write(
        tmp_path,
        "wing.yaml",
        head + "effectors:\n"
        "  - {name: elevon_r, kind: surface, limits_deg: [-25, 25], partner: elevon_l,\n"
        "     derivatives: {X: -0.1, L: -6.0, M: -5.0}, even: [X]}\n"
        "  - {name: elevon_l, kind: surface, limits_deg: [-25, 25], partner: elevon_r,\n"
        "     derivatives: {X: -0.1, L: 6.0, M: -5.0}, even: [X]}\n"
        "  - {name: prop, kind: rotor, limits: [0, 1], derivatives: {X: 7.0},\n"
        "     basis: {role: forward, max_thrust_N: 7.0}}\n",
    )
    return _write(
        tmp_path,
        "wing_study.yaml",
        f"name: wing\nvehicle: {model}\nreference: {{vehicle: {model}}}\n"
        "requirement: {k_cap: 3, alpha_min: 0.25}\nfailures: [none]\n",
    )


def test_a_zero_reference_names_the_axis_without_authority(tailless, capsys):
    main(["assess", str(tailless)])
    out = capsys.readouterr().out
    assert "rho_ref = 0.0000" in out
    assert "  none: no authority: no effector acts on N (max XACAI 0)" in out
    line = next(line for line in out.splitlines() if line.startswith("rho_ref = 0:"))
    assert "has no authority (no effector acts on N)" in line
    assert "authority_axes (X L M N)" in line


def test_report_explains_max_xacai_and_a_zero_reference(tailless, tmp_path, capsys):
    """The verdict grid says what max XACAI is (it may exceed ρ_ref) and why ρ_ref is 0."""
    from ftsizing.report.html import build_report

    run = tmp_path / "run"
    run.mkdir()
    main(["assess", str(tailless), "--json", str(run / "assessment-wing.json")])
    capsys.readouterr()
    html = build_report(run)
    assert "It can exceed ρ_ref, which is the healthy vehicle" in html
    assert "max XACAI: K ≤ cap, may exceed ρ_ref" in html
    assert "ρ_ref = 0: the reference vehicle has no authority on some axis" in html


def test_console_explains_max_xacai_when_it_exceeds_the_reference(capsys):
    main(["assess", "paper_lock_in_place"])
    out = capsys.readouterr().out
    assert "max XACAI: the largest XACAI of the failed vehicle with its live effectors resized" in out
    assert "It can exceed rho_ref" in out


def test_each_no_over_conditions_says_why(capsys):
    """Over conditions each "no" names its condition and reason (hover rotor losses: u0' on the edge)."""
    main(["assess", "hybrid_hover_cruise"])
    out = capsys.readouterr().out
    table = out.split("why not controllable:\n", 1)[0]
    noes = [line for line in table.splitlines() if line.rstrip().endswith(" no")]
    reasons = out.split("why not controllable:\n", 1)[1].splitlines()
    assert len(noes) == 5
    assert reasons[0] == (
        "  hover, tau1:loss: max XACAI +0.0000 < required 0.0060 within the K cap: the effort to hold, "
        "u0', is on the boundary of what the effectors attain even resized"
    )
    assert reasons[4].startswith("  cruise, zeta:lock@-25deg: max XACAI +0.1320 < required 0.5904")
