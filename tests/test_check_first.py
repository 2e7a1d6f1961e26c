"""``check`` is each command's own set-up: whatever it passes, no command refuses after work started.

Each refusal below is an InputError raised in the set-up of a command (its raise site
named beside it), with a file that triggers it. ``ftsizing check FILE`` must refuse
it (status 2, the file and field named), and each command it concerns must refuse it
with the same line, before any work: status 2, no run directory, no ``--json`` file.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from ftsizing.cli import main

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = ROOT / "models" / "templates"
SCENARIOS = ROOT / "scenarios"
TAUS = ["tau1", "tau2", "tau3", "tau4"]


def _bundled(name: str, **changes) -> dict:
    data = yaml.safe_load((SCENARIOS / f"{name}.yaml").read_text(encoding="utf-8"))
    data.update(changes)
    return data


def _plain_wing(**design) -> dict:
    """The fixed-wing template in a scenario with an MDAO loop; ``design`` replaces mdao.design."""
    model = str(TEMPLATES / "fixed_wing_cruise.yaml")
    return {
        "name": "plain_wing_loop",
        "vehicle": model,
        "reference": {"vehicle": model},
        "requirement": {"k_cap": 3, "alpha_min": 0.25},
        "failures": [{"enumerate": {"modes": ["loss"], "orders": [1]}}],
        "sizing": {"cases": [0.25]},
        "mdao": {
            "case": 1,
            "effector_groups": {
                "aileron": ["ail_r", "ail_l"],
                "elevator": ["elev"],
                "rudder": ["rud"],
                "forward_rotor": ["prop"],
            },
            "design": {
                "wing": {"area_m2": 0.5, "span_m": 1.6, "oswald": 0.8},
                "tails": {"horizontal_tail_area_m2": 0.07, "vertical_tail_area_m2": 0.03},
                "area_ratio": {"aileron": 0.06, "elevator": 0.2, "rudder": 0.35},
                "thrust_to_weight": {"forward_rotor": 0.4},
                **design,
            },
            "mass_model": {
                "rotor": {"max_thrust_N": 6.0, "propeller_kg": 0.008, "motor_kg": 0.04, "esc_kg": 0.012},
                "surface": {"areal_density_kg_m2": 1.5, "servo_kg": 0.009, "servo_area_m2": 0.02},
            },
        },
    }


def _weak_quad_reference(folder: Path) -> dict:
    """The template quadrotor, referenced against a copy whose rotors cannot lift its weight."""
    model = yaml.safe_load((TEMPLATES / "multirotor_hover.yaml").read_text(encoding="utf-8"))
    model["name"] = "weak_quad"
    for e in model["effectors"]:
        e["limits_N"] = [0, 2.0]  # 4 x 2 N < 11.8 N of weight
    weak = folder / "weak_quad.yaml"
    weak.write_text(yaml.safe_dump(model, sort_keys=False), encoding="utf-8")
    quad = str(TEMPLATES / "multirotor_hover.yaml")
    return {
        "name": "weak_reference",
        "vehicle": quad,
        "reference": {"vehicle": str(weak)},
        "requirement": {"k_cap": 3, "alpha_min": 0.25},
        "failures": ["m1:loss=0.5"],
        "sizing": {"cases": [0.25]},
    }


def _merged(name: str, section: str, **changes) -> dict:
    """Bundled scenario ``name`` with ``changes`` merged into its ``section``."""
    data = _bundled(name)
    data[section] = {**data[section], **changes}
    return data


def _unwritable_out(folder: Path) -> tuple[dict, list[str]]:
    blocker = folder / "a_file"
    blocker.write_text("not a folder", encoding="utf-8")
    return _bundled("m600_pnpnpn"), ["--out", str(blocker)]


def _doe(**variable) -> dict:
    data = _bundled("paper_case_study")
    data["doe"]["design_variables"][0] = {**data["doe"]["design_variables"][0], **variable}
    return data


#: id -> (commands that refuse it, field named, the file's data (or a builder), the raise site).
REFUSALS = {
    "loop_thrust_to_weight": (
        ["run"],
        "mdao.design.thrust_to_weight.forward_rotor",
        lambda folder: _plain_wing(thrust_to_weight={}),
        "mdao/design.py: initial design, a rotor effector group's T/W",
    ),
    "loop_wing_span": (
        ["run"],
        "mdao.design.wing.span_m",
        lambda folder: _plain_wing(wing={"area_m2": 0.5, "oswald": 0.8}),
        "mdao/design.py: initial design, the wing's span",
    ),
    "loop_area_ratio": (
        ["run"],
        "mdao.design.area_ratio.rudder",
        lambda folder: _plain_wing(area_ratio={"aileron": 0.06, "elevator": 0.2}),
        "mdao/design.py: initial design, a surface effector group's area ratio",
    ),
    "assessed_scenario_unknown": (
        ["run"],
        "unknown scenario 'no_such_scenario'",
        lambda folder: _bundled("paper_case_study", outputs={"assessment": ["no_such_scenario"]}),
        "io/resources.py: find_resource, a scenario outputs.assessment names",
    ),
    "no_authority_at_a_condition": (
        ["assess", "size", "run"],
        "has no authority at condition hover",
        lambda folder: _merged("hybrid_hover_cruise", "reference", exclude=TAUS),
        "controllability/assessment.py: condition_reference",
    ),
    "negative_reference": (
        ["assess", "size"],
        "cannot hold its nominal effort u0",
        _weak_quad_reference,
        "controllability/assessment.py: reference_index",
    ),
    "zero_reference_for_sizing": (
        ["size"],
        "is 0: no margin to scale by alpha",
        lambda folder: _merged("paper_sizing", "reference", exclude=[*TAUS, "zeta"]),
        "sizing/study.py: the sizing's rho_ref",
    ),
    "comparison_needs_a_vehicle": (
        ["size"],
        "the ACAI comparison needs reference.vehicle",
        lambda folder: _bundled("paper_sizing", reference={"value": 1.0}),
        "sizing/study.py: the sizing's rho_ref of a compared index",
    ),
    "doe_variable_unknown": (
        ["doe"],
        "doe.design_variables[0].name",
        lambda folder: _doe(name="data:geometry:vtol:rotor:no_such_arm"),
        "mdao/doe.py: check_doe, names against the loop",
    ),
    "doe_units_unknown": (
        ["doe"],
        "doe.design_variables[0].units",
        lambda folder: _doe(units="furlong"),
        "mdao/doe.py: check_doe, units",
    ),
    "evaluation_speed_outside_the_table": (
        ["evaluate"],
        "evaluation.speeds_m_s",
        lambda folder: _merged("paper_lpc_envelope", "evaluation", speeds_m_s=[500.0]),
        "allocation/study.py: load_evaluation, speeds",
    ),
    "audit_sizing_without_sizing": (
        ["audit"],
        "no sizing section",
        lambda folder: _merged("audit_exact_index", "audit", sizing="paper_lock_in_place"),
        "model/scenario.py: require, the scenario audit.sizing names",
    ),
    "simulation_allocator_unknown": (
        ["simulate"],
        "simulation.allocator",
        lambda folder: _merged("simulate_hybrid_lock", "simulation", allocator="no_such_allocator"),
        "dynamics/scenario_runs.py: prepare, the allocator",
    ),
    "out_is_a_file": (
        ["size", "run", "doe"],
        "--out",
        _unwritable_out,
        "io/rundir.py: check_out",
    ),
}


def _build(key: str, folder: Path) -> tuple[str, list[str]]:
    data = REFUSALS[key][2](folder)
    data, options = data if isinstance(data, tuple) else (data, [])
    path = folder / f"{key}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return str(path), options


def _error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.startswith("ftsizing: error:")]
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.parametrize("key", sorted(REFUSALS))
def test_check_refuses_first(key, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a default run directory would appear here
    commands, field, _, site = REFUSALS[key]
    path, options = _build(key, tmp_path)
    assert main(["check", path, *options]) == 2, site
    refusal = _error_line(capsys.readouterr().err)
    assert field in refusal, (site, refusal)
    assert ".yaml" in refusal or field == "--out" or "unknown scenario" in field  # a file named
    for command in commands:
        out = options or ["--out", str(tmp_path / "out")]
        args = [command, path, *(["--json", str(tmp_path / "a.json")] if command == "assess" else out)]
        assert main(args) == 2, (command, site)
        assert _error_line(capsys.readouterr().err) == refusal, (command, site)
        assert not (tmp_path / "out").exists() and not (tmp_path / "a.json").exists()
        assert not (tmp_path / "ftsizing-runs").exists()


def test_every_command_with_a_set_up_has_a_refusal_here():
    from ftsizing.cli.preflight import COMMAND_SETUPS

    covered = {c for commands, *_ in REFUSALS.values() for c in commands}
    assert covered == set(COMMAND_SETUPS)


def test_check_passes_what_the_commands_accept(tmp_path, capsys):
    """The planted files differ from a valid one in the planted field only."""
    path = tmp_path / "ok.yaml"
    path.write_text(yaml.safe_dump(_plain_wing(), sort_keys=False), encoding="utf-8")
    assert main(["check", str(path), "--out", str(tmp_path / "out")]) == 0
    assert "commands it supports: assess, size, run" in capsys.readouterr().out
    assert not (tmp_path / "out").exists()  # check writes nothing
