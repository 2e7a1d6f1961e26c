"""Every bundled scenario runs with every command it declares, and no other (issue 14)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ftsizing.cli import main
from ftsizing.io.resources import bundled_names
from ftsizing.model.scenario import COMMANDS, load_scenario

SCENARIOS = bundled_names("scenarios")
DECLARED = {name: load_scenario(name).commands for name in SCENARIOS}
#: The functions that do each command's work: none may be called before a refusal.
WORK = ["ftsizing.sizing.study.size", "ftsizing.controllability.assessment.run_assessment",
        "ftsizing.mdao.run_mdao", "ftsizing.mdao.doe.run_doe",
        "ftsizing.allocation.study.evaluate_allocators", "ftsizing.sizing.audit.audit_index"]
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
def test_undeclared_command_refused_before_any_work(scenario, command, tmp_path, monkeypatch,
                                                    capsys):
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
    """Each declared command finishes: status 0, or 3 when a requirement is documented as unmet."""
    monkeypatch.chdir(tmp_path)
    status = main(_argv(command, scenario, tmp_path / "r"))
    captured = capsys.readouterr()
    assert status in (0, 3), captured.err
    assert "Traceback" not in captured.err
    if status == 3:
        assert "NOT MET" in captured.out or "NO CASE SIZED" in captured.out
    if command in WRITES_A_DIRECTORY:
        assert (tmp_path / "r").is_dir() and not (tmp_path / "r" / "INCOMPLETE").exists()


TEMPLATE = Path(__file__).resolve().parents[1] / "models" / "templates" / "scenario_template.yaml"


def test_template_scenario_checks_and_assesses(capsys):
    assert main(["check", str(TEMPLATE)]) == 0
    assert "commands it supports: assess, size" in capsys.readouterr().out
    assert main(["assess", str(TEMPLATE)]) == 0
    out = capsys.readouterr().out
    assert "my_quad" in out and "m2:lock@+3" in out
