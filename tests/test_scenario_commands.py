"""Every bundled scenario runs with every command it declares, and no other."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from ftsizing.cli import main
from ftsizing.io.resources import bundled_names, read_yaml
from ftsizing.model.scenario import COMMANDS, load_scenario

SCENARIOS = bundled_names("scenarios")
DECLARED = {name: load_scenario(name).commands for name in SCENARIOS}
#: The functions that do each command's work: none may be called before a refusal.
WORK = [
    "ftsizing.sizing.study.size",
    "ftsizing.controllability.assessment.run_assessment",
    "ftsizing.mdao.run_mdao",
    "ftsizing.mdao.drivers.doe.run_doe",
    "ftsizing.allocation.study.evaluate_allocators",
    "ftsizing.sizing.audit.audit_index",
    "ftsizing.dynamics.scenario_runs.run_simulation",
]
WRITES_A_DIRECTORY = {"size", "run", "doe", "evaluate", "audit"}


def _argv(command: str, scenario: str, out) -> list[str]:
    argv = [command, scenario]
    if command in WRITES_A_DIRECTORY:
        argv += ["--out", str(out)]
    if command in ("size", "run", "doe", "evaluate"):
        argv.append("--no-figures")
    return argv


UNDECLARED = [(s, c) for s in SCENARIOS for c in COMMANDS if c not in DECLARED[s]]


def test_every_bundled_scenario_declares_a_command():
    assert all(DECLARED.values()), DECLARED
    assert len(UNDECLARED) >= len(SCENARIOS)


@pytest.mark.parametrize("scenario, command", UNDECLARED)
def test_undeclared_command_refused_before_any_work(scenario, command, tmp_path, monkeypatch, capsys):
    def never(*args, **kwargs):
        raise AssertionError(f"{command} started work on {scenario}")

    for target in WORK:
        monkeypatch.setattr(target, never)
    monkeypatch.chdir(tmp_path)
    assert main(_argv(command, scenario, tmp_path / "r")) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"this scenario supports: {', '.join(DECLARED[scenario])}" in err, err
    assert f"{scenario}.yaml" in err
    assert list(tmp_path.iterdir()) == []


def test_scenarios_command_lists_what_each_supports(capsys):
    assert main(["scenarios"]) == 0
    text = capsys.readouterr().out
    for name, commands in DECLARED.items():
        assert f"commands: {', '.join(commands)}" in text.split(name, 1)[1].split("\n", 2)[1]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_check_says_what_each_supports(scenario, capsys):
    assert main(["check", scenario]) == 0
    assert f"commands it supports: {', '.join(DECLARED[scenario])}" in capsys.readouterr().out


DECLARED_PAIRS = [(s, c) for s in SCENARIOS for c in DECLARED[s]]


@pytest.mark.slow
@pytest.mark.parametrize("scenario, command", DECLARED_PAIRS)
def test_declared_command_runs(scenario, command, tmp_path, monkeypatch, capsys):
    """Each declared command finishes: status 0, or 3 when a requirement is not met or a case is
    uncontrollable (said in the summary)."""
    monkeypatch.chdir(tmp_path)
    status = main(_argv(command, scenario, tmp_path / "r"))
    captured = capsys.readouterr()
    assert status in (0, 3), captured.err
    assert "Traceback" not in captured.err
    if status == 3:
        assert any(w in captured.out for w in ("NOT MET", "NO CASE SIZED", "UNCONTROLLABLE:"))
    if command in WRITES_A_DIRECTORY:
        assert (tmp_path / "r").is_dir() and not (tmp_path / "r" / "INCOMPLETE").exists()


TEMPLATES = Path(__file__).resolve().parents[1] / "models" / "templates"
TEMPLATE = TEMPLATES / "scenario_template.yaml"
TEMPLATE_MODELS = sorted(p for p in TEMPLATES.glob("*.yaml") if "scenario" not in p.name)
TEMPLATE_SCENARIOS = sorted(TEMPLATES.glob("*scenario*.yaml"))
#: family -> (configuration template, its scenario, the vehicle's name in both)
FAMILY_TEMPLATES = {
    f: (
        TEMPLATES / f"configuration_{f}.yaml",
        TEMPLATES / f"scenario_configuration_{f}.yaml",
        f"my_{'hexacopter' if f == 'multirotor' else f}",
    )
    for f in ("multirotor", "quadplane", "fixed_wing")
}


def test_template_scenario_checks_and_assesses(capsys):
    assert main(["check", str(TEMPLATE)]) == 0
    assert "commands it supports: assess, size" in capsys.readouterr().out
    assert main(["assess", str(TEMPLATE)]) == 3  # a quadrotor's single rotor loss: uncontrollable
    out = capsys.readouterr().out
    assert "my_quad" in out and "m2:lock@+3" in out


def test_one_configuration_template_per_family():
    for family, (model, scenario, _) in FAMILY_TEMPLATES.items():
        assert model in TEMPLATE_MODELS and scenario in TEMPLATE_SCENARIOS, family
    assert len(TEMPLATE_MODELS) == 6 and len(TEMPLATE_SCENARIOS) == 4


@pytest.mark.parametrize("path", TEMPLATE_MODELS, ids=lambda p: p.name)
def test_every_template_model_loads_and_checks(path, capsys):
    import ftsizing as fts

    vehicle = fts.load_vehicle(path)
    family = path.stem.removeprefix("configuration_")
    if path.stem.startswith("configuration_"):
        design = vehicle.design
        assert design.family == family
        raw = read_yaml(path)["inputs"]
        marked = {k for k, q in raw.items() if q.get("assumed")}
        assert marked and marked <= set(design.assumed)  # every placeholder is reported as assumed
        assert not any(k.startswith("data:weight:inertia") for k in raw)  # the inertia is estimated
        assert np.all(np.linalg.eigvalsh(vehicle.inertia) > 0)
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr()
    assert f"model {vehicle.name!r} is valid" in out.out and "warning" not in out.err


@pytest.mark.parametrize("path", TEMPLATE_SCENARIOS, ids=lambda p: p.name)
def test_every_template_scenario_checks_and_assesses(path, capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # paths inside are the scenario's, not the current folder's
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr()
    assert "warning" not in out.err
    commands = "assess, size" if path == TEMPLATE else "assess, size, run"
    assert f"commands it supports: {commands}" in out.out
    assert main(["assess", str(path), "--json", str(tmp_path / "a.json")]) == (3 if path == TEMPLATE else 0)
    out = capsys.readouterr()
    assert "Traceback" not in out.err and "warning" not in out.err
    result = json.loads((tmp_path / "a.json").read_text())
    assert result["warnings"] == []


@pytest.mark.parametrize("family", sorted(FAMILY_TEMPLATES))
def test_configuration_template_scenarios_assess_every_case_controllable(family, capsys):
    """The scenarios leave out, and say so, the failures no size recovers: every case passes."""
    _, scenario, name = FAMILY_TEMPLATES[family]
    study = load_scenario(scenario)
    assert study.vehicles[name].design.family == family
    conditions = {
        "multirotor": ["hover"],
        "quadplane": ["hover", "cruise"],
        "fixed_wing": ["cruise", "dash"],
    }[family]
    assert [c.name for c in study.conditions] == conditions
    assert main(["assess", str(scenario)]) == 0
    out = capsys.readouterr().out
    for c in conditions:
        assert re.search(rf"{c}: rho_ref = [0-9.]+, (\d+)/\1 controllable", out), out


@pytest.mark.parametrize("family", sorted(FAMILY_TEMPLATES))
def test_configuration_template_scenarios_size_every_case(family, tmp_path, capsys):
    _, scenario, _ = FAMILY_TEMPLATES[family]
    assert main(["size", str(scenario), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    assert "NOT MET" not in capsys.readouterr().out
    sizing = json.loads((tmp_path / "r" / "sizing.json").read_text())
    assert sizing["unmet"]["count"] == 0 and sizing["warnings"] == []


@pytest.mark.slow
@pytest.mark.parametrize("family", sorted(FAMILY_TEMPLATES))
def test_configuration_template_scenarios_run_the_loop(family, tmp_path, capsys):
    _, scenario, _ = FAMILY_TEMPLATES[family]
    assert main(["run", str(scenario), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    out = capsys.readouterr().out
    assert "converged in" in out and "NOT MET" not in out and "NO CASE SIZED" not in out
    assert not (tmp_path / "r" / "INCOMPLETE").exists()
