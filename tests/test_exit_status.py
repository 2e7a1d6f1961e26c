"""Exit statuses: one meaning in every command, read back from the files each command wrote.

0: every case controllable and every requirement met; 3: answered, and some case is
uncontrollable or some requirement not met (docs/exit_status.md). Every command runs
on every bundled scenario that supports it (as ``ftsizing scenarios`` lists) and on
every template scenario, once per (command, scenario); its status is then compared
with what its results files say. The MDAO loop, DOEs, the allocation evaluation and
the exact-index audit are slow where heavy (:data:`SLOW`); the default run keeps the rest.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.cli.run import run_outcome, run_status
from ftsizing.cli.status import EXIT_STATUS, Outcome
from ftsizing.io.resources import bundled_names
from ftsizing.io.rundir import INCOMPLETE
from ftsizing.model.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = ROOT / "models" / "templates"
TEMPLATE_SCENARIOS = sorted(TEMPLATES.glob("scenario_*.yaml"))
MET_CASES = "data:sizing:met_cases"


def _targets() -> list[tuple[str, str]]:
    """(command, scenario) for every bundled scenario and template, every command it supports."""
    names = [*bundled_names("scenarios"), *(str(p) for p in TEMPLATE_SCENARIOS)]
    return [(command, name) for name in names for command in load_scenario(name).commands]


#: The heavy pairs (over 3 s each on two loaded cores): the MDAO loop and DOEs over two
#: conditions or estimated derivatives, the allocation evaluation, the exact-index audit,
#: NASA LPC's 28 speeds. Every other pair runs by default (about a minute in all).
SLOW = {
    ("evaluate", "paper_lpc_envelope"),
    ("audit", "audit_exact_index"),
    *(("doe", n) for n in ("fastuav_hybrid_hover_cruise", "fastuav_hybrid_cruise", "hybrid_hover_cruise")),
    *(("doe", n) for n in ("paper_case_study", "fixed_wing_design")),
    *(("run", n) for n in ("fastuav_hybrid_hover_cruise", "fastuav_hybrid_cruise", "hybrid_hover_cruise")),
    ("run", str(TEMPLATES / "scenario_configuration_quadplane.yaml")),
    *(("size", n) for n in ("fastuav_hybrid_hover_cruise", "hybrid_hover_cruise", "lpc_fault_tolerance")),
    ("assess", "lpc_fault_tolerance"),
}


def _param(pair):
    marks = (pytest.mark.slow,) if pair in SLOW else ()
    return pytest.param(*pair, marks=marks, id=f"{pair[0]}-{Path(pair[1]).stem}")


TARGETS = [_param(p) for p in _targets()]


def _read(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def _invoke(command: str, scenario: str, folder: Path, *extra: str) -> tuple[int, str, Path]:
    """Run ``command`` on ``scenario`` into ``folder`` (a run directory or the --json file)."""
    if command == "assess":
        args = ["assess", scenario, "--json", str(folder / "assess.json")]
    else:
        args = [command, scenario, "--out", str(folder / "out")]
        if command in ("size", "run", "doe", "evaluate", "simulate"):
            args.append("--no-figures")
    return main([*args, *extra]), folder


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """One run per (command, scenario), kept for every check on it: (status, stdout, folder)."""
    cache: dict = {}

    def get(command: str, scenario: str, capsys):
        key = (command, scenario)
        if key not in cache:
            folder = tmp_path_factory.mktemp(f"{command}-{Path(scenario).stem}")
            capsys.readouterr()
            status, _ = _invoke(command, scenario, folder)
            cache[key] = (status, capsys.readouterr().out, folder)
        return cache[key]

    return get


def _false_verdicts(summary: dict) -> bool:
    return any(
        ok is False
        for a in summary["assessment"]
        for row in a["verdicts"]
        for k, ok in row.items()
        if k != "failures"
    )


def _sizing_short(doc: dict, *, screening: bool = True) -> bool:
    screened_out = screening and any(not s["controllable"] for s in doc["screened"])
    return screened_out or doc["unmet"]["count"] > 0


def expected_status(command: str, folder: Path) -> int:
    """The status the files say: 3 when they hold an uncontrollable case or a requirement not met."""
    out = folder / "out"
    if command == "assess":
        short = any(not r["controllable"] for r in _read(folder / "assess.json")["rows"])
    elif command == "size":
        short = _sizing_short(_read(out / "sizing.json"))
    elif command == "run":
        summary, sizing = _read(out / "summary.json"), _read(out / "sizing.json")
        own = summary["scenario"] in {a["scenario"] for a in summary["assessment"]}
        m = summary["mdao"]
        loop = (
            bool(m["cases_not_met"]) or (m["cases_total"] > 0 and m["cases_sized"] == 0) or not m["converged"]
        )
        short = _false_verdicts(summary) or _sizing_short(sizing, screening=not own) or loop
    elif command == "doe":
        short = any(r[MET_CASES] == 0 for r in _read(out / "doe.json")["rows"])
    elif command == "simulate":
        short = _read(out / "simulation.json")["not_met"]["count"] > 0
    else:  # evaluate and audit compare methods: no requirement of their own
        assert command in ("evaluate", "audit")
        short = False
    return 3 if short else 0


@pytest.mark.parametrize(("command", "scenario"), TARGETS)
def test_status_is_what_the_results_files_say(command, scenario, results, capsys):
    status, out, folder = results(command, scenario, capsys)
    assert status in (0, 3), out[-2000:]
    assert status == expected_status(command, folder)
    if command != "assess":
        assert not (folder / "out" / INCOMPLETE).exists()  # every output written
    if status == 3:  # the summary counts and names what falls short, and says the status
        assert "exit status 3: answered" in out and "--allow-unmet exits 0" in out
    else:
        assert "exit status 3" not in out and "UNCONTROLLABLE:" not in out


def test_every_supported_pair_is_covered(capsys):
    """The targets are what ``ftsizing scenarios`` lists, for every bundled scenario."""
    assert main(["scenarios"]) == 0
    lines = capsys.readouterr().out.splitlines()
    listed = {}
    for first, second in itertools.pairwise(lines):
        if second.strip().startswith("commands:") and not first.startswith(" "):
            listed[first.split()[0]] = second.split("commands:")[1].strip().split(", ")
    assert set(listed) == set(bundled_names("scenarios"))
    pairs = {(c, n) for n, cs in listed.items() for c in cs if c}
    assert pairs <= set(_targets())
    assert {c for c, _ in _targets()} == {"assess", "size", "run", "doe", "evaluate", "audit", "simulate"}
    assert SLOW <= set(_targets())  # no stale entry


def test_allow_unmet_exits_0_with_the_same_answer(tmp_path, capsys):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert main(["assess", "paper_lock_in_place", "--json", str(a)]) == 3
    assert main(["assess", "paper_lock_in_place", "--json", str(b), "--allow-unmet"]) == 0
    assert _read(a)["rows"] == _read(b)["rows"]
    assert "exit status 0: answered" in capsys.readouterr().out  # still counted and named


@pytest.mark.parametrize("command", ["assess", "size", "run", "doe", "simulate"])
def test_allow_unmet_is_one_option_of_every_command_with_a_requirement(command, capsys):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    assert "--allow-unmet" in capsys.readouterr().out


def test_the_table_is_the_documented_one():
    doc = (ROOT / "docs" / "exit_status.md").read_text(encoding="utf-8")
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert sorted(EXIT_STATUS) == [0, 2, 3, 4, 130, 141]
    for status in EXIT_STATUS:
        assert f"\n| {status} | " in doc and f"\n| {status} | " in readme
    assert "docs/exit_status.md" in readme
    for word in ("**controllable**", "**screened**", "**sized**", "**met**"):
        assert doc.count(word) == 1, word  # each defined once


# ------------------------------------------------ a failure is an answer, never bad input
def _scenario(tmp_path: Path, template: str, **changes) -> Path:
    """A template scenario with absolute vehicle paths and ``changes`` to its sections."""
    data = yaml.safe_load((TEMPLATES / template).read_text(encoding="utf-8"))
    for key in ("vehicle",):
        data[key] = str(TEMPLATES / data[key])
    data["reference"] = {**data["reference"], "vehicle": str(TEMPLATES / data["reference"]["vehicle"])}
    data.update(changes)
    path = tmp_path / template
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def test_too_few_effectors_is_uncontrollable_with_its_reason():
    """A quadrotor's double rotor loss leaves 2 < n - 1 = 3 effectors: index 0, no interior."""
    quad = fts.load_vehicle(str(TEMPLATES / "multirotor_hover.yaml"))
    for index in ("xacai", "exact"):
        a = fts.assess(quad, "m1:loss, m2:loss", k_cap=3, alpha_min=0.25, rho_ref=0.18, index=index)
        assert not a.controllable and a.xacai == 0 and a.max_xacai == 0 and a.binding == ()
        assert "2 effectors left, fewer than the n - 1 = 3" in a.max_status
        assert a.delta0["m1"] == a.delta0["m2"] == 0  # the lost ones at zero
        assert a.delta0["m3"] > 0 and a.delta0["m4"] > 0  # the live ones trimmed
        assert (a.exact, a.max_exact) == ((0.0, 0.0) if index == "exact" else (None, None))
    every = fts.assess(quad, "m1:loss, m2:loss, m3:loss, m4:loss")
    assert not every.controllable and "0 effectors left" in every.max_status


