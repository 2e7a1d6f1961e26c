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
