"""Wording and console behaviour of the command line: broken pipes, option names, messages."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run_into_closed_pipe(*argv):
    """Run ``ftsizing ARGV`` with stdout a pipe whose reader has already gone (``| head``)."""
    read, write = os.pipe()
    os.close(read)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "ftsizing.cli", *argv],
            stdout=write,
            stderr=subprocess.PIPE,
            env=env,
            timeout=120,
            check=False,
        )
    finally:
        os.close(write)
    return proc


@pytest.mark.parametrize("argv", [["schema"], ["schema", "--markdown"]])
def test_broken_pipe_exits_quietly_with_the_sigpipe_status(argv):
    from ftsizing.cli.main import EXIT_PIPE_CLOSED

    proc = _run_into_closed_pipe(*argv)
    assert proc.stderr.decode() == ""
    assert proc.returncode == EXIT_PIPE_CLOSED == 141


def _subparsers():
    import argparse

    from ftsizing.cli.main import build_parser

    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices


def test_the_progress_option_has_one_name_in_every_command():
    """Every command that can hide its progress bar calls the option --quiet."""
    import argparse

    named = {}
    for command, sub in _subparsers().items():
        for action in sub._actions:
            if action.help is not argparse.SUPPRESS and "progress" in (action.help or ""):
                named[command] = action.option_strings
    assert {"run", "doe", "evaluate"} <= set(named)
    assert all(options == ["--quiet"] for options in named.values()), named


def test_old_option_names_are_hidden_aliases_that_say_the_new_one(capsys):
    subs = _subparsers()
    assert "--no-progress" not in subs["evaluate"].format_help()
    assert subs["evaluate"].parse_args(["x", "--no-progress"]).quiet is True
    assert "--no-progress is an old name of --quiet" in capsys.readouterr().err
    assert "--output " not in subs["schema"].format_help() and "--for-output" in subs["schema"].format_help()
    assert subs["schema"].parse_args(["--output", "mdao.json"]).for_output == "mdao.json"
    assert "--output is an old name of --for-output" in capsys.readouterr().err


def test_schema_for_output_prints_the_schema_of_an_output_file(capsys):
    import json

    from ftsizing.cli.main import main

    assert main(["schema", "--for-output", "sizing.json"]) == 0
    assert json.loads(capsys.readouterr().out)["title"] == "sizing.json"
    assert main(["schema", "--for-output", "kmax.csv"]) == 2
    assert "--for-output" in capsys.readouterr().err


DUPLICATES = """\
name: repeated
vehicle: hybrid_fw_vtol
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
failures:
  - none
  - tau1:loss
  - zeta:loss, tau1:loss
  - tau1:loss, zeta:loss
  - {enumerate: {modes: [loss], orders: [1], effectors: [tau1, tau2]}}
"""


def test_a_failure_listed_twice_is_assessed_once_with_one_warning(tmp_path):
    import warnings

    import ftsizing as fts
    from ftsizing.model.failures import RepeatedFailureWarning

    path = tmp_path / "repeated.yaml"
    path.write_text(DUPLICATES, encoding="utf-8")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        study = fts.load_scenario(path)
    assert [str(e.case) for e in study.entries] == ["none", "tau1:loss", "zeta:loss, tau1:loss", "tau2:loss"]
    assert [w.category for w in caught] == [RepeatedFailureWarning]
    text = str(caught[0].message)
    assert "2 failure case(s) listed twice, each assessed once" in text
    assert "tau1:loss, zeta:loss (failures[3], as failures[2])" in text
    assert "tau1:loss (failures[4], as failures[1])" in text


def test_the_command_prints_the_warning_as_one_line(tmp_path):
    path = tmp_path / "repeated.yaml"
    path.write_text(DUPLICATES, encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.run(
        [sys.executable, "-m", "ftsizing.cli", "check", str(path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1
    assert lines[0].startswith(f"ftsizing: warning: {path}: 2 failure case(s) listed twice")


def test_an_effector_listed_twice_in_one_family_says_so(tmp_path):
    from tests.conftest import scenario_with

    from ftsizing.io.errors import InputError

    groups = {"effector_groups": {"multirotor_rotor": ["f1", "f2", "f3", "f4", "f5", "f6", "f1"]}}
    with pytest.raises(InputError) as err:
        scenario_with(tmp_path, "m600_hexacopter_hover", mdao=groups)
    assert "effector 'f1' is listed twice in multirotor_rotor" in str(err.value)
    assert "in both" not in str(err.value)


@pytest.mark.parametrize(
    "section, value, field, schema",
    [
        ("sizing", {"cases": [[0.25]]}, "sizing.cases[0]", "Case"),
        ("reference", 3, "reference", "Reference"),
        ("failures", [{"enumerate": 3}], "failures[0].enumerate", "Enumerate"),
    ],
)
def test_validation_messages_name_no_private_class(tmp_path, section, value, field, schema):
    """pydantic's "valid dictionary or instance of _Case" becomes a mapping expected, as the docs name it."""
    from tests.conftest import scenario_with

    from ftsizing.io.errors import InputError

    with pytest.raises(InputError) as err:
        scenario_with(tmp_path, "paper_sizing", **{section: value})
    text = str(err.value)
    assert err.value.field == field
    assert f"expected a mapping of fields (a dictionary; {schema} in docs/formats.md)" in text
    assert "instance of" not in text and f"_{schema}" not in text