def test_a_double_rotor_loss_is_answered_by_assess_and_size(tmp_path, capsys):
    failures = ["none", {"enumerate": {"modes": ["loss"], "orders": [1, 2]}}]
    scenario = str(_scenario(tmp_path, "scenario_template.yaml", failures=failures))
    assert main(["check", scenario]) == 0
    assert main(["assess", scenario, "--json", str(tmp_path / "a.json")]) == 3
    out = capsys.readouterr().out
    rows = {r["failure"]: r for r in _read(tmp_path / "a.json")["rows"]}
    double = rows["m1:loss, m2:loss"]
    assert not double["controllable"] and "fewer than the n - 1" in double["max_xacai_status"]
    assert "UNCONTROLLABLE: 10 of 11 failure case(s)" in out
    assert main(["size", scenario, "--out", str(tmp_path / "s"), "--no-figures"]) == 3
    doc = _read(tmp_path / "s" / "sizing.json")
    assert [s["failure"] for s in doc["screened"] if s["controllable"]] == ["none"]


def test_size_and_run_agree_on_unsurvivable_losses(tmp_path, capsys):
    """A quadrotor's single rotor losses cannot be survived: size exits 3 as run does."""
    out = tmp_path / "s"
    assert main(["size", str(TEMPLATES / "scenario_template.yaml"), "--out", str(out), "--no-figures"]) == 3
    doc = _read(out / "sizing.json")
    assert doc["unmet"]["count"] == 0  # nothing sized fails: the answer is the verdicts
    assert {s["failure"] for s in doc["screened"] if not s["controllable"]} >= {"m1:loss", "m4:loss"}
    assert "UNCONTROLLABLE: " in capsys.readouterr().out


