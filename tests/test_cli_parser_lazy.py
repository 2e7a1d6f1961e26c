"""The command line imports only the module of the command it runs, with the same parser.

``ftsizing doe ...`` builds the parser of ``doe`` alone; ``ftsizing --help`` and any
other first word build every command's. Each check compares what the one-command
parser holds with what the full parser holds for the same command (help text,
options, defaults), for every command the full parser knows, and the comparison is
shown to catch a planted difference.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import ftsizing
from ftsizing.cli import main as run_cli

CLI = sys.modules["ftsizing.cli.main"]
PACKAGE_PARENT = Path(ftsizing.__file__).resolve().parents[1]


def _commands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """The sub-command parsers of ``parser``, by command name."""
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(sub.choices)


def _options(parser: argparse.ArgumentParser) -> list[tuple]:
    """What parsing depends on, per argument: names, destination, default, choices, count, help."""
    return [
        (tuple(a.option_strings), a.dest, repr(a.default), repr(a.choices), repr(a.nargs), a.help, a.required)
        for a in parser._actions
        if not isinstance(a, argparse._SubParsersAction)
    ]


def _named(func) -> str:
    """A command's function by module and qualified name (a lambda is made anew by each build)."""
    return f"{func.__module__}.{func.__qualname__}"


def _differences(full: argparse.ArgumentParser, lazy: argparse.ArgumentParser) -> list[str]:
    """How one command's parser differs between two builds (empty: the same)."""
    found = []
    if lazy.format_help() != full.format_help():
        found.append("help")
    if _options(lazy) != _options(full):
        found.append("options")
    if _named(lazy.get_default("func")) != _named(full.get_default("func")):
        found.append("func")
    return found


FULL = _commands(CLI.build_parser())


def test_every_module_registers_the_command_of_its_name():
    """The one-module path finds each module by its command: ``ftsizing.cli.doe`` registers ``doe``."""
    names = [module.rsplit(".", 1)[1] for module in CLI.SUBCOMMAND_MODULES]
    assert set(names) <= set(FULL)
    assert all(CLI._modules_for(name) == [f"ftsizing.cli.{name}"] for name in names)


@pytest.mark.parametrize("command", sorted(FULL))
def test_a_command_s_own_parser_is_the_full_parser_s(command):
    lazy = _commands(CLI.build_parser(command))
    assert command in lazy
    assert _differences(FULL[command], lazy[command]) == []


def test_the_comparison_sees_a_planted_option():
    lazy = _commands(CLI.build_parser("doe"))["doe"]
    lazy.add_argument("--planted", action="store_true", help="not in the full parser")
    assert _differences(FULL["doe"], lazy) == ["help", "options"]


@pytest.mark.parametrize("first", [None, "--help", "-h", "--version", "models", "scenarios", "dooe"])
def test_the_top_level_help_lists_every_command(first):
    """``ftsizing --help``, a command registered beside another, a mistyped one: the full parser."""
    parser = CLI.build_parser(first)
    assert sorted(_commands(parser)) == sorted(FULL)
    assert parser.format_help() == CLI.build_parser().format_help()
    assert all(name in parser.format_help() for name in FULL)


def test_a_command_s_help_on_the_command_line_is_the_full_parser_s(capsys):
    with pytest.raises(SystemExit) as stop:
        run_cli(["doe", "--help"])
    assert stop.value.code == 0
    assert capsys.readouterr().out == FULL["doe"].format_help()


def test_a_mistyped_command_is_named_among_all_of_them(capsys):
    with pytest.raises(SystemExit) as stop:
        run_cli(["dooe", "x"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'dooe'" in err and all(f"'{name}'" in err for name in FULL)


PROBE = """
import importlib, json, sys
importlib.import_module("ftsizing.cli.main").build_parser({first!r})
seen = [m for m in sys.modules if m.startswith("ftsizing.cli.") or m == "ftsizing.model.formats"]
print(json.dumps(sorted(seen)))
"""


def _imported(first) -> list[str]:
    env = {**os.environ, "PYTHONPATH": str(PACKAGE_PARENT)}
    code = PROBE.format(first=first)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_the_doe_parser_imports_no_other_command_s_module():
    others = {m for m in CLI.SUBCOMMAND_MODULES if m != "ftsizing.cli.doe"}
    found = set(_imported("doe"))
    assert "ftsizing.cli.doe" in found
    assert found.isdisjoint(others | {"ftsizing.model.formats"})


def test_the_import_check_sees_every_module_when_all_are_built():
    assert set(CLI.SUBCOMMAND_MODULES) <= set(_imported(None))