def test_run_counts_uncontrollable_verdicts_however_well_the_rest_sized():
    """A loop that sized every case it could still answers 3 when the assessment says no."""
    mdao = {"cases_total": 1, "cases_sized": 1, "cases_not_met": [], "converged": True}
    sizing = {"screened": [{"failure": "none", "controllable": True}], "unmet": {"count": 0, "cases": []}}
    verdicts = [{"failures": f"e{i}", "wing": i == 0} for i in range(9)]
    summary = {
        "scenario": "x8",
        "assessment": [{"scenario": "x8", "vehicles": ["wing"], "verdicts": verdicts}],
        "sizing": {"unmet": sizing["unmet"]},
        "mdao": mdao,
    }
    outcome = run_outcome(summary, sizing)
    assert outcome.uncontrollable == tuple(f"e{i}" for i in range(1, 9)) and outcome.cases == 9
    assert run_status(summary, False, sizing) == 3 and run_status(summary, True, sizing) == 0
    healthy = {**summary, "assessment": [{"scenario": "x8", "vehicles": ["wing"], "verdicts": verdicts[:1]}]}
    assert run_status(healthy, False, sizing) == 0


def test_the_outcome_counts_and_names():
    o = Outcome(4, ("a", "b"), ("c",))
    assert not o.met and o.status() == 3 and o.status(allow_unmet=True) == 0
    lines = o.lines()
    assert lines[0] == "UNCONTROLLABLE: 2 of 4 failure case(s): a; b"
    assert lines[1] == "REQUIREMENT NOT MET: 1: c"
    assert "2 uncontrollable case(s), 1 requirement(s) not met" in lines[2]
    assert Outcome(3).met and Outcome(3).lines() == [] and Outcome(3).status() == 0


def _multirotor_with_f5_f6(tmp_path: Path) -> str:
    """The multirotor template with its f5 and f6 losses added, as its comment suggests."""
    data = yaml.safe_load((TEMPLATES / "scenario_configuration_multirotor.yaml").read_text(encoding="utf-8"))
    model = str(TEMPLATES / "configuration_multirotor.yaml")
    data["vehicle"], data["reference"] = model, {"vehicle": model}
    data["failures"] = ["none", {"enumerate": {"modes": ["loss"], "orders": [1]}}]
    path = tmp_path / "hexa.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return str(path)


def test_the_multirotor_templates_promise_holds_for_size(tmp_path, capsys):
    """Its comment: add f5 and f6, and they are reported and the command exits 3."""
    comment = (TEMPLATES / "scenario_configuration_multirotor.yaml").read_text(encoding="utf-8")
    assert "UNCONTROLLABLE and exit" in comment and "status 3" in comment
    scenario = _multirotor_with_f5_f6(tmp_path)
    assert main(["size", scenario, "--out", str(tmp_path / "s"), "--no-figures"]) == 3
    bad = [s["failure"] for s in _read(tmp_path / "s" / "sizing.json")["screened"] if not s["controllable"]]
    assert bad == ["f5:loss", "f6:loss"]
    assert (
        "UNCONTROLLABLE: 2 of 7 failure case(s): f5:loss @ hover; f6:loss @ hover" in capsys.readouterr().out
    )


def test_the_multirotor_templates_promise_holds_for_run(tmp_path):
    scenario = _multirotor_with_f5_f6(tmp_path)
    assert main(["run", scenario, "--out", str(tmp_path / "out"), "--no-figures"]) == 3
    assert expected_status("run", tmp_path) == 3
    assert _false_verdicts(_read(tmp_path / "out" / "summary.json"))


def test_the_loop_answers_a_case_with_too_few_effectors(tmp_path, capsys):
    """Two rotors left of six (n - 1 = 3 needed): the loop sizes the others, the case is an answer."""
    data = yaml.safe_load((TEMPLATES / "scenario_configuration_multirotor.yaml").read_text(encoding="utf-8"))
    model = str(TEMPLATES / "configuration_multirotor.yaml")
    data["vehicle"], data["reference"] = model, {"vehicle": model}
    data["failures"] = ["none", "f1:loss", "f1:loss, f2:loss, f3:loss, f4:loss"]
    path = tmp_path / "two_left.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    assert main(["check", str(path)]) == 0
    assert main(["run", str(path), "--out", str(tmp_path / "out"), "--no-figures", "--quiet"]) == 3
    assert expected_status("run", tmp_path) == 3 and not (tmp_path / "out" / INCOMPLETE).exists()
    out = capsys.readouterr().out
    assert "UNCONTROLLABLE: 1 of 3 failure case(s): f1:loss, f2:loss, f3:loss, f4:loss" in out
    cases = {r["failure"]: r for r in _read(tmp_path / "out" / "mdao.json")["cases"]}
    assert not cases["f1:loss, f2:loss, f3:loss, f4:loss"]["potentially_controllable"]
    assert cases["f1:loss"]["status"] in ("optimal", "unbalanced")
